// How init reads the files a model names (a .gltf's .bin and images, an .obj's .mtl and pages):
// the CLI from the model's folder, the browser from the dropped files.

/** The bytes of a file named relative to the model's folder, or null when there is no such file. */
export type ReadFile = (path: string) => Promise<Uint8Array | null>;
