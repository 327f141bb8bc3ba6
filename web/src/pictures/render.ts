// Our own picture of a model that has no BitM thumbnail: its GLB drawn once, small, by one
// offscreen renderer in the pictures worker, then freed. The first failure (no WebGL there)
// ends the attempts: those cards stay without a picture.
import * as THREE from 'three';
import { disposeObject } from '../viewer/dispose';
import { boundsOf, frameCamera } from '../viewer/framing';
import { parseGlb } from '../viewer/glb';

const SIZE = 96;
/** The background of every BitM thumbnail in the corpus (191, 191, 191). */
const THUMBNAIL_GREY = 0xbfbfbf;
let renderer: THREE.WebGLRenderer | null = null;
let canvas: OffscreenCanvas | null = null;
let unavailable = false;

function rendererFor(): THREE.WebGLRenderer | null {
  if (renderer || unavailable) return renderer;
  try {
    canvas = new OffscreenCanvas(SIZE, SIZE);
    renderer = new THREE.WebGLRenderer({ canvas, antialias: true, alpha: true, preserveDrawingBuffer: true });
    renderer.setSize(SIZE, SIZE, false);
    // trueSpace's thumbnails are drawn on its grey: ours on the same, so that a gallery's cards
    // look alike whichever had a BitM.
    renderer.setClearColor(THUMBNAIL_GREY, 1);
  } catch {
    unavailable = true;
    renderer = null;
  }
  return renderer;
}

export async function renderPicture(glb: ArrayBuffer): Promise<Blob | null> {
  const gl = rendererFor();
  if (!gl || !canvas) return null;
  const gltf = await parseGlb(glb);
  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x444455, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(1, 2, 3);
  scene.add(sun, gltf.scene);
  const camera = new THREE.PerspectiveCamera(40, 1);
  frameCamera(camera, new THREE.Vector3(), boundsOf(gltf.scene));
  sun.position.copy(camera.position);
  try {
    gl.render(scene, camera);
    return await canvas.convertToBlob({ type: 'image/png' });
  } finally {
    disposeObject(gltf.scene);
  }
}
