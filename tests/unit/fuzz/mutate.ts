// Deterministic text mutators for the fuzz tests: a seeded PRNG (mulberry32, independent of the
// code under test) and edits that mimic real damage — truncation, lost or doubled lines, swapped
// cells, stray characters, out-of-range numbers — so every run replays the same cases.

export { mulberry32, type Rng } from '../../support/prng';
import type { Rng } from '../../support/prng';

export const pick = <T>(rng: Rng, items: readonly T[]): T => items[Math.floor(rng() * items.length)];
export const intBelow = (rng: Rng, n: number): number => Math.floor(rng() * n);

/** Numbers that break parsers: huge, negative, fractional, non-finite spellings, odd syntax. */
export const NASTY_NUMBERS = [
  '0', '-1', '1.5', '1e400', '-1e400', 'NaN', 'nan', 'Infinity', '-Infinity', '9007199254740993',
  '4294967297', '2147483648', '1e9', '0x10', '1,5', '', ' ', '+', '-', '.', '1..2', '١', '1e', 'e5',
  '00012', '1_000', '\u00a0', 'null', 'true', '{', '}', ';',
];

const STRAY = ['=', '{', '}', ',', ';', '\n', '\r', '\t', '"', '\uFEFF', '\0', '#', 'é', ' ', '\\', '\u2028'];

/** One random character-level edit. */
export function mutateChars(rng: Rng, text: string): string {
  if (text.length === 0) return pick(rng, STRAY);
  const i = intBelow(rng, text.length);
  switch (intBelow(rng, 6)) {
    case 0: // delete a run
      return text.slice(0, i) + text.slice(i + 1 + intBelow(rng, 8));
    case 1: // insert a stray character
      return text.slice(0, i) + pick(rng, STRAY) + text.slice(i);
    case 2: // replace a character
      return text.slice(0, i) + pick(rng, STRAY) + text.slice(i + 1);
    case 3: // truncate
      return text.slice(0, i);
    case 4: // duplicate a run
      return text.slice(0, i) + text.slice(i, i + 1 + intBelow(rng, 20)) + text.slice(i);
    default: // flip a digit
      return text.slice(0, i) + String(intBelow(rng, 10)) + text.slice(i + 1);
  }
}

/** One random line-level edit. */
export function mutateLines(rng: Rng, text: string): string {
  const lines = text.split('\n');
  const i = intBelow(rng, lines.length);
  switch (intBelow(rng, 5)) {
    case 0:
      lines.splice(i, 1);
      break;
    case 1:
      lines.splice(i, 0, lines[intBelow(rng, lines.length)]);
      break;
    case 2: {
      const j = intBelow(rng, lines.length);
      [lines[i], lines[j]] = [lines[j], lines[i]];
      break;
    }
    case 3:
      lines[i] = lines[i].toUpperCase();
      break;
    default:
      lines.splice(i, 0, pick(rng, ['', ';', '=', 'key', '{', '}', 'x = {1, 2', ' = 3']));
  }
  return lines.join(rng() < 0.1 ? '\r\n' : '\n');
}

/** Replaces one number in the text with a nasty one. */
export function mutateNumber(rng: Rng, text: string): string {
  const matches = [...text.matchAll(/-?\d+(\.\d+)?/g)];
  if (matches.length === 0) return text;
  const m = pick(rng, matches);
  const at = m.index ?? 0;
  return text.slice(0, at) + pick(rng, NASTY_NUMBERS) + text.slice(at + m[0].length);
}
