// File access for the CLI, confined to one object's folder: a path must pass the path rule, and
// only regular files whose real path (symlinks resolved) stays inside the folder's real path are
// read or written — no symlink out, no device (/dev/zero), no FIFO — and reads are size-capped.
import { constants } from 'node:fs';
import { lstat, mkdir, open, realpath, rename, rm, stat, type FileHandle } from 'node:fs/promises';
import { dirname, join, relative, sep } from 'node:path';
import { relativePathProblem } from '../src/dataset';

export class FolderAccessError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'FolderAccessError';
  }
}

const inside = (root: string, real: string): boolean => real.startsWith(root + sep);

export class ObjectFolder {
  private constructor(
    /** The folder as given (for messages). */
    readonly path: string,
    /** Its real path, symlinks resolved. */
    readonly real: string,
    /** The largest file a read accepts, in bytes. */
    readonly maxReadBytes: number,
  ) {}

  static async open(path: string, maxReadBytes: number): Promise<ObjectFolder> {
    return new ObjectFolder(path, await realpath(path), maxReadBytes);
  }

  /** The real path of `rel` after the checks, or a FolderAccessError naming `field`. */
  private async check(rel: string, field: string): Promise<string> {
    const problem = relativePathProblem(rel);
    if (problem !== null) throw new FolderAccessError(`${field}: unsafe path ${JSON.stringify(rel.slice(0, 80))}: ${problem}`);
    let real: string;
    try {
      real = await realpath(join(this.real, rel));
    } catch {
      throw new FolderAccessError(`${field}: ${rel} is missing from ${this.path}`);
    }
    if (!inside(this.real, real)) throw new FolderAccessError(`${field}: ${rel} leads outside the object's folder (to ${real}); only files inside it are read`);
    return real;
  }

  /** Reads a regular file inside the folder. */
  async read(rel: string, field: string): Promise<Uint8Array> {
    const real = await this.check(rel, field);
    // O_NOFOLLOW | O_NONBLOCK: a symlink swapped in after the check is not followed, and a FIFO does not block.
    const handle = await open(real, constants.O_RDONLY | constants.O_NOFOLLOW | constants.O_NONBLOCK).catch(() => {
      throw new FolderAccessError(`${field}: ${rel} cannot be opened`);
    });
    try {
      const info = await handle.stat();
      if (!info.isFile()) throw new FolderAccessError(`${field}: ${rel} is not a regular file (a device, FIFO or folder is never read)`);
      if (info.size > this.maxReadBytes) {
        throw new FolderAccessError(`${field}: ${rel} is ${info.size} bytes, over the ${this.maxReadBytes}-byte limit on one file`);
      }
      const out = new Uint8Array(info.size);
      let at = 0;
      while (at < out.length) {
        const { bytesRead } = await handle.read(out, at, out.length - at, at);
        if (bytesRead === 0) break;
        at += bytesRead;
      }
      return at === out.length ? out : out.subarray(0, at);
    } finally {
      await handle.close();
    }
  }

  /**
   * Opens a regular file inside the folder for streaming reads (no size cap: the caller reads it
   * in blocks and checks its size against what the file's header says).
   */
  async openRead(rel: string, field: string): Promise<{ handle: FileHandle; size: number }> {
    const real = await this.check(rel, field);
    const handle = await open(real, constants.O_RDONLY | constants.O_NOFOLLOW | constants.O_NONBLOCK).catch(() => {
      throw new FolderAccessError(`${field}: ${rel} cannot be opened`);
    });
    const info = await handle.stat();
    if (!info.isFile()) {
      await handle.close();
      throw new FolderAccessError(`${field}: ${rel} is not a regular file (a device, FIFO or folder is never read)`);
    }
    return { handle, size: info.size };
  }

  /** Opens (creating or truncating) a regular file for positional writes, by the same checks as write. */
  async openWrite(rel: string, field: string): Promise<FileHandle> {
    await this.write(rel, new Uint8Array(0), field);
    return open(join(this.real, rel), constants.O_WRONLY | constants.O_NOFOLLOW);
  }

  /** Removes a file or folder tree inside the folder (a missing one is no error). */
  async remove(rel: string, field: string): Promise<void> {
    const problem = relativePathProblem(rel);
    if (problem !== null) throw new FolderAccessError(`${field}: unsafe path ${JSON.stringify(rel.slice(0, 80))}: ${problem}`);
    const parent = await realpath(dirname(join(this.real, rel))).catch(() => null);
    if (parent === null) return;
    if (parent !== this.real && !inside(this.real, parent)) throw new FolderAccessError(`${field}: ${rel} leads outside the object's folder`);
    await rm(join(parent, rel.split('/').pop()!), { recursive: true, force: true });
  }

  /** Renames `from` to `to` inside the folder (the atomic last step of a streamed output). */
  async rename(from: string, to: string, field: string): Promise<void> {
    for (const rel of [from, to]) {
      const problem = relativePathProblem(rel);
      if (problem !== null) throw new FolderAccessError(`${field}: unsafe path ${JSON.stringify(rel.slice(0, 80))}: ${problem}`);
    }
    await rename(join(this.real, from), join(this.real, to));
  }

  /**
   * Writes a regular file inside the folder, creating its sub-folders; refuses a target (or a
   * folder on the way) that is a symlink leading out, and never writes through a symlink.
   */
  async write(rel: string, data: Uint8Array | string, field: string): Promise<void> {
    const problem = relativePathProblem(rel);
    if (problem !== null) throw new FolderAccessError(`${field}: unsafe path ${JSON.stringify(rel.slice(0, 80))}: ${problem}`);
    const target = join(this.real, rel);
    const parent = dirname(target);
    // Each existing folder on the way must resolve inside; then the new ones are made.
    for (let p = parent; ; p = dirname(p)) {
      const real = await realpath(p).catch(() => null);
      if (real !== null) {
        if (real !== this.real && !inside(this.real, real)) throw new FolderAccessError(`${field}: ${relative(this.real, p)} leads outside the object's folder (to ${real}); nothing is written through it`);
        break;
      }
      if (p === this.real || dirname(p) === p) break;
    }
    await mkdir(parent, { recursive: true });
    const realParent = await realpath(parent);
    if (realParent !== this.real && !inside(this.real, realParent)) throw new FolderAccessError(`${field}: ${rel} would be written outside the object's folder`);
    const existing = await lstat(target).catch(() => null);
    if (existing && !existing.isFile()) throw new FolderAccessError(`${field}: ${rel} exists and is not a regular file (a symlink is never written through)`);
    const handle = await open(target, constants.O_WRONLY | constants.O_CREAT | constants.O_TRUNC | constants.O_NOFOLLOW, 0o644);
    try {
      await handle.writeFile(data);
    } finally {
      await handle.close();
    }
  }

  /**
   * A FetchBytes for the dataset loaders, whose paths are this folder joined with a relative
   * path (resolveAssetPath): the relative part is read through `read`.
   */
  fetcher(): (path: string) => Promise<Uint8Array> {
    return async (path: string) => {
      const rel = relative(this.path, path).split(sep).join('/');
      return this.read(rel, rel);
    };
  }
}

/** Whether a path is a folder (following symlinks); false when it does not exist. */
export async function isFolder(path: string): Promise<boolean> {
  return (await stat(path).catch(() => null))?.isDirectory() ?? false;
}
