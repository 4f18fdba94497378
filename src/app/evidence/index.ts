// Every evidence plug-in an object can carry, loaded together when it opens, and the renderer's
// targets composed from them. A new evidence type is its dataset schema, one module here (listed
// in EVIDENCE) and one entry in the mode registry (src/render/modeRegistry.ts): see
// docs/architecture.md.
import type { DisplayConditions } from '../../spectral';
import type { ObjectScene } from '../../render/objectScene';
import type { TargetProvider } from '../../render/appearance';
import type { EvidenceSummary } from '../../render/modeRegistry';
import { mockupEvidence } from './mockups';
import { photoEvidence } from './photos';
import { spectralEvidence } from './spectral';
import type { EvidencePlugin, EvidenceSource } from './types';

export const EVIDENCE = { mockups: mockupEvidence, photos: photoEvidence, spectral: spectralEvidence } as const;
export type EvidenceKind = keyof typeof EVIDENCE;
type EvidenceOf<P> = P extends EvidencePlugin<infer E> ? E : never;

/** The loaded evidence of an open object, null for each kind it does not carry. */
export type LoadedEvidence = { readonly [K in EvidenceKind]: EvidenceOf<(typeof EVIDENCE)[K]> | null };

export interface EvidenceOutcome {
  evidence: LoadedEvidence;
  /** Evidence that read correctly but is not used, and why (shown to the visitor; the object opens). */
  notes: string[];
}

/**
 * Loads every kind of evidence at once, alongside the scene (source.scene: plug-ins that need it await
 * it); the first file problem rejects, naming its object.json field.
 */
export async function loadEvidence(source: EvidenceSource): Promise<EvidenceOutcome> {
  const kinds = Object.keys(EVIDENCE) as EvidenceKind[];
  const loads = await Promise.all(kinds.map((k) => (EVIDENCE[k] as EvidencePlugin<unknown>).load(source)));
  const evidence = Object.fromEntries(kinds.map((k, i) => [k, loads[i].evidence])) as LoadedEvidence;
  return { evidence, notes: loads.flatMap((l) => l.notes) };
}

/** What the registry needs to know of an object's evidence. */
export function summarise(scene: ObjectScene, evidence: LoadedEvidence): EvidenceSummary {
  return {
    mockups: evidence.mockups?.mockups.length ?? 0,
    spectral: evidence.spectral !== null,
    photos: evidence.photos ? scene.manifest.photos ?? [] : [],
  };
}

/** Targets that answer null everywhere: the scan alone (an object shown before its evidence has loaded). */
export function noTargets(): TargetProvider {
  return { spectral: () => null, reference: () => null, mockupAt: () => null };
}

/** The renderer's targets: each plug-in answers its part; a kind the object lacks answers null. */
export function targetsOf(scene: ObjectScene, evidence: LoadedEvidence, display: () => DisplayConditions): TargetProvider {
  const context = { scene, display, todayDoseLuxHours: evidence.spectral?.todayDoseLuxHours };
  const none = noTargets();
  const parts = (Object.keys(EVIDENCE) as EvidenceKind[]).map((k) => {
    const loaded = evidence[k];
    return loaded === null ? {} : (EVIDENCE[k] as EvidencePlugin<unknown>).target(loaded, context);
  });
  return Object.assign(none, ...parts);
}
