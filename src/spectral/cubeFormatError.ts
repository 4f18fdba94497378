// One error type for every way a cube, header or spectra file can be inconsistent, so callers
// (the app's alert, the CLI) can show the offending field next to the reason.

export class CubeFormatError extends Error {
  /** The header key, CSV column or quantity at fault, e.g. 'data type', 'wavelength', 'size'. */
  readonly field: string;

  constructor(field: string, message: string) {
    super(message);
    this.name = 'CubeFormatError';
    this.field = field;
  }
}
