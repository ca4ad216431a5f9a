// What the browser tests share: the programs as child processes (waiting for a line
// they print, never for a fixed time), headless Chromium through playwright-core with
// the system's browser (SwiftShader WebGL), console errors collected, and pictures
// compared inside the browser (it decodes the PNGs).
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const require = createRequire(import.meta.url);
export const env = {
  visual: process.env.BONDSIM_VISUAL_EXE,
  bondsim: process.env.BONDSIM_EXE,
  source: process.env.BONDSIM_SOURCE_DIR,
  chromium: process.env.BONDSIM_CHROMIUM || '/usr/bin/chromium',
};
for (const [k, v] of Object.entries(env)) if (!v) throw new Error(`environment: ${k} not set (run through ctest)`);
const { chromium } = require(process.env.BONDSIM_PLAYWRIGHT_CORE);

// Every wait has a bound, so a broken run fails instead of hanging.
export const LONG = 60000;

export function tempDir(name) {
  return fs.mkdtempSync(path.join(os.tmpdir(), `bondsim-${name}-`));
}

export class Child {
  constructor(exe, args, options = {}) {
    this.args = args;
    this.out = '';
    this.err = '';
    this.proc = spawn(exe, args, { stdio: ['ignore', 'pipe', 'pipe'], ...options });
    this.proc.stdout.on('data', (d) => { this.out += d; });
    this.proc.stderr.on('data', (d) => { this.err += d; });
    this.exited = new Promise((resolve) => this.proc.on('exit', (code, signal) => resolve({ code, signal })));
  }

  // The first match of `re` in stdout or stderr (`which`), once it has been printed.
  async waitFor(re, which = 'out', timeout = LONG) {
    const start = Date.now();
    for (;;) {
      const m = this[which].match(re);
      if (m) return m;
      if (this.proc.exitCode !== null || this.proc.signalCode !== null)
        throw new Error(`${path.basename(this.proc.spawnfile)} exited before printing ${re}:\n${this.out}\n${this.err}`);
      if (Date.now() - start > timeout) throw new Error(`no ${re} within ${timeout} ms:\n${this.out}\n${this.err}`);
      await this.#output();
    }
  }

  // Until more output or the exit (or a bound, to look again).
  #output() {
    return new Promise((resolve) => {
      const p = this.proc;
      const done = () => {
        clearTimeout(timer);
        p.stdout.off('data', done);
        p.stderr.off('data', done);
        p.off('exit', done);
        resolve();
      };
      const timer = setTimeout(done, 250);
      p.stdout.on('data', done);
      p.stderr.on('data', done);
      p.on('exit', done);
    });
  }

  async done(timeout = LONG) {
    let timer;
    const r = await Promise.race([this.exited, new Promise((_, reject) => {
      timer = setTimeout(() => reject(new Error(`still running after ${timeout} ms: ${this.args.join(' ')}\n${this.err}`)),
                         timeout);
    })]);
    clearTimeout(timer);
    return r;
  }

  kill(signal = 'SIGTERM') { if (this.proc.exitCode === null) this.proc.kill(signal); }
}

export async function launchBrowser() {
  return chromium.launch({
    executablePath: env.chromium,
    headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
}

// A page of 640x480 CSS pixels at one device pixel per CSS pixel, whose console errors
// and uncaught exceptions are collected in page.errors.
export async function openPage(browser, url) {
  const page = await browser.newPage({ viewport: { width: 640, height: 480 }, deviceScaleFactor: 1 });
  page.errors = [];
  page.on('console', (m) => { if (m.type() === 'error') page.errors.push(m.text()); });
  page.on('pageerror', (e) => page.errors.push(String(e)));
  await page.goto(url);
  return page;
}

export async function waitUntil(page, fn, arg, timeout = LONG) {
  await page.waitForFunction(fn, arg, { timeout, polling: 'raf' });
}

// Silhouettes (pixels more than `threshold` levels from the background in some
// channel; the background is each picture's top-left pixel) of two PNGs of the same
// size, compared in the browser: intersection over union, the share of non-background
// pixels, and the mean channel difference over the pixels both cover.
export async function comparePictures(page, pngA, pngB, threshold = 24) {
  return page.evaluate(async ({ a, b, threshold }) => {
    const pixels = async (b64) => {
      const blob = await (await fetch(`data:image/png;base64,${b64}`)).blob();
      const bitmap = await createImageBitmap(blob);
      const c = new OffscreenCanvas(bitmap.width, bitmap.height);
      const g = c.getContext('2d');
      g.drawImage(bitmap, 0, 0);
      return { w: bitmap.width, h: bitmap.height, d: g.getImageData(0, 0, bitmap.width, bitmap.height).data };
    };
    const A = await pixels(a), B = await pixels(b);
    if (A.w !== B.w || A.h !== B.h) return { error: `sizes ${A.w}x${A.h} and ${B.w}x${B.h}` };
    const mask = (P) => {
      const m = new Uint8Array(P.w * P.h);
      for (let i = 0; i < m.length; ++i) {
        let far = false;
        for (let c = 0; c < 3; ++c) if (Math.abs(P.d[4 * i + c] - P.d[c]) > threshold) far = true;
        m[i] = far ? 1 : 0;
      }
      return m;
    };
    const ma = mask(A), mb = mask(B);
    let inter = 0, union = 0, na = 0, diff = 0;
    for (let i = 0; i < ma.length; ++i) {
      if (ma[i] && mb[i]) {
        ++inter;
        for (let c = 0; c < 3; ++c) diff += Math.abs(A.d[4 * i + c] - B.d[4 * i + c]);
      }
      if (ma[i] || mb[i]) ++union;
      na += ma[i];
    }
    return { iou: union ? inter / union : 1, coverA: na / ma.length, meanDiff: inter ? diff / (3 * inter) : 0 };
  }, { a: pngA.toString('base64'), b: pngB.toString('base64'), threshold });
}

export function readCsv(file) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
  const header = lines[0].split(',');
  return { header, rows: lines.slice(1).map((l) => l.split(',').map(Number)) };
}

export function check(condition, message) {
  if (!condition) throw new Error(message);
  console.log(`ok: ${message}`);
}
