// The colourfulness-over-time chart's data (paper Figure 12) as CSV: one row per time step, one
// column per time-dependent mode, so a spreadsheet can redraw it.
export interface ChartSeries {
  mode: string;
  /** Colourfulness of the object alone at each step (NaN where the mode could not be shown). */
  values: number[];
}

/** CSV with a header `years,<mode>,...`; numbers with up to 4 decimals, NaN as an empty cell. */
export function chartCsv(timesYears: readonly number[], series: readonly ChartSeries[]): string {
  for (const s of series) {
    if (s.values.length !== timesYears.length) {
      throw new RangeError(`series "${s.mode}" has ${s.values.length} values for ${timesYears.length} time steps`);
    }
  }
  const cell = (x: number): string => (Number.isFinite(x) ? String(Math.round(x * 1e4) / 1e4) : '');
  const quote = (name: string): string => (/[",\n]/.test(name) ? `"${name.replace(/"/g, '""')}"` : name);
  const lines = [['years', ...series.map((s) => quote(s.mode))].join(',')];
  timesYears.forEach((t, i) => lines.push([cell(t), ...series.map((s) => cell(s.values[i]))].join(',')));
  return lines.join('\n') + '\n';
}

/** N evenly spaced times from `fromYears` to `toYears`, both included (N >= 2). */
export function timeSteps(fromYears: number, toYears: number, n: number): number[] {
  if (!(n >= 2)) throw new RangeError(`need at least 2 steps, got ${n}`);
  return Array.from({ length: n }, (_, i) => fromYears + ((toYears - fromYears) * i) / (n - 1));
}
