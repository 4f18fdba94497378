// Hostile-input scaling of the text parsers (ENVI headers, spectra CSV): each shape of input is
// parsed at size n and 4n, and the time must grow about 4x (linear), never 16x (quadratic). The
// shapes are the ones that were quadratic before (a long brace block, a long digit run before junk)
// and their neighbours; error messages must quote only a short excerpt of the bad value.
import { describe, expect, it } from 'vitest';
import { CubeFormatError, parseEnviHeader, readSpectraCsv } from '../../../src/spectral';
import { cpuNowMs } from './cpuTime';

/** One call's CPU time in ms, and its result or error. */
function timeOnce(fn: () => unknown): { ms: number; outcome: unknown } {
  const t0 = cpuNowMs();
  let outcome: unknown;
  try {
    outcome = fn();
  } catch (e) {
    outcome = e;
  }
  return { ms: cpuNowMs() - t0, outcome };
}

/**
 * Least CPU time of `runs` calls of each of two inputs, the calls taken in turn (small, large,
 * small, ...) so that a busy spell of the machine falls on both sizes alike.
 */
function timePair(small: () => unknown, large: () => unknown, runs = 5): { a: { ms: number; outcome: unknown }; b: { ms: number; outcome: unknown } } {
  let a = { ms: Infinity, outcome: undefined as unknown };
  let b = { ms: Infinity, outcome: undefined as unknown };
  for (let r = 0; r < runs; r++) {
    const x = timeOnce(small);
    const y = timeOnce(large);
    a = { ms: Math.min(a.ms, x.ms), outcome: x.outcome };
    b = { ms: Math.min(b.ms, y.ms), outcome: y.outcome };
  }
  return { a, b };
}

/** The large input is this many times the small one: linear work grows ~8x, quadratic ~64x. */
const STEP = 8;

const enviHead = (bands: number): string => `ENVI\nsamples = 2\nlines = 2\nbands = ${bands}\ndata type = 4\n`;

interface Shape {
  name: string;
  /** Size parameter n -> input text (its length grows linearly with n). */
  make: (n: number) => string;
  parse: (text: string) => unknown;
  /** n at which one parse takes a few ms (large enough to time, small enough to stay fast). */
  n: number;
  /** null: must parse; a string: must throw a CubeFormatError whose field is this. */
  refusedAs: string | null;
}

const SHAPES: Shape[] = [
  {
    name: 'ENVI: a brace block that never closes, one item per line',
    make: (n) => `${enviHead(3)}wavelength = {\n${'400,\n'.repeat(n)}`,
    parse: parseEnviHeader,
    n: 40_000,
    refusedAs: 'wavelength',
  },
  {
    name: 'ENVI: a legitimate wavelength list, one band per line',
    make: (n) => `${enviHead(n)}wavelength = {\n${Array.from({ length: n }, (_, i) => `${400 + i * 0.01},`).join('\n')}\n}\n`,
    parse: parseEnviHeader,
    n: 20_000,
    refusedAs: null,
  },
  {
    name: 'ENVI: a huge integer field',
    make: (n) => `${enviHead(3).replace('samples = 2', `samples = ${'9'.repeat(n)}x`)}`,
    parse: parseEnviHeader,
    n: 200_000,
    refusedAs: 'samples',
  },
  {
    name: 'ENVI: many short lines of junk keys',
    make: (n) => `${enviHead(3)}${'k = v\n'.repeat(n)}wavelength = {400, 500, x}\n`,
    parse: parseEnviHeader,
    n: 40_000,
    refusedAs: 'wavelength',
  },
  {
    name: 'CSV: a long digit run then junk in one cell',
    make: (n) => `wavelength_nm,a\n400,${'1'.repeat(n)}x\n`,
    parse: (t) => readSpectraCsv(t),
    n: 200_000,
    refusedAs: 'a',
  },
  {
    name: 'CSV: a long digit run, a dot, more digits, then junk',
    make: (n) => `wavelength_nm,a\n400,${'1'.repeat(n)}.${'2'.repeat(n)}e\n`,
    parse: (t) => readSpectraCsv(t),
    n: 100_000,
    refusedAs: 'a',
  },
  {
    name: 'CSV: many valid rows',
    make: (n) => `wavelength_nm,a,b\n${Array.from({ length: n }, (_, i) => `${400 + i * 0.001},0.5,0.25`).join('\n')}\n`,
    parse: (t) => readSpectraCsv(t),
    n: 5_000,
    refusedAs: null,
  },
  {
    name: 'CSV: a very long header name and no wavelength column',
    make: (n) => `${'x'.repeat(n)},b\n1,2\n`,
    parse: (t) => readSpectraCsv(t),
    n: 200_000,
    refusedAs: 'wavelength',
  },
];

describe('text parsers stay linear on hostile input', () => {
  for (const shape of SHAPES) {
    it(shape.name, () => {
      const small = shape.make(shape.n);
      const large = shape.make(STEP * shape.n);
      // Warm up the JIT so the first measurement is not the slow one.
      timeOnce(() => shape.parse(small));
      timeOnce(() => shape.parse(small));
      const { a, b } = timePair(() => shape.parse(small), () => shape.parse(large));
      for (const { outcome } of [a, b]) {
        if (shape.refusedAs === null) {
          expect(outcome).not.toBeInstanceOf(Error);
        } else {
          expect(outcome).toBeInstanceOf(CubeFormatError);
          const error = outcome as CubeFormatError;
          expect(error.field).toBe(shape.refusedAs);
          // The message names the problem without repeating the hostile value.
          expect(error.message.length).toBeLessThan(400);
        }
      }
      // Linear gives ~8x, quadratic ~64x. Garbage collection of the larger input's many strings
      // pushes a linear parser to 11-16x of CPU time (measured beside three busy processes on 2
      // cores); wall-time ratios at the old 4x step reached 12 there against a bound of 10, hence
      // CPU time and the wider step. The bound is half the quadratic figure. Timer granularity gets
      // 0.5 ms slack.
      const ratio = (b.ms + 0.5) / (a.ms + 0.5);
      console.log(`${shape.name}: ${small.length} chars ${a.ms.toFixed(1)} ms, ${large.length} chars ${b.ms.toFixed(1)} ms (CPU), ratio ${ratio.toFixed(1)}`);
      expect(ratio).toBeLessThan((STEP * STEP) / 2);
      expect(b.ms).toBeLessThan(1000);
    });
  }

  it('a 160k-line brace block and a 240 kB CSV cell are refused well within a second (issue #17 figures: 11-16 s, 29 s)', () => {
    const header = `${enviHead(3)}wavelength = {\n${'400,\n'.repeat(160_000)}`;
    const t0 = cpuNowMs();
    expect(() => parseEnviHeader(header)).toThrow(/never closed/);
    const enviMs = cpuNowMs() - t0;
    const csv = `wavelength_nm,a\n400,${'1'.repeat(240_000)}x\n`;
    const t1 = cpuNowMs();
    let message = '';
    try {
      readSpectraCsv(csv);
    } catch (e) {
      message = (e as Error).message;
    }
    const csvMs = cpuNowMs() - t1;
    console.log(`160k-line brace block: ${enviMs.toFixed(1)} ms; 240 kB cell: ${csvMs.toFixed(1)} ms (CPU); message: ${message}`);
    expect(enviMs).toBeLessThan(1000);
    expect(csvMs).toBeLessThan(1000);
    expect(message).toMatch(/non-numeric cell "1{40}"\.\.\. \(240001 characters\) at data row 1/);
  });

  it('a spectra table over the cell budget is refused by name before its numbers are read', () => {
    const csv = `wavelength_nm,a,b,c\n${'400,1,2,3\n'.repeat(300)}`;
    expect(() => readSpectraCsv(csv, { maxCells: 1000 })).toThrow(/more than 1000 cells by line 251/);
    expect(readSpectraCsv(csv.split('\n').slice(0, 100).join('\n').replace(/400,/g, (_, i: number) => `${400 + i},`), { maxCells: 1000 }).series).toHaveLength(3);
  });
});
