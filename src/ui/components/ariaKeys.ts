/** A shortcut as aria-keyshortcuts spells it ("Ctrl+Shift+Z" → "Control+Shift+Z"), for assistive technology. */
export function ariaKeys(shortcut: string | undefined): string | undefined {
  return shortcut?.replace(/^Ctrl\+/, 'Control+');
}
