import type { RenderPlan } from './render.js';

/** Where progress goes: a terminal gets a bar redrawn in place, anything else (a log) a line per frame. */
interface Stream {
  readonly isTTY?: boolean;
  readonly columns?: number;
  write(text: string): unknown;
}

/** The render's progress on stderr, so that stdout stays free for what scripts read. */
export class RenderProgress {
  private readonly started = performance.now();

  constructor(
    private readonly plan: RenderPlan,
    private readonly stream: Stream,
  ) {
    const skipped = plan.skipped > 0 ? `, ${plan.skipped} already there` : '';
    stream.write(`render: ${plan.share}: ${plan.jobs.length} to render${skipped}\n`);
  }

  frame(done: number, frame: number, file: string): void {
    const total = this.plan.jobs.length;
    if (!this.stream.isTTY) {
      this.stream.write(`frame ${frame} → ${file} (${done}/${total})\n`);
      return;
    }
    const width = Math.max(10, Math.min(40, (this.stream.columns ?? 80) - 40));
    const filled = Math.round((done / total) * width);
    this.stream.write(`\r[${'#'.repeat(filled)}${'-'.repeat(width - filled)}] ${done}/${total} frame ${frame}\u001b[K`);
  }

  finish(): void {
    const seconds = (performance.now() - this.started) / 1000;
    const rate = seconds > 0 ? ` (${(this.plan.jobs.length / seconds).toFixed(2)} frames/s)` : '';
    this.stream.write(`${this.stream.isTTY ? '\n' : ''}render: ${this.plan.jobs.length} frames written in ${seconds.toFixed(1)} s${rate}\n`);
  }
}
