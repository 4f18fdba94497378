// Every piece of visitor-facing text, in one place, so a museum can translate the app by editing
// this file alone. Keys are stable; values are plain text (always set with textContent).
import type { ModeName } from '../render/modes';
export const STRINGS = {
  appName: 'fadeatlas',
  language: 'en',
  skipToControls: 'Skip to the controls',
  loading: 'Loading…',
  objectLabel: 'Object',
  controlsLabel: 'Controls',
  noObjects: 'No objects are listed in datasets/index.json. Run `npm run demo` to create the built-in demo objects.',
  loadFailed: 'Could not open this object:',
  droppedObject: 'from your files',
  openFiles: 'Open an object folder…',
  dropHint: 'Drop an object folder (or its object.json with its files) to open it, or a model (.glb, .gltf with its files, .obj with its .mtl and images) to make one',
  noObjectInDrop: (count: number) => `The dropped files hold neither an object.json nor a model (got ${count} file${count === 1 ? '' : 's'}). Drop an object folder, or a model to make one: a .glb, a .gltf with its .bin and images, or an .obj with its .mtl and images.`,
  severalModels: (names: string[]) => `The dropped files hold ${names.length} models (${names.join(', ')}): drop one model at a time.`,
  curatorFailed: 'The object was made, but the curator workbench could not open on it:',
  initRunning: (name: string) => `Making an object from ${name}`,
  initDone: (name: string, seconds: number, regions: number) => `Made an object from ${name} in ${seconds.toFixed(1)} s: ${regions} proposed region${regions === 1 ? '' : 's'}, none fugitive yet. Tune them in the curator and export the folder.`,
  keptPrevious: 'The object that was open before is still shown.',
  spectralUnavailable: 'The spectral modes are not available for this object:',
  gpuCopyReplaced: 'A compressed texture of this object could not be used; its image is shown instead (the colours are the same, it only takes more memory):',
  restoreFailed: 'The display was reset and the object could not be read again. Reload the page to see it.',
  webglMissing: 'This browser cannot draw 3D graphics (WebGL 2 is not available).',
  summaryReady: (title: string) => `${title}, shown as it looks today.`,
  summaryLoading: (title: string) => `Loading ${title}…`,
  summaryState: (title: string, mode: string, when: string, kelvin: number) =>
    `${title}: ${mode}, ${when}, under ${kelvin} K light.`,

  modesLabel: 'What to show',
  modes: {
    original: { label: 'Today', help: 'The object as it was photographed for the 3D scan, with its fading.' },
    mockup: { label: 'Restored (mockup)', help: 'The faded areas take the colour and weave of a new sample dyed the same way.' },
    spectral: { label: 'Restored (spectral)', help: 'The dyes measured in a hyperspectral image, put back to their strength at the chosen time.' },
    reference: { label: 'As photographed in', help: 'The faded areas take the colour they had in an archive photograph of that year.' },
    future: { label: 'Future', help: 'The dyes after more years on display under the chosen conditions.' },
  } satisfies Record<ModeName, { label: string; help: string }>,
  diffuseOnly: 'Colour only (no lighting)',

  timelineLabel: 'Time',
  timeToday: 'today',
  timeMade: (year: string) => `made ${year}`,
  timeYearsAgo: (n: number) => `${n.toFixed(n < 10 ? 1 : 0)} years ago`,
  timeYearsAhead: (n: number, lux: number) => `+${n.toFixed(n < 10 ? 1 : 0)} years at ${lux} lux`,
  extrapolated: 'beyond the measured ageing (model)',
  extrapolatedShort: 'extrapolated',
  /** A predicted CIEDE2000 against today with its band, e.g. "ΔE00 3.2 ± 0.4 vs today (95 %: 2.9–3.7)". */
  predictedChange: (mid: number, lo: number, hi: number, level: number) =>
    `ΔE00 ${mid.toFixed(1)} ± ${(Math.max(hi - mid, mid - lo)).toFixed(1)} vs today (${Math.round(level * 100)} %: ${lo.toFixed(1)}–${hi.toFixed(1)})`,
  curveLabel: (level: number) => `predicted colour change against today, with its ${Math.round(level * 100)} % band`,
  madeFromProtected: (what: string) => `"Made" from light-protected evidence: ${what}.`,
  madeFromKinetics: 'No light-protected evidence: "made" is the unaged mockup, reached by running the fitted kinetics back from today (an estimate).',
  modelSample: (stride: number, w: number, h: number, fullW: number, fullH: number, fullBytes: number) =>
    `The hyperspectral scan (${fullW} × ${fullH} px, ${(fullBytes / 2 ** 30).toFixed(2)} GiB as numbers) is larger than this page may load: the model reads the bake's sample of it, one pixel in ${stride} × ${stride} (${w} × ${h} px), so its colour statistics are those of the sample; the detail panel's maps show the whole scan.`,
  madeFromDetail: '"Made" is the best-kept part of the hyperspectral detail (not marked light-protected: an assumption).',
  aboutModel: 'About the model',
  modelReciprocity:
    'Dose is counted in lux hours by reciprocity: 50 lux for 1000 hours is taken to fade as much as 500 lux for 100 hours. ' +
    'Accelerated ageing relies on it; it can fail at low light and with intermittent display, so the years shown are an estimate for display, not a measurement.',
  modelWeighting: (lamp: string, display: string, b: number, source: string) =>
    `Doses are weighted by spectrum (CIE 157:2004, b = ${b} per nm${source ? `, ${source}` : ''}): lux hours under the ageing lamp (${lamp}) are converted into those under the display light (${display}) that do the same damage.`,
  modelUnweighted: 'Doses are plain lux hours: the ageing lamp and the display light are taken to do the same damage per lux hour (no spectral weighting given).',
  modelMixingKs: (ks: string, areal: string, product: boolean, stated: boolean) =>
    `Dyes are read as concentrations inside the fibre (single-constant Kubelka-Munk): each dye's absorption adds, and fading lowers its concentration. ${stated ? 'The object\'s record asks for it' : 'Chosen because it reproduces the mockup\'s measured ageing series better than areas of dyed and undyed fibre'} (reflectance RMSE ${ks} against ${areal}).` +
    (product ? ' The series also shows a change the dyes alone do not explain (a coloured product of fading): it is counted as forming with the dye lost, and held at its largest measured amount beyond the last aged mockup.' : ''),
  modelMixingAreal: (ks: string | null, areal: string, stated: boolean) =>
    `Dyed and undyed fibre are read as areas side by side (linear mixing): ${stated ? `the object's record asks for it (reflectance RMSE over the ageing series ${areal}${ks ? `, Kubelka-Munk ${ks}` : ''})` : ks ? `it reproduces the mockup's measured ageing series better than Kubelka-Munk concentrations (reflectance RMSE ${areal} against ${ks})` : 'the object gives no single-dye swatch to read concentrations by'}.`,
  modelDoseDisagreement: (doses: string, used: string, weighted: string) =>
    `The dyes disagree about the light the object has had (${doses}): one of them is not described by its curve (a coloured product of fading in the same band can make a dye look slower). Today is placed by ${used} alone, whose curve pins the dose best (their weighted mean would be ${weighted}).`,
  modelYellowing: (ageYears: number, ksAt400: string, source: string) =>
    `The undyed fibre itself yellows with age, whatever the light (protected parts too): a term of its own, K/S ${ksAt400} per year at 400 nm${source ? ` (${source})` : ''}, not folded into the dyes' rates. The scan is taken as ${ageYears} years old: "made" is the fibre before any yellowing, and the future adds a year's worth for each calendar year.`,
  modelYellowingNotApplied: (ageYears: number) =>
    `The record gives the fibre's yellowing with age (${ageYears} years), but it is a Kubelka-Munk term and the dyes here are read as areas, so it is left out: "made" keeps today's yellowing and the future adds none.`,
  modelNoYellowing: 'No yellowing of the fibre with age is given: any is read as part of the dyes\' state (a yellowed ground reads as a little more yellow dye), and "made" keeps it.',
  modelKinetics: (parts: string) => `Each dye follows the kinetics fitted to the mockup's ageing series (chosen by AICc): ${parts}. Beyond the last aged mockup the curve is that law extrapolated (hatched on the timeline).`,
  modelBand: (level: number) =>
    `The band and the ± on each predicted ΔE00 are the ${Math.round(level * 100)} % range the measurement noise of the ageing series allows (bootstrap); they leave out the choice of law, reciprocity failure, humidity, temperature and pollutants.`,
  justNoticeable: 'first noticeable fading',

  lightLabel: 'Light',
  lightPresets: {
    led: 'Museum LED 3000 K',
    halogen: 'Halogen 3500 K',
    daylight: 'Daylight 6600 K',
  },
  kelvinLabel: 'Colour temperature',
  kelvinValue: (k: number) => `${k} K`,
  kelvinOfSpectrum: (k: number, spd: string) => `${k} K (${spd} spectrum)`,

  aboutObject: 'About this object',
  credits: 'Credits',
  licence: 'Licence',
  accession: 'Accession number',

  detailTitle: 'Measured detail',
  detailMapsTitle: 'Unmixed maps of the whole scan (zoom and pan)',
  detailSize: (wCm: number, hCm: number) => `${wCm} × ${hCm} cm, hyperspectral image`,

  compareLabel: 'Compare',
  compareOff: 'Compare two states',
  compareOn: 'Stop comparing',
  compareHandle: 'Drag to compare',
  resetView: 'Reset view',
} as const;

