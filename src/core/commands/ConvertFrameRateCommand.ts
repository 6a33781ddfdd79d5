import { MAX_FRAME } from '../limits.js';
import { type Scene, SceneError, type SceneTime, checkTime } from '../Scene.js';
import { type Command, CompositeCommand } from './Command.js';
import { ALL_OBJECTS, ScaleKeysInTimeCommand } from './RetimeCommand.js';
import { SetTimeCommand } from './SetTimeCommand.js';

/**
 * Converts the scene to another frame rate so that it plays the same in seconds: from F to N frames per second,
 * every key scales in time by N / F about frame 0, and so do the frame range and the current frame. Frames may be
 * fractional in this model, so the scaled range and current frame are kept exact rather than rounded to whole
 * frames. One step: undo restores keys, range, rate and current frame.
 */
export class ConvertFrameRateCommand implements Command {
  readonly label: string;
  private steps: Command | null = null;

  constructor(private readonly framesPerSecond: number) {
    this.label = `Convert to ${framesPerSecond} fps`;
  }

  apply(scene: Scene): void {
    const steps = this.steps ?? this.plan(scene);
    steps.apply(scene);
    this.steps = steps;
  }

  revert(scene: Scene): void {
    this.steps!.revert(scene);
  }

  /** The steps, from the scene's rate at the first apply: a redo repeats them as they were. */
  private plan(scene: Scene): Command {
    checkTime({ ...scene.time, framesPerSecond: this.framesPerSecond });
    const { frameStart, frameEnd, framesPerSecond: from } = scene.time;
    const factor = this.framesPerSecond / from;
    const time: SceneTime = { frameStart: frameStart * factor, frameEnd: frameEnd * factor, framesPerSecond: this.framesPerSecond };
    const frame = scene.frameCurrent * factor;
    for (const [what, value] of [['start frame', time.frameStart], ['end frame', time.frameEnd], ['current frame', frame]] as const) {
      if (Math.abs(value) > MAX_FRAME) {
        throw new SceneError(`at ${this.framesPerSecond} fps the ${what} would be ${value}, beyond Blender's frame range ±${MAX_FRAME}`);
      }
    }
    return new CompositeCommand(this.label, [
      new ScaleKeysInTimeCommand(ALL_OBJECTS, factor, 0),
      new SetTimeCommand(time),
      new SetFrameCurrentStep(frame),
    ]);
  }
}

/** The current frame as a step of a conversion, which must restore it on undo (setting it alone is not an edit). */
class SetFrameCurrentStep implements Command {
  readonly label = 'Set current frame';
  private before = 0;

  constructor(private readonly frame: number) {}

  apply(scene: Scene): void {
    this.before = scene.frameCurrent;
    scene.setFrameCurrent(this.frame);
  }

  revert(scene: Scene): void {
    scene.setFrameCurrent(this.before);
  }
}
