// Bradford chromatic adaptation (von Kries scaling in the Bradford cone space), for moving a
// colour measured under one white to the corresponding colour under another.
import { BRADFORD_MATRIX } from './constants';
import { mat3Invert, mat3Mul, mat3MulVec3 } from './mat3';
import type { Mat3, Vec3, Vec3Like } from './vec3';

const BRADFORD_INVERSE = mat3Invert(BRADFORD_MATRIX);

/** The 3×3 (row-major) matrix M = MA⁻¹ · diag(ρd/ρs) · MA that adapts XYZ from one white to another. */
export function bradfordMatrix(fromWhiteXyz: Vec3Like, toWhiteXyz: Vec3Like): Mat3 {
  const src = mat3MulVec3(BRADFORD_MATRIX, fromWhiteXyz);
  const dst = mat3MulVec3(BRADFORD_MATRIX, toWhiteXyz);
  const scaled = mat3Mul(
    [dst[0] / src[0], 0, 0, 0, dst[1] / src[1], 0, 0, 0, dst[2] / src[2]],
    BRADFORD_MATRIX,
  );
  return mat3Mul(BRADFORD_INVERSE, scaled);
}

/** XYZ seen under fromWhiteXyz → corresponding XYZ under toWhiteXyz (all on one scale). */
export function adaptBradford(xyz: Vec3Like, fromWhiteXyz: Vec3Like, toWhiteXyz: Vec3Like): Vec3 {
  // Scale in cone space directly: same result as bradfordMatrix, one matrix product fewer.
  const src = mat3MulVec3(BRADFORD_MATRIX, fromWhiteXyz);
  const dst = mat3MulVec3(BRADFORD_MATRIX, toWhiteXyz);
  const cone = mat3MulVec3(BRADFORD_MATRIX, xyz);
  return mat3MulVec3(BRADFORD_INVERSE, [
    (cone[0] * dst[0]) / src[0],
    (cone[1] * dst[1]) / src[1],
    (cone[2] * dst[2]) / src[2],
  ]);
}
