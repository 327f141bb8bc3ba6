// Taps and clicks in the view (not drags) become picks of the chunk behind the object under
// the pointer; a double tap frames that object.
import * as THREE from 'three';

/** What the converter stores in each glTF node's extras, surfaced by GLTFLoader as userData. */
export interface CobwebTag {
  chunk: number;
  id: number;
}

export function tagOf(object: THREE.Object3D | null): { object: THREE.Object3D; tag: CobwebTag } | null {
  for (let o = object; o; o = o.parent) {
    const tag: unknown = (o.userData as { cobweb?: unknown }).cobweb;
    if (tag && typeof tag === 'object' && typeof (tag as CobwebTag).chunk === 'number') return { object: o, tag: tag as CobwebTag };
  }
  return null;
}

/** How far a pointer may move and still tap (a finger wobbles more than a mouse). */
const SLOP: Record<string, number> = { mouse: 4, pen: 6, touch: 12 };
/** A second tap this soon and this close to the first is a double tap. */
const DOUBLE_TAP_MS = 400;
const DOUBLE_TAP_PX = 32;

export interface TapHandlers {
  tap: (ndc: THREE.Vector2) => void;
  doubleTap: (ndc: THREE.Vector2) => void;
}

/** Taps and clicks (not drags, not two-finger gestures) in the view, as normalised coordinates. */
export function watchTaps(canvas: HTMLCanvasElement, handlers: TapHandlers): void {
  const down = new Map<number, { x: number; y: number }>();
  let gesture = false;
  let last: { time: number; x: number; y: number } | null = null;
  canvas.addEventListener('pointerdown', (event) => {
    if (down.size === 0) gesture = false;
    down.set(event.pointerId, { x: event.clientX, y: event.clientY });
    // A second finger makes it a pinch or a pan: no finger of it taps.
    if (down.size > 1) gesture = true;
  });
  canvas.addEventListener('pointercancel', (event) => {
    down.delete(event.pointerId);
    gesture = true;
  });
  canvas.addEventListener('pointerup', (event) => {
    const start = down.get(event.pointerId);
    down.delete(event.pointerId);
    if (!start || gesture || event.button !== 0) return;
    const { clientX: x, clientY: y } = event;
    if (Math.hypot(x - start.x, y - start.y) > (SLOP[event.pointerType] ?? 4)) return;
    const rect = canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2(((x - rect.left) / rect.width) * 2 - 1, -((y - rect.top) / rect.height) * 2 + 1);
    const double = last !== null && event.timeStamp - last.time < DOUBLE_TAP_MS && Math.hypot(x - last.x, y - last.y) < DOUBLE_TAP_PX;
    last = double ? null : { time: event.timeStamp, x, y };
    if (double) handlers.doubleTap(ndc);
    else handlers.tap(ndc);
  });
}

export function pickTag(
  ndc: THREE.Vector2,
  camera: THREE.Camera,
  root: THREE.Object3D,
): CobwebTag | null {
  const raycaster = new THREE.Raycaster();
  raycaster.setFromCamera(ndc, camera);
  // A mesh with a BVH (bvh.ts) reports only its nearest hit: all picking needs.
  raycaster.firstHitOnly = true;
  for (const hit of raycaster.intersectObject(root, true)) {
    if (!(hit.object as THREE.Mesh).isMesh || !hit.object.visible) continue;
    const found = tagOf(hit.object);
    if (found) return found.tag;
  }
  return null;
}
