// Browser test of usvplan's HTML replay page (docs/pictures.md): opens the page in headless
// Chromium (Debian's /usr/bin/chromium, driven by playwright-core), fails on any console error,
// page error or network request, moves the time slider through window.replay.setTime and checks
// that the own ship moved on the canvas. Usage:
//   node tests/replay_browser_test.mjs REPLAY.html [SCREENSHOT.png]
// Exit code 0 = pass, 1 = a check failed, 2 = bad usage.
import { chromium } from 'playwright-core';
import { mkdtempSync, rmSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [file, screenshot] = process.argv.slice(2);
if (!file || !existsSync(file)) {
  console.error('usage: node replay_browser_test.mjs REPLAY.html [SCREENSHOT.png]' + (file ? ` (no such file: ${file})` : ''));
  process.exit(2);
}

const failures = [];
const check = (ok, what) => { if (!ok) failures.push(what); console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`); };

// A fresh profile each run (playwright passes it to Chromium as --user-data-dir).
const profile = mkdtempSync(join(tmpdir(), 'usvplan-chromium-'));
const browser = await chromium.launchPersistentContext(profile, {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  viewport: { width: 1400, height: 900 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
try {
  const page = browser.pages()[0] || await browser.newPage();
  const errors = [];
  page.on('console', m => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', e => errors.push(`page error: ${e.message}`));
  // The page is self-contained: anything but the file itself and inline data is a defect.
  page.on('request', r => {
    const u = r.url();
    if (!u.startsWith('file:') && !u.startsWith('data:')) errors.push(`network request: ${u}`);
  });
  await page.goto(pathToFileURL(resolve(file)).href, { waitUntil: 'load' });
  await page.waitForFunction(() => window.replay !== undefined, null, { timeout: 10000 });

  const duration = await page.evaluate(() => window.replay.duration);
  check(typeof duration === 'number' && duration > 0, `replay.duration is positive (${duration} s)`);
  const p0 = await page.evaluate(() => { window.replay.setTime(0); return window.replay.ownPosition(); });
  const mid = duration / 2;
  const p1 = await page.evaluate(t => { window.replay.setTime(t); return window.replay.ownPosition(); }, mid);
  check(p0 !== null && p1 !== null, 'ownPosition() gives a position');
  if (p0 && p1) {
    const moved = Math.hypot(p1.x - p0.x, p1.y - p0.y);
    check(moved > 5, `own ship moved ${moved.toFixed(1)} px between t = 0 and t = ${mid.toFixed(1)} s`);
    const box = await page.locator('#map').boundingBox();
    check(p1.x >= 0 && p1.y >= 0 && p1.x <= box.width && p1.y <= box.height, 'own position lies on the canvas');
  }
  const slider = await page.evaluate(() => Number(document.getElementById('time').value));
  check(Math.abs(slider - mid) < 0.11, `the time slider follows setTime (${slider})`);
  // The slider drives the replay too (as a user would move it).
  await page.evaluate(t => { const s = document.getElementById('time'); s.value = String(t); s.dispatchEvent(new Event('input')); }, duration);
  check(Math.abs((await page.evaluate(() => window.replay.time())) - duration) < 0.11, 'moving the slider sets the time');
  // Play advances the clock.
  await page.evaluate(() => { window.replay.setTime(0); window.replay.play(); });
  await page.waitForTimeout(600);
  const played = await page.evaluate(() => { const t = window.replay.time(); window.replay.pause(); return t; });
  check(played > 0, `play advances time (t = ${played.toFixed(2)} s after 0.6 s)`);
  // The canvas shows something: not a blank page.
  const inked = await page.evaluate(() => {
    const c = document.getElementById('map'), g = c.getContext('2d');
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4 * 97) if (d[i + 3] > 0 && (d[i] < 200 || d[i + 1] < 200)) n++;
    return n;
  });
  check(inked > 100, `the canvas has drawing on it (${inked} sampled dark pixels)`);
  if (screenshot) {
    await page.evaluate(t => window.replay.setTime(t), mid);
    await page.screenshot({ path: screenshot });
    console.log(`screenshot: ${screenshot}`);
  }
  check(errors.length === 0, 'no console errors, page errors or network requests' + (errors.length ? ':\n  ' + errors.join('\n  ') : ''));
} finally {
  await browser.close();
  rmSync(profile, { recursive: true, force: true });
}
if (failures.length) {
  console.error(`replay browser test: ${failures.length} check(s) failed`);
  process.exit(1);
}
console.log('replay browser test: all checks passed');
