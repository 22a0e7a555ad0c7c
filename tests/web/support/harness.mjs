// What every browser test of the studio needs: a real server on free ports serving the
// source tree's maps and web folder, Debian's chromium through playwright-core, and named
// checks that each get a fresh page and fail on any uncaught page error or console error.
import { spawn } from 'node:child_process';
import assert from 'node:assert/strict';
import { chromium } from 'playwright-core';

export async function startServer(serverBin, src, extraArgs = []) {
  const server = spawn(serverBin, ['--port', '0', '--ws-port', '0', '--maps', `${src}/maps`, '--web', `${src}/web`, '--quiet', ...extraArgs],
                       { stdio: ['ignore', 'ignore', 'pipe'] });
  const base = await new Promise((resolve, reject) => {
    let buf = '';
    server.stderr.on('data', (d) => {
      buf += d;
      for (const line of buf.split('\n')) {
        try {
          const j = JSON.parse(line);
          if (j.event === 'listening') resolve(j.http);
        } catch { /* not a JSON line yet */ }
      }
    });
    server.on('exit', (code) => reject(new Error(`server exited with ${code}: ${buf}`)));
    setTimeout(() => reject(new Error(`server did not start: ${buf}`)), 30000);
  });
  return { server, base };
}

// extraArgs: e.g. SwiftShader's flags for WebGL without a GPU.
export function launchBrowser(extraArgs = []) {
  return chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', ...extraArgs],
  });
}

// The page's URL as the page has it (page.url() learns of history.replaceState late).
export const href = (page) => page.evaluate(() => location.href);
export const statusOf = (page) => page.locator('#status').textContent();
export const waitStatus = (page, re, timeout = 30000) =>
  page.waitForFunction((s) => new RegExp(s).test(document.getElementById('status').textContent), re.source, { timeout });

// A screenshot of an element, decoded by the page itself: r, g, b, a per pixel.
export async function screenshotPixels(page, locator) {
  const png = (await locator.screenshot()).toString('base64');
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = Object.assign(document.createElement('canvas'), { width: img.width, height: img.height });
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    return Array.from(ctx.getImageData(0, 0, c.width, c.height).data);
  }, png);
}

// How much of a picture is drawn: distinct colours (5 bits a channel) and the share of
// pixels that are not near-white.
export function inkOf(px) {
  const colours = new Set();
  let ink = 0;
  for (let i = 0; i < px.length; i += 4) {
    colours.add(`${px[i] >> 3},${px[i + 1] >> 3},${px[i + 2] >> 3}`);
    if (px[i] < 235 || px[i + 1] < 235 || px[i + 2] < 235) ink++;
  }
  return { colours: colours.size, ink: ink / (px.length / 4) };
}

// Runs named checks, each on a new page (viewport large enough for the whole map), and
// ends the process: exit 1 when any failed.
export function suite(name, browser, server) {
  let failures = 0;
  return {
    async check(what, fn) {
      const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
      const errors = [];
      page.on('pageerror', (e) => errors.push(e.message));
      // Console errors count too (a failed module or resource load shows only there), except
      // the HTTP errors a check provokes on purpose (bad input answered 4xx).
      page.on('console', (m) => {
        if (m.type() === 'error' && !/status of 4\d\d/.test(m.text())) errors.push(`console: ${m.text()}`);
      });
      const t0 = Date.now();
      const took = () => `${((Date.now() - t0) / 1000).toFixed(1)} s`;
      try {
        await fn(page);
        assert.deepEqual(errors, [], 'uncaught page errors or console errors');
        console.log(`ok: ${what} (${took()})`);
      } catch (e) {
        failures++;
        console.error(`FAIL: ${what} after ${took()}: ${e.message} (status: ${await statusOf(page).catch(() => '?')}; ` +
                      `url ${await href(page).catch(() => '?')}; page errors: ${errors.join(' | ') || 'none'})`);
      } finally {
        await page.close();
      }
    },
    async finish() {
      await browser.close();
      server.kill('SIGTERM');
      if (failures) {
        console.error(`${failures} ${name} check(s) failed`);
        process.exit(1);
      }
      console.log(`${name}: all checks passed`);
    },
  };
}
