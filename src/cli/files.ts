import {
  closeSync,
  constants,
  fchmodSync,
  fstatSync,
  lstatSync,
  openSync,
  readSync,
  readdirSync,
  readlinkSync,
  renameSync,
  rmSync,
  writeSync,
} from 'node:fs';
import { type FileHandle, open } from 'node:fs/promises';
import { constants as os } from 'node:os';
import { basename, dirname, join, resolve } from 'node:path';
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

/** Where replacing `path` writes: the file a symbolic link points to (the link stays a link), and its mode if it exists. */
function replacedFile(path: string): { target: string; mode: number | null } {
  let target = resolve(path);
  // Follow links one at a time, so that a dangling link is followed to where its file is to be.
  for (let hops = 0; hops < 40; hops++) {
    let link;
    try {
      link = lstatSync(target);
    } catch {
      return { target, mode: null };
    }
    if (!link.isSymbolicLink()) return { target, mode: link.mode & 0o7777 };
    target = resolve(dirname(target), readlinkSync(target));
  }
  throw new InputError(`${path}: cannot be written: too many levels of symbolic links`);
}

/** The file written beside `target` until it is complete: short, whatever the target's name, so it never is too long. */
function partialName(target: string, pid: number | string = process.pid): string {
  return join(dirname(target), `.${basename(target).slice(0, 64)}.${pid}.partial`);
}

/** A partial file's name with its process id taken out, as it is for whatever process wrote it. */
const anyPid = (name: string) => name.replace(/\.\d+\.partial$/, '.*.partial');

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
  const { target, mode } = replacedFile(path);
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

/** replaceFile for library callers that write synchronously (no signal is handled while it runs). */
export function replaceFileSync(path: string, write: (fd: number) => void): void {
  const { target, mode } = replacedFile(path);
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
