// The picture and the keys: the default mesh, the schemes, wireframe, flat, glyphs, the camera, the link.
import assert from 'node:assert/strict';
import path from 'node:path';

export default async function ({ page, state, frames, shot, pixels, differ, browser, url, shots, kSchemes, openApp, check, newPage }) {
  await check('opens on a default mesh and draws it', async () => {
    const s = await state();
    assert.ok(s.vertices > 0 && s.faces > 0, JSON.stringify(s));
    assert.equal(s.mesh, 'icosphere:3:regular:1');
    // The panel's cost of a recompute: a small mesh's, below the clock's tick, is a mean over calls.
    assert.ok(s.recomputeMs > 0 && s.recomputeMs < 20, `recomputeMs ${s.recomputeMs}`);
    assert.ok(s.firstFrameMs > 0 && s.firstFrameMs < 60000, `firstFrameMs ${s.firstFrameMs}`);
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
    // Nothing changing, the frames go on but draw nothing (the canvas keeps its picture); a key that
    // changes the picture draws again.
    const idle = await state();
    await frames(10);
    const after = await state();
    assert.ok(after.frame >= idle.frame + 10 && after.framesDrawn === idle.framesDrawn, `${after.framesDrawn - idle.framesDrawn} of 10 idle frames drew`);
    assert.ok(!differ(b, await shot('wireframe-off-idle')), 'the idle canvas lost its picture');
    await page.keyboard.press('w');
    await page.waitForFunction((w) => window.normalsLab.state().wireframe === w, before.wireframe);
    assert.ok((await state()).framesDrawn > after.framesDrawn, 'W drew nothing');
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

  // The README's picture, from one of its links, opened cold: no error in the panel.
  await check("the README's picture: a prepared link opens without an error", async () => {
    const other = await newPage({ width: 1280, height: 800 });
    const link = '#mesh=cube:3:random-flips:7&scheme=angle-weighted&heat=1&ha=equally-weighted&hb=angle-weighted&cam=0.700,0.450,4.2,0,0,0';
    const { state: st, frames: fr } = await openApp(other, url + link);
    await fr(3);
    const s = await st();
    assert.deepEqual([s.error, s.warning, s.mesh, s.heatmap], ['', '', 'cube:3:random-flips:7', true]);
    await other.screenshot({ path: path.join(shots, 'readme.png') });
    await other.close();
  });
}
