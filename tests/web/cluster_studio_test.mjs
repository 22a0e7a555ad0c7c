// The studio through the balancer of the scaled-out server (deploy/cluster: Redis, HAProxy,
// three replicas): its requests and its stream land on different replicas, and a newcomer
// sees nothing of it. Exits 77 (skipped) when redis-server or haproxy is missing.
//
//   node tests/web/cluster_studio_test.mjs SERVER_BINARY SOURCE_DIR
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launchBrowser, suite, waitStatus, statusOf } from './support/harness.mjs';

const [serverBin, src] = process.argv.slice(2);
for (const tool of ['redis-server', 'haproxy']) {
  if (spawnSync('sh', ['-c', `command -v ${tool}`]).status !== 0) {
    console.log(`SKIPPED: ${tool} not installed (Debian packages redis-server, haproxy; scripts/test installs them)`);
    process.exit(77);
  }
}
const folder = mkdtempSync(join(tmpdir(), 'bowc-cluster-studio-'));
const cluster = join(src, 'deploy', 'cluster');
const up = spawnSync('python3', [cluster, 'up', folder, '--replicas', '3', '--server', serverBin, '--', '--quiet'], { stdio: 'inherit' });
assert.equal(up.status, 0, 'deploy/cluster up failed');
const state = JSON.parse(readFileSync(join(folder, 'cluster.json'), 'utf8'));
const base = `http://127.0.0.1:${state.http}`;
const stopCluster = {
  kill() {
    spawnSync('python3', [cluster, 'down', folder], { stdio: 'inherit' });
    rmSync(folder, { recursive: true, force: true });
  },
};
const browser = await launchBrowser();
const { check, finish } = suite('cluster studio', browser, stopCluster);
const runId = async (page) => /^run ([0-9a-f]+)/.exec(await statusOf(page))[1];
const owner = async (id) => (await (await fetch(`${base}/api/runs/${id}`)).json()).replica;

await check('1: a fresh page plans the default map through the balancer, whichever replica runs it', async (page) => {
  const owners = new Set();
  for (let i = 0; i < 3; i++) {
    await page.goto(`${base}/`);
    await waitStatus(page, /^ready$/);
    await page.getByTestId('run-button').click();
    await waitStatus(page, /solved$/, 60000);
    owners.add(await owner(await runId(page)));
  }
  // Round robin: the three runs were created on more than one replica, and each page's
  // stream came from whichever replica the balancer chose for it.
  assert.ok(owners.size >= 2, `every run on ${[...owners]}`);
});

await check('2: a paused run is stepped and resumed through the balancer (its commands reach its replica)', async (page) => {
  await page.goto(`${base}/?map=forest&paused=true&deterministic=true`);
  await waitStatus(page, /^ready$/);
  await page.click('#plan');
  await waitStatus(page, /paused/);
  for (let i = 0; i < 3; i++) {
    await page.getByTestId('step-button').click();
    await page.waitForTimeout(200);
  }
  await page.waitForFunction(() => Number(/of (\d+)/.exec(document.getElementById('scrub-label').textContent)?.[1]) > 2);
  assert.match(await statusOf(page), /paused/);
  await page.getByTestId('play-pause').click();
  await waitStatus(page, /solved$/, 60000);
  const health = await Promise.all([0, 1, 2].map(async () => (await (await fetch(`${base}/api/health`)).json()).cluster));
  assert.ok(health.every((h) => h.redis === 'ok'), JSON.stringify(health));
});

await finish();
