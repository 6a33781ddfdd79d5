"""Reference values for the time-scale tests, computed by Blender itself.

Generates random channels (every handle type, interpolation and easing mode, random BACK, ELASTIC amplitude and
period, tangents that reach past their segment, some channels with CYCLES), builds each as a Blender F-curve, then
scales it in time as the dope sheet's S does: every key's frame and both handles' x about a pivot frame, in place,
and fcurve.update() to recompute the derived handles. ELASTIC's period is scaled too. Records Blender's handles
after the update and fcurve.evaluate() on a grid beyond both ends of the scaled keys.

It also measures, in Blender alone, whether the scaled curve keeps its shape (value after at f equals value before
at pivot + (f - pivot) / factor), and how far an ELASTIC segment departs from it when its period is left unscaled.

Run:  blender -b --factory-startup --python scripts/blender-retime-reference.py -- OUT.json [COUNT] [SEED]

Key frames are whole or half frames and the factors multiples of 1/4, so that the scaled key frames and cycle
boundaries are multiples of 1/8, exact in Blender's float32 and in our double; the grid's step is a multiple of
1/8 too, so that no sample lies a rounding error away from a key where the curve may jump.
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
INTERPOLATIONS = EASED + ['ELASTIC', 'ELASTIC', 'BACK'] + ['BEZIER'] * 6 + ['LINEAR', 'CONSTANT']
EASINGS = ['AUTO', 'EASE_IN', 'EASE_OUT', 'EASE_IN_OUT']
CYCLE_MODES = ['NONE', 'REPEAT', 'REPEAT_OFFSET', 'MIRROR']
FACTORS = [0.25, 0.5, 0.75, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0]
SAMPLES = 120


def f32(x):
    return struct.unpack('f', struct.pack('f', x))[0]


def random_channel(rng):
    count = rng.choice([2, 3, 3, 4, 5])
    frame = float(rng.randint(-20, 20))
    scale = rng.choice([1, 10, 100])
    keys = []
    for i in range(count):
        if i > 0:
            frame += rng.choice([1, 1.5, 2, 3, 4, 5.5, 8, 12])
        keys.append({
            'frame': frame,
            'value': f32(rng.uniform(-1, 1) * scale),
            'handle': rng.choice(HANDLES),
            'interpolation': rng.choice(INTERPOLATIONS),
            'easing': rng.choice(EASINGS),
            'back': f32(rng.choice([1.70158, 0.0, rng.uniform(0, 4)])),
            'amplitude': f32(rng.choice([0.8, 0.0, rng.uniform(0, 1), rng.uniform(1, 3) * scale])),
            'period': f32(rng.choice([4.1, 0.0, rng.uniform(0.5, 10)])),
        })
    for i, key in enumerate(keys):
        before = keys[i]['frame'] - keys[i - 1]['frame'] if i > 0 else 3.0
        after = keys[i + 1]['frame'] - keys[i]['frame'] if i + 1 < count else 3.0
        key['inTangent'] = [f32(-rng.uniform(0.05, 1.5) * before), f32(rng.uniform(-1, 1) * scale)]
        key['outTangent'] = [f32(rng.uniform(0.05, 1.5) * after), f32(rng.uniform(-1, 1) * scale)]
    cycles = None
    if rng.random() < 0.4:
        cycles = {
            'before': rng.choice(CYCLE_MODES),
            'after': rng.choice(CYCLE_MODES),
            'beforeCount': rng.choice([0, 0, 1, 2]),
            'afterCount': rng.choice([0, 0, 1, 2]),
        }
        if rng.random() < 0.4:
            # Cyclic without end on both sides, with auto ends: the cycle-aware auto handles.
            cycles.update(before='REPEAT', after=rng.choice(['REPEAT', 'REPEAT_OFFSET']), beforeCount=0, afterCount=0)
            keys[0]['handle'] = rng.choice(['AUTO', 'AUTO_CLAMPED'])
            keys[-1]['handle'] = rng.choice(['AUTO', 'AUTO_CLAMPED'])
    return {
        'extrapolation': rng.choice(['CONSTANT', 'LINEAR']),
        'keys': keys,
        'cycles': cycles,
        'factor': rng.choice(FACTORS),
        'about': float(rng.randint(-30, 30)),
    }



def scale_in_time(fc, factor, about, scale_period):
    """Scales keys and handles in time about `about` as the dope sheet's S does, then updates the curve."""
    at = lambda x: about + (x - about) * factor  # noqa: E731
    for kp in fc.keyframe_points:
        left, key, right = kp.handle_left[0], kp.co[0], kp.handle_right[0]
        kp.co = (at(key), kp.co[1])
        kp.handle_left = (at(left), kp.handle_left[1])
        kp.handle_right = (at(right), kp.handle_right[1])
        if scale_period:
            kp.period = kp.period * factor
    fc.update()


def sample_grid(channel):
    """Start and step of a grid from three spans before the scaled keys to three spans after, step a multiple of 1/8."""
    factor, about = channel['factor'], channel['about']
    first = about + (channel['keys'][0]['frame'] - about) * factor
    last = about + (channel['keys'][-1]['frame'] - about) * factor
    span = last - first
    start = first - 3 * span - 1
    step = max(1, int((7 * span + 2) * 8 / SAMPLES) + 1) / 8
    return start, step


def magnitude(keys):
    return max([1.0] + [abs(k['value']) for k in keys] + [abs(k['frame']) for k in keys])


def shape_error(before, after, channel, frames):
    """The largest |after(f) - before(about + (f - about) / factor)| relative to the curve's magnitude."""
    factor, about = channel['factor'], channel['about']
    worst = 0.0
    for f in frames:
        worst = max(worst, abs(after.evaluate(f) - before.evaluate(about + (f - about) / factor)))
    return worst / magnitude(channel['keys'])


def main():
    argv = sys.argv[sys.argv.index('--') + 1:]
    out = argv[0]
    count = int(argv[1]) if len(argv) > 1 else 150
    seed = int(argv[2]) if len(argv) > 2 else 20061214
    rng = random.Random(seed)
    action = bpy.data.actions.new('Reference')
    channels = []
    elastic_unscaled = []
    for index in range(count):
        channel = random_channel(rng)
        before = blender_channel(action, 3 * index, channel)
        scaled = blender_channel(action, 3 * index + 1, channel)
        scale_in_time(scaled, channel['factor'], channel['about'], True)
        start, step = sample_grid(channel)
        frames = [start + i * step for i in range(SAMPLES)]
        channel['blenderHandles'] = [[float('%.9g' % x) for x in h] for h in blender_handles(scaled)]
        channel['sampleStart'] = start
        channel['sampleStep'] = step
        channel['values'] = [float('%.9g' % scaled.evaluate(f)) for f in frames]
        # Within the keys, where no extrapolated float32 handle error grows with the distance.
        inside = [f for f in frames if scaled.keyframe_points[0].co[0] <= f <= scaled.keyframe_points[-1].co[0]]
        channel['blenderShapeError'] = float('%.3g' % shape_error(before, scaled, channel, inside))
        if any(k['interpolation'] == 'ELASTIC' and k['period'] != 0 for k in channel['keys'][:-1]):
            unscaled = blender_channel(action, 3 * index + 2, channel)
            scale_in_time(unscaled, channel['factor'], channel['about'], False)
            elastic_unscaled.append(float('%.3g' % shape_error(before, unscaled, channel, inside)))
        channels.append(channel)
    with open(out, 'w') as f:
        json.dump({
            'blender': bpy.app.version_string,
            'seed': seed,
            'elasticUnscaledPeriodShapeErrors': elastic_unscaled,
            'channels': channels,
        }, f, separators=(',', ':'))
    print('wrote %d channels to %s' % (count, out))


main()
