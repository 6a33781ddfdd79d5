"""Reference values for the F-curve evaluation tests, computed by Blender itself.

Generates random curves (key frames and values, every handle type and interpolation, tangents that overshoot
their segment or point backwards in time, both extrapolations), builds each as a Blender F-curve with auto-handle
smoothing "None", and records Blender's recomputed handles and fcurve.evaluate() at many frames.

Run:  blender -b --factory-startup --python scripts/blender-fcurve-reference.py -- OUT.json [COUNT] [SEED]

All inputs are float32-exact, since Blender stores keys in float32; the test feeds the same inputs to our core.
"""
import json
import os
import random
import struct
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_fcurve import blender_fcurve, blender_handles  # noqa: E402

HANDLES = ['FREE', 'ALIGNED', 'VECTOR', 'AUTO', 'AUTO_CLAMPED']
INTERPOLATIONS = ['BEZIER', 'BEZIER', 'BEZIER', 'LINEAR', 'CONSTANT']


def f32(x):
    return struct.unpack('f', struct.pack('f', x))[0]


def random_curve(rng):
    count = rng.choice([1, 2, 2, 3, 3, 4, 5, 6, 8])
    integer_frames = rng.random() < 0.4
    frame = f32(rng.uniform(-60, 60))
    if integer_frames:
        frame = float(round(frame))
    scale = rng.choice([1, 10, 100, 0.01])
    flat = rng.random() < 0.1
    keys = []
    for i in range(count):
        if i > 0:
            gap = rng.uniform(0.25, 25)
            frame = float(round(frame + max(1, gap))) if integer_frames else f32(frame + gap)
        value = 3.0 * scale if flat and rng.random() < 0.8 else f32(rng.uniform(-1, 1) * scale)
        keys.append({
            'frame': frame,
            'value': value,
            'handle': rng.choice(HANDLES),
            'interpolation': rng.choice(INTERPOLATIONS),
        })
    for i, key in enumerate(keys):
        before = keys[i]['frame'] - keys[i - 1]['frame'] if i > 0 else 10.0
        after = keys[i + 1]['frame'] - keys[i]['frame'] if i + 1 < count else 10.0
        # Up to twice the neighbour distance, so that the evaluation-time handle correction is exercised,
        # and now and then backwards in time, which Blender clamps.
        in_x = -rng.uniform(0, 2 * before)
        out_x = rng.uniform(0, 2 * after)
        if rng.random() < 0.05:
            in_x = rng.uniform(0, 3)
        if rng.random() < 0.05:
            out_x = -rng.uniform(0, 3)
        key['inTangent'] = [f32(in_x), f32(rng.uniform(-1, 1) * scale)]
        key['outTangent'] = [f32(out_x), f32(rng.uniform(-1, 1) * scale)]
    # Blender keeps a lone key's handles as given, while we derive them: with linear extrapolation they would differ
    # by design, so a lone key is tested with constant extrapolation only.
    extrapolation = 'CONSTANT' if count == 1 else rng.choice(['CONSTANT', 'LINEAR'])
    return {'extrapolation': extrapolation, 'keys': keys}


def sample_frames(rng, keys):
    first, last = keys[0]['frame'], keys[-1]['frame']
    span = max(last - first, 1.0)
    frames = [f32(first - 0.3 * span + i * 1.6 * span / 99) for i in range(100)]
    frames += [k['frame'] for k in keys]
    frames += [f32(rng.uniform(first - 5, last + 5)) for _ in range(20)]
    return frames


def main():
    argv = sys.argv[sys.argv.index('--') + 1:]
    out = argv[0]
    count = int(argv[1]) if len(argv) > 1 else 520
    seed = int(argv[2]) if len(argv) > 2 else 2006
    rng = random.Random(seed)
    action = bpy.data.actions.new('Reference')
    curves = []
    for index in range(count):
        curve = random_curve(rng)
        fc = blender_fcurve(action, index, curve['keys'], curve['extrapolation'])
        curve['blenderHandles'] = blender_handles(fc)
        curve['frames'] = sample_frames(rng, curve['keys'])
        curve['values'] = [fc.evaluate(f) for f in curve['frames']]
        curves.append(curve)
    with open(out, 'w') as f:
        json.dump({
            'blender': bpy.app.version_string,
            'seed': seed,
            'curves': curves,
        }, f, separators=(',', ':'))
    print('wrote %d curves to %s' % (count, out))


main()
