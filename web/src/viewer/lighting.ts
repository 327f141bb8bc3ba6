// Neutral lighting. With a GPU: three's RoomEnvironment, prefiltered by PMREMGenerator (image
// based, what glTF materials are made for). With a software renderer (SwiftShader, llvmpipe)
// that prefiltering alone takes ~10 s and freezes the page, so a hemisphere and two directional
// lights stand in. `?lighting=room` or `?lighting=simple` overrides the choice.
import * as THREE from 'three';
import { RoomEnvironment } from 'three/addons/environments/RoomEnvironment.js';

export type Lighting = 'room' | 'simple';

export function isSoftwareRenderer(renderer: THREE.WebGLRenderer): boolean {
  const gl = renderer.getContext();
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER) ?? '');
  return /swiftshader|llvmpipe|softpipe|software/i.test(name);
}

export function chooseLighting(renderer: THREE.WebGLRenderer, requested: string | null): Lighting {
  if (requested === 'room' || requested === 'simple') return requested;
  return isSoftwareRenderer(renderer) ? 'simple' : 'room';
}

/** The room environment as a prefiltered texture (for `scene.environment` and backgrounds). */
export function roomEnvironment(renderer: THREE.WebGLRenderer): THREE.Texture {
  const pmrem = new THREE.PMREMGenerator(renderer);
  const texture = pmrem.fromScene(new RoomEnvironment(), 0.04).texture;
  pmrem.dispose();
  return texture;
}

/** Lights that follow the camera, so the side facing the viewer is always lit. */
export function simpleLights(): THREE.Group {
  const rig = new THREE.Group();
  rig.name = 'simple lighting';
  rig.add(new THREE.HemisphereLight(0xffffff, 0x8a8f99, 1.6));
  const key = new THREE.DirectionalLight(0xffffff, 2.2);
  key.position.set(0.5, 1, 0.8);
  const fill = new THREE.DirectionalLight(0xffffff, 0.8);
  fill.position.set(-1, 0.3, -0.6);
  rig.add(key, fill);
  return rig;
}
