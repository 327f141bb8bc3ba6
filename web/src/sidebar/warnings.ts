// The warnings list: what the reader and the converter noticed (missing textures, dropped
// chunks, stale sizes), each with its place.
import type { CodecWarning } from '../codec/protocol';
import { sentenceAndPlace } from '../ui/place';

export function showWarnings(list: HTMLUListElement, warnings: readonly CodecWarning[]): void {
  list.hidden = warnings.length === 0;
  const items = warnings.map((warning) => {
    const li = document.createElement('li');
    li.dataset.code = warning.code;
    const { sentence, place } = sentenceAndPlace(warning);
    li.textContent = place ? `${sentence} (${place})` : sentence;
    return li;
  });
  list.replaceChildren(...items);
  list.setAttribute('aria-label', `${warnings.length} warning${warnings.length === 1 ? '' : 's'}`);
}
