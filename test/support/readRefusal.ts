import { expect } from 'vitest';
import { readScene } from '../../src/io/readScene.js';
import { SceneFileError } from '../../src/io/SceneFileError.js';

/** The line of a file's text where `needle` first stands (1 for the first). */
export function lineOf(text: string, needle: string): number {
  return text.slice(0, text.indexOf(needle)).split('\n').length;
}

/** The error the reader refuses `text` with; the test fails when it reads or throws anything else. */
export function readError(text: string, options = {}): SceneFileError {
  try {
    readScene(text, options);
  } catch (error) {
    expect(error).toBeInstanceOf(SceneFileError);
    return error as SceneFileError;
  }
  throw new Error('the file was accepted');
}
