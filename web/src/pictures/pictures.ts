// The page's side of the pictures worker: a thumbnail or a GLB in (transferred, not copied), a
// PNG Blob out. The worker starts with the first picture and stays for the page's life.
import type { Thumbnail } from '../codec/protocol';
import type { PictureReply, PictureRequest } from './protocol';

let worker: Worker | null = null;
let nextId = 1;
const waiting = new Map<number, (png: Blob | null) => void>();

function spawn(): Worker {
  const made = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module', name: 'cobweb-pictures' });
  made.addEventListener('message', (event: MessageEvent<PictureReply>) => {
    waiting.get(event.data.id)?.(event.data.png);
    waiting.delete(event.data.id);
  });
  made.addEventListener('error', (event) => {
    // No pictures then: every card waiting gets none, and the next picture tries a new worker.
    event.preventDefault();
    for (const done of waiting.values()) done(null);
    waiting.clear();
    worker?.terminate();
    worker = null;
  });
  return made;
}

function ask(thumbnail: Thumbnail | null, glb: ArrayBuffer | null): Promise<Blob | null> {
  worker ??= spawn();
  const id = nextId++;
  const request: PictureRequest = { id, thumbnail, glb };
  const transfer: Transferable[] = [];
  if (thumbnail) transfer.push(thumbnail.rgba);
  if (glb) transfer.push(glb);
  const reply = new Promise<Blob | null>((resolve) => waiting.set(id, resolve));
  worker.postMessage(request, transfer);
  return reply;
}

/** trueSpace's own thumbnail as a PNG (its pixels are handed over). */
export function thumbnailPicture(thumbnail: Thumbnail): Promise<Blob | null> {
  return ask(thumbnail, null);
}

/** Our own small render of a model (its GLB is handed over). */
export function modelPicture(glb: ArrayBuffer): Promise<Blob | null> {
  return ask(null, glb);
}
