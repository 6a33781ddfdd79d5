/**
 * A value on the command line that the command cannot use (a number that is not one, an object that is not in the
 * file): exit 1 with the message, as for a bad file. A mistake in how the command is called is a UsageError (exit 2).
 */
export class InputError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'InputError';
  }
}
