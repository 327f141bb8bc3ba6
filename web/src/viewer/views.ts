// The standard views and the two projections. Directions are in the view's space (glTF: Y up,
// the model's front towards +Z, as the converter turns trueSpace's Z-up world), from the target
// to the camera; the keys follow Blender's numpad (1 front, 3 right, 7 top, 5 the projection),
// with Shift (or Ctrl, where the browser lets it through) for the opposite side.
import * as THREE from 'three';
import type { Bounds } from './framing';

export const STANDARD_VIEWS = ['front', 'back', 'right', 'left', 'top', 'bottom'] as const;
export type StandardView = (typeof STANDARD_VIEWS)[number];
export type Projection = 'perspective' | 'orthographic';

/** Off the pole by this much, so that OrbitControls knows which way is up on a top or bottom view. */
const POLE = 1e-4;

export const VIEW_DIRECTIONS: Record<StandardView, THREE.Vector3> = {
  front: new THREE.Vector3(0, 0, 1),
  back: new THREE.Vector3(0, 0, -1),
  right: new THREE.Vector3(1, 0, 0),
  left: new THREE.Vector3(-1, 0, 0),
  // Seen from above with the front at the bottom of the screen, from below with it at the top.
  top: new THREE.Vector3(0, 1, POLE).normalize(),
  bottom: new THREE.Vector3(0, -1, POLE).normalize(),
};

/** The view a key (KeyboardEvent.code) asks for, or 'toggle' for the projection; null for other keys. */
export function viewForKey(code: string, opposite: boolean): StandardView | 'toggle' | null {
  const digit = /^(?:Digit|Numpad)([0-9])$/.exec(code)?.[1];
  switch (digit) {
    case '1': return opposite ? 'back' : 'front';
    case '3': return opposite ? 'left' : 'right';
    case '7': return opposite ? 'bottom' : 'top';
    case '5': return 'toggle';
    default: return null;
  }
}

/** The keys, as the toolbar's tooltips say them. */
export const VIEW_KEYS: Record<StandardView, string> = {
  front: '1', back: 'Shift+1', right: '3', left: 'Shift+3', top: '7', bottom: 'Shift+7',
};

/** Half the height an orthographic camera must show for `bounds` to fit at `aspect`, with a margin. */
export function orthoHalfHeight(bounds: Bounds, aspect: number): number {
  return bounds.radius * 1.1 * Math.max(1, 1 / Math.max(aspect, 1e-6));
}

/** Sets the orthographic frustum to `halfHeight` at `aspect` (zoom 1). */
export function setOrthoFrustum(camera: THREE.OrthographicCamera, halfHeight: number, aspect: number): void {
  camera.top = halfHeight;
  camera.bottom = -halfHeight;
  camera.left = -halfHeight * aspect;
  camera.right = halfHeight * aspect;
  camera.updateProjectionMatrix();
}

/** The half height the perspective camera shows at its target: what the other projection keeps. */
export function visibleHalfHeight(camera: THREE.PerspectiveCamera, distance: number): number {
  return distance * Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2);
}
