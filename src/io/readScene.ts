import { SaxesParser, type SaxesTagPlain } from 'saxes';
import { ChannelError, DEFAULT_CYCLES, DEFAULT_EXTRAPOLATION, createChannel, keyProblem, type Channel } from '../core/Channel.js';
import { DEFAULT_AMPLITUDE, DEFAULT_BACK, DEFAULT_PERIOD } from '../core/easing.js';
import { DEFAULT_EASING, DEFAULT_HANDLE, DEFAULT_INTERPOLATION, FLAT_TANGENT, type Keyframe } from '../core/Keyframe.js';
import { frameProblem, nameProblem } from '../core/limits.js';
import { DEFAULT_FOLLOW, FORWARD_AXES, type FollowPath, UP_AXES } from '../core/path/FollowPath.js';
import { MAX_PATH_POINTS, PATH_HANDLE_TYPES, type PathPoint, PathSpline, pathPointsProblem } from '../core/path/PathSpline.js';
import { DEFAULT_RENDER, type RenderSettings, renderSettingsProblem } from '../core/RenderSettings.js';
import { DEFAULT_TIME, Scene, SceneError, type SceneTime, checkTime } from '../core/Scene.js';
import {
  type ObjectProperties,
  SceneObject,
  colorProblem,
  followTargetProblem,
  keyingProblem,
  pathPropertiesProblem,
  propertiesProblem,
  targetProblem,
} from '../core/SceneObject.js';
import {
  CHANNEL_TYPES,
  CYCLE_MODES,
  EASINGS,
  EXTRAPOLATIONS,
  HANDLE_TYPES,
  INTERPOLATIONS,
  OBJECT_TYPES,
  ROTATION_MODES,
  type ChannelType,
  type Color,
  type Cycles,
  type Easing,
  type Extrapolation,
  type HandleType,
  type Interpolation,
  type ObjectType,
  type Tangent,
  type Vec3,
} from '../core/types.js';
import { decodeScene } from './decodeScene.js';
import { DEFAULT_MAX_BYTES, DEFAULT_MAX_KEYS, DEFAULT_MAX_OBJECTS, FILE_VERSION, SEED_ELEMENTS, VECTOR_ELEMENTS } from './fileFormat.js';
import { findChannel, kind, kindChannels } from '../core/kinds.js';
import { CHANNEL_PROPERTY, PROPERTIES, type PropertyName } from '../core/properties.js';
import { dropsForeignChannel, migrationSteps, versionDefaults } from './migrations.js';
import { SceneFileError } from './SceneFileError.js';

export interface ReadOptions {
  /** Refuse files larger than this many bytes (UTF-8 for text). Default DEFAULT_MAX_BYTES, 512 MiB. */
  maxBytes?: number;
  /** Refuse scenes with more objects than this. Default DEFAULT_MAX_OBJECTS. */
  maxObjects?: number;
  /** Refuse scenes with more keys and path points than this, all channels and paths together. Default DEFAULT_MAX_KEYS. */
  maxKeys?: number;
  /**
   * Told how far reading has come, about every megabyte (a worker passes it on to a progress bar): in characters
   * of the text for readScene, in bytes of the file for readSceneBytes.
   */
  onProgress?: (done: number, total: number) => void;
}

/** Characters handed to the parser at a time when progress is reported. */
const PROGRESS_CHUNK = 1 << 20;

/**
 * Reads a scene file. Returns a new Scene, or throws a SceneFileError that names the line, the element and what is
 * wrong; nothing of a broken file is ever applied anywhere. DOCTYPE and entity declarations are refused, so no
 * entity is ever expanded. Files of older versions are migrated; a newer version is refused.
 */
export function readScene(text: string, options: ReadOptions = {}): Scene {
  const maxBytes = options.maxBytes ?? DEFAULT_MAX_BYTES;
  if (text.length > maxBytes || (text.length * 3 > maxBytes && utf8Length(text) > maxBytes)) throw tooLarge(maxBytes);
  const { onProgress } = options;
  return new SceneFileReader(options).read((write) => {
    if (!onProgress) {
      write(text);
      return;
    }
    // In pieces, to report between them; saxes carries a character pair split between two pieces over.
    for (let at = 0; at < text.length; at += PROGRESS_CHUNK) {
      write(text.slice(at, at + PROGRESS_CHUNK));
      onProgress(Math.min(at + PROGRESS_CHUNK, text.length), text.length);
    }
  });
}

/**
 * Reads a scene file from its bytes, as they are on disk, in the encoding its byte order mark or XML declaration
 * names (UTF-8 when neither does): UTF-8, UTF-16 or ISO-8859-1. Another encoding is refused by its name, and a byte
 * its encoding does not allow with its line. The text is decoded and parsed piece by piece, so no string of the
 * whole file is ever made. Otherwise as readScene.
 */
export function readSceneBytes(bytes: Uint8Array, options: ReadOptions = {}): Scene {
  const maxBytes = options.maxBytes ?? DEFAULT_MAX_BYTES;
  if (bytes.length > maxBytes) throw tooLarge(maxBytes);
  const { onProgress } = options;
  return new SceneFileReader(options).read((write) =>
    decodeScene(bytes, (text, done) => {
      write(text);
      onProgress?.(done, bytes.length);
    }),
  );
}

function tooLarge(maxBytes: number): SceneFileError {
  return new SceneFileError(`the file is larger than the limit of ${maxBytes} bytes`, 1, 0, null);
}

/** What an element may hold: its attributes in the current version, and its children. */
interface ElementRule {
  readonly name: string;
  readonly attributes: readonly string[];
  /** Each allowed child with its bit in a parent's `seen` mask. */
  readonly children: Map<string, { readonly bit: number; readonly rule: ElementRule }>;
  /** Children that may appear more than once (other children at most once). */
  repeated: number;
  /** Children that must appear. */
  required: number;
}

/** The file's grammar: element, attributes, children (a trailing * repeats, a trailing ! is required). */
const GRAMMAR: [string, string[], string[]][] = [
  ['', [], ['AnimationPlaygroundFile!']],
  ['AnimationPlaygroundFile', ['Version'], ['Scene!']],
  ['Scene', [], ['Time!', 'Render', 'ObjectIndex']],
  ['Time', ['FrameStart', 'FrameEnd', 'FrameCurrent', 'FramesPerSecond'], []],
  ['Render', ['Width', 'Height', 'Camera', 'Antialias', 'Shadows', 'Helpers'], ['Background']],
  ['Background', ['r', 'g', 'b'], []],
  ['ObjectIndex', [], ['Object*']],
  [
    'Object',
    ['Type', 'Id', 'Name', 'Visible', 'RotationMode', 'Target', 'Parent'],
    ['Color', ...VECTOR_ELEMENTS, 'ParentInverse', 'FollowPath', 'Value*', 'Spline', 'KeyframeIndex'],
  ],
  ['ParentInverse', ['m'], []],
  ['FollowPath', ['Path', 'Offset', 'Orient', 'Forward', 'Up'], []],
  ['Spline', ['Closed'], ['Point*']],
  ['Point', ['x', 'y', 'z', 'InX', 'InY', 'InZ', 'OutX', 'OutY', 'OutZ', 'Handle'], []],
  ['Color', ['r', 'g', 'b'], []],
  ['Value', ['Channel', 'Value'], []],
  ...VECTOR_ELEMENTS.map((name): [string, string[], string[]] => [name, [], ['Vector3D!']]),
  ['Vector3D', ['x', 'y', 'z'], []],
  ['KeyframeIndex', [], ['Channel*']],
  ['Channel', ['Type', 'Extrapolation'], ['Cycles', 'Keyframe*']],
  ['Cycles', ['Before', 'After', 'BeforeCount', 'AfterCount'], []],
  ['Keyframe', ['Id', 'Frame', 'Value', 'Handle', 'Interpolation', 'Easing', 'Back', 'Amplitude', 'Period'], ['InTangent', 'OutTangent']],
  ['InTangent', ['x', 'y'], []],
  ['OutTangent', ['x', 'y'], []],
];

const RULES = new Map<string, ElementRule>(
  GRAMMAR.map(([name, attributes]) => [name, { name, attributes, children: new Map(), repeated: 0, required: 0 }]),
);
for (const [name, , children] of GRAMMAR) {
  const rule = RULES.get(name)!;
  children.forEach((spec, i) => {
    const child = spec.replace(/[*!]$/, '');
    const bit = 1 << i;
    rule.children.set(child, { bit, rule: RULES.get(child)! });
    if (spec.endsWith('*')) rule.repeated |= bit;
    if (spec.endsWith('!')) rule.required |= bit;
  });
}
const DOCUMENT = RULES.get('')!;

const INTEGER = /^\d+$/;

/** An open element; the frames of the stack are reused, since a file opens millions of elements. */
interface OpenElement {
  rule: ElementRule;
  line: number;
  seen: number;
}

interface ObjectDraft {
  line: number;
  id: number;
  type: ObjectType;
  properties: Partial<ObjectProperties>;
  /** The static values given by <Value> elements, by property, with the defaults for the components not given. */
  values: Map<PropertyName, number[]> | null;
  target: number | null;
  parent: number | null;
  /** The path followed, checked once all objects are read, as the target is; and the line of its <FollowPath>. */
  follow: FollowPath | null;
  followLine: number;
  channels: (Channel | null)[];
}

interface SplineDraft {
  line: number;
  closed: boolean;
  points: PathPoint[];
  pointLines: number[];
}

interface ChannelDraft {
  line: number;
  index: number;
  type: ChannelType;
  extrapolation: Extrapolation;
  cycles: Cycles | null;
  keys: Keyframe[];
  keyLines: number[];
}

interface KeyframeDraft {
  id: number;
  frame: number;
  value: number;
  handle: HandleType;
  interpolation: Interpolation;
  easing: Easing;
  back: number;
  amplitude: number;
  period: number;
  inTangent: Tangent;
  outTangent: Tangent;
}

class SceneFileReader {
  private keyCount = 0;
  private readonly maxObjects: number;
  private readonly maxKeys: number;

  constructor(options: ReadOptions) {
    this.maxObjects = options.maxObjects ?? DEFAULT_MAX_OBJECTS;
    this.maxKeys = options.maxKeys ?? DEFAULT_MAX_KEYS;
  }

  private readonly parser = new SaxesParser({ xmlns: false, position: true });
  private readonly stack: OpenElement[] = [{ rule: DOCUMENT, line: 1, seen: 0 }];
  private depth = 0;
  /** A file without Version is the seed's, version 1. */
  private version = 1;
  private migrations = migrationSteps(1);
  private time: SceneTime = DEFAULT_TIME;
  private render: RenderSettings = DEFAULT_RENDER;
  private renderLine = 0;
  private frameCurrent = 0;
  private readonly objects: ObjectDraft[] = [];
  private readonly ids = new IdSet();
  private object: ObjectDraft | null = null;
  private channel: ChannelDraft | null = null;
  private spline: SplineDraft | null = null;
  private keyframe: KeyframeDraft | null = null;
  private lastClosed = '';
  /** The channels of the object being read that a <Value> gave. */
  private readonly seenComponents = new Set<string>();
  private maxId = 0;
  /** Attributes of the tag being opened, as saxes reported them. */
  private attributeCount = 0;

  /** Parses the text that `feed` hands to its `write`, in one piece or several. */
  read(feed: (write: (text: string) => void) => void): Scene {
    const parser = this.parser;
    parser.on('doctype', () => this.fail('a DOCTYPE is not allowed (no entities are expanded)'));
    parser.on('text', (t) => {
      if (!isWhitespace(t)) this.fail(`unexpected text "${t.trim().slice(0, 40)}"`);
    });
    parser.on('cdata', () => this.fail('unexpected CDATA section'));
    parser.on('attribute', () => this.attributeCount++);
    parser.on('opentag', (tag) => this.open(tag));
    parser.on('closetag', (tag) => this.close(tag.name));
    parser.on('error', (error) => {
      // saxes prefixes its messages with "line:column: "; the SceneFileError says where itself.
      const message = error.message.replace(/^\d+:\d+: /, '');
      if (message.startsWith('unexpected close tag')) {
        // saxes has just closed the element whose end tag was expected here.
        this.fail(`the closing tag does not match <${this.lastClosed}>`, this.parser.line, this.lastClosed);
      }
      this.fail(message);
    });
    feed((text) => parser.write(text));
    parser.close();
    this.checkRequiredChildren(this.stack[0]!);
    return this.buildScene();
  }

  private fail(reason: string, line = this.parser.line, element = this.stack[this.depth]!.rule.name): never {
    throw new SceneFileError(reason, line, this.parser.column, element || null);
  }

  private open(tag: SaxesTagPlain): void {
    const name = tag.name;
    const parent = this.stack[this.depth]!;
    const child = parent.rule.children.get(name);
    if (child === undefined) {
      if (!RULES.has(name)) this.fail(`unknown element <${shortName(name)}>`, this.parser.line, shortName(name));
      const where = parent.rule.name ? `<${parent.rule.name}>` : 'the document';
      this.fail(`<${name}> is not allowed inside ${where}`, this.parser.line, name);
    }
    if ((parent.rule.repeated & child.bit) === 0) {
      if (parent.seen & child.bit) this.fail(`a second <${name}> inside <${parent.rule.name}>`, this.parser.line, name);
      parent.seen |= child.bit;
    }
    const depth = ++this.depth;
    const frame = this.stack[depth];
    if (frame) {
      frame.rule = child.rule;
      frame.line = this.parser.line;
      frame.seen = 0;
    } else {
      this.stack.push({ rule: child.rule, line: this.parser.line, seen: 0 });
    }

    let attributes = tag.attributes;
    if (name === 'AnimationPlaygroundFile') this.readVersion(attributes);
    if (this.migrations.length > 0) for (const step of this.migrations) attributes = step(name, attributes);
    this.checkAttributeNames(child.rule, attributes);

    switch (name) {
      case 'Keyframe':
        this.openKeyframe(attributes);
        break;
      case 'InTangent':
      case 'OutTangent': {
        const x = this.number(attributes, 'x');
        const y = this.number(attributes, 'y');
        // Derived handles are recomputed from the keys; their stored tangents are checked but only a record.
        const key = this.keyframe!;
        if (key.handle === 'FREE' || key.handle === 'ALIGNED') {
          if (name === 'InTangent') key.inTangent = { x, y };
          else key.outTangent = { x, y };
        }
        break;
      }
      case 'Channel':
        this.openChannel(attributes);
        break;
      case 'Cycles':
        this.readCycles(attributes);
        break;
      case 'Object':
        this.openObject(attributes);
        break;
      case 'Vector3D':
        this.readVector(attributes);
        break;
      case 'Color':
        this.object!.properties.color = this.readColor(attributes);
        break;
      case 'Value':
        this.readValue(attributes);
        break;
      case 'ParentInverse':
        this.readParentInverse(attributes);
        break;
      case 'FollowPath':
        this.readFollowPath(attributes);
        break;
      case 'Spline':
        this.openSpline(attributes);
        break;
      case 'Point':
        this.readPoint(attributes);
        break;
      case 'Time':
        this.readTime(attributes);
        break;
      case 'Render':
        this.readRender(attributes);
        break;
      case 'Background':
        this.render = { ...this.render, background: this.readColor(attributes) };
        break;
      default:
        break;
    }
  }

  /**
   * Refuses an attribute the element does not have. Counting is cheaper than enumerating saxes's attribute
   * dictionaries: saxes reports each attribute as it parses it, and the element's known ones are looked up by name.
   */
  private checkAttributeNames(rule: ElementRule, attributes: Record<string, string>): void {
    const count = this.attributeCount;
    this.attributeCount = 0;
    if (count === 0) return;
    let known = 0;
    for (const name of rule.attributes) if (attributes[name] !== undefined) known++;
    if (known === count) return;
    for (const name in attributes) {
      if (!rule.attributes.includes(name)) this.fail(`unknown attribute ${shortName(name)}`);
    }
  }

  private close(name: string): void {
    const element = this.stack[this.depth--]!;
    this.lastClosed = name;
    this.checkRequiredChildren(element);
    switch (name) {
      case 'Keyframe': {
        const k = this.keyframe!;
        this.channel!.keys.push(k);
        this.channel!.keyLines.push(element.line);
        this.keyframe = null;
        break;
      }
      case 'Channel':
        this.closeChannel();
        break;
      case 'Spline':
        this.closeSpline();
        break;
      case 'Object':
        this.closeObject();
        break;
      default:
        break;
    }
  }

  private checkRequiredChildren(element: OpenElement): void {
    const { rule, seen } = element;
    if ((rule.required & seen) === rule.required) return;
    for (const [child, { bit }] of rule.children) {
      if (rule.required & bit && !(seen & bit)) this.fail(`<${child}> is missing`, element.line, rule.name || child);
    }
  }

  private readVersion(attributes: Record<string, string>): void {
    const text = attributes.Version;
    if (text === undefined) return;
    if (!INTEGER.test(text) || Number(text) < 1) this.fail(`Version must be a whole number from 1, not "${text}"`);
    const version = Number(text);
    if (version > FILE_VERSION) {
      this.fail(`the file is of version ${version}, newer than this program reads (up to ${FILE_VERSION}): update it`);
    }
    this.version = version;
    this.migrations = migrationSteps(version);
  }

  private readTime(a: Record<string, string>): void {
    this.time = {
      frameStart: this.number(a, 'FrameStart', DEFAULT_TIME.frameStart),
      frameEnd: this.number(a, 'FrameEnd', DEFAULT_TIME.frameEnd),
      framesPerSecond: this.number(a, 'FramesPerSecond', DEFAULT_TIME.framesPerSecond),
    };
    this.frameCurrent = this.number(a, 'FrameCurrent', this.time.frameStart);
    try {
      checkTime(this.time);
    } catch (error) {
      this.fail((error as Error).message);
    }
    const problem = frameProblem('FrameCurrent', this.frameCurrent);
    if (problem !== null) this.fail(problem);
  }

  private readRender(a: Record<string, string>): void {
    const flag = (name: string, otherwise: boolean) => (a[name] === undefined ? otherwise : this.boolean(a, name));
    this.render = {
      width: a.Width === undefined ? DEFAULT_RENDER.width : this.integer(a, 'Width'),
      height: a.Height === undefined ? DEFAULT_RENDER.height : this.integer(a, 'Height'),
      camera: a.Camera === undefined ? null : this.integer(a, 'Camera'),
      background: DEFAULT_RENDER.background,
      antialias: flag('Antialias', DEFAULT_RENDER.antialias),
      shadows: flag('Shadows', DEFAULT_RENDER.shadows),
      helpers: flag('Helpers', DEFAULT_RENDER.helpers),
    };
    this.renderLine = this.parser.line;
    const problem = renderSettingsProblem(this.render);
    if (problem !== null) this.fail(problem);
  }

  private openObject(a: Record<string, string>): void {
    if (this.objects.length >= this.maxObjects) this.fail(`the scene has more objects than the limit of ${this.maxObjects}`);
    const type = this.choice(a, 'Type', OBJECT_TYPES);
    const id = this.id(a);
    const properties: Partial<ObjectProperties> = versionDefaults(this.version, type);
    if (a.Name !== undefined) {
      const problem = nameProblem(a.Name);
      if (problem !== null) this.fail(problem);
      properties.name = a.Name;
    }
    if (a.Visible !== undefined) properties.visible = this.boolean(a, 'Visible');
    if (a.RotationMode !== undefined) properties.rotationMode = this.choice(a, 'RotationMode', ROTATION_MODES);
    // The target is checked once all objects are read: a camera may come before its locator.
    const target = a.Target === undefined ? null : this.integer(a, 'Target');
    // So is the parent: a child may come before it.
    const parent = a.Parent === undefined ? null : this.integer(a, 'Parent');
    this.object = {
      line: this.parser.line, id, type, properties, values: null, target, parent, follow: null, followLine: 0, channels: kindChannels(type).map(() => null),
    };
  }

  /** `<FollowPath Path="ID" Offset="0" Orient="1" Forward="-Z" Up="Y"/>`; what is left out has DEFAULT_FOLLOW's value. */
  private readFollowPath(a: Record<string, string>): void {
    const object = this.object!;
    const follow: FollowPath = {
      path: this.integer(a, 'Path'),
      offset: this.number(a, 'Offset', DEFAULT_FOLLOW.offset),
      orient: a.Orient === undefined ? DEFAULT_FOLLOW.orient : this.boolean(a, 'Orient'),
      forward: a.Forward === undefined ? DEFAULT_FOLLOW.forward : this.choice(a, 'Forward', FORWARD_AXES),
      up: a.Up === undefined ? DEFAULT_FOLLOW.up : this.choice(a, 'Up', UP_AXES),
    };
    // The path itself is checked once all objects are read: a follower may come before its path.
    const problem = pathPropertiesProblem(object, { follow });
    if (problem !== null) this.fail(problem);
    object.follow = follow;
    object.followLine = this.parser.line;
  }

  /** `<Spline Closed="0">` of a Path, holding its points; an open path when Closed is left out. */
  private openSpline(a: Record<string, string>): void {
    const object = this.object!;
    if (!kind(object.type).isPath) this.fail(`a ${object.type} has no <Spline>: only a Path has one`);
    const closed = a.Closed === undefined ? false : this.boolean(a, 'Closed');
    this.spline = { line: this.parser.line, closed, points: [], pointLines: [] };
  }

  /**
   * `<Point x="" y="" z="" InX="" InY="" InZ="" OutX="" OutY="" OutZ="" Handle=""/>`: a point and its handles,
   * absolute, and their type (FREE when left out; VECTOR and AUTO handles are derived again, whatever the file says).
   */
  private readPoint(a: Record<string, string>): void {
    this.spendKey();
    const spline = this.spline!;
    const vec = (x: string, y: string, z: string): Vec3 => ({ x: this.number(a, x), y: this.number(a, y), z: this.number(a, z) });
    const handle = a.Handle === undefined ? 'FREE' : this.choice(a, 'Handle', PATH_HANDLE_TYPES);
    spline.points.push({ position: vec('x', 'y', 'z'), handleIn: vec('InX', 'InY', 'InZ'), handleOut: vec('OutX', 'OutY', 'OutZ'), handle });
    spline.pointLines.push(this.parser.line);
    // Refused at the first point too many, rather than once up to maxKeys of them are read.
    if (spline.points.length > MAX_PATH_POINTS) this.fail(pathPointsProblem(spline.points)!);
  }

  private closeSpline(): void {
    const draft = this.spline!;
    const problem = pathPointsProblem(draft.points);
    if (problem !== null) {
      // A problem of one point names it by its index ("point 3: …"), at whose line it is refused; too few, at the spline's.
      const point = /^point (\d+):/.exec(problem);
      if (point !== null) this.fail(problem, draft.pointLines[Number(point[1])]!, 'Point');
      this.fail(problem, draft.line, 'Spline');
    }
    this.object!.properties.spline = new PathSpline(draft.points, draft.closed);
    this.spline = null;
  }

  /** `<ParentInverse m="…"/>`: 16 numbers, column-major, an affine matrix. */
  private readParentInverse(a: Record<string, string>): void {
    const text = a.m;
    if (text === undefined) this.fail('attribute m is missing');
    const parts = text.trim().split(/\s+/);
    if (parts.length !== 16) this.fail(`m holds ${parts.length} numbers, not the 16 of a matrix`);
    const m = parts.map((part, i) => {
      const value = parseDecimal(part);
      if (Number.isNaN(value)) this.fail(`number ${i + 1} of m, "${part.slice(0, 40)}", is not a finite number`);
      return value;
    });
    const problem = propertiesProblem({ parentInverse: m });
    if (problem !== null) this.fail(problem);
    this.object!.properties.parentInverse = m;
  }

  /** One static value of a property without an element of the seed's: `<Value Channel="LENS" Value="35"/>`. */
  private readValue(a: Record<string, string>): void {
    const object = this.object!;
    const channel = this.choice(a, 'Channel', CHANNEL_TYPES);
    if (findChannel(object.type, channel) === undefined) this.fail(`a ${object.type} has no ${channel} channel`);
    const { property, component } = CHANNEL_PROPERTY.get(channel)!;
    const element = SEED_ELEMENTS[property.name];
    if (element !== undefined) this.fail(`the static value of ${channel} belongs in <${element}>`);
    object.values ??= new Map();
    let values = object.values.get(property.name);
    if (values === undefined) {
      // The components not given keep the object's values without this element.
      values = property.read(new SceneObject(object.id, object.type, object.properties)).slice();
      object.values.set(property.name, values);
    } else if (this.seenComponents.has(channel)) {
      this.fail(`a second value of ${channel}`);
    }
    this.seenComponents.add(channel);
    values[component] = this.number(a, 'Value');
    const problem = propertiesProblem(PROPERTIES[property.name].write(values));
    if (problem !== null) this.fail(problem);
  }

  private closeObject(): void {
    const object = this.object!;
    if (kind(object.type).isPath && object.properties.spline === undefined) this.fail('a Path needs a <Spline> of its points', object.line, 'Object');
    for (const [name, values] of object.values ?? []) Object.assign(object.properties, PROPERTIES[name].write(values));
    this.seenComponents.clear();
    this.objects.push(object);
    this.object = null;
  }

  private readVector(a: Record<string, string>): void {
    const v: Vec3 = { x: this.number(a, 'x'), y: this.number(a, 'y'), z: this.number(a, 'z') };
    const holder = this.stack[this.depth - 1]!.rule.name;
    const property =
      holder === 'CurrentTransformation' ? 'translation' : holder === 'CurrentRotation' ? 'rotation' : holder === 'CurrentScale' ? 'scale' : 'pivot';
    const problem = propertiesProblem({ [property]: v });
    if (problem !== null) this.fail(problem);
    this.object!.properties[property] = v;
  }

  private readColor(a: Record<string, string>): Color {
    const color = { r: this.number(a, 'r'), g: this.number(a, 'g'), b: this.number(a, 'b') };
    const problem = colorProblem(color);
    if (problem !== null) this.fail(problem);
    return color;
  }

  private openChannel(a: Record<string, string>): void {
    const type = this.choice(a, 'Type', CHANNEL_TYPES);
    // A channel the kind lacks is checked when it closes: an older file's empty one is left out.
    const index = findChannel(this.object!.type, type) ?? -1;
    if (index >= 0 && this.object!.channels[index] !== null) this.fail(`a second ${type} channel`);
    const extrapolation = a.Extrapolation === undefined ? DEFAULT_EXTRAPOLATION : this.choice(a, 'Extrapolation', EXTRAPOLATIONS);
    this.channel = { line: this.parser.line, index, type, extrapolation, cycles: null, keys: [], keyLines: [] };
  }

  private readCycles(a: Record<string, string>): void {
    const count = (name: string) => (a[name] === undefined ? 0 : this.integer(a, name));
    this.channel!.cycles = {
      before: a.Before === undefined ? DEFAULT_CYCLES.before : this.choice(a, 'Before', CYCLE_MODES),
      after: a.After === undefined ? DEFAULT_CYCLES.after : this.choice(a, 'After', CYCLE_MODES),
      beforeCount: count('BeforeCount'),
      afterCount: count('AfterCount'),
    };
  }

  private closeChannel(): void {
    const draft = this.channel!;
    const object = this.object!;
    if (draft.index < 0) {
      if (dropsForeignChannel(this.version, draft.keys.length)) {
        this.channel = null;
        return;
      }
      this.fail(keyingProblem(object.type, draft.type) ?? `a ${object.type} has no ${draft.type} channel`, draft.line, 'Channel');
    }
    const problem = draft.keys.length > 0 ? keyingProblem(object.type, draft.type) : null;
    if (problem !== null) this.fail(problem, draft.line, 'Channel');
    try {
      object.channels[draft.index] = createChannel(draft.type, draft.keys, draft.extrapolation, draft.cycles);
    } catch (error) {
      if (!(error instanceof ChannelError)) throw error;
      // Point at the second key on the frame in question.
      const index = draft.keys.findLastIndex((k) => k.frame === error.frame);
      this.fail(error.message, index >= 0 ? draft.keyLines[index]! : draft.line, 'Keyframe');
    }
    this.channel = null;
  }

  /** Counts a key or a path's point against the most a scene may have: they cost about the same, in a file and in memory. */
  private spendKey(): void {
    if (++this.keyCount > this.maxKeys) {
      this.fail(`the scene has more than ${this.maxKeys.toLocaleString('en')} keys, the most a scene may have (a path's points count as keys)`);
    }
  }

  private openKeyframe(a: Record<string, string>): void {
    this.spendKey();
    this.keyframe = {
      id: this.id(a),
      frame: this.number(a, 'Frame'),
      value: this.number(a, 'Value'),
      handle: a.Handle === undefined ? DEFAULT_HANDLE : this.choice(a, 'Handle', HANDLE_TYPES),
      interpolation: a.Interpolation === undefined ? DEFAULT_INTERPOLATION : this.choice(a, 'Interpolation', INTERPOLATIONS),
      easing: a.Easing === undefined ? DEFAULT_EASING : this.choice(a, 'Easing', EASINGS),
      back: this.number(a, 'Back', DEFAULT_BACK),
      amplitude: this.number(a, 'Amplitude', DEFAULT_AMPLITUDE),
      period: this.number(a, 'Period', DEFAULT_PERIOD),
      inTangent: FLAT_TANGENT,
      outTangent: FLAT_TANGENT,
    };
    // Here rather than when the channel is built, to name this key's line.
    const problem = keyProblem(this.keyframe);
    if (problem !== null) this.fail(problem);
  }

  private id(a: Record<string, string>): number {
    const id = this.integer(a, 'Id');
    if (id < 1) this.fail('Id must be at least 1');
    if (!this.ids.add(id)) this.fail(`Id ${id} is used twice`);
    if (id > this.maxId) this.maxId = id;
    return id;
  }

  private number(a: Record<string, string>, name: string, fallback?: number): number {
    const text = a[name];
    if (text === undefined) {
      if (fallback === undefined) this.fail(`attribute ${name} is missing`);
      return fallback;
    }
    const n = parseDecimal(text);
    if (Number.isNaN(n)) this.fail(`${name}="${text.slice(0, 40)}" is not a finite number`);
    return n;
  }

  private integer(a: Record<string, string>, name: string): number {
    const text = a[name];
    if (text === undefined) this.fail(`attribute ${name} is missing`);
    const n = Number(text);
    if (!INTEGER.test(text) || !Number.isSafeInteger(n)) this.fail(`${name}="${text.slice(0, 40)}" is not a whole number`);
    return n;
  }

  private boolean(a: Record<string, string>, name: string): boolean {
    const text = a[name];
    if (text === '1' || text === 'true') return true;
    if (text === '0' || text === 'false') return false;
    this.fail(`${name} must be 1 or 0, not "${text}"`);
  }

  private choice<T extends string>(a: Record<string, string>, name: string, list: readonly T[]): T {
    const text = a[name];
    if (text === undefined) this.fail(`attribute ${name} is missing`);
    const index = list.indexOf(text as T);
    if (index < 0) this.fail(`unknown ${name} "${text.slice(0, 40)}" (expected ${list.join(', ')})`);
    // The list's own string, not the parser's copy: a million keys should not each keep a string alive.
    return list[index]!;
  }

  private buildScene(): Scene {
    const byId = new Map(this.objects.map((o) => [o.id, o]));
    for (const o of this.objects) {
      const problem = o.target === null ? null : targetProblem(o, o.target, byId.get(o.target));
      if (problem !== null) this.fail(problem, o.line, 'Object');
      const pathProblem = o.follow === null ? null : followTargetProblem(o, o.follow.path, byId.get(o.follow.path));
      if (pathProblem !== null) this.fail(pathProblem, o.followLine, 'FollowPath');
    }
    // The camera is checked once all objects are read: it may come after <Render>.
    const camera = this.render.camera;
    const renderCamera = camera === null ? undefined : byId.get(camera);
    if (camera !== null && (renderCamera === undefined || kind(renderCamera.type).role !== 'camera')) {
      this.fail(`the render camera ${camera} is not a camera of the scene`, this.renderLine, 'Render');
    }
    const scene = new Scene();
    try {
      scene.setRender(this.render);
      scene.setTime(this.time);
      scene.setFrameCurrent(this.frameCurrent);
      for (const o of this.objects) scene.insertObject(new SceneObject(o.id, o.type, o.properties, o.channels));
      for (const o of this.objects) if (o.target !== null) scene.setObjectProperties(o.id, { target: o.target });
      // A parent that is not there, or a loop of parents, named at the object that closes it; a loop through a path
      // (a path parented to its follower), at the <FollowPath> that closes it.
      for (const o of this.objects) if (o.parent !== null) this.relate(scene, o.id, { parent: o.parent }, o.line, 'Object');
      for (const o of this.objects) if (o.follow !== null) this.relate(scene, o.id, { follow: o.follow }, o.followLine, 'FollowPath');
      scene.reserveId(this.maxId);
    } catch (error) {
      // Every rule is checked above with its line; this only catches a rule the reader missed.
      if (error instanceof SceneError) this.fail(error.message, this.parser.line, 'AnimationPlaygroundFile');
      throw error;
    }
    return scene;
  }

  /** Gives an object a relation that the scene may refuse (a loop), the refusal named at `line`. */
  private relate(scene: Scene, id: number, properties: Partial<ObjectProperties>, line: number, element: string): void {
    try {
      scene.setObjectProperties(id, properties);
    } catch (error) {
      if (error instanceof SceneError) this.fail(error.message, line, element);
      throw error;
    }
  }
}

/** A name of the file's as a message shows it: its first 40 characters, as values are shown. */
function shortName(name: string): string {
  return name.length <= 40 ? name : `${name.slice(0, 40)}…`;
}

/**
 * A decimal number as XML writers write it, or NaN: no hex, binary or octal prefix, no Infinity, no surrounding
 * whitespace, no empty string (all of which Number() would take). Checked by character codes, not a regular
 * expression: it runs for every number of a file.
 */
function parseDecimal(text: string): number {
  const length = text.length;
  if (length === 0) return Number.NaN;
  const first = text.charCodeAt(0);
  const last = text.charCodeAt(length - 1);
  const firstOk = (first >= 0x30 && first <= 0x39) || first === 0x2d || first === 0x2b || first === 0x2e;
  const lastOk = (last >= 0x30 && last <= 0x39) || last === 0x2e;
  if (!firstOk || !lastOk) return Number.NaN;
  if (first === 0x30 && length > 1) {
    const second = text.charCodeAt(1) | 0x20;
    if (second === 0x78 || second === 0x62 || second === 0x6f) return Number.NaN; // 0x, 0b, 0o
  }
  const n = Number(text);
  return Number.isFinite(n) ? n : Number.NaN;
}

/**
 * The ids seen so far, to refuse a duplicate. A bit set for the usual dense ids (up to 2^27), a Set beyond:
 * a Set of a million numbers costs more than the rest of reading their keys.
 */
class IdSet {
  private bits = new Uint32Array(1024);
  private readonly sparse = new Set<number>();
  private static readonly DENSE_LIMIT = 1 << 27;

  /** Adds an id; false if it was there already. */
  add(id: number): boolean {
    if (id >= IdSet.DENSE_LIMIT) {
      if (this.sparse.has(id)) return false;
      this.sparse.add(id);
      return true;
    }
    const word = id >>> 5;
    if (word >= this.bits.length) {
      const grown = new Uint32Array(Math.max(this.bits.length * 2, word + 1));
      grown.set(this.bits);
      this.bits = grown;
    }
    const mask = 1 << (id & 31);
    if (this.bits[word]! & mask) return false;
    this.bits[word]! |= mask;
    return true;
  }
}

function isWhitespace(text: string): boolean {
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c !== 0x20 && c !== 0x0a && c !== 0x0d && c !== 0x09) return false;
  }
  return true;
}

const NON_ASCII = /[\u0080-\uffff]/g;

/**
 * The length of the text in UTF-8. Files are nearly all ASCII: a regular expression finds the other characters
 * several times faster than a loop over every character, and each adds its extra bytes.
 */
function utf8Length(text: string): number {
  let bytes = text.length;
  NON_ASCII.lastIndex = 0;
  for (let match = NON_ASCII.exec(text); match !== null; match = NON_ASCII.exec(text)) {
    const c = text.charCodeAt(match.index);
    if (c < 0x800) bytes += 1;
    else {
      bytes += 2;
      // A surrogate pair is four bytes: two units of one byte each counted in the length, and two more.
      if (c >= 0xd800 && c < 0xdc00 && match.index + 1 < text.length) {
        const low = text.charCodeAt(match.index + 1);
        if (low >= 0xdc00 && low < 0xe000) NON_ASCII.lastIndex++;
      }
    }
  }
  return bytes;
}
