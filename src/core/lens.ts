/**
 * A camera's lens as Blender's default camera has it: a focal length in millimetres on a sensor 36 mm wide that
 * spans the picture's larger side (sensor fit AUTO). Field of view across that side = 2·atan(18 / lens).
 */
export const SENSOR_SIZE = 36;

/**
 * The focal length that files from before lenses get: the editor's fixed 40° vertical view at 16:9, so that they
 * look as they did (about 27.8 mm).
 */
export const LEGACY_LENS = SENSOR_SIZE / 2 / (Math.tan((20 * Math.PI) / 180) * (16 / 9));

/** The view angle in degrees across the picture's larger side: Blender's camera `angle`. */
export function lensAngle(lens: number): number {
  return (2 * Math.atan(SENSOR_SIZE / 2 / lens) * 180) / Math.PI;
}

/** The vertical field of view in degrees of a picture `aspect` wide per unit of height (three.js's `fov`). */
export function verticalFov(lens: number, aspect: number): number {
  const half = SENSOR_SIZE / 2 / lens;
  const vertical = aspect >= 1 ? half / aspect : half;
  return (2 * Math.atan(vertical) * 180) / Math.PI;
}
