// Linear remixing: a reflectance cube from abundances and (e.g. aged) endmember spectra,
// r_p = sum_j a_pj e_j, the forward model that unmixing inverts.

export function remix(
  abundances: ArrayLike<number>,
  k: number,
  endmembers: readonly ArrayLike<number>[],
  bands: number,
): Float32Array {
  if (endmembers.length !== k) throw new Error(`remix got ${endmembers.length} endmembers for k = ${k}`);
  if (abundances.length % k !== 0) throw new Error(`${abundances.length} abundances are not a multiple of k = ${k}`);
  endmembers.forEach((e, j) => {
    if (e.length !== bands) throw new Error(`endmember ${j} has ${e.length} values, expected ${bands} bands`);
  });
  // Band-major copy so the inner loop reads one contiguous row per band.
  const matrix = new Float64Array(bands * k);
  for (let j = 0; j < k; j++) for (let b = 0; b < bands; b++) matrix[b * k + j] = endmembers[j][b];
  const pixels = abundances.length / k;
  const out = new Float32Array(pixels * bands);
  for (let p = 0; p < pixels; p++) {
    const a = p * k;
    const o = p * bands;
    for (let b = 0; b < bands; b++) {
      let s = 0;
      const m = b * k;
      for (let j = 0; j < k; j++) s += abundances[a + j] * matrix[m + j];
      out[o + b] = s;
    }
  }
  return out;
}
