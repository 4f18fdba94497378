import { describe, expect, it } from 'vitest';
import { effectiveDose } from '../../../src/spectral/effectiveDose';
import { ageingDoseLuxHours, buildSpectralModelFromObject, doseLightSpd, withTodayDose, yearsSinceMade, type SpectralObjectManifest } from '../../../src/spectral/timeline';
import {
  GRID_5NM,
  K_INDIGO,
  K_YELLOW,
  TWO_DYE_SPECTRA,
  cubeFrom,
  greenFibre,
  indigoFibre,
  mixSpectra,
  substrate,
  twoDyeState,
  yellowFibre,
} from './syntheticWorld';

function csv(columns: Record<string, Float64Array>): string {
  const names = Object.keys(columns);
  const lines = ['wavelength_nm,' + names.join(',')];
  GRID_5NM.forEach((w, i) => lines.push([w, ...names.map((n) => columns[n][i].toFixed(9))].join(',')));
  return lines.join('\n');
}

const HOURS = [0, 50, 100, 200];
const LUX = 10000;
const seriesColumns = Object.fromEntries(HOURS.map((h) => [`h${h}`, mixSpectra(TWO_DYE_SPECTRA, twoDyeState(1, LUX * h))]));
const texts: Record<string, string> = {
  'spectra/ageing.csv': csv(seriesColumns),
  'spectra/silk.csv': csv({ reflectance: substrate }),
  'spectra/yellow.csv': csv({ reflectance: yellowFibre }),
  'spectra/indigo.csv': csv({ reflectance: indigoFibre }),
  'spectra/green.csv': csv({ reflectance: greenFibre }),
};

const manifest: SpectralObjectManifest = {
  id: 'synthetic',
  regions: [
    { id: 'emblem', fugitive: false },
    { id: 'ground', fugitive: true, mockups: ['m0'], spectra: 'ageing', hyperspectral: 'detail' },
  ],
  mockups: [{ id: 'm0', fibre: 'Silk' }],
  spectra: [
    {
      id: 'ageing',
      path: 'spectra/ageing.csv',
      series: HOURS.map((h) => ({ column: `h${h}`, ageingHours: h })),
      dyes: [
        { id: 'green', path: 'spectra/green.csv' },
        { id: 'silk', path: 'spectra/silk.csv' },
        { id: 'yellow', path: 'spectra/yellow.csv' },
        { id: 'indigo', path: 'spectra/indigo.csv' },
      ],
    },
  ],
  ageing: { illuminanceLux: LUX, hours: 200, display: { illuminanceLux: 100, hoursPerDay: 10, daysPerYear: 300 } },
  // The detail straddles a light-protected edge (half of it kept dark): its best-kept part is "made".
  hyperspectral: [{ id: 'detail', protected: true }],
};

// A detail: half kept dark, half at 3 Mlx h, fibre 0.95 green at making.
const W = 20;
const H = 10;
const abundances = new Float64Array(W * H * 4);
for (let p = 0; p < W * H; p++) abundances.set(twoDyeState(0.95, p % W < W / 2 ? 0 : 3e6), p * 4);
const cube = cubeFrom(TWO_DYE_SPECTRA, abundances, W, H);

describe('buildSpectralModelFromObject', () => {
  it('wires the region, endmember CSVs, ageing doses and display conditions, inferring the dyes', () => {
    const model = buildSpectralModelFromObject(manifest, { spectraCsvTexts: texts, cube });
    expect(model.endmembers[model.substrateIndex].id).toBe('silk'); // the mockup's fibre, any case
    expect([...model.dyeIds].sort()).toEqual(['indigo', 'yellow']);
    expect(model.endmembers.find((e) => e.id === 'green')?.dyes).toEqual(expect.arrayContaining(['yellow', 'indigo']));
    expect(model.ageingSteps.map((s) => s.doseLuxHours)).toEqual(HOURS.map((h) => h * LUX));
    expect(model.dyes.find((d) => d.dyeId === 'yellow')?.fit.k).toBeCloseTo(K_YELLOW, 12);
    expect(model.dyes.find((d) => d.dyeId === 'indigo')?.fit.k).toBeCloseTo(K_INDIGO, 12);
    expect(model.display).toEqual({ illuminanceLux: 100, hoursPerDay: 10, daysPerYear: 300 });
    // The exposed half is at 3 Mlx h, past the last step (2 Mlx h), so the estimate is exact.
    expect(model.todayDoseLuxHours / 3e6).toBeCloseTo(1, 4);
    expect(yearsSinceMade(model)).toBeCloseTo(3e6 / 300000, 3);
  });

  it('takes the substrate and dyes the caller names, and Map-held texts', () => {
    const model = buildSpectralModelFromObject(manifest, { spectraCsvTexts: new Map(Object.entries(texts)), cube }, {
      substrateId: 'silk',
      dyes: { dyeIds: ['indigo'], holds: { indigo: ['indigo'], green: ['indigo'] } },
      today: { doseLuxHours: 1e6 },
    });
    expect(model.dyeIds).toEqual(['indigo']);
    expect(model.endmembers.find((e) => e.id === 'yellow')?.dyes).toEqual([]);
    expect(model.todayDoseLuxHours).toBe(1e6);
    const moved = withTodayDose(model, 2e6);
    expect(moved.todayDoseLuxHours).toBe(2e6);
    expect(model.todayDoseLuxHours).toBe(1e6);
    expect(Math.max(...moved.pixelDoses.doseLuxHours)).toBeLessThanOrEqual(2e6);
  });

  it('names where "made" comes from: the protected detail, else the unaged mockup by the kinetics run back', () => {
    const kept = buildSpectralModelFromObject(manifest, { spectraCsvTexts: texts, cube });
    expect(kept.madeFrom).toEqual({ kind: 'protected', evidence: 'the hyperspectral detail "detail"' });
    const unmarked = buildSpectralModelFromObject({ ...manifest, hyperspectral: [{ id: 'detail' }] }, { spectraCsvTexts: texts, cube });
    expect(unmarked.madeFrom).toEqual({ kind: 'kinetics' });
    // Against the unaged mockup (fibre share 1, not the detail's 0.95) the detail reads older.
    expect(unmarked.todayDoseLuxHours).toBeGreaterThan(kept.todayDoseLuxHours * 1.01);
  });

  it('says what is missing', () => {
    expect(() => buildSpectralModelFromObject(manifest, { spectraCsvTexts: { ...texts, 'spectra/indigo.csv': undefined as unknown as string }, cube })).toThrow(
      /spectra file "spectra\/indigo.csv" was not loaded/,
    );
    expect(() => buildSpectralModelFromObject(manifest, { spectraCsvTexts: texts, cube }, { regionId: 'emblem' })).toThrow(/names no spectra/);
    expect(() => buildSpectralModelFromObject({ ...manifest, regions: [] }, { spectraCsvTexts: texts, cube })).toThrow(/no fugitive region/);
    expect(() => buildSpectralModelFromObject({ ...manifest, ageing: {} }, { spectraCsvTexts: texts, cube })).toThrow(/no light dose/);
  });
});

describe('ageing doses', () => {
  it('use lux x hours, or the stated equivalence at the display conditions', () => {
    expect(ageingDoseLuxHours({ illuminanceLux: 7000 }, 259)).toBe(7000 * 259);
    const display = { illuminanceLux: 200, hoursPerDay: 10, daysPerYear: 363 };
    expect(ageingDoseLuxHours({ equivalence: { hours: 259, displayYears: 2.5 }, display }, 259)).toBeCloseTo(2.5 * 200 * 10 * 363, 6);
    expect(ageingDoseLuxHours({ equivalence: { hours: 259, displayYears: 2.5 }, display }, 100)).toBeCloseTo((2.5 * 100 / 259) * 200 * 10 * 363, 6);
  });

  it('are weighted by spectrum (CIE 157:2004) when the lamp, the display light and b are given', () => {
    // Independently: effectiveDose on the same SPDs (docs/science.md: 1 lx h of D65 = 2.93 lx h of A at b = 0.0125).
    const weighted = ageingDoseLuxHours({ illuminanceLux: 1000, spectralWeighting: { lamp: { cie: 'D65' }, display: { cie: 'A' }, bPerNm: 0.0125 } }, 10);
    expect(weighted / 1e4).toBeCloseTo(2.93, 2);
    expect(effectiveDose(1e4, doseLightSpd({ cie: 'D65' }), doseLightSpd({ cie: 'A' }), 0.0125)).toBeCloseTo(weighted, 6);
    // The same light both sides: no change; a Planckian 2856 K display is close to A.
    expect(ageingDoseLuxHours({ illuminanceLux: 1000, spectralWeighting: { lamp: { cie: 'A' }, display: { cie: 'A' }, bPerNm: 0.01 } }, 10)).toBeCloseTo(1e4, 6);
    const planck = ageingDoseLuxHours({ illuminanceLux: 1000, spectralWeighting: { lamp: { cie: 'D65' }, display: { kelvin: 2856, locus: 'planckian' }, bPerNm: 0.0125 } }, 10);
    expect(planck / weighted).toBeCloseTo(1, 2);
    // A stated equivalence already says what the ageing is worth on display: not re-weighted.
    const display = { illuminanceLux: 200, hoursPerDay: 10, daysPerYear: 363 };
    const eq = { equivalence: { hours: 259, displayYears: 2.5 }, display };
    expect(ageingDoseLuxHours({ ...eq, spectralWeighting: { lamp: { cie: 'D65' }, display: { cie: 'A' }, bPerNm: 0.0125 } }, 259)).toBe(ageingDoseLuxHours(eq, 259));
  });
});
