import type { Scene } from '../core/Scene.js';
import { InputError } from './InputError.js';

/** The values of the command's options, read strictly: what is not a number is said to be none, never taken as NaN. */

export function parseNumber(option: string, text: string): number {
  const value = Number(text);
  if (text.trim() === '' || Number.isNaN(value)) throw new InputError(`${option} wants a number, not "${text}"`);
  return value;
}

/** A count such as a number of bytes: digits only. */
export function parseWholeNumber(option: string, text: string): number {
  const value = Number(text);
  if (!/^\d+$/.test(text) || !Number.isSafeInteger(value)) throw new InputError(`${option} wants a whole number, not "${text}"`);
  return value;
}

/** The id of an object of the scene, given as --object. */
export function objectId(scene: Scene, text: string): number {
  const id = Number(text);
  if (!/^\d+$/.test(text) || scene.object(id) === undefined) throw new InputError(`--object ${text}: no object with that id`);
  return id;
}
