// The shade search of KsUnmixer in one pass over a pixel's bands (no Saunderson correction). With
// y = K/S(tR) - K/S_substrate (weighted) and K/S(x) = 1/2x - 1 + x/2, each band's residual is
// y_b(t) = U_b / t + V_b t + C_b (U = w / 2R, V = w R / 2, C = -w (1 + K/S_substrate)), so E^T y(t),
// E^T y'(t) and y.y, y.y', y'.y' at any t come from E^T U, E^T V, E^T C and six dot products:
// every step of the Gauss-Newton search costs O(dyes) instead of a pass over the bands. Exact where
// no band clips at t (t R inside (MIN_REFLECTANCE, 1], where KsUnmixer holds K/S at the limit); the
// caller takes a band pass elsewhere.
import { MIN_REFLECTANCE } from './kubelkaMunk';

/** The weighted unit K/S as KsUnmixer keeps it: band-major, padded to groups of 4 dyes per band. */
export interface BandBasis {
  k: number;
  bands: number;
  groups: number;
  /** wide[band * groups * 4 + i]: dye i's weighted unit K/S on the band (zeros past k). */
  wide: Float64Array;
  weights: Float64Array;
  substrateKs: Float64Array;
}

/** out[from .. from + 4) = the four sums, as far as the basis goes. */
export function storeSums(out: Float64Array, from: number, k: number, s0: number, s1: number, s2: number, s3: number): void {
  if (from < k) out[from] = s0;
  if (from + 1 < k) out[from + 1] = s1;
  if (from + 2 < k) out[from + 2] = s2;
  if (from + 3 < k) out[from + 3] = s3;
}

/** out[4 ..) = E^T v for the dyes past the first four, a pass over the per-band values per group. */
export function furtherGroupSums(basis: BandBasis, v: Float64Array, out: Float64Array): void {
  const { wide, groups, bands, k } = basis;
  const stride = groups * 4;
  for (let g = 1; g < groups; g++) {
    let s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    for (let band = 0; band < bands; band++) {
      const o = band * stride + g * 4;
      const x = v[band];
      s0 += wide[o] * x;
      s1 += wide[o + 1] * x;
      s2 += wide[o + 2] * x;
      s3 += wide[o + 3] * x;
    }
    storeSums(out, g * 4, k, s0, s1, s2, s3);
  }
}

export class KsShadeSums {
  /** y.y, y.y' and y'.y' at the last t asked for (at). */
  yy = 0;
  yd = 0;
  dd = 0;
  /** 1 / the pixel's brightest band: above it a band clips. */
  tUnclipped = Infinity;
  private readonly basis: BandBasis;
  private readonly eu: Float64Array;
  private readonly ev: Float64Array;
  private readonly ec: Float64Array;
  private readonly cc: number;
  private readonly us: Float64Array;
  private readonly vs: Float64Array;
  private uu = 0;
  private vv = 0;
  private uv = 0;
  private uc = 0;
  private vc = 0;
  /** Where no band clips: [tLow, tHigh] (empty when a band is at or below 0). */
  private tLow = Infinity;
  private tHigh = -Infinity;

  constructor(basis: BandBasis) {
    this.basis = basis;
    const { k, bands, groups, wide, weights, substrateKs } = basis;
    this.eu = new Float64Array(k);
    this.ev = new Float64Array(k);
    this.ec = new Float64Array(k);
    this.us = new Float64Array(bands);
    this.vs = new Float64Array(bands);
    let cc = 0;
    for (let band = 0; band < bands; band++) {
      const cb = -weights[band] * (1 + substrateKs[band]);
      cc += cb * cb;
      for (let i = 0; i < k; i++) this.ec[i] += wide[band * groups * 4 + i] * cb;
    }
    this.cc = cc;
  }

  /**
   * The pass over the pixel's bands: the sums, the t range where none clips, and (returned) the
   * brightness bound's largest observed x inverseBrightest over bands above 2 %.
   */
  scan(data: ArrayLike<number>, offset: number, inverseBrightest: Float64Array): number {
    const { bands, groups, wide, weights, substrateKs: sub } = this.basis;
    const stride = groups * 4;
    const keep = groups > 1;
    const { us, vs } = this;
    let worst = 0;
    let u0 = 0, u1 = 0, u2 = 0, u3 = 0;
    let v0 = 0, v1 = 0, v2 = 0, v3 = 0;
    let uu = 0, vv = 0, uv = 0, uc = 0, vc = 0;
    let rMin = Infinity;
    let rMax = 0;
    for (let band = 0; band < bands; band++) {
      const r = data[offset + band];
      if (r > 0.02) {
        const v = r * inverseBrightest[band];
        if (v > worst) worst = v;
      }
      if (r < rMin) rMin = r;
      if (r > rMax) rMax = r;
      const w = weights[band];
      const u = (0.5 * w) / r;
      const vb = 0.5 * w * r;
      const cb = -w * (1 + sub[band]);
      uu += u * u;
      vv += vb * vb;
      uv += u * vb;
      uc += u * cb;
      vc += vb * cb;
      const o = band * stride;
      const e0 = wide[o];
      const e1 = wide[o + 1];
      const e2 = wide[o + 2];
      const e3 = wide[o + 3];
      u0 += e0 * u;
      u1 += e1 * u;
      u2 += e2 * u;
      u3 += e3 * u;
      v0 += e0 * vb;
      v1 += e1 * vb;
      v2 += e2 * vb;
      v3 += e3 * vb;
      if (keep) {
        us[band] = u;
        vs[band] = vb;
      }
    }
    this.uu = uu;
    this.vv = vv;
    this.uv = uv;
    this.uc = uc;
    this.vc = vc;
    const k = this.basis.k;
    storeSums(this.eu, 0, k, u0, u1, u2, u3);
    storeSums(this.ev, 0, k, v0, v1, v2, v3);
    if (keep) {
      furtherGroupSums(this.basis, us, this.eu);
      furtherGroupSums(this.basis, vs, this.ev);
    }
    this.tUnclipped = rMax > 0 ? 1 / rMax : Infinity;
    // Every band inside (MIN_REFLECTANCE, 1] at t: t >= MIN / rMin and t <= 1 / rMax.
    if (rMin > 0 && Number.isFinite(uu)) {
      this.tLow = MIN_REFLECTANCE / rMin;
      this.tHigh = 1 / rMax;
    } else {
      this.tLow = Infinity;
      this.tHigh = -Infinity;
    }
    return worst;
  }

  /** Whether at(t) is exact: no band of the scanned pixel clips at t. */
  covers(t: number): boolean {
    return t >= this.tLow && t <= this.tHigh;
  }

  /** b = E^T y(t), bd = E^T y'(t) and yy, yd, dd, from the sums (y' = -U/t^2 + V). */
  at(t: number, b: Float64Array, bd: Float64Array): void {
    const it = 1 / t;
    const it2 = it * it;
    const { eu, ev, ec, uu, vv, uv, uc, vc } = this;
    for (let i = 0; i < this.basis.k; i++) {
      b[i] = eu[i] * it + ev[i] * t + ec[i];
      bd[i] = -eu[i] * it2 + ev[i];
    }
    this.yy = uu * it2 + vv * t * t + this.cc + 2 * uv + 2 * uc * it + 2 * vc * t;
    this.yd = -uu * it2 * it + vv * t - uc * it2 + vc;
    this.dd = uu * it2 * it2 - 2 * uv * it2 + vv;
  }
}
