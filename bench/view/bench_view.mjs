// bench/view/run.sh's measurements (see there).  Uses the tests' process and browser
// helpers (tests/view/browser/support.mjs).
import fs from 'node:fs';
import path from 'node:path';
import { env, Child, launchBrowser, openPage, tempDir } from '../../tests/view/browser/support.mjs';

const reps = Number(process.argv[2] ?? 5);
const dir = tempDir('bench-view');
const model = path.join(env.source, 'models/abb_irb1600.bgm');
const script = path.join(env.source, 'scripts/abb_irb1600_12.scn');
const camera = ['--azimuth', '35', '--elevation', '20', '--distance', '4200', '--target', '0,700,0'];
const median = (v) => { const s = [...v].sort((a, b) => a - b); return s.length ? s[Math.floor((s.length - 1) / 2)] : NaN; };
const quantile = (v, q) => { const s = [...v].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.floor(q * s.length))]; };

const browser = await launchBrowser();
const times = { without: [], with: [] };
const pages = [];
for (let r = 0; r < reps; ++r) {
  for (const watch of r % 2 ? [true, false] : [false, true]) {
    const frames = path.join(dir, `f${r}${watch}`);
    const args = ['run', model, '--with-visual', script, '--frames', frames, '--fps', '25', '--out', path.join(dir, 'r.csv'),
                  ...camera.flatMap((c) => [`--visual-option=${c}`]), ...(watch ? ['--view', '0'] : [])];
    const start = process.hrtime.bigint();
    const run = new Child(env.bondsim, args);
    let page;
    if (watch) {
      const [, url] = await run.waitFor(/view (http:\S+)/, 'err');
      page = await openPage(browser, url);
    }
    const { code } = await run.done(600000);
    const seconds = Number(process.hrtime.bigint() - start) / 1e9;
    if (code !== 0) throw new Error(`run failed:\n${run.err}`);
    times[watch ? 'with' : 'without'].push(seconds);
    if (page) {
      await page.waitForFunction(() => window.bondsimView.ended, null, { timeout: 60000 });
      pages.push(await page.evaluate(() => ({
        delays: window.bondsimView.delays, drawn: window.bondsimView.posesDrawn,
        received: window.bondsimView.posesReceived, bytes: window.bondsimView.poseBytes,
        first: window.bondsimView.firstPoseMs, last: window.bondsimView.lastPoseMs,
      })));
      await page.close();
    }
    fs.rmSync(frames, { recursive: true, force: true });
    console.error(`round ${r + 1}/${reps} ${watch ? 'with' : 'without'} a browser: ${seconds.toFixed(2)} s`);
  }
}
await browser.close();

const delays = pages.flatMap((p) => p.delays);
const rate = pages.map((p) => (p.received - 1) / ((p.last - p.first) / 1000));
const w = median(times.with), wo = median(times.without);
console.log(`IRB 1600 main-job co-simulation (25 s, 625 frames), medians of ${reps} interleaved rounds:`);
console.log(`  without a browser  ${wo.toFixed(2)} s`);
console.log(`  with a browser     ${w.toFixed(2)} s   ratio ${(w / wo).toFixed(3)} (target <= 1.05)`);
console.log(`  bytes per pose update: ${median(pages.map((p) => p.bytes))} (WebSocket payload; + 4 bytes of frame header)`);
console.log(`  pose updates per second drawn while running: ${median(rate).toFixed(1)} (at most 60)`);
console.log(`  STATE to drawn pose: median ${median(delays).toFixed(1)} ms, 90th percentile ${quantile(delays, 0.9).toFixed(1)} ms ` +
            `over ${delays.length} poses (target median <= 50 ms)`);
fs.rmSync(dir, { recursive: true, force: true });
