// The colourfulness chart's CSV and time steps.
import { describe, expect, it } from 'vitest';
import { chartCsv, timeSteps } from '../../../src/ui/curator/chartCsv';

describe('chartCsv', () => {
  it('writes one row per time step and one column per mode, NaN as an empty cell', () => {
    const csv = chartCsv([-100, 0, 50], [
      { mode: 'mockup', values: [40.123456, 31, Number.NaN] },
      { mode: 'spectral', values: [44.5, 30.25, 22] },
    ]);
    expect(csv).toBe('years,mockup,spectral\n-100,40.1235,44.5\n0,31,30.25\n50,,22\n');
  });

  it('quotes mode names holding commas or quotes', () => {
    expect(chartCsv([0], [{ mode: 'a,"b"', values: [1] }]).split('\n')[0]).toBe('years,"a,""b"""');
  });

  it('rejects a series whose length is not the number of steps', () => {
    expect(() => chartCsv([0, 1], [{ mode: 'm', values: [1] }])).toThrow(/1 values for 2 time steps/);
  });
});

describe('timeSteps', () => {
  it('includes both ends, evenly spaced', () => {
    expect(timeSteps(-100, 50, 4)).toEqual([-100, -50, 0, 50]);
    expect(() => timeSteps(0, 1, 1)).toThrow();
  });
});
