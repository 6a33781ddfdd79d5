import type { BufferGeometry } from 'three';
import { srgbFromLinear } from '../../core/colour.js';
import { type MeshType, SURFACE, shapeGeometry } from '../shapes.js';
import { ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER, type GltfBuilder } from './GltfBuilder.js';

/**
 * One glTF mesh per shape and colour, sharing each shape's geometry, and one material per colour; an object whose
 * colour is animated gets a mesh and material of its own, so that animating it changes no other object.
 */
export class MeshLibrary {
  readonly meshes: object[] = [];
  readonly materials: object[] = [];
  private readonly geometry = new Map<MeshType, { POSITION: number; NORMAL: number; indices: number }>();
  private readonly byShapeAndColour = new Map<string, { mesh: number; material: number }>();
  private readonly byColour = new Map<string, number>();

  constructor(private readonly builder: GltfBuilder) {}

  /**
   * A mesh of the shape with a material of the colour (linear RGBA): shared, or the object's own, named `own` (then
   * its colour may be animated).
   */
  mesh(type: MeshType, baseColorFactor: readonly number[], own?: string): { mesh: number; material: number } {
    const colour = baseColorFactor.join(',');
    const key = `${type}:${colour}`;
    const shared = own === undefined ? this.byShapeAndColour.get(key) : undefined;
    if (shared) return shared;
    const material = this.material(colour, baseColorFactor, own);
    const { indices, ...attributes } = this.geometryOf(type);
    this.meshes.push({ name: type, primitives: [{ attributes, indices, material }] });
    const made = { mesh: this.meshes.length - 1, material };
    if (own === undefined) this.byShapeAndColour.set(key, made);
    return made;
  }

  private material(key: string, baseColorFactor: readonly number[], own: string | undefined): number {
    const shared = own === undefined ? this.byColour.get(key) : undefined;
    if (shared !== undefined) return shared;
    this.materials.push({
      name: own ?? `Colour ${srgbHex(baseColorFactor)}`,
      pbrMetallicRoughness: { baseColorFactor: [...baseColorFactor], metallicFactor: SURFACE.metalness, roughnessFactor: SURFACE.roughness },
    });
    const material = this.materials.length - 1;
    if (own === undefined) this.byColour.set(key, material);
    return material;
  }

  private geometryOf(type: MeshType) {
    let accessors = this.geometry.get(type);
    if (!accessors) {
      const geometry = shapeGeometry(type);
      const { positions, normals, indices } = meshArrays(geometry);
      geometry.dispose();
      accessors = {
        POSITION: this.builder.addVertexData(positions, 'VEC3', ARRAY_BUFFER, true),
        NORMAL: this.builder.addVertexData(normals, 'VEC3', ARRAY_BUFFER),
        indices: this.builder.addVertexData(indices, 'SCALAR', ELEMENT_ARRAY_BUFFER),
      };
      this.geometry.set(type, accessors);
    }
    return accessors;
  }
}

/** A linear colour as the sRGB hex code a colour picker shows ("#cccccc"). */
function srgbHex(linear: readonly number[]): string {
  return `#${linear.slice(0, 3).map((c) => Math.round(srgbFromLinear(c) * 255).toString(16).padStart(2, '0')).join('')}`;
}

/** Positions, unit normals and indices of a three.js geometry, as glTF stores them. */
function meshArrays(geometry: BufferGeometry): { positions: Float32Array; normals: Float32Array; indices: Uint16Array | Uint32Array } {
  const positions = Float32Array.from(geometry.getAttribute('position')!.array);
  const normals = Float32Array.from(geometry.getAttribute('normal')!.array);
  // glTF asks for unit normals; a generated shape may carry some a little off (or none, at a pole).
  for (let i = 0; i < normals.length; i += 3) {
    const length = Math.hypot(normals[i]!, normals[i + 1]!, normals[i + 2]!);
    if (length > 0) for (let c = 0; c < 3; c++) normals[i + c]! /= length;
    else normals.set([0, 1, 0], i);
  }
  const count = positions.length / 3;
  const source = geometry.index ? geometry.index.array : Array.from({ length: count }, (_, i) => i);
  const indices = count > 65535 ? Uint32Array.from(source) : Uint16Array.from(source);
  return { positions, normals, indices };
}
