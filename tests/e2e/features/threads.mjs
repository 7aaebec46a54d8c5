// Threads: the pthreads build where the page is cross-origin isolated, the one-thread build elsewhere, the same normals.
import assert from 'node:assert/strict';

export default async function ({ page, state, shot, normalsOf, browser, otherUrl, pageOnlyUrl, isolated, consoleErrors, openApp, check, newPage }) {
  await check((isolated ? 'cross-origin isolated, the pass runs on two threads with the one-thread build\'s normals to the bit, and the clock times a vertex move in microseconds'
                        : 'not cross-origin isolated, the page runs the one-thread build, with the pthreads build\'s normals to the bit') +
              '; isolated with a worker\'s script that is not, the one-thread build', async () => {
    const shape = 'icosphere:6:regular:1';  // 81,920 faces: two threads' worth (32,768 faces each at least)
    const cores = await page.evaluate(() => navigator.hardwareConcurrency);
    const threads = (iso) => (iso ? Math.min(cores, 2) : 1);
    assert.equal(await page.evaluate(() => window.crossOriginIsolated), isolated);
    assert.ok(await page.evaluate((id) => window.normalsLab.loadShape(id), shape));
    const s = await state();
    assert.deepEqual([s.passThreads, s.recomputeThreads, s.fineClock], [threads(isolated), threads(isolated), isolated]);
    await page.mouse.move(200, 300);
    await page.mouse.wheel(0, -100000);  // the panel's top, where the performance line gives the threads
    await shot(isolated ? 'two-threads' : 'one-thread');
    const b = await page.evaluate(() => window.normalsLab.bench(1, 2));
    assert.equal(b.threads, threads(isolated));
    const here = await normalsOf(page);
    // A vertex move's local update, some tens of microseconds: on the fine clock above zero.
    assert.ok(await page.evaluate(() => window.normalsLab.moveVertex(7, window.normalsLab.vertexPosition(7).map((x) => x * 1.01))));
    const moved = await state();
    assert.ok(moved.localUpdateMs >= (isolated ? 1e-9 : 0) && moved.localUpdateMs < 50, `the local update read ${moved.localUpdateMs} ms`);
    // The shown mesh light again: other pages open slowly beside one drawing 81,920 faces.
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('icosphere:1:regular:1')));
    // The same mesh on a page served another way: its isolation and its build's threads, the same normals.
    const servedAt = async (address, iso, passThreads) => {
      const p = await newPage({ width: 480, height: 360 });  // small: SwiftShader draws every pixel
      p.on('pageerror', (e) => consoleErrors.push(String(e)));
      const { state: st } = await openApp(p, address);
      assert.equal(await p.evaluate(() => window.crossOriginIsolated), iso);
      assert.ok(await p.evaluate((id) => window.normalsLab.loadShape(id), shape));
      const o = await st();
      assert.deepEqual([o.passThreads, o.recomputeThreads, o.fineClock, o.vertices], [passThreads, passThreads, iso, s.vertices]);
      assert.equal(await normalsOf(p), here);
      await p.close();
    };
    await servedAt(otherUrl, !isolated, threads(!isolated));  // the other build
    await servedAt(pageOnlyUrl, true, 1);  // isolated, but the worker's script without the headers: the one-thread build
  });
}
