// The warnings list: what the reader and the converter noticed (missing textures, dropped
// chunks, stale sizes), each with its place; past PER_CODE of one code, the rest are counted.
import type { CodecWarning } from '../codec/protocol';
import { sentenceWithPlace } from '../ui/place';
import { capByCode, moreRow } from '../ui/capped';

/** Fills the warnings box: its count, and the list unless the user hid it (a choice kept
 *  from file to file: whoever hid them wants to see the models). */
export function showWarnings(box: HTMLElement, warnings: readonly CodecWarning[], all = false): void {
  box.hidden = warnings.length === 0;
  const list = box.querySelector<HTMLUListElement>('#warnings');
  const count = box.querySelector('#warnings-count');
  if (!list || !count) return;
  const said = `${warnings.length.toLocaleString('en')} warning${warnings.length === 1 ? '' : 's'}`;
  count.textContent = said;
  const { shown, hidden } = all ? { shown: warnings, hidden: [] } : capByCode(warnings);
  const fragment = document.createDocumentFragment();
  for (const warning of shown) {
    const li = document.createElement('li');
    li.dataset.code = warning.code;
    li.textContent = sentenceWithPlace(warning);
    fragment.append(li);
  }
  for (const [code, n] of hidden) fragment.append(moreRow(code, n, 'warning', () => showWarnings(box, warnings, true)));
  list.replaceChildren(fragment);
  list.setAttribute('aria-label', `${warnings.length} warning${warnings.length === 1 ? '' : 's'}`);
}

/** The box's Hide/Show button folds the list away to its count line, and back. */
export function watchWarningsToggle(box: HTMLElement): void {
  const button = box.querySelector<HTMLButtonElement>('#btn-warnings');
  const list = box.querySelector<HTMLUListElement>('#warnings');
  if (!button || !list) return;
  button.addEventListener('click', () => {
    const open = button.getAttribute('aria-expanded') !== 'true';
    button.setAttribute('aria-expanded', String(open));
    button.textContent = open ? 'Hide' : 'Show';
    list.hidden = !open;
    if (open) delete box.dataset.collapsed; else box.dataset.collapsed = 'true';
  });
}
