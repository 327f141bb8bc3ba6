// The 3D view: a three.js renderer over one model at a time, lit by a neutral room
// environment, rendered on demand (every frame only while an animation plays).
import * as THREE from 'three';
import type { GLTF } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { disposeObject } from './dispose';
import { parseGlb } from './glb';
import { StagedUploads } from './upload';
import { chooseLighting, roomEnvironment, simpleLights, softwareRendering, type Lighting } from './lighting';
import { boundsOf, frameCamera, gridFor, THREE_QUARTER, type Bounds } from './framing';
import { orthoHalfHeight, setOrthoFrustum, visibleHalfHeight, VIEW_DIRECTIONS, type Projection, type StandardView } from './views';
import { pickTag, tagOf, watchTaps } from './picking';
import { buildPickingIndex } from './bvh';

export const BACKGROUNDS = ['theme', 'light', 'dark', 'environment'] as const;
/** `environment` only means something with the room lighting. */
export function backgroundsFor(lighting: Lighting): readonly Background[] {
  return lighting === 'room' ? BACKGROUNDS : BACKGROUNDS.filter((b) => b !== 'environment');
}
export type Background = (typeof BACKGROUNDS)[number];

export interface ViewerOptions {
  /** `room` or `simple`; null: room with a GPU, simple with a software renderer. */
  lighting?: string | null;
  /** Multisampling; null: on with a GPU, off with a software renderer. */
  antialias?: boolean | null;
  /** false: three.js uploads geometry in the first frame, as it does by itself (for comparison). */
  stagedUploads?: boolean;
  /** false: picking tests every triangle, as three.js does by itself (for comparison). */
  bvh?: boolean;
}

export interface SceneCounts {
  vertices: number;
  triangles: number;
  materials: number;
  animations: number;
}

/** A rectangle of the view in CSS pixels from its top left corner. */
export interface ViewArea {
  left: number;
  top: number;
  width: number;
  height: number;
}

export class Viewer {
  readonly canvas: HTMLCanvasElement;
  private readonly renderer: THREE.WebGLRenderer;
  private readonly scene = new THREE.Scene();
  private readonly perspective = new THREE.PerspectiveCamera(45, 1, 0.01, 1000);
  private readonly orthographic = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.01, 1000);
  /** The camera in use: one of the two above. */
  private camera: THREE.PerspectiveCamera | THREE.OrthographicCamera = this.perspective;
  /** The lights the camera carries with the simple lighting (they move to the other camera with it). */
  private cameraLights: THREE.Object3D | null = null;
  /** The standard view last chosen, until the user orbits away from it. */
  private view: StandardView | null = null;
  private readonly controls: OrbitControls;
  private readonly environment: THREE.Texture | null = null;
  readonly lighting: Lighting;
  private readonly helpers = new THREE.Group();
  private model: THREE.Object3D | null = null;
  private bounds: Bounds = boundsOf(null);
  private mixer: THREE.AnimationMixer | null = null;
  private readonly timer = new THREE.Timer();
  private highlight: THREE.BoxHelper | null = null;
  private wireframe = false;
  private background: Background = 'theme';
  private playing = false;
  private frameQueued = false;
  /** Set by show(): the next render is the model's first frame (marked for the benchmark). */
  private firstFrame = false;
  private generation = 0;
  /** Replaced objects, freed after the next frame: by then their successors hold the shader
   *  programs they share (freeing first would drop a program only to link it again). */
  private retired: THREE.Object3D[] = [];
  /** Null with `?upload=plain`: three.js uploads everything in the first frame (for comparison). */
  private readonly uploads: StagedUploads | null;
  /** The part of the view a panel over it leaves in sight (null: all of it). */
  private uncovered: ViewArea | null = null;
  /** Called with the chunk index of a tapped object, or null for a tap on nothing. */
  onPick: (chunk: number | null) => void = () => {};

  constructor(private readonly container: HTMLElement, private readonly options: ViewerOptions = {}) {
    const software = softwareRendering();
    this.renderer = new THREE.WebGLRenderer({ antialias: options.antialias ?? !software, alpha: false });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.toneMapping = THREE.NeutralToneMapping;
    // Checking shader errors waits for each compile on the main thread; only worth it in dev.
    this.renderer.debug.checkShaderErrors = import.meta.env.DEV;
    this.canvas = this.renderer.domElement;
    this.uploads = options.stagedUploads !== false ? new StagedUploads(this.renderer.getContext() as WebGL2RenderingContext) : null;
    this.canvas.setAttribute('aria-label', '3D view of the model');
    container.prepend(this.canvas);

    this.lighting = chooseLighting(software, options.lighting ?? null);
    if (this.lighting === 'room') {
      this.environment = roomEnvironment(this.renderer);
      this.scene.environment = this.environment;
    } else {
      // The camera carries the lights; the camera must be in the scene for them to count.
      this.cameraLights = simpleLights();
      this.camera.add(this.cameraLights);
      this.scene.add(this.camera);
    }
    this.canvas.dataset.lighting = this.lighting;
    this.canvas.dataset.projection = 'perspective';
    this.canvas.dataset.antialias = String(this.renderer.getContext().getContextAttributes()?.antialias ?? false);

    this.controls = new OrbitControls(this.camera, this.canvas);
    // One finger orbits, two pan and pinch; OrbitControls also sets touch-action: none, so the
    // page neither scrolls nor zooms under a gesture on the view.
    this.controls.touches = { ONE: THREE.TOUCH.ROTATE, TWO: THREE.TOUCH.DOLLY_PAN };
    this.controls.addEventListener('change', () => this.requestRender());
    this.controls.addEventListener('start', () => {
      this.view = null;
      this.canvas.dataset.view = '';
    });
    this.scene.add(this.helpers);
    this.camera.position.set(3, 2, 5);

    const pick = (ndc: THREE.Vector2) => {
      if (!this.model) return null;
      // Measured for the picking benchmark (e2e/bench/picking.mjs).
      const start = performance.now();
      const chunk = pickTag(ndc, this.camera, this.model)?.chunk ?? null;
      performance.measure('cobweb:pick', { start, end: performance.now() });
      return chunk;
    };
    watchTaps(this.canvas, {
      tap: (ndc) => {
        if (this.model) this.onPick(pick(ndc));
      },
      doubleTap: (ndc) => {
        if (!this.model) return;
        const chunk = pick(ndc);
        this.onPick(chunk);
        this.frame(chunk);
      },
    });
    new ResizeObserver(() => this.resize()).observe(container);
    window.matchMedia('(prefers-color-scheme: dark)').addEventListener('change', () => this.applyBackground());
    this.resize();
    this.rebuildHelpers();
    this.applyBackground();
  }

  /** Replaces the model with the one in `glb`; the old one's GPU resources are freed. Resolves
   *  with null, leaving the view as it was, when `signal` is aborted or a newer show() began. */
  async show(glb: ArrayBuffer, signal?: AbortSignal): Promise<SceneCounts | null> {
    const generation = ++this.generation;
    const stale = () => generation !== this.generation || Boolean(signal?.aborted);
    const gltf: GLTF = await parseGlb(glb);
    // A file of lights or unknown chunks alone converts to a glTF without a scene.
    gltf.scene ??= new THREE.Group();
    performance.mark('cobweb:gltf-parsed');
    // Compile the shaders without blocking (KHR_parallel_shader_compile) before the first frame.
    if (this.renderer.extensions.has('KHR_parallel_shader_compile')) {
      await this.renderer.compileAsync(gltf.scene, this.camera, this.scene).catch(() => undefined);
    }
    // The geometry goes to the GPU in short tasks now, not in one long one inside the first frame.
    await this.uploads?.stage(gltf.scene, () => !stale());
    performance.mark('cobweb:staged');
    if (stale()) {
      this.uploads?.release(gltf.scene);
      disposeObject(gltf.scene);
      return null;
    }
    this.clear(true);
    this.model = gltf.scene;
    this.scene.add(gltf.scene);
    this.applyWireframe();
    if (gltf.animations.length > 0) {
      this.mixer = new THREE.AnimationMixer(gltf.scene);
      for (const clip of gltf.animations) this.mixer.clipAction(clip).play();
    }
    this.bounds = boundsOf(this.model);
    this.rebuildHelpers();
    this.firstFrame = true;
    this.frame();
    if (this.options.bvh !== false) this.indexForPicking(gltf.scene, generation);
    else this.canvas.dataset.picking = 'plain';
    return countsOf(gltf);
  }

  /** After the first frame, the big meshes get their BVHs (in a worker); until then, and if that
   *  fails, picking tests every triangle as three.js does by itself. */
  private indexForPicking(scene: THREE.Object3D, generation: number): void {
    const current = () => generation === this.generation && this.model === scene;
    this.canvas.dataset.picking = 'plain';
    requestAnimationFrame(() => setTimeout(() => {
      if (!current()) return;
      this.canvas.dataset.picking = 'building';
      buildPickingIndex(scene, current).then(
        (state) => {
          if (current()) this.canvas.dataset.picking = state;
        },
        (thrown: unknown) => {
          if (!current()) return;
          this.canvas.dataset.picking = 'plain';
          this.canvas.dataset.pickingError = thrown instanceof Error ? thrown.message : String(thrown);
        },
      );
    }));
  }

  /** Takes the model off screen and frees it (`replacing`: after the next model's first frame). */
  clear(replacing = false): void {
    this.select(null);
    this.mixer?.stopAllAction();
    this.mixer = null;
    this.playing = false;
    if (this.model) {
      this.scene.remove(this.model);
      this.retired.push(this.model);
      this.model = null;
      if (!replacing) this.freeRetired();
    }
    this.requestRender();
  }

  private freeRetired(batch = this.retired.splice(0)): void {
    if (batch.length === 0) return;
    for (const object of batch) disposeObject(object);
    this.renderer.renderLists.dispose();
  }

  get hasAnimation(): boolean {
    return this.mixer !== null;
  }

  /** Puts the whole model in view, or the object made from chunk `chunk` if there is one. */
  frame(chunk: number | null = null): void {
    const object = chunk === null ? null : this.objectOf(chunk);
    const bounds = object ? boundsOf(object) : this.bounds;
    // The perspective camera is framed in either projection; the orthographic one then takes its
    // place and direction and sizes its frustum to the same bounds.
    frameCamera(this.perspective, this.controls.target, bounds, this.view ? VIEW_DIRECTIONS[this.view] : THREE_QUARTER);
    if (object) {
      // Close to one object, the rest of the model must still be in front of the far plane.
      this.perspective.far = Math.max(this.perspective.far, this.perspective.position.distanceTo(this.bounds.center) + this.bounds.radius * 20);
      this.perspective.updateProjectionMatrix();
    }
    if (this.camera === this.orthographic) {
      this.followPerspective();
      setOrthoFrustum(this.orthographic, orthoHalfHeight(bounds, this.perspective.aspect), this.perspective.aspect);
    }
    this.controls.update();
    this.requestRender();
  }

  get projection(): Projection {
    return this.camera === this.orthographic ? 'orthographic' : 'perspective';
  }

  /** Switches the projection, keeping what is in view: the target, the direction and the size of the model on screen. */
  setProjection(projection: Projection): void {
    if (projection === this.projection) return;
    const target = this.controls.target;
    if (projection === 'orthographic') {
      const halfHeight = visibleHalfHeight(this.perspective, this.perspective.position.distanceTo(target));
      this.followPerspective();
      setOrthoFrustum(this.orthographic, halfHeight, this.perspective.aspect);
      this.useCamera(this.orthographic);
    } else {
      const halfHeight = this.orthographic.top / this.orthographic.zoom;
      const distance = halfHeight / Math.tan(THREE.MathUtils.degToRad(this.perspective.fov) / 2);
      const direction = this.orthographic.position.clone().sub(target).normalize();
      this.perspective.position.copy(target).addScaledVector(direction, distance);
      this.perspective.near = Math.max(distance / 1000, this.bounds.radius / 1000);
      this.perspective.far = distance + this.bounds.radius * 20;
      this.perspective.updateProjectionMatrix();
      this.useCamera(this.perspective);
    }
    this.controls.update();
    this.requestRender();
  }

  /** Looks at the target from a standard side, at the same distance (the zoom stays). */
  setView(view: StandardView): void {
    this.view = view;
    this.canvas.dataset.view = view;
    const target = this.controls.target;
    const distance = this.camera.position.distanceTo(target);
    this.camera.position.copy(target).addScaledVector(VIEW_DIRECTIONS[view], distance);
    this.camera.lookAt(target);
    this.controls.update();
    this.requestRender();
  }

  /** The orthographic camera where the perspective one is (zoom 1). */
  private followPerspective(): void {
    const ortho = this.orthographic;
    ortho.position.copy(this.perspective.position);
    ortho.quaternion.copy(this.perspective.quaternion);
    // Orthographic depth does not shrink with distance: the whole model from in front of it to behind.
    ortho.near = 0;
    ortho.far = this.perspective.far;
    ortho.zoom = 1;
  }

  private useCamera(camera: THREE.PerspectiveCamera | THREE.OrthographicCamera): void {
    if (this.cameraLights) {
      this.scene.remove(this.camera);
      camera.add(this.cameraLights);
      this.scene.add(camera);
    }
    this.camera = camera;
    this.controls.object = camera;
    this.canvas.dataset.projection = this.projection;
  }

  /** Where the camera is, the point it orbits and its distance to it (a copy: read only). */
  get orbit(): {
    distance: number; position: [number, number, number]; target: [number, number, number];
    projection: Projection; view: StandardView | null; zoom: number; halfHeight: number;
  } {
    const { position } = this.camera;
    const target = this.controls.target;
    const distance = position.distanceTo(target);
    const halfHeight = this.camera === this.orthographic
      ? this.orthographic.top / this.orthographic.zoom
      : visibleHalfHeight(this.perspective, distance);
    return {
      distance, position: position.toArray(), target: target.toArray(),
      projection: this.projection, view: this.view, zoom: this.camera.zoom, halfHeight,
    };
  }

  setWireframe(on: boolean): void {
    this.wireframe = on;
    this.applyWireframe();
    this.requestRender();
  }

  setGrid(on: boolean): void {
    this.helpers.visible = on;
    this.requestRender();
  }

  setBackground(background: Background): void {
    this.background = background;
    this.applyBackground();
  }

  setPlaying(on: boolean): void {
    this.playing = on && this.mixer !== null;
    this.timer.update();
    this.requestRender();
  }

  /** Outlines the object made from chunk `chunk` (a PolH or Grou), if there is one. */
  select(chunk: number | null): void {
    if (this.highlight) {
      this.scene.remove(this.highlight);
      this.highlight.geometry.dispose();
      (this.highlight.material as THREE.Material).dispose();
      this.highlight = null;
    }
    if (chunk !== null) {
      const target = this.objectOf(chunk);
      if (target) {
        this.highlight = new THREE.BoxHelper(target, 0xffb020);
        (this.highlight.material as THREE.LineBasicMaterial).depthTest = false;
        this.highlight.renderOrder = 10;
        this.scene.add(this.highlight);
      }
    }
    this.requestRender();
  }

  private objectOf(chunk: number): THREE.Object3D | null {
    let target: THREE.Object3D | null = null;
    this.model?.traverse((object) => {
      if (!target && (object.userData as { cobweb?: { chunk?: number } }).cobweb?.chunk === chunk) target = object;
    });
    return target;
  }

  /** Chunk indices that have an object in the scene (for the tree to mark them). */
  taggedChunks(): Set<number> {
    const chunks = new Set<number>();
    this.model?.traverse((object) => {
      const found = tagOf(object);
      if (found && found.object === object) chunks.add(found.tag.chunk);
    });
    return chunks;
  }

  /** A PNG of the current view. */
  screenshot(): Promise<Blob> {
    this.renderNow();
    return new Promise((resolve, reject) => {
      this.canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('the view could not be captured'))), 'image/png');
    });
  }

  requestRender(): void {
    if (this.frameQueued) return;
    this.frameQueued = true;
    requestAnimationFrame(() => {
      this.frameQueued = false;
      if (this.playing && this.mixer) {
        this.timer.update();
        this.mixer.update(this.timer.getDelta());
        this.requestRender();
      }
      this.renderNow();
    });
  }

  private renderNow(): void {
    this.highlight?.update();
    this.renderer.render(this.scene, this.camera);
    if (this.firstFrame) {
      this.firstFrame = false;
      performance.mark('cobweb:first-frame');
      if (this.model) this.uploads?.release(this.model);
    }
    if (this.retired.length > 0) {
      const batch = this.retired.splice(0);
      setTimeout(() => this.freeRetired(batch));
    }
  }

  /**
   * Draws the view's picture fitted and centred in `area`, the part of the view that a panel
   * over it (a phone's drawer) leaves in sight, so that the model is not framed under the
   * panel; null: in the whole view again.
   */
  setUncovered(area: ViewArea | null): void {
    this.uncovered = area;
    this.canvas.dataset.uncovered = area ? [area.left, area.top, area.width, area.height].map(Math.round).join(' ') : '';
    this.applyViewOffset();
    this.requestRender();
  }

  private resize(): void {
    const width = Math.max(1, this.container.clientWidth);
    const height = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(width, height, true);
    this.perspective.aspect = width / height;
    this.perspective.updateProjectionMatrix();
    setOrthoFrustum(this.orthographic, this.orthographic.top, width / height);
    this.applyViewOffset();
    this.requestRender();
  }

  private applyViewOffset(): void {
    const width = Math.max(1, this.container.clientWidth);
    const height = Math.max(1, this.container.clientHeight);
    const area = this.uncovered;
    const scale = area ? Math.min(1, area.width / width, area.height / height) : 1;
    // OrbitControls turns a finger's pixels into the whole view's: in the smaller picture the
    // model would trail the fingers by `scale`.
    this.controls.panSpeed = 1 / scale;
    for (const camera of [this.perspective, this.orthographic]) {
      if (!area) {
        camera.clearViewOffset();
        continue;
      }
      // The whole view's picture, scaled down to fit the area, is a window's worth of a larger
      // picture whose centre lies at the area's centre: three.js's view offset draws that
      // window. Picking unprojects through the same matrix, so taps still hit what they show.
      const [full, fullHeight] = [width * scale, height * scale];
      camera.setViewOffset(full, fullHeight, full / 2 - (area.left + area.width / 2), fullHeight / 2 - (area.top + area.height / 2), width, height);
    }
  }

  private applyWireframe(): void {
    this.model?.traverse((object) => {
      const material = (object as Partial<THREE.Mesh>).material;
      for (const m of Array.isArray(material) ? material : material ? [material] : []) {
        if ('wireframe' in m) (m as THREE.MeshStandardMaterial).wireframe = this.wireframe;
      }
    });
  }

  private applyBackground(): void {
    const dark = window.matchMedia('(prefers-color-scheme: dark)').matches;
    const colours: Record<Exclude<Background, 'environment'>, string> = {
      theme: dark ? '#20242c' : '#e9ecf1',
      light: '#ffffff',
      dark: '#0b0d10',
    };
    if (this.background === 'environment' && this.environment) {
      this.scene.background = this.environment;
      this.scene.backgroundBlurriness = 0.5;
    } else {
      this.scene.background = new THREE.Color(colours[this.background === 'environment' ? 'theme' : this.background]);
    }
    this.requestRender();
  }

  private rebuildHelpers(): void {
    for (const child of [...this.helpers.children]) {
      this.helpers.remove(child);
      this.retired.push(child);
    }
    const { size, divisions } = gridFor(this.bounds);
    const grid = new THREE.GridHelper(size, divisions, 0x7f8897, 0x7f8897);
    const gridMaterial = grid.material as THREE.LineBasicMaterial;
    gridMaterial.transparent = true;
    gridMaterial.opacity = 0.35;
    grid.position.set(this.bounds.center.x, this.bounds.min.y, this.bounds.center.z);
    const axes = new THREE.AxesHelper(this.bounds.radius * 1.2);
    axes.position.copy(grid.position);
    this.helpers.add(grid, axes);
    this.requestRender();
  }
}

function countsOf(gltf: GLTF): SceneCounts {
  let vertices = 0;
  let triangles = 0;
  const materials = new Set<THREE.Material>();
  gltf.scene.traverse((object) => {
    const mesh = object as THREE.Mesh;
    if (!mesh.isMesh) return;
    const position = mesh.geometry.getAttribute('position');
    vertices += position?.count ?? 0;
    triangles += Math.floor((mesh.geometry.index?.count ?? position?.count ?? 0) / 3);
    const material = mesh.material;
    for (const m of Array.isArray(material) ? material : [material]) materials.add(m);
  });
  return { vertices, triangles, materials: materials.size, animations: gltf.animations.length };
}
