// Edits of the triangles: seeded flips, their drawing, another tessellation, the edge and region tools.
import assert from 'node:assert/strict';

export default async function ({ page, state, frames, shot, differ, kSchemes, degreesBetween, check, retriangulateWith, clickPanelItem, dismissMessages }) {
  await check('a seeded edge flip changes equally-weighted normals and moves no vertex; the report and the area and volume follow', async () => {
    // Flips that flip nothing leave the mesh and its link as they were, and say so.
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('scene:triangle')));
    assert.equal(await page.evaluate(() => window.normalsLab.flipEdges(3, 10, 'any')), 0);
    assert.equal((await state()).mesh, 'scene:triangle');
    assert.match((await state()).error, /no edge could flip/);
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('icosphere:2:regular:1')));
    assert.equal(await page.evaluate(() => window.normalsLab.flipEdges(3, 0, 'any')), 0);
    assert.equal((await state()).mesh, 'icosphere:2:regular:1');
    // A vertex that does not exist has no position.
    assert.deepEqual(await page.evaluate(() => [-1, window.normalsLab.state().vertices].map((v) => window.normalsLab.vertexPosition(v))), [null, null]);
    const before = await page.evaluate(() => {
      const out = [];
      for (let v = 0; v < window.normalsLab.state().vertices; ++v) out.push([window.normalsLab.vertexPosition(v), window.normalsLab.vertexNormal(v, 'equally-weighted')]);
      return out;
    });
    const flipped = await page.evaluate(() => window.normalsLab.flipEdges(7, 20, 'any'));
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
    assert.ok((await page.evaluate(() => window.normalsLab.flipEdges(8, 5, 'any'))) > 0);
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

  await check('flips keep the surface by default: angle weighting, mean and Gauss curvature stay, equal weighting moves; an icosphere has no such edge', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('cylinder:16:regular:1')));
    assert.equal(await page.evaluate(() => window.normalsLab.flipEdges(1, 10)), 10);
    const s = await state();
    assert.equal(s.mesh, 'cylinder:16:regular:1+pflips:1:10');
    for (const id of ['angle-weighted', 'mean-curvature', 'gauss-curvature']) assert.ok(s.moved[id] < 1e-9, `${id} moved ${s.moved[id]}°`);
    assert.ok(s.moved['equally-weighted'] > 0.1, JSON.stringify(s.moved));
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('icosphere:2:regular:1')));
    assert.equal(await page.evaluate(() => window.normalsLab.flipEdges(1, 10)), 0);
    assert.deepEqual([(await state()).mesh, /no edge can flip keeping the surface/.test((await state()).error)], ['icosphere:2:regular:1', true]);
    assert.match(await page.evaluate(() => { try { window.normalsLab.flipEdges(1, 10, 'some'); } catch (e) { return e.message; } }), /mode 'some' is neither/);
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
    assert.equal(await page.evaluate(() => window.normalsLab.flipEdges(9, 40, 'any')), 40);
    assert.equal(await page.evaluate(() => window.normalsLab.flipEdges(10, 30, 'any')), 30);
    assert.equal((await state()).edgeListUploads, uploads, 'an edit uploaded every edge');
    // The messages over the canvas (an earlier check's error, the report of how far the normals moved), dismissed.
    await dismissMessages();
    await page.mouse.move(1095, 745);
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
    // The console's undo and redo: the clicked edge back to the identical mesh, and flipped again.
    assert.deepEqual(await page.evaluate(() => [window.normalsLab.undo(), window.normalsLab.state().mesh, window.normalsLab.undo()]),
                     [true, 'icosphere:2:regular:1', false]);
    assert.deepEqual(await page.evaluate(() => [window.normalsLab.redo(), window.normalsLab.state().mesh]), [true, after.mesh]);
    await page.keyboard.press('e');
    await page.waitForFunction(() => window.normalsLab.state().tool === 'orbit');
    assert.ok(before);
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
    // One edit, one step: Ctrl+Z takes the region back to the identical mesh, Ctrl+Shift+Z makes it again.
    await page.keyboard.press('Control+z');
    await page.waitForFunction((m) => window.normalsLab.state().mesh === m, s0.mesh);
    assert.deepEqual([(await state()).faces, (await state()).redoSteps, await positions()], [s0.faces, 1, p0]);
    await page.keyboard.press('Control+Shift+z');
    await page.waitForFunction((m) => window.normalsLab.state().mesh === m, s1.mesh);
    assert.deepEqual([(await state()).faces, (await state()).redoSteps], [s1.faces, 0]);
    await page.keyboard.press('t');
    await page.waitForFunction(() => window.normalsLab.state().tool === 'orbit');
    // The same through the API, Delaunay on a triangle mesh; a face that does not exist is refused.
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('plane:8:random-flips:2')));
    const r = await page.evaluate(() => window.normalsLab.retriangulateRegion(40, 3, 'delaunay'));
    assert.ok(r && r.polygonsSplit === 0 && r.flips >= 0, JSON.stringify(r));
    assert.equal(await page.evaluate(() => window.normalsLab.retriangulateRegion(1e6)), null);
  });
}
