// Per-vertex tangents from UV derivatives (the MikkTSpace idea without its welding rules):
// accumulate each triangle's dP/du, Gram-Schmidt against the normal, and store the handedness
// of dP/dv in w, as glTF's TANGENT attribute expects.

export function computeTangents(positions: Float32Array, normals: Float32Array, uvs: Float32Array, indices: Uint32Array): Float32Array {
  const nv = positions.length / 3;
  const tan = new Float64Array(nv * 3);
  const bit = new Float64Array(nv * 3);
  for (let k = 0; k < indices.length; k += 3) {
    const i0 = indices[k];
    const i1 = indices[k + 1];
    const i2 = indices[k + 2];
    const e1x = positions[i1 * 3] - positions[i0 * 3];
    const e1y = positions[i1 * 3 + 1] - positions[i0 * 3 + 1];
    const e1z = positions[i1 * 3 + 2] - positions[i0 * 3 + 2];
    const e2x = positions[i2 * 3] - positions[i0 * 3];
    const e2y = positions[i2 * 3 + 1] - positions[i0 * 3 + 1];
    const e2z = positions[i2 * 3 + 2] - positions[i0 * 3 + 2];
    const du1 = uvs[i1 * 2] - uvs[i0 * 2];
    const dv1 = uvs[i1 * 2 + 1] - uvs[i0 * 2 + 1];
    const du2 = uvs[i2 * 2] - uvs[i0 * 2];
    const dv2 = uvs[i2 * 2 + 1] - uvs[i0 * 2 + 1];
    const det = du1 * dv2 - du2 * dv1;
    if (det === 0) continue;
    const r = 1 / det;
    const tx = (e1x * dv2 - e2x * dv1) * r;
    const ty = (e1y * dv2 - e2y * dv1) * r;
    const tz = (e1z * dv2 - e2z * dv1) * r;
    const bx = (e2x * du1 - e1x * du2) * r;
    const by = (e2y * du1 - e1y * du2) * r;
    const bz = (e2z * du1 - e1z * du2) * r;
    for (const i of [i0, i1, i2]) {
      tan[i * 3] += tx;
      tan[i * 3 + 1] += ty;
      tan[i * 3 + 2] += tz;
      bit[i * 3] += bx;
      bit[i * 3 + 1] += by;
      bit[i * 3 + 2] += bz;
    }
  }
  const out = new Float32Array(nv * 4);
  for (let i = 0; i < nv; i++) {
    const nx = normals[i * 3];
    const ny = normals[i * 3 + 1];
    const nz = normals[i * 3 + 2];
    let tx = tan[i * 3];
    let ty = tan[i * 3 + 1];
    let tz = tan[i * 3 + 2];
    const d = tx * nx + ty * ny + tz * nz;
    tx -= nx * d;
    ty -= ny * d;
    tz -= nz * d;
    let l = Math.hypot(tx, ty, tz);
    if (l < 1e-12) {
      // Degenerate UVs: any unit vector perpendicular to the normal.
      const useX = Math.abs(nx) < 0.9;
      tx = useX ? 0 : -nz;
      ty = useX ? nz : 0;
      tz = useX ? -ny : nx;
      l = Math.hypot(tx, ty, tz) || 1;
    }
    tx /= l;
    ty /= l;
    tz /= l;
    // Handedness: sign of (n x t) . b.
    const cx = ny * tz - nz * ty;
    const cy = nz * tx - nx * tz;
    const cz = nx * ty - ny * tx;
    const w = cx * bit[i * 3] + cy * bit[i * 3 + 1] + cz * bit[i * 3 + 2] < 0 ? -1 : 1;
    out[i * 4] = tx;
    out[i * 4 + 1] = ty;
    out[i * 4 + 2] = tz;
    out[i * 4 + 3] = w;
  }
  return out;
}
