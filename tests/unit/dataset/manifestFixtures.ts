// Test helpers: the fixture manifests, read fresh for every use so that a test may mutate its copy.

import { existsSync, readFileSync } from 'node:fs';

const fixturesDir = new URL('../../fixtures/manifests/', import.meta.url);
export const repoRoot = new URL('../../../', import.meta.url);

export function readFixture(name: string): string {
  return readFileSync(new URL(name, fixturesDir), 'utf8');
}

export type Json = any;

/** A fresh copy of tests/fixtures/manifests/example.json (the doc's example, completed). */
export function exampleManifest(): Json {
  return JSON.parse(readFixture('example.json'));
}

export function minimalManifest(): Json {
  return JSON.parse(readFixture('minimal.json'));
}

/** The JSON code blocks of docs/object-format.md, in order (index.json first, then object.json). */
export function docJsonBlocks(): string[] {
  const doc = readFileSync(new URL('docs/object-format.md', repoRoot), 'utf8');
  return [...doc.matchAll(/```json\n([\s\S]*?)```/g)].map((m) => m[1]);
}

export const DEMO_IDS = ['kimono', 'dress'] as const;

export function demoManifestUrl(id: string): URL {
  return new URL(`public/datasets/${id}/object.json`, repoRoot);
}

/** The generated demo manifests that exist (the fuzz uses them as extra bases when present). */
export function existingDemoManifests(): Json[] {
  return DEMO_IDS.map(demoManifestUrl).filter((url) => existsSync(url)).map((url) => JSON.parse(readFileSync(url, 'utf8')));
}
