// The list of opened models (a <select>). Each model's option is made once and kept while the
// model is open. A drop of many files does not fill the list: it holds the current model alone
// until someone reaches for it (a press or focus), and fills then. Chromium recounts a select's
// items on every option put in it and slots each into the select's shadow tree: the 500 options
// of a 500-file drop made the drop's two longest tasks (a style recalculation of ~1,580
// elements, JavaScript of 45-60 ms), 70-120 ms on a slower host, where the gallery's frames
// beside them took at most 64 ms. Put in a frame at a time, they still cost both.
import type { Model } from '../state/store';

/** Up to this many options missing from the list go in at once. */
const OPTIONS_AT_ONCE = 100;

export class ModelList {
  private readonly options = new Map<string, HTMLOptionElement>();
  private models: readonly Model[] = [];
  private current: string | null = null;

  constructor(private readonly list: HTMLSelectElement) {
    // Before a press opens the picker, and before the keys of a focused list move through it.
    const fill = (): void => this.place(true);
    list.addEventListener('pointerdown', fill);
    list.addEventListener('focus', fill);
  }

  /** Shows `models` in their order with `current` chosen, or, when that would put more than
   *  OPTIONS_AT_ONCE options in a list nobody is using, `current` alone. */
  show(models: readonly Model[], current: string | null): void {
    this.list.hidden = models.length < 2;
    this.models = models;
    this.current = current;
    let missing = 0;
    for (const model of models) if (!this.options.get(model.key)?.isConnected) missing += 1;
    this.place(missing <= OPTIONS_AT_ONCE || document.activeElement === this.list);
  }

  private optionOf(model: Model): HTMLOptionElement {
    let option = this.options.get(model.key);
    if (!option) {
      option = document.createElement('option');
      option.value = model.key;
      this.options.set(model.key, option);
    }
    if (option.textContent !== model.name) option.textContent = model.name;
    return option;
  }

  /** Puts every model's option in the list in order (moving only those out of place), or only
   *  the current one's. */
  private place(all: boolean): void {
    const open = new Set(this.models.map((model) => model.key));
    for (const [key, option] of this.options) {
      if (open.has(key)) continue;
      option.remove();
      this.options.delete(key);
    }
    if (all) {
      let at = this.list.firstElementChild;
      for (const model of this.models) {
        const option = this.optionOf(model);
        if (option === at) at = at.nextElementSibling;
        else this.list.insertBefore(option, at);
      }
    } else {
      const chosen = this.models.find((model) => model.key === this.current);
      const only = chosen ? this.optionOf(chosen) : null;
      if (this.list.options.length !== (only ? 1 : 0) || (only && !only.isConnected)) this.list.replaceChildren(...(only ? [only] : []));
    }
    this.list.value = this.current ?? '';
  }
}
