import { execFileSync } from 'node:child_process';

/** A picture as 8-bit RGB pixels, row by row. */
export interface Picture {
  readonly width: number;
  readonly height: number;
  readonly rgb: Uint8Array;
}

/**
 * Decodes a picture file (PNG, or frame `index` of a video) with Debian's ffmpeg, which CI installs to read the
 * renderer's output back: into raw RGB of the file's own size.
 */
export function decodePicture(path: string, index = 0): Picture {
  const probe = execFileSync('ffprobe', ['-v', 'error', '-select_streams', 'v:0', '-show_entries', 'stream=width,height', '-of', 'csv=p=0', path], {
    encoding: 'utf8',
  });
  const [width, height] = probe.trim().split(',').map(Number) as [number, number];
  const rgb = execFileSync(
    'ffmpeg',
    ['-v', 'error', '-i', path, '-vf', `select=eq(n\\,${index})`, '-frames:v', '1', '-f', 'rawvideo', '-pix_fmt', 'rgb24', '-'],
    { maxBuffer: 1 << 30 },
  );
  if (rgb.length !== width * height * 3) throw new Error(`${path}: decoded ${rgb.length} bytes, not ${width} × ${height} × 3`);
  return { width, height, rgb: new Uint8Array(rgb.buffer, rgb.byteOffset, rgb.length) };
}

/** Peak signal-to-noise ratio of two pictures of one size, in dB (Infinity when they are equal). */
export function psnr(a: Picture, b: Picture): number {
  if (a.width !== b.width || a.height !== b.height) throw new Error(`pictures of ${a.width} × ${a.height} and ${b.width} × ${b.height}`);
  let squares = 0;
  for (let i = 0; i < a.rgb.length; i++) squares += (a.rgb[i]! - b.rgb[i]!) ** 2;
  const mse = squares / a.rgb.length;
  return mse === 0 ? Infinity : 10 * Math.log10((255 * 255) / mse);
}
