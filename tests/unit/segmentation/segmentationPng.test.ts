// The label-ids segmentation PNG: round trip, accepted grey variants, refusals with named problems.
import { decode, encode } from 'fast-png';
import { describe, expect, it } from 'vitest';
import { decodeSegmentationPng, encodeSegmentationPng, SegmentationPngError } from '../../../src/segmentation';

function problemOf(f: () => unknown): string {
  try { f(); } catch (e) { if (e instanceof SegmentationPngError) return e.problem; throw e; }
  return 'no error';
}

describe('segmentation PNG (label-ids)', () => {
  it('round-trips every label value 0..255 exactly', () => {
    const w = 37, h = 11;
    const labels = new Uint8Array(w * h).map((_, i) => (i * 7) % 256);
    const bytes = encodeSegmentationPng(labels, w, h);
    const png = decode(bytes);
    expect([png.depth, png.channels, png.width, png.height]).toEqual([8, 1, w, h]); // 8-bit grey on disk
    const back = decodeSegmentationPng(bytes);
    expect([back.width, back.height]).toEqual([w, h]);
    expect(back.labels).toEqual(labels);
  });

  it('accepts RGB(A) and grey+alpha files whose colour channels are equal', () => {
    const labels = new Uint8Array([0, 1, 2, 3, 200, 255]);
    const rgba = new Uint8Array(labels.length * 4);
    labels.forEach((l, i) => rgba.set([l, l, l, i === 0 ? 0 : 255], 4 * i));
    expect(decodeSegmentationPng(encode({ width: 3, height: 2, data: rgba, channels: 4, depth: 8 })).labels).toEqual(labels);
    const rgb = new Uint8Array(labels.length * 3);
    labels.forEach((l, i) => rgb.set([l, l, l], 3 * i));
    expect(decodeSegmentationPng(encode({ width: 3, height: 2, data: rgb, channels: 3, depth: 8 })).labels).toEqual(labels);
    const ga = new Uint8Array(labels.length * 2);
    labels.forEach((l, i) => ga.set([l, 255], 2 * i));
    expect(decodeSegmentationPng(encode({ width: 3, height: 2, data: ga, channels: 2, depth: 8 })).labels).toEqual(labels);
  });

  it('refuses coloured RGB naming the texel, 16-bit files, non-PNG and truncated data', () => {
    const rgb = new Uint8Array([1, 1, 1, 2, 3, 2]);
    const bytes = encode({ width: 2, height: 1, data: rgb, channels: 3, depth: 8 });
    expect(problemOf(() => decodeSegmentationPng(bytes))).toBe('not-grey');
    expect(() => decodeSegmentationPng(bytes)).toThrow(/texel \(1, 0\)/);
    const sixteen = encode({ width: 2, height: 1, data: new Uint16Array([1, 2]), channels: 1, depth: 16 });
    expect(problemOf(() => decodeSegmentationPng(sixteen))).toBe('bit-depth');
    expect(problemOf(() => decodeSegmentationPng(new TextEncoder().encode('GIF89a not a png')))).toBe('not-png');
    const good = encodeSegmentationPng(new Uint8Array(64).fill(3), 8, 8);
    expect(problemOf(() => decodeSegmentationPng(good.subarray(0, 40)))).toBe('corrupt');
  });

  it('refuses to encode labels that do not fill the size', () => {
    expect(problemOf(() => encodeSegmentationPng(new Uint8Array(5), 2, 2))).toBe('size');
    expect(problemOf(() => encodeSegmentationPng(new Uint8Array(0), 0, 0))).toBe('size');
  });
});
