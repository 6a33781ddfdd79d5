import {
  BufferGeometry,
  type Color,
  Color as ThreeColor,
  DirectionalLight,
  EdgesGeometry,
  Group,
  LineBasicMaterial,
  Line,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  type Object3D,
  PointLight,
  Points,
  PointsMaterial,
  SpotLight,
  SRGBColorSpace,
} from 'three';
import { SENSOR_SIZE } from '../core/lens.js';
import { type ObjectType, kind, propertyOffset } from '../core/kinds.js';
import type { PathSpline } from '../core/path/PathSpline.js';
import { PROPERTIES, type PropertyName, clampToProperty } from '../core/properties.js';
import type { SceneObject } from '../core/SceneObject.js';
import { LensCamera } from './LensCamera.js';
import {
  FRUSTUM,
  type MeshType,
  SURFACE,
  arrowGeometry,
  bulbGeometry,
  cameraBodyGeometry,
  coneGeometry,
  frustumGeometry,
  locatorGeometry,
  pathCurveGeometry,
  pathPointsGeometry,
  raysGeometry,
  shapeGeometry,
} from './shapes.js';
import { castSoftShadows } from './stage.js';

/**
 * How each kind of object is shown in three.js, one record per kind (a kind without one does not compile): what it
 * builds, and how a frame's values show on it. The transform is not here: the node is placed by the world pose
 * (src/core/worldPose.ts); these are the kind's other properties (colour, lens, light).
 */
export interface KindView {
  /** Builds the three.js objects of one object of the kind. */
  build(): KindParts;
  /** What its glTF node holds (src/three/gltf/exportGltf.ts writes it). */
  readonly gltf: KindGltf;
}

/**
 * What a kind's glTF node holds: a mesh of its shape, a perspective camera, a KHR_lights_punctual light (which
 * measures intensity as we do: candela, and lux for the sun), or nothing (an empty node, as for a locator).
 */
export type KindGltf =
  | { readonly content: 'mesh'; readonly shape: MeshType }
  | { readonly content: 'camera' }
  | { readonly content: 'light'; readonly light: 'point' | 'spot' | 'directional' }
  | { readonly content: 'none' };

/** One object's three.js objects, as its kind builds them. */
export interface KindParts {
  /** Everything the object shows, in its own frame (its matrix is the world pose's). */
  readonly object: Object3D;
  /** What only the editor draws (a camera's body, a locator's cross, a light's bulb), pictures leave out; null for a shape. */
  readonly helper: Object3D | null;
  /** The lit surface that shows the object's colour and the selection's glow: a shape's, a camera body's. */
  readonly surface: MeshStandardMaterial | null;
  /** The view through a camera, at its eye. */
  readonly camera: LensCamera | null;
  readonly light: PointLight | SpotLight | DirectionalLight | null;
  /** Shows a frame's values of the properties other than the transform; the object's channels start at `offset`. */
  apply(values: Float64Array, offset: number): void;
  /** Shows what the object holds beyond its channels (a path's spline), when that changes. */
  update?(object: SceneObject): void;
  /** Marks the object selected in the editor, for a kind whose lines are all it shows (a path); others get an outline. */
  showSelected?(selected: boolean): void;
}

/** A selected path's colour: the editor's selection orange. */
const SELECTED_PATH = new ThreeColor(1, 0.55, 0.1);

/** The largest half angle a spot's cone is drawn with: a spot of 180° would reach sideways without end. */
const MAX_DRAWN_HALF_ANGLE = (85 * Math.PI) / 180;
/** How long a spot's drawn cone is. */
const CONE_LENGTH = 1.5;
const DEGREES = Math.PI / 180;

export const KIND_VIEWS: Readonly<Record<ObjectType, KindView>> = {
  Cube: shape('Cube'),
  Sphere: shape('Sphere'),
  Teapot: shape('Teapot'),
  Plane: shape('Plane'),
  Camera: {
    gltf: { content: 'camera' },
    build() {
      const type = 'Camera';
      const surface = new MeshStandardMaterial(SURFACE);
      fixedColor(type, surface.color);
      // Light lines, to be seen on the editor's dark background.
      const lines = new LineBasicMaterial({ color: 0xd8dce2 });
      // A body behind the eye and a lens pointing down −Z, with the outline of what it sees, as Blender and Maya
      // draw a camera.
      const { body, lens } = cameraBodyGeometry();
      const frustum = new LineSegments(frustumGeometry(), lines);
      const helper = new Group();
      helper.add(new Mesh(body, surface), new Mesh(lens, surface), new LineSegments(new EdgesGeometry(body), lines), frustum);
      const camera = new LensCamera();
      const object = new Group();
      object.add(helper, camera);
      const focalLength = scalar(type, 'lens');
      const clipStart = scalar(type, 'clipStart');
      const clipEnd = scalar(type, 'clipEnd');
      return {
        object, helper, surface, camera, light: null,
        apply(values, offset) {
          camera.lens = focalLength(values, offset);
          camera.near = clipStart(values, offset);
          // Clipping planes that cross leave nothing to see and a projection of infinities: keep far beyond near.
          camera.far = Math.max(clipEnd(values, offset), camera.near * (1 + 1e-6));
          camera.updateProjectionMatrix();
          // The sensor spans the picture's wide side (lens.ts); FRUSTUM.aspect is wide.
          const reach = (FRUSTUM.depth * SENSOR_SIZE) / 2 / camera.lens;
          frustum.scale.set(reach, reach, FRUSTUM.depth);
        },
      };
    },
  },
  Locator: {
    gltf: { content: 'none' },
    build() {
      const material = new LineBasicMaterial();
      fixedColor('Locator', material.color);
      const object = new LineSegments(locatorGeometry(), material);
      return { object, helper: object, surface: null, camera: null, light: null, apply() {} };
    },
  },
  PointLight: lightView('PointLight', 'point', () => new PointLight(), 512, raysGeometry),
  SpotLight: lightView('SpotLight', 'spot', () => new SpotLight(), 1024, coneGeometry, (type, light, cone) => {
    const size = scalar(type, 'spotSize');
    const blend = scalar(type, 'spotBlend');
    return (values, offset) => {
      // three.js's angle is from the axis to the cone's edge, half of Blender's spot size.
      light.angle = (size(values, offset) / 2) * DEGREES;
      light.penumbra = blend(values, offset);
      const spread = CONE_LENGTH * Math.tan(Math.min(light.angle, MAX_DRAWN_HALF_ANGLE));
      cone.scale.set(spread, spread, CONE_LENGTH);
    };
  }),
  SunLight: lightView('SunLight', 'directional', () => new DirectionalLight(), 2048, arrowGeometry),
  Path: {
    gltf: { content: 'none' },
    build() {
      const color = new LineBasicMaterial();
      fixedColor('Path', color.color);
      const own = color.color.clone();
      const curve = new Line(new BufferGeometry(), color);
      const dots = new PointsMaterial({ color: color.color, size: 6, sizeAttenuation: false });
      const points = new Points(new BufferGeometry(), dots);
      const object = new Group();
      object.add(curve, points);
      let shown: PathSpline | null = null;
      return {
        object, helper: object, surface: null, camera: null, light: null, apply() {},
        update(o) {
          if (o.spline === null || o.spline === shown) return;
          shown = o.spline;
          curve.geometry.dispose();
          curve.geometry = pathCurveGeometry(o.spline);
          points.geometry.dispose();
          points.geometry = pathPointsGeometry(o.spline);
        },
        showSelected(selected) {
          color.color.copy(selected ? SELECTED_PATH : own);
          dots.color.copy(color.color);
        },
      };
    },
  },
};

/**
 * The record of a light: a three.js light casting soft shadows, its helper drawn with `lines`, its colour and
 * intensity from each frame, and what `own` shows of the kind's other properties (a spot's cone).
 */
function lightView<L extends PointLight | SpotLight | DirectionalLight>(
  type: ObjectType,
  gltf: 'point' | 'spot' | 'directional',
  make: () => L,
  shadowMapSize: number,
  geometry: () => BufferGeometry,
  own?: (type: ObjectType, light: L, lines: LineSegments) => (values: Float64Array, offset: number) => void,
): KindView {
  return {
    gltf: { content: 'light', light: gltf },
    build() {
      const light = make();
      castSoftShadows(light, shadowMapSize);
      const lines = new LineSegments(geometry());
      const { object, helper, tint } = lightParts(light, lines);
      const color = colorOf(type);
      const intensity = scalar(type, 'intensity');
      const apply = own?.(type, light, lines);
      return {
        object, helper, surface: null, camera: null, light,
        apply(values, offset) {
          color(values, offset, light.color);
          tint(light.color);
          light.intensity = intensity(values, offset);
          apply?.(values, offset);
        },
      };
    },
  };
}

/**
 * The record of a shape: a mesh of the kind's geometry in a lit plastic of the object's colour, taking shadows and
 * casting them, but for a floor, which things stand on.
 */
function shape(type: MeshType): KindView {
  const castsShadow = !kind(type).floor;
  return {
    gltf: { content: 'mesh', shape: type },
    build() {
      const surface = new MeshStandardMaterial(SURFACE);
      const object = new Mesh(shapeGeometry(type), surface);
      object.castShadow = castsShadow;
      object.receiveShadow = true;
      const color = colorOf(type);
      return { object, helper: null, surface, camera: null, light: null, apply: (values, offset) => color(values, offset, surface.color) };
    },
  };
}

/**
 * A light with its helper: a bulb where it shines from and `lines` that show how, both in the light's colour
 * (`tint`). A spot or a sun shines at its target, one unit down the object's −Z, so the object's rotation turns it.
 */
function lightParts(light: PointLight | SpotLight | DirectionalLight, lines: LineSegments) {
  const bulb = new MeshBasicMaterial();
  const stroke = new LineBasicMaterial();
  lines.material = stroke;
  const helper = new Group();
  helper.add(new Mesh(bulbGeometry(), bulb), lines);
  const object = new Group();
  object.add(light, helper);
  if (!(light instanceof PointLight)) {
    // three.js puts a spot and a sun one unit up: here the object's matrix places them.
    light.position.set(0, 0, 0);
    light.target.position.set(0, 0, -1);
    object.add(light.target);
  }
  const tint = (color: Color) => {
    bulb.color.copy(color);
    stroke.color.copy(color);
  };
  return { object, helper, tint };
}

/**
 * Reads one object's colour from a frame's values (sRGB, as files store it) into a three.js colour (linear, as
 * three.js lights in). The conversion is skipped while the values stay those of the frame before: most colours
 * never change, and every object's is read at every frame.
 */
function colorOf(type: ObjectType): (values: Float64Array, offset: number, into: Color) => void {
  const at = propertyOffset(type, 'color');
  if (at === undefined) throw new Error(`a ${type} has no colour`);
  const c = PROPERTIES.color;
  let r = NaN, g = NaN, b = NaN;
  return (values, offset, into) => {
    const vr = values[offset + at]!, vg = values[offset + at + 1]!, vb = values[offset + at + 2]!;
    if (vr === r && vg === g && vb === b) return;
    r = vr; g = vg; b = vb;
    into.setRGB(clampToProperty(c, r), clampToProperty(c, g), clampToProperty(c, b), SRGBColorSpace);
  };
}

/** The colour of a kind that has no colour channels: its record's. */
function fixedColor(type: ObjectType, into: Color): void {
  const { r, g, b } = kind(type).color;
  into.setRGB(r, g, b, SRGBColorSpace);
}

/** Reads a one-component property of a kind from a frame's values, within its bounds. */
function scalar(type: ObjectType, name: PropertyName): (values: Float64Array, offset: number) => number {
  const at = propertyOffset(type, name);
  if (at === undefined) throw new Error(`a ${type} has no ${name}`);
  const property = PROPERTIES[name];
  return (values, offset) => clampToProperty(property, values[offset + at]!);
}
