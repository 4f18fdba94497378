// Reads a table of spectra (one wavelength column, one column per series) from CSV text, as the
// mockup ageing series and dye endmembers are stored. Comma, semicolon or tab separated; lines
// starting with '#' are comments. Every cell is checked, and errors name the line and column.
import { CubeFormatError } from './cubeFormatError';

export interface SpectraSeries {
  name: string;
  values: Float64Array;
}

export interface SpectraTable {
  wavelengthsNm: Float64Array;
  series: SpectraSeries[];
}

const NUMBER_PATTERN = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

function unquote(cell: string): string {
  const t = cell.trim();
  return t.length >= 2 && t.startsWith('"') && t.endsWith('"') ? t.slice(1, -1).trim() : t;
}

/** nm per unit of the wavelength column, from its header name, or null when it is not one. */
function wavelengthColumnScale(name: string): number | null {
  const n = name.toLowerCase().replace(/[\s_\-()[\]]+/g, ' ').trim();
  const micro = /\b(um|µm|μm|micrometers?|micrometres?|microns?)\b/.test(n);
  if (/^(wavelength|wavelengths|wave length|lambda|λ|wl|nm)\b/.test(n)) return micro ? 1000 : 1;
  return null;
}

function detectDelimiter(headerLine: string): string {
  if (headerLine.includes('\t')) return '\t';
  if (headerLine.includes(';')) return ';';
  return ',';
}

export function readSpectraCsv(text: string): SpectraTable {
  const lines = text.replace(/^\uFEFF/, '').split(/\r\n|\r|\n/);
  const rows: { lineNumber: number; cells: string[] }[] = [];
  let header: string[] | null = null;
  let delimiter = ',';
  for (let i = 0; i < lines.length; i++) {
    const trimmed = lines[i].trim();
    if (trimmed === '' || trimmed.startsWith('#')) continue;
    if (header === null) {
      delimiter = detectDelimiter(lines[i]);
      header = lines[i].split(delimiter).map(unquote);
    } else {
      rows.push({ lineNumber: i + 1, cells: lines[i].split(delimiter).map(unquote) });
    }
  }
  if (header === null) throw new CubeFormatError('header', 'the spectra file is empty (no header line)');

  const wavelengthColumn = header.findIndex((name) => wavelengthColumnScale(name) !== null);
  if (wavelengthColumn < 0) {
    throw new CubeFormatError(
      'wavelength',
      `no wavelength column: expected a header such as wavelength_nm, wavelength, nm or lambda, found ${header.map((h) => JSON.stringify(h)).join(', ')}`,
    );
  }
  const scale = wavelengthColumnScale(header[wavelengthColumn]) as number;
  const seriesColumns: number[] = [];
  const seen = new Set<string>();
  header.forEach((name, column) => {
    if (column === wavelengthColumn) return;
    if (name === '') throw new CubeFormatError('header', `column ${column + 1} has an empty name`);
    if (seen.has(name)) throw new CubeFormatError(name, `two columns are named ${JSON.stringify(name)}`);
    seen.add(name);
    seriesColumns.push(column);
  });
  if (seriesColumns.length === 0) {
    throw new CubeFormatError('series', 'the spectra file has a wavelength column but no series columns');
  }
  if (rows.length === 0) throw new CubeFormatError('rows', 'the spectra file has a header but no data rows');

  // Semicolon- and tab-separated files from European locales write decimal commas.
  const decimalComma = delimiter !== ',';
  const wavelengthsNm = new Float64Array(rows.length);
  const values = seriesColumns.map(() => new Float64Array(rows.length));
  rows.forEach(({ lineNumber, cells }, r) => {
    const where = `data row ${r + 1} (line ${lineNumber})`;
    if (cells.length !== header.length) {
      throw new CubeFormatError(
        'rows',
        `ragged row: ${where} has ${cells.length} cells but the header has ${header.length} columns`,
      );
    }
    const parse = (column: number): number => {
      let cell = cells[column];
      if (decimalComma) cell = cell.replace(',', '.');
      const name = header[column];
      if (/^[+-]?nan$/i.test(cell)) {
        throw new CubeFormatError(name, `NaN at ${where}, column ${column + 1} ${JSON.stringify(name)}`);
      }
      if (!NUMBER_PATTERN.test(cell)) {
        throw new CubeFormatError(
          name,
          `non-numeric cell ${JSON.stringify(cells[column])} at ${where}, column ${column + 1} ${JSON.stringify(name)}`,
        );
      }
      const value = Number(cell);
      if (!Number.isFinite(value)) {
        throw new CubeFormatError(name, `value out of range at ${where}, column ${column + 1} ${JSON.stringify(name)}`);
      }
      return value;
    };
    wavelengthsNm[r] = parse(wavelengthColumn) * scale;
    if (r > 0) {
      const previous = wavelengthsNm[r - 1];
      if (wavelengthsNm[r] === previous) {
        throw new CubeFormatError('wavelength', `duplicate wavelength ${previous} nm at ${where}`);
      }
      if (wavelengthsNm[r] < previous) {
        throw new CubeFormatError(
          'wavelength',
          `unsorted wavelengths: ${wavelengthsNm[r]} nm at ${where} follows ${previous} nm; wavelengths must increase`,
        );
      }
    }
    seriesColumns.forEach((column, s) => {
      values[s][r] = parse(column);
    });
  });

  return {
    wavelengthsNm,
    series: seriesColumns.map((column, s) => ({ name: header[column], values: values[s] })),
  };
}
