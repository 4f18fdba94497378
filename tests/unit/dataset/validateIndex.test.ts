// index.json: format "fadeatlas-index/1", objects with unique ids, safe paths and titles.

import { describe, expect, it } from 'vitest';
import { parseIndexJson, validateIndex } from '../../../src/dataset';
import type { Problem } from '../../../src/dataset';
import { docJsonBlocks, type Json } from './manifestFixtures';

const base = (): Json => ({
  format: 'fadeatlas-index/1',
  objects: [
    { id: 'kimono', path: 'kimono/object.json', title: 'Silk kimono (demo)' },
    { id: 'dress', path: 'dress/object.json', title: 'Printed cotton dress (demo)' },
  ],
});

function problems(json: unknown): Problem[] {
  const r = validateIndex(json);
  return r.ok ? [] : r.problems;
}

describe('validateIndex', () => {
  it('accepts the documented index and a two-object index', () => {
    expect(validateIndex(JSON.parse(docJsonBlocks()[0]))).toMatchObject({ ok: true, warnings: [] });
    const r = validateIndex(base());
    expect(r.ok && r.index.objects.map((o) => o.id)).toEqual(['kimono', 'dress']);
  });

  it.each<[string, (x: Json) => void, string, string]>([
    ['wrong format', (x) => { x.format = 'fadeatlas/1'; }, 'format', 'supported: "fadeatlas-index/1"'],
    ['format missing', (x) => { delete x.format; }, 'format', 'missing required field'],
    ['objects missing', (x) => { delete x.objects; }, 'objects', 'missing required field'],
    ['objects not an array', (x) => { x.objects = {}; }, 'objects', 'expected an array, got object'],
    ['duplicate id', (x) => { x.objects[1].id = 'kimono'; }, 'objects[1].id', 'duplicate object id "kimono"'],
    ['path climbs out', (x) => { x.objects[0].path = '../secret/object.json'; }, 'objects[0].path', '".."'],
    ['absolute URL', (x) => { x.objects[1].path = 'https://evil.example/object.json'; }, 'objects[1].path', 'scheme "https:"'],
    ['protocol-relative', (x) => { x.objects[1].path = '//evil.example/object.json'; }, 'objects[1].path', '"//host"'],
    ['title missing', (x) => { delete x.objects[0].title; }, 'objects[0].title', 'missing required field'],
    ['title a number', (x) => { x.objects[0].title = 3; }, 'objects[0].title', 'expected a string, got number'],
    ['entry null', (x) => { x.objects[0] = null; }, 'objects[0]', 'expected an object, got null'],
    ['bad id', (x) => { x.objects[0].id = '../x'; }, 'objects[0].id', 'must be an id'],
  ])('%s -> %s', (_, mutate, path, reason) => {
    const x = base();
    mutate(x);
    const found = problems(x).filter((p) => p.path === path);
    expect(found.map((p) => p.message).join(' | ')).toContain(reason);
  });

  it('reports several problems at once and warns on unknown fields', () => {
    const x = base();
    x.format = 'v2';
    x.objects[0].path = '/abs';
    x.objects[1].id = 'kimono';
    expect(problems(x).map((p) => p.path)).toEqual(['format', 'objects[0].path', 'objects[1].id']);
    const y = base();
    y.objects[0].thumbnail = 'k.png';
    const r = validateIndex(y);
    expect(r.ok && r.warnings).toEqual([{ path: 'objects[0].thumbnail', message: 'unknown field (ignored)' }]);
  });

  it('parseIndexJson locates syntax errors', () => {
    const r = parseIndexJson('{ "format": "fadeatlas-index/1",\n  "objects": [ { "id": "a" } ');
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.problems[0].message).toMatch(/^invalid JSON at line 2, column \d+/);
  });
});
