// A live co-simulation watched in the browser: `serve --pipe --view` with a page open
// before the run starts, then `bondsim run --visual`.  The page's pose counter advances
// during the run; a second browser that opens mid-run gets the scene and the current
// pose at once; an unknown path gives 404 and an oversized WebSocket message is refused
// (its socket closed) while the run goes on; at the end every page holds the last STATE (the
// CSV's last row: time and joint values) and was closed normally.  Then
// `bondsim run --with-visual --view` passes the option on (its URL is printed).
import path from 'node:path';
import { env, Child, launchBrowser, openPage, waitUntil, tempDir, readCsv, check } from './support.mjs';

const dir = tempDir('view-live');
const script = path.join(env.source, 'scripts/abb_irb1600_12.scn');
const model = path.join(env.source, 'models/abb_irb1600.bgm');
const pipe = `bondsim-view-test-${process.pid}`;
const csv = path.join(dir, 'r.csv');

// Frames slow the run down to a few seconds (the visualizer renders 625 of them).
const serve = new Child(env.visual, ['serve', script, '--pipe', pipe, '--view', '0', '--frames', path.join(dir, 'f')]);
const browser = await launchBrowser();
let run;
try {
  await serve.waitFor(/^ready pipe/m);
  const [, url] = await serve.waitFor(/^view (\S+)$/m);
  const first = await openPage(browser, url);
  await waitUntil(first, () => window.bondsimReady === true);
  check(await first.evaluate(() => window.bondsimView.states === 0), 'before the run: the initial pose, no STATE yet');

  // --visual-timeout: the test holds the dynamics (SIGSTOP) for longer than the 5 s default.
  run = new Child(env.bondsim, ['run', model, '--visual', pipe, '--out', csv, '--visual-timeout', '120']);
  // The counter advances: increasing readings while the run goes on.  The test paces
  // the dynamics (SIGCONT, a newly drawn pose, SIGSTOP), so the run is still going at
  // each reading however the machine's load shares the cores out.
  const seen = [];
  const step = async () => {
    run.kill('SIGCONT');
    const before = await first.evaluate(() => window.bondsimView.posesDrawn);
    await waitUntil(first, (n) => window.bondsimView.posesDrawn > n && window.bondsimView.states > 0, before);
    run.kill('SIGSTOP');
    seen.push(await first.evaluate(() => [window.bondsimView.posesDrawn, window.bondsimView.t]));
  };
  await step();

  // Mid-run (the dynamics held, so the run cannot end meanwhile): a late browser, a
  // 404, an oversized message.
  const late = await openPage(browser, url);
  await waitUntil(late, () => window.bondsimReady === true);
  const lateT = await late.evaluate(() => window.bondsimView.t);
  check(lateT > 0 && lateT < 25, `a browser opened mid-run starts at the current pose (t = ${lateT} s)`);
  // The refusals from a page of their own (they log console errors by design).
  const probe = await openPage(browser, url);
  const status = await probe.evaluate(async () => (await fetch('/no/such/file.js')).status);
  check(status === 404, `an unknown path gives 404 (${status})`);
  const closed = await probe.evaluate(() => new Promise((resolve) => {
    const ws = new WebSocket(`ws://${location.host}/ws${location.search}`);
    ws.onopen = () => ws.send('x'.repeat(4096));
    ws.onclose = (e) => resolve(e.code);
  }));
  // The server sends close 1009 and tears the connection down; Chromium reports 1009
  // when the whole message had left it first, else 1006 (the C++ test reads the 1009).
  await serve.waitFor(/exceeded the locally configured limit/, 'err');
  check(closed === 1009 || closed === 1006, `an oversized message closes that socket (${closed})`);
  const after = seen[0][0];
  await first.bringToFront();  // a page behind others gets no animation frames
  await step();
  await step();
  run.kill('SIGCONT');
  check(seen[0][0] < seen[1][0] && seen[1][0] < seen[2][0] && seen[0][1] < seen[2][1],
        `pose counter advances during the run: ${JSON.stringify(seen)}`);

  const r = await run.done();
  check(r.code === 0, `the run goes on and ends well (exit ${r.code})`);
  const s = await serve.done();
  check(s.code === 0, `serve ends with the session (exit ${s.code})`);

  const { header, rows } = readCsv(csv);
  const last = rows[rows.length - 1];
  const qCols = [1, 2, 3, 4, 5, 6].map((j) => header.indexOf(`q${j}_rad`));
  for (const page of [first, late]) {
    await waitUntil(page, () => window.bondsimView.ended === true);
    const v = await page.evaluate(() => ({ ...window.bondsimView, delays: undefined }));
    check(v.closeCode === 1000, `page closed normally at the end (${v.closeCode} ${v.closeReason})`);
    check(v.t === last[0], `the page's last pose is the last STATE's time ${v.t} = ${last[0]}`);
    // The CSV holds shortest round-trip decimals of the same doubles the STATE carried.
    check(qCols.every((c, j) => v.q[j] === last[c]), `and its joint values ${JSON.stringify(v.q)}`);
    check(page.errors.length === 0, `no console errors (${page.errors.join(' | ')})`);
  }
  check((await first.evaluate(() => window.bondsimView.posesDrawn)) > after, 'the first page went on drawing after the refusals');

  // `bondsim run --with-visual --view` passes the option to the visualizer it starts.
  const withVisual = new Child(env.bondsim, ['run', path.join(env.source, 'models/impact_pendulum.bgm'), '--with-visual',
    path.join(env.source, 'scripts/impact_pendulum_v1.scn'), '--view', '0', '--out', path.join(dir, 'p.csv')]);
  const w = await withVisual.done();
  check(w.code === 0 && /view http:\/\/127\.0\.0\.1:\d+\//.test(withVisual.err),
        `run --with-visual --view: the visualizer served the viewer (exit ${w.code})`);
} finally {
  await browser.close();
  run?.kill();
  serve.kill();
}
