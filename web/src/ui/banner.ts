// The error banner: names the file and the place; the model on screen stays.
import type { CodecError } from '../codec/protocol';
import { sentenceAndPlace } from './place';

export function showError(banner: HTMLElement, error: CodecError | null): void {
  banner.hidden = error === null;
  if (!error) {
    banner.replaceChildren();
    return;
  }
  banner.dataset.code = error.code;
  const message = document.createElement('span');
  message.className = 'message';
  const { sentence, place } = sentenceAndPlace(error);
  // A message without `text` may start with the file name already.
  message.textContent = error.file && (error.text !== undefined || !sentence.startsWith(error.file)) ? `${error.file}: ${sentence}` : sentence;
  const where = document.createElement('span');
  where.className = 'place';
  where.textContent = place ? ` — at ${place}` : '';
  const close = document.createElement('button');
  close.type = 'button';
  close.className = 'close';
  close.textContent = '×';
  close.setAttribute('aria-label', 'Dismiss');
  close.addEventListener('click', () => {
    banner.hidden = true;
  });
  banner.replaceChildren(message, where, close);
  // The stats overlay moves down below the banner (styles.css).
  banner.parentElement?.style.setProperty('--banner-height', `${banner.offsetHeight}px`);
}
