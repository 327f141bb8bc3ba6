// The stats overlay: objects, vertices, triangles, materials, file size, parse time.
import { polygonObjects } from '../codec/protocol';
import type { Model } from '../state/store';
import { formatSize } from '../sidebar/tree';

export function showStats(list: HTMLElement, model: Model | null): void {
  const result = model?.result;
  if (!model || !result) {
    list.replaceChildren();
    return;
  }
  const stats = result.stats;
  const counts = model.counts;
  const number = (value: number | undefined): string => (value === undefined ? '—' : value.toLocaleString('en'));
  const rows: [string, string][] = [
    ['objects', number(polygonObjects(result.info))],
    ['vertices', number(stats?.vertices ?? counts?.vertices)],
    ['triangles', number(stats?.triangles ?? counts?.triangles)],
    ['materials', number(stats?.materials ?? counts?.materials)],
    ['file size', formatSize(result.size)],
    ['parse time', `${Math.round(result.parseMs)} ms + ${Math.round(result.convertMs)} ms glTF`],
  ];
  list.replaceChildren(...rows.flatMap(([key, value]) => {
    const dt = document.createElement('dt');
    dt.textContent = key;
    const dd = document.createElement('dd');
    dd.dataset.stat = key;
    dd.textContent = value;
    return [dt, dd];
  }));
}
