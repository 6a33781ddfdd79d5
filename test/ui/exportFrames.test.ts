import { describe, expect, it } from 'vitest';
import { outputPath } from '../../src/cli/frameSpec.js';
import { frameFileName } from '../../src/ui/exportFrames.js';

describe('frameFileName (Export frames)', () => {
  it("names a frame as the command line's outputPath does where the pattern has a place for the number", () => {
    for (const pattern of ['ball_####.png', 'ball_#.png', 'ball_%04d.png', 'ball_%d.png']) {
      for (const frame of [-1234, -12, 0, 7, 12, 123456]) expect(frameFileName(pattern, frame)).toBe(outputPath(pattern, frame));
    }
    expect(frameFileName('ball_####.png', -12)).toBe('ball_-0012.png');
  });

  it('adds the frame number and ".png" to a pattern without a place for it, keeping the sign of a negative frame', () => {
    expect(frameFileName('ball', 12)).toBe('ball12.png');
    expect(frameFileName('ball', -12)).toBe('ball-12.png');
    expect(frameFileName('ball', 0)).toBe('ball0.png');
  });
});
