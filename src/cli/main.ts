#!/usr/bin/env node
import { failureLine, main, UsageError, USAGE } from './cli.js';

/**
 * Runs the command. Every failure is one line on stderr and exit 1 (2 for a mistake in how the command is called):
 * a file that is missing, a directory, unreadable or too large, a scene file with an error, an output that cannot be
 * written, a value or an edit that is refused. A reader of the output that goes away (`| head`) ends the command
 * quietly.
 */
async function run(): Promise<void> {
  try {
    process.exitCode = await main(process.argv.slice(2));
  } catch (error) {
    if (error instanceof UsageError || (error as { code?: string }).code?.startsWith('ERR_PARSE_ARGS')) {
      process.stderr.write(`${failureLine(error)}\n${USAGE}\n`);
      process.exitCode = 2;
    } else if ((error as NodeJS.ErrnoException).code === 'EPIPE') {
      // As a program that SIGPIPE ends (Node ignores the signal).
      process.exitCode = 141;
    } else {
      process.stderr.write(`${failureLine(error)}\n`);
      process.exitCode = 1;
    }
  }
}

void run();
