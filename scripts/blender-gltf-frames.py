"""Where Blender's glTF importer puts an object of a file at whole frames: what an animator sees after importing an
export. The file's time t lands on frame t × fps (the scene's frame rate set to the file's).

Run:  blender -b --factory-startup --python scripts/blender-gltf-frames.py -- OUT.json FILE.glb OBJECT FPS FIRST LAST
"""
import json
import sys

import bpy
import numpy

# Blender 3.4's glTF importer uses numpy.bool, an alias newer numpy (as Debian's Blender runs with) has dropped.
if not hasattr(numpy, 'bool'):
    numpy.bool = bool

out, path, name, fps, first, last = sys.argv[sys.argv.index('--') + 1:][:6]
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = int(fps)
bpy.ops.import_scene.gltf(filepath=path)
obj = bpy.data.objects[name]
frames = []
for frame in range(int(first), int(last) + 1):
    scene.frame_set(frame)
    # Blender is Z-up: glTF's (x, y, z) is Blender's (x, -z, y).
    x, y, z = obj.matrix_world.translation
    frames.append([x, z, -y])
with open(out, 'w', encoding='utf-8') as f:
    json.dump(frames, f)
