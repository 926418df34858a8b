// Screenshots of the page for docs/screenshots/ and for looking at it: node tests/e2e/screenshots.mjs [OUTDIR]
// (after bash scripts/build-web). Each view is taken at the size a class or a desk would use.
import path from 'node:path';
import fs from 'node:fs';
import { serve, launch, openPage, waitStatus, ROOT } from './harness.mjs';

const out = path.resolve(process.argv[2] ?? path.join(ROOT, 'tests/e2e/artifacts'));
fs.mkdirSync(out, { recursive: true });
const srv = await serve();
const browser = await launch();
try {
  const { page, errors } = await openPage(browser, srv.url, { width: 1366, height: 768 });
  await waitStatus(page, 'ready');
  await page.click('[data-testid=run]');
  await waitStatus(page, 'done');
  await page.screenshot({ path: path.join(out, 'main-1366x768.png') });
  await page.selectOption('#p-model', '4dof');
  await page.dispatchEvent('#p-model', 'change');
  await waitStatus(page, 'done');
  await page.locator('#params').screenshot({ path: path.join(out, 'params-4dof.png') });
  if (errors.length) console.error('console errors:', errors);
  console.log(`screenshots in ${out}`);
} finally {
  await browser.close();
  srv.server.close();
}
