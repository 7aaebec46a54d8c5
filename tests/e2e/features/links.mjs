// Links: a shared link opens that view; what a link holds that does not apply; the presentation scale.
import assert from 'node:assert/strict';
import path from 'node:path';

export default async function ({ page, state, frames, pixels, browser, url, shots, consoleErrors, openApp, pasteLink, check, newPage }) {
  await check('a shared link opens exactly that view', async () => {
    const link = await page.evaluate(() => location.href);
    const other = await newPage({ width: 1100, height: 750 });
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
    const other = await newPage({ width: 640, height: 480 });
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
    const pasted = (hash) => pasteLink(other, hash);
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

  await check('the presentation scale travels in the link and scales the panel', async () => {
    const base = await page.evaluate(() => location.href.split('#')[0]);
    const other = await newPage({ width: 1100, height: 750 });
    const scaled = await (await openApp(other, base + '#mesh=icosphere:2:regular:1&ui=2.00')).state();
    assert.equal(scaled.uiScale, 2);
    // The font rasterised at twice its 13 pixels, not a 13-pixel atlas drawn twice as large (blurred).
    assert.equal(scaled.fontPixels, 26);
    assert.equal(scaled.fontScale, 1);
    assert.equal(scaled.panelOpen, true, 'a lecturer\'s large UI opens with the panel collapsed');
    await other.screenshot({ path: path.join(shots, 'presentation-scale.png') });
    await other.close();
    // A link's NaN scale or glyph length falls back to the defaults (a NaN would blank the panel).
    const odd = await newPage({ width: 1100, height: 750 });
    await odd.goto(base + '#mesh=icosphere:2:regular:1&ui=nan&glen=nan');
    await odd.waitForFunction(() => window.normalsLab && window.normalsLab.state() !== null, null, { timeout: 60000 });
    await odd.evaluate(() => window.normalsLab.ready);
    const fallback = await odd.evaluate(() => window.normalsLab.state());
    assert.deepEqual([fallback.uiScale, fallback.fontPixels], [1, 13]);
    assert.ok(Math.abs(fallback.glyphLength - 0.8) < 1e-6, String(fallback.glyphLength));  // 0.8 as a float
    await odd.close();
  });

  // The model's side of hostile links runs natively (tests/lab: the link corpus, and lab_soak's random
  // links); here, what only the page has: the address bar the app writes, and the drawing going on.
  await check('6 links of random, hostile parts pasted over the page: the app goes on drawing, and neither the address bar nor state() holds a NaN or an infinity', async () => {
    const p = await newPage({ width: 800, height: 600 });
    p.on('pageerror', (e) => consoleErrors.push(String(e)));  // not the console's 404s: some links name teaching-set files that are not there
    await openApp(p, url);
    let seed = 20261220;  // a seeded generator: the same links every run
    const pick = (a) => { seed = (seed * 1103515245 + 12345) % 2147483648; return a[Math.floor((seed / 2147483648) * a.length)]; };
    const numbers = ['0', '1', '-1', '3', '1e99', 'nan', 'inf', '-inf', '', 'abc', '99999999999999999999', '0.5', '-0', '1e-320', '4294967296'];
    const n = () => pick(numbers);
    const edit = () => pick([`flips:${n()}:${n()}`, `flip:${n()}-${n()}`, `region:${n()}:${n()}:${pick(['delaunay', 'random', 'x'])}:${n()}`, `move:${n()}:${n()}:${n()}:${n()}`, '', ':']);
    const mesh = () => pick([`${pick(['icosphere', 'torus', 'cube', 'plane', 'schwarz-lantern', 'blob'])}:${pick(['1', '2', '0', '-1', '99', 'x'])}:${pick(['regular', 'random-flips', 'fans', 'x'])}:${n()}`,
                             `scene:${pick(['polygon', 'band', 'x'])}`, `file:${pick(['bump-regular.obj', 'x.obj', ''])}`]) + `+${edit()}+${edit()}`;
    for (let i = 0; i < 6; ++i) {  // about a second each under SwiftShader
      const link = `#mesh=${mesh()}&scheme=${pick(['angle-weighted', 'x'])}&ha=${n()}&hb=${n()}&cam=${[n(), n(), n(), n(), n(), n()].join(',')}&ui=${n()}&glen=${n()}`;
      await pasteLink(p, link);
      const [hash, json] = await p.evaluate(() => [location.hash, JSON.stringify(window.normalsLab.state())]);
      assert.doesNotMatch(hash, /nan|inf/i, link);
      assert.doesNotMatch(json.replace(/"(error|warning)":"[^"]*"/g, ''), /NaN|Infinity|\bnan\b|\binf\b/, link);
    }
    await p.close();
  });
}
