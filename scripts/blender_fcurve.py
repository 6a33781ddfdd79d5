"""Building a Blender F-curve from the keys of a reference channel, and random keys: shared by the reference scripts."""
import struct

HANDLES = ['FREE', 'ALIGNED', 'VECTOR', 'AUTO', 'AUTO_CLAMPED']
INTERPOLATIONS = ['BEZIER', 'BEZIER', 'BEZIER', 'LINEAR', 'CONSTANT']


def blender_fcurve(action, index, keys, extrapolation, configure_key=None, configure_curve=None, data_path=None):
    """An F-curve with auto-handle smoothing "None" and the given keys, updated (handles recomputed) at the end.

    configure_key(kp, key) and configure_curve(fc) set what a script adds (easing, modifiers) before the update.
    The curve drives a custom property of its own, or with data_path the component `index` of that property.
    """
    fc = action.fcurves.new('["channel%d"]' % index, index=0) if data_path is None else action.fcurves.new(data_path, index=index)
    fc.auto_smoothing = 'NONE'
    fc.extrapolation = extrapolation
    fc.keyframe_points.add(len(keys))
    for kp, key in zip(fc.keyframe_points, keys):
        kp.handle_left_type = key['handle']
        kp.handle_right_type = key['handle']
        kp.co = (key['frame'], key['value'])
        kp.handle_left = (key['frame'] + key['inTangent'][0], key['value'] + key['inTangent'][1])
        kp.handle_right = (key['frame'] + key['outTangent'][0], key['value'] + key['outTangent'][1])
        kp.interpolation = key['interpolation']
        if configure_key:
            configure_key(kp, key)
        # Unselected handles: an ALIGNED key then turns its left handle to its right one.
        kp.select_control_point = False
        kp.select_left_handle = False
        kp.select_right_handle = False
    if configure_curve:
        configure_curve(fc)
    fc.update()
    return fc


def blender_channel(action, index, channel):
    """The F-curve of a reference channel with its easings and its cycles (a CYCLES modifier), as Blender has them."""
    def easing(kp, key):
        kp.easing = key['easing']
        kp.back = key['back']
        kp.amplitude = key['amplitude']
        kp.period = key['period']

    def cycles(fc):
        if channel['cycles'] is None:
            return
        modifier = fc.modifiers.new('CYCLES')
        modifier.mode_before = channel['cycles']['before']
        modifier.mode_after = channel['cycles']['after']
        modifier.cycles_before = channel['cycles']['beforeCount']
        modifier.cycles_after = channel['cycles']['afterCount']

    return blender_fcurve(action, index, channel['keys'], channel['extrapolation'], easing, cycles)


def blender_handles(fc):
    """Each key's handles as Blender computed them: [left x, left y, right x, right y]."""
    return [[kp.handle_left[0], kp.handle_left[1], kp.handle_right[0], kp.handle_right[1]] for kp in fc.keyframe_points]


def f32(x):
    return struct.unpack('f', struct.pack('f', x))[0]


def random_keys(rng, size, base, handles=HANDLES):
    keys = []
    frame = float(rng.randint(-5, 10))
    # Two keys at least: Blender keeps a lone key's stored handles (it recomputes handles from two keys on).
    for _ in range(rng.choice([2, 2, 3, 4, 5])):
        value = f32(base + rng.uniform(-size, size))
        handle = rng.choice(handles)
        keys.append({
            'frame': frame,
            'value': value,
            'handle': handle,
            'interpolation': rng.choice(INTERPOLATIONS),
            'easing': 'AUTO', 'back': 1.70158, 'amplitude': 0.8, 'period': 4.1,
            'inTangent': [f32(-rng.uniform(0.5, 8)), f32(rng.uniform(-size, size) / 4)],
            'outTangent': [f32(rng.uniform(0.5, 8)), f32(rng.uniform(-size, size) / 4)],
        })
        frame += float(rng.randint(3, 20))
    return keys


def fcurve(action, path, index, keys, extrapolation, factor):
    """The F-curve of a channel, its values (and its tangents' y) times `factor` (degrees to radians)."""
    scaled = [dict(k, value=k['value'] * factor, inTangent=[k['inTangent'][0], k['inTangent'][1] * factor],
                   outTangent=[k['outTangent'][0], k['outTangent'][1] * factor]) for k in keys]
    blender_fcurve(action, index, scaled, extrapolation, data_path=path)


def column_major(m):
    return [m[r][c] for c in range(4) for r in range(4)]


def reference_arguments(default_count):
    """The script's arguments after `--`: the output path, how many objects (default_count), the random seed (2006);
    the factory scene emptied of its objects."""
    import random
    import sys

    import bpy
    argv = sys.argv[sys.argv.index('--') + 1:] if '--' in sys.argv else []
    count = int(argv[1]) if len(argv) > 1 else default_count
    rng = random.Random(int(argv[2]) if len(argv) > 2 else 2006)
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)
    return argv[0], count, rng


# Our channel names by Blender data path and index.
TRANSFORM_CHANNELS = {
    'location': ['TRANSLATE_X', 'TRANSLATE_Y', 'TRANSLATE_Z'],
    'rotation_euler': ['ROTATE_X', 'ROTATE_Y', 'ROTATE_Z'],
    'rotation_quaternion': ['QUATERNION_W', 'QUATERNION_X', 'QUATERNION_Y', 'QUATERNION_Z'],
    'scale': ['SCALE_X', 'SCALE_Y', 'SCALE_Z'],
}


def random_transform_channels(rng, action, paths, skip, sizes):
    """Random F-curves of an object's transform: of each channel of `paths` (skipped with probability `skip`), keys
    of the size and base `sizes` gives its path. Blender aligns an ALIGNED handle by lengths in radians, the editor in
    degrees, as its curves are: the two differ there by design, so Euler curves have the other handle types."""
    import math
    channels = []
    for path in paths:
        for index, name in enumerate(TRANSFORM_CHANNELS[path]):
            if rng.random() < skip:
                continue
            size, base = sizes[path]
            keys = random_keys(rng, size, base, [h for h in HANDLES if h != 'ALIGNED'] if path == 'rotation_euler' else HANDLES)
            extrapolation = rng.choice(['CONSTANT', 'CONSTANT', 'LINEAR'])
            fcurve(action, path, index, keys, extrapolation, math.pi / 180 if path == 'rotation_euler' else 1)
            channels.append({'channel': name, 'keys': keys, 'extrapolation': extrapolation})
    return channels
