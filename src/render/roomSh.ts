// Issue 18: the gallery room's diffuse light as spherical harmonics (Ramamoorthi and Hanrahan 2001,
// "An Efficient Representation for Irradiance Environment Maps"): nine numbers per channel instead of
// a cube-map lookup per fragment. Pure numbers, no three.js: the shader evaluates the same polynomial.
//
// ROOM_RADIANCE_SH is three.js's RoomEnvironment, rendered by a CubeCamera (64 px faces, float) and
// projected by three.js's own LightProbeGenerator.fromCubeRenderTarget (SphericalHarmonics3
// convention: the radiance's coefficients on the real SH basis with its constants, y-up). The room is
// a fixed procedural scene, so its coefficients are fixed too; tests/e2e/pages/sheen.ts projects it
// again in the page and checks these numbers, and checks the irradiance they give against a direct
// cosine-weighted sum over the cube's texels.

/** The room's radiance, linear RGB, 9 coefficients (order as three.js: L00, L1-1, L10, L11, L2-2, L2-1, L20, L21, L22). */
export const ROOM_RADIANCE_SH: readonly (readonly [number, number, number])[] = Object.freeze([
  [3.71193, 3.71193, 3.71193],
  [1.71827, 1.71827, 1.71827],
  [1.62684, 1.62684, 1.62684],
  [0.287725, 0.287725, 0.287725],
  [0.233846, 0.233846, 0.233846],
  [1.07894, 1.07894, 1.07894],
  [1.26823, 1.26823, 1.26823],
  [-0.340006, -0.340006, -0.340006],
  [-0.628531, -0.628531, -0.628531],
] as const);

/**
 * The nine coefficients k_i (RGB, 27 floats) of E(n) / pi, the radiance a white Lambertian surface
 * reflects, on the monomials 1, y, z, x, xy, yz, z^2, xz, x^2 - y^2 of the unit normal: the band
 * factors of three.js's shGetIrradianceAt (pi, 2 pi / 3, pi / 4 with the basis constants) and the
 * 1 / pi folded in, and the constant part of the z^2 term moved into k_0. `scale` multiplies all
 * (the light's colour x intensity), per channel.
 */
export function shDiffuseCoefficients<T extends Float32Array>(sh: readonly (readonly number[])[], scale: readonly number[] = [1, 1, 1], out: T = new Float32Array(27) as T): T {
  const c1 = (2 * 0.511664) / Math.PI, c2 = (2 * 0.429043) / Math.PI;
  const f = [0.886227 / Math.PI, c1, c1, c1, c2, c2, 0.743125 / Math.PI, c2, 0.429043 / Math.PI];
  for (let ch = 0; ch < 3; ch++) {
    for (let i = 0; i < 9; i++) out[i * 3 + ch] = sh[i][ch] * f[i] * scale[ch];
    out[ch] -= (sh[6][ch] * 0.247708 / Math.PI) * scale[ch];
  }
  return out;
}

/** E(n) / pi from shDiffuseCoefficients, clamped at 0 (SH ringing): the shader's environmentDiffuse. */
export function evalShDiffuse(k: ArrayLike<number>, n: readonly number[], out: number[] = [0, 0, 0]): number[] {
  const [x, y, z] = n;
  const m = [1, y, z, x, x * y, y * z, z * z, x * z, x * x - y * y];
  for (let ch = 0; ch < 3; ch++) {
    let s = 0;
    for (let i = 0; i < 9; i++) s += k[i * 3 + ch] * m[i];
    out[ch] = Math.max(s, 0);
  }
  return out;
}

/**
 * The mean of E(n) / pi (grey, the channels' mean) over the normals a sphere shows a viewer looking
 * along -z from slightly above (+y 0.15), each weighted by its projected area (n . v), as a white
 * diffuser sphere's pixels average it: the room's calibration (galleryEnvironment's ROOM_MEAN_RADIANCE).
 */
export function shMeanRadianceSeen(sh: readonly (readonly number[])[]): number {
  const k = shDiffuseCoefficients(sh);
  const v = [0, 0.15, 1], vl = Math.hypot(...v);
  const vn = v.map((c) => c / vl);
  let sum = 0, weight = 0;
  const n = 96, out = [0, 0, 0];
  for (let i = 0; i < n; i++) {
    const z = -1 + (2 * (i + 0.5)) / n, s = Math.sqrt(1 - z * z);
    for (let j = 0; j < 2 * n; j++) {
      const phi = (Math.PI * (j + 0.5)) / n;
      const d = [s * Math.cos(phi), s * Math.sin(phi), z];
      const w = d[0] * vn[0] + d[1] * vn[1] + d[2] * vn[2];
      if (w <= 0) continue;
      evalShDiffuse(k, d, out);
      sum += w * (out[0] + out[1] + out[2]) / 3;
      weight += w;
    }
  }
  return sum / weight;
}
