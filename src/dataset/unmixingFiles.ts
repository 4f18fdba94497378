// The files a bake's unmixing.json (hyperspectral[].maps) names, relative to its own folder: the
// abundance and RMSE maps, the sample the app models an over-budget scan from, and every tile of
// the tiled maps (tiles.path with {map}, {level}, {x}, {y} filled in for each map, level, column
// and row). The curator's folder export copies them with the object, so an exported object keeps
// its detail's maps and sample. A name that breaks the path rule is refused by name.
import { relativePathProblem } from './pathRule';

interface Level {
  level: number;
  columns: number;
  rows: number;
}

/** unmixing.json's tiles.path with {map}, {level}, {x} and {y} filled in (a path relative to the index file). */
export function tilePath(template: string, map: string, level: number, x: number, y: number): string {
  return template.replace('{map}', map).replace('{level}', String(level)).replace('{x}', String(x)).replace('{y}', String(y));
}

const nonNegativeInt = (v: unknown): v is number => Number.isSafeInteger(v) && (v as number) >= 0;

/** Files named by an unmixing.json's JSON value `index`; `file` names it in messages. */
export function unmixingFiles(index: unknown, file: string): string[] {
  const o = (index ?? {}) as {
    abundances?: { path?: unknown };
    rmse?: { path?: unknown };
    sample?: { header?: unknown; data?: unknown };
    tiles?: { path?: unknown; levels?: unknown; maps?: unknown };
  };
  const out: string[] = [];
  const add = (field: string, path: unknown): void => {
    if (path === undefined) return;
    if (typeof path !== 'string') throw new Error(`${file}: ${field} is not a path`);
    const problem = relativePathProblem(path);
    if (problem !== null) throw new Error(`${file}: ${field} ${JSON.stringify(path.slice(0, 80))} ${problem}`);
    if (!out.includes(path)) out.push(path);
  };
  add('abundances.path', o.abundances?.path);
  add('rmse.path', o.rmse?.path);
  add('sample.header', o.sample?.header);
  add('sample.data', o.sample?.data);
  const t = o.tiles;
  if (t !== undefined) {
    if (typeof t.path !== 'string' || !Array.isArray(t.levels) || !Array.isArray(t.maps)) throw new Error(`${file}: tiles needs path, levels and maps`);
    const levels = t.levels as Level[];
    for (const [i, l] of levels.entries()) {
      if (!l || ![l.level, l.columns, l.rows].every(nonNegativeInt)) throw new Error(`${file}: tiles.levels[${i}] needs level, columns and rows`);
    }
    for (const [i, m] of (t.maps as { id?: unknown }[]).entries()) {
      if (typeof m?.id !== 'string') throw new Error(`${file}: tiles.maps[${i}].id is not a string`);
      for (const l of levels) {
        for (let y = 0; y < l.rows; y++) {
          for (let x = 0; x < l.columns; x++) {
            const path = tilePath(t.path, m.id, l.level, x, y);
            add(`tiles (map ${m.id}, level ${l.level}, tile ${x}_${y})`, path);
          }
        }
      }
    }
  }
  return out;
}
