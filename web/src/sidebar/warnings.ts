// The warnings list: what the reader and the converter noticed (missing textures, dropped
// chunks, stale sizes), each with its place; past PER_CODE of one code, the rest are counted.
import type { CodecWarning } from '../codec/protocol';
import { sentenceAndPlace } from '../ui/place';
import { capByCode, moreRow } from '../ui/capped';

export function showWarnings(list: HTMLUListElement, warnings: readonly CodecWarning[], all = false): void {
  list.hidden = warnings.length === 0;
  const { shown, hidden } = all ? { shown: warnings, hidden: [] } : capByCode(warnings);
  const fragment = document.createDocumentFragment();
  for (const warning of shown) {
    const li = document.createElement('li');
    li.dataset.code = warning.code;
    const { sentence, place } = sentenceAndPlace(warning);
    li.textContent = place ? `${sentence} (${place})` : sentence;
    fragment.append(li);
  }
  for (const [code, count] of hidden) fragment.append(moreRow(code, count, 'warning', () => showWarnings(list, warnings, true)));
  list.replaceChildren(fragment);
  list.setAttribute('aria-label', `${warnings.length} warning${warnings.length === 1 ? '' : 's'}`);
}
