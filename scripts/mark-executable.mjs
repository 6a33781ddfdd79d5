// tsc keeps the shebang line but not the executable bit that `bin` needs.
import { chmodSync } from 'node:fs';
chmodSync(new URL('../dist/cli/main.js', import.meta.url), 0o755);
