// init's image decoder in the browser (a Worker): PNG with fast-png, as the CLI decodes it, so a PNG
// texture gives the same bytes in both; JPEG and WebP with the browser's own decoder
// (createImageBitmap, no colour conversion, no premultiplication) read back from an OffscreenCanvas.
import { decodePngRgba8, imageSignature, InitError, unknownImageMessage, type Rgba8Image } from '../init';

export async function decodeImageInBrowser(bytes: Uint8Array, name: string): Promise<Rgba8Image> {
  const kind = imageSignature(bytes);
  if (kind === 'png') {
    try {
      return decodePngRgba8(bytes);
    } catch (e) {
      throw new InitError(`${name}: is not a readable PNG (${(e as Error).message})`);
    }
  }
  if (kind !== 'jpeg' && kind !== 'webp') throw new InitError(`${name}: ${unknownImageMessage(kind)}`);
  let bitmap: ImageBitmap;
  try {
    bitmap = await createImageBitmap(new Blob([bytes as BlobPart], { type: `image/${kind}` }), { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
  } catch (e) {
    throw new InitError(`${name}: is not a readable ${kind.toUpperCase()} (${(e as Error).message})`);
  }
  const { width, height } = bitmap;
  const canvas = new OffscreenCanvas(width, height);
  const ctx = canvas.getContext('2d', { willReadFrequently: true });
  if (!ctx) throw new InitError(`${name}: this browser gives no 2D canvas in a Worker to decode a ${kind.toUpperCase()}`);
  ctx.drawImage(bitmap, 0, 0);
  bitmap.close();
  const data = ctx.getImageData(0, 0, width, height).data;
  return { width, height, data: new Uint8Array(data.buffer, data.byteOffset, data.byteLength) };
}
