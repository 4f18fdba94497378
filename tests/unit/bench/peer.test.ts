// The peer bench's camera mapping (our camera pose -> model-viewer's orbit attributes) and the rule
// that model-viewer stays a bench-only dependency: nothing under src/ imports it.
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { orbitOf } from '../../../bench/peer.bench';

const parse = (orbit: string): number[] => orbit.split(' ').map((s) => parseFloat(s));

describe('peer bench', () => {
  it('maps a camera pose to model-viewer spherical coordinates about the target', () => {
    const front = orbitOf({ position: [0, 1, 3.4], target: [0, 1, 0], fovDeg: 38 });
    expect(front.target).toBe('0m 1m 0m');
    expect(front.fov).toBe('38deg');
    const [theta, phi, r] = parse(front.orbit);
    expect(theta).toBeCloseTo(0, 9);
    expect(phi).toBeCloseTo(90, 9);
    expect(r).toBeCloseTo(3.4, 9);
    // From +x and above: theta 90 (model-viewer measures theta from +z towards +x), phi from +y.
    const [t2, p2, r2] = parse(orbitOf({ position: [2, 3, 0], target: [0, 1, 0] }).orbit);
    expect(t2).toBeCloseTo(90, 9);
    expect(p2).toBeCloseTo(45, 9);
    expect(r2).toBeCloseTo(Math.hypot(2, 2), 9);
  });

  it('the app never imports model-viewer', () => {
    const src = resolve(import.meta.dirname, '../../../src');
    const walk = (dir: string): string[] =>
      readdirSync(dir).flatMap((f) => (statSync(join(dir, f)).isDirectory() ? walk(join(dir, f)) : [join(dir, f)]));
    // The package's specifier anywhere (an import, a dynamic import, a script src), not the word in
    // prose: the contact shadow's comment names model-viewer as the technique's source.
    const offenders = walk(src).filter((f) => /\.(ts|js|html)$/.test(f) && readFileSync(f, 'utf8').includes('@google/model-viewer'));
    expect(offenders).toEqual([]);
  });
});
