import { describe, expect, it } from 'vitest';
import { resolveIncludes } from '../../../src/render/material/includeResolver';

describe('resolveIncludes', () => {
  it('joins chunks recursively, in place', () => {
    const out = resolveIncludes('A\n#include <b>\nZ', { b: 'B1\n#include <c>\nB2', c: 'C' });
    expect(out).toBe('A\nB1\nC\nB2\nZ');
  });

  it('pastes a chunk included twice only once (its functions would be redefined)', () => {
    const out = resolveIncludes('#include <x>\n#include <y>', { x: '#include <common>\nX', y: '#include <common>\nY', common: 'float k;' });
    expect(out.match(/float k;/g)).toHaveLength(1);
    expect(out).toContain('X');
    expect(out).toContain('Y');
  });

  it('names an unknown chunk and who included it', () => {
    expect(() => resolveIncludes('#include <a>', { a: '#include <missing>' })).toThrow(/unknown shader chunk <missing> \(included from <a>\)/);
    expect(() => resolveIncludes('#include <nope>', {})).toThrow(/<nope>/);
  });

  it('names a cycle', () => {
    expect(() => resolveIncludes('#include <a>', { a: '#include <b>', b: '#include <a>' })).toThrow(/cycle <a> -> <b> -> <a>/);
  });

  it('leaves other preprocessor lines alone and ignores an include inside a comment mid-line', () => {
    const src = '#define X 1\n// see #include <none>\n#ifdef X\n#endif';
    expect(resolveIncludes(src, {})).toBe(src);
  });

  it('does not treat inherited object keys as chunks', () => {
    expect(() => resolveIncludes('#include <toString>', {})).toThrow(/unknown shader chunk <toString>/);
  });
});
