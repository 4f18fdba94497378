// A minimal uncompressed TIFF writer for the streaming tests, independent of geotiff.js: uint16
// samples, little-endian, in strips (chunky or planar) or in tiles, so every layout the streaming
// reader must handle can be generated from known values.
export interface TiffLayout {
  rowsPerStrip?: number;
  tile?: [number, number];
  planar?: boolean;
}

export function writeTiffU16(width: number, height: number, bands: number, value: (x: number, y: number, b: number) => number, layout: TiffLayout): Uint8Array {
  const planar = layout.planar ?? false;
  const [bw, bh] = layout.tile ?? [width, layout.rowsPerStrip ?? height];
  const across = Math.ceil(width / bw);
  const down = Math.ceil(height / bh);
  const planes = planar ? bands : 1;
  const perBlockSamples = planar ? 1 : bands;
  const blocks: Uint8Array[] = [];
  for (let s = 0; s < planes; s++) {
    for (let ty = 0; ty < down; ty++) {
      for (let tx = 0; tx < across; tx++) {
        // Tiles are full size (padded with zeros); the last strip holds only the rows left.
        const rows = layout.tile ? bh : Math.min(bh, height - ty * bh);
        const out = new Uint16Array(bw * rows * perBlockSamples);
        for (let r = 0; r < rows; r++) {
          for (let c = 0; c < bw; c++) {
            const x = tx * bw + c;
            const y = ty * bh + r;
            if (x >= width || y >= height) continue;
            for (let k = 0; k < perBlockSamples; k++) out[(r * bw + c) * perBlockSamples + k] = value(x, y, planar ? s : k);
          }
        }
        blocks.push(new Uint8Array(out.buffer));
      }
    }
  }
  const SHORT = 3;
  const LONG = 4;
  const tags: [number, number, number[]][] = [
    [256, LONG, [width]],
    [257, LONG, [height]],
    [258, SHORT, Array(bands).fill(16)],
    [259, SHORT, [1]],
    [262, SHORT, [1]],
    [277, SHORT, [bands]],
    [284, SHORT, [planar ? 2 : 1]],
    [339, SHORT, Array(bands).fill(1)],
  ];
  const offsetsTag = layout.tile ? 324 : 273;
  const countsTag = layout.tile ? 325 : 279;
  tags.push([offsetsTag, LONG, blocks.map(() => 0)], [countsTag, LONG, blocks.map((b) => b.length)]);
  if (layout.tile) tags.push([322, LONG, [bw]], [323, LONG, [bh]]);
  else tags.push([278, LONG, [bh]]);
  tags.sort((a, b) => a[0] - b[0]);
  const ifdSize = 2 + tags.length * 12 + 4;
  const arrays = tags.map(([, type, v]) => (v.length * (type === SHORT ? 2 : 4) > 4 ? v.length * (type === SHORT ? 2 : 4) : 0));
  let at = 8 + ifdSize;
  const arrayOffsets = arrays.map((n) => {
    const o = at;
    at += n + (n % 2);
    return o;
  });
  const dataStart = at;
  const total = dataStart + blocks.reduce((s, b) => s + b.length, 0);
  const bytes = new Uint8Array(total);
  const view = new DataView(bytes.buffer);
  bytes[0] = 0x49;
  bytes[1] = 0x49;
  view.setUint16(2, 42, true);
  view.setUint32(4, 8, true);
  let blockAt = dataStart;
  const blockOffsets = blocks.map((b) => {
    bytes.set(b, blockAt);
    const o = blockAt;
    blockAt += b.length;
    return o;
  });
  view.setUint16(8, tags.length, true);
  tags.forEach(([tag, type, v], i) => {
    const values = tag === offsetsTag ? blockOffsets : v;
    const e = 10 + i * 12;
    view.setUint16(e, tag, true);
    view.setUint16(e + 2, type, true);
    view.setUint32(e + 4, values.length, true);
    const size = type === SHORT ? 2 : 4;
    const base = arrays[i] > 0 ? arrayOffsets[i] : e + 8;
    if (arrays[i] > 0) view.setUint32(e + 8, base, true);
    values.forEach((x, k) => (size === 2 ? view.setUint16(base + 2 * k, x, true) : view.setUint32(base + 4 * k, x, true)));
  });
  return bytes;
}
