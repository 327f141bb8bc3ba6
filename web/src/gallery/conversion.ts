// What the gallery says of a convert-all job: files done of all and the time left while it runs,
// then how many went into the zip and, one line each, which files failed and why.
import type { Conversion } from '../state/store';

export interface ConversionElements {
  start: HTMLButtonElement;
  format: HTMLSelectElement;
  cancel: HTMLButtonElement;
  bar: HTMLProgressElement;
  status: HTMLElement;
  failures: HTMLUListElement;
}

function seconds(ms: number): string {
  const s = Math.max(1, Math.round(ms / 1000));
  return s < 90 ? `${s} s` : `${Math.round(s / 60)} min`;
}

export function showConversion(elements: ConversionElements, conversion: Conversion | null, scanning: boolean): void {
  const running = conversion?.status === 'running';
  // Converting waits for the cards: the worker does one job at a time and the cards come first.
  elements.start.disabled = running || scanning;
  elements.start.title = scanning ? 'Waiting for every file to be read' : 'Convert every file into one .zip';
  elements.format.disabled = running;
  elements.cancel.hidden = !running;
  elements.bar.hidden = !running;
  elements.failures.hidden = !conversion || conversion.failures.length === 0 || running;
  if (!conversion) {
    elements.status.textContent = '';
    delete elements.status.dataset.status;
    elements.failures.replaceChildren();
    return;
  }
  elements.status.dataset.status = conversion.status;
  elements.bar.max = Math.max(1, conversion.total);
  elements.bar.value = conversion.done;
  const files = `${conversion.done} / ${conversion.total} files`;
  switch (conversion.status) {
    case 'running':
      elements.status.textContent = conversion.left === null ? `${files}…` : `${files}, about ${seconds(conversion.left)} left`;
      break;
    case 'done': {
      const good = conversion.total - conversion.failures.length;
      elements.status.textContent = `${good} of ${conversion.total} files converted${conversion.failures.length ? `; ${conversion.failures.length} failed:` : ''}`;
      break;
    }
    case 'cancelled':
      elements.status.textContent = `Cancelled after ${files}; nothing was downloaded.`;
      break;
    case 'failed':
      elements.status.textContent = `Converting stopped: ${conversion.message ?? 'unknown error'}`;
      break;
  }
  elements.failures.replaceChildren(...conversion.failures.map((failure) => {
    const item = document.createElement('li');
    item.dataset.path = failure.path;
    item.textContent = failure.message.startsWith(failure.path) ? failure.message : `${failure.path}: ${failure.message}`;
    return item;
  }));
}
