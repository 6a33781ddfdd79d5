import { PerspectiveCamera } from 'three';
import { verticalFov } from '../core/lens.js';
import { PROPERTIES } from '../core/properties.js';

/**
 * A three.js camera with a scene camera's lens: a focal length in millimetres on the 36 mm sensor (src/core/lens.ts).
 * Its vertical field of view follows the lens and the aspect whenever the projection is updated, so a page that sets
 * `aspect` and calls updateProjectionMatrix, as three.js pages do on a resize, sees what the scene camera sees.
 */
export class LensCamera extends PerspectiveCamera {
  lens: number;

  constructor(lens = PROPERTIES.lens.defaults[0]!, near = PROPERTIES.clipStart.defaults[0]!, far = PROPERTIES.clipEnd.defaults[0]!) {
    super(verticalFov(lens, 1), 1, near, far);
    this.lens = lens;
    this.updateProjectionMatrix();
  }

  override updateProjectionMatrix(): void {
    // PerspectiveCamera's constructor projects before the lens is set: its field of view, from the lens, stands.
    if (this.lens !== undefined) this.fov = verticalFov(this.lens, this.aspect);
    super.updateProjectionMatrix();
  }

  override copy(source: LensCamera, recursive?: boolean): this {
    super.copy(source, recursive);
    this.lens = source.lens;
    return this;
  }
}
