// Array sizes shared by FugitiveMaterial's uniforms, its shaders (injected as defines) and the CPU
// twin: one definition, so the GLSL arrays can never disagree with the typed arrays behind them.

/** Direct lights (spot, point, directional) evaluated per fragment. */
export const MAX_LIGHTS = 4;
/** Region slots of the segmentation atlas a material shades (fugitive first). */
export const MAX_REGIONS = 4;
/** Samples of the region's fading curve (issue 14's per-texel restoration): the spectral model builds that many. */
export { FADING_CURVE_SAMPLES as FADE_CURVE_SAMPLES } from '../../spectral/timeline/fadingCurve';
