// Reading the drawn frame back: the canvas pixels, and the colourfulness of the object alone
// (masked by a flat-white render of the same view) and of the whole frame.
import { Color, MeshBasicMaterial, type Object3D } from 'three';
import { colourfulness } from '../colour';
import type { Viewer } from '../render/viewer';

export function readCanvas(viewer: Viewer): { data: Uint8Array; width: number; height: number } {
  const gl = viewer.renderer.getContext();
  const width = gl.drawingBufferWidth;
  const height = gl.drawingBufferHeight;
  const data = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, data);
  return { data, width, height };
}

/**
 * The next frame's pixels, read in the same task as it is drawn (the drawing buffer is not kept
 * after that), rows from the top as a screenshot has them, RGBA base64 (one string crosses to a
 * test driver far faster than an array of numbers). Drawn at full resolution.
 */
export function nextFramePixels(viewer: Viewer): Promise<{ width: number; height: number; rgbaBase64: string }> {
  return new Promise((resolve) => {
    const off = viewer.onFrame(() => {
      off();
      const { data, width, height } = readCanvas(viewer);
      const row = width * 4;
      const flipped = new Uint8Array(data.length);
      for (let y = 0; y < height; y++) flipped.set(data.subarray((height - 1 - y) * row, (height - y) * row), y * row);
      let text = '';
      for (let i = 0; i < flipped.length; i += 0x8000) text += String.fromCharCode(...flipped.subarray(i, i + 0x8000));
      resolve({ width, height, rgbaBase64: btoa(text) });
    });
    viewer.requestStillFrame();
  });
}

const maskMaterial = new MeshBasicMaterial({ color: 0xffffff });

/** Hasler & Süsstrunk colourfulness of the object (everything but `hidden`) and of the frame. */
export function frameColourfulness(viewer: Viewer, hidden: Object3D[]): { object: number; frame: number } {
  viewer.renderNow();
  const frame = readCanvas(viewer);
  const background = viewer.renderer.getClearColor(new Color()).getHex();
  hidden.forEach((o) => (o.visible = false));
  viewer.scene.overrideMaterial = maskMaterial;
  viewer.renderer.setClearColor(0x000000, 1);
  viewer.renderNow();
  const maskPixels = readCanvas(viewer);
  viewer.scene.overrideMaterial = null;
  viewer.renderer.setClearColor(background, 1);
  hidden.forEach((o) => (o.visible = true));
  viewer.renderNow();
  const mask = new Uint8Array(frame.width * frame.height);
  for (let i = 0; i < mask.length; i++) mask[i] = maskPixels.data[i * 4] > 127 ? 1 : 0;
  return {
    object: colourfulness(frame.data, frame.width, frame.height, mask),
    frame: colourfulness(frame.data, frame.width, frame.height),
  };
}
