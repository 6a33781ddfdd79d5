import type { Keyframe } from './Keyframe.js';
import type { Easing, EasingInterpolation } from './types.js';

/**
 * Blender's easing equations (blenlib easing.cc, after Robert Penner), evaluated in double: the value at `time`
 * frames into a segment of `duration` frames that starts at `begin` and rises by `change`. `back` is BACK's
 * overshoot; `amplitude` and `period` shape ELASTIC (a period of 0 is Blender's default from the duration, an
 * amplitude below the change is the change, blended).
 */

/** Blender's defaults for new keys (DNA defaults of BezTriple). */
export const DEFAULT_BACK = 1.70158;
export const DEFAULT_AMPLITUDE = 0.8;
export const DEFAULT_PERIOD = 4.1;

/** The easing mode AUTO stands for: ease out for the dynamic effects, ease in for the others (Blender's rule). */
function resolvedEasing(interpolation: EasingInterpolation, easing: Easing): Exclude<Easing, 'AUTO'> {
  if (easing !== 'AUTO') return easing;
  return interpolation === 'BACK' || interpolation === 'BOUNCE' || interpolation === 'ELASTIC' ? 'EASE_OUT' : 'EASE_IN';
}

export type Ease = (time: number, begin: number, change: number, duration: number, back: number, amplitude: number, period: number) => number;

const HALF_PI = Math.PI / 2;
const TWO_PI = 2 * Math.PI;
/** EXPO is rescaled so that it starts at 0 and ends at 1 exactly: 2^-10 is where Penner's curve starts. */
const POW_MIN = 0.0009765625;
const POW_SCALE = 1 / (1 - POW_MIN);

function bounceOut(time: number, begin: number, change: number, duration: number): number {
  let t = time / duration;
  if (t < 1 / 2.75) return change * (7.5625 * t * t) + begin;
  if (t < 2 / 2.75) {
    t -= 1.5 / 2.75;
    return change * (7.5625 * t * t + 0.75) + begin;
  }
  if (t < 2.5 / 2.75) {
    t -= 2.25 / 2.75;
    return change * (7.5625 * t * t + 0.9375) + begin;
  }
  t -= 2.625 / 2.75;
  return change * (7.5625 * t * t + 0.984375) + begin;
}

const bounceIn = (time: number, begin: number, change: number, duration: number) =>
  change - bounceOut(duration - time, 0, change, duration) + begin;

function expoIn(time: number, begin: number, change: number, duration: number): number {
  if (time === 0) return begin;
  return change * (Math.pow(2, 10 * (time / duration - 1)) - POW_MIN) * POW_SCALE + begin;
}

function expoOut(time: number, begin: number, change: number, duration: number): number {
  if (time === 0) return begin;
  return change * (1 - (Math.pow(2, (-10 * time) / duration) - POW_MIN) * POW_SCALE) + begin;
}

/**
 * ELASTIC's oscillation: its amplitude at least the change, or else the change with a blend that keeps the curve
 * from dropping sharply where it crosses (Blender's elastic_blend). `time` is already relative to the segment's end.
 */
function elastic(
  time: number,
  change: number,
  duration: number,
  amplitude: number,
  period: number,
  defaultPeriod: number,
): { a: number; s: number; f: number; p: number } {
  const p = period === 0 ? duration * defaultPeriod : period;
  let a = amplitude;
  let f = 1;
  let s: number;
  if (a === 0 || a < Math.abs(change)) {
    s = p / 4;
    if (change !== 0) {
      f = a === 0 ? 0 : f * (a / Math.abs(change));
      const reach = Math.abs(time * duration);
      if (reach < Math.abs(s)) {
        const l = reach / Math.abs(s);
        f = f * l + (1 - l);
      }
    }
    a = change;
  } else {
    s = (p / TWO_PI) * Math.asin(change / a);
  }
  return { a, s, f, p };
}

const EASES: Record<EasingInterpolation, Record<Exclude<Easing, 'AUTO'>, Ease>> = {
  SINE: {
    EASE_IN: (t, b, c, d) => -c * Math.cos((t / d) * HALF_PI) + c + b,
    EASE_OUT: (t, b, c, d) => c * Math.sin((t / d) * HALF_PI) + b,
    EASE_IN_OUT: (t, b, c, d) => (-c / 2) * (Math.cos((Math.PI * t) / d) - 1) + b,
  },
  QUAD: {
    EASE_IN: (t, b, c, d) => c * (t /= d) * t + b,
    EASE_OUT: (t, b, c, d) => -c * (t /= d) * (t - 2) + b,
    EASE_IN_OUT: (t, b, c, d) => ((t /= d / 2) < 1 ? (c / 2) * t * t + b : (-c / 2) * (--t * (t - 2) - 1) + b),
  },
  CUBIC: {
    EASE_IN: (t, b, c, d) => c * (t /= d) * t * t + b,
    EASE_OUT: (t, b, c, d) => c * ((t = t / d - 1) * t * t + 1) + b,
    EASE_IN_OUT: (t, b, c, d) => ((t /= d / 2) < 1 ? (c / 2) * t * t * t + b : (c / 2) * ((t -= 2) * t * t + 2) + b),
  },
  QUART: {
    EASE_IN: (t, b, c, d) => c * (t /= d) * t * t * t + b,
    EASE_OUT: (t, b, c, d) => -c * ((t = t / d - 1) * t * t * t - 1) + b,
    EASE_IN_OUT: (t, b, c, d) => ((t /= d / 2) < 1 ? (c / 2) * t * t * t * t + b : (-c / 2) * ((t -= 2) * t * t * t - 2) + b),
  },
  QUINT: {
    EASE_IN: (t, b, c, d) => c * (t /= d) * t * t * t * t + b,
    EASE_OUT: (t, b, c, d) => c * ((t = t / d - 1) * t * t * t * t + 1) + b,
    EASE_IN_OUT: (t, b, c, d) => ((t /= d / 2) < 1 ? (c / 2) * t * t * t * t * t + b : (c / 2) * ((t -= 2) * t * t * t * t + 2) + b),
  },
  EXPO: {
    EASE_IN: expoIn,
    EASE_OUT: expoOut,
    EASE_IN_OUT: (t, b, c, d) => (t <= d / 2 ? expoIn(t, b, c / 2, d / 2) : expoOut(t - d / 2, b + c / 2, c / 2, d / 2)),
  },
  CIRC: {
    EASE_IN: (t, b, c, d) => -c * (Math.sqrt(1 - (t /= d) * t) - 1) + b,
    EASE_OUT: (t, b, c, d) => c * Math.sqrt(1 - (t = t / d - 1) * t) + b,
    EASE_IN_OUT: (t, b, c, d) =>
      (t /= d / 2) < 1 ? (-c / 2) * (Math.sqrt(1 - t * t) - 1) + b : (c / 2) * (Math.sqrt(1 - (t -= 2) * t) + 1) + b,
  },
  BACK: {
    EASE_IN: (t, b, c, d, s) => c * (t /= d) * t * ((s + 1) * t - s) + b,
    EASE_OUT: (t, b, c, d, s) => c * ((t = t / d - 1) * t * ((s + 1) * t + s) + 1) + b,
    EASE_IN_OUT: (t, b, c, d, back) => {
      const s = back * 1.525;
      return (t /= d / 2) < 1 ? (c / 2) * (t * t * ((s + 1) * t - s)) + b : (c / 2) * ((t -= 2) * t * ((s + 1) * t + s) + 2) + b;
    },
  },
  BOUNCE: {
    EASE_IN: bounceIn,
    EASE_OUT: bounceOut,
    EASE_IN_OUT: (t, b, c, d) => (t < d / 2 ? bounceIn(t * 2, 0, c, d) * 0.5 + b : bounceOut(t * 2 - d, 0, c, d) * 0.5 + c * 0.5 + b),
  },
  ELASTIC: {
    EASE_IN: (t, b, c, d, _back, amplitude, period) => {
      if (t === 0) return b;
      if ((t /= d) === 1) return b + c;
      t -= 1;
      const { a, s, f, p } = elastic(t, c, d, amplitude, period, 0.3);
      return -f * (a * Math.pow(2, 10 * t) * Math.sin(((t * d - s) * TWO_PI) / p)) + b;
    },
    EASE_OUT: (t, b, c, d, _back, amplitude, period) => {
      if (t === 0) return b;
      if ((t /= d) === 1) return b + c;
      t = -t;
      const { a, s, f, p } = elastic(t, c, d, amplitude, period, 0.3);
      return f * (a * Math.pow(2, 10 * t) * Math.sin(((t * d - s) * TWO_PI) / p)) + c + b;
    },
    EASE_IN_OUT: (t, b, c, d, _back, amplitude, period) => {
      if (t === 0) return b;
      if ((t /= d / 2) === 2) return b + c;
      t -= 1;
      const { a, s, f, p } = elastic(t, c, d, amplitude, period, 0.45);
      if (t < 0) return -0.5 * f * (a * Math.pow(2, 10 * t) * Math.sin(((t * d - s) * TWO_PI) / p)) + b;
      t = -t;
      return 0.5 * f * (a * Math.pow(2, 10 * t) * Math.sin(((t * d - s) * TWO_PI) / p)) + c + b;
    },
  },
};

/** The equation of an eased interpolation with its mode (AUTO resolved). */
export function easeFunction(interpolation: EasingInterpolation, easing: Easing): Ease {
  return EASES[interpolation][resolvedEasing(interpolation, easing)];
}

/** Where BOUNCE lands, as fractions of an ease-out: its curve turns sharply there (Penner's breakpoints). */
const BOUNCE_LANDINGS = [1 / 2.75, 2 / 2.75, 2.5 / 2.75];

/**
 * Where an eased segment's curve has a corner, as fractions of its duration in order: BOUNCE's landings (mirrored
 * for ease in, halved for ease in and out); the other equations are smooth inside their segments.
 */
export function easeCorners(interpolation: EasingInterpolation, easing: Easing): readonly number[] {
  if (interpolation !== 'BOUNCE') return [];
  const easeIn = BOUNCE_LANDINGS.map((x) => 1 - x).reverse();
  switch (resolvedEasing(interpolation, easing)) {
    case 'EASE_OUT':
      return BOUNCE_LANDINGS;
    case 'EASE_IN':
      return easeIn;
    case 'EASE_IN_OUT':
      return [...easeIn.map((x) => x / 2), ...BOUNCE_LANDINGS.map((x) => 0.5 + x / 2)];
  }
}

/** Where an eased segment's curve stands vertical, as fractions of its duration: CIRC's quarter circles meet there. */
export function easeVerticals(interpolation: EasingInterpolation, easing: Easing): readonly number[] {
  if (interpolation !== 'CIRC') return [];
  return { EASE_IN: [1], EASE_OUT: [0], EASE_IN_OUT: [0.5] }[resolvedEasing(interpolation, easing)];
}

/** The value at `frame` of the eased segment from `start` to `end` (start's interpolation is an easing). */
export function easedSegmentValue(start: Keyframe, end: Keyframe, frame: number): number {
  const ease = easeFunction(start.interpolation as EasingInterpolation, start.easing);
  return ease(frame - start.frame, start.value, end.value - start.value, end.frame - start.frame, start.back, start.amplitude, start.period);
}
