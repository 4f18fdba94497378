// JSON text to validation result: syntax errors are one problem with line and column (computed
// here by counting independently), valid text goes on to validateObject; formatProblems renders text.

import { describe, expect, it } from 'vitest';
import { findJsonSyntaxError, formatProblems, parseObjectJson } from '../../../src/dataset';
import { mulberry32 } from '../../support/prng';
import { readFixture } from './manifestFixtures';

/** Line and column of `offset` in `text`, counted by splitting lines. */
function positionOf(text: string, offset: number): { line: number; column: number } {
  const before = text.slice(0, offset).split('\n');
  return { line: before.length, column: before[before.length - 1].length + 1 };
}

describe('parseObjectJson', () => {
  it('accepts the fixture text, with a byte-order mark too', () => {
    expect(parseObjectJson(readFixture('example.json')).ok).toBe(true);
    expect(parseObjectJson(`\uFEFF${readFixture('minimal.json')}`).ok).toBe(true);
  });

  it.each([
    ['trailing comma', '{\n  "format": "fadeatlas/1",\n  "id": "x",\n@}', '}', 'trailing comma'],
    ['missing comma', '{\n  "format": "fadeatlas/1"\n  @"id": "x"\n}', '"id"', 'expected "," or "}"'],
    ['single quotes', '{\n  @\'id\': 1 }', "'id'", 'double quotes'],
    ['unclosed string', '{ "id": @"abc }', '"abc', 'not closed'],
    ['bare word', '{ "id": @kimono }', 'kimono', 'expected a value'],
    ['NaN literal', '{ "model": { "metresPerUnit": @NaN } }', 'NaN', 'NaN and Infinity'],
    ['leading zero', '{ "n": @01 }', '01', 'malformed number'],
    ['comment', '{\n  @// note\n  "id": 1 }', '// note', 'property name'],
    ['garbage after', '{ "id": 1 } @x', 'x', 'after the end'],
  ])('%s: reported at its line and column', (_, marked, marker, reason) => {
    const at = marked.indexOf('@');
    const text = marked.replace('@', '');
    // The error sits where the @ marker was.
    expect(text.slice(at).startsWith(marker)).toBe(true);
    const expected = positionOf(text, at);
    const r = parseObjectJson(text);
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.problems).toHaveLength(1);
    expect(r.problems[0].path).toBe('(root)');
    expect(r.problems[0].message).toContain(`line ${expected.line}, column ${expected.column}`);
    expect(r.problems[0].message).toContain(reason);
  });

  it('reports empty and truncated text', () => {
    const empty = parseObjectJson('   ');
    expect(!empty.ok && empty.problems[0].message).toContain('empty');
    const cut = readFixture('example.json').slice(0, 500);
    const r = parseObjectJson(cut);
    expect(!r.ok && r.problems[0].message).toMatch(/^invalid JSON at line \d+, column \d+: /);
  });

  it('finds a syntax error exactly when JSON.parse fails (3,000 seeded corruptions)', () => {
    const random = mulberry32(31337);
    const source = readFixture('example.json');
    const noise = ['{', '}', '[', ']', ',', ':', '"', '\\', '-', '0', 'e', '.', ' ', 'x', '\n', 'tru', 'nul', '\u0001'];
    for (let n = 0; n < 3000; n++) {
      let text = source;
      const edits = 1 + Math.floor(random() * 3);
      for (let k = 0; k < edits; k++) {
        const at = Math.floor(random() * text.length);
        const roll = random();
        if (roll < 0.4) text = text.slice(0, at) + text.slice(at + 1);
        else if (roll < 0.8) text = text.slice(0, at) + noise[Math.floor(random() * noise.length)] + text.slice(at);
        else text = text.slice(0, at);
      }
      let parses = true;
      try {
        JSON.parse(text);
      } catch {
        parses = false;
      }
      expect(findJsonSyntaxError(text) === null, JSON.stringify(text.slice(0, 80))).toBe(parses);
    }
  });

  it('passes parsed JSON to the validator, so semantic problems come back too', () => {
    const r = parseObjectJson('{ "format": "fadeatlas/1", "id": "x", "title": "t", "model": { "gltf": "../m.glb", "metresPerUnit": 1, "atlas": { "path": "a.png", "widthPx": 1, "heightPx": 1 } } }');
    expect(!r.ok && r.problems.map((p) => p.path)).toEqual(['model.gltf']);
  });
});

describe('formatProblems', () => {
  it('writes one "path: message" line per problem, and caps very long lists', () => {
    expect(formatProblems([{ path: 'a.b', message: 'is wrong' }, { path: 'c[0]', message: 'too big' }])).toBe('a.b: is wrong\nc[0]: too big');
    const many = Array.from({ length: 60 }, (_, i) => ({ path: `p${i}`, message: 'm' }));
    const lines = formatProblems(many).split('\n');
    expect(lines).toHaveLength(51);
    expect(lines[50]).toBe('... and 10 more problems');
    expect(formatProblems([])).toBe('');
  });
});
