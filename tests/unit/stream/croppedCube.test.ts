// The curator's window of a scan over the budget: the largest centred window that fits, or none.
import { describe, expect, it } from 'vitest';
import { centredWindow } from '../../../src/ui/curator/croppedCube';

describe('centredWindow', () => {
  it('is null when the whole cube fits, and the largest centred square-ish window otherwise', () => {
    expect(centredWindow(100, 80, 10, 100 * 80 * 10 * 4)).toBeNull();
    // 2048 x 3000 x 128 against 512 MiB: 1 Mi pixels, a 1024 x 1024 window in the middle.
    const w = centredWindow(2048, 3000, 128, 512 * 2 ** 20)!;
    expect(w).toEqual({ x0: 512, y0: 988, width: 1024, height: 1024 });
    expect(w.width * w.height * 128 * 4).toBeLessThanOrEqual(512 * 2 ** 20);
    // A narrow scan: the whole width, as many lines as fit.
    const n = centredWindow(100, 100000, 128, 64 * 2 ** 20)!;
    expect(n.width).toBe(100);
    expect(n.height).toBe(Math.floor((64 * 2 ** 20) / (4 * 128) / 100));
    expect(n.y0).toBe(Math.floor((100000 - n.height) / 2));
  });
});
