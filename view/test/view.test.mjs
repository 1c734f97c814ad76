// Browser test of a `tumble view` page in headless Chromium (Debian's /usr/bin/chromium), driven
// by playwright-core. Usage:
//   node view/test/view.test.mjs VIEW.html ATTITUDES.csv [SCREENSHOT_DIR]
// (a page and its attitudes as `tumble view`, `simulate`, `reproduce` or `invert` write them).
// Checks:
// - the page loads from file:// with every other request refused, and draws (the 3D canvas is not
//   blank);
// - the lightcurve cursor moves with the time slider;
// - the body's attitude read back from the page at three frames is the library's quaternion
//   (attitudes.csv): JSON carries the shortest digits that round-trip, and at a frame the page
//   copies the quaternion without arithmetic, so the two are equal exactly;
// - frames at two times give different pictures (screenshots saved to SCREENSHOT_DIR);
// - the PNG export gives a PNG; the observer's view moves the camera onto the observer's line.
import { chromium } from 'playwright-core';
import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { resolve, join } from 'node:path';

if (process.argv.length < 4) {
  console.error('usage: node view.test.mjs VIEW.html ATTITUDES.csv [SCREENSHOT_DIR]');
  process.exit(2);
}
const html = resolve(process.argv[2]);
const attitudes = resolve(process.argv[3]);
const shots = process.argv[4] ? resolve(process.argv[4]) : null;
const failures = [];
const check = (ok, what) => { console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`); if (!ok) failures.push(what); };

// attitudes.csv: frame,t_days,emission_days,qw,qx,qy,qz
const rows = readFileSync(attitudes, 'utf8').trim().split('\n').slice(1)
  .map((l) => l.split(',').map(Number));

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update',
    '--disable-sync'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 }, acceptDownloads: true });
  const refused = [];
  await page.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file:')) return route.continue();
    refused.push(url);
    return route.abort();
  });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto('file://' + html);
  await page.waitForFunction(() => window.tumbleView && (window.tumbleView.ready || window.tumbleView.error), null, { timeout: 30000 });
  const ready = await page.evaluate(() => window.tumbleView.ready);
  check(ready, `the page is ready (${await page.evaluate(() => window.tumbleView.error ?? 'WebGL up')})`);
  check(errors.length === 0, `no script errors ${errors.join('; ')}`);
  check(refused.length === 0, `nothing fetched beyond the file (${refused.length} requests refused)`);
  if (!ready) throw new Error('page not ready');

  const n = await page.evaluate(() => window.tumbleView.frameCount);
  check(n === rows.length, `frames: page ${n}, attitudes.csv ${rows.length}`);

  // Share of the 3D canvas's pixels that differ from the background, and the pixels themselves.
  const pixels = () => page.evaluate(() => {
    const c = document.getElementById('scene');
    const t = document.createElement('canvas');
    t.width = c.width; t.height = c.height;
    const x = t.getContext('2d');
    x.drawImage(c, 0, 0);
    const d = x.getImageData(0, 0, t.width, t.height).data;
    let lit = 0;
    for (let k = 0; k < d.length; k += 4) {
      if (Math.abs(d[k] - 13) + Math.abs(d[k + 1] - 16) + Math.abs(d[k + 2] - 23) > 24) lit++;
    }
    return { lit: lit / (d.length / 4), data: Array.from(d.filter((_, k) => k % 16 === 0)) };
  });
  const first = await pixels();
  check(first.lit > 0.01, `the 3D canvas draws: ${(100 * first.lit).toFixed(1)}% of pixels lit`);

  // The cursor follows the slider.
  const cursor0 = await page.evaluate(() => window.tumbleView.state().cursorX);
  const mid = Math.floor((n - 1) / 2);
  await page.evaluate((v) => {
    const s = document.getElementById('time');
    s.value = String(v);
    s.dispatchEvent(new Event('input'));
  }, mid);
  const st = await page.evaluate(() => window.tumbleView.state());
  check(st.frame === mid && st.cursorX > cursor0 + 10, `slider to frame ${mid}: cursor ${cursor0.toFixed(1)} -> ${st.cursorX.toFixed(1)} px`);

  // The attitude at three frames.
  for (const k of [0, Math.floor(n / 3), Math.floor((2 * n) / 3)]) {
    await page.evaluate((f) => window.tumbleView.setFrame(f), k);
    const q = (await page.evaluate(() => window.tumbleView.state())).quaternionWxyz;
    const want = rows[k].slice(3, 7);
    const diff = Math.max(...q.map((v, i) => Math.abs(v - want[i])));
    check(diff === 0, `frame ${k} (t = ${rows[k][1]} d): page quaternion [${q.map((v) => v.toFixed(6))}] matches the library's (max difference ${diff})`);
  }

  // Two times, two pictures.
  const shot = async (f, name) => {
    await page.evaluate((v) => window.tumbleView.setFrame(v), f);
    const png = await page.screenshot();
    if (shots) { mkdirSync(shots, { recursive: true }); writeFileSync(join(shots, name), png); }
    return { png, px: await pixels() };
  };
  const a = await shot(0, 'frame-first.png');
  const b = await shot(Math.floor(n / 4), 'frame-quarter.png');
  let differ = 0;
  for (let k = 0; k < a.px.data.length; k++) if (a.px.data[k] !== b.px.data[k]) differ++;
  check(!a.png.equals(b.png) && differ > 0.002 * a.px.data.length,
    `screenshots at frames 0 and ${Math.floor(n / 4)} differ (${(100 * differ / a.px.data.length).toFixed(1)}% of sampled canvas values)`);

  // PNG export.
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#png')]);
  const path = await download.path();
  const magic = readFileSync(path).subarray(0, 8).toString('hex');
  check(magic === '89504e470d0a1a0a', `the PNG export is a PNG (${download.suggestedFilename()})`);

  // The observer's view: the camera on the observer's line.
  await page.check('#observer');
  const onLine = await page.evaluate(() => window.tumbleView.cameraOnObserverLine());
  check(onLine < 1e-6, `view from the observer: camera off the observer's line by ${onLine.toExponential(2)} rad`);
} finally {
  await browser.close();
}
if (failures.length) { console.error(`${failures.length} check(s) failed`); process.exit(1); }
console.log('all view checks passed');
