// Neutral lighting. With a GPU: three's RoomEnvironment, prefiltered by PMREMGenerator (image
// based, what glTF materials are made for). With a software renderer (SwiftShader, llvmpipe)
// that prefiltering alone takes ~10 s and freezes the page, so a hemisphere and two directional
// lights stand in. `?lighting=room` or `?lighting=simple` overrides the choice.
import * as THREE from 'three';
import { RoomEnvironment } from 'three/addons/environments/RoomEnvironment.js';

export type Lighting = 'room' | 'simple';

function isSoftware(gl: WebGLRenderingContext | WebGL2RenderingContext): boolean {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER) ?? '');
  return /swiftshader|llvmpipe|softpipe|software/i.test(name);
}

/**
 * Whether WebGL renders in software, asked of a throwaway context: the answer decides how the
 * real one is made (multisampling doubles every frame's time there: the 67 MB sphere's first
 * frame takes SwiftShader ~3 s with it, ~1.5 s without).
 */
export function softwareRendering(): boolean {
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) return false;
  const software = isSoftware(gl);
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return software;
}

export function chooseLighting(software: boolean, requested: string | null): Lighting {
  if (requested === 'room' || requested === 'simple') return requested;
  return software ? 'simple' : 'room';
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
