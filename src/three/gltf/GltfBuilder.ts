/**
 * The parts of a glTF 2.0 document that take bookkeeping: one binary buffer, its views and the accessors on them.
 * Arrays are kept as they are given and copied once, into the final buffer, when the document is encoded.
 */

type TypedArray = Float32Array | Uint16Array | Uint32Array;
export type AccessorType = 'SCALAR' | 'VEC3' | 'VEC4';

const COMPONENTS: Record<AccessorType, number> = { SCALAR: 1, VEC3: 3, VEC4: 4 };
const FLOAT = 5126;
const UNSIGNED_SHORT = 5123;
const UNSIGNED_INT = 5125;
export const ARRAY_BUFFER = 34962;
export const ELEMENT_ARRAY_BUFFER = 34963;

interface BufferView {
  buffer: 0;
  byteOffset: number;
  byteLength: number;
  target?: number;
}

interface Accessor {
  bufferView: number;
  byteOffset?: number;
  componentType: number;
  count: number;
  type: AccessorType;
  min?: number[];
  max?: number[];
}

export class GltfBuilder {
  readonly accessors: Accessor[] = [];
  readonly bufferViews: BufferView[] = [];
  private readonly chunks: TypedArray[] = [];
  private byteLength = 0;
  /** The view that animation data is packed into, and where it started in the buffer. */
  private animationView = -1;
  private animationStart = 0;

  /** Vertex data or indices: a view of their own, as glTF asks of attributes without a stride. */
  addVertexData(data: TypedArray, type: AccessorType, target: number, bounds = false): number {
    const byteOffset = this.append(data);
    this.bufferViews.push({ buffer: 0, byteOffset, byteLength: data.byteLength, target });
    this.animationView = -1;
    return this.addAccessor(this.bufferViews.length - 1, undefined, data, type, bounds);
  }

  /** Animation times or values: packed one after another into one shared view. */
  addAnimationData(data: Float32Array, type: AccessorType, bounds = false): number {
    if (this.animationView < 0) {
      this.animationStart = this.byteLength;
      this.bufferViews.push({ buffer: 0, byteOffset: this.byteLength, byteLength: 0 });
      this.animationView = this.bufferViews.length - 1;
    }
    const byteOffset = this.append(data) - this.animationStart;
    const view = this.bufferViews[this.animationView]!;
    view.byteLength = this.byteLength - this.animationStart;
    return this.addAccessor(this.animationView, byteOffset, data, type, bounds);
  }

  /** The buffer: every array in order, each starting on a 4-byte boundary. */
  bytes(): Uint8Array {
    const out = new Uint8Array(this.byteLength);
    let offset = 0;
    for (const chunk of this.chunks) {
      out.set(new Uint8Array(chunk.buffer, chunk.byteOffset, chunk.byteLength), offset);
      offset += align4(chunk.byteLength);
    }
    return out;
  }

  get bufferByteLength(): number {
    return this.byteLength;
  }

  private append(data: TypedArray): number {
    const offset = this.byteLength;
    this.chunks.push(data);
    this.byteLength += align4(data.byteLength);
    return offset;
  }

  private addAccessor(bufferView: number, byteOffset: number | undefined, data: TypedArray, type: AccessorType, bounds: boolean): number {
    const accessor: Accessor = { bufferView, componentType: componentType(data), count: data.length / COMPONENTS[type], type };
    if (byteOffset) accessor.byteOffset = byteOffset;
    if (bounds) Object.assign(accessor, boundsOf(data, COMPONENTS[type]));
    this.accessors.push(accessor);
    return this.accessors.length - 1;
  }
}

function componentType(data: TypedArray): number {
  if (data instanceof Float32Array) return FLOAT;
  return data instanceof Uint16Array ? UNSIGNED_SHORT : UNSIGNED_INT;
}

/** Per component, the least and greatest value, as stored (validators compare them with the data exactly). */
function boundsOf(data: TypedArray, components: number): { min: number[]; max: number[] } {
  const min = new Array<number>(components).fill(Infinity);
  const max = new Array<number>(components).fill(-Infinity);
  for (let i = 0; i < data.length; i++) {
    const c = i % components;
    const v = data[i]!;
    if (v < min[c]!) min[c] = v;
    if (v > max[c]!) max[c] = v;
  }
  return { min, max };
}

function align4(n: number): number {
  return (n + 3) & ~3;
}
