// trueSpace's own picture of the file (the BitM chunk), drawn 1:1 on a canvas.
import type { Thumbnail } from '../codec/protocol';

export function showThumbnail(canvas: HTMLCanvasElement, thumbnail: Thumbnail | null): void {
  canvas.hidden = thumbnail === null;
  if (!thumbnail) return;
  canvas.width = thumbnail.width;
  canvas.height = thumbnail.height;
  const context = canvas.getContext('2d');
  if (!context) return;
  const pixels = new Uint8ClampedArray(thumbnail.rgba.slice(0));
  context.putImageData(new ImageData(pixels, thumbnail.width, thumbnail.height), 0, 0);
}
