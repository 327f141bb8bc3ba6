// The progress bar moves while a big file is parsed, not only between the steps around it.
import { gridCob } from '../tests/big-mesh.mjs';
import { expect, openViewer, settled, test } from './support/fixtures';

type Seen = [stage: string | null, value: number][];

test('the progress bar shows intermediate values while a big one-object file is parsed', async ({ page }) => {
  await openViewer(page);
  // Every change of the bar, in order (each worker message is its own task, so one callback each).
  await page.evaluate(() => {
    const bar = document.querySelector<HTMLProgressElement>('#progress')!;
    const seen: [string | null, number][] = [];
    (window as unknown as { seen: typeof seen }).seen = seen;
    new MutationObserver(() => seen.push([bar.dataset.stage ?? null, bar.value]))
      .observe(bar, { attributes: true, attributeFilter: ['value', 'data-stage'] });
  });
  const { bytes, faces } = gridCob(250);
  await page.setInputFiles('input[type=file]', { name: 'grid.cob', mimeType: 'application/octet-stream', buffer: Buffer.from(bytes) });
  await settled(page);
  await expect(page.locator('[data-stat=triangles]')).toHaveText(faces.toLocaleString('en'));
  const seen = await page.evaluate(() => (window as unknown as { seen: Seen }).seen);

  const parsing = seen.filter(([stage]) => stage === 'parsing').map(([, value]) => value);
  const afterParse = seen.find(([stage]) => stage === 'converting')?.[1];
  expect(parsing.length, `parse progress was shown (${JSON.stringify(seen)})`).toBeGreaterThan(0);
  expect(afterParse, 'the conversion step follows the parse').toBeDefined();
  const start = parsing[0]!;
  const inside = new Set(parsing.filter((v) => v > start && v < afterParse!));
  expect(inside.size, `distinct values strictly inside the parse (${JSON.stringify(seen)})`).toBeGreaterThanOrEqual(2);
  // While loading, the bar only moves forward (it is cleared, stage-less, once the model is shown).
  const values = seen.filter(([stage]) => stage !== null).map(([, value]) => value);
  for (let i = 1; i < values.length; i++) expect(values[i]!, `the bar never moves back (${JSON.stringify(seen)})`).toBeGreaterThanOrEqual(values[i - 1]!);
  expect(seen.at(-1)?.[0], 'the bar is cleared at the end').toBeNull();
});
