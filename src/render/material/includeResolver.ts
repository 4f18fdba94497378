// Joins GLSL chunks named by `#include <name>` lines, recursively, so each shader file stays one
// small BRDF term or family. An unknown chunk or an include cycle is an Error naming it, never a gap.

const INCLUDE = /^[ \t]*#include[ \t]+<([\w./-]+)>[ \t]*$/gm;

/** `source` with every `#include <name>` replaced by chunks[name] (itself resolved); each chunk once. */
export function resolveIncludes(source: string, chunks: Readonly<Record<string, string>>): string {
  const included = new Set<string>();
  const expand = (text: string, stack: readonly string[]): string =>
    text.replace(INCLUDE, (_line, name: string) => {
      if (stack.includes(name)) {
        throw new Error(`resolveIncludes: include cycle ${[...stack, name].map((n) => `<${n}>`).join(' -> ')}`);
      }
      if (!Object.prototype.hasOwnProperty.call(chunks, name)) {
        const from = stack.length ? ` (included from <${stack[stack.length - 1]}>)` : '';
        throw new Error(`resolveIncludes: unknown shader chunk <${name}>${from}`);
      }
      // A chunk is a set of function definitions: pasting it twice would redefine them.
      if (included.has(name)) return `// <${name}> already included`;
      included.add(name);
      return expand(chunks[name], [...stack, name]);
    });
  return expand(source, []);
}
