// Child process of tools/floatDecode.ts: decodes one OpenEXR or Radiance HDR file read from stdin
// (argv: exr | hdr) with the app's float decoder and writes width, height (uint32 little-endian)
// and the RGBA8 pixels to stdout. A file it cannot read: the reason on stderr, exit status 2.
import { decodeFloatImage } from '../src/render/floatImage';

const kind = process.argv[2];
if (kind !== 'exr' && kind !== 'hdr') {
  process.stderr.write(`floatDecodeChild: expected exr or hdr, got ${kind}`);
  process.exit(2);
}
const chunks: Buffer[] = [];
for await (const c of process.stdin) chunks.push(c as Buffer);
const input = Buffer.concat(chunks);
try {
  const { width, height, data } = await decodeFloatImage({ kind, bytes: input.buffer.slice(input.byteOffset, input.byteOffset + input.byteLength) as ArrayBuffer, srgbStorage: true });
  const head = Buffer.alloc(8);
  head.writeUInt32LE(width, 0);
  head.writeUInt32LE(height, 4);
  process.stdout.write(head);
  process.stdout.write(data, () => process.exit(0));
} catch (e) {
  process.stderr.write((e as Error).message);
  process.exit(2);
}
