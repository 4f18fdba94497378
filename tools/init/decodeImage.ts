// Decodes a model's texture image (PNG, JPEG, WebP: what glTF and OBJ exports embed or name) to
// RGBA8 in Node. PNG with fast-png (src/init, as the browser does); JPEG and WebP with sharp, which
// @gltf-transform/functions brings (through ndarray-pixels) and loads only when such an image is met.
import { InitError, imageSignature, decodePngRgba8, unknownImageMessage, type Rgba8Image } from '../../src/init';

export { imageSignature, type Rgba8Image, type ImageSignature } from '../../src/init';

export async function decodeImage(bytes: Uint8Array, name: string): Promise<Rgba8Image> {
  const kind = imageSignature(bytes);
  if (kind === 'png') return decodePngRgba8(bytes);
  if (kind === 'jpeg' || kind === 'webp') {
    let sharp: typeof import('sharp').default;
    try {
      sharp = (await import('sharp')).default;
    } catch (e) {
      throw new InitError(`${name}: is a ${kind.toUpperCase()}, and decoding it needs sharp, which is not installed (${(e as Error).message})`);
    }
    const { data, info } = await sharp(bytes).ensureAlpha().raw().toBuffer({ resolveWithObject: true });
    return { width: info.width, height: info.height, data: new Uint8Array(data.buffer, data.byteOffset, data.byteLength) };
  }
  throw new InitError(`${name}: ${unknownImageMessage(kind)}`);
}
