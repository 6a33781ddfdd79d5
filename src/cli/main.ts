#!/usr/bin/env node
import { main, UsageError, USAGE } from './cli.js';
import { SceneFileError } from '../io/SceneFileError.js';
import { ChannelError } from '../core/Channel.js';
import { SceneError } from '../core/Scene.js';
import { InputError } from './InputError.js';

function run(): void {
  try {
    process.exitCode = main(process.argv.slice(2));
  } catch (error) {
    if (error instanceof SceneFileError) {
      process.stderr.write(`${process.argv[3] ?? ''}: ${error.message}\n`);
      process.exitCode = 1;
    } else if (error instanceof InputError || error instanceof ChannelError || error instanceof SceneError) {
      // A value the command cannot use, or an edit the scene's rules refuse: nothing was written.
      process.stderr.write(`${error.message}\n`);
      process.exitCode = 1;
    } else if (error instanceof UsageError || (error as { code?: string }).code?.startsWith('ERR_PARSE_ARGS')) {
      process.stderr.write(`${(error as Error).message}\n${USAGE}\n`);
      process.exitCode = 2;
    } else if ((error as NodeJS.ErrnoException).code === 'ENOENT') {
      process.stderr.write(`${(error as Error).message}\n`);
      process.exitCode = 1;
    } else {
      throw error;
    }
  }
}

run();
