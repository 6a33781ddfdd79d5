"""The names Blender's glTF importer gives the nodes of a file: what an animator sees after importing an export.

Run:  blender -b --factory-startup --python scripts/blender-gltf-names.py -- OUT.json FILE.glb
"""
import json
import sys

import bpy
import numpy

# Blender 3.4's glTF importer uses numpy.bool, an alias newer numpy (as Debian's Blender runs with) has dropped.
if not hasattr(numpy, 'bool'):
    numpy.bool = bool

out, path = sys.argv[sys.argv.index('--') + 1:][:2]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
with open(out, 'w', encoding='utf-8') as f:
    json.dump(sorted(o.name for o in bpy.data.objects), f, ensure_ascii=False)
