import { createHash, randomBytes } from 'node:crypto';
import {
  type Stats,
  closeSync,
  constants,
  fchmodSync,
  fstatSync,
  lstatSync,
  openSync,
  readSync,
  readdirSync,
  readlinkSync,
  realpathSync,
  renameSync,
  rmSync,
  statSync,
  writeSync,
} from 'node:fs';
import { type FileHandle, open } from 'node:fs/promises';
import { constants as os } from 'node:os';
import { basename, dirname, isAbsolute, join, resolve, sep } from 'node:path';
import { InputError } from './InputError.js';

/**
 * The command line's files: input read with a limit, output replacing a file only once it is complete. Every
 * failure of the system becomes an InputError naming the file, one line for the user rather than a stack trace.
 */

/** The system's reason for an error of a file operation, "no such file or directory (ENOENT)", or its message. */
export function systemReason(error: unknown): string {
  const { code, message } = error as NodeJS.ErrnoException;
  if (typeof code !== 'string') return message;
  // Node's message is "CODE: reason, syscall 'path'"; the caller names the file itself.
  const reason = /^[A-Z0-9_]+: (.*?), \w+(?: '.*')?$/.exec(message)?.[1];
  return reason ? `${reason} (${code})` : code;
}

/** Whether an error is one of a system call (a file that is missing, unreadable, a directory, a full disk). */
export function isSystemError(error: unknown): error is NodeJS.ErrnoException {
  return error instanceof Error && typeof (error as NodeJS.ErrnoException).syscall === 'string';
}

const READ_BYTES = 1 << 20;

/**
 * The bytes of a file, read until its end or until there are more than `maxBytes`, which is refused at once: the
 * size the file system reports is not trusted, since a FIFO or a device reports none and may never end.
 */
export function readFileLimited(path: string, maxBytes: number): Uint8Array {
  let fd: number;
  try {
    fd = openSync(path, 'r');
  } catch (error) {
    throw new InputError(`${path}: cannot be read: ${systemReason(error)}`);
  }
  try {
    const stat = fstatSync(fd);
    if (stat.isDirectory()) throw new InputError(`${path}: cannot be read: it is a directory`);
    // A regular file's size is the first guess; the buffer grows if the file has grown meanwhile.
    let buffer = new Uint8Array(Math.min(maxBytes + 1, stat.isFile() ? stat.size + 1 : READ_BYTES));
    let length = 0;
    for (;;) {
      if (length === buffer.length) {
        const grown = new Uint8Array(Math.min(maxBytes + 1, buffer.length * 2));
        grown.set(buffer);
        buffer = grown;
      }
      const read = readSync(fd, buffer, length, buffer.length - length, null);
      if (read === 0) break;
      length += read;
      if (length > maxBytes) throw new InputError(`${path}: the file is larger than the limit of ${maxBytes} bytes`);
    }
    return buffer.subarray(0, length);
  } catch (error) {
    if (error instanceof InputError) throw error;
    throw new InputError(`${path}: cannot be read: ${systemReason(error)}`);
  } finally {
    closeSync(fd);
  }
}

/**
 * Where replacing `path` writes. A regular file (through any symbolic links) is replaced where the kernel resolves
 * it, not where its text would lead (`sub/../scene.xml` with `sub` a link is in the folder `sub` points to), and
 * keeps its mode; a link stays a link. A dangling link is followed to where its file is to be. A pipe or a
 * character device (a FIFO, /dev/stdout, /dev/null) is written into, never replaced by a file; anything else that
 * is not a regular file is refused.
 */
function replacedFile(path: string): { target: string; mode: number | null; inPlace: boolean } {
  if (STDOUT.has(path)) return { target: path, mode: null, inPlace: true };
  let existing: Stats | null = null;
  try {
    existing = statSync(path);
  } catch (error) {
    if ((error as NodeJS.ErrnoException).code !== 'ENOENT') throw new InputError(`${path}: cannot be written: ${systemReason(error)}`);
  }
  if (existing !== null) {
    if (existing.isFIFO() || existing.isCharacterDevice()) return { target: path, mode: null, inPlace: true };
    if (!existing.isFile()) throw new InputError(`${path}: cannot be written: it is ${kindOf(existing)}, not a regular file`);
    return { target: realpathSync.native(path), mode: existing.mode & 0o7777, inPlace: false };
  }
  // Nothing there yet: the folder as the kernel resolves it, then the links of the last part one at a time, each
  // relative to the folder it is in, as the kernel reads them.
  let target = isAbsolute(path) ? path : `${process.cwd()}${sep}${path}`;
  for (let hops = 0; hops < 40; hops++) {
    let folder: string;
    try {
      folder = realpathSync.native(dirname(target));
    } catch (error) {
      throw new InputError(`${path}: cannot be written: ${systemReason(error)}`);
    }
    target = join(folder, basename(target));
    let link;
    try {
      link = lstatSync(target);
    } catch {
      return { target, mode: null, inPlace: false };
    }
    if (!link.isSymbolicLink()) return { target, mode: link.mode & 0o7777, inPlace: false };
    const to = readlinkSync(target);
    target = isAbsolute(to) ? to : `${folder}${sep}${to}`;
  }
  throw new InputError(`${path}: cannot be written: too many levels of symbolic links`);
}

/** The names of this process's standard output: written to as it is (a pipe, a socket, a terminal or a file). */
const STDOUT = new Set(['-', '/dev/stdout', '/dev/fd/1', '/proc/self/fd/1']);

/** Whether an output path names standard output ("-", /dev/stdout): written synchronously, through descriptor 1. */
export function isStandardOutput(path: string): boolean {
  return STDOUT.has(path);
}

function kindOf(stats: Stats): string {
  return stats.isDirectory() ? 'a directory' : stats.isSocket() ? 'a socket' : stats.isBlockDevice() ? 'a block device' : 'no file';
}

/**
 * The file written beside `target` until it is complete. Its name holds the target's (cut, with a hash of the whole
 * so that two long names never share one), the process id and a random part: two processes of one id (each PID 1 of
 * its container, on a farm's shared folder) never meet.
 */
export function partialName(target: string, pid: number | string = `${process.pid}-${RUN}`): string {
  const name = basename(target);
  const shown = name.length <= 64 ? name : `${name.slice(0, 40)}~${createHash('sha256').update(name).digest('hex').slice(0, 16)}`;
  return join(dirname(target), `.${shown}.${pid}.partial`);
}

/** This run's random part of its partial files' names. */
const RUN = randomBytes(4).toString('hex');

/** A partial file's name with its process id taken out, as it is for whatever process wrote it. */
const anyPid = (name: string) => name.replace(/\.\d+(?:-[0-9a-f]+)?\.partial$/, '.*.partial');

/**
 * Removes the partial files that writes of `paths` left behind when they were killed without warning (SIGKILL, a lost
 * machine), so that only complete files remain. Each folder is read once, however many paths lie in it; the
 * paths must be the caller's to write (no one else is writing them now).
 */
export function removeLeftPartials(paths: readonly string[]): void {
  const wanted = new Map<string, Set<string>>();
  for (const path of paths) {
    const partial = partialName(resolve(path), '*');
    const folder = dirname(partial);
    if (!wanted.has(folder)) wanted.set(folder, new Set());
    wanted.get(folder)!.add(basename(partial));
  }
  for (const [folder, names] of wanted) {
    let present: string[];
    try {
      present = readdirSync(folder);
    } catch {
      continue; // No folder: nothing was left there, and writing says why it cannot be made.
    }
    for (const name of present) if (name.endsWith('.partial') && names.has(anyPid(name))) rmSync(join(folder, name), { force: true });
  }
}

/** Exclusive, so no other file is ever overwritten; an existing file's content stays private until it has its mode. */
const PARTIAL_FLAGS = constants.O_WRONLY | constants.O_CREAT | constants.O_EXCL;
const partialMode = (mode: number | null) => (mode === null ? 0o666 : 0o600);

/**
 * Replaces the file at `path` with what `write` writes into a file beside it, renamed over it once complete: a
 * failed or interrupted save never leaves half a file, and the file keeps its mode (and a link its target). While
 * it writes, Ctrl+C (SIGINT) and SIGTERM remove the partial file and exit, with 130 and 143 as a shell reports them.
 */
export async function replaceFile(path: string, write: (file: FileHandle) => Promise<void>): Promise<void> {
  const { target, mode, inPlace } = replacedFile(path);
  if (inPlace) return writeInPlace(path, target, write);
  // What a run killed without warning left of this file is stale: no run of this one is writing it.
  removeLeftPartials([target]);
  const partial = partialName(target);
  const interrupted = (signal: NodeJS.Signals) => {
    rmSync(partial, { force: true });
    process.exit(128 + os.signals[signal]);
  };
  process.once('SIGINT', interrupted);
  process.once('SIGTERM', interrupted);
  let file: FileHandle | null = null;
  try {
    file = await open(partial, PARTIAL_FLAGS, partialMode(mode));
    await write(file);
    if (mode !== null) await file.chmod(mode);
    await file.close();
    file = null;
    renameSync(partial, target);
  } catch (error) {
    await file?.close().catch(() => {});
    rmSync(partial, { force: true });
    if (error instanceof InputError) throw error;
    throw new InputError(`${path}: cannot be written: ${systemReason(error)}`);
  } finally {
    process.off('SIGINT', interrupted);
    process.off('SIGTERM', interrupted);
  }
}

/** Writes into a pipe or a device (a FIFO, /dev/stdout): there is no file to replace, and nothing to leave half. */
async function writeInPlace(path: string, target: string, write: (file: FileHandle) => Promise<void>): Promise<void> {
  let file: FileHandle | null = null;
  try {
    file = await open(target, 'w');
    await write(file);
  } catch (error) {
    if (error instanceof InputError) throw error;
    throw new InputError(`${path}: cannot be written: ${systemReason(error)}`);
  } finally {
    await file?.close().catch(() => {});
  }
}

/** replaceFile for library callers that write synchronously (no signal is handled while it runs). */
export function replaceFileSync(path: string, write: (fd: number) => void): void {
  const { target, mode, inPlace } = replacedFile(path);
  if (inPlace) {
    // Standard output is written through the descriptor the process has (a socket cannot be opened by its name).
    const stdout = STDOUT.has(target);
    let fd: number | null = null;
    try {
      fd = stdout ? 1 : openSync(target, 'w');
      write(fd);
    } catch (error) {
      throw new InputError(`${path}: cannot be written: ${systemReason(error)}`);
    } finally {
      if (fd !== null && !stdout) closeSync(fd);
    }
    return;
  }
  removeLeftPartials([target]);
  const partial = partialName(target);
  let fd: number | null = null;
  try {
    fd = openSync(partial, PARTIAL_FLAGS, partialMode(mode));
    write(fd);
    if (mode !== null) fchmodSync(fd, mode);
    closeSync(fd);
    fd = null;
    renameSync(partial, target);
  } catch (error) {
    if (fd !== null) closeSync(fd);
    rmSync(partial, { force: true });
    if (error instanceof InputError) throw error;
    throw new InputError(`${path}: cannot be written: ${systemReason(error)}`);
  }
}

/** Writes all of `bytes` to `fd` (a write may take only part of them). */
export function writeAllSync(fd: number, bytes: Uint8Array): void {
  for (let offset = 0; offset < bytes.length; ) offset += writeSync(fd, bytes, offset, bytes.length - offset);
}
