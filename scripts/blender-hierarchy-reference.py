"""Reference values for the hierarchy tests, computed by Blender itself.

Generates random hierarchies up to 6 deep: cubes (with pivots) and locators, every rotation mode, non-uniform and
mirrored scales on rotated parents, static and animated location, rotation and scale, and parent inverses that are
the identity, the inverse of a parent's world (what Ctrl+P sets), or any affine matrix (with shear). Records each
object's matrix_world at whole and half frames.

An object with pivot p is, in Blender, an empty with delta_location p (so its basis is T(t + p)·R·S) and a child
at -p (its matrix_world is the object's: T(t)·T(p)·R·S·T(-p)); the object's children are that child's.

Run:  blender -b --factory-startup --python scripts/blender-hierarchy-reference.py -- OUT.json [COUNT] [SEED]
"""
import json
import math
import os
import sys

import bpy
from mathutils import Matrix

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_fcurve import column_major, f32, random_transform_channels, reference_arguments  # noqa: E402

MODES = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'QUATERNION']
FRAMES = [f / 2 for f in range(-2, 81)]
MAX_DEPTH = 6


def random_affine(rng):
    """Any invertible affine matrix: a random linear part near a rotation and scale, with shear, and a translation."""
    while True:
        m = Matrix([[f32(rng.uniform(-1.5, 1.5)) for _ in range(4)] for _ in range(3)] + [[0, 0, 0, 1]])
        if abs(m.to_3x3().determinant()) > 0.2:
            return m


def main():
    out, count, rng = reference_arguments(40)
    scene = bpy.context.scene

    objects = []
    for n in range(count):
        kind = 'Locator' if rng.random() < 0.2 else 'Cube'
        mode = MODES[n % len(MODES)]
        obj = bpy.data.objects.new('o%d' % n, None)
        scene.collection.objects.link(obj)
        obj.rotation_mode = mode
        pivot = [0.0, 0.0, 0.0] if kind == 'Locator' or rng.random() < 0.3 else [f32(rng.uniform(-2, 2)) for _ in range(3)]
        static = {
            'location': [f32(rng.uniform(-4, 4)) for _ in range(3)],
            'rotation_euler': [f32(rng.uniform(-180, 180)) if kind == 'Cube' else 0.0 for _ in range(3)],
            'rotation_quaternion': [f32(rng.uniform(-1, 1)) for _ in range(4)] if kind == 'Cube' else [1.0, 0.0, 0.0, 0.0],
            # Non-uniform, sometimes mirrored: a rotated child of such a parent shears.
            'scale': [f32(rng.uniform(0.3, 2.5)) * rng.choice([1, 1, 1, -1]) if kind == 'Cube' else 1.0 for _ in range(3)],
        }
        obj.location = static['location']
        obj.delta_location = pivot
        obj.rotation_euler = [math.radians(a) for a in static['rotation_euler']]
        obj.rotation_quaternion = static['rotation_quaternion']
        obj.scale = static['scale']
        action = bpy.data.actions.new('a%d' % n)
        obj.animation_data_create().action = action
        used = ['location'] + (['scale', 'rotation_quaternion' if mode == 'QUATERNION' else 'rotation_euler'] if kind == 'Cube' else [])
        sizes = {'location': (4, 0), 'rotation_euler': (200, 0), 'rotation_quaternion': (1, 0), 'scale': (1, 1)}
        channels = random_transform_channels(rng, action, used, 0.6, sizes)
        # What its children hang from: the object's own matrix, pivot included.
        frame_of = obj
        if any(pivot):
            frame_of = bpy.data.objects.new('o%d.pivot' % n, None)
            scene.collection.objects.link(frame_of)
            frame_of.parent = obj
            frame_of.location = [-c for c in pivot]
        objects.append({'obj': obj, 'frame': frame_of, 'depth': 0, 'record': {
            'type': kind, 'mode': mode, 'static': static, 'pivot': pivot, 'channels': channels,
            'parent': None, 'parentInverse': None, 'matrices': []}})

    bpy.context.view_layer.update()
    for n, o in enumerate(objects):
        candidates = [i for i in range(n) if objects[i]['depth'] < MAX_DEPTH - 1]
        if not candidates or rng.random() < 0.15:
            continue
        # Mostly one of the last few, so that chains grow deep.
        p = rng.choice(candidates[-4:] if rng.random() < 0.7 else candidates)
        parent = objects[p]
        o['obj'].parent = parent['frame']
        o['depth'] = parent['depth'] + 1
        choice = rng.random()
        if choice < 0.3:
            inverse = Matrix.Identity(4)
        elif choice < 0.65:
            # What Ctrl+P sets: the parent's world at the frame of parenting, inverted.
            inverse = parent['frame'].matrix_world.inverted()
        else:
            inverse = random_affine(rng)
        o['obj'].matrix_parent_inverse = inverse
        o['record']['parent'] = p
        # As Blender holds it: float32.
        o['record']['parentInverse'] = column_major(o['obj'].matrix_parent_inverse)
        bpy.context.view_layer.update()

    for frame in FRAMES:
        whole = math.floor(frame)
        scene.frame_set(whole, subframe=frame - whole)
        for o in objects:
            o['record']['matrices'].append(column_major(o['frame'].matrix_world))

    depth = max(o['depth'] for o in objects) + 1
    with open(out, 'w') as f:
        json.dump({'frames': FRAMES, 'depth': depth, 'objects': [o['record'] for o in objects]}, f)


main()
