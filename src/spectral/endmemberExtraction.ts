// What an endmember-extraction algorithm (VCA, N-FINDR) returns: actual pixels of the cube,
// so each endmember is a measured spectrum a curator can locate on the image.

export interface EndmemberExtraction {
  /** The spectra of the chosen pixels, as in the cube (length bands each). */
  endmembers: Float64Array[];
  /** The chosen pixels, y * width + x, in endmember order. */
  pixelIndices: number[];
}
