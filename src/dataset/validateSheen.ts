// Issue 18: checks a `sheen` entry (model, region or mockup): a linear RGB colour 0..1 and a
// perceptual roughness 0..1, each problem naming its field (`mockups[1].sheen.colour[2]`).
import { Sink, expectNumber, expectNumberTuple, expectShape, hasOwn, keyPath } from './checks';
import type { Range } from './checks';

const UNIT: Range = { min: 0, max: 1 };

export function validateSheen(sink: Sink, path: string, value: unknown): void {
  const sheen = expectShape(sink, path, value, 'SheenSpec');
  if (!sheen) return;
  if (hasOwn(sheen, 'colour')) expectNumberTuple(sink, keyPath(path, 'colour'), sheen.colour, 3, UNIT);
  if (hasOwn(sheen, 'roughness')) expectNumber(sink, keyPath(path, 'roughness'), sheen.roughness, UNIT);
}
