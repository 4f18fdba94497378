// Shapes of the CIE data tables: every table is sampled on an even wavelength axis (nm) and keeps
// its columns as plain number arrays, which keeps the generated modules small and fast to load.
export interface SampledSpd {
  readonly wavelengthsNm: readonly number[];
  readonly values: readonly number[];
}

export interface CmfTable {
  readonly wavelengthsNm: readonly number[];
  readonly xbar: readonly number[];
  readonly ybar: readonly number[];
  readonly zbar: readonly number[];
}

export interface DaylightBasisTable {
  readonly wavelengthsNm: readonly number[];
  readonly S0: readonly number[];
  readonly S1: readonly number[];
  readonly S2: readonly number[];
}

/** Several SPDs on one shared wavelength axis, keyed by their CIE name. */
export interface SpdSet<Name extends string> {
  readonly wavelengthsNm: readonly number[];
  readonly values: Readonly<Record<Name, readonly number[]>>;
}
