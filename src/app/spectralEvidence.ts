// Placeholder until the spectral timeline is wired: objects show without spectral evidence.
import type { ObjectScene } from '../render/objectScene';
import type { SpectralEvidence } from './targets';

export async function loadSpectralEvidence(_scene: ObjectScene): Promise<SpectralEvidence | null> {
  return null;
}
