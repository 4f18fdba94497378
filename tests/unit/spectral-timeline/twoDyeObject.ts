// The spectral part of an object.json for the textbook two-dye worlds of ksTimeline.test.ts and
// yellowing.test.ts (each writes its own physics): a substrate, dyes A and B and their recipe AB as
// unaged swatches, a mockup's ageing series, and a detail marked light-protected; with the CSV
// texts as the app reads them.
import type { SpectralObjectManifest } from '../../../src/spectral/timeline';

/** A reflectance CSV: a wavelength_nm column and one column per series. */
export function spectraCsv(wavelengthsNm: ArrayLike<number>, columns: Record<string, ArrayLike<number>>): string {
  const names = Object.keys(columns);
  return ['wavelength_nm,' + names.join(','), ...Array.from(wavelengthsNm, (w, i) => [w, ...names.map((n) => columns[n][i].toFixed(9))].join(','))].join('\n');
}

export interface TwoDyeObjectSpec {
  id: string;
  wavelengthsNm: ArrayLike<number>;
  /** The ageing series' hours (column h<hours>) and each step's reflectance. */
  hours: readonly number[];
  step(hours: number, index: number): ArrayLike<number>;
  swatches: { substrate: ArrayLike<number>; a: ArrayLike<number>; b: ArrayLike<number>; ab: ArrayLike<number> };
  ageing: NonNullable<SpectralObjectManifest['ageing']>;
  mixing?: 'kubelka-munk' | 'areal';
}

export function twoDyeObject(spec: TwoDyeObjectSpec): { texts: Record<string, string>; manifest: SpectralObjectManifest } {
  const csv = (columns: Record<string, ArrayLike<number>>): string => spectraCsv(spec.wavelengthsNm, columns);
  const texts: Record<string, string> = {
    'spectra/ageing.csv': csv(Object.fromEntries(spec.hours.map((h, i) => [`h${h}`, spec.step(h, i)]))),
    'spectra/sub.csv': csv({ reflectance: spec.swatches.substrate }),
    'spectra/a.csv': csv({ reflectance: spec.swatches.a }),
    'spectra/b.csv': csv({ reflectance: spec.swatches.b }),
    'spectra/ab.csv': csv({ reflectance: spec.swatches.ab }),
  };
  const manifest: SpectralObjectManifest = {
    id: spec.id,
    regions: [{ id: 'ground', fugitive: true, mockups: ['m0'], spectra: 'ageing', hyperspectral: 'detail' }],
    mockups: [{ id: 'm0', fibre: 'sub' }],
    spectra: [{
      id: 'ageing',
      path: 'spectra/ageing.csv',
      series: spec.hours.map((h) => ({ column: `h${h}`, ageingHours: h })),
      dyes: [
        { id: 'ab', path: 'spectra/ab.csv' },
        { id: 'sub', path: 'spectra/sub.csv' },
        { id: 'a', path: 'spectra/a.csv' },
        { id: 'b', path: 'spectra/b.csv' },
      ],
      ...(spec.mixing ? { mixing: spec.mixing } : {}),
    }],
    ageing: spec.ageing,
    hyperspectral: [{ id: 'detail', protected: true }],
  };
  return { texts, manifest };
}
