// A browser closed mid-run changes nothing the run writes: the CSV and every frame of
// the main job's co-simulation (IRB 1600, 25 s, 625 frames) watched by a browser that is
// closed mid-run are byte-equal to those of the same run with no viewer at all.
import fs from 'node:fs';
import path from 'node:path';
import { env, Child, launchBrowser, openPage, waitUntil, tempDir, check } from './support.mjs';

const dir = tempDir('view-close');
const script = path.join(env.source, 'scripts/abb_irb1600_12.scn');
const model = path.join(env.source, 'models/abb_irb1600.bgm');

async function cosim(name, watch) {
  const pipe = `bondsim-view-close-${process.pid}-${name}`;
  const frames = path.join(dir, name);
  const serve = new Child(env.visual, ['serve', script, '--pipe', pipe, '--frames', frames,
                                       ...(watch ? ['--view', '0'] : [])]);
  await serve.waitFor(/^ready pipe/m);
  let browser, page;
  if (watch) {
    const [, url] = await serve.waitFor(/^view (\S+)$/m);
    browser = await launchBrowser();
    page = await openPage(browser, url);
    await waitUntil(page, () => window.bondsimReady === true);
  }
  const run = new Child(env.bondsim, ['run', model, '--visual', pipe, '--out', path.join(dir, `${name}.csv`),
                                       '--visual-timeout', '120']);  // the test may hold it (SIGSTOP)
  if (watch) {
    // Mid-run: a few poses drawn, then the browser is gone (the whole process).  The
    // dynamics is held meanwhile (SIGSTOP), so the close cannot come after the run.
    // The whole 25 s with 625 frames takes seconds; the page draws a pose of the run
    // within a fraction of one.
    await waitUntil(page, () => window.bondsimView.states > 0);
    run.kill('SIGSTOP');
    const t = await page.evaluate(() => window.bondsimView.t);
    await browser.close();
    check(run.proc.exitCode === null && t < 25, `browser closed mid-run at t = ${t} s`);
    run.kill('SIGCONT');
  }
  const r = await run.done();
  const s = await serve.done();
  check(r.code === 0 && s.code === 0, `${name}: run and serve exit 0 (${r.code}, ${s.code})`);
  return frames;
}

const plain = await cosim('plain', false);
const watched = await cosim('watched', true);
const a = fs.readFileSync(path.join(dir, 'plain.csv')), b = fs.readFileSync(path.join(dir, 'watched.csv'));
check(a.length > 0 && a.equals(b), `CSV byte-equal (${a.length} bytes)`);
const names = fs.readdirSync(plain).sort();
check(names.length === 625 && JSON.stringify(names) === JSON.stringify(fs.readdirSync(watched).sort()),
      `the same ${names.length} frames`);
const differ = names.filter((n) => !fs.readFileSync(path.join(plain, n)).equals(fs.readFileSync(path.join(watched, n))));
check(differ.length === 0, `every frame byte-equal (${differ.slice(0, 3).join(', ')})`);
fs.rmSync(dir, { recursive: true, force: true });
