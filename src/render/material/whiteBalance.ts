// The atlas's capture illuminant balanced out: a linear-sRGB 3x3 matrix (Bradford adaptation from
// the capture white to D65, the sRGB white) computed on the CPU for the shader's atlasWhiteBalance.
import { Matrix3 } from 'three';
import {
  adaptBradford,
  cctToXy,
  linearSrgbToXyz,
  WHITE_A_XYZ,
  WHITE_D65_XYZ,
  WHITE_E_XYZ,
  xyToXyz,
  xyzToLinearSrgb,
  type CctLocus,
  type Vec3Like,
} from '../../colour';

export type CaptureIlluminant = { kelvin: number; locus: CctLocus } | { name: 'D65' | 'A' | 'E' };

/** White XYZ (Y = 100) of object.json's model.captureIlluminant. */
export function captureWhiteXyz(illuminant: CaptureIlluminant): Vec3Like {
  if ('name' in illuminant) {
    return illuminant.name === 'D65' ? WHITE_D65_XYZ : illuminant.name === 'A' ? WHITE_A_XYZ : WHITE_E_XYZ;
  }
  return xyToXyz(cctToXy(illuminant.kelvin, illuminant.locus), 100);
}

/**
 * Row-major M with linear sRGB under `toWhiteXyz` = M · linear sRGB under `fromWhiteXyz`. Adaptation
 * is linear, so M's columns are the adapted images of the three sRGB primaries.
 */
export function whiteBalanceLinearSrgb(fromWhiteXyz: Vec3Like, toWhiteXyz: Vec3Like = WHITE_D65_XYZ): number[] {
  const m = new Array<number>(9);
  for (let c = 0; c < 3; c++) {
    const primary = [0, 0, 0];
    primary[c] = 1;
    const adapted = xyzToLinearSrgb(adaptBradford(linearSrgbToXyz(primary), fromWhiteXyz, toWhiteXyz));
    for (let r = 0; r < 3; r++) m[r * 3 + c] = adapted[r];
  }
  return m;
}

/** The same matrix as a three.js Matrix3 for the atlasWhiteBalance uniform. */
export function whiteBalanceMatrix(illuminant: CaptureIlluminant, out: Matrix3 = new Matrix3()): Matrix3 {
  const m = whiteBalanceLinearSrgb(captureWhiteXyz(illuminant));
  return out.set(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
}
