import { describe, expect, it } from 'vitest';
import { CompositeCommand } from '../../src/core/commands/Command.js';
import { CreateObjectCommand, DeleteObjectsCommand, DuplicateObjectsCommand } from '../../src/core/commands/ObjectCommands.js';
import { History } from '../../src/core/History.js';
import { Scene } from '../../src/core/Scene.js';
import type { ObjectType } from '../../src/core/types.js';

describe('names of new objects', () => {
  it('are Blender’s: the type, then the type with the lowest free number', () => {
    const scene = new Scene();
    const history = new History(scene);
    const create = (type: ObjectType) => {
      const command = new CreateObjectCommand(scene, type);
      history.execute(command);
      return command.objectId;
    };
    const names = () => scene.objects.map((o) => o.name);
    const cube = create('Cube');
    create('Cube');
    create('Cube');
    const locator = new CreateObjectCommand(scene, 'Locator');
    const camera = new CreateObjectCommand(scene, 'Camera', { target: locator.objectId });
    history.execute(new CompositeCommand('Create camera', [locator, camera]));
    expect(names()).toEqual(['Cube', 'Cube.001', 'Cube.002', 'Locator', 'Camera']);
    // A name given is kept; a freed number is taken again.
    history.execute(new CreateObjectCommand(scene, 'Sphere', { name: 'Ball' }));
    history.execute(new DeleteObjectsCommand([scene.objects[1]!.id]));
    create('Cube');
    expect(names()).toEqual(['Cube', 'Cube.002', 'Locator', 'Camera', 'Ball', 'Cube.001']);
    history.execute(new DuplicateObjectsCommand(scene, [cube]));
    expect(names()).toEqual(['Cube', 'Cube.003', 'Cube.002', 'Locator', 'Camera', 'Ball', 'Cube.001']);
  });
});
