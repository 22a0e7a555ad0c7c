// The studio's screenshots for the README, in chromium against a real server: a solved run
// on the lab map (legend, caption, result, GP panel, plots) at 1920x1080, 1366x768 and
// 1024x768, and a paused run mid-search (the window's candidates, the connection attempts).
//
//   node docs/studio/screenshots.mjs build/server/bowconnect-server .     (writes docs/studio/*.png)
import path from 'node:path';
import { startServer, launchBrowser, waitStatus } from '../../tests/web/support/harness.mjs';

const [serverBin, src] = process.argv.slice(2);
const out = path.join(src, 'docs/studio');
const { server, base } = await startServer(serverBin, src);
const browser = await launchBrowser();
try {
  for (const [w, h] of [[1920, 1080], [1366, 768], [1024, 768]]) {
    const page = await browser.newPage({ viewport: { width: w, height: h } });
    await page.goto(`${base}/?map=forest&seed=3&deterministic=true&still=true`);
    await waitStatus(page, /^ready$/);
    await page.click('#plan');
    await waitStatus(page, /solved$/, 60000);
    await page.screenshot({ path: path.join(out, `solved-${w}x${h}.png`) });
    await page.close();
  }
  const page = await browser.newPage({ viewport: { width: 1920, height: 1080 } });
  await page.goto(`${base}/?map=bugtrap&seed=2&deterministic=true&paused=true`);
  await waitStatus(page, /^ready$/);
  await page.click('#plan');
  await waitStatus(page, /paused/);
  for (let i = 0; i < 12; i++) {
    await page.getByTestId('step-button').click();
    await page.waitForTimeout(150);
  }
  await page.screenshot({ path: path.join(out, 'paused-1920x1080.png') });
  await page.close();
} finally {
  await browser.close();
  server.kill('SIGTERM');
}
console.log(`screenshots written to ${out}`);
