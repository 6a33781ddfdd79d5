/**
 * The key bindings an animator brings along: Maya's (the editor's own: W/E/R tools, Alt+mouse navigation) or
 * Blender's (G/R/S modal transforms, I to key, H to hide, middle-mouse navigation). Each action states its keys
 * per keymap; the one chosen drives the keyboard, and the menus, the tool bar and the help show its keys.
 */
export type Keymap = 'maya' | 'blender';

export const KEYMAPS: readonly { readonly id: Keymap; readonly label: string }[] = [
  { id: 'maya', label: 'Maya' },
  { id: 'blender', label: 'Blender' },
];

export function isKeymap(value: unknown): value is Keymap {
  return KEYMAPS.some((k) => k.id === value);
}
