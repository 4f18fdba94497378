// The app's mode vocabulary: the mode names, the key light and the appearance state one view is
// drawn from. It lives here, not under app/, because render (applyAppearance) and ui (labels,
// curator) read it too; app builds its store on it. Adding a mode starts with MODE_NAMES.
import type { LightSource } from '../colour';

/** Every mode, in the order the visitor's buttons show them. */
export const MODE_NAMES = ['original', 'mockup', 'spectral', 'reference', 'future'] as const;
export type ModeName = (typeof MODE_NAMES)[number];

export function isModeName(value: unknown): value is ModeName {
  return typeof value === 'string' && (MODE_NAMES as readonly string[]).includes(value);
}

export interface LightSetting {
  /** The light's colour temperature; with `spd`, the nominal CCT shown to visitors. */
  kelvin: number;
  intensity: number;
  type: 'spot' | 'directional' | 'point';
  /** The light's spectrum, when it is not a colour temperature on its locus: a CIE name ('LED-B2', 'FL2') or a measured SPD. */
  spd?: string | { wavelengthsNm: number[]; values: number[] };
  /**
   * Issue 18: the gallery environment's intensity (a room lit in the key light's colour, in units of
   * an ambient term's radiance); absent: DEFAULT_ENVIRONMENT_INTENSITY. 0 is the paper's reproduction
   * (the key spot plus the object's ambient term, as its figures were made).
   */
  environment?: number;
}

/** The gallery environment's default intensity (absent `environment`). */
export const DEFAULT_ENVIRONMENT_INTENSITY = 0.35;

/** The environment intensity a setting asks for. */
export function environmentOf(light: Pick<LightSetting, 'environment'>): number {
  return light.environment ?? DEFAULT_ENVIRONMENT_INTENSITY;
}

/** The paper's reproduction preset: one spot at 3500 K or 6600 K plus the ambient term, no environment. */
export function paperLightPreset(kelvin: 3500 | 6600): LightSetting {
  return { kelvin, intensity: 3, type: 'spot', environment: 0 };
}

/**
 * How the rendered colours are adapted to the light. 'camera': as a photograph with a daylight
 * white balance (the light's cast shows). 'eye': a chromatic-adaptation transform (CAT16 or
 * Bradford) to the light's white, as a visitor's eye adapts; `degree` 0..1, default from the
 * display illuminance (CIECAM02's degree of adaptation: incomplete in a dim gallery).
 */
export type AdaptationSetting = { mode: 'camera' } | { mode: 'eye'; transform: 'cat16' | 'bradford'; degree?: number };

/** The visitor default: the eye, by CAT16, adapted as far as a gallery's light level allows. */
export const DEFAULT_ADAPTATION: Readonly<AdaptationSetting> = Object.freeze({ mode: 'eye', transform: 'cat16' });

/** The light a setting describes, as the colour module's LightSource (the same spectrum in every path). */
export function lightSourceOf(light: Pick<LightSetting, 'kelvin' | 'spd'>): LightSource {
  return light.spd !== undefined ? { spd: light.spd } : { kelvin: light.kelvin };
}

/** CIECAM02's degree of adaptation for a surround lit at `illuminanceLux` (adapting luminance: a 20 % grey). */
export function degreeOfAdaptation(illuminanceLux: number): number {
  const la = (Math.max(0, illuminanceLux) * 0.2) / Math.PI;
  return Math.min(1, Math.max(0, 1 - (1 / 3.6) * Math.exp((-la - 42) / 92)));
}

/** The key light when an object states none: a 3500 K halogen spot (the paper's gallery light). */
export const DEFAULT_KEY_LIGHT: Readonly<LightSetting> = Object.freeze({ kelvin: 3500, intensity: 3, type: 'spot' });

export type MockupVariant = 'replace' | 'keepPattern';

export interface AppearanceState {
  mode: ModeName;
  /** Reference mode: the photo shown (defaults to the first). */
  photoId: string | null;
  diffuseOnly: boolean;
  overlay: boolean;
  /** Years relative to today (negative = past). */
  timeYears: number;
  mockupVariant: MockupVariant;
  /** Mockup mode: a fixed mockup instead of the one the timeline picks. */
  mockupId: string | null;
  light: LightSetting;
  adaptation: AdaptationSetting;
  exposure: number;
  toneMapping: 'none' | 'pbrNeutral';
}

export function defaultAppearance(): AppearanceState {
  return {
    mode: 'original',
    photoId: null,
    diffuseOnly: false,
    overlay: false,
    timeYears: 0,
    mockupVariant: 'keepPattern',
    mockupId: null,
    light: { ...DEFAULT_KEY_LIGHT },
    adaptation: { ...DEFAULT_ADAPTATION },
    exposure: 1,
    toneMapping: 'none',
  };
}
