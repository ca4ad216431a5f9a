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
// A program run through bash, whose `times` builtin then prints the CPU time (user and
// system) the program used, on stderr after a line "CPU" (the shell's own, then its
// children's).
const timedChild = (exe, args) =>
  new Child('/bin/bash', ['-c', '"$0" "$@"; rc=$?; echo CPU >&2; times >&2; exit $rc', exe, ...args]);
const cpuOf = (child) => {
  const m = child.err.match(/CPU\n.*\n(\d+)m([\d.]+)s (\d+)m([\d.]+)s/);
  if (!m) throw new Error(`no CPU time in:\n${child.err}`);
  return 60 * Number(m[1]) + Number(m[2]) + 60 * Number(m[3]) + Number(m[4]);
};
const median = (v) => { const s = [...v].sort((a, b) => a - b); return s.length ? s[Math.floor((s.length - 1) / 2)] : NaN; };
const quantile = (v, q) => { const s = [...v].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.floor(q * s.length))]; };

const browser = await launchBrowser();
const times = { without: [], socket: [], with: [] };
const cpu = { without: [], socket: [], with: [] };
const label = { without: 'without a browser', socket: 'a bare WebSocket client', with: 'with a browser' };
const pages = [];
for (let r = 0; r < reps; ++r) {
  const order = ['without', 'socket', 'with'];
  for (const config of r % 2 ? order.reverse() : order) {
    const watch = config !== 'without';
    // The browser is attached before the run starts (a page takes seconds to load on a
    // loaded machine), so the visualizer is started apart, as `serve`, in both cases.
    const frames = path.join(dir, `f${r}${watch}`);
    const pipe = `bondsim-bench-view-${process.pid}-${r}-${watch}`;
    const serve = timedChild(env.visual, ['serve', script, '--pipe', pipe, '--frames', frames, '--fps', '25', ...camera,
                                         ...(watch ? ['--view', '0'] : [])]);
    await serve.waitFor(/^ready pipe/m);
    let page, socket;
    if (watch) {
      const [, url] = await serve.waitFor(/^view (\S+)$/m);
      if (config === 'with') {
        page = await openPage(browser, url);
        await page.waitForFunction(() => window.bondsimReady === true, null, { timeout: 60000 });
      } else {
        // The server's whole cost without the page's drawing on these cores (as for a
        // browser on another computer): a socket in a blank page that only counts.
        socket = await openPage(browser, `${url}no-such-page.html`);
        await socket.evaluate((u) => new Promise((resolve) => {
          window.counted = 0;
          window.socketClosed = false;
          const ws = new WebSocket(u.replace('http:', 'ws:').replace(/\/(\?|$)/, '/ws$1'));
          ws.onmessage = () => { if (++window.counted === 3) resolve(); };
          ws.onclose = () => { window.socketClosed = true; };
        }), url);
      }
    }
    const start = process.hrtime.bigint();
    const run = timedChild(env.bondsim, ['run', model, '--visual', pipe, '--out', path.join(dir, 'r.csv')]);
    const { code } = await run.done(600000);
    const s = await serve.done(600000);  // its last frames written
    const seconds = Number(process.hrtime.bigint() - start) / 1e9;
    if (code !== 0 || s.code !== 0) throw new Error(`run failed:\n${run.err}\n${serve.err}`);
    times[config].push(seconds);
    cpu[config].push(cpuOf(serve) + cpuOf(run));
    if (page) {
      await page.waitForFunction(() => window.bondsimView.ended, null, { timeout: 60000 });
      pages.push(await page.evaluate(() => ({
        delays: window.bondsimView.delays, drawn: window.bondsimView.posesDrawn,
        received: window.bondsimView.posesReceived, bytes: window.bondsimView.poseBytes,
        first: window.bondsimView.firstPoseMs, last: window.bondsimView.lastPoseMs,
      })));
      await page.close();
    }
    if (socket) {
      await socket.waitForFunction(() => window.socketClosed, null, { timeout: 60000 });
      await socket.close();
    }
    fs.rmSync(frames, { recursive: true, force: true });
    console.error(`round ${r + 1}/${reps} ${label[config]}: ${seconds.toFixed(2)} s, CPU ${cpu[config].at(-1).toFixed(2)} s`);
  }
}
await browser.close();

const delays = pages.flatMap((p) => p.delays);
// The first pose is the initial one, before the run; the rate counts the run's.
const rate = pages.map((p) => (p.received - 2) / ((p.last - p.first) / 1000));
const row = (config) => {
  const w = median(times[config]), c = median(cpu[config]);
  const w0 = median(times.without), c0 = median(cpu.without);
  return `${label[config].padEnd(40)} wall ${w.toFixed(2)} s (ratio ${(w / w0).toFixed(3)}), ` +
         `CPU of serve + run ${c.toFixed(2)} s (ratio ${(c / c0).toFixed(3)})`;
};
console.log(`IRB 1600 main-job co-simulation (25 s, 625 frames; serve + run --visual, to the end of both), medians of ${reps} interleaved rounds:`);
console.log(`  ${row('without')}`);
console.log(`  ${row('socket')}   (no drawing on these cores, as a browser on another computer)`);
console.log(`  ${row('with')}   (target: wall ratio <= 1.05)`);
console.log(`  bytes per pose update: ${median(pages.map((p) => p.bytes))} (WebSocket payload; + 4 bytes of frame header)`);
console.log(`  pose updates per second drawn while running: ${median(rate).toFixed(1)} (at most 60)`);
console.log(`  STATE to drawn pose: median ${median(delays).toFixed(1)} ms, 90th percentile ${quantile(delays, 0.9).toFixed(1)} ms ` +
            `over ${delays.length} poses (target median <= 50 ms)`);
fs.rmSync(dir, { recursive: true, force: true });
