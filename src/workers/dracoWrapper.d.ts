// three.js's Draco glTF decoder wrapper (a UMD script, imported through the bundler's CommonJS interop).
declare module 'three/examples/jsm/libs/draco/gltf/draco_wasm_wrapper.js' {
  const DracoDecoderModule: (options: { wasmBinary: ArrayBuffer }) => Promise<unknown>;
  export default DracoDecoderModule;
}
