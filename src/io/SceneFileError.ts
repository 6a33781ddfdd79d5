import { printable } from '../core/printable.js';

/** A scene file that cannot be read: says where (line, column, element) and what is wrong. */
export class SceneFileError extends Error {
  constructor(
    readonly reason: string,
    readonly line: number,
    readonly column: number,
    readonly element: string | null,
  ) {
    // A file's names and values are in the reason: shown on one line, bounded, nothing a terminal would obey.
    super(printable(`line ${line}${element ? `, <${element}>` : ''}: ${reason}`));
    this.name = 'SceneFileError';
  }
}
