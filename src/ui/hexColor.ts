import type { Color } from '../core/types.js';

/** A colour of components from 0 to 1 as the "#rrggbb" of a colour input. */
export function toHex({ r, g, b }: Color): string {
  return `#${[r, g, b].map((c) => Math.round(c * 255).toString(16).padStart(2, '0')).join('')}`;
}

/** A colour input's "#rrggbb" as components from 0 to 1. */
export function fromHex(hex: string): Color {
  const n = Number.parseInt(hex.slice(1), 16);
  return { r: ((n >> 16) & 255) / 255, g: ((n >> 8) & 255) / 255, b: (n & 255) / 255 };
}
