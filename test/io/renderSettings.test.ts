import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { History } from '../../src/core/History.js';
import { DEFAULT_RENDER, renderCamera } from '../../src/core/RenderSettings.js';
import { DeleteObjectsCommand } from '../../src/core/commands/ObjectCommands.js';
import { SetRenderCommand } from '../../src/core/commands/SetRenderCommand.js';
import { readScene } from '../../src/io/readScene.js';
import { SceneFileError } from '../../src/io/SceneFileError.js';
import { writeScene } from '../../src/io/writeScene.js';

const BALL = readFileSync('examples/bouncing-ball.apg.xml', 'utf8');
const RENDER_LINE = / {4}<Render [^\n]*\n/;

function readError(text: string): SceneFileError {
  try {
    readScene(text);
  } catch (error) {
    if (error instanceof SceneFileError) return error;
    throw error;
  }
  throw new Error('the file was read');
}

describe('render settings in the scene file', () => {
  it('read back as they were written, through every field', () => {
    const scene = readScene(BALL);
    const settings = { width: 640, height: 360, camera: 40, background: { r: 1, g: 0.5, b: 0 }, antialias: false, shadows: false, helpers: true };
    scene.setRender(settings);
    const text = writeScene(scene);
    expect(text).toContain('<Render Width="640" Height="360" Camera="40" Antialias="0" Shadows="0" Helpers="1"><Background r="1" g="0.5" b="0"/></Render>');
    expect(readScene(text).render).toEqual(settings);
    expect(writeScene(readScene(text))).toBe(text);
  });

  it('a version 3 file, which has none, renders with the defaults through its first camera', () => {
    const old = readFileSync('test/io/fixtures/bouncing-ball.v4.apg.xml', 'utf8').replace('Version="4"', 'Version="3"').replace(RENDER_LINE, '');
    const scene = readScene(old);
    expect(scene.render).toEqual(DEFAULT_RENDER);
    expect(renderCamera(scene)).toBe(40);
  });

  it('absent attributes are the defaults', () => {
    const scene = readScene(BALL.replace(RENDER_LINE, '    <Render Width="320"/>\n'));
    expect(scene.render).toEqual({ ...DEFAULT_RENDER, width: 320 });
  });

  it.each([
    ['Width="8"', /render width must be a whole number of pixels from 16 to 16384, not 8/],
    ['Width="1e3"', /Width="1e3" is not a whole number/],
    ['Height="100000"', /render height must be .* not 100000/],
    ['Camera="2"', /the render camera 2 is not a camera of the scene/],
    ['Camera="999"', /the render camera 999 is not a camera of the scene/],
    ['Shadows="yes"', /Shadows must be 1 or 0, not "yes"/],
  ])('refuses %s, saying what and where', (attribute, message) => {
    const error = readError(BALL.replace(RENDER_LINE, `    <Render ${attribute}/>\n`));
    expect(error.message).toMatch(message);
    expect(error.line).toBe(5);
  });

  it('refuses a background outside 0..1', () => {
    const error = readError(BALL.replace('<Background r="0.16470588235294117"', '<Background r="2"'));
    expect(error.message).toMatch(/colour components lie between 0 and 1, not 2/);
    expect(error.element).toBe('Background');
  });

  it('a deleted render camera is left out of the file, so it reads back (as the first camera), and undo restores it', () => {
    const scene = readScene(BALL);
    const history = new History(scene);
    history.execute(new DeleteObjectsCommand([40]));
    expect(renderCamera(scene)).toBeNull();
    const text = writeScene(scene);
    expect(text).not.toContain('Camera="40"');
    expect(readScene(text).render.camera).toBeNull();
    history.undo();
    expect(renderCamera(scene)).toBe(40);
    expect(writeScene(scene)).toBe(BALL);
  });

  it('SetRenderCommand changes what it names in one undo step, and refuses bad settings without a change', () => {
    const scene = readScene(BALL);
    const history = new History(scene);
    history.execute(new SetRenderCommand({ width: 320, height: 240 }));
    expect(scene.render).toEqual({ ...readScene(BALL).render, width: 320, height: 240 });
    history.undo();
    expect(scene.render).toEqual(readScene(BALL).render);
    expect(() => history.execute(new SetRenderCommand({ width: 320, height: 7 }))).toThrow(/render height/);
    expect(scene.render).toEqual(readScene(BALL).render);
    expect(history.canUndo).toBe(false);
  });
});
