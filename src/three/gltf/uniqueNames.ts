/**
 * Names made unique the way Blender does: the first "Cube" stays "Cube", the next ones become "Cube.001",
 * "Cube.002", …, taking the lowest number not in use; a name that already ends in ".NNN" is numbered from its base.
 */
export function uniqueNames(names: readonly string[]): string[] {
  const taken = new Set<string>();
  // Per base, where to look for the next free number: a thousand cubes then cost a thousand steps, not a million.
  const nextFree = new Map<string, number>();
  return names.map((name) => {
    let unique = name;
    if (taken.has(unique)) {
      const base = name.replace(/\.\d{3,}$/, '');
      let n = nextFree.get(base) ?? 1;
      for (; taken.has((unique = `${base}.${String(n).padStart(3, '0')}`)); n++);
      nextFree.set(base, n + 1);
    }
    taken.add(unique);
    return unique;
  });
}
