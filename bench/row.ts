// What every benchmark suite returns to bench/run.ts: one table row per figure.
export interface BenchRow {
  name: string;
  median: number;
  unit: string;
  runs: number;
  note?: string;
}

/** The median (the mean of the middle two for an even count); NaN for no values. */
export function median(values: readonly number[]): number {
  const s = [...values].sort((a, b) => a - b);
  const n = s.length;
  if (!n) return NaN;
  return n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
}
