import { MAX_NAME_LENGTH } from './limits.js';

/**
 * Names made unique the way Blender makes them: the first "Cube" stays "Cube", the next ones become "Cube.001",
 * "Cube.002", …, taking the lowest number not in use; a name that already ends in ".NNN" is numbered from its base.
 * Where names must fit a number of UTF-8 bytes (`maxBytes`: Blender keeps 63 of an object's name), a name is cut
 * there first, and a numbered one cuts its base to make room for the number, so that what Blender keeps of each
 * name is still unique.
 */

/** Blender's limit on an object's name, in UTF-8 bytes (MAX_ID_NAME less its type code and terminator). */
export const BLENDER_NAME_BYTES = 63;

/** `name` if it is free, else its base with the lowest free number ("Cube" → "Cube.001" when "Cube" is taken). */
export function uniqueName(name: string, taken: ReadonlySet<string>, maxBytes = Infinity): string {
  const cut = withinBytes(name, maxBytes);
  if (!taken.has(cut)) return cut;
  const base = baseName(cut);
  for (let n = 1; ; n++) {
    const candidate = numbered(base, n, maxBytes);
    if (!taken.has(candidate)) return candidate;
  }
}

/** Each of `names` made unique among them, in order (for a file that names every object once, as glTF does). */
export function uniqueNames(names: readonly string[], maxBytes = Infinity): string[] {
  const taken = new Set<string>();
  // Per base, where to look for the next free number: a thousand cubes then cost a thousand steps, not a million.
  const nextFree = new Map<string, number>();
  return names.map((name) => {
    let unique = withinBytes(name, maxBytes);
    if (taken.has(unique)) {
      const base = baseName(unique);
      let n = nextFree.get(base) ?? 1;
      for (; taken.has((unique = numbered(base, n, maxBytes))); n++);
      nextFree.set(base, n + 1);
    }
    taken.add(unique);
    return unique;
  });
}

function baseName(name: string): string {
  return name.replace(/\.\d{3,}$/, '');
}

/**
 * "Ball" numbered 1 is "Ball.001". A name at the length limit (or at `maxBytes`) loses characters at its end to
 * make room for the number (never half of a character pair).
 */
function numbered(base: string, n: number, maxBytes: number): string {
  const suffix = `.${String(n).padStart(3, '0')}`;
  let kept = base.slice(0, MAX_NAME_LENGTH - suffix.length);
  if (kept.length < base.length && /[\ud800-\udbff]$/.test(kept)) kept = kept.slice(0, -1);
  return withinBytes(kept, maxBytes - suffix.length) + suffix;
}

/** The longest start of `name` of at most `maxBytes` bytes in UTF-8, cut between characters. */
function withinBytes(name: string, maxBytes: number): string {
  let bytes = 0;
  let end = 0;
  for (const character of name) {
    const code = character.codePointAt(0)!;
    bytes += code < 0x80 ? 1 : code < 0x800 ? 2 : code < 0x10000 ? 3 : 4;
    if (bytes > maxBytes) return name.slice(0, end);
    end += character.length;
  }
  return name;
}
