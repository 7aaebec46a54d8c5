// The exercises and the study: the scenes, Exercise 2.1's q on the canvas, the convergence study.
import assert from 'node:assert/strict';

export default async function ({ page, state, frames, shot, pressAt, dragBy, clickPanelItem, countPixels, check }) {
  // Pixels right of the panel tinted toward the filled triangles' blue and vermillion.
  const tints = async (png) => {
    const { counts } = await countPixels(png, (r, g, b, x) => {
      if (x < 400) return null;
      const keys = [];
      if (b > r + 30) keys.push('blue');
      if (r >= b + 12) keys.push('red');  // vermillion, or vermillion over blue (warm)
      return keys;
    });
    return { blue: counts.blue || 0, red: counts.red || 0 };
  };
  await check('the exercise scenes open from a link, and the patch keeps its vector area while its interior moves', async () => {
    assert.equal((await state()).font, 'DejaVu Sans Mono');  // the panel's TTF, with the formulas' symbols
    for (const scene of ['polygon', 'patch', 'band', 'triangle', 'laplacian', 'tetrahedra', 'one-ring'])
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
    await dragBy(at, 15, 20);
    const s1 = await state();
    assert.equal(s1.dragVertex, apex);
    assert.ok(Math.abs(s1.area - s0.area) > 1e-4, 'the area did not change');
    for (let k = 0; k < 3; ++k) assert.ok(Math.abs(s1.vectorArea[k] - s0.vectorArea[k]) < 1e-12, `vector area ${s0.vectorArea} → ${s1.vectorArea}`);
    await shot('exercise-patch');
    await page.keyboard.press('d');
  });

  await check('Exercise 2.3: a press exactly on a corner of the triangle grabs that corner, not the camera', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('scene:triangle')));
    await page.mouse.move(900, 400);
    await frames(2);
    if ((await state()).tool !== 'drag') await page.keyboard.press('d');
    await page.waitForFunction(() => window.normalsLab.state().tool === 'drag');
    const camera = () => page.evaluate(() => location.hash.match(/cam=[^&]*/)[0]);
    const cam0 = await camera();
    for (const corner of [1, 2]) {  // (1, 0, 0) and (0.3, 0.8, 0): the ray through each can pass outside the face
      const p0 = await page.evaluate((v) => window.normalsLab.vertexPosition(v), corner);
      const at = await page.evaluate((v) => window.normalsLab.vertexScreenPosition(v), corner);
      await dragBy(at, 12, -9);
      assert.equal((await state()).dragVertex, corner);
      const p1 = await page.evaluate((v) => window.normalsLab.vertexPosition(v), corner);
      assert.ok(Math.hypot(...p1.map((x, k) => x - p0[k])) > 1e-3, `corner ${corner} did not move`);
    }
    assert.equal(await camera(), cam0, 'the press orbited');
    await page.keyboard.press('d');
    await page.waitForFunction(() => window.normalsLab.state().tool === 'orbit');
  });

  await check('the schemes ranked against the exact normal of the shape shown, after each edit; none for a scene', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('cylinder:16:random-flips:1')));
    const r0 = (await state()).ranking;
    assert.equal(r0.length, 6);
    const compared = r0.filter((e) => e.compared > 0);
    compared.slice(1).forEach((e, k) => assert.ok(compared[k].rms <= e.rms, JSON.stringify(r0)));
    const angle = () => page.evaluate(() => window.normalsLab.state().ranking.find((e) => e.scheme === 'angle-weighted').rms);
    assert.ok((await angle()) < 1e-9);
    assert.ok((await page.evaluate(() => window.normalsLab.flipEdges(3, 30, 'any'))) > 0);
    assert.ok((await angle()) > 1e-6, 'the ranking did not follow the flips');
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('scene:one-ring')));
    assert.deepEqual((await state()).ranking, []);
  });

  await check('each scheme\'s card: its button, clicked, opens a mesh where that scheme does worst of the five', async () => {
    const schemes = ['equally-weighted', 'area-weighted', 'angle-weighted', 'mean-curvature', 'sphere-inscribed'];
    for (const [k, scheme] of schemes.entries()) {
      await page.mouse.move(900, 400);  // keys reach the app over the canvas
      await page.keyboard.press(String(k + 1));
      await page.waitForFunction((id) => window.normalsLab.state().scheme === id, scheme);
      const before = (await state()).mesh;
      await clickPanelItem('open a mesh where it does worst of the five');
      await page.waitForFunction((m) => window.normalsLab.state().mesh !== m, before);
      const s = await state();
      assert.equal(s.scheme, scheme, 'the card\'s link changed the scheme shown');
      const five = s.ranking.filter((e) => e.compared > 0 && e.scheme !== 'gauss-curvature');
      assert.equal(five.length, 5, JSON.stringify(s.ranking));
      assert.equal(five[4].scheme, scheme, `${s.mesh}: ${JSON.stringify(five)}`);
    }
  });

  await check('Exercise 2.1: the signed triangles filled, blue and vermillion; q dragged on the canvas, even outside the polygon, keeps them summing to its area', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('scene:polygon')));
    await frames(2);
    const s0 = await state();
    assert.equal(s0.tool, 'orbit');
    assert.ok(Math.abs(s0.polygonArea - 3) < 1e-12, `polygon area ${s0.polygonArea}`);  // the L of the scene: 2·1 + 1·1
    const at = await page.evaluate(() => window.normalsLab.sceneQScreenPosition());
    assert.ok(at, 'q is not on the canvas');
    // No heatmap or glyphs over the polygon (earlier checks may leave them on): only the fills tint it.
    await page.mouse.move(1095, 745);
    for (const [key, field] of [['h', 'heatmap'], ['g', 'glyphs']])
      if ((await state())[field]) {
        await page.keyboard.press(key);
        await page.waitForFunction((f) => !window.normalsLab.state()[f], field);
      }
    const camera = () => page.evaluate(() => location.hash.match(/cam=[^&]*/)[0]);
    const cam0 = await camera();
    // q inside: every signed triangle filled blue; outside, some vermillion (negative).
    const inside = await tints(await shot('exercise-polygon-inside'));
    assert.ok(inside.blue > 20000 && inside.red < 200, `q inside: ${JSON.stringify(inside)}`);  // outlines alone: some 2,600 blue
    await dragBy(at, 420, 0, 6);
    const s1 = await state();
    const moved = Math.hypot(s1.sceneQ[0] - s0.sceneQ[0], s1.sceneQ[1] - s0.sceneQ[1]);
    assert.ok(moved > 0.5, `q moved by ${moved}: ${JSON.stringify(s0.sceneQ)} → ${JSON.stringify(s1.sceneQ)}`);
    const outside = s1.sceneQ[0] > 2 || s1.sceneQ[1] < 0 || (s1.sceneQ[0] > 1 && s1.sceneQ[1] > 1);
    assert.ok(outside, `q ${JSON.stringify(s1.sceneQ)} is still inside the polygon`);
    assert.ok(Math.abs(s1.signedAreaSum - s1.polygonArea) < 1e-9, `sum ${s1.signedAreaSum} vs area ${s1.polygonArea}`);
    assert.equal(await camera(), cam0);  // grabbing q does not orbit
    const out = await tints(await shot('exercise-polygon'));
    assert.ok(out.blue > 20000 && out.red > 4000, `q outside: ${JSON.stringify(out)}`);
  });

  await check('Exercise 2.5: refined with the panel\'s button, the cotan Laplacian over the circumcentric area converges to 2HN, over the barycentric area it stalls', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('scene:laplacian:1')));
    await frames(2);
    const camera = () => page.evaluate(() => location.hash.match(/cam=[^&]*/)[0]);
    const cam0 = await camera();
    const levels = [];
    for (let level = 1; level <= 4; level++) {
      const s = await state();
      assert.equal(s.laplacian.level, level);
      assert.equal(s.mesh, `scene:laplacian:${level}`);
      levels.push(s.laplacian);
      if (level === 2) await shot('exercise-laplacian');
      if (level < 4) await clickPanelItem('refine');
    }
    assert.ok(levels[0].circumcentric < 1e-12, `level 1: ${levels[0].circumcentric}`);  // every vertex symmetric
    for (let l = 2; l < levels.length; l++)
      assert.ok(levels[l].circumcentric < 0.55 * levels[l - 1].circumcentric, `level ${l + 1}: ${JSON.stringify(levels)}`);
    for (const l of levels.slice(1)) {
      assert.ok(l.barycentric > 0.13, `the barycentric quotient converged: ${JSON.stringify(levels)}`);
      assert.equal(l.worstBarycentricDegree, 5);
    }
    assert.equal(await camera(), cam0, 'refining reset the view');
    await clickPanelItem('coarser');
    assert.equal((await state()).laplacian.level, 3);
  });

  await check('Exercise 2.6: q dragged on the canvas, the tetrahedra sum to the enclosed volume; dropped on a vertex, that vertex\'s tetrahedra flat, its volume gradient drawn', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('scene:tetrahedra')));
    await frames(2);
    const close = (t) => Math.abs(t.sum - t.enclosed) <= 1e-12 * Math.abs(t.enclosed);
    const s0 = await state();
    assert.equal(s0.tool, 'orbit');
    assert.ok(close(s0.tetrahedra) && s0.tetrahedra.positive > 0 && s0.tetrahedra.negative > 0, JSON.stringify(s0.tetrahedra));
    assert.equal(s0.tetrahedra.qVertex, null);
    const camera = () => page.evaluate(() => location.hash.match(/cam=[^&]*/)[0]);
    const cam0 = await camera();
    await dragBy(await page.evaluate(() => window.normalsLab.sceneQScreenPosition()), 90, 60, 5);
    const s1 = await state();
    assert.ok(Math.hypot(...s1.sceneQ.map((x, k) => x - s0.sceneQ[k])) > 0.1, `q stayed at ${s1.sceneQ}`);
    assert.ok(close(s1.tetrahedra), JSON.stringify(s1.tetrahedra));
    // Onto a visible vertex well away from q: q lands on it exactly.
    const q = await page.evaluate(() => window.normalsLab.sceneQScreenPosition());
    const [v, at] = await page.evaluate((from) => {
      for (let i = 0; i < window.normalsLab.state().vertices; i++) {
        const p = window.normalsLab.vertexScreenPosition(i);
        if (p && p.x > 450 && Math.hypot(p.x - from.x, p.y - from.y) > 80) return [i, p];
      }
      return [-1, null];
    }, q);
    assert.ok(v >= 0, 'no vertex to drop q on');
    await pressAt(q);
    await page.mouse.move(at.x + 2, at.y - 1, { steps: 6 });
    await frames(1);
    await page.mouse.up();
    await frames(2);
    const s2 = await state();
    assert.equal(s2.tetrahedra.qVertex, v);
    assert.deepEqual(s2.sceneQ, await page.evaluate((i) => window.normalsLab.vertexPosition(i), v));
    assert.ok(s2.tetrahedra.flat >= 6 && close(s2.tetrahedra), JSON.stringify(s2.tetrahedra));  // its six triangles
    assert.equal(await camera(), cam0, 'grabbing q orbited');
    await shot('exercise-tetrahedra');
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
}
