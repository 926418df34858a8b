// The screenshots in docs/screenshots/: node tests/e2e/screenshots.mjs [OUTDIR]
// (after bash scripts/build-web). Each view is taken at the size a class or a desk would use.
import path from 'node:path';
import fs from 'node:fs';
import { serve, launch, openPage, waitStatus, ROOT } from './harness.mjs';

const out = path.resolve(process.argv[2] ?? path.join(ROOT, 'docs/screenshots'));
fs.mkdirSync(out, { recursive: true });
const srv = await serve();
const browser = await launch();
const problems = [];

async function page(width, height) {
  const p = await openPage(browser, srv.url, { width, height });
  p.page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
  await waitStatus(p.page, 'ready');
  return p.page;
}

/** Drags target `i` of the path by (dx, dy) metres, through the page's own hook. */
async function dragTarget(pg, i, dx, dy) {
  const [from, to] = await pg.evaluate(([i, dx, dy]) => {
    const [x, y] = window.handsim.app.scenario.manoeuvre.points_m[i];
    const a = window.handsimTrack.toScreen(x, y);
    const b = window.handsimTrack.toScreen(x + dx, y + dy);
    return [[a.x, a.y], [b.x, b.y]];
  }, [i, dx, dy]);
  await pg.mouse.move(...from);
  await pg.mouse.down();
  await pg.mouse.move(...to, { steps: 8 });
  await pg.mouse.up();
}

try {
  // the main view at a laptop size, during a live drag of target 2: the first run, and the car
  // re-driving the path with the target where the pointer is (the mouse still pressed)
  let pg = await page(1366, 768);
  await pg.click('[data-testid=run]');
  await waitStatus(pg, 'done');
  {
    const [from, to] = await pg.evaluate(() => {
      const [x, y] = window.handsim.app.scenario.manoeuvre.points_m[2];
      const a = window.handsimTrack.toScreen(x, y);
      const b = window.handsimTrack.toScreen(x, y - 9);
      return [[a.x, a.y], [b.x, b.y]];
    });
    const drawn = await pg.evaluate(() => window.handsimStats.runsDrawn);
    await pg.mouse.move(...from);
    await pg.mouse.down();
    await pg.mouse.move(...to, { steps: 10 });
    await pg.waitForFunction((n) => window.handsimStats.runsDrawn > n + 2, drawn);
    await pg.waitForTimeout(150);
    await pg.screenshot({ path: path.join(out, 'main.png') });
    await pg.mouse.up();
  }
  await pg.close();

  // a small classroom laptop, lesson 2 open
  pg = await page(1280, 720);
  await pg.selectOption('[data-testid=lessons]', { index: 2 });
  await waitStatus(pg, 'done');
  await pg.screenshot({ path: path.join(out, 'lesson-1280x720.png') });
  await pg.close();

  // a projector: projector mode at 1920x1080, the yaw-control lesson's reference yaw rate
  pg = await page(1920, 1080);
  await pg.selectOption('[data-testid=display]', '1.3');
  await pg.selectOption('[data-testid=lessons]', { index: 3 });
  await waitStatus(pg, 'done');
  await pg.click('[data-testid=lesson-setup-2]');
  await pg.waitForFunction(() => window.handsim.app.scenario.driver?.yaw_control === true && document.querySelector('[data-testid=status]').textContent === 'done');
  await pg.screenshot({ path: path.join(out, 'projector-1920x1080.png') });
  await pg.close();

  // the Fuzzy tab and the Sweep tab (lesson 1's characteristic-speed sweep)
  pg = await page(1366, 768);
  await pg.click('[data-testid=tab-fuzzy]');
  await pg.waitForFunction(() => document.querySelectorAll('[data-testid=fuzzy-rules] tr[data-rule]').length > 0 && window.handsim.fuzzy.valid);
  // the editor: Error1's terms open for typing
  await pg.click('[data-testid=fuzzy-edit-inputs-0]');
  await pg.waitForTimeout(300);
  await pg.screenshot({ path: path.join(out, 'fuzzy.png') });
  await pg.selectOption('[data-testid=lessons]', { index: 1 });
  await waitStatus(pg, 'done');
  await pg.click('[data-testid=lesson-setup-2]');
  await pg.waitForFunction(() => window.handsim.lastSweep && document.querySelector('[data-testid=status]').textContent === 'done');
  await pg.screenshot({ path: path.join(out, 'sweep.png') });
  await pg.close();

  // the Drivers tab: the default scenario with every steering law
  pg = await page(1366, 768);
  await pg.click('[data-testid=run]');
  await waitStatus(pg, 'done');
  await pg.click('[data-testid=tab-drivers]');
  await pg.click('[data-testid=compare-run]');
  await pg.waitForFunction(() => document.querySelector('[data-testid=compare-table]') && document.querySelector('[data-testid=status]').textContent === 'done');
  await pg.screenshot({ path: path.join(out, 'drivers.png') });
  await pg.close();
  if (problems.length) console.error('console errors:', problems);
  console.log(`screenshots in ${out}`);
} finally {
  await browser.close();
  srv.server.close();
}
