// Finds where a JSON text first breaks the grammar, with a line and column, because engines'
// JSON.parse messages differ (some give an offset, some nothing) and a curator needs the place.
// Runs only after JSON.parse has failed; iterative, so deep nesting cannot overflow the stack.

export interface JsonSyntaxError {
  offset: number;
  line: number;
  column: number;
  message: string;
}

/** 1-based line and column (in UTF-16 code units) of `offset`. */
export function lineColumnAt(text: string, offset: number): { line: number; column: number } {
  let line = 1;
  let lineStart = 0;
  for (let i = 0; i < offset && i < text.length; i++) {
    if (text.charCodeAt(i) === 10) {
      line++;
      lineStart = i + 1;
    }
  }
  return { line, column: offset - lineStart + 1 };
}

/** Returns the first syntax error in `text`, or null when it is valid JSON. */
export function findJsonSyntaxError(text: string): JsonSyntaxError | null {
  let i = 0;
  const fail = (offset: number, message: string): JsonSyntaxError => ({ offset, ...lineColumnAt(text, offset), message });
  const skipSpace = (): void => {
    while (i < text.length) {
      const c = text.charCodeAt(i);
      if (c === 0x20 || c === 0x09 || c === 0x0a || c === 0x0d) i++;
      else break;
    }
  };
  const describe = (at: number): string => (at >= text.length ? 'end of text' : `"${text[at]}"`);

  /** Scans a string starting at text[i] === '"'; returns an error or null. */
  const scanString = (): JsonSyntaxError | null => {
    const start = i;
    i++;
    while (i < text.length) {
      const c = text.charCodeAt(i);
      if (c === 0x22) {
        i++;
        return null;
      }
      if (c < 0x20) return fail(i, 'control character inside a string (write it as an escape like \\n)');
      if (c === 0x5c) {
        const e = text[i + 1];
        if (e === 'u') {
          if (!/^[0-9a-fA-F]{4}$/.test(text.slice(i + 2, i + 6))) return fail(i, 'bad \\u escape (needs 4 hex digits)');
          i += 6;
        } else if (e !== undefined && '"\\/bfnrt'.includes(e)) {
          i += 2;
        } else {
          return fail(i, `bad escape "\\${e ?? ''}" in a string`);
        }
        continue;
      }
      i++;
    }
    return fail(start, 'string is not closed (missing ")');
  };

  const NUMBER = /-?(?:0|[1-9][0-9]*)(?:\.[0-9]+)?(?:[eE][+-]?[0-9]+)?/y;

  /** Scans one scalar value at text[i], or returns an error. */
  const scanScalar = (): JsonSyntaxError | null => {
    const c = text[i];
    if (c === '"') return scanString();
    for (const word of ['true', 'false', 'null']) {
      if (text.startsWith(word, i)) {
        i += word.length;
        return null;
      }
    }
    if (c === '-' || (c >= '0' && c <= '9')) {
      NUMBER.lastIndex = i;
      const match = NUMBER.exec(text);
      if (!match || match[0] === '-') return fail(i, 'malformed number');
      const start = i;
      i += match[0].length;
      const next = text[i];
      if (next !== undefined && /[0-9.eE+\-]/.test(next)) return fail(start, 'malformed number');
      return null;
    }
    if (c === "'") return fail(i, 'strings must use double quotes (")');
    if (i >= text.length) return fail(i, 'unexpected end of text: a value is missing');
    if (text.startsWith('NaN', i) || text.startsWith('Infinity', i)) return fail(i, 'NaN and Infinity are not JSON numbers');
    return fail(i, `unexpected ${describe(i)}: expected a value`);
  };

  // Stack of open containers: '{' or '['.
  const stack: string[] = [];
  skipSpace();
  if (i >= text.length) return fail(i, 'the text is empty');
  for (;;) {
    // Expect a value at i.
    skipSpace();
    const c = text[i];
    if (c === '{' || c === '[') {
      stack.push(c);
      i++;
      skipSpace();
      if (text[i] === (c === '{' ? '}' : ']')) {
        i++;
        stack.pop();
      } else if (c === '{') {
        const keyError = scanKey();
        if (keyError) return keyError;
        continue;
      } else {
        continue;
      }
    } else {
      const error = scanScalar();
      if (error) return error;
    }
    // After a value: close containers or move to the next element.
    for (;;) {
      skipSpace();
      if (stack.length === 0) {
        if (i < text.length) return fail(i, `unexpected ${describe(i)} after the end of the JSON value`);
        return null;
      }
      const top = stack[stack.length - 1];
      const close = top === '{' ? '}' : ']';
      if (text[i] === close) {
        i++;
        stack.pop();
        continue;
      }
      if (text[i] === ',') {
        i++;
        skipSpace();
        if (text[i] === close) return fail(i, `trailing comma before "${close}"`);
        if (top === '{') {
          const keyError = scanKey();
          if (keyError) return keyError;
        }
        break;
      }
      return fail(i, `unexpected ${describe(i)}: expected "," or "${close}"`);
    }
  }

  /** At a key position inside an object: "key" then ":". */
  function scanKey(): JsonSyntaxError | null {
    skipSpace();
    if (text[i] !== '"') return fail(i, `unexpected ${describe(i)}: expected a property name in double quotes`);
    const error = scanString();
    if (error) return error;
    skipSpace();
    if (text[i] !== ':') return fail(i, `unexpected ${describe(i)}: expected ":" after the property name`);
    i++;
    return null;
  }
}
