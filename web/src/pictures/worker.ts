// The pictures worker: trueSpace's BitM thumbnails and our renders of models without one become
// PNG Blobs here, off the main thread (a canvas's context, its shaders and its read-back each
// blocked the page for a few hundred ms on a software GPU). One picture at a time, in order.
import type { PictureReply, PictureRequest } from './protocol';

async function thumbnailPng(width: number, height: number, rgba: ArrayBuffer): Promise<Blob | null> {
  const canvas = new OffscreenCanvas(width, height);
  // A CPU canvas: nothing to upload to the GPU and read back for a few kilobytes of pixels.
  const context = canvas.getContext('2d', { willReadFrequently: true });
  if (!context) return null;
  context.putImageData(new ImageData(new Uint8ClampedArray(rgba), width, height), 0, 0);
  return canvas.convertToBlob({ type: 'image/png' });
}

async function picture(request: PictureRequest): Promise<Blob | null> {
  if (request.thumbnail) return thumbnailPng(request.thumbnail.width, request.thumbnail.height, request.thumbnail.rgba);
  // three.js (600 KB) only for a render: a file's own thumbnail is a few lines of canvas.
  if (request.glb) return (await import('./render')).renderPicture(request.glb);
  return null;
}

let queue: Promise<void> = Promise.resolve();
self.addEventListener('message', (event: MessageEvent<PictureRequest>) => {
  const request = event.data;
  queue = queue.then(async () => {
    let png: Blob | null = null;
    try {
      png = await picture(request);
    } catch {
      png = null; // a picture that cannot be drawn is left out; the card says the rest
    }
    const reply: PictureReply = { id: request.id, png };
    self.postMessage(reply);
  });
});
