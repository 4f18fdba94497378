// The atlas's capture illuminant balanced out: a linear-sRGB 3x3 matrix (Bradford adaptation from
// the capture white to D65, the sRGB white) computed on the CPU for the shader's atlasWhiteBalance.
// A named capture light is any CIE table the lights accept (issue 14: LED-B1 …, FL1 …, D50 …); its
// white is its SPD integrated against the CIE 1931 observer, as the lights' own white is.
import { Matrix3 } from 'three';
import {
  adaptBradford,
  cctToXy,
  lightWhiteXyz,
  linearSrgbToXyz,
  WHITE_A_XYZ,
  WHITE_D65_XYZ,
  WHITE_E_XYZ,
  xyToXyz,
  xyzToLinearSrgb,
  type CctLocus,
  type IlluminantName,
  type Vec3Like,
} from '../../colour';

export type CaptureIlluminant = { kelvin: number; locus: CctLocus } | { name: IlluminantName };

/** White XYZ (Y = 100) of object.json's model.captureIlluminant. */
export function captureWhiteXyz(illuminant: CaptureIlluminant): Vec3Like {
  if ('name' in illuminant) {
    // D65, A and E by their standard whites (D65 exactly the sRGB white: no balance); any other CIE table by its SPD.
    if (illuminant.name === 'D65') return WHITE_D65_XYZ;
    if (illuminant.name === 'A') return WHITE_A_XYZ;
    if (illuminant.name === 'E') return WHITE_E_XYZ;
    return lightWhiteXyz({ name: illuminant.name });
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
