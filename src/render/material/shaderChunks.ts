// The GLSL files of shaders/ as named chunks for resolveIncludes, imported as text with Vite's
// `?raw`, and the two resolved FugitiveMaterial stages.
import colourSpace from '../../../shaders/colourSpace.glsl?raw';
import colourTransfer from '../../../shaders/colourTransfer.glsl?raw';
import common from '../../../shaders/common.glsl?raw';
import diffuse from '../../../shaders/diffuse.glsl?raw';
import distribution from '../../../shaders/distribution.glsl?raw';
import environment from '../../../shaders/environment.glsl?raw';
import fresnel from '../../../shaders/fresnel.glsl?raw';
import geometry from '../../../shaders/geometry.glsl?raw';
import lights from '../../../shaders/lights.glsl?raw';
import lobes from '../../../shaders/lobes.glsl?raw';
import modelPbr from '../../../shaders/modelPbr.glsl?raw';
import segmentation from '../../../shaders/segmentation.glsl?raw';
import sheen from '../../../shaders/sheen.glsl?raw';
import svbrdf from '../../../shaders/svbrdf.glsl?raw';
import tangentFrame from '../../../shaders/tangentFrame.glsl?raw';
import toneMapping from '../../../shaders/toneMapping.glsl?raw';
import fugitiveFrag from '../../../shaders/fugitive.frag?raw';
import fugitiveVert from '../../../shaders/fugitive.vert?raw';
import { resolveIncludes } from './includeResolver';

/** Chunk name (the file name without .glsl) → source. */
export const SHADER_CHUNKS: Readonly<Record<string, string>> = Object.freeze({
  colourSpace,
  colourTransfer,
  common,
  diffuse,
  distribution,
  environment,
  fresnel,
  geometry,
  lights,
  lobes,
  modelPbr,
  segmentation,
  sheen,
  svbrdf,
  tangentFrame,
  toneMapping,
});

export const FUGITIVE_VERTEX_SHADER = resolveIncludes(fugitiveVert, SHADER_CHUNKS);
export const FUGITIVE_FRAGMENT_SHADER = resolveIncludes(fugitiveFrag, SHADER_CHUNKS);
