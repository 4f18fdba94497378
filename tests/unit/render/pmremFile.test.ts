// Issue 16: the gallery environment's file format (src/render/pmremFile.ts): what the bake tool
// writes reads back bit for bit, a damaged file is named as such, and the shipped file is a
// plausible room (finite, non-negative radiance, brighter overhead, blurrier down the chain).
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { DataUtils } from 'three';
import { decodePmrem, encodePmrem, gunzip, pmremLevelCount, PMREM_MAGIC, PmremFileError, type PmremTexels } from '../../../src/render/pmremFile';

function randomTexels(size: number, seed: number): PmremTexels {
  let x = seed;
  const next = (): number => ((x = (x * 1103515245 + 12345) >>> 0) / 2 ** 32);
  const faces: Uint16Array[][] = [];
  for (let l = 0; l < pmremLevelCount(size); l++) {
    const s = size >> l;
    faces.push(Array.from({ length: 6 }, () => {
      const a = new Uint16Array(s * s * 4);
      for (let t = 0; t < s * s; t++) {
        for (let c = 0; c < 3; c++) a[t * 4 + c] = DataUtils.toHalfFloat(next() * 8);
        a[t * 4 + 3] = DataUtils.toHalfFloat(1);
      }
      return a;
    }));
  }
  return { size, faces };
}

describe('PMREM file', () => {
  it('reads back what it wrote, through gzip, bit for bit', async () => {
    const texels = randomTexels(32, 7);
    expect(texels.faces.length).toBe(3); // 32, 16, 8 px
    const file = gzipSync(encodePmrem(texels));
    const back = decodePmrem(await gunzip(file));
    expect(back.size).toBe(32);
    expect(back.faces.map((l) => l.map((f) => f.length))).toEqual(texels.faces.map((l) => l.map((f) => f.length)));
    back.faces.forEach((level, l) => level.forEach((face, f) => expect(Array.from(face)).toEqual(Array.from(texels.faces[l][f]))));
  });

  it('names what is wrong with a file that is not one', async () => {
    const good = encodePmrem(randomTexels(16, 3));
    const err = (bytes: Uint8Array): string => {
      try {
        decodePmrem(bytes);
        return 'read';
      } catch (e) {
        expect(e).toBeInstanceOf(PmremFileError);
        return (e as Error).message;
      }
    };
    expect(err(good.subarray(0, 10))).toMatch(/10 bytes, shorter than the 20-byte header/);
    const otherMagic = good.slice();
    otherMagic[0] = 'X'.charCodeAt(0);
    expect(err(otherMagic)).toMatch(new RegExp(`not ${PMREM_MAGIC}`));
    expect(err(good.subarray(0, good.length - 2))).toMatch(/bytes, not the \d+ of 2 levels of 16 px faces/);
    const badSize = good.slice();
    new DataView(badSize.buffer).setUint32(8, 24, true);
    expect(err(badSize)).toMatch(/face size 24 is not a power of two/);
    const badLevels = good.slice();
    new DataView(badLevels.buffer).setUint32(12, 5, true);
    expect(err(badLevels)).toMatch(/5 levels for 16 px faces, not 2/);
    await expect(gunzip(new TextEncoder().encode('plain text'))).rejects.toThrow(/not a gzip stream/);
    expect(() => encodePmrem({ size: 16, faces: [[]] })).toThrow(/has 2 levels, not 1/);
  });

  it('the shipped room is a plausible prefiltered room', async () => {
    const bytes = readFileSync(resolve(import.meta.dirname, '../../../src/render/assets/galleryRoom128.pmrem'));
    const { size, faces } = decodePmrem(await gunzip(new Uint8Array(bytes)));
    expect(size).toBe(128);
    expect(faces.length).toBe(5);
    const stats = faces.map((level) => {
      let max = 0, sum = 0, n = 0, bad = 0;
      const faceMeans = level.map((face) => {
        let s = 0;
        for (let t = 0; t < face.length; t += 4) {
          for (let c = 0; c < 3; c++) {
            const v = DataUtils.fromHalfFloat(face[t + c]);
            if (!Number.isFinite(v) || v < 0) bad++;
            max = Math.max(max, v);
            s += v;
          }
          expect(DataUtils.fromHalfFloat(face[t + 3])).toBe(1);
        }
        sum += s;
        n += face.length / 4 * 3;
        return s / (face.length / 4 * 3);
      });
      return { max, mean: sum / n, bad, faceMeans };
    });
    for (const s of stats) expect(s.bad).toBe(0);
    // The ceiling (+y, face 2) holds the room's light panels: brighter than the floor (-y, face 3).
    expect(stats[0].faceMeans[2]).toBeGreaterThan(1.1 * stats[0].faceMeans[3]);
    // Prefiltering spreads the panels: the peak falls down the chain while the mean stays of its order.
    for (let l = 1; l < stats.length; l++) expect(stats[l].max).toBeLessThanOrEqual(stats[l - 1].max * 1.001);
    expect(stats[4].max).toBeLessThan(0.5 * stats[0].max);
    expect(stats[4].mean / stats[0].mean).toBeGreaterThan(0.5);
    expect(stats[4].mean / stats[0].mean).toBeLessThan(2);
  });
});
