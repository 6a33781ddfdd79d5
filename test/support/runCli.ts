import { type ChildProcess, spawn } from 'node:child_process';

/** The built command, as `npx animation-playground` runs it (`npm test` builds it first). */
export const BIN = 'dist/cli/main.js';

export interface CliResult {
  code: number | null;
  signal: NodeJS.Signals | null;
  stdout: string;
  stderr: string;
}

/**
 * Runs the command without blocking the test (several may run at once); `started` hears the process. With `group`,
 * it leads a process group of its own, which a test signals as a farm signals a task (the browser it starts too).
 */
export function runCli(args: string[], env: Record<string, string> = {}, started?: (child: ChildProcess) => void, group = false): Promise<CliResult> {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [BIN, ...args], { env: { ...process.env, ...env }, detached: group });
    let stdout = '';
    let stderr = '';
    child.stdout.on('data', (d: Buffer) => (stdout += d));
    child.stderr.on('data', (d: Buffer) => (stderr += d));
    child.on('error', reject);
    child.on('close', (code, signal) => resolve({ code, signal, stdout, stderr }));
    started?.(child);
  });
}
