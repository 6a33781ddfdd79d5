import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { EditorSession } from '../../src/editor/EditorSession.js';
import { readScene } from '../../src/io/readScene.js';
import { FileService } from '../../src/ui/FileService.js';

describe('a recent file', () => {
  it('deleted on disk since is said, with its name and why, and the open scene stays', async () => {
    const session = new EditorSession(readScene(readFileSync('examples/bouncing-ball.apg.xml', 'utf8')), 'bouncing-ball.apg.xml');
    const files = new FileService(session);
    const gone = { kind: 'file', name: 'shot.apg.xml', getFile: () => Promise.reject(new DOMException('A requested file or directory could not be found.', 'NotFoundError')) };
    const scene = session.scene;
    await files.openRecent({ name: 'shot.apg.xml', handle: gone as unknown as FileSystemFileHandle, time: 0 });
    expect(session.notices.all.map((n) => [n.kind, n.title, n.message])).toEqual([
      ['error', 'shot.apg.xml could not be opened', 'NotFoundError: A requested file or directory could not be found.'],
    ]);
    expect(session.scene).toBe(scene);
  });
});
