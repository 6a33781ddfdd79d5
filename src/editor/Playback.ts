import type { EditorSession } from './EditorSession.js';

/** Time and frame ticks: the browser's animation frames by default, any other clock in tests and tools. */
export interface FrameClock {
  now(): number;
  /** Calls `tick` once, at the next frame drawn; returns a handle for `cancel`. */
  request(tick: () => void): number;
  cancel(handle: number): void;
}

interface AnimationFrames {
  requestAnimationFrame(tick: () => void): number;
  cancelAnimationFrame(handle: number): void;
}

/** The browser's clock, looked up when used: the editor engine also loads where there are no animation frames. */
export const ANIMATION_FRAME_CLOCK: FrameClock = {
  now: () => performance.now(),
  request: (tick) => (globalThis as unknown as AnimationFrames).requestAnimationFrame(tick),
  cancel: (handle) => (globalThis as unknown as AnimationFrames).cancelAnimationFrame(handle),
};

/**
 * Real-time playback at the scene's frames per second over its Start–End range, as Blender plays (the visible
 * range only frames the timeline). The frame shown is computed from the time since play started, never accumulated
 * per tick, so slow frames are dropped and time does not drift.
 */
export class Playback {
  private startTime = 0;
  private startFrame = 0;
  private request = 0;

  constructor(
    private readonly session: EditorSession,
    private readonly clock: FrameClock = ANIMATION_FRAME_CLOCK,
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
    const { start, end } = this.range();
    if (this.session.frame >= end || this.session.frame < start) this.session.setFrame(start);
    this.startTime = this.clock.now();
    this.startFrame = this.session.frame;
    this.session.setPlaying(true);
    this.request = this.clock.request(this.tick);
  }

  pause(): void {
    if (!this.playing) return;
    this.clock.cancel(this.request);
    this.session.setPlaying(false);
    // The frame may be fractional: playback shows whole frames only.
    this.session.setFrame(Math.round(this.session.frame));
  }

  /** Stops and returns to the scene's start. */
  stop(): void {
    this.pause();
    this.session.setFrame(this.range().start);
  }

  /** The frames played: the scene's Start to End. */
  private range(): { start: number; end: number } {
    const { frameStart, frameEnd } = this.session.scene.time;
    return { start: frameStart, end: frameEnd };
  }

  /** The frame playback shows `elapsed` milliseconds after it started. */
  frameAt(elapsed: number): { frame: number; finished: boolean } {
    const { start, end } = this.range();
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
    const { frame, finished } = this.frameAt(this.clock.now() - this.startTime);
    if (frame !== this.session.frame) this.session.setFrame(frame);
    if (finished) this.pause();
    else this.request = this.clock.request(this.tick);
  };
}
