// Measures the web app on a large mesh in headless Chromium (not a test: it prints what it timed).
// Usage: node large_mesh.mjs SITE_DIR MESH.obj [--no-isolation]
// e.g.   build/native/bin/normals-lab generate icosphere --resolution 8 -o /tmp/ico8.obj
//        node tests/e2e/large_mesh.mjs build/web/site /tmp/ico8.obj
// Prints one JSON object: the OBJ's read (fetch + parse + set-up) in the page, the heap it took, the app's own timings
// (parse, set-up, picking hierarchy, six-scheme recompute), normalsLab.bench(9) (the CLI's bench in
// the page), edge flips (one random edge, then ten, three times each), and per vertex move while
// dragging with the mouse, without and with glyphs (the slowest step of ten, and all ten; the app
// times moveVertex itself), 400 moves in one task through normalsLab.moveVertex (quantiles), and
// the file opened through the file picker (`picked`: until shown, the page's frames meanwhile).
// The page is served cross-origin isolated, as script/server serves it (the pthreads build: the
// pass on two threads, and `bench2`, the bench on two); --no-isolation serves it as a static host
// without those headers would (the one-thread build).
import { chromium } from 'playwright-core';
import fs from 'node:fs';
import { serveSite } from './site_server.mjs';

const [site, mesh, option] = process.argv.slice(2);
const isolated = option !== '--no-isolation';
const server = await serveSite(site, { isolation: isolated, files: { '/meshes/large.obj': mesh } });
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking',
         '--disable-component-update', '--disable-sync', '--no-first-run'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1100, height: 750 } });
  await page.goto(server.url);
  await page.waitForFunction(() => window.normalsLab && window.normalsLab.state() !== null, null, { timeout: 60000 });
  await page.evaluate(() => window.normalsLab.ready);
  const state = () => page.evaluate(() => window.normalsLab.state());
  const frames = async (n) => { const f = (await state()).frame; await page.waitForFunction((t) => window.normalsLab.state().frame >= t, f + n, { timeout: 600000 }); };
  const readMs = await page.evaluate(async () => { const t0 = performance.now(); await window.normalsLab.loadShipped('large.obj'); return performance.now() - t0; });
  const loaded = await state();
  if (!loaded.mesh.startsWith('file:large')) throw new Error(`not loaded: ${loaded.error}`);
  // The WebAssembly heap only grows: its size after the load is the load's peak, against the file's
  // size (web/normals-lab.js refuses files by that ratio).
  const heapBytes = await page.evaluate(() => Module.HEAP8.length), fileBytes = fs.statSync(mesh).size;
  // A point of the view over the mesh: the centre first, then outwards along the middle row (the
  // centre of a torus is its hole).
  const overMesh = async () => {
    for (const dx of [0, 60, -60, 120, -120, 180, -180, 240, -240]) {
      await page.mouse.move(745 + dx, 375);
      await frames(2);
      if ((await state()).hoverVertex !== null) return 745 + dx;
    }
    throw new Error('no point of the middle row is over the mesh');
  };
  const drag = async () => {
    const x = await overMesh();
    const v = (await state()).hoverVertex;
    await page.mouse.down();
    await frames(1);
    const moves = [], normals = [];
    for (let k = 1; k <= 10; ++k) {
      await page.mouse.move(x + 2 * k, 375 - k);
      await frames(1);
      const s = await state();
      moves.push(s.moveMs), normals.push(s.localUpdateMs);
    }
    await page.mouse.up();
    await frames(1);
    return { vertex: v, dragged: (await state()).dragVertex, slowestMoveMs: Math.max(...moves), slowestNormalsUpdateMs: Math.max(...normals),
             moveMs: moves, normalsUpdateMs: normals };
  };
  // The kernels in the page, as `normals-lab bench FILE --repeat 9` times them (one thread).
  const bench = await page.evaluate(() => window.normalsLab.bench(9));
  const bench2 = loaded.passThreads > 1 ? (await page.evaluate(() => window.normalsLab.bench(9, 2))).ms : null;
  // Edge flips as the panel's buttons make them (one random edge, then ten), three of each: the time
  // normalsLab.flipEdges takes in the page, and the app's set-up of the flipped mesh within it (its
  // normals' recompute, at how many vertices, and whether the wireframe's edges were uploaded whole).
  const flips = [];
  for (const count of [1, 1, 1, 10, 10, 10]) {
    const ms = await page.evaluate(([seed, c]) => { const t0 = performance.now(); const n = window.normalsLab.flipEdges(seed, c, 'any'); return [performance.now() - t0, n]; },
                                   [flips.length + 1, count]);
    const s = await state();
    flips.push({ count, flipped: ms[1], ms: ms[0], setupMs: s.setupMs, bvhMs: s.bvhMs, normalsMs: s.editMs, normalsAt: s.editVertices, edgeListUploads: s.edgeListUploads });
  }
  await page.keyboard.press('d');
  const plain = await drag();
  await page.keyboard.press('g');
  await frames(2);
  const glyphMs = (await state()).glyphMs;
  const withGlyphs = await drag();
  // 400 moves of vertices spread over the mesh through normalsLab.moveVertex, in one task (no frame
  // drawn between them): the app's timings of each move and of its normals' update, as quantiles.
  const moves = await page.evaluate(() => {
    const nl = window.normalsLab, n = nl.state().vertices, move = [], normals = [];
    for (let k = 0; k < 400; ++k) {
      const v = (k * 7919) % n, p = nl.vertexPosition(v);
      nl.moveVertex(v, [p[0] * 1.001, p[1], p[2]]);
      const s = nl.state();
      move.push(s.moveMs), normals.push(s.localUpdateMs);
    }
    const quantiles = (a) => { a.sort((x, y) => x - y); return { median: a[200], p95: a[380], max: a[399], over1ms: a.filter((x) => x > 1).length }; };
    return { count: 400, moveMs: quantiles(move), normalsUpdateMs: quantiles(normals) };
  });
  // The same file opened through the file picker, loaded a few steps a frame: how long until it is
  // shown, the animation frames the page had meanwhile and the longest wait between two of them.
  await page.evaluate(() => {
    window.__frames = { count: 0, longest: 0, last: performance.now(), done: false };
    const tick = (t) => {
      const f = window.__frames;
      f.longest = Math.max(f.longest, t - f.last), f.last = t, f.count++;
      if (!f.done) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  const pickedAt = Date.now();
  await page.setInputFiles('#file', mesh);
  await page.waitForFunction(() => /^obj:/.test(window.normalsLab.state().mesh), null, { timeout: 600000, polling: 100 });
  const pickedMs = Date.now() - pickedAt;
  const pickedFrames = await page.evaluate(() => { window.__frames.done = true; return window.__frames; });
  const afterPick = await state();
  const picked = { shownMs: pickedMs, animationFrames: pickedFrames.count, longestFrameGapMs: pickedFrames.longest, parseMs: afterPick.parseMs, setupMs: afterPick.setupMs };
  console.log(JSON.stringify({ vertices: loaded.vertices, faces: loaded.faces, fileBytes, heapAfterLoadBytes: heapBytes, heapPerFileByte: heapBytes / fileBytes, objReadInPageMs: readMs, parseMs: loaded.parseMs, setupMs: loaded.setupMs,
    bvhMs: loaded.bvhMs, sixSchemesMs: loaded.recomputeMs, crossOriginIsolated: await page.evaluate(() => window.crossOriginIsolated),
    passThreads: loaded.passThreads, recomputeThreads: loaded.recomputeThreads, bench: bench.ms, bench2, flips, drag: plain, glyphBuildMs: glyphMs, dragWithGlyphs: withGlyphs, moves, picked }));
} finally {
  await browser.close();
  server.close();
}
