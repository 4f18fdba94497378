// The region colour statistics of an atlas, remembered by the SHA-256 of the atlas and label files
// they came from: a kiosk reopens the same few objects all day, and measuring every texel of a
// 2048² atlas again (with its read-back from the decoded image) was a fifth of every reload.
// Same bytes, same balance, same region count: same statistics, so a hit is exact, never stale.
import type { RegionLabStats } from './colourTransfer';

export interface AtlasStats {
  captured: RegionLabStats[];
  balanced: RegionLabStats[];
  /** Issue 14: each region's balanced texel sample (regionSamples.ts), shared (read only), not copied. */
  samples?: (Float32Array | null)[];
  /** Each region's balanced texels under its hyperspectral detail (regionSamples.detailSamples), shared likewise. */
  detailSamples?: (Float32Array | null)[];
}

const KEEP = 8;
const memo = new Map<string, AtlasStats>();

/** Hex SHA-256 of the bytes, or null where Web Crypto is missing (plain-http pages): then no memo. */
export async function digestOf(bytes: Uint8Array): Promise<string | null> {
  const subtle = globalThis.crypto?.subtle;
  if (!subtle) return null;
  const hash = new Uint8Array(await subtle.digest('SHA-256', bytes as BufferSource));
  let hex = '';
  for (const b of hash) hex += b.toString(16).padStart(2, '0');
  return hex;
}

/** The key of one measurement, or null when a part is unknown (then it is measured, not remembered). */
export function statsKey(atlasDigest: string | null, labelsDigest: string | null, balance: ArrayLike<number>, regionCount: number, detailRects = ''): string | null {
  if (!atlasDigest || !labelsDigest) return null;
  return `${atlasDigest}|${labelsDigest}|${Array.from(balance).join(',')}|${regionCount}|${detailRects}`;
}

export function recallStats(key: string | null): AtlasStats | null {
  if (!key) return null;
  const hit = memo.get(key);
  if (!hit) return null;
  memo.delete(key); // most recently used last
  memo.set(key, hit);
  // Copies: the caller may keep or replace its own (the curator re-measures after an edit).
  return { captured: hit.captured.map(copyStats), balanced: hit.balanced.map(copyStats), ...shared(hit) };
}

export function rememberStats(key: string | null, stats: AtlasStats): void {
  if (!key) return;
  memo.set(key, { captured: stats.captured.map(copyStats), balanced: stats.balanced.map(copyStats), ...shared(stats) });
  while (memo.size > KEEP) memo.delete(memo.keys().next().value!);
}

function shared(s: AtlasStats): Pick<AtlasStats, 'samples' | 'detailSamples'> {
  return { ...(s.samples ? { samples: s.samples } : {}), ...(s.detailSamples ? { detailSamples: s.detailSamples } : {}) };
}

function copyStats(s: RegionLabStats): RegionLabStats {
  return { count: s.count, meanLab: [...s.meanLab] as [number, number, number], sdLab: [...s.sdLab] as [number, number, number] };
}
