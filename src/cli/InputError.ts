/**
 * Input the command cannot use: a value on the command line (a number that is not one, an object that is not in
 * the file), or a file that cannot be read, is not a scene, or cannot be written. Exit 1 with the message, which
 * names the file. A mistake in how the command is called is a UsageError (exit 2).
 */
export class InputError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'InputError';
  }
}
