// The page in a replay (`bondsim-visual view --trajectory`): it loads with no console
// error and draws a non-blank picture; at a given t and camera its picture matches
// `bondsim-visual render` of the same pose and options, silhouette IoU >= 0.95 (the
// issue's bound; measured values are printed), once with the default framing against a
// frame of `render --trajectory` at the same fps and once with every camera option given
// against `render --pose`.  With BONDSIM_VIEW_SCREENSHOT set it also saves the
// documentation's screenshot there.
import fs from 'node:fs';
import path from 'node:path';
import { env, Child, launchBrowser, openPage, waitUntil, comparePictures, tempDir, check } from './support.mjs';

const dir = tempDir('view-replay');
const script = path.join(env.source, 'scripts/abb_irb1600_12.scn');
// Three rows; t = 0.5 s is the middle row itself, so no interpolation is involved.
const deg = (d) => (d * Math.PI) / 180;
const rows = [[0, 0, 0, 0, 0, 0, 0], [0.5, 40, -30, 25, 30, 45, 10], [1, -30, 20, -10, 0, -45, 0]];
const csv = path.join(dir, 'r.csv');
fs.writeFileSync(csv, 't_s,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad\n' +
  rows.map(([t, ...q]) => [t, ...q.map(deg)].join(',')).join('\n') + '\n');

const render = async (args) => {
  const r = new Child(env.visual, ['render', script, ...args]);
  const { code } = await r.done();
  if (code !== 0) throw new Error(`render ${args.join(' ')} failed:\n${r.err}`);
};

const server = new Child(env.visual, ['view', script, '--trajectory', csv, '--view', '0', '--fps', '2']);
const browser = await launchBrowser();
try {
  const [, url] = await server.waitFor(/^view (\S+)$/m);

  // Default view, overlays on: no console error, a picture with the robot in it.
  const page = await openPage(browser, url);
  await waitUntil(page, () => window.bondsimReady === true);
  const shot = await page.screenshot();
  check(page.errors.length === 0, `no console errors (${page.errors.join(' | ')})`);
  const blank = await page.evaluate(() => {
    const c = document.getElementById('view');
    const g = document.createElement('canvas');
    g.width = c.width; g.height = c.height;
    const x = g.getContext('2d');
    x.drawImage(c, 0, 0);
    const d = x.getImageData(0, 0, g.width, g.height).data;
    let differ = 0;
    for (let i = 0; i < d.length; i += 4)
      if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 30) ++differ;
    return differ / (d.length / 4);
  });
  check(blank > 0.01, `canvas not blank: ${(100 * blank).toFixed(1)} % of pixels differ from the background`);
  check(await page.evaluate(() => window.bondsimView.t === 0), 'replay starts at its first row');

  // At t = 0.5 s with the default framing: frame 1 of `render --trajectory --fps 2`.
  const cam = ['--azimuth', '30', '--elevation', '20'];
  await render(['--trajectory', csv, '--frames', path.join(dir, 'frames'), '--fps', '2', ...cam]);
  const p2 = await openPage(browser, `${url}${url.includes('?') ? '&' : '?'}t=0.5&azimuth=30&elevation=20&ui=0`);
  await waitUntil(p2, () => window.bondsimReady === true);
  check(await p2.evaluate(() => window.bondsimView.t === 0.5), 'the page shows the t asked for');
  const a = await comparePictures(p2, await p2.screenshot(), fs.readFileSync(path.join(dir, 'frames/frame_00001.png')));
  console.log(`default framing: IoU ${a.iou.toFixed(4)}, coverage ${(100 * a.coverA).toFixed(1)} %, ` +
              `mean channel difference inside ${a.meanDiff.toFixed(2)} levels`);
  check(a.iou >= 0.95 && a.coverA > 0.02, `silhouette IoU ${a.iou.toFixed(4)} >= 0.95 against render --trajectory`);

  // Every camera option given, a background of its own: against `render --pose`.
  const opts = { azimuth: -50, elevation: 35, distance: 3800, target: '200,600,100', fov: 40, background: '0.9,0.9,0.85' };
  const q = rows[2].slice(1);
  await render(['--pose', q.join(','), '--out', path.join(dir, 'pose.png'),
                ...Object.entries(opts).flatMap(([k, v]) => [`--${k}`, String(v)])]);
  const query = new URLSearchParams({ t: '1', ui: '0', ...Object.fromEntries(Object.entries(opts).map(([k, v]) => [k, String(v)])) });
  const p3 = await openPage(browser, `${url}${url.includes('?') ? '&' : '?'}${query}`);
  await waitUntil(p3, () => window.bondsimReady === true);
  const b = await comparePictures(p3, await p3.screenshot(), fs.readFileSync(path.join(dir, 'pose.png')));
  console.log(`given camera: IoU ${b.iou.toFixed(4)}, coverage ${(100 * b.coverA).toFixed(1)} %, ` +
              `mean channel difference inside ${b.meanDiff.toFixed(2)} levels`);
  check(b.iou >= 0.95 && b.coverA > 0.02, `silhouette IoU ${b.iou.toFixed(4)} >= 0.95 against render --pose`);
  check(p2.errors.length === 0 && p3.errors.length === 0, 'no console errors with URL parameters');

  // The replay controls: play advances the time, pause holds it, the slider seeks.
  await page.click('#play');
  await waitUntil(page, () => window.bondsimView.t > 0.05);
  await page.click('#play');
  const held = await page.evaluate(() => new Promise((resolve) => {
    const t = window.bondsimView.t; // a few frames later it is the same
    let n = 0;
    const f = () => (++n < 10 ? requestAnimationFrame(f) : resolve([t, window.bondsimView.t]));
    requestAnimationFrame(f);
  }));
  check(held[0] > 0 && held[0] === held[1], `play advances the time and pause holds it (${held})`);
  await page.selectOption('#speed', '4');
  await page.$eval('#slider', (el) => { el.value = '0.75'; el.dispatchEvent(new Event('input')); });
  await waitUntil(page, () => window.bondsimView.t === 0.75);
  check(page.errors.length === 0, 'the slider seeks to 0.75 s');

  if (process.env.BONDSIM_VIEW_SCREENSHOT) {
    const p4 = await openPage(browser, `${url}${url.includes('?') ? '&' : '?'}t=0.5&azimuth=30&elevation=20&grid=1`);
    await waitUntil(p4, () => window.bondsimReady === true);
    await p4.screenshot({ path: process.env.BONDSIM_VIEW_SCREENSHOT });
    console.log(`wrote ${process.env.BONDSIM_VIEW_SCREENSHOT}`);
  }
  void shot;

  // A contact scene: arrows while the rim is in the ground (the V1 contact pendulum
  // at -11 deg), none far from it (40 deg).
  const pcsv = path.join(dir, 'p.csv');
  fs.writeFileSync(pcsv, `t_s,q1_rad\n0,${deg(40)}\n1,${deg(-11)}\n`);
  const contact = new Child(env.visual, ['view', path.join(env.source, 'scripts/impact_pendulum_v1_contact.scn'),
                                         '--trajectory', pcsv, '--view', '0']);
  try {
    const [, curl] = await contact.waitFor(/^view (\S+)$/m);
    const counts = [];
    for (const t of ['0', '1']) {
      const p = await openPage(browser, `${curl}${curl.includes('?') ? '&' : '?'}t=${t}`);
      await waitUntil(p, () => window.bondsimReady === true);
      counts.push(await p.evaluate(() => window.bondsimView.contacts));
      check(p.errors.length === 0, `contact scene at t = ${t}: no console errors`);
    }
    check(counts[0] === 0 && counts[1] > 0, `contact arrows only in contact (${counts})`);
  } finally {
    contact.kill('SIGTERM');
  }
} finally {
  await browser.close();
  server.kill('SIGTERM');
}
const { code } = await server.done();
check(code === 0, `view exits 0 on SIGTERM (${code})`);
fs.rmSync(dir, { recursive: true, force: true });
