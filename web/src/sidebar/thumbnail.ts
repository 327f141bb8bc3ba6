// trueSpace's own picture of the file (the BitM chunk): drawn on an offscreen canvas and shown
// as an image, so the page's only <canvas> is the 3D view.
import type { Thumbnail } from '../codec/protocol';

let shownUrl: string | null = null;
let generation = 0;

export async function showThumbnail(image: HTMLImageElement, thumbnail: Thumbnail | null): Promise<void> {
  const mine = ++generation;
  if (shownUrl) URL.revokeObjectURL(shownUrl);
  shownUrl = null;
  image.hidden = true;
  image.removeAttribute('src');
  if (!thumbnail) return;
  const canvas = new OffscreenCanvas(thumbnail.width, thumbnail.height);
  const context = canvas.getContext('2d');
  if (!context) return;
  const pixels = new Uint8ClampedArray(thumbnail.rgba.slice(0));
  context.putImageData(new ImageData(pixels, thumbnail.width, thumbnail.height), 0, 0);
  const blob = await canvas.convertToBlob({ type: 'image/png' });
  if (mine !== generation) return;
  shownUrl = URL.createObjectURL(blob);
  image.width = thumbnail.width;
  image.height = thumbnail.height;
  image.src = shownUrl;
  image.hidden = false;
}

/** The thumbnail as a PNG (for the gallery's cards), or null when it cannot be drawn. */
export async function thumbnailPng(thumbnail: Thumbnail): Promise<Blob | null> {
  const canvas = new OffscreenCanvas(thumbnail.width, thumbnail.height);
  const context = canvas.getContext('2d');
  if (!context) return null;
  context.putImageData(new ImageData(new Uint8ClampedArray(thumbnail.rgba), thumbnail.width, thumbnail.height), 0, 0);
  return canvas.convertToBlob({ type: 'image/png' });
}
