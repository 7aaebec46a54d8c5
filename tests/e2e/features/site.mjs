// The site as a static host serves it: under a sub-path, isolated by its own service worker where
// the host sends no isolation headers, and opened again without network. Once, in the isolated run.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';

export default async function ({ browser, isolated, site, serveSite, normalsOf, consoleErrors, check }) {
  if (!isolated) return;
  // A fresh browser context each (the service worker and its copies are per context), its page
  // ready: normalsLab and a first frame (after the worker's one reload, where it reloads).
  const fresh = async () => {
    const context = await browser.newContext({ viewport: { width: 480, height: 360 } });
    const p = await context.newPage();
    p.on('pageerror', (e) => consoleErrors.push(String(e)));
    return { context, p };
  };
  const ready = (p) => p.waitForFunction(() => window.normalsLab && window.normalsLab.state() !== null, null, { timeout: 60000 })
    .then(() => p.evaluate(() => window.normalsLab.ready));
  const appScript = (p) => p.evaluate(() => [...document.scripts].map((s) => s.src.split('/').pop()).find((s) => s.startsWith('app')));

  await check('the site\'s bytes: each build\'s wasm and js, the page, the teaching set (within a budget)', async () => {
    const bytes = (name) => fs.statSync(path.join(site, name)).size;
    const meshes = fs.readdirSync(path.join(site, 'meshes')).reduce((sum, f) => sum + bytes(path.join('meshes', f)), 0);
    const page = ['index.html', 'normals-lab.js', 'service-worker.js', 'style.css'].reduce((sum, f) => sum + bytes(f), 0);
    const report = { 'app.wasm': bytes('app.wasm'), 'app.js': bytes('app.js'), 'app-threads.wasm': bytes('app-threads.wasm'),
                     'app-threads.js': bytes('app-threads.js') + bytes('app-threads.worker.js'), page, meshes };
    console.log(`     site bytes: ${JSON.stringify(report)}`);
    for (const build of ['app', 'app-threads']) assert.ok(report[`${build}.wasm`] < 1.6e6, `${build}.wasm: ${report[`${build}.wasm`]} bytes`);
  });

  await check('under a sub-path (as on GitHub Pages) the app loads, shows a shipped mesh and opens a link', async () => {
    const host = await serveSite(site, { isolation: false, prefix: '/some/sub/path/' });
    const { context, p } = await fresh();
    try {
      await p.goto(host.url);
      await ready(p);
      assert.equal(await p.evaluate(() => window.normalsLab.loadShipped('cube-small.obj')), null);
      assert.equal(await p.evaluate(() => window.normalsLab.state().mesh), 'file:cube-small.obj');
      await p.goto(host.url + '#mesh=torus:8:regular:1+flips:2:5&scheme=mean-curvature');
      await p.waitForFunction(() => window.normalsLab && window.normalsLab.state() && window.normalsLab.state().mesh === 'torus:8:regular:1+flips:2:5', null, { timeout: 60000 });
      assert.equal(await p.evaluate(() => window.normalsLab.state().scheme), 'mean-curvature');
    } finally {
      await context.close();
      host.close();
    }
  });

  await check('served without isolation headers, the service worker isolates the page: the pthreads build, the one-thread build\'s normals to the bit; ?coi=0 turns it off; a visit without network opens from its copies', async () => {
    const host = await serveSite(site, { isolation: false });
    const { context, p } = await fresh();
    try {
      const shape = 'icosphere:6:regular:1';  // two threads' worth of faces
      await p.goto(host.url + '?coi=0');
      await ready(p);
      assert.deepEqual([await p.evaluate(() => window.crossOriginIsolated), await appScript(p)], [false, 'app.js']);
      assert.ok(await p.evaluate((id) => window.normalsLab.loadShape(id), shape));
      const oneThread = await normalsOf(p);
      await p.goto(host.url);  // registers the worker, reloads once under it
      await p.waitForFunction(() => window.crossOriginIsolated && window.normalsLab && window.normalsLab.state() !== null, null, { timeout: 60000 });
      await ready(p);
      assert.equal(await appScript(p), 'app-threads.js');
      assert.ok(await p.evaluate((id) => window.normalsLab.loadShape(id), shape));
      const cores = await p.evaluate(() => navigator.hardwareConcurrency);
      assert.equal(await p.evaluate(() => window.normalsLab.state().passThreads), Math.min(cores, 2));
      assert.equal(await normalsOf(p), oneThread);
      // No network: the host gone, the page reopens from the worker's copies.
      host.closeAllConnections();
      await new Promise((resolve) => host.close(resolve));
      await p.reload();
      await ready(p);
      assert.ok(await p.evaluate(() => window.normalsLab.loadShape('torus:8:regular:1')));
      assert.equal(await p.evaluate(() => window.normalsLab.state().vertices), 128);
    } finally {
      await context.close();
      host.close();
    }
  });
}
