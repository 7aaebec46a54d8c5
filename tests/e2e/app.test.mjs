// End-to-end test of the web app in headless Chromium (Debian's), driven by playwright-core.
// Usage: node app.test.mjs SITE_DIR SCREENSHOT_DIR [--no-isolation]
import { chromium } from 'playwright-core';
import fs from 'node:fs';
import path from 'node:path';
import os from 'node:os';
import assert from 'node:assert/strict';
import { serveSite } from './site_server.mjs';

const [site, shots, option] = process.argv.slice(2);
const isolated = option !== '--no-isolation';
fs.mkdirSync(shots, { recursive: true });
// Served as script/server serves it (cross-origin isolated: the pthreads build), or with
// --no-isolation as a static host without those headers serves it (the one-thread build). A second
// server serves the other way (otherUrl), for the check that compares the two builds, and a third
// sends the headers with the page alone (pageOnlyUrl), which leaves the pthreads build no worker.
const server = await serveSite(site, { isolation: isolated }), otherServer = await serveSite(site, { isolation: !isolated });
const pageOnlyServer = await serveSite(site, { isolation: 'page' });
const url = server.url, otherUrl = otherServer.url, pageOnlyUrl = pageOnlyServer.url;

const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking',
         '--disable-component-update', '--disable-sync', '--no-first-run'],
});
// The schemes as the CLI names them, in the order of the app's keys 1-6.
const kSchemes = ['equally-weighted', 'area-weighted', 'angle-weighted', 'mean-curvature', 'sphere-inscribed', 'gauss-curvature'];
// The angle between two vectors in degrees, atan2(|a × b|, a · b) as the core measures it.
const degreesBetween = (a, b) =>
  Math.atan2(Math.hypot(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]), a.reduce((sum, x, k) => sum + x * b[k], 0)) * 180 / Math.PI;
let passed = 0, failed = 0;
const consoleErrors = [];
async function check(name, fn) {
  try { await fn(); passed++; console.log(`ok   ${name}`); }
  catch (e) { failed++; console.log(`FAIL ${name}\n     ${e.message.split('\n').join('\n     ')}`); }
}

// Opens the app at `address` in page p and waits for it to be ready; returns its state() and
// frames(n), which waits for the app to draw n further frames (SwiftShader is slow: it waits on state).
async function openApp(p, address) {
  await p.goto(address);
  await p.waitForFunction(() => window.normalsLab && window.normalsLab.state() !== null, null, { timeout: 60000 });
  // The first frame, within a minute: an app that aborts before it never draws one, and the check fails rather than waits.
  await p.evaluate(() => Promise.race([window.normalsLab.ready, new Promise((_, reject) => setTimeout(() => reject(new Error('no first frame within 60 s')), 60000))]));
  const state = () => p.evaluate(() => window.normalsLab.state());
  const frames = async (n) => { const f = (await state()).frame; await p.waitForFunction((t) => window.normalsLab.state().frame >= t, f + n, { timeout: 60000 }); };
  return { state, frames };
}

try {
  const page = await browser.newPage({ viewport: { width: 1100, height: 750 } });
  // The one expected error: the 404 of the deliberately missing teaching mesh below.
  page.on('console', (m) => { if (m.type() === 'error' && !m.location().url.endsWith('/meshes/no-such.obj')) consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  const { state, frames } = await openApp(page, url);
  const shot = async (name) => { await frames(2); return page.screenshot({ path: path.join(shots, name + '.png') }); };
  // Canvas pixels read back through a 2-D canvas, for counting colours.
  // Only the part right of the panel (x ≥ 400), so that the panel's own colours do not count.
  const pixels = (png) => page.evaluate(async (b64) => {
    const img = new Image(); img.src = 'data:image/png;base64,' + b64; await img.decode();
    const c = document.createElement('canvas'); c.width = img.width; c.height = img.height;
    const g = c.getContext('2d'); g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let background = 0, magenta = 0; const colours = new Set();
    for (let i = 0; i < d.length; i += 4) {
      if ((i / 4) % c.width < 400) continue;
      if (d[i] === 245 && d[i + 1] === 245 && d[i + 2] === 247) background++;
      if (d[i] > 200 && d[i + 1] < 120 && d[i + 2] > 200) magenta++;
      colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
    }
    return { total: (d.length / 4) * (1 - 400 / c.width), background, magenta, colours: colours.size };
  }, png.toString('base64'));
  const differ = (a, b) => Buffer.compare(a, b) !== 0;
  // Two schemes' normals of every vertex of the mesh a page shows, as text to compare to the bit.
  const normalsOf = (p) => p.evaluate(() => {
    const L = window.normalsLab;
    return JSON.stringify(Array.from({ length: L.state().vertices }, (_, i) => ['equally-weighted', 'mean-curvature'].map((id) => L.vertexNormal(i, id))));
  });

  await check('opens on a default mesh and draws it', async () => {
    const s = await state();
    assert.ok(s.vertices > 0 && s.faces > 0, JSON.stringify(s));
    assert.equal(s.mesh, 'icosphere:3:regular:1');
    // The panel's cost of a recompute: a small mesh's, below the clock's tick, is a mean over calls.
    assert.ok(s.recomputeMs > 0 && s.recomputeMs < 20, `recomputeMs ${s.recomputeMs}`);
    const p = await pixels(await shot('default'));
    assert.ok(p.background < 0.97 * p.total, `canvas is blank: ${JSON.stringify(p)}`);
    assert.ok(p.colours > 200, `too few colours for a shaded mesh: ${p.colours}`);
  });

  await check('keys 1-5 select the schemes and change the picture', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('cube:2:random-flips:1')));
    await page.mouse.move(900, 400);  // over the mesh, away from the panel, so keys reach the app
    const ids = kSchemes.slice(0, 5);
    const pictures = [];
    for (let k = 0; k < 5; ++k) {
      await page.keyboard.press(String(k + 1));
      await page.waitForFunction((id) => window.normalsLab.state().scheme === id, ids[k], { timeout: 30000 });
      pictures.push(await shot(`scheme-${k + 1}-${ids[k]}`));
    }
    assert.ok(differ(pictures[0], pictures[2]), 'equally- and angle-weighted look the same on a randomly split cube');
    // Mean curvature is undefined at the flat face centres of the cube: they are marked.
    assert.ok((await pixels(pictures[3])).magenta > 50, 'undefined normals are not marked');
    assert.equal((await pixels(pictures[2])).magenta, 0);
  });

  await check('W toggles the wireframe and changes the picture', async () => {
    const before = await state();
    const a = await shot('wireframe-on');
    await page.keyboard.press('w');
    await page.waitForFunction((w) => window.normalsLab.state().wireframe === w, !before.wireframe);
    const b = await shot('wireframe-off');
    assert.ok(differ(a, b));
    await page.keyboard.press('w');
    await page.waitForFunction((w) => window.normalsLab.state().wireframe === w, before.wireframe);
  });

  await check('F, G and the camera (orbit, zoom, R) change the picture and the link', async () => {
    await page.mouse.move(900, 400);
    const a = await shot('before-flat');
    await page.keyboard.press('f');
    await page.waitForFunction(() => window.normalsLab.state().flat === true);
    const b = await shot('flat');
    assert.ok(differ(a, b), 'flat shading looks the same');
    await page.keyboard.press('f');
    await page.keyboard.press('g');
    await page.waitForFunction(() => window.normalsLab.state().glyphs === true);
    const c = await shot('glyphs');
    assert.ok(differ(a, c), 'glyphs do not show');
    // The glyph length is a uniform: longer glyphs, the same upload, and the link keeps the length.
    const builds = (await state()).glyphBuilds;
    await page.evaluate(() => window.normalsLab.setGlyphLength(2.5));
    await page.waitForFunction(() => window.normalsLab.state().glyphLength === 2.5);
    const longer = await shot('glyphs-longer');
    assert.ok(differ(c, longer), 'a longer glyph length looks the same');
    assert.equal((await state()).glyphBuilds, builds);
    assert.match(await page.evaluate(() => location.hash), /&glen=2\.50/);
    await page.evaluate(() => window.normalsLab.setGlyphLength(NaN));  // ignored, not a NaN length
    assert.equal((await state()).glyphLength, 2.5);
    await page.evaluate(() => window.normalsLab.setGlyphLength(0.8));
    await page.keyboard.press('g');
    await page.waitForFunction(() => window.normalsLab.state().glyphs === false);
    const cam = async () => (await page.evaluate(() => location.hash)).match(/cam=([^&]*)/)[1];
    const cam0 = await cam();
    await page.mouse.move(900, 400);
    await page.mouse.down();
    await page.mouse.move(960, 430, { steps: 4 });
    await page.mouse.up();
    await frames(2);
    const cam1 = await cam();
    assert.notEqual(cam1, cam0, 'orbit did not move the camera');
    // One notch up (100 pixels, as Chromium sends it) is one step closer, exp(-0.12) of the distance;
    // down, back. Over the panel a notch down scrolls the panel down, and the view stays.
    const distance = async () => Number((await cam()).split(',')[2]);
    const d1 = await distance();
    await page.mouse.wheel(0, -100);
    await frames(2);
    assert.ok(Math.abs(await distance() / d1 - Math.exp(-0.12)) < 1e-3, `one notch up: distance ${d1} to ${await distance()}`);
    await page.mouse.wheel(0, 100);
    await frames(2);
    assert.ok(Math.abs(await distance() / d1 - 1) < 1e-3, 'one notch down does not undo one up');
    await page.mouse.move(200, 400);
    const scrolled = (await state()).panelScroll, camera1 = await cam();
    await page.mouse.wheel(0, 100);
    await frames(2);
    assert.ok((await state()).panelScroll > scrolled, 'a notch down over the panel does not scroll it down');
    assert.equal(await cam(), camera1);
    await page.mouse.wheel(0, -1000);
    await frames(2);
    await page.mouse.move(900, 400);
    await page.keyboard.press('r');
    await frames(2);
    assert.equal(await cam(), cam0);
  });

  await check('setScheme and the URL hash follow the state', async () => {
    assert.equal(await page.evaluate(() => window.normalsLab.setScheme('sphere-inscribed')), true);
    assert.equal(await page.evaluate(() => window.normalsLab.setScheme('gouraud')), false);
    await frames(1);
    assert.equal((await state()).scheme, 'sphere-inscribed');
    const hash = await page.evaluate(() => location.hash);
    assert.match(hash, /mesh=cube:2:random-flips:1/);
    assert.match(hash, /scheme=sphere-inscribed/);
  });

  await check('a shared link opens exactly that view', async () => {
    const link = await page.evaluate(() => location.href);
    const other = await browser.newPage({ viewport: { width: 1100, height: 750 } });
    other.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
    await other.goto(link);
    await other.waitForFunction(() => window.normalsLab && window.normalsLab.state() !== null, null, { timeout: 60000 });
    await other.evaluate(() => window.normalsLab.ready);
    const s = await other.evaluate(() => window.normalsLab.state());
    assert.equal(s.mesh, 'cube:2:random-flips:1');
    assert.equal(s.scheme, 'sphere-inscribed');
    await other.close();
  });

  await check('a link\'s view that is not six finite numbers leaves the view as it was and says why, one out of range is held to the orbit\'s limits; a link to a mesh the app does not have says so', async () => {
    const other = await browser.newPage({ viewport: { width: 1100, height: 750 } });
    other.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
    other.on('pageerror', (e) => consoleErrors.push(String(e)));
    const camOf = async () => (await other.evaluate(() => location.hash)).match(/cam=([^&]*)/)[1];
    const { state, frames } = await openApp(other, url + '#mesh=cube:2:random-flips:1');
    await frames(1);
    const ownView = await camOf();
    // Opened with the page (the link read before the first frame; std::stof threw there once), then
    // pasted over it (a hash change; the address bar then shows the view kept, not the link's text).
    await other.goto('about:blank');
    const opened = await openApp(other, url + '#mesh=cube:2:random-flips:1&cam=1e99,0,1e99,0,0,0');
    await opened.frames(1);
    assert.ok((await opened.state()).error.includes("'cam=1e99,0,1e99,0,0,0' is not six finite numbers"), (await opened.state()).error);
    assert.equal(await camOf(), ownView);
    const pasted = async (hash) => {
      const frame = (await opened.state()).frame;
      await other.evaluate((h) => { location.hash = h; }, hash);
      await other.waitForFunction((t) => window.normalsLab.state().frame >= t + 2, frame, { timeout: 60000 });
      return opened.state();
    };
    for (const cam of ['nan,nan,nan,nan,nan,nan', 'a,b,c,d,e,f', '0.2,0.3,4']) {
      const s = await pasted('#mesh=cube:2:random-flips:1&cam=' + cam);
      assert.equal(s.mesh, 'cube:2:random-flips:1', cam);
      assert.ok(s.error.includes(`'cam=${cam}' is not six finite numbers`), `${cam}: ${s.error}`);
      assert.equal(await camOf(), ownView, cam);
    }
    // Below the pole and behind the target: the pitch the orbit stops at, the nearest distance it zooms to.
    await pasted('#mesh=cube:2:random-flips:1&cam=0.5,-9,-5,0,0,0');
    const [yaw, pitch, distance] = (await camOf()).split(',').map(Number);
    assert.deepEqual([yaw, pitch], [0.5, -1.55]);
    assert.ok(distance > 0 && distance < 0.1, `distance ${distance}`);
    // A mesh the app does not have: the mesh shown stays, and the panel says which meshes there are.
    for (const [mesh, said] of [['blob:3', "no mesh is called 'blob:3': the shapes are uv-sphere, icosphere"], ['scene:nope', 'the exercise scenes scene:polygon'],
                                ['obj:', "the link's mesh 'obj:' names no file"]]) {
      const s = await pasted('#mesh=' + mesh);
      assert.equal(s.mesh, 'cube:2:random-flips:1', mesh);
      assert.equal(s.awaiting, null, mesh);
      assert.ok(s.error.includes(said), `${mesh}: ${s.error}`);
    }
    await other.close();
  });

  await check('double-click sets the orbit centre, and a large file shows its reading progress', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('cube:2:random-flips:1')));
    await frames(1);
    const target = async () => (await page.evaluate(() => location.hash)).match(/cam=[^,]*,[^,]*,[^,]*,([^&]*)/)[1];
    const before = await target();
    await page.mouse.dblclick(760, 420);
    await frames(2);
    assert.notEqual(await target(), before, 'double-click did not move the orbit centre');
    await page.keyboard.press('r');
    // Reading progress: the status line names the file and a percentage while it reads.
    await page.evaluate(() => {
      window.__statusSeen = [];
      new MutationObserver(() => window.__statusSeen.push(document.getElementById('status').textContent))
        .observe(document.getElementById('status'), { childList: true, characterData: true, subtree: true });
    });
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'nl-e2e-'));
    const file = path.join(dir, 'large.obj');
    const rows = [];
    const n = 300;  // a 300 × 300 grid: 90,000 vertices, about 6 MB
    for (let j = 0; j < n; ++j) for (let i = 0; i < n; ++i) rows.push(`v ${i / n} ${j / n} ${Math.sin(i / 17) * 0.01}`);
    for (let j = 0; j + 1 < n; ++j) for (let i = 0; i + 1 < n; ++i) rows.push(`f ${j * n + i + 1} ${j * n + i + 2} ${(j + 1) * n + i + 2} ${(j + 1) * n + i + 1}`);
    fs.writeFileSync(file, rows.join('\n') + '\n');
    await page.setInputFiles('#file', file);
    await page.waitForFunction(() => /^obj:[0-9a-f]{16}:large\.obj$/.test(window.normalsLab.state().mesh), null, { timeout: 60000 });
    const seen = await page.evaluate(() => window.__statusSeen);
    assert.ok(seen.some((t) => /^Reading large\.obj: \d+%$/.test(t)), `no progress shown: ${JSON.stringify(seen)}`);
    assert.equal((await state()).faces, (n - 1) * (n - 1));
  });

  await check('the presentation scale travels in the link and scales the panel', async () => {
    const base = await page.evaluate(() => location.href.split('#')[0]);
    const other = await browser.newPage({ viewport: { width: 1100, height: 750 } });
    const scaled = await (await openApp(other, base + '#mesh=icosphere:2:regular:1&ui=2.00')).state();
    assert.equal(scaled.uiScale, 2);
    // The font rasterised at twice its 13 pixels, not a 13-pixel atlas drawn twice as large (blurred).
    assert.equal(scaled.fontPixels, 26);
    assert.equal(scaled.fontScale, 1);
    assert.equal(scaled.panelOpen, true, 'a lecturer\'s large UI opens with the panel collapsed');
    await other.screenshot({ path: path.join(shots, 'presentation-scale.png') });
    await other.close();
    // A link's NaN scale or glyph length falls back to the defaults (a NaN would blank the panel).
    const odd = await browser.newPage({ viewport: { width: 1100, height: 750 } });
    await odd.goto(base + '#mesh=icosphere:2:regular:1&ui=nan&glen=nan');
    await odd.waitForFunction(() => window.normalsLab && window.normalsLab.state() !== null, null, { timeout: 60000 });
    await odd.evaluate(() => window.normalsLab.ready);
    const fallback = await odd.evaluate(() => window.normalsLab.state());
    assert.deepEqual([fallback.uiScale, fallback.fontPixels], [1, 13]);
    assert.ok(Math.abs(fallback.glyphLength - 0.8) < 1e-6, String(fallback.glyphLength));  // 0.8 as a float
    await odd.close();
  });

  await check('a file dropped on the page loads', async () => {
    await page.evaluate(() => {
      const data = new DataTransfer();
      data.items.add(new File(['v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n'], 'dropped.obj'));
      window.dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
    });
    await page.waitForFunction(() => /^obj:[0-9a-f]{16}:dropped\.obj$/.test(window.normalsLab.state().mesh), null, { timeout: 30000 });
    assert.equal((await state()).faces, 4);
  });

  await check('loadObj of a valid mesh changes the counts', async () => {
    const obj = 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 0.7\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n';
    assert.equal(await page.evaluate((t) => window.normalsLab.loadObj(t, 'pyramid.obj'), obj), null);
    const s = await state();
    assert.equal(s.vertices, 5);
    assert.equal(s.faces, 4);
    assert.match(s.mesh, /^obj:[0-9a-f]{16}:pyramid\.obj$/);  // a file opened from disk: its fingerprint and name
  });

  await check('normalsLab.bench times the mesh shown and leaves it as it was', async () => {
    const look = () => page.evaluate(() => [0, 4].map((v) => [window.normalsLab.vertexPosition(v), window.normalsLab.vertexNormal(v, 'mean-curvature'),
                                                             window.normalsLab.vertexNormal(v, 'angle-weighted')]));
    const before = await look();
    const b = await page.evaluate(() => window.normalsLab.bench(2));
    assert.deepEqual([b.vertices, b.faces, b.threads], [5, 4, 1]);
    for (const k of ['plain-loop', 'equally-weighted', 'area-weighted', 'angle-weighted', 'mean-curvature', 'sphere-inscribed', 'all', 'six', 'local-update'])
      assert.ok(Number.isFinite(b.ms[k]) && b.ms[k] >= 0, `${k}: ${b.ms[k]}`);
    assert.deepEqual(await look(), before);  // every vertex the local update moved was put back
  });

  await check('loadObj of a broken mesh returns a located error and keeps the previous mesh', async () => {
    const error = await page.evaluate(() => window.normalsLab.loadObj('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n', 'broken.obj'));
    assert.equal(error, 'broken.obj:4: face uses vertex 7, but there are only 3 vertices');
    const s = await state();
    assert.equal(s.vertices, 5);
    assert.equal(s.faces, 4);
    assert.equal(s.error, error);  // shown in the panel
    await shot('broken-obj-error');
  });

  await check('the file picker loads a real file', async () => {
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'nl-e2e-'));
    const file = path.join(dir, 'two-quads.obj');
    fs.writeFileSync(file, 'v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\nf 1 2 5 4\nf 2 3 6 5\n');
    await page.setInputFiles('#file', file);
    await page.waitForFunction(() => /^obj:[0-9a-f]{16}:two-quads\.obj$/.test(window.normalsLab.state().mesh), null, { timeout: 30000 });
    const s = await state();
    assert.equal(s.vertices, 6);
    assert.equal(s.faces, 2);
    await shot('file-picker');
  });

  await check('a file over the size limit is refused before reading, naming its size and the limit', async () => {
    const before = await state();
    assert.equal(await page.evaluate(() => window.normalsLab.maxFileBytes), 256 * 1024 * 1024);
    await page.evaluate(() => { window.normalsLab.maxFileBytes = 100; });
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'nl-e2e-'));
    const file = path.join(dir, 'big.obj');
    fs.writeFileSync(file, 'v 0 0 0\nv 1 0 0\nv 0 1 0\n'.repeat(10) + 'f 1 2 3\n');
    await page.setInputFiles('#file', file);
    await page.waitForFunction(() => window.normalsLab.state().error !== '', null, { timeout: 30000 });
    const s = await state();
    assert.equal(s.error, 'big.obj: 248 bytes is more than the 100 bytes this page can load');
    assert.equal(s.mesh, before.mesh);
    assert.equal(s.vertices, before.vertices);
    // No memory for the message itself (longer than any before it, so it needs some): nothing is
    // thrown into the page, and no stale message stays.
    const name = 'long'.repeat(5000) + '.obj';
    const said = await page.evaluate((name) => {
      const L = window.normalsLab;
      L.failAllocation(0);
      try { return L.loadObj('v 0 0 0\n'.repeat(20), name); } finally { L.failAllocation(-1); }
    }, name);
    assert.equal(said, `${name}: 160 bytes is more than the 100 bytes this page can load`);
    assert.deepEqual([(await state()).error, (await state()).mesh], ['', before.mesh]);
    await page.evaluate(() => { window.normalsLab.maxFileBytes = 256 * 1024 * 1024; });
  });

  // Out of memory at the n-th allocation of an action, for every n in turn until it succeeds: what
  // `state()` and the normals of four vertices read after each failure (the loop runs in the page:
  // hundreds of rounds).
  // A 12 x 12 grid of quads with a pyramid's worth of height, as OBJ text (169 vertices).
  let quadPyramidObj = '';
  for (let j = 0; j <= 12; ++j) for (let i = 0; i <= 12; ++i) quadPyramidObj += `v ${i} ${j} ${Math.min(i, j, 12 - i, 12 - j) * 0.3}\n`;
  for (let j = 0; j < 12; ++j) for (let i = 0; i < 12; ++i) { const a = 13 * j + i + 1; quadPyramidObj += `f ${a} ${a + 1} ${a + 14} ${a + 13}\n`; }

  const failEachAllocation = (action, ids) => page.evaluate(([action, ids]) => {
    const L = window.normalsLab;
    const normals = () => JSON.stringify([0, 5, 77, 200].map((i) => ids.map((id) => L.vertexNormal(i, id))));
    const shown = L.state().mesh, before = normals(), rounds = [];
    for (let n = 0; n < 100000; ++n) {
      if (L.state().mesh !== shown) L.loadShape(shown);
      Module.ccall('nl_report_error', null, ['string'], ['']);
      L.failAllocation(n);
      try { new Function('L', action)(L); } finally { L.failAllocation(-1); }
      const s = L.state();
      rounds.push({ n, error: s.error, mesh: s.mesh, vertices: s.vertices, faces: s.faces, normalsKept: normals() === before });
      if (s.error === '') break;
    }
    return rounds;
  }, [action, ids]);

  await check('a file\'s bytes are freed once read, before the mesh is set up: a hundred loads of a 4 MB file leave the heap as two did', async () => {
    const [after2, after100] = await page.evaluate(() => {
      const L = window.normalsLab, text = '# ' + 'x'.repeat(4 << 20) + '\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n', heaps = [];
      for (let k = 1; k <= 100; ++k) {
        if (L.loadObj(text, 'long-comment.obj') !== null) throw new Error('not loaded');
        if (k === 2 || k === 100) heaps.push(Module.HEAP8.length);
      }
      return heaps;
    });
    assert.ok(after100 - after2 < 16 << 20, `the heap grew from ${after2} to ${after100} bytes`);  // kept, the bytes would take 400 MB more
    assert.equal((await state()).mesh.replace(/^obj:[0-9a-f]{16}:/, 'obj:'), 'obj:long-comment.obj');
  });

  await check('out of memory at any allocation of a load, the mesh shown stays, whole, and is drawn', async () => {
    assert.equal(await page.evaluate(() => window.normalsLab.loadShape('torus:16')), true);
    const before = await state();
    const obj = quadPyramidObj;  // another mesh, of polygons
    // One failure first, and frames after it: the app still draws the mesh shown.
    assert.equal(await page.evaluate((text) => { window.normalsLab.failAllocation(40); try { return window.normalsLab.loadObj(text, 'grid.obj'); } finally { window.normalsLab.failAllocation(-1); } }, obj),
                 'grid.obj: not enough memory to load this mesh');
    await frames(2);
    assert.equal((await state()).mesh, before.mesh);
    const rounds = await failEachAllocation(`L.loadObj(${JSON.stringify(obj)}, 'grid.obj');`, kSchemes);
    const last = rounds.pop();
    assert.deepEqual([last.mesh.replace(/^obj:[0-9a-f]{16}:/, 'obj:'), last.vertices, last.error], ['obj:grid.obj', 169, '']);
    assert.ok(rounds.length > 30, `only ${rounds.length} allocations in a load`);
    for (const r of rounds) {
      assert.equal(r.error, 'grid.obj: not enough memory to load this mesh', `allocation ${r.n}`);
      assert.deepEqual([r.mesh, r.vertices, r.faces], [before.mesh, before.vertices, before.faces], `allocation ${r.n}`);
      assert.ok(r.normalsKept, `allocation ${r.n}: the shown mesh's normals changed`);
    }
  });

  await check('out of memory at any allocation of an edge flip, the mesh shown stays whole (or is flipped, short of its report)', async () => {
    const torus = 'torus:16:regular:1';
    assert.equal(await page.evaluate((id) => window.normalsLab.loadShape(id), torus), true);
    const before = await state();
    assert.equal(before.mesh, torus);
    // Few faces flipped: the wireframe's changed lines rewritten alone.
    const rounds = await failEachAllocation('L.flipEdges(3, 5);', ['equally-weighted', 'angle-weighted', 'gauss-curvature']);
    const last = rounds.pop();
    assert.deepEqual([last.mesh, last.error], [torus + '+flips:3:5', '']);
    let reportsLost = 0;
    for (const r of rounds) {
      if (r.mesh === torus) {
        assert.equal(r.error, 'not enough memory to flip the edges', `allocation ${r.n}`);
        assert.equal(r.faces, before.faces);
        assert.ok(r.normalsKept, `allocation ${r.n}: the shown mesh's normals changed`);
      } else {
        ++reportsLost;
        assert.deepEqual([r.mesh, r.error], [torus + '+flips:3:5', 'not enough memory to report how far the normals moved'], `allocation ${r.n}`);
      }
    }
    assert.ok(rounds.length - reportsLost > 30 && reportsLost > 0, `${rounds.length - reportsLost} failed flips, ${reportsLost} lost reports`);
    // No flip listed every edge: the uploads are those of the loads after a lost report.
    assert.equal((await state()).edgeListUploads, before.edgeListUploads + reportsLost);
    await frames(1);
  });

  await check('out of memory at any allocation of a link\'s replay, the mesh shown is whole: as it was, or the shape with the edits before the one that ran short', async () => {
    const start = 'icosphere:1:regular:1', shape = 'torus:16:regular:1', flipped = shape + '+flips:3:20', id = flipped + '+region:5:2:random:4';
    assert.equal(await page.evaluate((id) => window.normalsLab.loadShape(id), start), true);
    const sizes = {};
    for (const m of [shape, flipped, id]) {
      assert.equal(await page.evaluate((m) => window.normalsLab.loadShape(m), m), true);
      const s = await state();
      assert.deepEqual([s.mesh, s.error], [m, '']);
      sizes[m] = [s.vertices, s.faces];
    }
    assert.equal(await page.evaluate((id) => window.normalsLab.loadShape(id), start), true);
    sizes[start] = [(await state()).vertices, (await state()).faces];
    const rounds = await failEachAllocation(`L.loadShape(${JSON.stringify(id)});`, ['equally-weighted', 'angle-weighted']);
    const last = rounds.pop();
    assert.deepEqual([last.mesh, last.error], [id, '']);
    const seen = new Set();
    for (const r of rounds) {
      assert.ok(r.mesh in sizes, `allocation ${r.n}: ${r.mesh}`);
      seen.add(r.mesh);
      assert.deepEqual([r.vertices, r.faces], sizes[r.mesh], `allocation ${r.n}: not the whole of ${r.mesh}`);
      assert.match(r.error, /^not enough memory /, `allocation ${r.n}`);
      if (r.mesh === start) assert.ok(r.normalsKept, `allocation ${r.n}: the shown mesh's normals changed`);
    }
    assert.deepEqual([...seen].sort(), [start, shape, flipped, id].sort(), 'some outcome never happened');
    await frames(1);
  });

  await check('out of memory at any allocation of a vertex move, the vertex stays with its normals, or moves with them', async () => {
    // Quads and a torus of triangles: the two ways normals are computed.
    for (const [what, load] of [['quads', `L.loadObj(${JSON.stringify(quadPyramidObj)}, 'grid.obj')`], ['triangles', "L.loadShape('torus:16:regular:1')"]]) {
      const r = await page.evaluate(async ([load, ids]) => {
        const L = window.normalsLab;
        await new Function('L', `return ${load};`)(L);
        const n = L.state().vertices, v = 40;
        const normals = () => JSON.stringify(Array.from({ length: n }, (_, i) => ids.map((id) => L.vertexNormal(i, id))));
        const p0 = L.vertexPosition(v), target = [p0[0] + 0.3, p0[1] - 0.2, p0[2] + 0.4];
        const before = normals(), area0 = L.state().area;
        if (!L.moveVertex(v, target)) return { error: L.state().error };
        const moved = normals(), area1 = L.state().area;
        L.moveVertex(v, p0);
        const rounds = [];
        for (let k = 0; k < 1000; ++k) {
          Module.ccall('nl_report_error', null, ['string'], ['']);
          L.failAllocation(k);
          const ok = L.moveVertex(v, target);
          L.failAllocation(-1);
          const s = L.state(), at = L.vertexPosition(v);
          rounds.push({ k, ok, error: s.error, at: JSON.stringify(at) === JSON.stringify(ok ? target : p0), normals: normals() === (ok ? moved : before),
                        area: Math.abs(s.area - (ok ? area1 : area0)) < 1e-9 * area0 });
          if (ok && s.error === '') break;
          if (ok) L.moveVertex(v, p0);
        }
        return { rounds, moveChanged: moved !== before };
      }, [load, kSchemes]);
      assert.ok(r.rounds, `${what}: the move failed without running out of memory: ${r.error}`);
      assert.ok(r.moveChanged, `${what}: the move changed no normal`);
      const last = r.rounds.pop();
      assert.ok(last.ok && last.at && last.normals && last.area, `${what}: ${JSON.stringify(last)}`);
      assert.ok(r.rounds.filter((x) => !x.ok).length >= 3, `${what}: only ${r.rounds.length} allocations in a move`);
      for (const x of r.rounds) {
        // A move made, short of memory only for its statistics (a later frame's) or its record in the link.
        if (x.ok) assert.match(x.error, /^not enough memory (for the statistics|to put the move in the link)$/, `${what}, allocation ${x.k}`);
        else assert.equal(x.error, 'not enough memory to move the vertex', `${what}, allocation ${x.k}`);
        assert.ok(x.at && x.normals && x.area, `${what}, allocation ${x.k}: ${JSON.stringify(x)}`);
      }
    }
    await frames(1);
  });

  await check('out of memory at any allocation of a frame of a drag, the app goes on drawing, and the normals follow the vertex', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('icosphere:2:regular:1')));
    await page.mouse.move(900, 400);
    if ((await state()).tool !== 'drag') await page.keyboard.press('d');
    await page.waitForFunction(() => window.normalsLab.state().tool === 'drag');
    const i = await page.evaluate(() => {
      let best = -1, bestD = Infinity;
      for (let v = 0; v < window.normalsLab.state().vertices; ++v) {
        const p = window.normalsLab.vertexScreenPosition(v);
        if (p && Math.hypot(p.x - 750, p.y - 375) < bestD) bestD = Math.hypot(p.x - 750, p.y - 375), best = v;
      }
      return best;
    });
    const at = await page.evaluate((v) => window.normalsLab.vertexScreenPosition(v), i);
    const p0 = await page.evaluate((v) => window.normalsLab.vertexPosition(v), i);
    await page.mouse.move(at.x, at.y);
    await frames(1);
    await page.mouse.down();
    await frames(2);
    assert.equal((await state()).dragVertex, i);
    // Each of the first 48 allocations (the frame's input comes first: the move, 20-odd), then every
    // 9th (the panel's text, some 200 a frame; each in turn made this test 100 s long).
    const errors = new Map();
    let k = 0;
    for (; k < 2000; k += k < 48 ? 1 : 9) {
      await page.evaluate((n) => { Module.ccall('nl_report_error', null, ['string'], ['']); window.normalsLab.failAllocation(n); }, k);
      await page.mouse.move(at.x + 1 + (k % 7), at.y - (k % 5));
      // A frame that ran short and one after it (three animation frames hold two of the app's); not
      // through state(), which allocates too.
      const s = await page.evaluate(async () => {
        for (let f = 0; f < 3; ++f) await new Promise((r) => requestAnimationFrame(r));
        window.normalsLab.failAllocation(-1);
        return window.normalsLab.state();
      });
      if (s.error === '') break;
      errors.set(s.error, (errors.get(s.error) || 0) + 1);
    }
    await page.mouse.up();
    await frames(2);
    assert.ok(k < 2000 && errors.size > 0, `${k} rounds, ${JSON.stringify([...errors])}`);
    for (const e of errors.keys()) assert.match(e, /^not enough memory /);
    assert.ok(errors.get('not enough memory to draw everything') > 0, `no frame was cut short: ${JSON.stringify([...errors])}`);
    const p1 = await page.evaluate((v) => window.normalsLab.vertexPosition(v), i);
    assert.ok(Math.hypot(...p1.map((x, j) => x - p0[j])) > 1e-4, 'the vertex did not move');
    // The normals agree with where the vertices are: moving the vertex to where it is changes none.
    const same = await page.evaluate((v) => {
      const L = window.normalsLab, n = L.state().vertices;
      const normals = () => JSON.stringify(Array.from({ length: n }, (_, j) => ['equally-weighted', 'angle-weighted', 'mean-curvature'].map((id) => L.vertexNormal(j, id))));
      const before = normals();
      L.moveVertex(v, L.vertexPosition(v));
      return before === normals();
    }, i);
    assert.ok(same, 'the normals around the dragged vertex were stale');
    await page.keyboard.press('d');
  });

  await check('the teaching set loads from the page, and a link to it reopens it', async () => {
    assert.equal(await page.evaluate(() => window.normalsLab.loadShipped('cube-small.obj')), null);
    const s = await state();
    assert.equal(s.mesh, 'file:cube-small.obj');
    assert.equal(s.vertices, 8);
    assert.equal(s.faces, 12);
    await frames(1);
    const link = await page.evaluate(() => location.href);
    const other = await browser.newPage({ viewport: { width: 1100, height: 750 } });
    await other.goto(link);
    await other.waitForFunction(() => window.normalsLab && window.normalsLab.state() && window.normalsLab.state().mesh === 'file:cube-small.obj',
                                null, { timeout: 60000 });
    await other.close();
    assert.match(await page.evaluate(() => window.normalsLab.loadShipped('no-such.obj')), /no-such.obj: not found \(404\)/);
    assert.equal((await state()).mesh, 'file:cube-small.obj');
  });

  await check('the heatmap shows the angle between two schemes with its statistics', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('cube:2:random-flips:1')));
    await page.mouse.move(900, 400);
    await page.keyboard.press('h');
    await page.waitForFunction(() => window.normalsLab.state().heatmap === true);
    const s = await state();
    assert.equal(s.stats.a, 'equally-weighted');
    assert.equal(s.stats.b, 'angle-weighted');
    assert.ok(s.stats.max > 1 && s.stats.count === s.vertices, JSON.stringify(s.stats));
    await shot('heatmap');
  });

  await check('hovering the mesh picks a vertex, and leaving it clears the pick', async () => {
    await page.mouse.move(760, 380);
    await frames(1);
    await page.mouse.move(765, 385);
    await page.waitForFunction(() => window.normalsLab.state().hoverVertex !== null, null, { timeout: 30000 });
    const v = (await state()).hoverVertex;
    assert.ok(v >= 0 && v < (await state()).vertices);
    await shot('hover');
    assert.ok((await state()).hoverWidth > 450, 'the desktop table has not every pair\'s angle');  // the phone's has one column of them
    await page.mouse.move(1090, 20);  // empty background
    await page.waitForFunction(() => window.normalsLab.state().hoverVertex === null, null, { timeout: 30000 });
  });

  await check('dragging a vertex with the mouse follows the area gradient, and the two gradients agree', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('icosphere:2:regular:1')));
    assert.deepEqual([(await state()).moveMs, (await state()).localUpdateMs], [null, null]);  // no move of this mesh timed yet
    await page.mouse.move(900, 400);
    await page.keyboard.press('d');
    await page.waitForFunction(() => window.normalsLab.state().tool === 'drag');
    // The visible vertex nearest the middle of the free part of the canvas.
    const i = await page.evaluate(() => {
      let best = -1, bestD = Infinity;
      for (let v = 0; v < window.normalsLab.state().vertices; ++v) {
        const p = window.normalsLab.vertexScreenPosition(v);
        if (!p) continue;
        const d = Math.hypot(p.x - 750, p.y - 375);
        if (d < bestD) bestD = d, best = v;
      }
      return best;
    });
    assert.ok(i >= 0, 'no visible vertex');
    const at = await page.evaluate((v) => window.normalsLab.vertexScreenPosition(v), i);
    const p0 = await page.evaluate((v) => window.normalsLab.vertexPosition(v), i);
    const area0 = (await state()).area;
    await page.mouse.move(at.x, at.y);
    await frames(1);
    await page.mouse.down();
    await frames(2);
    const s0 = await state();
    const g0 = s0.areaGradient;  // the gradient where the drag starts
    await page.mouse.move(at.x + 6, at.y - 4, { steps: 3 });
    await frames(1);
    // The heatmap's statistics follow the drag before the button is released (a small mesh).
    assert.notEqual((await state()).stats.mean, s0.stats.mean, 'the statistics did not follow the drag');
    await page.mouse.up();
    await frames(2);
    const s = await state();
    assert.equal(s.dragVertex, i);
    assert.ok(s.moveMs >= s.localUpdateMs && s.localUpdateMs >= 0, `move ${s.moveMs} ms, normals ${s.localUpdateMs} ms`);
    const p1 = await page.evaluate((v) => window.normalsLab.vertexPosition(v), i);
    const dp = p1.map((x, k) => x - p0[k]);
    assert.ok(Math.hypot(...dp) > 1e-4, `the vertex did not move: ${JSON.stringify(dp)}`);
    // The area changed as the gradient says: along the straight drag, by the mean of the gradients
    // at both ends dotted with the move (the trapezoid rule, exact to second order).
    const predicted = dp.reduce((sum, x, k) => sum + x * 0.5 * (g0[k] + s.areaGradient[k]), 0);
    const dArea = s.area - area0;
    assert.ok(Math.sign(dArea) === Math.sign(predicted) && Math.abs(dArea - predicted) < 0.05 * Math.abs(dArea), `area ${dArea} vs gradient·move ${predicted}`);
    // The cotan gradient and the finite differences beside it agree.
    const g = s.areaGradient, f = s.areaGradientFD;
    const dot = g.reduce((sum, x, k) => sum + x * f[k], 0), ng = Math.hypot(...g), nf = Math.hypot(...f);
    assert.ok(ng > 0 && Math.abs(nf / ng - 1) < 1e-6 && dot / (ng * nf) > 1 - 1e-12, `${JSON.stringify(g)} vs ${JSON.stringify(f)}`);
    await shot('drag');
    await page.keyboard.press('Control+z');
    await page.waitForFunction((v) => window.normalsLab.vertexPosition(v)[0] !== undefined, i);
    await frames(1);
    assert.deepEqual(await page.evaluate((v) => window.normalsLab.vertexPosition(v), i), p0);

    // Along the normal shown: with Shift held, and with the toggle (N; a touch screen has no Shift).
    // A drag up and to the right moves the vertex out along that normal only, not the angle-weighted
    // one the code might take instead (within half their angle: each step follows the normal where
    // the vertex is, and the mean-curvature one turns as it moves; the area-weighted one, the star's
    // vector area, does not); with mean curvature shown, that is the area gradient's direction, so
    // the area grows. The vertex: one near the middle where those normals differ most.
    const j = await page.evaluate(() => {
      const nl = window.normalsLab;
      const deg = (a, b) => Math.atan2(Math.hypot(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]), a.reduce((sum, x, k) => sum + x * b[k], 0));
      let best = -1, bestApart = 0;
      for (let v = 0; v < nl.state().vertices; ++v) {
        const p = nl.vertexScreenPosition(v);
        if (!p || Math.hypot(p.x - 750, p.y - 375) > 150) continue;
        const n = nl.vertexNormal(v, 'angle-weighted'), apart = Math.min(deg(n, nl.vertexNormal(v, 'area-weighted')), deg(n, nl.vertexNormal(v, 'mean-curvature')));
        if (apart > bestApart) bestApart = apart, best = v;
      }
      return best;
    });
    assert.ok(j >= 0, 'no visible vertex near the middle');
    const atJ = await page.evaluate((v) => window.normalsLab.vertexScreenPosition(v), j);
    const pJ = await page.evaluate((v) => window.normalsLab.vertexPosition(v), j);
    const dragUp = async (scheme) => {
      await page.keyboard.press(String(kSchemes.indexOf(scheme) + 1));
      await page.waitForFunction((id) => window.normalsLab.state().scheme === id, scheme);
      const [n0, nAngle] = await page.evaluate(([v, id]) => [window.normalsLab.vertexNormal(v, id), window.normalsLab.vertexNormal(v, 'angle-weighted')], [j, scheme]);
      await page.mouse.move(atJ.x, atJ.y);
      await frames(1);
      await page.mouse.down();
      await frames(2);
      await page.mouse.move(atJ.x + 5, atJ.y - 6, { steps: 3 });
      await frames(1);
      await page.mouse.up();
      await frames(2);
      assert.equal((await state()).dragVertex, j);
      const d = (await page.evaluate((v) => window.normalsLab.vertexPosition(v), j)).map((x, k) => x - pJ[k]);
      const apart = degreesBetween(n0, nAngle), off = degreesBetween(d, n0);
      assert.ok(Math.hypot(...d) > 1e-4 && apart > 0.05 && off < 0.5 * apart, `${scheme}: moved ${JSON.stringify(d)}, ${off}° off its normal (${apart}° from angle weighted's)`);
      const grew = (await state()).area - area0;
      await page.keyboard.press('Control+z');
      await page.waitForFunction(([v, p]) => window.normalsLab.vertexPosition(v).every((x, k) => x === p[k]), [j, pJ]);
      return grew;
    };
    await page.keyboard.down('Shift');
    await dragUp('area-weighted');
    await page.keyboard.up('Shift');
    await page.keyboard.press('n');
    await page.waitForFunction(() => window.normalsLab.state().alongNormal);
    assert.ok((await dragUp('mean-curvature')) > 0, 'the area did not grow along the area gradient');
    await page.keyboard.press('n');
    await page.keyboard.press(String(kSchemes.indexOf(s0.scheme) + 1));
    await page.waitForFunction((id) => !window.normalsLab.state().alongNormal && window.normalsLab.state().scheme === id, s0.scheme);
    await page.keyboard.press('d');
    await page.waitForFunction(() => window.normalsLab.state().tool === 'orbit');
  });

  await check('a seeded edge flip changes equally-weighted normals and moves no vertex; the report and the area and volume follow', async () => {
    // Flips that flip nothing leave the mesh and its link as they were, and say so.
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('scene:triangle')));
    assert.equal(await page.evaluate(() => window.normalsLab.flipEdges(3, 10)), 0);
    assert.equal((await state()).mesh, 'scene:triangle');
    assert.match((await state()).error, /no edge could flip/);
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('icosphere:2:regular:1')));
    assert.equal(await page.evaluate(() => window.normalsLab.flipEdges(3, 0)), 0);
    assert.equal((await state()).mesh, 'icosphere:2:regular:1');
    // A vertex that does not exist has no position.
    assert.deepEqual(await page.evaluate(() => [-1, window.normalsLab.state().vertices].map((v) => window.normalsLab.vertexPosition(v))), [null, null]);
    const before = await page.evaluate(() => {
      const out = [];
      for (let v = 0; v < window.normalsLab.state().vertices; ++v) out.push([window.normalsLab.vertexPosition(v), window.normalsLab.vertexNormal(v, 'equally-weighted')]);
      return out;
    });
    const flipped = await page.evaluate(() => window.normalsLab.flipEdges(7, 20));
    assert.ok(flipped > 0 && flipped <= 20, `flipped ${flipped}`);
    const after = await page.evaluate(() => {
      const out = [];
      for (let v = 0; v < window.normalsLab.state().vertices; ++v) out.push([window.normalsLab.vertexPosition(v), window.normalsLab.vertexNormal(v, 'equally-weighted')]);
      return out;
    });
    assert.equal(after.length, before.length);
    let changed = 0;
    for (let v = 0; v < before.length; ++v) {
      assert.deepEqual(after[v][0], before[v][0], `vertex ${v} moved`);
      const c = before[v][1].reduce((sum, x, k) => sum + x * after[v][1][k], 0);
      if (c < Math.cos((0.01 * Math.PI) / 180)) ++changed;
    }
    assert.ok(changed > 0, 'no equally-weighted normal changed');
    // The report (only the changed faces' vertices looked at) against every vertex's angle here.
    const all = () => page.evaluate((ids) => ids.map((id) => Array.from({ length: window.normalsLab.state().vertices }, (_, v) => window.normalsLab.vertexNormal(v, id))), kSchemes);
    const faces = () => page.evaluate(() => Array.from({ length: window.normalsLab.state().faces }, (_, f) => window.normalsLab.faceVertices(f)));
    const n0 = await all(), s0 = await state(), f0 = await faces();
    assert.ok((await page.evaluate(() => window.normalsLab.flipEdges(8, 5))) > 0);
    const n1 = await all(), s = await state(), f1 = await faces();
    // The performance line's edit: the vertices of the faces that changed, recomputed alone.
    const touched = new Set(f1.flatMap((f, k) => (f.join() === f0[k].join() ? [] : [...f, ...f0[k]])));
    assert.ok(touched.size > 0 && s.editVertices === touched.size && s.editMs >= 0,
              `the edit recomputed ${s.editVertices} vertices in ${s.editMs} ms; ${touched.size} are on changed faces`);
    // The area and volume shown, updated by the flipped faces alone, against sums over every face here.
    const sums = await page.evaluate(() => {
      const L = window.normalsLab, sub = (a, b) => a.map((x, k) => x - b[k]);
      const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
      let area = 0, volume = 0;
      for (let f = 0; f < L.state().faces; ++f) {
        const [a, b, c] = L.faceVertices(f).map((v) => L.vertexPosition(v));
        area += Math.hypot(...cross(sub(b, a), sub(c, a))) / 2;
        volume += cross(b, c).reduce((sum, x, k) => sum + x * a[k], 0) / 6;
      }
      return { area, volume };
    });
    assert.ok(Math.abs(s.area - sums.area) <= 1e-12 * sums.area && Math.abs(s.volume - sums.volume) <= 1e-12 * sums.volume &&
              Math.abs(s.area - s0.area) > 1e-9 * sums.area && Math.abs(s.volume - s0.volume) > 1e-9 * sums.volume,
              `area ${s0.area} → ${s.area}, volume ${s0.volume} → ${s.volume}; summed here ${JSON.stringify(sums)}`);
    kSchemes.forEach((id, k) => {
      let sum = 0, count = 0, max = 0;
      n0[k].forEach((a, v) => {
        const b = n1[k][v];
        if (!a || !b) return;
        const deg = degreesBetween(a, b);
        sum += deg, ++count, max = Math.max(max, deg);
      });
      assert.ok(max > 0 && Math.abs(s.moved[id] - max) <= 1e-9 * max && Math.abs(s.movedMean[id] - sum / count) <= 1e-9 * max,
                `${id}: reported max ${s.moved[id]}, mean ${s.movedMean[id]}; here ${max}, ${sum / count}`);
    });
    await shot('flipped');
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('icosphere:2:regular:2')));
    assert.deepEqual([(await state()).editMs, (await state()).editVertices], [null, 0]);  // another mesh: no edit of it yet
  });

  await check('after edge flips the mesh, its heatmap, glyphs and wireframe are drawn as the same mesh loaded anew draws them, and the statistics follow', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('icosphere:4:jitter:3')));
    await page.mouse.move(1095, 745);  // over no vertex: no table
    for (const [key, field] of [['h', 'heatmap'], ['g', 'glyphs'], ['w', 'wireframe']])
      if (!(await state())[field]) {
        await page.keyboard.press(key);
        await page.waitForFunction((f) => window.normalsLab.state()[f] === true, field);
      }
    const view = async () => { await frames(2); return page.screenshot({ clip: { x: 400, y: 0, width: 700, height: 750 } }); };  // right of the panel
    const before = await view(), stats0 = (await state()).stats;
    // Two edits of few faces: written in place, the wireframe's lines too (no edge list uploaded).
    const uploads = (await state()).edgeListUploads;
    assert.equal(await page.evaluate(() => window.normalsLab.flipEdges(9, 40)), 40);
    assert.equal(await page.evaluate(() => window.normalsLab.flipEdges(10, 30)), 30);
    assert.equal((await state()).edgeListUploads, uploads, 'an edit uploaded every edge');
    const flipped = await view(), stats1 = (await state()).stats;
    // The flipped mesh as an OBJ (coordinates round-trip exactly), loaded: a whole upload of everything.
    const error = await page.evaluate(() => {
      const L = window.normalsLab, s = L.state(), lines = [];
      for (let v = 0; v < s.vertices; ++v) lines.push('v ' + L.vertexPosition(v).join(' '));
      for (let f = 0; f < s.faces; ++f) lines.push('f ' + L.faceVertices(f).map((v) => v + 1).join(' '));
      return L.loadObj(lines.join('\n') + '\n', 'flipped.obj');
    });
    assert.equal(error, null);
    const loaded = await view(), stats2 = (await state()).stats;
    assert.ok(differ(before, flipped), 'the flips do not show');
    assert.ok(!differ(flipped, loaded), 'after the flips the picture differs from that of the same mesh loaded anew');
    assert.notDeepEqual(stats1, stats0);
    assert.deepEqual(stats1, stats2);
  });


  await check('the exercise scenes open from a link, and the patch keeps its vector area while its interior moves', async () => {
    for (const scene of ['polygon', 'patch', 'band', 'triangle', 'one-ring'])
      assert.ok(await page.evaluate((id) => window.normalsLab.loadShape('scene:' + id), scene), scene);
    assert.equal((await state()).scene, 'one-ring');
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('scene:band')));
    assert.ok(Math.hypot(...(await state()).vectorArea) < 1e-12);
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('scene:patch')));
    const s0 = await state();
    await page.mouse.move(900, 400);
    if (s0.tool !== 'drag') await page.keyboard.press('d');
    await page.waitForFunction(() => window.normalsLab.state().tool === 'drag');
    // Grab the apex (the last vertex, an interior one) and pull it.
    const apex = s0.vertices - 1;
    const at = await page.evaluate((v) => window.normalsLab.vertexScreenPosition(v), apex);
    assert.ok(at, 'the apex is not visible');
    await page.mouse.move(at.x, at.y);
    await frames(1);
    await page.mouse.down();
    await frames(1);
    await page.mouse.move(at.x + 15, at.y + 20, { steps: 3 });
    await frames(1);
    await page.mouse.up();
    await frames(2);
    const s1 = await state();
    assert.equal(s1.dragVertex, apex);
    assert.ok(Math.abs(s1.area - s0.area) > 1e-4, 'the area did not change');
    for (let k = 0; k < 3; ++k) assert.ok(Math.abs(s1.vectorArea[k] - s0.vectorArea[k]) < 1e-12, `vector area ${s0.vectorArea} → ${s1.vectorArea}`);
    await shot('exercise-patch');
    await page.keyboard.press('d');
  });

  // Picks a tessellation-lab tool by its key and clicks the surface near the middle of the free view;
  // resolves once the mesh has been retriangulated.
  const retriangulateWith = async (key, tool) => {
    await page.mouse.move(900, 400);
    await page.keyboard.press(key);
    await page.waitForFunction((t) => window.normalsLab.state().tool === t, tool);
    await page.mouse.move(745, 375);
    await frames(1);
    await page.mouse.down();
    await frames(1);
    await page.mouse.up();
    await page.waitForFunction((t) => new RegExp(`\\+${t === 'edge' ? 'flip' : 'region'}:[^+]*$`).test(window.normalsLab.state().mesh), tool, { timeout: 30000 });
  };

  await check('a link replays the edits of the mesh it shows: random flips, a clicked edge, a region', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('icosphere:2:regular:1')));
    assert.ok(await page.evaluate(() => window.normalsLab.flipEdges(5, 30)) > 0, 'no edge flipped');
    await retriangulateWith('e', 'edge');
    await page.keyboard.press('e');
    assert.ok((await page.evaluate(() => window.normalsLab.retriangulateRegion(40, 2, 'random'))).flips > 0, 'no flip in the region');
    // And a vertex moved (as a drag's step), to coordinates a link must carry to the bit.
    const moved = await page.evaluate(() => { const p = window.normalsLab.vertexPosition(7); return [p[0] * 1.1 + 1e-17, p[1] - 2.5e-7, -p[2] / 3]; });
    assert.ok(await page.evaluate((p) => window.normalsLab.moveVertex(7, p), moved));
    await frames(1);
    const s = await state();
    assert.match(s.mesh, /^icosphere:2:regular:1\+flips:5:30\+flip:\d+-\d+\+region:41:2:random:\d+\+move:8:[^+:]+:[^+:]+:[^+:]+$/);
    // The panel names the mesh without the link's digits: the edits counted by kind.
    assert.equal(s.label, 'icosphere:2:regular:1, edited: 1 run of random flips, 1 edge flip, 1 region retriangulated, 1 vertex move');
    const normals = await normalsOf(page);
    const link = await page.evaluate(() => location.href);
    const other = await browser.newPage({ viewport: { width: 1100, height: 750 } });
    try {
      await other.goto(link);
      await other.waitForFunction((id) => window.normalsLab && window.normalsLab.state() && window.normalsLab.state().mesh === id, s.mesh, { timeout: 60000 });
      assert.equal(await normalsOf(other), normals, 'the link gave other triangles, or another move');
      // The flips, the edge and the region were made on a mesh of their own and shown once.
      assert.equal((await other.evaluate(() => window.normalsLab.state())).meshesShown, 2, 'the shape, then the three edits shown one by one');
      assert.deepEqual(await other.evaluate(() => window.normalsLab.vertexPosition(7)), moved);
      // Undoing the move there takes it out of the link.
      await other.mouse.move(900, 400);
      await other.keyboard.press('Control+z');
      await other.waitForFunction((id) => window.normalsLab.state().mesh === id, s.mesh.replace(/\+move:[^+]*$/, ''));
      // The panel's shape controls show the link's shape: Generate starts from it.
      assert.equal((await other.evaluate(() => window.normalsLab.state())).generate, 'icosphere:2:regular:1');
      // A shipped mesh's edits are replayed once it has arrived; an edit that does not apply says so.
      await other.goto(link.replace(/mesh=[^&]*/, 'mesh=file:cube-small.obj+flips:2:5'));
      await other.waitForFunction(() => window.normalsLab && window.normalsLab.state() && window.normalsLab.state().mesh === 'file:cube-small.obj+flips:2:5', null, { timeout: 60000 });
      assert.equal(await other.evaluate(() => window.normalsLab.loadShape('icosphere:1:regular:1+flips:1:3+flip:1-1')), true, 'the mesh did not load');
      const bad = await other.evaluate(() => window.normalsLab.state());
      assert.equal(bad.mesh, 'icosphere:1:regular:1+flips:1:3');
      assert.match(bad.error, /edge 1-1 cannot flip/);
    } finally {
      await other.close();
    }
  });

  await check('a link to a file opened from disk waits for that file, then replays its edits on it', async () => {
    // A bumpy grid of triangles, its name with characters a link's id and hash must escape.
    const grid = (bump) => {
      const n = 7, lines = [];
      for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) lines.push(`v ${i} ${j} ${(bump * Math.sin(i * 1.3) * Math.cos(j * 0.7)).toFixed(6)}`);
      for (let j = 0; j + 1 < n; j++) for (let i = 0; i + 1 < n; i++) {
        const a = j * n + i + 1;
        lines.push(`f ${a} ${a + 1} ${a + n + 1}`, `f ${a} ${a + n + 1} ${a + n}`);
      }
      return lines.join('\n') + '\n';
    };
    const name = 'my scan+1 #2&.obj';
    assert.equal(await page.evaluate(([t, n]) => window.normalsLab.loadObj(t, n), [grid(0.3), name]), null);
    assert.ok(await page.evaluate(() => window.normalsLab.flipEdges(3, 12)) > 0, 'no edge flipped');
    const moved = await page.evaluate(() => { const p = window.normalsLab.vertexPosition(24); return [p[0] + 0.25, p[1] - 0.125, p[2] + 0.5]; });
    assert.ok(await page.evaluate((p) => window.normalsLab.moveVertex(24, p), moved));
    await frames(1);
    const s = await state();
    assert.match(s.mesh, /^obj:[0-9a-f]{16}:my%20scan%2B1%20%232%26\.obj\+flips:3:12\+move:25:[^+]+$/);
    assert.equal(s.label, 'my scan+1 #2&.obj, edited: 1 run of random flips, 1 vertex move');
    const normals = await normalsOf(page);
    const link = await page.evaluate(() => location.href);
    assert.ok(link.includes('#mesh=' + s.mesh + '&'), `the link does not name the file: ${link}`);
    const other = await browser.newPage({ viewport: { width: 1100, height: 750 } });
    try {
      await other.goto(link);
      await other.waitForFunction(() => window.normalsLab && window.normalsLab.state() && window.normalsLab.state().frame > 1, null, { timeout: 60000 });
      const waiting = await other.evaluate(() => window.normalsLab.state());
      assert.deepEqual(waiting.awaiting, { name, edits: 2 });
      assert.doesNotMatch(waiting.mesh, /^obj:/, 'a mesh shown that the link cannot carry');
      // Meanwhile the address bar keeps the link, and the panel asks for the file.
      assert.equal(await other.evaluate(() => location.href), link);
      const panel = await other.screenshot({ clip: { x: 0, y: 0, width: 400, height: 200 } });
      // The same file opened there: the flips and the move replay, to the bit.
      assert.equal(await other.evaluate(([t, n]) => window.normalsLab.loadObj(t, n), [grid(0.3), name]), null);
      const opened = await other.evaluate(() => window.normalsLab.state());
      assert.equal(opened.mesh, s.mesh);
      assert.equal(opened.awaiting, null);
      assert.equal(await normalsOf(other), normals, 'other triangles, or another move');
      assert.deepEqual(await other.evaluate(() => window.normalsLab.vertexPosition(24)), moved);
      await other.waitForFunction((l) => location.href === l, link);
      const after = await other.screenshot({ clip: { x: 0, y: 0, width: 400, height: 200 } });
      assert.ok(differ(panel, after), 'the panel looked the same waiting for the file and with it');
      // A file of that name with other contents: shown as it is, the edits not replayed, and said.
      await other.goto(link.replace('#', '?again#'));
      await other.waitForFunction(() => window.normalsLab && window.normalsLab.state() && window.normalsLab.state().awaiting, null, { timeout: 60000 });
      assert.equal(await other.evaluate(([t, n]) => window.normalsLab.loadObj(t, n), [grid(0.2), name]), null);
      const wrong = await other.evaluate(() => window.normalsLab.state());
      assert.match(wrong.mesh, /^obj:[0-9a-f]{16}:my%20scan%2B1%20%232%26\.obj$/);
      assert.notEqual(wrong.mesh, s.mesh.split('+')[0], 'other contents, the same fingerprint');
      assert.match(wrong.warning, /is not the file the link was made with \(my scan\+1 #2&\.obj, other contents\): its 2 edits were not replayed/);
      // A link from before links had fingerprints (obj:NAME): the file of that name takes its edits.
      await other.goto(link.replace('#', '?old#').replace(/mesh=[^&]*/, 'mesh=obj:old.obj+flips:3:12'));
      await other.waitForFunction(() => window.normalsLab && window.normalsLab.state() && window.normalsLab.state().awaiting, null, { timeout: 60000 });
      assert.deepEqual((await other.evaluate(() => window.normalsLab.state())).awaiting, { name: 'old.obj', edits: 1 });
      assert.equal(await other.evaluate((t) => window.normalsLab.loadObj(t, 'old.obj'), grid(0.3)), null);
      assert.match((await other.evaluate(() => window.normalsLab.state())).mesh, /^obj:[0-9a-f]{16}:old\.obj\+flips:3:12$/);
      // And a link to another mesh ends the wait.
      await other.goto(link.replace('#', '?third#'));
      await other.waitForFunction(() => window.normalsLab && window.normalsLab.state() && window.normalsLab.state().awaiting, null, { timeout: 60000 });
      await other.evaluate(() => { location.hash = '#mesh=icosphere:1:regular:1'; });
      await other.waitForFunction(() => window.normalsLab.state().mesh === 'icosphere:1:regular:1' && window.normalsLab.state().awaiting === null);
    } finally {
      await other.close();
    }
  });

  await check('switching tessellation reports how far each scheme moved; the edge tool flips the clicked edge', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('cylinder:8:regular:1')));
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('cylinder:8:random-flips:1')));
    const s = await state();
    assert.equal(s.generate, 'cylinder:8:random-flips:1');
    assert.ok(s.moved['equally-weighted'] > 1, JSON.stringify(s.moved));
    assert.ok(s.moved['angle-weighted'] < 1e-9, JSON.stringify(s.moved));  // planar quads: angle weighting does not care
    // The edge tool: click the surface near the middle of the free view.
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('icosphere:2:regular:1')));
    const faces = (await state()).faces;
    const before = await page.evaluate(() => window.normalsLab.vertexNormal(0, 'equally-weighted'));
    await retriangulateWith('e', 'edge');
    const after = await state();
    assert.equal(after.faces, faces);
    assert.ok(Object.values(after.moved).some((deg) => deg > 0), JSON.stringify(after.moved));
    await shot('edge-flip');
    await page.keyboard.press('e');
    await page.waitForFunction(() => window.normalsLab.state().tool === 'orbit');
    assert.ok(before);
  });

  await check('Exercise 2.1: q dragged on the canvas, even outside the polygon, keeps the signed areas summing to its area', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('scene:polygon')));
    await frames(2);
    const s0 = await state();
    assert.equal(s0.tool, 'orbit');
    assert.ok(Math.abs(s0.polygonArea - 3) < 1e-12, `polygon area ${s0.polygonArea}`);  // the L of the scene: 2·1 + 1·1
    const at = await page.evaluate(() => window.normalsLab.sceneQScreenPosition());
    assert.ok(at, 'q is not on the canvas');
    const camera = () => page.evaluate(() => location.hash.match(/cam=[^&]*/)[0]);
    const cam0 = await camera();
    await page.mouse.move(at.x, at.y);
    await frames(1);
    await page.mouse.down();
    await frames(1);
    await page.mouse.move(at.x + 420, at.y, { steps: 6 });
    await frames(1);
    await page.mouse.up();
    await frames(2);
    const s1 = await state();
    const moved = Math.hypot(s1.sceneQ[0] - s0.sceneQ[0], s1.sceneQ[1] - s0.sceneQ[1]);
    assert.ok(moved > 0.5, `q moved by ${moved}: ${JSON.stringify(s0.sceneQ)} → ${JSON.stringify(s1.sceneQ)}`);
    const outside = s1.sceneQ[0] > 2 || s1.sceneQ[1] < 0 || (s1.sceneQ[0] > 1 && s1.sceneQ[1] > 1);
    assert.ok(outside, `q ${JSON.stringify(s1.sceneQ)} is still inside the polygon`);
    assert.ok(Math.abs(s1.signedAreaSum - s1.polygonArea) < 1e-9, `sum ${s1.signedAreaSum} vs area ${s1.polygonArea}`);
    assert.equal(await camera(), cam0);  // grabbing q does not orbit
    await shot('exercise-polygon');
  });

  await check('the region tool retriangulates the faces around the clicked one: polygons split, no vertex moves', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('cube:3:regular:1:quads')));
    const s0 = await state();
    const positions = () => page.evaluate(() => { const out = []; for (let v = 0; v < window.normalsLab.state().vertices; ++v) out.push(window.normalsLab.vertexPosition(v)); return out; });
    const p0 = await positions();
    await retriangulateWith('t', 'region');
    const s1 = await state();
    assert.ok(s1.faces > s0.faces, `faces ${s0.faces} → ${s1.faces}`);  // quads became triangle pairs
    assert.equal(s1.vertices, s0.vertices);
    const p1 = await positions();
    assert.deepEqual(p1, p0);
    assert.ok(s1.moved['equally-weighted'] > 0.1, JSON.stringify(s1.moved));  // splitting quads tilts equal weights
    await shot('region');
    await page.keyboard.press('t');
    await page.waitForFunction(() => window.normalsLab.state().tool === 'orbit');
    // The same through the API, Delaunay on a triangle mesh; a face that does not exist is refused.
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('plane:8:random-flips:2')));
    const r = await page.evaluate(() => window.normalsLab.retriangulateRegion(40, 3, 'delaunay'));
    assert.ok(r && r.polygonsSplit === 0 && r.flips >= 0, JSON.stringify(r));
    assert.equal(await page.evaluate(() => window.normalsLab.retriangulateRegion(1e6)), null);
  });

  await check('the convergence study of the panel\'s shape: equal weighting first order on a random-flip cylinder, angle weighting exact; second order on a regular torus', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('cylinder:8:random-flips:1')));
    const flips = await page.evaluate(() => window.normalsLab.study());
    assert.deepEqual([flips.shape, flips.tessellation, flips.levels.length], ['cylinder', 'random-flips', 5]);
    for (let l = 1; l < flips.levels.length; l++) {
      const [a, b] = [flips.levels[l - 1], flips.levels[l]];
      assert.equal(b.resolution, 2 * a.resolution, 'the resolution doubles');
      assert.ok(b.h < a.h && b.vertices > a.vertices, `level ${l} is not finer`);
    }
    const equally = flips.order['equally-weighted'];
    assert.ok(equally > 0.5 && equally < 1.5, `equally weighted order ${equally}, not first`);
    assert.ok(flips.levels.every((level) => level.rms['angle-weighted'] < 1e-9), 'angle weighting is not exact on the cylinder');
    assert.equal(flips.order['angle-weighted'], null, 'no order where every level is exact');
    await shot('convergence-study');
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('torus:8:regular:1')));
    const regular = await page.evaluate(() => window.normalsLab.study());
    assert.deepEqual([regular.shape, regular.tessellation], ['torus', 'regular']);
    for (const s of ['equally-weighted', 'area-weighted', 'angle-weighted', 'mean-curvature'])
      assert.ok(regular.order[s] > 1.5, `${s}: order ${regular.order[s]} on the regular torus`);
  });

  await check('high-DPI screens and window resizes get a canvas of device pixels', async () => {
    const hidpi = await browser.newPage({ viewport: { width: 800, height: 600 }, deviceScaleFactor: 2 });
    hidpi.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
    await openApp(hidpi, url);
    const size = () => hidpi.evaluate(() => [document.getElementById('canvas').width, document.getElementById('canvas').height]);
    await hidpi.waitForFunction(() => document.getElementById('canvas').width === 1600, null, { timeout: 30000 });
    assert.deepEqual(await size(), [1600, 1200]);
    const sharp = await hidpi.evaluate(() => window.normalsLab.state());
    assert.deepEqual([sharp.fontPixels, sharp.fontScale], [26, 1]);  // device pixels, as the canvas
    assert.equal(sharp.panelOpen, true);  // 800 CSS pixels wide, not a phone: the panel opens
    await hidpi.setViewportSize({ width: 640, height: 480 });
    await hidpi.waitForFunction(() => document.getElementById('canvas').width === 1280, null, { timeout: 30000 });
    assert.deepEqual(await size(), [1280, 960]);
    await hidpi.screenshot({ path: path.join(shots, 'hidpi-resized.png') });
    await hidpi.close();
  });

  await check('a phone: the panel starts collapsed; a finger orbits, two pinch and pan, taps inspect and open the panel, a swipe scrolls it', async () => {
    const phone = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true });
    const p = await phone.newPage();
    p.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
    const { state: st, frames: phoneFrames } = await openApp(p, url);
    const frame = () => phoneFrames(1);
    const camera = async () => (await p.evaluate(() => location.hash)).match(/cam=([^&]*)/)[1].split(',').map(Number);
    const cdp = await phone.newCDPSession(p);
    const touch = async (type, points) => { await cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points }); await frame(); };
    // Fingers from `from` to `to` (lists of points, one per finger), in five steps.
    const gesture = async (from, to) => {
      await touch('touchStart', from.map((q, id) => ({ ...q, id })));
      for (let k = 1; k <= 5; ++k)
        await touch('touchMove', from.map((q, id) => ({ x: q.x + (to[id].x - q.x) * k / 5, y: q.y + (to[id].y - q.y) * k / 5, id })));
      await touch('touchEnd', []);
      await frame();
    };
    await frame();
    assert.equal((await st()).panelOpen, false, 'the panel covers the phone at start');
    await gesture([{ x: 195, y: 430 }], [{ x: 195, y: 430 }]);  // a tap on the mesh: its vertex's table
    const tapped = await st();
    assert.notEqual(tapped.hoverVertex, null, 'a tap on the mesh shows no vertex');
    assert.ok(tapped.hoverWidth > 0 && tapped.hoverWidth <= 780, `the vertex's table is ${tapped.hoverWidth} pixels wide, the phone 780`);
    await p.screenshot({ path: path.join(shots, 'phone-tap.png') });
    const c0 = await camera();
    await gesture([{ x: 250, y: 430 }], [{ x: 175, y: 455 }]);  // one finger, 75 px left: orbit
    const c1 = await camera();
    assert.ok(Math.abs(c1[0] - c0[0] - 75 * 2 * 0.008) < 2e-3, `yaw ${c0[0]} to ${c1[0]} for 150 device pixels`);
    assert.equal(c1[2], c0[2]);
    assert.equal((await st()).hoverVertex, null, 'the table stays after an orbit');
    await gesture([{ x: 175, y: 430 }, { x: 215, y: 430 }], [{ x: 135, y: 430 }, { x: 255, y: 430 }]);  // spread 40 to 120 px
    const c2 = await camera();
    assert.ok(Math.abs(c2[2] / c1[2] - 1 / 3) < 2e-3, `pinch: distance ${c1[2]} to ${c2[2]}, not a third`);
    assert.deepEqual(c2.slice(0, 2), c1.slice(0, 2));
    await gesture([{ x: 175, y: 430 }, { x: 215, y: 430 }], [{ x: 175, y: 330 }, { x: 215, y: 330 }]);  // both up: pan
    const c3 = await camera();
    assert.ok(c3.slice(3).some((t, i) => t !== c2[3 + i]), 'two fingers moving together do not pan');
    assert.ok(Math.abs(c3[2] / c2[2] - 1) < 2e-3, 'a pan without a spread zooms');
    // A double tap: the orbit centre at a vertex of the unit sphere. Its four events in one task, so
    // that the taps are well within the app's 400 ms however long SwiftShader takes over a frame.
    await p.evaluate(() => {
      const c = document.getElementById('canvas'), finger = new Touch({ identifier: 1, target: c, clientX: 195, clientY: 430 });
      for (const [type, touches] of [['touchstart', [finger]], ['touchend', []], ['touchstart', [finger]], ['touchend', []]])
        c.dispatchEvent(new TouchEvent(type, { touches, changedTouches: [finger], bubbles: true, cancelable: true }));
    });
    await frame();
    await frame();
    const centre = (await camera()).slice(3);
    assert.ok(Math.abs(Math.hypot(...centre) - 1) < 0.01, `a double tap set the orbit centre to ${centre}`);
    await gesture([{ x: 200, y: 15 }], [{ x: 200, y: 15 }]);  // a tap on the title
    assert.equal((await st()).panelOpen, true, 'a tap on the title does not open the panel');
    await p.screenshot({ path: path.join(shots, 'phone-panel.png') });
    const before = (await st()).panelScroll;
    await gesture([{ x: 14, y: 700 }], [{ x: 14, y: 400 }]);  // the panel's left margin, 300 px up
    const after = (await st()).panelScroll;
    assert.ok(after > before + 100 && after <= before + 600 + 1, `a swipe up scrolled the panel from ${before} to ${after} device pixels`);
    assert.equal((await st()).panelOpen, true);
    await phone.close();
  });

  await check((isolated ? 'cross-origin isolated, the pass runs on two threads with the one-thread build\'s normals to the bit, and the clock times a vertex move in microseconds'
                        : 'not cross-origin isolated, the page runs the one-thread build, with the pthreads build\'s normals to the bit') +
              '; isolated with a worker\'s script that is not, the one-thread build', async () => {
    const shape = 'icosphere:6:regular:1';  // 81,920 faces: two threads' worth (32,768 faces each at least)
    const cores = await page.evaluate(() => navigator.hardwareConcurrency);
    const threads = (iso) => (iso ? Math.min(cores, 2) : 1);
    assert.equal(await page.evaluate(() => window.crossOriginIsolated), isolated);
    assert.ok(await page.evaluate((id) => window.normalsLab.loadShape(id), shape));
    const s = await state();
    assert.deepEqual([s.passThreads, s.recomputeThreads, s.fineClock], [threads(isolated), threads(isolated), isolated]);
    await page.mouse.move(200, 300);
    await page.mouse.wheel(0, -100000);  // the panel's top, where the performance line gives the threads
    await shot(isolated ? 'two-threads' : 'one-thread');
    const b = await page.evaluate(() => window.normalsLab.bench(1, 2));
    assert.equal(b.threads, threads(isolated));
    const here = await normalsOf(page);
    // A vertex move's local update, some tens of microseconds: on the fine clock above zero.
    assert.ok(await page.evaluate(() => window.normalsLab.moveVertex(7, window.normalsLab.vertexPosition(7).map((x) => x * 1.01))));
    const moved = await state();
    assert.ok(moved.localUpdateMs >= (isolated ? 1e-9 : 0) && moved.localUpdateMs < 50, `the local update read ${moved.localUpdateMs} ms`);
    // The same mesh on a page served another way: its isolation and its build's threads, the same normals.
    const servedAt = async (address, iso, passThreads) => {
      const p = await browser.newPage({ viewport: { width: 1100, height: 750 } });
      p.on('pageerror', (e) => consoleErrors.push(String(e)));
      const { state: st } = await openApp(p, address);
      assert.equal(await p.evaluate(() => window.crossOriginIsolated), iso);
      assert.ok(await p.evaluate((id) => window.normalsLab.loadShape(id), shape));
      const o = await st();
      assert.deepEqual([o.passThreads, o.recomputeThreads, o.fineClock, o.vertices], [passThreads, passThreads, iso, s.vertices]);
      assert.equal(await normalsOf(p), here);
      await p.close();
    };
    await servedAt(otherUrl, !isolated, threads(!isolated));  // the other build
    await servedAt(pageOnlyUrl, true, 1);  // isolated, but the worker's script without the headers: the one-thread build
  });

  await check('30 links of random, hostile parts pasted over the page: the app goes on drawing, and neither the address bar nor state() holds a NaN or an infinity', async () => {
    const p = await browser.newPage({ viewport: { width: 800, height: 600 } });
    p.on('pageerror', (e) => consoleErrors.push(String(e)));  // not the console's 404s: some links name teaching-set files that are not there
    const { state } = await openApp(p, url);
    let seed = 20261220;  // a seeded generator: the same links every run
    const pick = (a) => { seed = (seed * 1103515245 + 12345) % 2147483648; return a[Math.floor((seed / 2147483648) * a.length)]; };
    const numbers = ['0', '1', '-1', '3', '1e99', 'nan', 'inf', '-inf', '', 'abc', '99999999999999999999', '0.5', '-0', '1e-320', '4294967296'];
    const n = () => pick(numbers);
    const edit = () => pick([`flips:${n()}:${n()}`, `flip:${n()}-${n()}`, `region:${n()}:${n()}:${pick(['delaunay', 'random', 'x'])}:${n()}`, `move:${n()}:${n()}:${n()}:${n()}`, '', ':']);
    const mesh = () => pick([`${pick(['icosphere', 'torus', 'cube', 'plane', 'schwarz-lantern', 'blob'])}:${pick(['1', '2', '0', '-1', '99', 'x'])}:${pick(['regular', 'random-flips', 'fans', 'x'])}:${n()}`,
                             `scene:${pick(['polygon', 'band', 'x'])}`, `file:${pick(['bump-regular.obj', 'x.obj', ''])}`]) + `+${edit()}+${edit()}`;
    for (let i = 0; i < 30; ++i) {  // about a second each under SwiftShader
      const link = `#mesh=${mesh()}&scheme=${pick(['angle-weighted', 'x'])}&ha=${n()}&hb=${n()}&cam=${[n(), n(), n(), n(), n(), n()].join(',')}&ui=${n()}&glen=${n()}`;
      const frame = (await state()).frame;
      await p.evaluate((h) => { location.hash = h; }, link);
      await p.waitForFunction((t) => window.normalsLab.state().frame >= t + 2, frame, { timeout: 60000 });
      const [hash, json] = await p.evaluate(() => [location.hash, JSON.stringify(window.normalsLab.state())]);
      assert.doesNotMatch(hash, /nan|inf/i, link);
      assert.doesNotMatch(json.replace(/"(error|warning)":"[^"]*"/g, ''), /NaN|Infinity|\bnan\b|\binf\b/, link);
    }
    await p.close();
  });

  await check('no console errors', async () => { assert.deepEqual(consoleErrors, []); });
} finally {
  await browser.close();
  server.close(), otherServer.close(), pageOnlyServer.close();
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
