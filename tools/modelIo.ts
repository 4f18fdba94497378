// The one glTF reader setup of the tools: a NodeIO with every extension the browser path reads
// (KHR_texture_transform, Draco, meshopt, materials variants, sheen, ...) and their decoders.
// `init` reads exports with it, `bake` and `validate` read object models with it (glbMesh.ts).
import { createRequire } from 'node:module';
import { Logger, NodeIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { MeshoptDecoder } from 'meshoptimizer';

// draco3dgltf is CommonJS without type declarations; only the decoder factory is used.
const draco3d = createRequire(import.meta.url)('draco3dgltf') as { createDecoderModule(): Promise<unknown> };

let io: Promise<NodeIO> | undefined;

/** One NodeIO for the process: the Draco decoder is a WASM module worth instantiating once. */
export function modelIo(): Promise<NodeIO> {
  io ??= (async () => {
    await MeshoptDecoder.ready;
    return new NodeIO()
      .setLogger(new Logger(Logger.Verbosity.ERROR))
      .registerExtensions(ALL_EXTENSIONS)
      .registerDependencies({
        'draco3d.decoder': await draco3d.createDecoderModule(),
        'meshopt.decoder': MeshoptDecoder,
      });
  })();
  return io;
}
