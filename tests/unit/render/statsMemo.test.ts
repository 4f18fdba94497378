import { describe, expect, it } from 'vitest';
import { createHash } from 'node:crypto';
import { digestOf, recallStats, rememberStats, statsKey, type AtlasStats } from '../../../src/render/statsMemo';

const stats = (l: number): AtlasStats => ({
  captured: [{ count: 0, meanLab: [0, 0, 0], sdLab: [0, 0, 0] }, { count: 10, meanLab: [l, 1, 2], sdLab: [3, 4, 5] }],
  balanced: [{ count: 0, meanLab: [0, 0, 0], sdLab: [0, 0, 0] }, { count: 10, meanLab: [l + 1, 1, 2], sdLab: [3, 4, 5] }],
});
const WB = [1, 0, 0, 0, 1, 0, 0, 0, 1];

describe('region statistics memo', () => {
  it('digests bytes with SHA-256 (same as node:crypto)', async () => {
    const bytes = new Uint8Array([1, 2, 3, 250]);
    expect(await digestOf(bytes)).toBe(createHash('sha256').update(bytes).digest('hex'));
  });

  it('recalls exactly what was remembered, as copies, and only for the same files, balance and region count', () => {
    const key = statsKey('a1', 'b1', WB, 1);
    rememberStats(key, stats(50));
    const hit = recallStats(key)!;
    expect(hit).toEqual(stats(50));
    hit.balanced[1].meanLab[0] = -1; // the caller's copy
    expect(recallStats(key)!.balanced[1].meanLab[0]).toBe(51);
    expect(recallStats(statsKey('a1', 'b2', WB, 1))).toBeNull();
    expect(recallStats(statsKey('a1', 'b1', [0.9, 0, 0, 0, 1, 0, 0, 0, 1], 1))).toBeNull();
    expect(recallStats(statsKey('a1', 'b1', WB, 2))).toBeNull();
  });

  it('never remembers without both digests (labels segmented on load, or no Web Crypto)', () => {
    expect(statsKey(null, 'b', WB, 1)).toBeNull();
    expect(statsKey('a', null, WB, 1)).toBeNull();
    rememberStats(null, stats(1));
    expect(recallStats(null)).toBeNull();
  });

  it('keeps the 8 most recently used', () => {
    for (let i = 0; i < 8; i++) rememberStats(statsKey(`x${i}`, 'y', WB, 1), stats(i));
    recallStats(statsKey('x0', 'y', WB, 1)); // x0 becomes the most recent
    rememberStats(statsKey('x8', 'y', WB, 1), stats(8));
    expect(recallStats(statsKey('x0', 'y', WB, 1))).not.toBeNull();
    expect(recallStats(statsKey('x1', 'y', WB, 1))).toBeNull();
    expect(recallStats(statsKey('x8', 'y', WB, 1))!.captured[1].meanLab[0]).toBe(8);
  });
});
