// Looking at normals: the heatmap, hovering a vertex, dragging one along the area gradient.
import assert from 'node:assert/strict';

export default async function ({ page, state, frames, shot, differ, kSchemes, degreesBetween, pressAt, dragBy, check }) {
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
    // Compact (it was 570 × 152): every pair's angle once, short names; the phone's has one column of them.
    const [left, top, right, bottom] = (await state()).hoverBox;
    assert.ok(right - left > 400 && right - left <= 480 && bottom - top <= 150, `the table is ${right - left} × ${bottom - top}`);
    // The table sits in a corner of the view, clear of the pointer and of the vertex (20 pixels round each).
    const box = (await state()).hoverBox, at = await page.evaluate((i) => window.normalsLab.vertexScreenPosition(i), v);
    const clear = (p) => p.x < box[0] - 20 || p.x > box[2] + 20 || p.y < box[1] - 20 || p.y > box[3] + 20;
    assert.ok(box[2] > box[0] && clear({ x: 765, y: 385 }) && clear(at), `table ${box}, pointer (765, 385), vertex ${JSON.stringify(at)}`);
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
    await pressAt(at);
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
    const dragUp = async (scheme, withShift) => {
      await page.keyboard.press(String(kSchemes.indexOf(scheme) + 1));
      await page.waitForFunction((id) => window.normalsLab.state().scheme === id, scheme);
      const [n0, nAngle] = await page.evaluate(([v, id]) => [window.normalsLab.vertexNormal(v, id), window.normalsLab.vertexNormal(v, 'angle-weighted')], [j, scheme]);
      if (withShift) await page.keyboard.down('Shift');
      await dragBy(atJ, 5, -6);
      if (withShift) await page.keyboard.up('Shift');  // before Ctrl+Z: Ctrl+Shift+Z redoes
      assert.equal((await state()).dragVertex, j);
      const d = (await page.evaluate((v) => window.normalsLab.vertexPosition(v), j)).map((x, k) => x - pJ[k]);
      const apart = degreesBetween(n0, nAngle), off = degreesBetween(d, n0);
      assert.ok(Math.hypot(...d) > 1e-4 && apart > 0.05 && off < 0.5 * apart, `${scheme}: moved ${JSON.stringify(d)}, ${off}° off its normal (${apart}° from angle weighted's)`);
      const grew = (await state()).area - area0;
      await page.keyboard.press('Control+z');
      await page.waitForFunction(([v, p]) => window.normalsLab.vertexPosition(v).every((x, k) => x === p[k]), [j, pJ]);
      return grew;
    };
    await dragUp('area-weighted', true);
    await page.keyboard.press('n');
    await page.waitForFunction(() => window.normalsLab.state().alongNormal);
    assert.ok((await dragUp('mean-curvature')) > 0, 'the area did not grow along the area gradient');
    await page.keyboard.press('n');
    await page.keyboard.press(String(kSchemes.indexOf(s0.scheme) + 1));
    await page.waitForFunction((id) => !window.normalsLab.state().alongNormal && window.normalsLab.state().scheme === id, s0.scheme);
    await page.keyboard.press('d');
    await page.waitForFunction(() => window.normalsLab.state().tool === 'orbit');
  });
}
