// The shape of an evidence plug-in: one module per kind of evidence an object can carry (mockups,
// reference photos, spectral). Each loads and checks its files for an open object, and answers
// its part of the renderer's question "what colour does region r take at time t".
import type { DisplayConditions } from '../../spectral';
import type { ObjectScene } from '../../render/objectScene';
import type { TargetProvider } from '../../render/appearance';
import type { ObjectManifest } from '../../dataset';

export interface EvidenceLoad<E> {
  /** null when the object carries none of this evidence (or it cannot be modelled: see notes). */
  evidence: E | null;
  /** Why evidence the object carries is not used; the object still opens without it. */
  notes: string[];
}

/** What a plug-in's targets may read besides its own evidence. */
export interface EvidenceContext {
  scene: ObjectScene;
  /** The display conditions the timeline reads years at now (they can change while the object is open). */
  display(): DisplayConditions;
  /** The object's equivalent light dose today, where some evidence (the spectral model) knows it. */
  todayDoseLuxHours: number | undefined;
}

/**
 * What a plug-in's load reads: the object's record and folder at once, and its scene (mesh, atlas,
 * mockup maps), which loads alongside. A plug-in that reads only its own files does not wait for the
 * scene, so its fetching and modelling overlap the scene's (the spectral model used to start only
 * once the scene had loaded, and the object to show only after both, one after the other).
 */
export interface EvidenceSource {
  manifest: ObjectManifest;
  baseUrl: URL;
  scene: Promise<ObjectScene>;
  /**
   * Resolves once the page's first frame is on screen where this object is the page's first (it is
   * previewed from its mesh and atlas), else at once. Work that holds the main thread and that the
   * first frame does not need (the spectral model: about 0.3 s in one piece on a laptop-class CPU)
   * waits for it, so that it does not delay that frame; fetching need not. Never rejects.
   */
  firstFrame: Promise<void>;
}

export interface EvidencePlugin<E> {
  kind: string;
  /** Reads and validates this evidence's files; a file problem throws an error naming its object.json field. */
  load(source: EvidenceSource): Promise<EvidenceLoad<E>>;
  /** The part of the renderer's targets this evidence answers. */
  target(evidence: E, context: EvidenceContext): Partial<TargetProvider>;
}
