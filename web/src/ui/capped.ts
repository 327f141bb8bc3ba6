// Long lists of warnings are shown in part. A file whose every chunk has a stale size gives one
// warning per chunk: 100,000 rows take the page seconds to make and lay out, and the ones that
// matter are lost among them. Each code keeps its first rows, in order; the rest of it is one
// row that counts them and lists them all when asked.

/** Rows of one code listed before the rest are counted. */
export const PER_CODE = 50;

export interface Capped<T> {
  shown: T[];
  /** Each code whose rows were not all shown, with how many were left out, in first-seen order. */
  hidden: Array<[code: string, count: number]>;
}

export function capByCode<T extends { code: string }>(items: readonly T[], perCode = PER_CODE): Capped<T> {
  const seen = new Map<string, number>();
  const shown: T[] = [];
  for (const item of items) {
    const n = (seen.get(item.code) ?? 0) + 1;
    seen.set(item.code, n);
    if (n <= perCode) shown.push(item);
  }
  const hidden = [...seen].filter(([, n]) => n > perCode).map(([code, n]): [string, number] => [code, n - perCode]);
  return { shown, hidden };
}

/** The row that stands for `count` more `code` rows; its button calls `showAll`. */
export function moreRow(code: string, count: number, kind: string, showAll: () => void): HTMLLIElement {
  const li = document.createElement('li');
  li.className = 'more';
  li.dataset.testid = `more-${kind}s`;
  li.dataset.code = code;
  li.dataset.count = String(count);
  li.append(`${count.toLocaleString('en')} more ${code} ${kind}${count === 1 ? '' : 's'} not listed `);
  const button = document.createElement('button');
  button.type = 'button';
  button.className = 'link';
  button.textContent = 'list all';
  button.addEventListener('click', showAll);
  li.append(button);
  return li;
}
