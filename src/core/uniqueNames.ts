import { MAX_NAME_LENGTH } from './limits.js';

/**
 * Names made unique the way Blender makes them: the first "Cube" stays "Cube", the next ones become "Cube.001",
 * "Cube.002", …, taking the lowest number not in use; a name that already ends in ".NNN" is numbered from its base.
 */

/** `name` if it is free, else its base with the lowest free number ("Cube" → "Cube.001" when "Cube" is taken). */
export function uniqueName(name: string, taken: ReadonlySet<string>): string {
  if (!taken.has(name)) return name;
  const base = baseName(name);
  for (let n = 1; ; n++) {
    const candidate = numbered(base, n);
    if (!taken.has(candidate)) return candidate;
  }
}

/** Each of `names` made unique among them, in order (for a file that names every object once, as glTF does). */
export function uniqueNames(names: readonly string[]): string[] {
  const taken = new Set<string>();
  // Per base, where to look for the next free number: a thousand cubes then cost a thousand steps, not a million.
  const nextFree = new Map<string, number>();
  return names.map((name) => {
    let unique = name;
    if (taken.has(unique)) {
      const base = baseName(name);
      let n = nextFree.get(base) ?? 1;
      for (; taken.has((unique = numbered(base, n))); n++);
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
 * "Ball" numbered 1 is "Ball.001". A name at the length limit loses characters at its end to make room for the
 * number (never half of a character pair).
 */
function numbered(base: string, n: number): string {
  const suffix = `.${String(n).padStart(3, '0')}`;
  let kept = base.slice(0, MAX_NAME_LENGTH - suffix.length);
  if (kept.length < base.length && /[\ud800-\udbff]$/.test(kept)) kept = kept.slice(0, -1);
  return kept + suffix;
}
