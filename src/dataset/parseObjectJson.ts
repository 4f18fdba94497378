// Turns the text of an object.json or index.json into a validation result: a JSON syntax error
// becomes one Problem with its line and column, anything parseable goes on to the validator.

import { ROOT_PATH } from './checks';
import { findJsonSyntaxError } from './jsonSyntax';
import type { IndexValidationResult, ObjectValidationResult, Problem } from './types';
import { validateIndex } from './validateIndex';
import { validateObject } from './validateObject';

/** The path given to problems about the file's text as a whole. */
export const JSON_SYNTAX_PATH = ROOT_PATH;

/** JSON.parse with a located message instead of the engine's; a leading byte-order mark is allowed. */
export function parseJsonText(text: string): { ok: true; json: unknown } | { ok: false; problems: Problem[] } {
  const body = text.charCodeAt(0) === 0xfeff ? text.slice(1) : text;
  try {
    return { ok: true, json: JSON.parse(body) as unknown };
  } catch (e) {
    const located = findJsonSyntaxError(body);
    const message = located
      ? `invalid JSON at line ${located.line}, column ${located.column}: ${located.message}`
      : `invalid JSON: ${(e as Error).message}`;
    return { ok: false, problems: [{ path: JSON_SYNTAX_PATH, message }] };
  }
}

export function parseObjectJson(text: string): ObjectValidationResult {
  const parsed = parseJsonText(text);
  return parsed.ok ? validateObject(parsed.json) : parsed;
}

export function parseIndexJson(text: string): IndexValidationResult {
  const parsed = parseJsonText(text);
  return parsed.ok ? validateIndex(parsed.json) : parsed;
}
