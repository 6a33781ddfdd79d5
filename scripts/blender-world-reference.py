"""Reference values for the world pose tests, computed by Blender itself.

Generates random objects: every rotation mode (the six Euler orders and QUATERNION), static and animated
location, rotation and scale (Bezier with every handle type, LINEAR, CONSTANT; both extrapolations), and a camera
whose focal length is animated. Records each object's matrix_world and the camera's view angle at whole and half
frames.

Run:  blender -b --factory-startup --python scripts/blender-world-reference.py -- OUT.json [COUNT] [SEED]

Rotation keys are in degrees here, as the editor keeps them, and go to Blender in radians; all inputs are
float32-exact, since Blender stores keys in float32. The test feeds the same inputs to our core.
"""
import json
import math
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_fcurve import column_major, f32, fcurve, random_transform_channels, reference_arguments  # noqa: E402

MODES = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'QUATERNION']
FRAMES = [f / 2 for f in range(-4, 61)]


def main():
    out, count, rng = reference_arguments(24)
    scene = bpy.context.scene

    objects = []
    for n in range(count):
        mode = MODES[n % len(MODES)]
        obj = bpy.data.objects.new('o%d' % n, None)
        scene.collection.objects.link(obj)
        obj.rotation_mode = mode
        static = {
            'location': [f32(rng.uniform(-5, 5)) for _ in range(3)],
            'rotation_euler': [f32(rng.uniform(-180, 180)) for _ in range(3)],
            'rotation_quaternion': [f32(rng.uniform(-1, 1)) for _ in range(4)],
            'scale': [f32(rng.uniform(0.2, 3)) * rng.choice([1, 1, 1, -1]) for _ in range(3)],
        }
        obj.location = static['location']
        obj.rotation_euler = [math.radians(a) for a in static['rotation_euler']]
        obj.rotation_quaternion = static['rotation_quaternion']
        obj.scale = static['scale']
        action = bpy.data.actions.new('a%d' % n)
        obj.animation_data_create().action = action
        used = ['location', 'scale', 'rotation_quaternion' if mode == 'QUATERNION' else 'rotation_euler']
        sizes = {'location': (6, 0), 'rotation_euler': (200, 0), 'rotation_quaternion': (1, 0), 'scale': (1.5, 1)}
        channels = random_transform_channels(rng, action, used, 0.4, sizes)
        objects.append({'obj': obj, 'record': {'mode': mode, 'static': static, 'channels': channels, 'matrices': []}})

    data = bpy.data.cameras.new('lens')
    data.sensor_width = 36
    data.sensor_fit = 'AUTO'
    camera = bpy.data.objects.new('camera', data)
    scene.collection.objects.link(camera)
    lens_keys = [
        {'frame': 0.0, 'value': 18.0, 'handle': 'AUTO_CLAMPED', 'interpolation': 'BEZIER', 'easing': 'AUTO', 'back': 1.70158,
         'amplitude': 0.8, 'period': 4.1, 'inTangent': [-1.0, 0.0], 'outTangent': [1.0, 0.0]},
        {'frame': 24.0, 'value': 85.0, 'handle': 'AUTO_CLAMPED', 'interpolation': 'BEZIER', 'easing': 'AUTO', 'back': 1.70158,
         'amplitude': 0.8, 'period': 4.1, 'inTangent': [-1.0, 0.0], 'outTangent': [1.0, 0.0]},
        {'frame': 40.0, 'value': 35.0, 'handle': 'AUTO', 'interpolation': 'LINEAR', 'easing': 'AUTO', 'back': 1.70158,
         'amplitude': 0.8, 'period': 4.1, 'inTangent': [-1.0, 0.0], 'outTangent': [1.0, 0.0]},
    ]
    lens_action = bpy.data.actions.new('lens')
    data.animation_data_create().action = lens_action
    fcurve(lens_action, 'lens', 0, lens_keys, 'CONSTANT', 1)
    angles = []

    for frame in FRAMES:
        whole = math.floor(frame)
        scene.frame_set(whole, subframe=frame - whole)
        for o in objects:
            o['record']['matrices'].append(column_major(o['obj'].matrix_world))
        angles.append([data.lens, data.angle])

    with open(out, 'w') as f:
        json.dump({'frames': FRAMES, 'objects': [o['record'] for o in objects], 'lens': {'keys': lens_keys, 'values': angles}}, f)


main()
