// Downloads: the file in either flavour, .glb and .gltf are exactly the codec's bytes for the
// same input; the GLB is valid glTF; an export dropped back in shows the same tree.
import { readFileSync } from 'node:fs';
import validator from 'gltf-validator';
import type { Page } from '@playwright/test';
import { exportOf, infoOf } from './support/codec';
import { dropFiles, expect, fromCorpus, openViewer, settled, test } from './support/fixtures';

async function download(page: Page, testid: string): Promise<{ name: string; bytes: Uint8Array }> {
  const link = page.locator(`[data-testid=${testid}]`);
  await expect(link).toHaveAttribute('href', /^blob:/);
  const [file] = await Promise.all([page.waitForEvent('download'), link.click()]);
  const path = await file.path();
  return { name: file.suggestedFilename(), bytes: new Uint8Array(readFileSync(path)) };
}

function same(a: Uint8Array, b: Uint8Array): boolean {
  return a.length === b.length && Buffer.from(a).equals(Buffer.from(b));
}

for (const name of ['molecule_ascii.cob', 'spider_4_3.cob']) {
  test(`${name}: both flavours, .glb and .gltf download as the codec writes them`, async ({ page }) => {
    await openViewer(page);
    const [file] = fromCorpus(name);
    await dropFiles(page, [file!]);
    await settled(page);
    const stem = name.replace(/\.cob$/, '');

    await page.locator('[data-testid=flavour-ascii]').check();
    const ascii = await download(page, 'download-cob');
    expect(ascii.name).toBe(name);
    expect(same(ascii.bytes, exportOf(name, file!.bytes, 'ascii')), 'ASCII export is the codec\'s bytes').toBe(true);

    await page.locator('[data-testid=flavour-binary]').check();
    const binary = await download(page, 'download-cob');
    expect(binary.name).toBe(name);
    expect(same(binary.bytes, exportOf(name, file!.bytes, 'binary')), 'binary export is the codec\'s bytes').toBe(true);

    const glb = await download(page, 'download-glb');
    expect(glb.name).toBe(`${stem}.glb`);
    expect(same(glb.bytes, exportOf(name, file!.bytes, 'glb')), 'GLB is the codec\'s bytes').toBe(true);
    const report = await validator.validateBytes(glb.bytes);
    expect(report.issues.numErrors, JSON.stringify(report.issues.messages.slice(0, 5))).toBe(0);

    const gltf = await download(page, 'download-gltf');
    expect(gltf.name).toBe(`${stem}.gltf`);
    expect(same(gltf.bytes, exportOf(name, file!.bytes, 'gltf')), '.gltf is the codec\'s bytes').toBe(true);

    // The ASCII export dropped back in gives the same tree.
    const rows = infoOf(name, file!.bytes).chunks.length;
    await dropFiles(page, [{ name: `again_${name}`, bytes: ascii.bytes }]);
    await settled(page);
    await expect(page.locator('[data-testid=chunk]')).toHaveCount(rows);
  });
}

test('the export links switch to the new model and revoke the old URLs', async ({ page }) => {
  await page.addInitScript(() => {
    const revoked: string[] = [];
    (window as unknown as { revoked: string[] }).revoked = revoked;
    const revoke = URL.revokeObjectURL.bind(URL);
    URL.revokeObjectURL = (url: string) => {
      revoked.push(url);
      revoke(url);
    };
  });
  await openViewer(page);
  await dropFiles(page, fromCorpus('molecule.cob'));
  await settled(page);
  const link = page.locator('[data-testid=download-glb]');
  await expect(link).toHaveAttribute('href', /^blob:/);
  const first = await link.getAttribute('href');
  await dropFiles(page, fromCorpus('spider_6_6.cob'));
  await settled(page);
  await expect(link).toHaveAttribute('download', 'spider_6_6.glb');
  await expect(link).not.toHaveAttribute('href', first!);
  const revoked = await page.evaluate(() => (window as unknown as { revoked: string[] }).revoked);
  expect(revoked, 'the old object URL was revoked').toContain(first);
});
