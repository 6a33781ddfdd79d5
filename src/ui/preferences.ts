import { type Keymap, isKeymap } from '../editor/keymap.js';

/** Where the keymap is kept: the browser's localStorage, for every tab of this editor. */
const KEYMAP_KEY = 'animation-playground.keymap';

/** The keymap chosen last, or Maya's (the editor's own) when none was or the browser keeps no data. */
export function storedKeymap(): Keymap {
  try {
    const value = localStorage.getItem(KEYMAP_KEY);
    return isKeymap(value) ? value : 'maya';
  } catch {
    return 'maya';
  }
}

/** Keeps the keymap for the next visit; false when the browser refuses to store it. */
export function storeKeymap(keymap: Keymap): boolean {
  try {
    localStorage.setItem(KEYMAP_KEY, keymap);
    return true;
  } catch {
    return false;
  }
}
