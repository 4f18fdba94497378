// Export and import of the curator's work: the segmentation atlas as a label-id PNG and the rules as
// the edited object.json, and both read back (size and schema checked, problems shown in the alert).
import type GUI from 'lil-gui';
import type { CuratorPort } from './port';
import { checkImageFile, formatProblem, serializeObject, validateObject } from '../../dataset';
import { activeBudget } from '../../render/budgetState';
import { editableParts, type ObjectScene } from '../../render/objectScene';
import { decodeSegmentationPng, encodeSegmentationPng } from '../../segmentation';
import { chooseFile, downloadBytes, fileSafe } from './download';
import { editableRegions, manifestWithRules, type EditableRegion } from './rulesModel';
import { objectFolderZip } from './objectExport';

export interface SegmentationIoContext {
  scene(): ObjectScene | null;
  regions(): EditableRegion[];
  setRegions(regions: EditableRegion[]): void;
  labelsChanged(): void;
}

export function mountSegmentationIo(gui: GUI, host: CuratorPort, ctx: SegmentationIoContext): void {
  const folder = gui.addFolder('Import / export');
  const status = document.createElement('p');
  status.className = 'curator-note';
  status.setAttribute('aria-live', 'polite');
  const actions = {
    exportFolder: async () => {
      const s = ctx.scene();
      if (!s) return;
      const edited = manifestWithRules(s.manifest, ctx.regions());
      host.setManifest(edited);
      status.textContent = 'Packing the object folder…';
      try {
        const { name, zip, entries } = await objectFolderZip(s, edited);
        downloadBytes(fileSafe(name), zip, 'application/zip');
        status.textContent = `Exported ${name} (${entries.length} files: ${entries.join(', ')}). Unpack it into public/datasets/${edited.id}/ and list it in public/datasets/index.json (npm run demo does).`;
      } catch (e) {
        status.textContent = '';
        host.alert([`Could not export the object folder: ${(e as Error).message}`]);
      }
    },
    exportPng: () => {
      const s = ctx.scene();
      if (!s) return;
      const { width, height } = s.atlasSize;
      downloadBytes(`${fileSafe(s.id)}-segmentation.png`, encodeSegmentationPng(editableParts(s).labels, width, height), 'image/png');
      status.textContent = `Exported the segmentation atlas (${width} x ${height}, label ids 0..${ctx.regions().length}).`;
    },
    exportJson: () => {
      const s = ctx.scene();
      if (!s) return;
      const edited = manifestWithRules(s.manifest, ctx.regions());
      host.setManifest(edited);
      downloadBytes('object.json', serializeObject(edited), 'application/json');
      status.textContent = 'Exported object.json with the edited rules.';
    },
    importPng: async () => {
      const s = ctx.scene();
      const file = await chooseFile('image/png,.png');
      if (!s || !file) return;
      try {
        const bytes = new Uint8Array(await file.arrayBuffer());
        checkImageFile(bytes, activeBudget(), file.name); // the header's size against the budget, before decoding
        const decoded = decodeSegmentationPng(bytes);
        const { width, height } = s.atlasSize;
        if (decoded.width !== width || decoded.height !== height) {
          host.alert([`${file.name} is ${decoded.width} x ${decoded.height} px but the atlas is ${width} x ${height}: a segmentation atlas must share the atlas's UV space.`]);
          return;
        }
        host.setLabels(decoded.labels);
        host.alert([]);
        ctx.labelsChanged();
        status.textContent = `Imported ${file.name}.`;
      } catch (e) {
        host.alert([`${file.name}: ${(e as Error).message}`]);
      }
    },
    importJson: async () => {
      const s = ctx.scene();
      const file = await chooseFile('application/json,.json');
      if (!s || !file) return;
      let json: unknown;
      try {
        json = JSON.parse(await file.text());
      } catch (e) {
        host.alert([`${file.name} is not JSON: ${(e as Error).message}`]);
        return;
      }
      const result = validateObject(json);
      if (!result.ok) {
        host.alert([`${file.name} is not a valid object.json:`, ...result.problems.map(formatProblem)]);
        return;
      }
      const known = new Set((s.manifest.regions ?? []).map((r) => r.id));
      const incoming = editableRegions(result.manifest);
      const unknown = incoming.filter((r) => !known.has(r.id)).map((r) => r.id);
      if (unknown.length || incoming.length !== known.size) {
        host.alert([`${file.name}: its regions (${incoming.map((r) => r.id).join(', ')}) are not this object's (${[...known].join(', ')}).`]);
        return;
      }
      // Keep this object's region order (label i = regions[i - 1]).
      const order = (s.manifest.regions ?? []).map((r) => incoming.find((x) => x.id === r.id)!);
      host.alert([]);
      ctx.setRegions(order);
      status.textContent = `Loaded the rules of ${file.name} into the panel (apply to segment with them).`;
    },
  };
  folder.add(actions, 'exportFolder').name('Export object folder (.zip)');
  folder.add(actions, 'exportPng').name('export segmentation PNG');
  folder.add(actions, 'exportJson').name('export rules (object.json)');
  folder.add(actions, 'importPng').name('import segmentation PNG…');
  folder.add(actions, 'importJson').name('import rules (object.json)…');
  folder.$children.append(status);
  folder.close();
}
