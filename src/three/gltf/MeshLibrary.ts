import type { BufferGeometry } from 'three';
import type { SceneObject } from '../../core/SceneObject.js';
import { type MeshType, SURFACE, shapeGeometry } from '../shapes.js';
import { ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER, type GltfBuilder } from './GltfBuilder.js';

/** One glTF mesh per shape and colour, sharing each shape's geometry, and one material per colour. */
export class MeshLibrary {
  readonly meshes: object[] = [];
  readonly materials: object[] = [];
  private readonly geometry = new Map<MeshType, { POSITION: number; NORMAL: number; indices: number }>();
  private readonly byShapeAndColour = new Map<string, number>();
  private readonly byColour = new Map<string, number>();

  constructor(private readonly builder: GltfBuilder) {}

  mesh(type: MeshType, object: SceneObject): number {
    const { r, g, b } = object.color;
    const colour = `${r},${g},${b}`;
    const key = `${type}:${colour}`;
    let mesh = this.byShapeAndColour.get(key);
    if (mesh === undefined) {
      const { indices, ...attributes } = this.geometryOf(type);
      this.meshes.push({ name: type, primitives: [{ attributes, indices, material: this.material(colour, [r, g, b]) }] });
      mesh = this.meshes.length - 1;
      this.byShapeAndColour.set(key, mesh);
    }
    return mesh;
  }

  private material(key: string, rgb: number[]): number {
    let material = this.byColour.get(key);
    if (material === undefined) {
      this.materials.push({
        name: `Colour ${key}`,
        pbrMetallicRoughness: { baseColorFactor: [...rgb, 1], metallicFactor: SURFACE.metalness, roughnessFactor: SURFACE.roughness },
      });
      material = this.materials.length - 1;
      this.byColour.set(key, material);
    }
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
