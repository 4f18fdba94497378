// Test page for the tile viewer: mounts it on the unmixing index under ./tiles-fixture/ (served by
// the test through request interception) and exposes it, so the test can zoom, pan and count.
import { openTileViewer, type TileViewer } from '../../../src/ui/tileViewer';

declare global {
  interface Window {
    tileViewer?: TileViewer;
  }
}

openTileViewer(new URL('./tiles-fixture/unmixing.json', location.href), { width: 256, height: 192, label: 'test map' }).then(
  (viewer) => {
    document.getElementById('host')!.append(viewer.element);
    window.tileViewer = viewer;
    document.documentElement.dataset.state = 'ready';
  },
  (e: Error) => {
    document.getElementById('alert')!.textContent = e.message;
    document.documentElement.dataset.state = 'error';
  },
);
