// Clicks in the view (not drags) become picks of the chunk behind the object under the pointer.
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

export function watchClicks(
  canvas: HTMLCanvasElement,
  pick: (ndc: THREE.Vector2) => void,
): void {
  let down: { x: number; y: number } | null = null;
  canvas.addEventListener('pointerdown', (event) => {
    down = { x: event.clientX, y: event.clientY };
  });
  canvas.addEventListener('pointerup', (event) => {
    if (!down || event.button !== 0) return;
    const moved = Math.hypot(event.clientX - down.x, event.clientY - down.y);
    down = null;
    if (moved > 4) return;
    const rect = canvas.getBoundingClientRect();
    pick(new THREE.Vector2(((event.clientX - rect.left) / rect.width) * 2 - 1, -((event.clientY - rect.top) / rect.height) * 2 + 1));
  });
}

export function pickTag(
  ndc: THREE.Vector2,
  camera: THREE.Camera,
  root: THREE.Object3D,
): CobwebTag | null {
  const raycaster = new THREE.Raycaster();
  raycaster.setFromCamera(ndc, camera);
  for (const hit of raycaster.intersectObject(root, true)) {
    if (!(hit.object as THREE.Mesh).isMesh || !hit.object.visible) continue;
    const found = tagOf(hit.object);
    if (found) return found.tag;
  }
  return null;
}
