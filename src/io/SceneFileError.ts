/** A scene file that cannot be read: says where (line, column, element) and what is wrong. */
export class SceneFileError extends Error {
  constructor(
    readonly reason: string,
    readonly line: number,
    readonly column: number,
    readonly element: string | null,
  ) {
    super(`line ${line}${element ? `, <${element}>` : ''}: ${reason}`);
    this.name = 'SceneFileError';
  }
}
