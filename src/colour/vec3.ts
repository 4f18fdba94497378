// Small tuple types shared by the colour functions: outputs are plain tuples, inputs accept any
// array-like (number[], typed-array views, readonly tuples) so callers need not copy.
export type Vec2 = [number, number];
export type Vec3 = [number, number, number];
/** Row-major 3×3 matrix. */
export type Mat3 = [number, number, number, number, number, number, number, number, number];
export type Vec3Like = ArrayLike<number>;
