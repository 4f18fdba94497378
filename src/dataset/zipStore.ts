// A minimal ZIP writer (PKWARE APPNOTE 6.3, "stored" entries with CRC-32, UTF-8 names), for the
// curator's "export object folder": the images and GLB it holds are compressed already, so storing
// costs little and needs no deflate. No ZIP64: an archive over 4 GiB or 65 535 entries is refused.

export interface ZipEntry {
  /** '/'-separated path inside the archive. */
  path: string;
  bytes: Uint8Array;
}

const CRC_TABLE = (() => {
  const t = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    t[n] = c >>> 0;
  }
  return t;
})();

/** CRC-32 (ISO 3309, the polynomial ZIP and PNG use). */
export function crc32(bytes: Uint8Array): number {
  let c = 0xffffffff;
  for (let i = 0; i < bytes.length; i++) c = CRC_TABLE[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/** MS-DOS time and date fields of `d` (local fields as given; ZIP has no time zone). */
function dosDateTime(d: Date): { time: number; date: number } {
  const year = Math.min(2107, Math.max(1980, d.getFullYear()));
  return {
    time: (d.getHours() << 11) | (d.getMinutes() << 5) | (d.getSeconds() >> 1),
    date: ((year - 1980) << 9) | ((d.getMonth() + 1) << 5) | d.getDate(),
  };
}

/** The archive of `entries`, in their order; `modified` stamps every entry (default 1980-01-01, so the bytes are reproducible). */
export function zipStore(entries: readonly ZipEntry[], modified: Date = new Date(1980, 0, 1)): Uint8Array {
  if (entries.length > 0xffff) throw new RangeError(`a ZIP without ZIP64 holds at most 65535 entries, not ${entries.length}`);
  const enc = new TextEncoder();
  const { time, date } = dosDateTime(modified);
  const names = entries.map((e) => enc.encode(e.path));
  const seen = new Set<string>();
  for (const e of entries) {
    if (!e.path || e.path.startsWith('/') || e.path.split('/').some((s) => s === '..' || s === '')) throw new RangeError(`zip entry "${e.path}": must be a relative path without empty or ".." segments`);
    if (seen.has(e.path)) throw new RangeError(`zip entry "${e.path}" is given twice`);
    seen.add(e.path);
  }
  let size = 22;
  entries.forEach((e, i) => (size += 30 + names[i].length + e.bytes.length + 46 + names[i].length));
  if (size > 0xffffffff) throw new RangeError(`the archive would be ${size} bytes: a ZIP without ZIP64 holds at most 4 GiB`);
  const out = new Uint8Array(size);
  const view = new DataView(out.buffer);
  let at = 0;
  const u16 = (v: number): void => { view.setUint16(at, v, true); at += 2; };
  const u32 = (v: number): void => { view.setUint32(at, v >>> 0, true); at += 4; };
  const crcs: number[] = [];
  const offsets: number[] = [];
  entries.forEach((e, i) => {
    const crc = crc32(e.bytes);
    crcs.push(crc);
    offsets.push(at);
    u32(0x04034b50); // local file header
    u16(20); // version needed: 2.0
    u16(0x0800); // flags: UTF-8 names
    u16(0); // method: stored
    u16(time); u16(date);
    u32(crc); u32(e.bytes.length); u32(e.bytes.length);
    u16(names[i].length); u16(0);
    out.set(names[i], at); at += names[i].length;
    out.set(e.bytes, at); at += e.bytes.length;
  });
  const cdStart = at;
  entries.forEach((e, i) => {
    u32(0x02014b50); // central directory header
    u16(0x0314); // made by: UNIX, 2.0 (so unzip applies the mode below)
    u16(20); u16(0x0800); u16(0);
    u16(time); u16(date);
    u32(crcs[i]); u32(e.bytes.length); u32(e.bytes.length);
    u16(names[i].length); u16(0); u16(0); // name, extra, comment lengths
    u16(0); u16(0); // disk, internal attributes
    u32((0o100644 << 16) >>> 0); // external attributes: a regular file, rw-r--r--
    u32(offsets[i]);
    out.set(names[i], at); at += names[i].length;
  });
  const cdSize = at - cdStart;
  u32(0x06054b50); // end of central directory
  u16(0); u16(0); u16(entries.length); u16(entries.length);
  u32(cdSize); u32(cdStart); u16(0);
  return out;
}
