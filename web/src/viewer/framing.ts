// Puts the camera where the whole model is in view, and sizes the grid and axes to it.
import * as THREE from 'three';

export interface Bounds {
  center: THREE.Vector3;
  radius: number;
  min: THREE.Vector3;
}

export function boundsOf(object: THREE.Object3D | null): Bounds {
  const box = new THREE.Box3();
  // Small models get the exact box (morph targets widen the geometry's own box); big ones use
  // the boxes glTF accessors carry, as a pass over every vertex is a long main-thread task.
  if (object) box.setFromObject(object, vertexCount(object) < 200_000);
  if (box.isEmpty() || !Number.isFinite(box.min.x) || !Number.isFinite(box.max.x)) {
    return { center: new THREE.Vector3(), radius: 1, min: new THREE.Vector3(-1, 0, -1) };
  }
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  return { center: sphere.center, radius: Math.max(sphere.radius, 1e-3), min: box.min.clone() };
}

/** A three-quarter view from the front, right and above reads shapes best. */
export const THREE_QUARTER = new THREE.Vector3(0.6, 0.45, 1).normalize();

/** Puts `camera` where `bounds` fills the view, looking along -`direction` (a unit vector from the target). */
export function frameCamera(camera: THREE.PerspectiveCamera, target: THREE.Vector3, bounds: Bounds, direction = THREE_QUARTER): void {
  const fov = THREE.MathUtils.degToRad(camera.fov);
  const fit = Math.min(fov, 2 * Math.atan(Math.tan(fov / 2) * camera.aspect));
  const distance = (bounds.radius / Math.sin(fit / 2)) * 1.1;
  camera.position.copy(bounds.center).addScaledVector(direction, distance);
  camera.near = Math.max(distance / 1000, bounds.radius / 1000);
  camera.far = distance + bounds.radius * 20;
  camera.updateProjectionMatrix();
  target.copy(bounds.center);
  camera.lookAt(target);
}

/** A grid one "nice" size (1, 2 or 5 × 10^n) larger than the model, on the floor under it. */
export function gridFor(bounds: Bounds): { size: number; divisions: number } {
  const span = bounds.radius * 4;
  const power = 10 ** Math.floor(Math.log10(span));
  const size = [1, 2, 5, 10].map((m) => m * power).find((s) => s >= span) ?? span;
  return { size, divisions: 20 };
}

function vertexCount(object: THREE.Object3D): number {
  let count = 0;
  object.traverse((o) => {
    const mesh = o as Partial<THREE.Mesh>;
    count += mesh.geometry?.getAttribute('position')?.count ?? 0;
  });
  return count;
}
