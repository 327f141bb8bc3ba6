// Uploads a big model's geometry to the GPU in slices, one short task each, before its first
// frame. three.js uploads every attribute with one `bufferData` inside the first render: for the
// 67 MB sphere that is 24 MB in one call and a 150–200 ms main-thread task (Chromium feeds it
// through a bounded transfer buffer, waiting on the GPU process as it fills).
//
// Here each big array is written into a staging buffer of our own, a slice per task; when
// three.js then calls `bufferData` with that same array, the bytes are copied GPU-side
// (`copyBufferSubData`) instead of crossing to the GPU process again. three.js keeps its own
// buffers and attributes (picking, wireframe and disposal work as always); only the way the
// bytes get there changes.
import * as THREE from 'three';

/** Arrays smaller than this go the ordinary way: one call costs less than the bookkeeping. */
const STAGE_FROM_BYTES = 1 << 20;
/** Bytes written per task: 4 MiB, not 1, since each slice waits for the GPU process to drain
 *  (a fence polled across timers, some ms each): on the 71 MB sphere staging took 186–195 ms in
 *  1 MiB slices and 110–137 ms in 4 MiB ones (8 MiB no quicker), with no task of 50 ms either way. */
const SLICE_BYTES = 1 << 22;

interface Staged {
  buffer: WebGLBuffer;
  bytes: number;
  owner: THREE.Object3D;
}

type BufferData = WebGL2RenderingContext['bufferData'];

function nextTask(): Promise<void> {
  const scheduler = (globalThis as { scheduler?: { yield?: () => Promise<void> } }).scheduler;
  if (scheduler?.yield) return scheduler.yield();
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => resolve();
    channel.port2.postMessage(null);
  });
}

export class StagedUploads {
  private readonly staged = new Map<ArrayBufferView, Staged>();
  private readonly bufferData: BufferData;

  constructor(private readonly gl: WebGL2RenderingContext) {
    this.bufferData = gl.bufferData.bind(gl) as BufferData;
    // Only the calls three.js makes with an array staged here are changed.
    const self = this;
    gl.bufferData = function bufferData(this: WebGL2RenderingContext, ...args: unknown[]): void {
      const [target, data, usage] = args as [number, ArrayBufferView, number];
      const staged = args.length === 3 && typeof data === 'object' && data !== null ? self.staged.get(data) : undefined;
      if (!staged || staged.bytes !== data.byteLength) {
        (self.bufferData as (...a: unknown[]) => void)(...args);
        return;
      }
      self.staged.delete(data);
      self.bufferData(target, staged.bytes, usage);
      gl.bindBuffer(gl.COPY_READ_BUFFER, staged.buffer);
      gl.copyBufferSubData(gl.COPY_READ_BUFFER, target, 0, 0, staged.bytes);
      gl.bindBuffer(gl.COPY_READ_BUFFER, null);
      gl.deleteBuffer(staged.buffer);
    } as BufferData;
  }

  /**
   * Stages the big arrays of `root` that its first frame will upload (index, position, normal,
   * and texture coordinates of textured meshes). Resolves when done, or early (staging
   * dropped) once `current()` turns false.
   */
  async stage(root: THREE.Object3D, current: () => boolean): Promise<void> {
    const jobs: { array: THREE.TypedArray; element: boolean }[] = [];
    const seen = new Set<ArrayBufferView>();
    root.traverse((object) => {
      const mesh = object as THREE.Mesh;
      if (!mesh.isMesh) return;
      const geometry = mesh.geometry;
      const materials = Array.isArray(mesh.material) ? mesh.material : [mesh.material];
      const textured = materials.some((m) => Object.values(m).some((v) => v instanceof THREE.Texture));
      const wanted: [THREE.BufferAttribute | THREE.InterleavedBufferAttribute | null | undefined, boolean][] = [
        [geometry.index, true],
        [geometry.getAttribute('position'), false],
        [geometry.getAttribute('normal'), false],
        [textured ? geometry.getAttribute('uv') : undefined, false],
      ];
      for (const [attribute, element] of wanted) {
        if (!attribute || !(attribute instanceof THREE.BufferAttribute)) continue;
        const array = attribute.array;
        if (array.byteLength < STAGE_FROM_BYTES || seen.has(array) || this.staged.has(array)) continue;
        seen.add(array);
        jobs.push({ array, element });
      }
    });
    for (const { array, element } of jobs) {
      const buffer = this.create(array.byteLength, element);
      const view = new Uint8Array(array.buffer, array.byteOffset, array.byteLength);
      for (let at = 0; at < view.byteLength; at += SLICE_BYTES) {
        await nextTask();
        // The GPU process may still be allocating the buffer or copying the last slice: the
        // next call would block the page until it has (170 ms for a 300 MB file's index).
        await this.drained(current);
        if (!current()) {
          this.gl.deleteBuffer(buffer);
          return;
        }
        const gl = this.gl;
        gl.bindBuffer(gl.COPY_WRITE_BUFFER, buffer);
        gl.bufferSubData(gl.COPY_WRITE_BUFFER, at, view, at, Math.min(SLICE_BYTES, view.byteLength - at));
        gl.bindBuffer(gl.COPY_WRITE_BUFFER, null);
      }
      this.staged.set(array, { buffer, bytes: array.byteLength, owner: root });
    }
  }

  /** Resolves once the GPU has done everything asked of it so far (or `current()` turns false),
   *  asking between tasks, never waiting inside one. */
  private async drained(current: () => boolean): Promise<void> {
    const gl = this.gl;
    const fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    if (!fence) return;
    gl.flush();
    try {
      while (current() && gl.getSyncParameter(fence, gl.SYNC_STATUS) !== gl.SIGNALED) {
        await new Promise((resolve) => setTimeout(resolve));
      }
    } finally {
      gl.deleteSync(fence);
    }
  }

  /** Frees what was staged for `root` and not used (attributes the shaders did not read, objects
   *  out of view): those upload the ordinary way if they are ever drawn. */
  release(root: THREE.Object3D): void {
    for (const [array, staged] of this.staged) {
      if (staged.owner !== root) continue;
      this.gl.deleteBuffer(staged.buffer);
      this.staged.delete(array);
    }
  }

  private create(bytes: number, element: boolean): WebGLBuffer {
    const gl = this.gl;
    const buffer = gl.createBuffer();
    if (element) {
      // WebGL 2 types a buffer by its first binding, and copies only between buffers of one
      // type: index data must first be bound as an element array, which is VAO state, so in a
      // VAO of our own.
      const previous = gl.getParameter(gl.VERTEX_ARRAY_BINDING) as WebGLVertexArrayObject | null;
      const vao = gl.createVertexArray();
      gl.bindVertexArray(vao);
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, buffer);
      this.bufferData(gl.ELEMENT_ARRAY_BUFFER, bytes, gl.STATIC_DRAW);
      gl.bindVertexArray(previous);
      gl.deleteVertexArray(vao);
    } else {
      gl.bindBuffer(gl.COPY_WRITE_BUFFER, buffer);
      this.bufferData(gl.COPY_WRITE_BUFFER, bytes, gl.STATIC_DRAW);
      gl.bindBuffer(gl.COPY_WRITE_BUFFER, null);
    }
    return buffer;
  }
}
