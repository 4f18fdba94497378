// Tiling a mockup at its physical size in atlas UV space: the repeat that makes one swatch
// (sizeMm) span as many atlas UV units as the swatch's size on the real object.
// Chosen over triplanar mapping because the anisotropy axis and the weave must follow the UV
// tangent (the cloth's warp in the atlas), which triplanar projection would break at every blend.

/**
 * [repeatU, repeatV] for uv_mockup = uv_atlas * repeat. Per triangle, the Jacobian of position with
 * respect to UV gives the metres per UV unit along u and along v; these are averaged weighted by
 * UV area, so an atlas whose charts share one texel density (as photogrammetry atlases do) gets
 * its exact scale, and u and v may differ (non-square atlases). Pass the indices of one region
 * or chart to tile it by its own density; `indices` null means non-indexed triangles.
 */
export function uvRepeatForPhysicalSize(
  positions: ArrayLike<number>,
  uvs: ArrayLike<number>,
  indices: ArrayLike<number> | null,
  metresPerUnit: number,
  sizeMm: readonly [number, number],
): [number, number] {
  const triangles = indices ? indices.length / 3 : positions.length / 9;
  let weight = 0, metresPerU = 0, metresPerV = 0;
  for (let t = 0; t < triangles; t++) {
    const i0 = indices ? indices[t * 3] : t * 3;
    const i1 = indices ? indices[t * 3 + 1] : t * 3 + 1;
    const i2 = indices ? indices[t * 3 + 2] : t * 3 + 2;
    const du1 = uvs[i1 * 2] - uvs[i0 * 2], dv1 = uvs[i1 * 2 + 1] - uvs[i0 * 2 + 1];
    const du2 = uvs[i2 * 2] - uvs[i0 * 2], dv2 = uvs[i2 * 2 + 1] - uvs[i0 * 2 + 1];
    const det = du1 * dv2 - du2 * dv1;
    if (Math.abs(det) < 1e-20) continue;
    let dpduLen2 = 0, dpdvLen2 = 0;
    for (let c = 0; c < 3; c++) {
      const e1 = positions[i1 * 3 + c] - positions[i0 * 3 + c];
      const e2 = positions[i2 * 3 + c] - positions[i0 * 3 + c];
      const dpdu = (e1 * dv2 - e2 * dv1) / det;
      const dpdv = (e2 * du1 - e1 * du2) / det;
      dpduLen2 += dpdu * dpdu;
      dpdvLen2 += dpdv * dpdv;
    }
    const w = Math.abs(det) / 2;
    weight += w;
    metresPerU += w * Math.sqrt(dpduLen2);
    metresPerV += w * Math.sqrt(dpdvLen2);
  }
  if (!(weight > 0)) throw new RangeError('uvRepeatForPhysicalSize: the triangles have no UV area');
  if (!(sizeMm[0] > 0 && sizeMm[1] > 0)) throw new RangeError(`uvRepeatForPhysicalSize: sizeMm must be positive, got ${sizeMm.join(' x ')}`);
  const uMetres = (metresPerU / weight) * metresPerUnit;
  const vMetres = (metresPerV / weight) * metresPerUnit;
  return [uMetres / (sizeMm[0] / 1000), vMetres / (sizeMm[1] / 1000)];
}
