"""Where Blender's glTF importer puts every object of some files at whole frames: each file imported alone into an
empty scene at its frame rate (the file's time t lands on frame t × fps), and each object's world matrix at frames
0 to LAST, in glTF's axes (Blender is Z-up: glTF's (x, y, z) is Blender's (x, -z, y)), 16 numbers column-major.

Run:  blender -b --factory-startup --python scripts/blender-gltf-world.py -- OUT.json FILE.glb:FPS:LAST ...
Writes {"FILE": {"OBJECT": [[16 numbers] per frame]}} with FILE the file's name without its extension.
"""
import json
import os
import sys

import bpy
import numpy
from mathutils import Matrix

# Blender 3.4's glTF importer uses numpy.bool, an alias newer numpy (as Debian's Blender runs with) has dropped.
if not hasattr(numpy, 'bool'):
    numpy.bool = bool

args = sys.argv[sys.argv.index('--') + 1:]
out = args[0]
# glTF's axes in Blender's: the conversion the importer applies to every node, C · M · C⁻¹.
C = Matrix(((1, 0, 0, 0), (0, 0, -1, 0), (0, 1, 0, 0), (0, 0, 0, 1)))
result = {}
for spec in args[1:]:
    path, fps, last = spec.rsplit(':', 2)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = int(fps)
    bpy.ops.import_scene.gltf(filepath=path)
    objects = {obj.name: [] for obj in scene.objects}
    for frame in range(0, int(last) + 1):
        scene.frame_set(frame)
        for obj in scene.objects:
            m = C.inverted() @ obj.matrix_world @ C
            objects[obj.name].append([m[row][col] for col in range(4) for row in range(4)])
    result[os.path.splitext(os.path.basename(path))[0]] = objects
with open(out, 'w', encoding='utf-8') as f:
    json.dump(result, f)
