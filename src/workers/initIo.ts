// The glTF reader of init in the browser: a WebIO with every extension (as the CLI's NodeIO,
// tools/modelIo.ts) and the decoders the app already serves from its own origin: meshopt from
// three.js's module (bundled), Draco from three.js's glTF decoder build in decoders/draco/ (its
// WASM fetched from there), loaded only when a model needs it. No CDN.
import { Logger, WebIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';

type DracoFactory = (options: { wasmBinary: ArrayBuffer }) => Promise<unknown>;

/** Reads `bytes`' glTF JSON header for the extensions it uses (GLB or .gltf; [] when unreadable). */
function extensionsUsed(bytes: Uint8Array): string[] {
  try {
    let text: string;
    if (bytes[0] === 0x67 && bytes[1] === 0x6c && bytes[2] === 0x54 && bytes[3] === 0x46) {
      const length = new DataView(bytes.buffer, bytes.byteOffset).getUint32(12, true);
      text = new TextDecoder().decode(bytes.subarray(20, 20 + length));
    } else text = new TextDecoder().decode(bytes);
    const json = JSON.parse(text) as { extensionsUsed?: unknown };
    return Array.isArray(json.extensionsUsed) ? json.extensionsUsed.filter((e): e is string => typeof e === 'string') : [];
  } catch {
    return [];
  }
}

/** A WebIO for this model; `decoderBase` is the app's decoders/ folder URL. */
export async function initIo(model: Uint8Array, decoderBase: string): Promise<WebIO> {
  await MeshoptDecoder.ready;
  const deps: Record<string, unknown> = { 'meshopt.decoder': MeshoptDecoder };
  if (extensionsUsed(model).includes('KHR_draco_mesh_compression')) {
    // three.js's wrapper is a UMD script; the bundler gives its module.exports as the default.
    const wrapper = (await import('three/examples/jsm/libs/draco/gltf/draco_wasm_wrapper.js')) as { default: DracoFactory };
    const response = await fetch(new URL('draco/draco_decoder.wasm', decoderBase));
    if (!response.ok) throw new Error(`the Draco decoder (decoders/draco/draco_decoder.wasm) could not be fetched: HTTP ${response.status}`);
    deps['draco3d.decoder'] = await wrapper.default({ wasmBinary: await response.arrayBuffer() });
  }
  return new WebIO().setLogger(new Logger(Logger.Verbosity.ERROR)).registerExtensions(ALL_EXTENSIONS).registerDependencies(deps);
}
