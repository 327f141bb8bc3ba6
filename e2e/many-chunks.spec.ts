// Files of very many chunks: scenes of many objects and channels, and files whose every chunk
// carries a warning. The page lists them without one long task for the tree, and without
// failing on a list too long to pass to one call. The inputs are written here (no real file of
// the corpus has more than 1,500 chunks) and saved in the test's folder.
import { writeFileSync } from 'node:fs';
import type { Page, TestInfo } from '@playwright/test';
import { dropFiles, expect, openViewer, settled, test } from './support/fixtures';

/** One tetrahedron (PolH), then `count` chunks from `extra(i)`, then END: an ASCII file. */
function fileOf(count: number, extra: (i: number) => string): string {
  const parts = ['Caligari V00.01ALH             \n'];
  const tet = 'Name Tet\ncenter 0 0 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n'
    + 'World Vertices 4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\nTexture Vertices 1\n0 0\nFaces 4\n'
    + ['<0,0> <2,0> <1,0> ', '<0,0> <1,0> <3,0> ', '<0,0> <3,0> <2,0> ', '<1,0> <2,0> <3,0> '].map((c) => `Face verts 3 flags 0 mat 0\n${c}\n`).join('')
    + 'DrawFlags 0\n';
  parts.push(`PolH V0.08 Id 1 Parent 0 Size ${String(tet.length + 1).padStart(8, '0')}\n${tet}`);
  for (let i = 0; i < count; i++) parts.push(extra(i));
  parts.push('END  V1.00 Id 0 Parent 0 Size        0');
  return parts.join('');
}

async function open(page: Page, info: TestInfo, name: string, text: string): Promise<void> {
  const path = info.outputPath(name);
  writeFileSync(path, text);
  await page.setInputFiles('input[type=file]', path);
}

test('a file of 20,002 chunks gets a row for each, the first rows at once and the rest in slices', async ({ page }, info) => {
  test.setTimeout(120_000);
  // One layer chunk per object, as trueSpace writes them, 20,000 times over: all at the top.
  const text = fileOf(20_000, (i) => `OLay V0.01 Id ${i + 2} Parent 0 Size 00000053\nLayer Index 32767\nShow Notebook 0\nObject Mode Off 0\n`);
  await openViewer(page);
  // What the tree looked like whenever aria-busy came or went (set before the file is given).
  await page.evaluate(() => {
    const tree = document.querySelector('[data-testid=chunk-tree]')!;
    const seen: Array<{ busy: string | null; rows: number }> = [];
    (window as unknown as { busySeen: typeof seen }).busySeen = seen;
    new MutationObserver(() => seen.push({ busy: tree.getAttribute('aria-busy'), rows: tree.querySelectorAll('[data-testid=chunk]').length }))
      .observe(tree, { attributes: true, attributeFilter: ['aria-busy'] });
  });
  await open(page, info, 'layers.cob', text);
  const rows = page.locator('[data-testid=chunk-tree] [data-testid=chunk]');
  await expect(rows).toHaveCount(20_002, { timeout: 60_000 });
  await settled(page);
  await expect(page.locator('[data-testid=chunk-tree]')).not.toHaveAttribute('aria-busy', /.*/);
  const seen = await page.evaluate(() => (window as unknown as { busySeen: Array<{ busy: string | null; rows: number }> }).busySeen);
  expect(seen[0]?.busy, 'the tree said it was still being built').toBe('true');
  expect(seen[0]!.rows, 'rows were listed before the last was made').toBeGreaterThan(0);
  expect(seen[0]!.rows).toBeLessThan(20_002);
  expect(seen.at(-1), 'and when it was done').toEqual({ busy: null, rows: 20_002 });
  await expect(rows.last()).toHaveAttribute('data-type', /^END/);
  // Keys reach the last row once it is there.
  await rows.first().locator('.row').click();
  await page.keyboard.press('End');
  await expect(rows.last()).toBeFocused();
});

test('130,000 warnings of one kind: 50 are listed and the rest counted, all listed on request', async ({ page }, info) => {
  test.setTimeout(120_000);
  // Every Unit's Size one byte short, as a writer that does not count the last line break leaves
  // them: one stale-size warning per chunk. Listed in one call, these overflowed the stack and
  // the file failed to open ("Maximum call stack size exceeded").
  const text = fileOf(130_000, (i) => `Unit V0.01 Id ${i + 2} Parent 1 Size 00000008\nUnits 2\n`);
  await openViewer(page);
  await open(page, info, 'stale.cob', text);
  await settled(page);
  const list = page.locator('#warnings');
  // And one more: the tetrahedron has no material.
  await expect(list).toHaveAttribute('aria-label', '130001 warnings');
  await expect(list.locator('li[data-code=stale-size]:not(.more)')).toHaveCount(50);
  const more = list.locator('[data-testid=more-warnings]');
  await expect(more).toHaveAttribute('data-count', '129950');
  await expect(more).toContainText('129,950 more stale-size warnings not listed');

  await page.locator('[data-testid=tab-validation]').click();
  const panel = page.locator('[data-testid=validation]');
  await expect(panel.locator('[data-testid=our-warning][data-code=stale-size]')).toHaveCount(50);
  await expect(panel.locator('[data-testid=more-warnings]')).toHaveAttribute('data-count', '129950');

  await more.locator('button').click();
  await expect(list.locator('li[data-code=stale-size]')).toHaveCount(130_000, { timeout: 60_000 });
  await expect(list.locator('li')).toHaveCount(130_001);
  await expect(list.locator('[data-testid=more-warnings]')).toHaveCount(0);
  await expect(list.locator('li[data-code=stale-size]').last()).toContainText('130001');
});

test('a gallery card names three warnings of a kind and counts the rest', async ({ page }) => {
  const stale = (n: number) => ({ name: `stale-${n}.cob`, bytes: new TextEncoder().encode(fileOf(n, (i) => `Unit V0.01 Id ${i + 2} Parent 1 Size 00000008\nUnits 2\n`)) });
  await openViewer(page);
  await dropFiles(page, [stale(20), stale(2)]);
  const card = (name: string) => page.locator(`[data-testid=gallery] [data-testid=card][data-name="${name}"]`);
  await expect(card('stale-20.cob')).toHaveAttribute('data-state', 'warning');
  const warnings = card('stale-20.cob').locator('.card-warning');
  // Three stale sizes, the rest counted, and the tetrahedron's missing material.
  await expect(warnings.filter({ hasText: 'Size says 8' })).toHaveCount(3);
  await expect(warnings.filter({ hasText: '17 more stale-size warnings' })).toHaveCount(1);
  await expect(warnings).toHaveCount(5);
  await expect(card('stale-2.cob').locator('.card-warning', { hasText: 'Size says 8' })).toHaveCount(2);
  await expect(card('stale-2.cob').locator('.card-warning', { hasText: 'more' })).toHaveCount(0);
});

test('5,000 groups each inside the one before open: the tree nests 48 levels, the scene 64, and the rest is listed', async ({ page }, info) => {
  test.setTimeout(120_000);
  // A 750 KB file. Nested as deep in the page, it crashed Chromium's renderer; as deep in the
  // GLB, three.js's loader ran out of stack.
  const group = (id: number) => {
    const body = `Name G${id}\ncenter 0 0 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n`;
    return `Grou V0.01 Id ${id} Parent ${id - 1} Size ${String(body.length + 1).padStart(8, '0')}\n${body}`;
  };
  const text = fileOf(5000, (i) => group(i + 2)).replace('Grou V0.01 Id 2 Parent 1 ', 'Grou V0.01 Id 2 Parent 0 ');
  await openViewer(page);
  await open(page, info, 'deep.cob', text);
  await settled(page);
  const rows = page.locator('[data-testid=chunk-tree] [data-testid=chunk]');
  await expect(rows).toHaveCount(5002, { timeout: 60_000 });
  const deepest = await page.locator('[data-testid=chunk-tree]').evaluate((tree) => {
    let most = 0;
    for (const li of tree.querySelectorAll('li')) {
      let d = 0;
      for (let p = li.parentElement?.closest('li'); p; p = p.parentElement?.closest('li')) d++;
      most = Math.max(most, d);
    }
    return most;
  });
  expect(deepest, 'rows inside rows at most').toBeLessThan(48);
  const last = page.locator('[data-testid=chunk-tree] [data-testid=chunk][data-id="5001"]');
  await expect(last).toHaveAttribute('aria-level', '5000');
  await expect(last).toHaveAttribute('data-flattened', 'true');
  await expect(page.locator('#warnings li[data-code=deep-nesting]')).toContainText('4936 objects nested more than 64 levels deep');
});
