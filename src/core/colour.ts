/**
 * The sRGB transfer function: colours are stored and picked in sRGB (what a colour picker shows), and lit, blended
 * and exported to glTF in linear light.
 */

/** An sRGB component from 0 to 1 in linear light; 1 stays exactly 1. */
export function linearFromSrgb(c: number): number {
  return c <= 0.04045 ? c / 12.92 : Math.min(1, ((c + 0.055) / 1.055) ** 2.4);
}

/** A linear component from 0 to 1 in sRGB; 1 stays exactly 1 (the formula's rounding would leave it just below). */
export function srgbFromLinear(c: number): number {
  return c <= 0.0031308 ? c * 12.92 : c >= 1 ? 1 : 1.055 * c ** (1 / 2.4) - 0.055;
}
