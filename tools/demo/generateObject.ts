// Generates one demo object: the served dataset folder (model, atlas, mockups, spectra, HSI cube,
// reference photos, object.json) and, apart from it, the ground truth the generator knows. Every
// colour and spectrum comes from the garment's rich world (richWorld.ts: two-constant
// Kubelka-Munk threads, stretched heterogeneous fading, a photoproduct, substrate yellowing), so
// the app's model is an approximation of what it reads, not a copy.
import { join } from 'node:path';
import { writeEnvi } from '../../src/spectral/writeEnvi';
import type { ObjectManifest } from '../../src/dataset/types';
import { layoutAtlas } from './atlasLayout';
import { renderAtlas } from './atlasRender';
import { CaptureColour } from './captureColour';
import type { DemoScale } from './demoScale';
import { FIBRE_WAVELENGTHS_NM } from './fibreSpectra';
import type { Garment } from './garment';
import { buildGarmentMesh } from './garmentMesh';
import { writeGlb } from './glb';
import { hsiAtlasRect } from './hsiPatch';
import { writeFileMkdir, writePng } from './pngFile';
import { renderPhoto } from './referencePhoto';
import { RichCapture, spectrumLinear } from './richCapture';
import { buildRichObject, pixelConcentrationsToday, richSpecFor, richTruth, RichWorld, substrateYellowingRecord } from './richWorld';
import { fresnelF0, weaveMaps, type WeaveSpec } from './weaveMaps';

export const CAPTURE_ILLUMINANT = { kelvin: 5000, locus: 'daylight' as const };
const LUX_HOURS_PER_MLXH = 1e6;

const WEAVES: Record<'satin' | 'plain', WeaveSpec> = {
  // Silk satin: long warp floats, smooth and glossy; n ~ 1.55.
  satin: { kind: 'satin', threads: 130, crimp: 0.35, alongAlpha: 0.16, acrossAlpha: 0.42, specular: 0.85, f0: fresnelF0(1.55) },
  // Cotton plain weave: short floats, matte; n ~ 1.53.
  plain: { kind: 'plain', threads: 100, crimp: 0.6, alongAlpha: 0.38, acrossAlpha: 0.62, specular: 0.35, f0: fresnelF0(1.53) },
};

export interface GenerateObjectResult {
  files: string[];
  triangles: number;
  ms: number;
}

export function generateObject(garment: Garment, scale: DemoScale, seed: number, outRoot: string, truthRoot: string): GenerateObjectResult {
  const t0 = performance.now();
  const out = join(outRoot, garment.id);
  const truth = join(truthRoot, garment.id);
  const files: string[] = [];
  const put = (rel: string, data: string | Uint8Array): void => {
    writeFileMkdir(join(out, rel), data);
    files.push(rel);
  };
  const png = (rel: string, w: number, h: number, ch: 1 | 3 | 4, data: Uint8Array): void => {
    writePng(join(out, rel), w, h, ch, data);
    files.push(rel);
  };
  const profile = process.env.FADEATLAS_DEMO_PROFILE === '1';
  let tStage = performance.now();
  const stage = (name: string): void => {
    if (profile) console.log(`demo:     ${garment.id} ${name}: ${(performance.now() - tStage).toFixed(0)} ms`);
    tStage = performance.now();
  };
  const world = new RichWorld(richSpecFor(garment, seed));
  const doseToday = world.spec.doseTodayLuxHours;
  // The largest effective dose a render asks for: exposure <= 1, photos at or before today, rate multipliers below 3.
  const maxEffectiveDose = 3 * doseToday;

  // Mesh and atlas.
  const layout = layoutAtlas(garment.panels, scale.atlasPx, scale.gutterPx);
  const mesh = buildGarmentMesh(garment.panels, layout, scale.targetTriangles);
  put('model.glb', writeGlb({ ...mesh, name: garment.id, materialName: `${garment.id}-atlas` }));
  stage('mesh + glb');
  // The atlas keeps the capture light's cast: the app white-balances it out (Bradford, from
  // model.captureIlluminant), as it must for a real photogrammetry capture.
  const camera = new RichCapture(world, { illuminant: CAPTURE_ILLUMINANT, balanceToD65: false, ageYears: world.spec.ageYears, maxEffectiveDoseLuxHours: maxEffectiveDose });
  const atlas = renderAtlas(garment, layout, world, camera, seed, scale.probes);
  stage('atlas render');
  png('atlas.png', layout.sizePx, layout.sizePx, 3, atlas.rgb);
  stage('atlas png');

  // Spectra (unaged swatches of every fibre state, the mockup's ageing series) and the detail, from the rich world.
  const stem = garment.info.mockupStem;
  const rich = buildRichObject(world, scale.hsiPixelMm);
  for (const [path, text] of Object.entries(rich.texts)) put(path, text);
  const ageDose = (hours: number): number => (garment.ageing.illuminanceLux * hours) / LUX_HOURS_PER_MLXH;

  // Mockups: 13-channel SVBRDF per ageing step, diffuse from that step's spectrum.
  const mockups: NonNullable<ObjectManifest['mockups']> = [];
  for (const h of garment.ageing.mockupHours) {
    const id = h === 0 ? `${stem}-unaged` : `${stem}-aged-${h}h`;
    // The swatch is new cloth aged in weeks: its dose, no calendar age.
    const lin = spectrumLinear(world, world.swatchReflectance(garment.mockupAbundance, garment.ageing.illuminanceLux * h, 0), CAPTURE_ILLUMINANT, [1, 1, 1], false);
    const maps = weaveMaps(WEAVES[garment.info.weave], scale.mockupPx, lin, seed);
    const dir = `mockups/${id}`;
    png(`${dir}/diffuse.png`, maps.sizePx, maps.sizePx, 3, maps.diffuse);
    png(`${dir}/normal.png`, maps.sizePx, maps.sizePx, 3, maps.normal);
    png(`${dir}/specular.png`, maps.sizePx, maps.sizePx, 4, maps.specular);
    png(`${dir}/roughness.png`, maps.sizePx, maps.sizePx, 4, maps.roughness);
    mockups.push({
      id,
      label: `${garment.info.fibre === 'silk' ? 'Silk' : 'Cotton'}, ${garment.info.dyeLabel}, ${h === 0 ? 'unaged' : `aged ${h} h`}`,
      fibre: garment.info.fibre,
      dye: garment.info.dyeLabel,
      ageingHours: h,
      sizeMm: [50, 50],
      maps: {
        diffuse: { path: `${dir}/diffuse.png`, colourSpace: 'srgb', channels: ['r', 'g', 'b'] },
        normal: { path: `${dir}/normal.png`, colourSpace: 'linear', channels: ['x', 'y', 'z'], encoding: 'unorm-tangent' },
        specular: { path: `${dir}/specular.png`, colourSpace: 'srgb', channels: ['r', 'g', 'b', 'f0'] },
        roughness: { path: `${dir}/roughness.png`, colourSpace: 'linear', channels: ['ax', 'ay', 'cos2rotation', 'sin2rotation'] },
      },
      // The swatches are photographed with the atlas's camera and light (the cast stays in the maps).
      captureIlluminant: CAPTURE_ILLUMINANT,
    });
  }

  stage('spectra + mockups');
  // HSI detail cube: int16 (noise can dip below 0), reflectance x 10000, BIP.
  const hsi = { cube: rich.detail.cube, pixelMm: scale.hsiPixelMm, atlasRect: hsiAtlasRect(garment, layout) };
  const envi = writeEnvi(hsi.cube, {
    interleave: 'bip',
    dataType: 2,
    byteOrder: 0,
    reflectanceScaleFactor: 10000,
    description: `fadeatlas demo ${garment.id}: ${garment.hsiPatch.widthMm} x ${garment.hsiPatch.heightMm} mm detail, ${hsi.pixelMm} mm/px`,
  });
  put('hsi/detail.hdr', envi.header);
  put('hsi/detail.raw', new Uint8Array(envi.data));

  stage('hsi');
  // Dated reference photographs.
  const photos: NonNullable<ObjectManifest['photos']> = [];
  const flat = (r: number): Float64Array => new Float64Array(FIBRE_WAVELENGTHS_NM.length).fill(r);
  const truthPhotos: object[] = [];
  for (const plan of garment.photos) {
    const photoCamera = new RichCapture(world, {
      illuminant: plan.illuminant,
      gain: plan.whiteBalanceGain,
      ageYears: plan.year - garment.info.madeYear,
      maxEffectiveDoseLuxHours: maxEffectiveDose,
    });
    const neutral = new CaptureColour(FIBRE_WAVELENGTHS_NM, [flat(0.18), flat(0.3)], plan.illuminant, plan.whiteBalanceGain);
    const e = neutral.endmemberLinear;
    const regionPanel = garment.panels.findIndex((p) => p.id === (plan.side === 'front' ? (garment.id === 'kimono' ? 'front-left' : 'bodice-front') : (garment.id === 'kimono' ? 'back' : 'bodice-back')));
    const photo = renderPhoto(garment, mesh, world, {
      side: plan.side,
      widthPx: scale.photoWidthPx,
      doseLuxHours: plan.doseFraction * doseToday,
      camera: photoCamera,
      greyLinear: [e[0] * 0.92, e[1] * 0.92, e[2] * 0.92],
      backdropLinear: [e[3] * 0.8, e[4] * 0.8, e[5] * 0.8],
      regionPanel,
      regionSt: garment.id === 'kimono' && plan.side === 'front' ? [0.45, 0.35, 0.85, 0.6] : [0.3, 0.3, 0.7, 0.7],
      seed: seed + plan.year,
    });
    const rel = `photos/${plan.id}.png`;
    png(rel, photo.width, photo.height, 3, photo.rgb);
    photos.push({ id: plan.id, date: String(plan.year), side: plan.side, path: rel, region: photo.region, greyPatch: photo.greyPatch, regionId: 'ground' });
    truthPhotos.push({ ...plan, doseMlxh: plan.doseFraction * garment.doseTodayMlxh, widthPx: photo.width, heightPx: photo.height });
  }

  stage('photos');
  // object.json
  const ageingDoseMlxh = ageDose(garment.ageing.hours);
  const d = garment.ageing.display;
  const displayMlxhPerYear = (d.illuminanceLux * d.hoursPerDay * d.daysPerYear) / LUX_HOURS_PER_MLXH;
  const manifest: ObjectManifest = {
    format: 'fadeatlas/1',
    id: garment.id,
    title: garment.info.title,
    date: garment.info.date,
    description: garment.info.description,
    credits:
      'Generated by tools/demo (fadeatlas) from a cloth model richer than the app\'s: two-constant Kubelka-Munk threads with a surface, ' +
      'stretched-exponential fading at rates that vary over the cloth, a coloured photoproduct and substrate yellowing; indigo and berberine ' +
      'absorption shapes and the fading rates fitted to RCE microfading data (g-patin/microfading, GPL-3.0). Not a scan of a real object.',
    licence: 'GPL-3.0-only',
    accession: garment.info.accession,
    model: {
      gltf: 'model.glb',
      metresPerUnit: 1,
      atlas: { path: 'atlas.png', widthPx: layout.sizePx, heightPx: layout.sizePx },
      captureIlluminant: CAPTURE_ILLUMINANT,
      // Issue 18: a cloth sheen over the BRDF: silk's a faint, narrow colourless one; cotton's broad and fuzzy.
      sheen: garment.info.fibre === 'silk' ? { colour: [0.3, 0.3, 0.3], roughness: 0.35 } : { colour: [0.15, 0.15, 0.15], roughness: 0.8 },
    },
    regions: garment.regions.map((r, i) => ({
      id: r.id,
      label: r.label,
      fugitive: r.fugitive,
      priority: r.priority,
      rule: { boxes: r.boxes.map((b) => ({ h: [...b.h], s: [...b.s], v: [...b.v] })) },
      ...(i === 0 ? { mockups: mockups.map((m) => m.id), spectra: `${stem}-ageing`, hyperspectral: 'detail' } : {}),
    })),
    mockups,
    spectra: [
      {
        id: `${stem}-ageing`,
        path: `spectra/${stem}-ageing.csv`,
        quantity: 'reflectance',
        series: garment.ageing.seriesHours.map((h) => ({ column: `h${h}`, ageingHours: h })),
        dyes: garment.endmembers.map((e) => ({ id: e.id, path: `spectra/endmember-${e.id}.csv` })),
      },
    ],
    ageing: {
      illuminanceLux: garment.ageing.illuminanceLux,
      hours: garment.ageing.hours,
      equivalence: { hours: garment.ageing.hours, displayYears: Math.round((ageingDoseMlxh / displayMlxhPerYear) * 100) / 100 },
      display: { ...d },
      // Issue 13 item 5: the substrate's yellowing with calendar time, a term of its own.
      substrateYellowing: substrateYellowingRecord(world),
    },
    hyperspectral: [
      {
        id: 'detail',
        header: 'hsi/detail.hdr',
        data: 'hsi/detail.raw',
        sizeMm: [garment.hsiPatch.widthMm, garment.hsiPatch.heightMm],
        region: 'ground',
        atlasRect: hsi.atlasRect.map((v) => Math.round(v * 1e6) / 1e6) as [number, number, number, number],
        // The patch straddles a light-protected edge (kimono: under the front overlap; dress: under
        // a bodice flap), so its best-kept part is evidence of "made".
        protected: true,
      },
    ],
    photos,
    camera: garment.id === 'kimono'
      ? { position: [0, 1.0, 3.4], target: [0, 1.0, 0], fovDeg: 38 }
      : { position: [0, 0.85, 2.9], target: [0, 0.8, 0], fovDeg: 38 },
    lights: [
      { type: 'spot', kelvin: 6600, intensity: 3, position: [1.5, 2.6, 2.2], target: [0, 1, 0], angleDeg: 35, penumbra: 0.35 },
      { type: 'ambient', kelvin: 6500, intensity: 0.25 },
    ],
  };
  put('object.json', JSON.stringify(manifest, null, 2) + '\n');

  // Ground truth (never served).
  const n = layout.sizePx;
  const mask = new Uint8Array(n * n);
  const exposure8 = new Uint8Array(n * n);
  for (let k = 0; k < n * n; k++) {
    mask[k] = atlas.labels[k] === 1 ? 255 : 0;
    exposure8[k] = Math.round(255 * atlas.exposure[k]);
  }
  const truthFiles: string[] = [];
  const tput = (rel: string, data: string | Uint8Array): void => {
    writeFileMkdir(join(truth, rel), data);
    truthFiles.push(rel);
  };
  writePng(join(truth, 'fugitive-mask.png'), n, n, 1, mask);
  writePng(join(truth, 'labels.png'), n, n, 1, atlas.labels);
  writePng(join(truth, 'exposure.png'), n, n, 1, exposure8);
  truthFiles.push('fugitive-mask.png', 'labels.png', 'exposure.png');
  tput('exposure.bin', new Uint8Array(atlas.exposure.buffer));
  tput('rate.bin', new Uint8Array(atlas.rate.buffer));
  // The detail's per-pixel truth (float32 / uint8 little-endian, pixel-major).
  const dt = rich.detail.truth;
  const pixels = dt.width * dt.height;
  const dyeCount = world.spec.dyes.length;
  const concentrations = new Float32Array(pixels * dyeCount);
  for (let p = 0; p < pixels; p++) concentrations.set(pixelConcentrationsToday(rich, p), p * dyeCount);
  const bytes = (a: Float32Array | Uint8Array): Uint8Array => new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
  tput('hsi-areas.f32', bytes(dt.areas));
  tput('hsi-concentrations.f32', bytes(concentrations));
  tput('hsi-exposure.f32', bytes(dt.exposure));
  tput('hsi-shade.f32', bytes(dt.shade));
  tput('hsi-rate.f32', bytes(dt.rateMultiplier));
  tput('hsi-labels.u8', bytes(dt.label));
  tput('hsi-truth.json', JSON.stringify({
    width: dt.width,
    height: dt.height,
    pixelMm: hsi.pixelMm,
    layout: 'little-endian, pixel-major: areas [p * endmembers.length + j] (as made), concentrations [p * dyes.length + d] (today, share of the recipe), exposure, shade, rate (multiplier), labels (1 = ground)',
    endmembers: garment.endmembers.map((e) => e.id),
    dyes: world.spec.dyes.map((d) => d.id),
    noise: 'additive N(0, hsiNoiseSigma(band)) plus multiplicative 0.3 %; then int16 x 10000',
  }, null, 2) + '\n');
  tput('atlas-probes.json', JSON.stringify(atlas.probes) + '\n');
  const truthJson = {
    id: garment.id,
    seed,
    scale: scale.name,
    atlasSizePx: n,
    gutterPx: layout.gutterPx,
    texelMm: layout.texelM * 1000,
    triangleCount: mesh.indices.length / 3,
    vertexCount: mesh.positions.length / 3,
    charts: garment.panels.map((p, i) => ({ panel: p.id, side: p.side, ...layout.charts[i] })),
    atlasBackgroundSrgb8: 28,
    captureIlluminant: CAPTURE_ILLUMINANT,
    whiteBalance: 'atlas: none (XYZ under the capture light straight to IEC 61966-2-1 sRGB; the app balances it); photos: Bradford to D65 times a gain error',
    doseTodayMlxh: doseToday / LUX_HOURS_PER_MLXH,
    doseTodayLuxHours: doseToday,
    doseRule: 'texel dose = exposure(texel) x doseToday; a photo of year Y uses doseFraction(Y) x doseToday; each dye fades by its rate times the cloth\'s rate multiplier there',
    dates: { made: garment.info.madeYear, today: garment.info.todayYear },
    physics: 'rich (tools/demo/richWorld.ts): the parameters are in rich.physics',
    dyes: world.spec.dyes.map((d) => ({
      id: d.id,
      label: garment.dyes.find((k) => k.id === d.id)?.label ?? d.id,
      kPerLuxHour: d.kPerLuxHour,
      beta: d.beta,
      concentration: d.concentration,
      product: d.product ? { yieldShare: d.product.yieldShare, kPerLuxHour: d.product.kPerLuxHour } : null,
    })),
    endmembers: garment.endmembers,
    mockupAbundance: Array.from(garment.mockupAbundance),
    ageing: { ...garment.ageing, doseMlxh: ageingDoseMlxh },
    photos: truthPhotos,
    regions: garment.regions,
    hsi: { panel: garment.panels[garment.hsiPatch.panelIndex].id, ...garment.hsiPatch, widthPx: hsi.cube.width, heightPx: hsi.cube.height },
    // The ground in the detail as made, today and in the future (mean CIELAB, D65, 2 deg), from the world itself.
    rich: richTruth(rich),
    files: { served: files, truth: truthFiles },
  };
  tput('truth.json', JSON.stringify(truthJson, null, 2) + '\n');
  stage('object.json + truth');
  return { files, triangles: mesh.indices.length / 3, ms: performance.now() - t0 };
}
