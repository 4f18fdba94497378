// Look-up of the tabulated CIE illuminants by their CIE name ('D65', 'A', 'E', 'D50', 'FL2',
// 'LED-B3', …), each as a sampled SPD on its own table's wavelengths.
import { ILLUMINANT_A } from './data/illuminantA';
import { ILLUMINANT_D65 } from './data/illuminantD65';
import { ILLUMINANTS_D, type DSeriesName } from './data/illuminantsD';
import { ILLUMINANTS_FL, type FlIlluminantName } from './data/illuminantsFl';
import { ILLUMINANTS_LED, type LedIlluminantName } from './data/illuminantsLed';
import type { SampledSpd } from './data/spectralTables';
import { evenWavelengthsNm } from './data/evenWavelengthsNm';

export type IlluminantName = 'D65' | 'A' | 'E' | DSeriesName | FlIlluminantName | LedIlluminantName;

/** Equal-energy illuminant E: 100 everywhere (tabulated 300–830 nm at 5 nm). */
export const ILLUMINANT_E: SampledSpd = (() => {
  const wavelengthsNm = evenWavelengthsNm(300, 5, 107);
  return { wavelengthsNm, values: wavelengthsNm.map(() => 100) };
})();

const byName = new Map<string, SampledSpd>([
  ['D65', ILLUMINANT_D65],
  ['A', ILLUMINANT_A],
  ['E', ILLUMINANT_E],
]);
for (const set of [ILLUMINANTS_D, ILLUMINANTS_FL, ILLUMINANTS_LED] as const) {
  for (const [name, values] of Object.entries(set.values) as [string, readonly number[]][]) {
    byName.set(name, { wavelengthsNm: set.wavelengthsNm, values });
  }
}

/** Every name namedIlluminantSpd accepts. */
export const ILLUMINANT_NAMES: readonly IlluminantName[] = Object.freeze([...byName.keys()] as IlluminantName[]);

const byUpperName = new Map<string, IlluminantName>([...byName.keys()].map((n) => [n.toUpperCase(), n as IlluminantName]));

/** The canonical CIE spelling of an illuminant name, matched case-insensitively ('d65' → 'D65'), or undefined. */
export function canonicalIlluminantName(name: string): IlluminantName | undefined {
  return byName.has(name) ? (name as IlluminantName) : byUpperName.get(String(name).toUpperCase());
}

export function isIlluminantName(name: string): name is IlluminantName {
  return byName.has(name);
}

/**
 * The tabulated relative SPD of a CIE illuminant. D65, A and the D-series are 100 at 560 nm; FL and
 * LED are on CIE's own arbitrary scales. Names match case-insensitively. Throws a RangeError naming
 * the valid names otherwise.
 */
export function namedIlluminantSpd(name: IlluminantName | string): SampledSpd {
  const canonical = canonicalIlluminantName(name);
  const spd = canonical && byName.get(canonical);
  if (!spd) throw new RangeError(`namedIlluminantSpd: unknown illuminant '${name}'; known: ${ILLUMINANT_NAMES.join(', ')}`);
  return spd;
}
