// N-FINDR: Winter 1999, "N-FINDR: an algorithm for fast autonomous spectral end-member
// determination in hyperspectral data", Proc. SPIE 3753. Projects the spectra onto the k - 1
// leading principal axes and swaps pixels into a k-vertex simplex while its volume grows.
// The volume with vertex j replaced by pixel y is linear in [1; y] (cofactor expansion along
// that column), so each sweep costs k x k per pixel, not a determinant per pixel.
import { Matrix, determinant } from 'ml-matrix';
import { cubeStatistics, leadingEigenvectors } from './cubeStatistics';
import type { EndmemberExtraction } from './endmemberExtraction';
import type { HyperCube } from './hyperCube';
import { seededRandom } from './seededRandom';

export interface NfindrOptions {
  seed?: number;
  /** Upper bound on full sweeps over the pixels; default 10 (it usually settles in 2-4). */
  maxSweeps?: number;
  subspaceSamples?: number;
}

/** Cofactors of column j of the k x k matrix M (row-major): det(M) = sum_i c_i M[i][j]. */
function columnCofactors(M: Float64Array, k: number, j: number, out: Float64Array): void {
  if (k === 1) {
    out[0] = 1;
    return;
  }
  const minor = new Matrix(k - 1, k - 1);
  for (let i = 0; i < k; i++) {
    for (let r = 0, mr = 0; r < k; r++) {
      if (r === i) continue;
      for (let c = 0, mc = 0; c < k; c++) {
        if (c === j) continue;
        minor.set(mr, mc++, M[r * k + c]);
      }
      mr++;
    }
    out[i] = ((i + j) % 2 === 0 ? 1 : -1) * determinant(minor);
  }
}

export function nfindr(cube: HyperCube, k: number, options: NfindrOptions = {}): EndmemberExtraction {
  const { bands, data } = cube;
  const pixels = cube.width * cube.height;
  if (!Number.isInteger(k) || k < 2) throw new Error(`nfindr needs at least 2 endmembers, got ${k}`);
  if (k - 1 > bands) throw new Error(`nfindr cannot find ${k} endmembers in ${bands} bands`);
  if (k > pixels) throw new Error(`nfindr cannot find ${k} endmembers among ${pixels} pixels`);
  const random = seededRandom(options.seed ?? 1);
  const stats = cubeStatistics(cube, options.subspaceSamples ?? 65536);
  const axes = leadingEigenvectors(stats.covariance, k - 1);

  // z_p = [1; projections of the centred spectrum], so the simplex volume is |det([z...])|.
  const z = new Float64Array(pixels * k);
  for (let p = 0; p < pixels; p++) {
    const o = p * bands;
    z[p * k] = 1;
    for (let d = 0; d < k - 1; d++) {
      const u = axes[d];
      let s = 0;
      for (let i = 0; i < bands; i++) s += u[i] * (data[o + i] - stats.mean[i]);
      z[p * k + d + 1] = s;
    }
  }

  const chosen: number[] = [];
  while (chosen.length < k) {
    const p = Math.floor(random() * pixels);
    if (!chosen.includes(p)) chosen.push(p);
  }
  const M = new Float64Array(k * k); // column j = z of chosen[j]
  const setColumn = (j: number, p: number) => {
    for (let r = 0; r < k; r++) M[r * k + j] = z[p * k + r];
  };
  chosen.forEach((p, j) => setColumn(j, p));

  const cofactors = new Float64Array(k);
  const maxSweeps = options.maxSweeps ?? 10;
  for (let sweep = 0; sweep < maxSweeps; sweep++) {
    let changed = false;
    for (let j = 0; j < k; j++) {
      columnCofactors(M, k, j, cofactors);
      let current = 0;
      for (let r = 0; r < k; r++) current += cofactors[r] * M[r * k + j];
      let bestVolume = Math.abs(current);
      let best = chosen[j];
      for (let p = 0; p < pixels; p++) {
        let v = 0;
        for (let r = 0; r < k; r++) v += cofactors[r] * z[p * k + r];
        v = Math.abs(v);
        // Strictly larger by a relative margin so rounding cannot make it cycle.
        if (v > bestVolume * (1 + 1e-12) + 1e-300) {
          bestVolume = v;
          best = p;
        }
      }
      if (best !== chosen[j]) {
        chosen[j] = best;
        setColumn(j, best);
        changed = true;
      }
    }
    if (!changed) break;
  }

  const endmembers = chosen.map((p) => Float64Array.from(data.subarray(p * bands, p * bands + bands)));
  return { endmembers, pixelIndices: chosen };
}
