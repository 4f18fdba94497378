// Finds the data file that sits beside an ENVI header, as ENVI and GDAL name them:
// 'x.hdr' beside 'x', 'x.raw', 'x.img', 'x.dat', 'x.bsq', 'x.bil' or 'x.bip'; or 'x.img.hdr' beside 'x.img'.

const DATA_EXTENSIONS = ['.raw', '.img', '.dat', '.bsq', '.bil', '.bip'];

function splitDirectory(path: string): [string, string] {
  const slash = Math.max(path.lastIndexOf('/'), path.lastIndexOf('\\'));
  return [path.slice(0, slash + 1), path.slice(slash + 1)];
}

/** Candidate data-file names for a header, most likely first. */
export function enviDataFileCandidates(headerName: string): string[] {
  const [dir, base] = splitDirectory(headerName);
  const stem = base.toLowerCase().endsWith('.hdr') ? base.slice(0, -4) : base;
  const candidates: string[] = [];
  const dot = stem.lastIndexOf('.');
  if (dot > 0 && DATA_EXTENSIONS.includes(stem.slice(dot).toLowerCase())) candidates.push(dir + stem);
  else {
    for (const ext of DATA_EXTENSIONS) candidates.push(dir + stem + ext);
    candidates.push(dir + stem);
  }
  return candidates;
}

/**
 * The name from availableNames (paths or bare names, matched case-insensitively) that holds the
 * header's data, or null when none does.
 */
export function findEnviDataFile(headerName: string, availableNames: readonly string[]): string | null {
  const [headerDir] = splitDirectory(headerName);
  const byLowerName = new Map<string, string>();
  for (const name of availableNames) {
    const [dir, base] = splitDirectory(name);
    // Bare names are taken to be in the header's directory.
    const full = (dir === '' ? headerDir : dir) + base;
    if (!byLowerName.has(full.toLowerCase())) byLowerName.set(full.toLowerCase(), name);
  }
  for (const candidate of enviDataFileCandidates(headerName)) {
    const found = byLowerName.get(candidate.toLowerCase());
    if (found !== undefined && candidate.toLowerCase() !== headerName.toLowerCase()) return found;
  }
  return null;
}
