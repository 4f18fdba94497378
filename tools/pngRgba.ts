// RGBA8 bytes of a decoded PNG (fast-png), whatever its channel count: the tools' one conversion,
// shared with init's browser-safe core (src/init/image.ts; the app has src/render/imagePixels.ts).
export { rgba8OfPng } from '../src/init/image';
