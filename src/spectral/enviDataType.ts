// ENVI 'data type' codes this project reads and writes, with their sample sizes and ranges.
// Complex (6, 9) and 64-bit integer (14, 15) types are refused: no reflectance cube uses them.

export type EnviDataType = 1 | 2 | 3 | 4 | 5 | 12;

export const ENVI_DATA_TYPES: readonly EnviDataType[] = [1, 2, 3, 4, 5, 12];

export const ENVI_DATA_TYPE_NAMES: Record<EnviDataType, string> = {
  1: 'uint8',
  2: 'int16',
  3: 'int32',
  4: 'float32',
  5: 'float64',
  12: 'uint16',
};

export function isEnviDataType(code: number): code is EnviDataType {
  return (ENVI_DATA_TYPES as readonly number[]).includes(code);
}

export function enviBytesPerSample(type: EnviDataType): number {
  switch (type) {
    case 1:
      return 1;
    case 2:
    case 12:
      return 2;
    case 3:
    case 4:
      return 4;
    case 5:
      return 8;
  }
}

export function enviIsInteger(type: EnviDataType): boolean {
  return type !== 4 && type !== 5;
}

/** Inclusive range of an integer type; infinite for floats. */
export function enviValueRange(type: EnviDataType): [number, number] {
  switch (type) {
    case 1:
      return [0, 255];
    case 2:
      return [-32768, 32767];
    case 12:
      return [0, 65535];
    case 3:
      return [-2147483648, 2147483647];
    default:
      return [-Infinity, Infinity];
  }
}
