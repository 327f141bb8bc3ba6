// The messages between the page and the pictures worker.
import type { Thumbnail } from '../codec/protocol';

/** A BitM thumbnail (RGBA) to encode, or a GLB to draw. */
export interface PictureRequest {
  id: number;
  thumbnail: Thumbnail | null;
  glb: ArrayBuffer | null;
}

export interface PictureReply {
  id: number;
  png: Blob | null;
}
