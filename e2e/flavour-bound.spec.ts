// A file the other flavour cannot hold (an ASCII light with a shadow field its version lacks:
// sharpness exists from Lght V0.04 on)
// opens, and the viewer offers only its own flavour, saying why, instead of failing at download.
import { dropFiles, expect, openViewer, settled, test } from './support/fixtures';

const PREFIX = 'Name Lamp\ncenter 0 0 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 0\n0 1 0 0\n0 0 1 10\n0 0 0 1\n';
const BODY = `${PREFIX}Light type spot\nShadows 1 shadow type 1 sharpness 3\nrgb 1,1,1\nangle 30 hotspot 20 falloff 1\n`;
const LAMP = `Caligari V00.01ALH             \nLght V0.03 Id 5 Parent 0 Size ${String(BODY.length + 1).padStart(8, '0')}\n${BODY}END  V1.00 Id 0 Parent 0 Size        0`;

test('a file binary cannot hold offers only ASCII, with the reason', async ({ page }) => {
  await openViewer(page);
  await dropFiles(page, [{ name: 'lamp.scn', bytes: new TextEncoder().encode(LAMP) }]);
  await settled(page);
  const binary = page.locator('[data-testid=flavour-binary]');
  const ascii = page.locator('[data-testid=flavour-ascii]');
  await expect(binary).toBeDisabled();
  await expect(ascii).toBeChecked();
  await expect(binary).toHaveAttribute('data-reason', /Lght V0\.03 id 5/);
  await expect(page.locator('label', { has: binary })).toHaveAttribute('title', /Cannot write binary/);
  const link = page.locator('[data-testid=download-cob]');
  await expect(link).toHaveAttribute('href', /^blob:/);
  await expect(link).toHaveText('.scn (ascii)');
});

test('the sample, which both flavours hold, keeps both offered', async ({ page }) => {
  await openViewer(page);
  await settled(page);
  await expect(page.locator('[data-testid=flavour-binary]')).toBeEnabled();
  await expect(page.locator('[data-testid=flavour-ascii]')).toBeEnabled();
});
