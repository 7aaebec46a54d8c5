// Out of memory at every allocation of a load, a flip, a link's replay, a move and a drag's frames.
import assert from 'node:assert/strict';

export default async function ({ page, state, frames, kSchemes, pressAt, check }) {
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
    const rounds = await failEachAllocation("L.flipEdges(3, 5, 'any');", ['equally-weighted', 'angle-weighted', 'gauss-curvature']);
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
    await pressAt(at);
    assert.equal((await state()).dragVertex, i);
    // Each of the first 48 allocations (the frame's input comes first: the move, 20-odd), then every
    // 9th of the frame's some 800 (the panel's text): each in turn took minutes. The model's side of
    // a move runs out at every allocation natively (tests/lab/out_of_memory_test.cpp).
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
}
