// A tiny deterministic glTF 2.0 binary writer for one indexed triangle mesh: POSITION, NORMAL,
// TANGENT, TEXCOORD_0 and uint32 indices, one material, no image (the atlas ships as its own PNG).
// Same arrays in, same bytes out: key order is fixed and nothing depends on time or environment.

export interface GlbMesh {
  positions: Float32Array;
  normals: Float32Array;
  tangents: Float32Array;
  uvs: Float32Array;
  indices: Uint32Array;
  name: string;
  materialName: string;
}

const align4 = (n: number): number => (n + 3) & ~3;

function minMax(a: Float32Array, comps: number): { min: number[]; max: number[] } {
  const min = new Array(comps).fill(Infinity);
  const max = new Array(comps).fill(-Infinity);
  for (let i = 0; i < a.length; i += comps) {
    for (let c = 0; c < comps; c++) {
      const v = a[i + c];
      if (v < min[c]) min[c] = v;
      if (v > max[c]) max[c] = v;
    }
  }
  // Math.fround keeps the JSON values equal to the stored float32s.
  return { min: min.map(Math.fround), max: max.map(Math.fround) };
}

export function writeGlb(mesh: GlbMesh): Uint8Array {
  const parts: Array<{ data: Uint8Array; target: number }> = [
    { data: new Uint8Array(mesh.positions.buffer, mesh.positions.byteOffset, mesh.positions.byteLength), target: 34962 },
    { data: new Uint8Array(mesh.normals.buffer, mesh.normals.byteOffset, mesh.normals.byteLength), target: 34962 },
    { data: new Uint8Array(mesh.tangents.buffer, mesh.tangents.byteOffset, mesh.tangents.byteLength), target: 34962 },
    { data: new Uint8Array(mesh.uvs.buffer, mesh.uvs.byteOffset, mesh.uvs.byteLength), target: 34962 },
    { data: new Uint8Array(mesh.indices.buffer, mesh.indices.byteOffset, mesh.indices.byteLength), target: 34963 },
  ];
  const bufferViews: object[] = [];
  let offset = 0;
  for (const p of parts) {
    bufferViews.push({ buffer: 0, byteOffset: offset, byteLength: p.data.byteLength, target: p.target });
    offset = align4(offset + p.data.byteLength);
  }
  const binLength = offset;
  const vertexCount = mesh.positions.length / 3;
  const pos = minMax(mesh.positions, 3);
  const json = {
    asset: { version: '2.0', generator: 'fadeatlas tools/demo' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0, name: mesh.name }],
    meshes: [
      {
        name: mesh.name,
        primitives: [{ attributes: { POSITION: 0, NORMAL: 1, TANGENT: 2, TEXCOORD_0: 3 }, indices: 4, material: 0, mode: 4 }],
      },
    ],
    materials: [
      {
        name: mesh.materialName,
        pbrMetallicRoughness: { baseColorFactor: [1, 1, 1, 1], metallicFactor: 0, roughnessFactor: 0.85 },
        doubleSided: true,
      },
    ],
    accessors: [
      { bufferView: 0, componentType: 5126, count: vertexCount, type: 'VEC3', min: pos.min, max: pos.max },
      { bufferView: 1, componentType: 5126, count: vertexCount, type: 'VEC3' },
      { bufferView: 2, componentType: 5126, count: vertexCount, type: 'VEC4' },
      { bufferView: 3, componentType: 5126, count: vertexCount, type: 'VEC2' },
      { bufferView: 4, componentType: 5125, count: mesh.indices.length, type: 'SCALAR' },
    ],
    bufferViews,
    buffers: [{ byteLength: binLength }],
  };
  let jsonText = JSON.stringify(json);
  while (jsonText.length % 4 !== 0) jsonText += ' ';
  const jsonBytes = new TextEncoder().encode(jsonText);
  const total = 12 + 8 + jsonBytes.byteLength + 8 + binLength;
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true); // 'glTF'
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonBytes.byteLength, true);
  view.setUint32(16, 0x4e4f534a, true); // 'JSON'
  out.set(jsonBytes, 20);
  const binStart = 20 + jsonBytes.byteLength;
  view.setUint32(binStart, binLength, true);
  view.setUint32(binStart + 4, 0x004e4942, true); // 'BIN\0'
  parts.forEach((p, i) => out.set(p.data, binStart + 8 + (bufferViews[i] as { byteOffset: number }).byteOffset));
  return out;
}
