import type { EditorSession } from './EditorSession.js';

/**
 * Real-time playback at the scene's frames per second. The frame shown is computed from the time since play
 * started, never accumulated per tick, so slow frames are dropped and time does not drift.
 */
export class Playback {
  private startTime = 0;
  private startFrame = 0;
  private request = 0;

  constructor(
    private readonly session: EditorSession,
    private readonly now: () => number = () => performance.now(),
  ) {}

  get playing(): boolean {
    return this.session.playing;
  }

  toggle(): void {
    if (this.playing) this.pause();
    else this.play();
  }

  play(): void {
    if (this.playing) return;
    const { start, end } = this.session.viewRange;
    if (this.session.frame >= end || this.session.frame < start) this.session.setFrame(start);
    this.startTime = this.now();
    this.startFrame = this.session.frame;
    this.session.playing = true;
    this.session.changed();
    this.request = requestAnimationFrame(this.tick);
  }

  pause(): void {
    if (!this.playing) return;
    cancelAnimationFrame(this.request);
    this.session.playing = false;
    // The frame may be fractional: playback shows whole frames only.
    this.session.setFrame(Math.round(this.session.frame));
    this.session.changed();
  }

  /** Stops and returns to the start of the visible range. */
  stop(): void {
    this.pause();
    this.session.setFrame(this.session.viewRange.start);
  }

  /** The frame playback shows `elapsed` milliseconds after it started. */
  frameAt(elapsed: number): { frame: number; finished: boolean } {
    const { start, end } = this.session.viewRange;
    const fps = this.session.scene.time.framesPerSecond;
    const advanced = Math.floor((elapsed / 1000) * fps + 1e-9);
    let frame = this.startFrame + advanced;
    if (frame <= end) return { frame, finished: false };
    if (!this.session.loop) return { frame: end, finished: true };
    const length = end - start + 1;
    frame = start + ((frame - start) % length);
    return { frame, finished: false };
  }

  private readonly tick = (): void => {
    if (!this.playing) return;
    const { frame, finished } = this.frameAt(this.now() - this.startTime);
    if (frame !== this.session.frame) this.session.setFrame(frame);
    if (finished) this.pause();
    else this.request = requestAnimationFrame(this.tick);
  };
}
