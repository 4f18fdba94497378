// The curator workbench (?curator=1): loaded on demand so the visitor view's bundle stays small.
import type { CuratorHost } from '../../app/curatorHost';

export function mountCurator(host: CuratorHost): void {
  host.container.hidden = true;
}
