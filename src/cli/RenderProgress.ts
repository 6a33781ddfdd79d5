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
  /** Frames to render: those of the video, or the files to write. */
  private readonly total: number;

  constructor(
    plan: RenderPlan,
    private readonly stream: Stream,
  ) {
    this.total = plan.video ? plan.video.end - plan.video.start + 1 : plan.jobs.length;
    const skipped = plan.skipped > 0 ? `, ${plan.skipped} already there` : '';
    const into = plan.video ? ` into ${plan.video.file}` : '';
    stream.write(`render: ${plan.share}: ${this.total} to render${into}${skipped}\n`);
  }

  frame(done: number, frame: number, file: string): void {
    const total = this.total;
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
    const rate = seconds > 0 ? ` (${(this.total / seconds).toFixed(2)} frames/s)` : '';
    this.stream.write(`${this.stream.isTTY ? '\n' : ''}render: ${this.total} frames written in ${seconds.toFixed(1)} s${rate}\n`);
  }
}
