// init's defaults and the model files it reads, without its code: the page imports these alone, so
// glTF-Transform stays in the init worker's bundle.

export const DEFAULT_ATLAS_SIZE = 2048;

/** The model files init reads (.gltf with its .bin and images, .obj with its .mtl and images). */
export const MODEL_EXTENSIONS = ['.glb', '.gltf', '.obj'] as const;
