"""Reference values for the easing and cycles tests, computed by Blender itself.

Generates random channels mixing every easing interpolation and mode (with random BACK, ELASTIC amplitude and
period, the edge cases 0 and below 1 included) with Bezier, linear and constant segments and every handle type,
and gives most of them a CYCLES modifier with random before and after modes and counts 0 to 3. Records Blender's
recomputed handles (cycle-aware where the curve is cyclic) and fcurve.evaluate() on a quarter-frame grid that
reaches three cycles beyond both ends.

Run:  blender -b --factory-startup --python scripts/blender-easing-reference.py -- OUT.json [COUNT] [SEED]

Inputs are float32-exact, and key frames are whole or half frames, so that cycle boundaries fall on the same
frames in Blender's float32 and in our double arithmetic.
"""
import json
import os
import random
import struct
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_fcurve import blender_channel, blender_handles  # noqa: E402

HANDLES = ['FREE', 'ALIGNED', 'VECTOR', 'AUTO', 'AUTO_CLAMPED']
EASED = ['SINE', 'QUAD', 'CUBIC', 'QUART', 'QUINT', 'EXPO', 'CIRC', 'BACK', 'BOUNCE', 'ELASTIC']
INTERPOLATIONS = EASED * 2 + ['BEZIER', 'BEZIER', 'LINEAR', 'CONSTANT']
EASINGS = ['AUTO', 'EASE_IN', 'EASE_OUT', 'EASE_IN_OUT']
CYCLE_MODES = ['NONE', 'REPEAT', 'REPEAT_OFFSET', 'MIRROR']


def f32(x):
    return struct.unpack('f', struct.pack('f', x))[0]


def random_channel(rng):
    count = rng.choice([2, 2, 3, 3, 4, 5])
    frame = float(rng.randint(-20, 20))
    scale = rng.choice([1, 10, 100])
    keys = []
    for i in range(count):
        if i > 0:
            frame += rng.choice([1, 1.5, 2, 3, 4, 5.5, 6])
        handle = rng.choice(HANDLES)
        if rng.random() < 0.3:
            handle = rng.choice(['AUTO', 'AUTO_CLAMPED'])
        keys.append({
            'frame': frame,
            'value': f32(rng.uniform(-1, 1) * scale),
            'handle': handle,
            'interpolation': rng.choice(INTERPOLATIONS),
            'easing': rng.choice(EASINGS),
            'back': f32(rng.choice([1.70158, 0.0, rng.uniform(0, 4)])),
            'amplitude': f32(rng.choice([0.8, 0.0, rng.uniform(0, 1), rng.uniform(1, 3) * scale])),
            'period': f32(rng.choice([4.1, 0.0, rng.uniform(0.5, 10)])),
        })
    for i, key in enumerate(keys):
        before = keys[i]['frame'] - keys[i - 1]['frame'] if i > 0 else 3.0
        after = keys[i + 1]['frame'] - keys[i]['frame'] if i + 1 < count else 3.0
        key['inTangent'] = [f32(-rng.uniform(0, 1.5 * before)), f32(rng.uniform(-1, 1) * scale)]
        key['outTangent'] = [f32(rng.uniform(0, 1.5 * after)), f32(rng.uniform(-1, 1) * scale)]
    cycles = None
    if rng.random() < 0.85:
        cycles = {
            'before': rng.choice(CYCLE_MODES),
            'after': rng.choice(CYCLE_MODES),
            'beforeCount': rng.choice([0, 0, 1, 2, 3]),
            'afterCount': rng.choice([0, 0, 1, 2, 3]),
        }
        if rng.random() < 0.25:
            # Cyclic without end on both sides: the case with cycle-aware auto handles.
            cycles.update(before=rng.choice(['REPEAT', 'REPEAT_OFFSET']), after=rng.choice(['REPEAT', 'REPEAT_OFFSET']), beforeCount=0, afterCount=0)
            keys[0]['handle'] = rng.choice(['AUTO', 'AUTO_CLAMPED'])
            keys[-1]['handle'] = rng.choice(['AUTO', 'AUTO_CLAMPED'])
    return {'extrapolation': rng.choice(['CONSTANT', 'LINEAR']), 'keys': keys, 'cycles': cycles}


def sample_frames(keys):
    first, last = keys[0]['frame'], keys[-1]['frame']
    span = last - first
    start = first - 3 * span - 1
    steps = int(round((7 * span + 2) * 4))
    return [start + i * 0.25 for i in range(steps + 1)]



def main():
    argv = sys.argv[sys.argv.index('--') + 1:]
    out = argv[0]
    count = int(argv[1]) if len(argv) > 1 else 640
    seed = int(argv[2]) if len(argv) > 2 else 1213
    rng = random.Random(seed)
    action = bpy.data.actions.new('Reference')
    channels = []
    for index in range(count):
        channel = random_channel(rng)
        fc = blender_channel(action, index, channel)
        channel['blenderHandles'] = blender_handles(fc)
        channel['frames'] = sample_frames(channel['keys'])
        channel['values'] = [float('%.9g' % fc.evaluate(f)) for f in channel['frames']]
        channels.append(channel)
    with open(out, 'w') as f:
        json.dump({'blender': bpy.app.version_string, 'seed': seed, 'channels': channels}, f, separators=(',', ':'))
    print('wrote %d channels to %s' % (count, out))


main()
