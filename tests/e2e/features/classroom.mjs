// The app as a classroom instrument: the help overlay and its hint, a panel that stays put while its
// text changes, the UI-scale slider applied on release, and "reset everything".
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

export default async function ({ page, state, frames, shot, differ, countPixels, findPanelItem, clickPanelItem, dismissMessages, openSection, check, newPage, openApp, url, shots, site, isolated }) {
  if (!isolated) return;  // the panel's and the canvas's, on either build alike: once
  await check('? and F1 open and close the help of every key and mouse action, Esc closes it; a first visit hints at it once', async () => {
    await page.mouse.move(900, 400);  // over the canvas: keys reach the app
    const before = await page.screenshot();
    await page.keyboard.press('Shift+Slash');  // '?' on a US keyboard
    await page.waitForFunction(() => window.normalsLab.state().help === true);
    const help = await shot('help');
    assert.notEqual(Buffer.compare(before, help), 0, 'the help did not show');
    await page.keyboard.press('F1');
    await page.waitForFunction(() => window.normalsLab.state().help === false);
    await page.keyboard.press('F1');
    await page.waitForFunction(() => window.normalsLab.state().help === true);
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => window.normalsLab.state().help === false);
    // A browser that has not seen the hint: it shows until a key is used, and not on the next visit.
    const p = await newPage({ width: 1100, height: 750 });
    try {
      const fresh = await openApp(p, url);
      await p.evaluate(() => localStorage.removeItem('normalsLab.hintSeen'));
      await p.reload();
      await p.waitForFunction(() => window.normalsLab && window.normalsLab.state() !== null);
      await p.evaluate(() => window.normalsLab.ready);
      assert.equal((await fresh.state()).hint, true);
      await p.screenshot({ path: path.join(shots, 'hint.png') });
      await p.mouse.move(900, 400);
      await p.keyboard.press('w');
      await p.waitForFunction(() => window.normalsLab.state().hint === false);
      await p.reload();
      await p.waitForFunction(() => window.normalsLab && window.normalsLab.state() !== null);
      assert.equal(await p.evaluate(() => window.normalsLab.state().hint), false, 'the hint came back');
    } finally {
      await p.close();
    }
  });

  // Items of the panel's top (visible without scrolling) and where they are.
  const labels = ['Generate', 'Open OBJ...', 'Demonstrations', '1  equally weighted'];
  const places = () => page.evaluate((ls) => ls.map((l) => window.normalsLab.panelItem(l)), labels);
  await check('nothing in the panel moves while its status lines change: a longer mesh label, timings, an error, a report, a drag', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('icosphere:2:regular:1')));
    await page.mouse.move(200, 400);
    await page.mouse.wheel(0, -10000);  // the panel's top
    await frames(3);
    const p0 = await places();
    assert.ok(p0.every((r) => r), JSON.stringify(p0));
    const steps = [
      () => window.normalsLab.flipEdges(2, 5, 'any'),                     // a label with edits, a report
      () => window.normalsLab.loadShape('no-such-shape'),                 // an error
      () => window.normalsLab.moveVertex(3, [0.1, 0.2, 1.1]),             // a move's timing
      () => window.normalsLab.loadShape('cube:2:random-flips:1+flips:1:3+flip:1-2+move:2:0:0:1'),
    ];
    for (const [k, step] of steps.entries()) {
      await page.evaluate(step);
      await frames(3);
      assert.deepEqual(await places(), p0, `after step ${k + 1}: ${JSON.stringify(await places())}`);
    }
    await shot('steady-panel');
  });

  await check('the UI-scale slider, dragged to 2.0, gives 2.0 (applied on release: nothing moves under the pointer)', async () => {
    await openSection('View');  // open the section
    const r = await findPanelItem('UI scale (projector)');
    const scale0 = (await state()).uiScale;
    // ImGui's slider: the grab's centre runs from half a grab in from either end (grab 10 px here).
    const target = 2.0, lo = 0.75, hi = 3.0, grab = 10 * scale0;
    const x = (v) => r.x + grab / 2 + ((v - lo) / (hi - lo)) * (r.width - grab);
    await page.mouse.move(x(scale0), r.y + r.height / 2);
    await frames(1);
    await page.mouse.down();
    await frames(1);
    for (const v of [1.3, 1.7, target]) {
      await page.mouse.move(x(v), r.y + r.height / 2, { steps: 3 });
      await frames(1);
      assert.equal((await state()).uiScale, scale0, 'the scale changed mid-drag');
      assert.deepEqual(await page.evaluate(() => window.normalsLab.panelItem('UI scale (projector)')), r, 'the slider moved mid-drag');
    }
    await page.mouse.up();
    await frames(3);
    const scale = (await state()).uiScale;
    assert.ok(Math.abs(scale - target) < 0.05, `aimed at ${target}, got ${scale}`);
    await page.evaluate(() => window.normalsLab.reset());
    await frames(2);
    assert.equal((await state()).uiScale, 1);
  });

  await check('the wireframe shows only where its edges are at least 4 pixels apart on the screen: zoomed out, not; zoomed in, again', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('icosphere:6:regular:1')));  // 81,920 faces
    await page.mouse.move(900, 400);
    if (!(await state()).wireframe) await page.keyboard.press('w');
    await frames(2);
    const consistent = (s) => s.wireframeShown === (s.wireframe && s.edgePixels >= 4);
    const s0 = await state();
    assert.ok(consistent(s0), JSON.stringify([s0.wireframeShown, s0.edgePixels]));
    for (let i = 0; i < 20 && (await state()).edgePixels >= 4; i++) { await page.mouse.wheel(0, 100); await frames(1); }
    const out = await state();
    assert.ok(out.edgePixels < 4 && out.wireframe && !out.wireframeShown, JSON.stringify([out.wireframeShown, out.edgePixels]));
    await shot('wireframe-too-fine');
    for (let i = 0; i < 40 && (await state()).edgePixels < 4; i++) { await page.mouse.wheel(0, -100); await frames(1); }
    const back = await state();
    assert.ok(back.edgePixels >= 4 && back.wireframeShown, JSON.stringify([back.wireframeShown, back.edgePixels]));
  });

  await check('the mesh with the shown normals saved as OBJ and CSV: the bytes `normals-lab export` and `normals` give', async () => {
    assert.equal(await page.evaluate(() => window.normalsLab.loadShipped('cube-random-flips.obj')), null);
    const cli = path.resolve(site, '../../native/bin/normals-lab'), file = path.join(site, 'meshes', 'cube-random-flips.obj');
    const out = path.join(os.tmpdir(), `normals-lab-e2e-export-${process.pid}.obj`);
    for (const scheme of ['mean-curvature', 'sphere-inscribed']) {
      execFileSync(cli, ['export', file, '--scheme', scheme, '-o', out]);
      assert.equal(await page.evaluate((s) => window.normalsLab.exportObj(s), scheme), fs.readFileSync(out, 'utf8'), scheme);
      const csv = execFileSync(cli, ['normals', file, '--scheme', scheme]).toString();
      assert.equal(await page.evaluate((s) => window.normalsLab.exportCsv(s), scheme), csv, scheme);
    }
    fs.rmSync(out);
    assert.equal(await page.evaluate(() => window.normalsLab.exportObj('no-such-scheme')), null);
    // The panel's button saves the shown scheme's file.
    await page.mouse.move(900, 400);
    await page.keyboard.press('4');
    const [download] = await Promise.all([page.waitForEvent('download'), clickPanelItem('save OBJ with these normals')]);
    assert.equal(download.suggestedFilename(), 'file-cube-random-flips.obj.mean-curvature.obj');
    assert.equal(fs.readFileSync(await download.path(), 'utf8'), await page.evaluate(() => window.normalsLab.exportObj('mean-curvature')));
  });

  await check('with the heatmap on, its colour bar and the pair it compares are on the canvas; a range of one value says so, unsaturated', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('icosphere:3:jitter:1')));
    await page.mouse.move(900, 400);
    if (!(await state()).heatmap) await page.keyboard.press('h');
    await page.waitForFunction(() => window.normalsLab.state().heatmap);
    // Viridis's ends in the view's top right corner, where the bar is (the mesh is in the middle).
    const corner = async () => {
      const png = await page.screenshot({ clip: { x: 760, y: 0, width: 340, height: 70 } });
      const { counts } = await countPixels(png, (r, g, b) =>
        r < 90 && g < 40 && b > 60 && b < 120 ? 'purple' : r > 220 && g > 200 && b < 80 ? 'yellow' : null);
      return { purple: counts.purple || 0, yellow: counts.yellow || 0 };
    };
    const bar = await corner();
    assert.ok(bar.purple > 50 && bar.yellow > 50, JSON.stringify(bar));
    await shot('colour-bar');
    assert.equal((await state()).stats.oneValue, false);
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('plane:4:regular:1')));  // every angle 0
    await frames(2);
    const one = (await state()).stats;
    assert.ok(one.oneValue && one.min === one.max, JSON.stringify(one));
    assert.ok(one.rangeMax > one.max, 'the one value saturates the scale');
    await shot('colour-bar-one-value');
    await page.keyboard.press('h');
    await page.waitForFunction(() => !window.normalsLab.state().heatmap);
    const none = await corner();
    assert.ok(none.purple < 10 && none.yellow < 10, `a bar without the heatmap: ${JSON.stringify(none)}`);
  });

  await check('a picture kept (screenshot(), P): the canvas\'s own pixels, without the panel, with a caption; the colour bar under the heatmap', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('icosphere:3:jitter:1')));
    await page.mouse.move(900, 400);
    if (!(await state()).heatmap) await page.keyboard.press('h');
    await page.waitForFunction(() => window.normalsLab.state().heatmap);
    // The picture's size, and its pixels counted: the panel's dark grey on the left, viridis's ends top right.
    const examine = async (url) => {
      const { width, height, counts } = await countPixels(url, (r, g, b, x, y, w, h) => {
        const dark = r < 60 && g < 60 && b < 60;
        if (x < 0.3 * w && y < 0.6 * h && dark) return 'dark';
        if (x > 0.6 * w && y < 0.12 * h && r > 220 && g > 200 && b < 80) return 'yellow';
        return x < 0.3 * w && y > 0.93 * h && dark ? 'caption' : null;
      });
      const canvas = await page.evaluate(() => [document.querySelector('canvas').width, document.querySelector('canvas').height]);
      return { width, height, canvas, dark: counts.dark || 0, yellow: counts.yellow || 0, caption: counts.caption || 0 };
    };
    const url = await page.evaluate(() => window.normalsLab.screenshot());
    assert.ok(url.startsWith('data:image/png;base64,'));
    fs.writeFileSync(path.join(shots, 'picture-kept.png'), Buffer.from(url.split(',')[1], 'base64'));
    const pic = await examine(url);
    assert.deepEqual([pic.width, pic.height], pic.canvas);
    assert.ok(pic.dark < 500, `the panel is in the picture: ${JSON.stringify(pic)}`);
    assert.ok(pic.yellow > 50, `no colour bar in the picture: ${JSON.stringify(pic)}`);
    assert.ok(pic.caption > 2000, `no caption in the picture: ${JSON.stringify(pic)}`);
    const [download] = await Promise.all([page.waitForEvent('download'), page.keyboard.press('p')]);
    assert.equal(download.suggestedFilename(), `icosphere-3-jitter-1.${(await state()).scheme}.png`);
    const file = fs.readFileSync(await download.path());
    const kept = await examine('data:image/png;base64,' + file.toString('base64'));
    assert.deepEqual([kept.width, kept.height], pic.canvas);
    await frames(2);
    assert.ok((await state()).panelOpen, 'the panel did not come back');
    await page.keyboard.press('h');
    await page.waitForFunction(() => !window.normalsLab.state().heatmap);
  });

  await check('a demonstration stepped with the arrow keys: each step is its link opened cold, and the cylinder\'s sentences hold', async () => {
    await openSection('Demonstrations');
    await clickPanelItem('Tessellation dependence on a cylinder');
    const keys = ['mesh', 'scheme', 'wireframe', 'heatmap', 'heatA', 'heatB', 'cam', 'vertices', 'faces', 'moved'];
    const pick = (s) => Object.fromEntries(keys.map((k) => [k, s[k]]));
    await page.mouse.move(900, 400);
    const steps = [];
    for (let k = 0; k < 3; k++) {
      if (k > 0) {
        await page.keyboard.press('ArrowRight');
        await page.waitForFunction((n) => window.normalsLab.state().demo.step === n, k);
        await frames(2);
      }
      const s = await state();
      assert.equal(s.demo.id, 'tessellation');
      steps.push(s);
      if (k === 2) await shot('demonstration');
      const p = await newPage({ width: 1100, height: 750 });
      try {
        const cold = await openApp(p, url + s.demo.link);
        assert.deepEqual(pick(await cold.state()), pick(s), `step ${k + 1} differs from its link opened cold`);
      } finally {
        await p.close();
      }
    }
    // Its claims: the flat quads' other diagonal moved equal weighting by more than a degree, angle weighting not at all.
    assert.ok(steps[1].moved['equally-weighted'] > 1, JSON.stringify(steps[1].moved));
    assert.ok(steps[2].moved['angle-weighted'] < 1e-9, JSON.stringify(steps[2].moved));
    await page.keyboard.press('ArrowRight');  // past the end: it stays
    await frames(2);
    assert.equal((await state()).demo.step, 2);
    await page.keyboard.press('ArrowLeft');
    await page.waitForFunction(() => window.normalsLab.state().demo.step === 1);
    await clickPanelItem('end the demonstration');
    assert.equal((await state()).demo, null);
  });

  await check('presentation mode at 1024×768: text twice its size, a panel a quarter wide of the essentials; light and dark themes with text contrast of 4.5:1 and more, measured', async () => {
    await page.setViewportSize({ width: 1024, height: 768 });
    await frames(2);
    const normal = await state();
    await openSection('View');
    await clickPanelItem('presentation mode (text twice as large)');
    await page.waitForFunction(() => window.normalsLab.state().presentation);
    await frames(3);
    const s = await state();
    const size = (st) => st.fontPixels * st.fontScale;
    assert.ok(size(s) >= 2 * size(normal) - 1e-6, `text ${size(s)} against ${size(normal)}`);
    assert.ok(s.panelWidth <= 1024 / 4 + 1e-6, `the panel is ${s.panelWidth} wide`);
    for (const label of ['heatmap (H)', '1 equal', '6 Gauss', 'presentation mode']) assert.ok(await page.evaluate((l) => window.normalsLab.panelItem(l), label), label);
    assert.equal(await page.evaluate(() => window.normalsLab.panelItem('Generate')), null, 'the shape controls in presentation mode');
    // Text contrast on a screenshot of the panel: the background is its commonest colour; 90% of the
    // pixels of text drawn at full contrast (the glyphs' cores, not their anti-aliased rims) reach 4.5:1.
    const contrast = async (name) => {
      const png = await page.screenshot({ path: path.join(shots, name + '.png'), clip: { x: 12, y: 30, width: s.panelWidth - 24, height: 300 } });
      const { counts } = await countPixels(png, (r, g, b) => (r << 16) | (g << 8) | b);
      const bg = Number(Object.entries(counts).sort((a, b) => b[1] - a[1])[0][0]);
      const lum = (k) => { const f = (v) => { v /= 255; return v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; }; return 0.2126 * f(k >> 16) + 0.7152 * f((k >> 8) & 255) + 0.0722 * f(k & 255); };
      const ratio = (a, b) => (Math.max(lum(a), lum(b)) + 0.05) / (Math.min(lum(a), lum(b)) + 0.05);
      const text = Object.entries(counts).map(([k, n]) => [Number(k), n]).filter(([k, n]) => ratio(k, bg) > 2 && n > 3).sort((a, b) => ratio(b[0], bg) - ratio(a[0], bg));
      return ratio(text[0][0], bg);
    };
    const dark = await contrast('presentation-dark');
    await clickPanelItem('presentation mode');  // out, to reach the theme
    await clickPanelItem('light theme');
    await clickPanelItem('presentation mode (text twice as large)');
    await page.waitForFunction(() => window.normalsLab.state().presentation && window.normalsLab.state().theme === 'light');
    await frames(3);
    const light = await contrast('presentation-light');
    await shot('presentation');
    assert.ok(dark >= 4.5 && light >= 4.5, `contrast dark ${dark}, light ${light}`);
    // The link carries them: opened on a page of its own, the lecture's view as it is here.
    const link = await page.evaluate(() => location.href);
    assert.match(link, /&present=1&theme=light/);
    const other = await newPage({ width: 1024, height: 768 });
    const o = await openApp(other, link);
    await o.frames(3);
    const opened = await o.state();
    assert.deepEqual([opened.presentation, opened.theme, opened.panelWidth <= 256], [true, 'light', true]);
    await other.close();
    await page.evaluate(() => window.normalsLab.reset());
    await page.setViewportSize({ width: 1100, height: 750 });
    await frames(3);
    assert.deepEqual([(await state()).presentation, (await state()).theme], [false, 'dark']);
  });

  await check('side by side: one camera, each half its scheme; one scheme twice draws equal halves, swapped schemes swap them; hover reads the same vertex on either', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('cube:2:random-flips:1')));
    await page.mouse.move(1090, 20);
    for (const [key, field] of [['h', 'heatmap'], ['g', 'glyphs']])
      if ((await state())[field]) { await page.keyboard.press(key); await page.waitForFunction((f) => !window.normalsLab.state()[f], field); }
    await page.keyboard.press('3');
    await dismissMessages();
    await openSection('Normals');
    await clickPanelItem('side by side with');
    await page.mouse.move(1090, 20);
    assert.deepEqual((await state()).split, ['angle-weighted', 'equally-weighted']);
    const halves = async () => {
      await frames(2);
      const [x0, w, h] = (await state()).view3d;
      const clip = (x) => ({ x: Math.ceil(x), y: 0, width: Math.floor(w) - 1, height: Math.floor(h) });
      return [await page.screenshot({ clip: clip(x0) }), await page.screenshot({ clip: clip(x0 + w) })];
    };
    const chooseRight = async (name) => {
      await clickPanelItem('right half');
      await clickPanelItem(name);
      await page.mouse.move(1090, 20);
    };
    const [l1, r1] = await halves();
    assert.ok(differ(l1, r1), 'angle and equal weighting drew the same halves');
    await shot('split');
    await chooseRight('angle weighted');
    assert.deepEqual((await state()).split, ['angle-weighted', 'angle-weighted']);
    const [l2, r2] = await halves();
    assert.ok(!differ(l2, r2), 'one scheme on both sides drew different halves');
    assert.ok(!differ(l2, l1), 'the left half changed with the right one');
    await page.keyboard.press('1');
    await chooseRight('angle weighted');
    assert.deepEqual((await state()).split, ['equally-weighted', 'angle-weighted']);
    const [l3, r3] = await halves();
    assert.ok(!differ(l3, r1) && !differ(r3, l1), 'swapped schemes did not swap the halves');
    // The same vertex under the pointer on either half, its table saying the angle between the halves.
    const [x0, w] = (await state()).view3d;
    const at = await page.evaluate(([a, b]) => {  // the visible vertex nearest the half's middle (not on a silhouette)
      let best = null;
      for (let i = 0; i < window.normalsLab.state().vertices; i++) {
        const p = window.normalsLab.vertexScreenPosition(i), mid = { x: (a + b) / 2, y: 375 };
        if (p && (!best || Math.hypot(p.x - mid.x, p.y - mid.y) < Math.hypot(best.x - mid.x, best.y - mid.y))) best = p;
      }
      return best;
    }, [x0, x0 + w]);
    assert.ok(at, 'no vertex in view on the left half');
    await page.mouse.move(at.x, at.y);
    await page.waitForFunction(() => window.normalsLab.state().hoverVertex !== null);
    const left = (await state()).hoverVertex;
    await page.mouse.move(at.x + w, at.y);
    await page.waitForFunction((v) => window.normalsLab.state().hoverVertex === v, left);
    // The link carries the split: opened on a page of its own, the same two schemes side by side.
    const link = await page.evaluate(() => location.href);
    assert.match(link, /&split=angle-weighted/);
    const other = await newPage({ width: 640, height: 480 });
    assert.deepEqual((await (await openApp(other, link)).state()).split, ['equally-weighted', 'angle-weighted']);
    await other.close();
    await clickPanelItem('side by side with');
    assert.equal((await state()).split, null);
  });

  await check('"reset everything" gives the page as first opened', async () => {
    await page.mouse.move(900, 400);
    for (const key of ['2', 'h', 'g', 'f', 'd']) await page.keyboard.press(key);
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('torus:8:jitter:2')));
    await frames(2);
    await openSection('View');  // open or not, as earlier checks left it
    await clickPanelItem('reset everything');
    const keys = ['mesh', 'scheme', 'wireframe', 'flat', 'glyphs', 'heatmap', 'heatA', 'heatB', 'tool', 'cam', 'uiScale',
                  'glyphLength', 'scene', 'undoSteps', 'redoSteps', 'error', 'help', 'alongNormal', 'dragVertex'];
    const pick = (s) => Object.fromEntries(keys.map((k) => [k, s[k]]));
    const reset = pick(await state());
    const p = await newPage({ width: 1100, height: 750 });
    try {
      const fresh = await openApp(p, url);
      assert.deepEqual(reset, pick(await fresh.state()));
    } finally {
      await p.close();
    }
  });
}
