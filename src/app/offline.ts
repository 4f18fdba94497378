// Kiosk offline support: registers the service worker and precaches the chosen objects.
// (Placeholder entry point; the implementation follows.)
export interface OfflineOptions {
  /** Index ids of the objects to keep available offline. */
  objects: string[];
}

export async function startOffline(_options: OfflineOptions): Promise<void> {
  return;
}
