// The web app's browser test in headless Chromium (Debian's), driven by playwright-core: every
// feature file of features/ in turn, on one page (each leaves it as the next expects), then no
// console errors. Usage: node run.mjs SITE_DIR SCREENSHOT_DIR [--no-isolation]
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
// A page served without the headers is isolated by the site's service worker unless opened with
// ?coi=0: the one-thread build the checks of a plain host expect (features/site.mjs tests the worker).
const url = isolated ? server.url : server.url + '?coi=0', otherUrl = isolated ? otherServer.url + '?coi=0' : otherServer.url;
const pageOnlyUrl = pageOnlyServer.url + '?coi=0';  // its worker's script as that host serves it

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
let mainPage = null;  // the page the checks drive, once open
async function check(name, fn) {
  const t0 = Date.now(), took = () => `(${((Date.now() - t0) / 1000).toFixed(1)} s)`;
  try { await fn(); passed++; console.log(`ok   ${name} ${took()}`); }
  catch (e) {
    failed++;
    console.log(`FAIL ${name} ${took()}\n     ${e.message.split('\n').join('\n     ')}`);
    // What the page showed when it failed, for a run that cannot be watched (CI).
    if (mainPage) await mainPage.screenshot({ path: path.join(shots, `failed-${failed}.png`) }).catch(() => {});
  }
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

// Pastes `hash` over page p's address as a person would and resolves once the app has drawn two
// frames after handling the hashchange (a listener added after the app's runs after it): under load a
// frame can come between the assignment and the event, so counting frames from the assignment races.
async function pasteLink(p, hash) {
  const frame = await p.evaluate((h) => new Promise((resolve) => {
    if (location.hash === h) throw new Error(`the address already shows ${h}: no hashchange would come`);
    window.addEventListener('hashchange', () => resolve(window.normalsLab.state().frame), { once: true });
    location.hash = h;
  }), hash);
  await p.waitForFunction((t) => window.normalsLab.state().frame >= t + 2, frame, { timeout: 60000 });
  return p.evaluate(() => window.normalsLab.state());
}

// E2E_FEATURES=links,edits runs those alone, for a person at work on them (ctest runs them all, in two entries).
const allFeatures = ['view', 'links', 'files', 'out_of_memory', 'inspect', 'edits', 'edit_links', 'exercises', 'classroom', 'devices', 'threads', 'site'];
// The checks' other pages share one browser context: a page opens there in about half the time a
// page of a context of its own takes (the compiled module and the files are cached).
let sharedContext = null;
async function newPage(viewport) {
  sharedContext = sharedContext || (await browser.newContext());
  const p = await sharedContext.newPage();
  await p.setViewportSize(viewport);
  return p;
}

// E2E_SKIP=a,b runs all but those (ctest runs them in an entry of their own).
const skipped = (process.env.E2E_SKIP || '').split(',');
const features = (process.env.E2E_FEATURES ? process.env.E2E_FEATURES.split(',') : allFeatures).filter((f) => !skipped.includes(f));
const started = Date.now();
try {
  const page = mainPage = await browser.newPage({ viewport: { width: 1100, height: 750 } });
  // The one expected error: the 404 of the deliberately missing teaching mesh below.
  // Emscripten's warning that the main thread waited on a thread (a console.warn) counts as one too.
  page.on('console', (m) => {
    if ((m.type() === 'error' && !m.location().url.endsWith('/meshes/no-such.obj')) || /Blocking on the main thread/.test(m.text())) consoleErrors.push(m.text());
  });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  const { state, frames } = await openApp(page, url);
  const shot = async (name) => { await frames(2); return page.screenshot({ path: path.join(shots, name + '.png') }); };
  // A PNG's pixels (a Buffer, or a data URL), decoded in the page and counted: `classify(r, g, b, x, y,
  // width, height)`, a function of its arguments alone (it runs in the page, from its source), names
  // each pixel's kinds (a key, an array of keys, or null); resolves with {width, height, counts}.
  const countPixels = (png, classify) => page.evaluate(async ([src, fn]) => {
    const img = new Image(); img.src = src; await img.decode();
    const c = document.createElement('canvas'); c.width = img.width; c.height = img.height;
    const g = c.getContext('2d'); g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data, kinds = new Function(`return (${fn})`)(), counts = {};
    for (let i = 0; i < d.length; i += 4) {
      const keys = kinds(d[i], d[i + 1], d[i + 2], (i / 4) % c.width, Math.floor(i / 4 / c.width), c.width, c.height);
      for (const k of keys === null ? [] : [].concat(keys)) counts[k] = (counts[k] || 0) + 1;
    }
    return { width: img.width, height: img.height, counts };
  }, [typeof png === 'string' ? png : 'data:image/png;base64,' + png.toString('base64'), classify.toString()]);
  // Canvas pixels right of the panel (x ≥ 400, so that the panel's own colours do not count): the
  // background's, magenta's, and how many colours.
  const pixels = async (png) => {
    const { width, height, counts } = await countPixels(png, (r, g, b, x) => {
      if (x < 400) return null;
      const keys = ['c' + ((r << 16) | (g << 8) | b)];
      if (r === 245 && g === 245 && b === 247) keys.push('background');
      if (r > 200 && g < 120 && b > 200) keys.push('magenta');
      return keys;
    });
    return { total: width * height * (1 - 400 / width), background: counts.background || 0, magenta: counts.magenta || 0,
             colours: Object.keys(counts).filter((k) => k.startsWith('c')).length };
  };
  const differ = (a, b) => Buffer.compare(a, b) !== 0;
  // Two schemes' normals of every vertex of the mesh a page shows, as text to compare to the bit.
  const normalsOf = (p) => p.evaluate(() => {
    const L = window.normalsLab;
    return JSON.stringify(Array.from({ length: L.state().vertices }, (_, i) => ['equally-weighted', 'mean-curvature'].map((id) => L.vertexNormal(i, id))));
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

  // A press at `at` as a person makes it (ImGui reads the position a frame before the press); resolves
  // with the button held. dragBy: such a press, moved by (dx, dy) in `steps`, released.
  const pressAt = async (at) => {
    await page.mouse.move(at.x, at.y);
    await frames(1);
    await page.mouse.down();
    await frames(2);
  };
  const dragBy = async (at, dx, dy, steps = 3) => {
    await pressAt(at);
    await page.mouse.move(at.x + dx, at.y + dy, { steps });
    await frames(1);
    await page.mouse.up();
    await frames(2);
  };

  // Where the panel item labelled `label` (its nth) is, first scrolling the panel with the wheel, as
  // a person would, until it shows whole. clickPanelItem: a click on it; resolves two frames after.
  const findPanelItem = async (label, nth = 0) => {
    let seen = null;  // the last record, whole or not: said when the item never shows whole
    const query = async () => {
      const r = await page.evaluate(([l, n]) => window.normalsLab.panelItem(l, n), [label, nth]);
      seen = r || seen;
      return r && r.whole ? r : null;
    };
    // Whole, and where it was a frame before: a change of the panel's content (a scheme's notes)
    // moves what follows a frame later, where the scroll is held to the new content's end.
    const find = async () => {
      for (let tries = 0; tries < 5; tries++) {
        const a = await query();
        if (!a) return null;
        await frames(1);
        const b = await query();
        if (b && b.x === a.x && b.y === a.y) return b;
      }
      return null;
    };
    let r = await find();
    for (let notch = 0; !r && notch < 60; notch++) {
      const before = (await state()).panelScroll;
      await page.mouse.move(200, 400);
      await page.mouse.wheel(0, notch < 30 ? 100 : -100);
      await frames(2);
      if ((await state()).panelScroll === before && notch < 30) notch = 29;  // at the bottom: up instead
      r = await find();
    }
    assert.ok(r && r.height > 2, `no "${label}" in the panel` + (seen ? `, last seen at ${JSON.stringify(seen)}` : ''));
    return r;
  };
  // A click in the middle of a panel item's rect `r`, a frame between its parts.
  const clickRect = async (r) => {
    await page.mouse.move(r.x + r.width / 2, r.y + r.height / 2);
    await frames(1);
    await page.mouse.down();
    await frames(1);
    await page.mouse.up();
  };
  const clickPanelItem = async (label, nth = 0) => {
    await clickRect(await findPanelItem(label, nth));
    await frames(2);
  };

  // Dismisses the messages over the canvas, one "dismiss" at a time, clicked where it shows whole (a
  // window that has just grown is laid out whole a frame later); resolves once none is left.
  const dismissMessages = async () => {
    for (let tries = 0; tries < 40; tries++) {
      const r = await page.evaluate(() => window.normalsLab.panelItem('dismiss'));
      if (!r) return;
      if (r.whole) await clickRect(r);
      await frames(2);
    }
    assert.fail(`a "dismiss" is left: ${JSON.stringify(await page.evaluate(() => window.normalsLab.panelItem('dismiss')))}`);
  };

  // Opens the panel's section of this header where it is closed.
  const openSection = async (label) => { if (!(await findPanelItem(label)).open) await clickPanelItem(label); };

  const context = { page, state, frames, shot, pressAt, dragBy, findPanelItem, clickPanelItem, dismissMessages, openSection, countPixels, pixels, differ, normalsOf, browser, url, otherUrl, pageOnlyUrl, isolated, shots, consoleErrors,
                    kSchemes, degreesBetween, openApp, pasteLink, newPage, check, retriangulateWith, site, serveSite };
  for (const feature of features) {
    const t0 = Date.now();
    await (await import(`./features/${feature}.mjs`)).default(context);
    console.log(`     ${feature}: ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  }
  await check('no console errors', async () => { assert.deepEqual(consoleErrors, []); });
} finally {
  await browser.close();
  server.close(), otherServer.close(), pageOnlyServer.close();
}
console.log(`browser test: ${((Date.now() - started) / 1000).toFixed(0)} s`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
