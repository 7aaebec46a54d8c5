// Screens and fingers: high-DPI and resized canvases, a phone.
import assert from 'node:assert/strict';
import path from 'node:path';

export default async function ({ state, frames, pixels, browser, url, shots, consoleErrors, openApp, check }) {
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
    // Fingers from `from` to `to` (lists of points, one per finger), in two steps.
    const gesture = async (from, to) => {
      await touch('touchStart', from.map((q, id) => ({ ...q, id })));
      for (let k = 1; k <= 2; ++k)
        await touch('touchMove', from.map((q, id) => ({ x: q.x + (to[id].x - q.x) * k / 2, y: q.y + (to[id].y - q.y) * k / 2, id })));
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
}
