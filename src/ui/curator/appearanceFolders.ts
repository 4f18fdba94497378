// The appearance state as curator folders: mode and time, materials and tiling (mockup variant and
// choice, each mockup's UV repeat), display conditions, light, tone mapping and the overlay. Every
// change goes through the host (api.setMode / setTime / setLight or setAppearance), never around it.
import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import type { CuratorPort } from './port';
import { environmentOf, type AdaptationSetting, type ModeName } from '../../render/modes';
import { ILLUMINANT_NAMES, parseSpdCsv } from '../../colour';
import type { ObjectScene } from '../../render/objectScene';

const MODES: ModeName[] = ['original', 'mockup', 'spectral', 'reference', 'future'];

/** Mounts the folders; the returned function unsubscribes them. */
const ADAPTATIONS: { label: string; value: AdaptationSetting }[] = [
  { label: 'eye (CAT16)', value: { mode: 'eye', transform: 'cat16' } },
  { label: 'eye (Bradford)', value: { mode: 'eye', transform: 'bradford' } },
  { label: 'camera (the light shows)', value: { mode: 'camera' } },
];

function adaptationLabel(a: AdaptationSetting): string {
  return a.mode === 'camera' ? ADAPTATIONS[2].label : a.transform === 'bradford' ? ADAPTATIONS[1].label : ADAPTATIONS[0].label;
}

export function mountAppearanceFolders(gui: GUI, host: CuratorPort): () => void {
  const a = host.appearance();
  const state = {
    mode: a.mode as ModeName,
    timeYears: a.timeYears,
    mockupVariant: a.mockupVariant,
    mockupId: a.mockupId ?? '(by timeline)',
    exposure: a.exposure,
    toneMapping: a.toneMapping,
    kelvin: a.light.kelvin,
    intensity: a.light.intensity,
    lightType: a.light.type,
    environment: environmentOf(a.light),
    diffuseOnly: a.diffuseOnly,
    overlay: a.overlay,
  };
  const pull = (): void => {
    const s = host.appearance();
    state.mode = s.mode;
    state.timeYears = s.timeYears;
    state.mockupVariant = s.mockupVariant;
    state.mockupId = s.mockupId ?? '(by timeline)';
    state.exposure = s.exposure;
    state.toneMapping = s.toneMapping;
    state.kelvin = s.light.kelvin;
    state.intensity = s.light.intensity;
    state.lightType = s.light.type;
    state.environment = environmentOf(s.light);
    state.diffuseOnly = s.diffuseOnly;
    state.overlay = s.overlay;
    all.forEach((c) => c.updateDisplay());
  };
  const all: Controller[] = [];
  const modeFolder = gui.addFolder('Mode and time');
  all.push(
    modeFolder.add(state, 'mode', MODES).onChange((m: ModeName) => {
      try {
        host.setMode(m);
      } catch (e) {
        host.alert([(e as Error).message]);
      }
      pull();
    }),
    modeFolder.add(state, 'timeYears', -250, 100, 0.5).name('time (years, − past)').onChange((t: number) => host.setTime(t)),
  );

  const materials = gui.addFolder('Materials and tiling');
  all.push(
    materials.add(state, 'mockupVariant', ['replace', 'keepPattern']).name('mockup variant').onChange((v: 'replace' | 'keepPattern') => host.setAppearance({ mockupVariant: v })),
  );
  const mockupCtrl = materials.add(state, 'mockupId', ['(by timeline)']).name('mockup').onChange((id: string) => host.setAppearance({ mockupId: id === '(by timeline)' ? null : id }));
  const tiling = document.createElement('div');
  tiling.className = 'curator-readout';
  materials.$children.append(tiling);

  const display = gui.addFolder('Display conditions');
  const conditions = { ...host.display() };
  const setDisplay = (): void => {
    try {
      host.setDisplay({ ...conditions }).catch((e: unknown) => host.alert([(e as Error).message]));
    } catch (e) {
      host.alert([(e as Error).message]);
    }
  };
  const displayCtrls = [
    display.add(conditions, 'illuminanceLux', 0, 500, 5).name('illuminance (lux)').onFinishChange(setDisplay),
    display.add(conditions, 'hoursPerDay', 0, 24, 0.5).name('hours per day').onFinishChange(setDisplay),
    display.add(conditions, 'daysPerYear', 0, 366, 1).name('days per year').onFinishChange(setDisplay),
  ];
  const displayText = document.createElement('div');
  displayText.className = 'curator-readout';
  display.$children.append(displayText);

  const light = gui.addFolder('Light and tone mapping');
  const BY_KELVIN = '(colour temperature)';
  const MEASURED = '(measured CSV)';
  const spectrum = { name: BY_KELVIN, adaptation: adaptationLabel(host.appearance().adaptation) };
  const setLight = (): void => {
    try {
      host.setLight({ kelvin: state.kelvin, intensity: state.intensity, type: state.lightType });
      spectrum.name = BY_KELVIN;
      spectrumCtrl.updateDisplay();
    } catch (e) {
      host.alert([(e as Error).message]);
    }
  };
  const setSpectrum = (name: string): void => {
    if (name === BY_KELVIN) return setLight();
    if (name === MEASURED) return;
    try {
      host.setLight({ spd: name, intensity: state.intensity, type: state.lightType });
      pull();
    } catch (e) {
      host.alert([(e as Error).message]);
    }
  };
  // A museum's own measured LED: a CSV of wavelength (nm) and relative power.
  const spdInput = document.createElement('input');
  spdInput.type = 'file';
  spdInput.accept = '.csv,text/csv';
  spdInput.addEventListener('change', () => {
    const file = spdInput.files?.[0];
    spdInput.value = '';
    if (!file) return;
    void file.text().then((text) => {
      try {
        const spd = parseSpdCsv(text, { source: file.name });
        host.setLight({ spd: { wavelengthsNm: [...spd.wavelengthsNm], values: [...spd.values] }, intensity: state.intensity, type: state.lightType });
        spectrum.name = MEASURED;
        host.alert([]);
        pull();
      } catch (e) {
        host.alert([(e as Error).message]);
      }
    });
  });
  const spectrumCtrl = light.add(spectrum, 'name', [BY_KELVIN, ...ILLUMINANT_NAMES, MEASURED]).name('light spectrum').onChange(setSpectrum);
  light.add({ load: () => spdInput.click() }, 'load').name('load a measured SPD (CSV)');
  light
    .add(spectrum, 'adaptation', ADAPTATIONS.map((a) => a.label))
    .name('adaptation')
    .onChange((label: string) => {
      const a = ADAPTATIONS.find((x) => x.label === label);
      if (a) host.setAdaptation(a.value);
    });
  all.push(
    light.add(state, 'kelvin', 1800, 10000, 50).name('key light (K)').onChange(setLight),
    light.add(state, 'intensity', 0, 10, 0.1).name('intensity').onChange(setLight),
    light.add(state, 'lightType', ['spot', 'directional', 'point']).name('type').onChange(setLight),
    // Issue 18: the gallery room's light in the key light's colour; 0 is the paper's reproduction (spot + ambient).
    light.add(state, 'environment', 0, 3, 0.05).name('environment (0: paper)').onChange((v: number) => {
      try { host.setLight({ environment: v }); } catch (e) { host.alert([(e as Error).message]); }
    }),
    light.add(state, 'exposure', 0.1, 4, 0.05).onChange((x: number) => host.setAppearance({ exposure: x })),
    light.add(state, 'toneMapping', ['none', 'pbrNeutral']).name('tone mapping').onChange((t: 'none' | 'pbrNeutral') => host.setAppearance({ toneMapping: t })),
    light.add(state, 'diffuseOnly').name('diffuse only').onChange((on: boolean) => host.setAppearance({ diffuseOnly: on })),
    light.add(state, 'overlay').name('segmentation overlay').onChange((on: boolean) => host.setAppearance({ overlay: on })),
  );

  const onObject = (scene: ObjectScene): void => {
    state.mockupId = host.appearance().mockupId ?? '(by timeline)';
    mockupCtrl.options(['(by timeline)', ...scene.mockups.map((m) => m.spec.id)]);
    tiling.replaceChildren(
      ...(scene.mockups.length ? scene.mockups : []).map((m) => {
        const row = document.createElement('div');
        row.textContent = `${m.spec.id}: ${m.spec.sizeMm[0]} x ${m.spec.sizeMm[1]} mm swatch, tiles ${m.uvRepeat[0].toFixed(1)} x ${m.uvRepeat[1].toFixed(1)} per UV unit`;
        return row;
      }),
    );
    if (!scene.mockups.length) tiling.textContent = 'This object has no mockups.';
    Object.assign(conditions, host.display());
    displayCtrls.forEach((c) => c.updateDisplay());
    const d = scene.manifest.ageing?.display;
    displayText.textContent = d
      ? `object.json ageing.display: ${d.illuminanceLux} lux, ${d.hoursPerDay} h/day, ${d.daysPerYear} days/year`
      : 'Not stated in object.json: the defaults are 50 lux, 8 h/day, 300 days/year.';
    const sp = host.spectral();
    if (sp) displayText.textContent += ` · dose today ${(sp.todayDoseLuxHours / 1e6).toFixed(2)} Mlx·h`;
    pull();
  };
  const offObject = host.onObjectChange(onObject);
  const offFrame = host.viewer.onFrame(() => {
    // Follow changes made elsewhere (visitor controls, the chart) without a feedback loop.
    const s = host.appearance();
    if (s.mode !== state.mode || s.timeYears !== state.timeYears || s.light.kelvin !== state.kelvin || s.overlay !== state.overlay || s.diffuseOnly !== state.diffuseOnly) pull();
  });
  [modeFolder, materials, display, light].forEach((f) => f.close());
  return () => {
    offObject();
    offFrame();
  };
}
