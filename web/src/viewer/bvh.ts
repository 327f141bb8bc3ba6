// Picking on big models: a bounding volume hierarchy (three-mesh-bvh) per big mesh, built in a
// worker of its own after the model's first frame, so a click on a million triangles is a few
// tree steps instead of a test of every triangle, and the build never holds up the main thread.
import * as THREE from 'three';
import { acceleratedRaycast, MeshBVH } from 'three-mesh-bvh';
import { GenerateMeshBVHWorker } from 'three-mesh-bvh/worker';

/** Below this, three.js's own raycast is quick enough (and a worker round trip is not). */
export const BVH_MIN_TRIANGLES = 20_000;

export type PickingState = 'plain' | 'building' | 'bvh';

/** The big meshes a BVH can serve: indexed float positions, no morph targets (the BVH would not
 *  follow them), and not interleaved (the worker takes plain arrays). */
function candidates(root: THREE.Object3D): THREE.Mesh[] {
  const found: THREE.Mesh[] = [];
  root.traverse((object) => {
    const mesh = object as THREE.Mesh;
    if (!mesh.isMesh || mesh.geometry.boundsTree) return;
    const { index } = mesh.geometry;
    const position = mesh.geometry.getAttribute('position');
    if (!index || !(position instanceof THREE.BufferAttribute) || !(position.array instanceof Float32Array)) return;
    if (!(index instanceof THREE.BufferAttribute) || mesh.geometry.morphAttributes.position) return;
    if (index.count / 3 >= BVH_MIN_TRIANGLES) found.push(mesh);
  });
  return found;
}

/** Elements copied per task. */
const COPY_SLICE = 1 << 21;

async function copied<T extends Float32Array | Uint32Array | Uint16Array>(array: T): Promise<T> {
  const copy = new (array.constructor as new (length: number) => T)(array.length);
  for (let at = 0; at < array.length; at += COPY_SLICE) {
    if (at > 0) await new Promise((resolve) => setTimeout(resolve));
    copy.set(array.subarray(at, at + COPY_SLICE), at);
  }
  return copy;
}

/**
 * Builds the BVHs of `root`'s big meshes; `current` says whether the model is still on screen.
 * Resolves with the state picking is in afterwards.
 */
export async function buildPickingIndex(root: THREE.Object3D, current: () => boolean): Promise<PickingState> {
  const meshes = candidates(root);
  if (meshes.length === 0) return 'plain';
  const worker = new GenerateMeshBVHWorker();
  try {
    for (const mesh of meshes) {
      if (!current()) return 'plain';
      const geometry = mesh.geometry;
      // The worker takes the arrays' buffers away while it works; ours are views into the GLB
      // that every attribute shares, so it gets copies, made in slices (ten million triangles'
      // arrays in one go blocked the page for over 100 ms).
      const copy = new THREE.BufferGeometry();
      copy.setAttribute('position', new THREE.BufferAttribute(await copied(geometry.getAttribute('position').array as Float32Array), 3));
      copy.setIndex(new THREE.BufferAttribute(await copied(geometry.index!.array as Uint32Array | Uint16Array), 1));
      if (!current()) return 'plain';
      // Indirect: the BVH orders its own list of triangles and leaves the index (on the GPU) as it is.
      const built = await worker.generate(copy, { indirect: true });
      if (!current()) return 'plain';
      geometry.boundsTree = MeshBVH.deserialize(MeshBVH.serialize(built, { cloneBuffers: false }), geometry, { setIndex: false });
      mesh.raycast = acceleratedRaycast;
    }
    return 'bvh';
  } finally {
    worker.dispose();
  }
}
