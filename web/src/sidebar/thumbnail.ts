// trueSpace's own picture of the file (the BitM chunk): made a PNG in the pictures worker and
// shown as an image, so the page's only <canvas> is the 3D view.
import type { Thumbnail } from '../codec/protocol';
import { thumbnailPicture } from '../pictures/pictures';

let shownUrl: string | null = null;
let generation = 0;

export async function showThumbnail(image: HTMLImageElement, thumbnail: Thumbnail | null): Promise<void> {
  const mine = ++generation;
  if (shownUrl) URL.revokeObjectURL(shownUrl);
  shownUrl = null;
  image.hidden = true;
  image.removeAttribute('src');
  if (!thumbnail) return;
  // The store keeps the pixels (switching back shows them again): the worker gets a copy.
  const blob = await thumbnailPicture({ ...thumbnail, rgba: thumbnail.rgba.slice(0) });
  if (!blob) return;
  if (mine !== generation) return;
  shownUrl = URL.createObjectURL(blob);
  image.width = thumbnail.width;
  image.height = thumbnail.height;
  image.src = shownUrl;
  image.hidden = false;
}
