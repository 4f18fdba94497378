// What the object looks like in one app state: which FugitiveMaterial mode, which region slot shows
// which evidence (a mockup layer, a spectral target at time t, a reference photo's statistics),
// and the lights. Applying a state writes uniforms (and flips defines only when the mode changes).
import { roughnessRotationEncoding, type LightSpec, type ObjectManifest } from '../dataset';
import { setLights, setRegion, clearRegions, setViewAdaptation, setFibreSheen, setFadeCurve, MAX_REGIONS, type FadeCurveParams, type FugitiveMaterial, type LightParams, type RegionSlotParams } from './material';
import { curveCalibration, scanAgreesWithCurve } from './fadeRestore';
import { viewAdaptationMatrixRgb, type LightSource, type ViewAdaptation } from '../colour';
import { DEFAULT_DISPLAY } from '../spectral';
import type { LabStats } from './colourTransfer';
import { relitLabStats } from './regionSamples';
import type { MockupEntry, ObjectScene } from './objectScene';
import { DEFAULT_KEY_LIGHT, degreeOfAdaptation, environmentOf, lightSourceOf, type AppearanceState, type LightSetting } from './modes';
import { MODE_REGISTRY } from './modeRegistry';

/** Where the evidence-derived targets come from (the spectral model, the photos, the timeline). */
export interface TargetProvider {
  /**
   * Target CIELAB statistics of region `regionIndex` at `tYears` under `light`, or null if the object has
   * no spectral evidence for it: `scan` (default: the region's white-balanced statistics) moved by the
   * model's change between today and t. Issue 14: the renderer passes the relit scan's statistics.
   */
  spectral(regionIndex: number, tYears: number, light: LightSetting, scan?: LabStats): LabStats | null;
  reference(photoId: string, regionIndex: number): LabStats | null;
  /** The mockup a region takes at `tYears` (unaged for the past, aged steps for the future). */
  mockupAt(regionIndex: number, tYears: number): MockupEntry | null;
  /**
   * Issue 14: row-major 3x3 relighting a region's D65-referred RGB albedo for `light` through its known
   * spectra (relightMatrix), so albedo x light colour is the spectral product; null: per channel.
   * With `mapLight` the map's RGB is as captured under that light (not yet white-balanced).
   */
  relight?(regionIndex: number, light: LightSource, mapLight?: LightSource): ArrayLike<number> | null;
  /**
   * Issue 14: the region's fading curve under `light` (spectral evidence) and the object's dose at
   * `tYears` over today's: the shader restores each texel along it by its own share of the dose.
   * Null where the model has none (no dose today, another region).
   */
  fadingCurve?(regionIndex: number, tYears: number, light: LightSetting): { shares: ArrayLike<number>; rgb: ArrayLike<number>; meanShare: number; doseRatio: number } | null;
}

const IDENTITY3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/** three.js Matrix3 elements (column-major) as a row-major 3x3. */
function rowMajorOf(columnMajor: ArrayLike<number>): number[] {
  return [0, 1, 2].flatMap((r) => [columnMajor[r], columnMajor[3 + r], columnMajor[6 + r]]);
}

// The relit statistics per sample (a region of the scan, a mockup map) and relighting matrix
// (spectral.ts keeps one matrix object per light, so a light met again costs nothing).
const relitStatsMemo = new WeakMap<ArrayLike<number>, WeakMap<Float32Array, LabStats>>();
function relitScanStats(sample: Float32Array, matrix: ArrayLike<number>): LabStats {
  let byMatrix = relitStatsMemo.get(matrix);
  if (!byMatrix) relitStatsMemo.set(matrix, (byMatrix = new WeakMap()));
  let stats = byMatrix.get(sample);
  if (!stats) byMatrix.set(sample, (stats = relitLabStats(sample, matrix)));
  return stats;
}

// The relit sample's mean linear colour per sample and matrix: the fading curve's calibration point.
const relitMeanMemo = new WeakMap<ArrayLike<number>, WeakMap<Float32Array, [number, number, number]>>();
function relitScanMean(sample: Float32Array, m: ArrayLike<number>): [number, number, number] {
  let byMatrix = relitMeanMemo.get(m);
  if (!byMatrix) relitMeanMemo.set(m, (byMatrix = new WeakMap()));
  let mean = byMatrix.get(sample);
  if (!mean) {
    const sum = [0, 0, 0];
    const n = sample.length / 3;
    for (let i = 0; i < n; i++) {
      const r = sample[i * 3], g = sample[i * 3 + 1], b = sample[i * 3 + 2];
      for (let c = 0; c < 3; c++) sum[c] += m[c * 3] * r + m[c * 3 + 1] * g + m[c * 3 + 2] * b;
    }
    byMatrix.set(sample, (mean = [sum[0] / n, sum[1] / n, sum[2] / n]));
  }
  return mean;
}

function mul3(a: ArrayLike<number>, b: ArrayLike<number>): number[] {
  const out = new Array<number>(9);
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) out[r * 3 + c] = a[r * 3] * b[c] + a[r * 3 + 1] * b[3 + c] + a[r * 3 + 2] * b[6 + c];
  return out;
}

/** Region slots: fugitive regions first, then the protected ones, up to MAX_REGIONS. */
export function regionSlots(manifest: ObjectManifest): number[] {
  const regions = manifest.regions ?? [];
  const order = regions.map((r, i) => ({ i, fugitive: r.fugitive !== false })).sort((a, b) => Number(b.fugitive) - Number(a.fugitive));
  return order.slice(0, MAX_REGIONS).map((o) => o.i);
}

const KEY_LIGHT_TYPES = new Set(['spot', 'point', 'directional']);

/**
 * The object's lights with the app's key light applied. Intensity convention of the app: a light's
 * `intensity` is the irradiance it gives at its target in units of π/4 — so intensity 4/π ≈ 1.27
 * would make a white Lambertian sheet facing it reflect radiance 1/π·π = 1; the default 3 shows a
 * white diffuser at 0.75, leaving headroom for highlights. Point and spot lights fall off as 1/d².
 */
export function lightsFor(manifest: ObjectManifest, key: LightSetting): LightParams[] {
  const specs: LightSpec[] = manifest.lights?.length
    ? manifest.lights
    : [
        { type: 'spot', kelvin: DEFAULT_KEY_LIGHT.kelvin, intensity: DEFAULT_KEY_LIGHT.intensity, position: [1.5, 2.5, 2.2], target: [0, 1, 0], angleDeg: 35, penumbra: 0.35 },
        { type: 'ambient', kelvin: 6500, intensity: 0.2 },
      ];
  let keyDone = false;
  const out: LightParams[] = [];
  // Issue 18: with the gallery environment on, it is the ambient term (stage.ts lights the materials with it).
  const environmentOn = environmentOf(key) > 0;
  for (const s of specs) {
    if (environmentOn && (s.type === 'ambient' || s.type === 'hemisphere')) continue;
    const isKey = !keyDone && KEY_LIGHT_TYPES.has(s.type);
    const kelvin = isKey ? key.kelvin : s.kelvin;
    const type = isKey ? key.type : s.type;
    const intensity = isKey ? key.intensity : s.intensity;
    if (isKey) keyDone = true;
    const position = s.position ?? [1.5, 2.5, 2.2];
    const target = s.target ?? [0, 1, 0];
    const d2 = (position[0] - target[0]) ** 2 + (position[1] - target[1]) ** 2 + (position[2] - target[2]) ** 2;
    const atTarget = (intensity * Math.PI) / 4;
    const locus = s.locus ?? 'planckian';
    // The spectrum both paths use: the key light's setting, or the object's light on its stated locus.
    const source: LightSource = isKey ? (key.spd !== undefined ? lightSourceOf(key) : { kelvin, ...(s.locus ? { locus: s.locus } : {}) }) : { kelvin, ...(s.locus ? { locus: s.locus } : {}) };
    switch (type) {
      case 'ambient':
        out.push({ type: 'ambient', kelvin, locus, intensity, source });
        break;
      case 'hemisphere':
        out.push({ type: 'hemisphere', kelvin, locus, intensity, source, groundKelvin: 3000, groundIntensity: intensity * 0.3 });
        break;
      case 'directional':
        out.push({ type: 'directional', kelvin, locus, intensity: atTarget, position, target, source });
        break;
      case 'point':
        out.push({ type: 'point', kelvin, locus, intensity: atTarget * d2, position, decay: 2, source });
        break;
      case 'spot':
        out.push({
          type: 'spot',
          kelvin,
          locus,
          intensity: atTarget * d2,
          position,
          target,
          angleDeg: s.angleDeg ?? 35,
          penumbra: s.penumbra ?? 0.3,
          decay: 2,
          source,
        });
        break;
    }
  }
  return out;
}

/**
 * The HSI detail resolves the fading across the region (millimetres), not the scan's weave and
 * shading: restored to "as made" its spread is nearly 0, and a transfer to it would flatten the
 * scan's texture. The target keeps at least half of the region's own spread per channel.
 */
export const MIN_SPREAD_KEPT = 0.5;

function withSpreadFloor(target: LabStats, source: LabStats): LabStats {
  const sd: [number, number, number] = [0, 0, 0];
  for (let c = 0; c < 3; c++) sd[c] = Math.max(target.sdLab[c], MIN_SPREAD_KEPT * source.sdLab[c]);
  return { meanLab: target.meanLab, sdLab: sd };
}

function fugitiveModeOf(state: AppearanceState): 'today' | 'mockup' | 'transfer' {
  if (MODE_REGISTRY[state.mode].target === 'scan') return 'today';
  if (state.mode === 'mockup' && state.mockupVariant === 'replace') return 'mockup';
  return 'transfer';
}

/** The output matrix of the state's adaptation under its key light ('eye': CAT to D65 at CIECAM02's degree for the room). */
export function viewMatrixFor(state: Pick<AppearanceState, 'light' | 'adaptation'>, displayLux: number): ArrayLike<number> {
  const a = state.adaptation;
  const adaptation: ViewAdaptation = a.mode === 'camera' ? { mode: 'camera' } : { mode: 'eye', transform: a.transform, degree: a.degree ?? degreeOfAdaptation(displayLux) };
  return viewAdaptationMatrixRgb(lightSourceOf(state.light), adaptation);
}

/** Issue 18: whether any sheen is stated (model, region or mockup) with a colour above 0. */
export function hasSheen(manifest: ObjectManifest): boolean {
  const on = (s: { colour: readonly number[] } | undefined): boolean => !!s && Math.max(...s.colour) > 0;
  return on(manifest.model.sheen) || (manifest.regions ?? []).some((r) => on(r.sheen)) || (manifest.mockups ?? []).some((m) => on(m.sheen));
}

/** Writes `state` into the materials (one per mesh). Cheap: uniforms, and defines only on a mode flip. */
export function applyAppearance(
  scene: ObjectScene,
  materials: readonly FugitiveMaterial[],
  state: AppearanceState,
  targets: TargetProvider,
  displayLux = DEFAULT_DISPLAY.illuminanceLux,
): void {
  const manifest = scene.manifest;
  const view = viewMatrixFor(state, displayLux);
  const regions = manifest.regions ?? [];
  const lights = lightsFor(manifest, state.light);
  const slots = regionSlots(manifest);
  const fmode = fugitiveModeOf(state);
  const photoId = state.photoId ?? manifest.photos?.[0]?.id ?? null;
  const fixedMockup = state.mockupId ? scene.mockups.find((m) => m.spec.id === state.mockupId) ?? null : null;
  // The key light's spectrum, as lightsFor gave it to the shader: the light the albedo is relit for.
  const keySource = lights.find((l) => KEY_LIGHT_TYPES.has(l.type))?.source ?? lightSourceOf(state.light);
  // Issue 14: today's mode relights the scan's regions whose spectra are known (RELIGHT_SCAN); an
  // object with none compiles without it and pays nothing.
  const relightScan = fmode === 'today' && slots.some((ri) => regions[ri].fugitive !== false && !!targets.relight?.(ri, keySource));
  const balanceRowMajor = rowMajorOf(scene.whiteBalance);
  for (const mat of materials) {
    mat.setFeatures({ mode: fmode, diffuseOnly: state.diffuseOnly, overlay: state.overlay, toneMapping: state.toneMapping, sheen: hasSheen(manifest), relightScan });
    mat.setExposure(state.exposure);
    setLights(mat, lights);
    setViewAdaptation(mat, view);
    setFibreSheen(mat, manifest.model.sheen); // issue 18: the model's own sheen outside the regions
    clearRegions(mat);
    let fade: (FadeCurveParams & { slot: number }) | null = null;
    const params: RegionSlotParams[] = [];
    slots.forEach((ri, slot) => {
      const label = ri + 1;
      const fugitive = regions[ri].fugitive !== false;
      let source: LabStats & { count: number } = scene.capturedStats[label];
      // Without evidence a slot keeps the scan's colour (white-balanced, as outside the regions).
      let target: LabStats = scene.balancedStats[label];
      let mockup: MockupEntry | null = null;
      // One pipeline (issue 14): a D65-referred RGB albedo (the scan, a balanced mockup or photo) is
      // relit through the region's spectra; the spectral target is the albedo already.
      let albedoMatrix: ArrayLike<number> = IDENTITY3;
      let transferMatrix: ArrayLike<number> = IDENTITY3;
      if (fugitive && source.count > 0) {
        const kind = MODE_REGISTRY[state.mode].target;
        const relight = (): ArrayLike<number> => targets.relight?.(ri, keySource) ?? IDENTITY3;
        if (kind === 'scan') {
          // Today's mode: the balanced scan relit through the region's spectra (identity without them).
          albedoMatrix = relight();
        } else if (kind === 'mockup') {
          mockup = fixedMockup ?? targets.mockupAt(ri, state.timeYears);
          const capture = mockup?.spec.captureIlluminant;
          if (mockup && state.mockupVariant === 'keepPattern') {
            // Keep pattern: the map's statistics relit through the region's spectra from its capture
            // light (D65 if none is stated) to the key light, already the albedo under it; without
            // spectra, the Bradford-balanced map's statistics, relit per channel.
            const m = targets.relight?.(ri, keySource, capture) ?? null;
            if (m && mockup.diffuseSample) target = relitScanStats(mockup.diffuseSample, m);
            else {
              target = mockup.diffuseStats;
              albedoMatrix = relight();
            }
          } else {
            // Replace: the mockup's own map, from its capture light: through the region's spectra where
            // they are known (white balance and relighting in one fit), else Bradford then per channel.
            albedoMatrix = mockup
              ? (capture ? targets.relight?.(ri, keySource, capture) : null) ?? mul3(relight(), mockup.whiteBalance)
              : relight();
          }
        } else if (kind === 'spectral') {
          // The relit scan (as today's mode draws it) moved by the model's change in the same albedo
          // space: the transfer reads the atlas through the balance and the relighting, from the relit
          // scan's statistics, so at "today" source and target are equal and the region is today's mode.
          const m = targets.relight?.(ri, keySource) ?? null;
          const sample = scene.scanSamples[label];
          const relitScan = m && sample ? relitScanStats(sample, m) : null;
          const spectral = targets.spectral(ri, state.timeYears, state.light, relitScan ?? undefined);
          if (spectral && relitScan && m) {
            transferMatrix = mul3(m, balanceRowMajor);
            source = { count: source.count, meanLab: relitScan.meanLab as [number, number, number], sdLab: relitScan.sdLab as [number, number, number] };
            target = withSpreadFloor(spectral, source);
            // Issue 14: the region restored texel by texel along the model's fading curve where it has one.
            // (Not where the scan disagrees with the model on how faded the region is: then the mean change.)
            const curve = fade ? null : targets.fadingCurve?.(ri, state.timeYears, state.light) ?? null;
            const scanMean = curve && sample ? relitScanMean(sample, m) : null;
            const underDetail = scene.detailSamples?.[label];
            const detailMean = curve && underDetail ? relitScanMean(underDetail, m) : null;
            if (curve && scanMean && scanAgreesWithCurve(curve, scanMean, detailMean)) fade = { slot, ...curve, calibration: curveCalibration(curve, scanMean) };
          } else if (spectral) target = withSpreadFloor(spectral, source);
          else albedoMatrix = relight();
        } else if (kind === 'reference' && photoId) {
          target = targets.reference(photoId, ri) ?? target;
          albedoMatrix = relight();
        }
      }
      const range = mockup?.spec.maps.roughness.rotationRange;
      params[slot] = {
        label,
        mockupLayer: mockup ? mockup.layer : -1,
        uvRepeat: mockup?.uvRepeat ?? [1, 1],
        rotationRangeDeg: range ? [range[0], range[1]] : [0, 180],
        rotationEncoding: mockup ? roughnessRotationEncoding(mockup.spec.maps.roughness) : 'angle', // issue 14: doubled-angle maps
        albedoMatrix,
        transferMatrix,
        source,
        target,
        // Issue 18: the mockup's sheen where it shows, else the region's, else the model's.
        sheen: mockup?.spec.sheen ?? regions[ri].sheen ?? manifest.model.sheen,
      };
    });
    // (Assigned inside the forEach callback, which TypeScript's narrowing does not follow.)
    const restore = fade as (FadeCurveParams & { slot: number }) | null;
    // With a fading curve the shader runs no statistics transfer (FADE_CURVE): every other slot shows
    // its atlas colour white-balanced, as today's mode does, through its transfer matrix.
    if (restore) params.forEach((p, slot) => { if (slot !== restore.slot) p.transferMatrix = balanceRowMajor; });
    params.forEach((p, slot) => setRegion(mat, slot, p));
    mat.setFeatures({ fadeCurve: !!restore });
    setFadeCurve(mat, restore?.slot ?? -1, restore);
  }
}
