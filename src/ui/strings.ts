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
  dropHint: 'Drop an object folder (or its object.json with its files) to open it',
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

