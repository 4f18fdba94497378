// The CLI's OpenEXR / Radiance HDR decode runs in a child process with a time limit (as the page's
// worker has one): the same pixels as the decoder run in-process, the parser's own reason for a file
// it cannot read, and a decode past its limit killed and refused by name.
import { describe, expect, it } from 'vitest';
import { DataTexture, FloatType, RGBAFormat } from 'three';
import { EXRExporter } from 'three/addons/exporters/EXRExporter.js';
import { decodeFloatImageLimited } from '../../../tools/floatDecode';
import { decodeFloatImage } from '../../../src/render/floatImage';

const W = 64;
async function exrFile(): Promise<Uint8Array> {
  const f = new Float32Array(W * W * 4);
  for (let i = 0; i < W * W; i++) {
    f[i * 4] = (i % W) / W;
    f[i * 4 + 1] = Math.floor(i / W) / W;
    f[i * 4 + 2] = 0.25;
    f[i * 4 + 3] = 1;
  }
  return new EXRExporter().parse(new DataTexture(f, W, W, RGBAFormat, FloatType), { type: FloatType });
}

describe('the CLI decodes float atlases in a child process with a time limit', () => {
  it('gives the same pixels as the decoder in-process', async () => {
    const bytes = await exrFile();
    const child = await decodeFloatImageLimited('exr', bytes);
    const own = await decodeFloatImage({ kind: 'exr', bytes: bytes.slice().buffer as ArrayBuffer, srgbStorage: true });
    expect([child.width, child.height]).toEqual([W, W]);
    expect(Buffer.from(child.data).equals(Buffer.from(own.data))).toBe(true);
  }, 60_000);

  it("passes on the parser's reason for a file it cannot read", async () => {
    const bytes = (await exrFile()).slice(0, 400); // the header, then nothing
    await expect(decodeFloatImageLimited('exr', bytes)).rejects.toThrow(/is not a readable OpenEXR file/);
  }, 60_000);

  it('kills a decode that runs past its limit and says so', async () => {
    const t0 = performance.now();
    await expect(decodeFloatImageLimited('exr', await exrFile(), 50)).rejects.toThrow(/took over 0\.05 s to decode as OpenEXR; refused/);
    expect(performance.now() - t0).toBeLessThan(5000);
  }, 60_000);
});
