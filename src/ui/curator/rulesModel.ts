// The curator's editable copy of an object's segmentation rules (regions[].rule.boxes, priority and
// whether the region is fugitive),
// and the edited manifest written back from it; the panel edits this, never the open manifest.
import type { ObjectManifest } from '../../dataset';
import type { HsvBox, RegionRule } from '../../segmentation';

export interface EditableRegion {
  id: string;
  label: string;
  priority: number;
  /** Whether the region fades (object.json's regions[].fugitive; absent means true). */
  fugitive: boolean;
  boxes: HsvBox[];
}

const copyBox = (b: HsvBox): HsvBox => ({ h: [b.h[0], b.h[1]], s: [b.s[0], b.s[1]], v: [b.v[0], b.v[1]] });

export function editableRegions(manifest: ObjectManifest): EditableRegion[] {
  return (manifest.regions ?? []).map((r) => ({
    id: r.id,
    label: r.label ?? r.id,
    priority: r.priority ?? 0,
    fugitive: r.fugitive !== false,
    boxes: r.rule.boxes.map(copyBox),
  }));
}

export function regionRules(regions: readonly EditableRegion[]): RegionRule[] {
  return regions.map((r) => ({ id: r.id, priority: r.priority, boxes: r.boxes.map(copyBox) }));
}

/** The manifest with one region's fugitive flag set (its rule as the manifest has it: unapplied box edits stay out). */
export function manifestWithFugitive(manifest: ObjectManifest, id: string, fugitive: boolean): ObjectManifest {
  return { ...manifest, regions: (manifest.regions ?? []).map((r) => (r.id === id ? { ...r, fugitive } : r)) };
}

/** The manifest with each region's boxes, priority and fugitive flag replaced by the edited ones (matched by id; an unchanged flag keeps its spelling). */
export function manifestWithRules(manifest: ObjectManifest, regions: readonly EditableRegion[]): ObjectManifest {
  const byId = new Map(regions.map((r) => [r.id, r]));
  return {
    ...manifest,
    regions: (manifest.regions ?? []).map((r) => {
      const e = byId.get(r.id);
      if (!e) return r;
      const fugitive = e.fugitive === (r.fugitive !== false) ? {} : { fugitive: e.fugitive };
      return { ...r, priority: e.priority, ...fugitive, rule: { ...r.rule, boxes: e.boxes.map(copyBox) } };
    }),
  };
}
