import type { SceneObject } from '../core/SceneObject.js';
import type { ObjectType } from '../core/types.js';
import type { EditorSession } from '../editor/EditorSession.js';
import { type PosedScene, SceneRenderer } from '../three/SceneRenderer.js';
import { MotionPathView } from './MotionPathView.js';
import { ObjectView } from './ObjectView.js';

/**
 * The session's scene as the editor draws it: in the pose the editor shows (at the current frame, with the changes
 * not keyed yet), and, among the helpers, with the selection marked and the motion paths. The viewport is one; an
 * export draws with another of its own, so that a picture never changes what the viewport shows.
 */
export class SessionScene extends SceneRenderer<ObjectView> {
  private readonly motionPaths = new MotionPathView();

  constructor(
    protected readonly session: EditorSession,
    helpers: boolean,
  ) {
    super(shownPose(session), helpers);
    this.motionPaths.group.visible = helpers;
    this.scene3d.add(this.motionPaths.group);
  }

  override pose(frame: number): void {
    super.pose(frame);
    if (this.helpers) this.motionPaths.update(this.session.motionPaths.paths(), frame);
  }

  override dispose(): void {
    this.motionPaths.dispose();
    super.dispose();
  }

  protected override createNode(id: number, type: ObjectType): ObjectView {
    return new ObjectView(id, type);
  }

  protected override updateNode(view: ObjectView, object: SceneObject): void {
    view.updateProperties(object, this.helpers && this.session.selection.has(object.id));
  }
}

/** The session's scene, posed as the editor shows it: whatever scene and evaluator the session has open. */
function shownPose(session: EditorSession): PosedScene {
  return {
    get scene() {
      return session.scene;
    },
    get evaluator() {
      return session.evaluator;
    },
    evaluate(frame, values) {
      session.evaluator.evaluate(frame, values);
      if (frame === session.frame) session.applyOverrides(values);
    },
  };
}
