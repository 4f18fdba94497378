import { describe, expect, it } from 'vitest';
import {
  WHITE_D65_XYZ,
  adaptBradford,
  deltaE2000,
  illuminantWhiteXyz,
  linearToSrgb,
  planckSpd,
  spectrumToXyz,
  xyzToLab,
  xyzToLinearSrgb,
  type IlluminantOption,
} from '../../../src/colour';
import { pixelSpectrum, type HyperCube } from '../../../src/spectral';
import {
  buildSpectralModel,
  buildTimeline,
  detailColourStats,
  detailImageSrgb,
  doseAtYears,
  lightTristimulus,
  remixCube,
  spectralAngle,
  yearsSinceMade,
  type SpectralModel,
} from '../../../src/spectral/timeline';
import {
  CUBE_WAVELENGTHS,
  GRID_5NM,
  K_TURQUOISE,
  SINGLE_ENDMEMBERS,
  cubeFrom,
  redEmblem,
  resampleLinear,
  singleDyeCube,
  singleDyeSeries,
  substrate,
  turquoise,
} from './syntheticWorld';

const display = { illuminanceLux: 50, hoursPerDay: 8, daysPerYear: 300 };
const PER_YEAR = 50 * 8 * 300;
const W = 24;
const H = 20;

/**
 * Left half kept in the dark, right half exposed; uneven dyeing 0.85..0.97. With seriesDoses
 * ending early the whole curve is the (exact) first-order model: every pixel fades by exp(-k dD).
 */
function detail(seriesDoses?: number[]): { model: SpectralModel; cube: HyperCube } {
  const { cube } = singleDyeCube(W, H, 6e6, {
    dyed0: (p) => 0.85 + 0.12 * (((p * 7919) % 101) / 100),
    dose: (p) => (p % W < W / 2 ? 0.2e6 : 6e6),
  });
  const model = buildSpectralModel({ cube, endmembers: SINGLE_ENDMEMBERS, dyeIds: ['turquoise'], substrateId: 'cotton', ageing: { spectra: singleDyeSeries(seriesDoses) }, display });
  return { model, cube };
}

/** Mean and population sd of CIELAB (D65, Bradford-adapted from the light) over chosen spectra. */
function directStats(spectra: Float64Array[], light: IlluminantOption): { mean: number[]; sd: number[] } {
  const white = illuminantWhiteXyz({ illuminant: light });
  const labs = spectra.map((s) => xyzToLab(adaptBradford(spectrumToXyz(CUBE_WAVELENGTHS, s, { illuminant: light }), white, WHITE_D65_XYZ), WHITE_D65_XYZ));
  const mean = [0, 1, 2].map((c) => labs.reduce((s, l) => s + l[c], 0) / labs.length);
  const sd = [0, 1, 2].map((c) => Math.sqrt(labs.reduce((s, l) => s + (l[c] - mean[c]) ** 2, 0) / labs.length));
  return { mean, sd };
}

const LIGHTS: IlluminantOption[] = ['D65', { kelvin: 3500 }, { kelvin: 6600, locus: 'daylight' }, 'A', { wavelengthsNm: GRID_5NM, values: planckSpd(2700, GRID_5NM) }];

describe('detail colour statistics', () => {
  const { model } = detail();
  const region = Array.from(model.regionPixels);

  it('equal a per-pixel spectrumToXyz of independently faded spectra (future, every light)', () => {
    const { model } = detail([0, 1e4, 2e4]);
    const region = Array.from(model.regionPixels);
    const years = 12;
    const sub = resampleLinear(GRID_5NM, substrate, CUBE_WAVELENGTHS);
    const dye = resampleLinear(GRID_5NM, turquoise, CUBE_WAVELENGTHS);
    // Each pixel takes its own share of the dose to come: its dose today (its dose group's) over the object's.
    const { group, groupDoseLuxHours } = model.pixelDoses;
    const spectra = region.map((p) => {
      const share = groupDoseLuxHours[group[p]] / model.todayDoseLuxHours;
      const a = model.abundancesToday[p * 2 + 1] * Math.exp(-K_TURQUOISE * years * PER_YEAR * share);
      return Float64Array.from(sub, (s, b) => (1 - a) * s + a * dye[b]);
    });
    for (const light of LIGHTS) {
      const stats = detailColourStats(model, years, display, light);
      const ref = directStats(spectra, light);
      for (let c = 0; c < 3; c++) {
        expect(stats.meanLab[c]).toBeCloseTo(ref.mean[c], 4);
        expect(stats.sdLab[c]).toBeCloseTo(ref.sd[c], 4);
      }
      expect(stats.count).toBe(region.length);
    }
  });

  it('equal the per-pixel colour of the remixed cube, past (restoring), today and future', () => {
    for (const years of [-yearsSinceMade(model, display), -20, 0, 30]) {
      const cube = remixCube(model, years, display);
      const spectra = region.map((p) => pixelSpectrum(cube, p % W, Math.floor(p / W)));
      for (const light of [LIGHTS[0], LIGHTS[1]]) {
        const stats = detailColourStats(model, years, display, light);
        const ref = directStats(spectra, light);
        for (let c = 0; c < 3; c++) {
          expect(stats.meanLab[c]).toBeCloseTo(ref.mean[c], 3);
          expect(stats.sdLab[c]).toBeCloseTo(ref.sd[c], 3);
        }
      }
    }
  });

  it('report today under the same light and the CIEDE2000 of the mean against it', () => {
    const today = detailColourStats(model, 0, display, { kelvin: 3500 });
    expect(today.deltaE00VsToday).toBe(0);
    const later = detailColourStats(model, 15, display, { kelvin: 3500 });
    expect(Array.from(later.todayMeanLab)).toEqual(Array.from(today.meanLab));
    expect(later.deltaE00VsToday).toBeCloseTo(deltaE2000(later.meanLab, today.meanLab), 12);
    expect(later.deltaE00VsToday).toBeGreaterThan(0.5);
    expect(later.doseLuxHours).toBeCloseTo(doseAtYears(model, 15, display), 6);
  });

  it('restore chroma monotonically into the past and lose it into the future (single dye)', () => {
    const past = yearsSinceMade(model, display);
    let previous = Infinity;
    let first = 0;
    let last = 0;
    for (let i = 0; i <= 60; i++) {
      const years = -past + ((past + 40) * i) / 60;
      const c = detailColourStats(model, years, display).meanChroma;
      expect(c).toBeLessThanOrEqual(previous + 1e-9);
      previous = c;
      if (i === 0) first = c;
      last = c;
    }
    const today = detailColourStats(model, 0, display).meanChroma;
    expect(first).toBeGreaterThan(today + 2);
    expect(last).toBeLessThan(today - 2);
  });

  it('cache one table per light and give different colours under different lights', () => {
    expect(lightTristimulus(model, { kelvin: 3500 })).toBe(lightTristimulus(model, { kelvin: 3500 }));
    expect(lightTristimulus(model, { kelvin: 3500 })).not.toBe(lightTristimulus(model, { kelvin: 3500 }, { adaptation: 'none' }));
    const adapted = detailColourStats(model, 0, display, { kelvin: 3500 });
    const cast = detailColourStats(model, 0, display, { kelvin: 3500 }, undefined, { adaptation: 'none' });
    // Without adaptation a warm light pushes b* up (yellow).
    expect(cast.meanLab[2] - adapted.meanLab[2]).toBeGreaterThan(5);
  });
});

describe('detail image', () => {
  it('is each pixel remixed, adapted and sRGB-encoded', () => {
    const { model } = detail();
    const years = -10;
    const img = detailImageSrgb(model, years, display, { kelvin: 5000, locus: 'daylight' });
    const cube = remixCube(model, years, display);
    const white = illuminantWhiteXyz({ illuminant: { kelvin: 5000, locus: 'daylight' } });
    let maxDiff = 0;
    for (let p = 0; p < W * H; p += 7) {
      const xyz = adaptBradford(spectrumToXyz(CUBE_WAVELENGTHS, pixelSpectrum(cube, p % W, Math.floor(p / W)), { illuminant: { kelvin: 5000, locus: 'daylight' } }), white, WHITE_D65_XYZ);
      const rgb = xyzToLinearSrgb(xyz).map((v) => Math.round(255 * linearToSrgb(Math.min(1, Math.max(0, v)))));
      for (let c = 0; c < 3; c++) maxDiff = Math.max(maxDiff, Math.abs(img[p * 4 + c] - rgb[c]));
      expect(img[p * 4 + 3]).toBe(255);
    }
    expect(maxDiff).toBeLessThanOrEqual(1);
  });
});

describe('timeline description', () => {
  const { model } = detail();
  const timeline = buildTimeline(model, display, { futureYears: 60 });

  it('reads past, future and the end of measurement in display years', () => {
    expect(timeline.pastYears).toBeCloseTo(model.todayDoseLuxHours / PER_YEAR, 9);
    expect(timeline.futureYears).toBe(60);
    expect(timeline.extrapolatedFromYears).toBeCloseTo((4e6 - model.todayDoseLuxHours) / PER_YEAR, 9);
    const brighter = buildTimeline(model, { ...display, illuminanceLux: 200 }, { futureYears: 60 });
    expect(brighter.pastYears).toBeCloseTo(timeline.pastYears / 4, 9);
  });

  it('samples from made to the future, today at ΔE 0, extrapolated beyond the measured dose', () => {
    const s = timeline.samples;
    expect(s[0].years).toBeCloseTo(-timeline.pastYears, 9);
    expect(s[0].doseLuxHours).toBeCloseTo(0, 3);
    expect(s[s.length - 1].years).toBeCloseTo(60, 9);
    const today = s.find((x) => x.years === 0);
    expect(today?.deltaE00).toBe(0);
    for (const x of s) expect(x.extrapolated).toBe(x.doseLuxHours > 4e6);
  });

  it('finds where the fade first becomes noticeable (ΔE00 crosses the JND)', () => {
    const t = timeline.noticeableAtYears;
    expect(t).not.toBeNull();
    const at = (years: number) => detailColourStats(model, years, display).deltaE00VsToday;
    expect(at(t as number)).toBeGreaterThanOrEqual(1.6);
    expect(at((t as number) * 0.999)).toBeLessThan(1.6);
    // An unreachable threshold within the range gives null.
    expect(buildTimeline(model, display, { futureYears: 1, jndDeltaE: 50 }).noticeableAtYears).toBeNull();
  });
});

describe('materials no mockup covers', () => {
  it('are found in the cube (VCA) when asked, and explain the pixels they cover', () => {
    // Cotton + turquoise ground with a red emblem (not among the given endmembers) in the middle.
    const n = W * H;
    const a = new Float64Array(n * 3);
    for (let p = 0; p < n; p++) {
      const x = p % W;
      const y = Math.floor(p / W);
      const emblem = (x - 12) ** 2 + (y - 10) ** 2 < 25 ? 0.9 : 0;
      const dyed = (1 - emblem) * 0.9 * Math.exp(-K_TURQUOISE * 3e6 * (x / W));
      a.set([1 - dyed - emblem, dyed, emblem], p * 3);
    }
    const cube = cubeFrom([substrate, turquoise, redEmblem], a, W, H, 0.002);
    const base = { cube, endmembers: SINGLE_ENDMEMBERS, dyeIds: ['turquoise'], substrateId: 'cotton', ageing: { spectra: singleDyeSeries() } } as const;
    const without = buildSpectralModel(base);
    const withExtra = buildSpectralModel({ ...base, extraEndmembers: 1 });
    const found = withExtra.endmembers[2];
    expect(found.source).toBe('vca');
    // The purest emblem pixels are 0.9 red + 0.1 cotton: VCA's vertex is such a pixel (noise 0.002).
    const emblemPixel = resampleLinear(GRID_5NM, redEmblem, CUBE_WAVELENGTHS).map((r, b) => 0.9 * r + 0.1 * resampleLinear(GRID_5NM, substrate, CUBE_WAVELENGTHS)[b]);
    expect(spectralAngle(found.values, emblemPixel)).toBeLessThan(0.04);
    expect(spectralAngle(found.values, resampleLinear(GRID_5NM, substrate, CUBE_WAVELENGTHS))).toBeGreaterThan(0.3);
    const centre = 10 * W + 12;
    expect(without.rmseToday[centre]).toBeGreaterThan(0.02);
    expect(withExtra.rmseToday[centre]).toBeLessThan(0.005);
    // The emblem is no part of the fugitive region, and does not fade.
    expect(withExtra.regionMask[centre]).toBe(0);
  });
});
