// Evenly spaced wavelength axis for the CIE data tables, built at load time so the generated
// data modules only carry the measured columns.
export function evenWavelengthsNm(startNm: number, stepNm: number, count: number): readonly number[] {
  const out = new Array<number>(count);
  for (let i = 0; i < count; i++) out[i] = startNm + i * stepNm;
  return out;
}
