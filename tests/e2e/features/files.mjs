// Files: picked, dropped, loaded through the API, refused (broken, too large), their bytes freed; the teaching set.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

export default async function ({ page, state, frames, shot, shots, browser, check, newPage }) {
  await check('double-click sets the orbit centre, and a large file shows its progress through reading, parsing, building and the normals, the page drawing between', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('cube:2:random-flips:1')));
    await frames(1);
    const target = async () => (await page.evaluate(() => location.hash)).match(/cam=[^,]*,[^,]*,[^,]*,([^&]*)/)[1];
    const before = await target();
    await page.mouse.dblclick(760, 420);
    await frames(2);
    assert.notEqual(await target(), before, 'double-click did not move the orbit centre');
    await page.keyboard.press('r');
    // Reading progress: the status line names the file and a percentage while it reads.
    await page.evaluate(() => {
      window.__statusSeen = [];
      new MutationObserver(() => window.__statusSeen.push(document.getElementById('status').textContent))
        .observe(document.getElementById('status'), { childList: true, characterData: true, subtree: true });
    });
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'nl-e2e-'));
    const file = path.join(dir, 'large.obj');
    const rows = [];
    const n = 300;  // a 300 × 300 grid: 90,000 vertices, about 6 MB
    for (let j = 0; j < n; ++j) for (let i = 0; i < n; ++i) rows.push(`v ${i / n} ${j / n} ${Math.sin(i / 17) * 0.01}`);
    for (let j = 0; j + 1 < n; ++j) for (let i = 0; i + 1 < n; ++i) rows.push(`f ${j * n + i + 1} ${j * n + i + 2} ${(j + 1) * n + i + 2} ${(j + 1) * n + i + 1}`);
    fs.writeFileSync(file, rows.join('\n') + '\n');
    // The load's stages as each animation frame finds them, with the app's frame: it draws between them.
    await page.evaluate(() => {
      window.__stages = [];
      const watch = () => {
        const s = window.normalsLab.state(), last = window.__stages[window.__stages.length - 1];
        const stage = s.progress ? s.progress.stage : null;
        if (stage && (!last || last.stage !== stage)) window.__stages.push({ stage, frame: s.frame, fraction: s.progress.fraction });
        if (!/large\.obj$/.test(s.mesh)) requestAnimationFrame(watch);
        else window.__stages.push({ stage: 'shown', frame: s.frame });
      };
      requestAnimationFrame(watch);
    });
    await page.setInputFiles('#file', file);
    await page.waitForFunction(() => window.normalsLab.state().progress && window.normalsLab.state().progress.stage === 'lines', null, { timeout: 60000 });
    await page.screenshot({ path: path.join(shots, 'loading.png') }).catch(() => {});  // the bar, if it is still loading
    await page.waitForFunction(() => /^obj:[0-9a-f]{16}:large\.obj$/.test(window.normalsLab.state().mesh), null, { timeout: 60000 });
    const seen = await page.evaluate(() => window.__statusSeen);
    assert.ok(seen.some((t) => /^Reading large\.obj: \d+%$/.test(t)), `no progress shown: ${JSON.stringify(seen)}`);
    assert.equal((await state()).faces, (n - 1) * (n - 1));
    assert.equal((await state()).progress, null);
    await page.waitForFunction(() => window.__stages.length && window.__stages[window.__stages.length - 1].stage === 'shown');
    const stages = await page.evaluate(() => window.__stages);
    const order = stages.map((s) => s.stage).filter((s) => s !== 'reading');  // a local file may read in one go
    assert.deepEqual(order, ['lines', 'faces', 'mesh', 'setup', 'shown'], JSON.stringify(stages));
    // A frame drawn at each stage: the page is not held until the end. (How many frames a stage takes
    // follows the machine's pace: a frame steps for twice its own drawing's time.)
    for (let i = 1; i < stages.length; i++) assert.ok(stages[i].frame > stages[i - 1].frame, JSON.stringify(stages));
  });

  await check('a file dropped on the page loads', async () => {
    await page.evaluate(() => {
      const data = new DataTransfer();
      data.items.add(new File(['v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n'], 'dropped.obj'));
      window.dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
    });
    await page.waitForFunction(() => /^obj:[0-9a-f]{16}:dropped\.obj$/.test(window.normalsLab.state().mesh), null, { timeout: 30000 });
    assert.equal((await state()).faces, 4);
  });

  await check('loadObj of a valid mesh changes the counts', async () => {
    const obj = 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 0.7\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n';
    assert.equal(await page.evaluate((t) => window.normalsLab.loadObj(t, 'pyramid.obj'), obj), null);
    const s = await state();
    assert.equal(s.vertices, 5);
    assert.equal(s.faces, 4);
    assert.match(s.mesh, /^obj:[0-9a-f]{16}:pyramid\.obj$/);  // a file opened from disk: its fingerprint and name
  });

  await check('normalsLab.bench times the mesh shown and leaves it as it was', async () => {
    const look = () => page.evaluate(() => [0, 4].map((v) => [window.normalsLab.vertexPosition(v), window.normalsLab.vertexNormal(v, 'mean-curvature'),
                                                             window.normalsLab.vertexNormal(v, 'angle-weighted')]));
    const before = await look();
    const b = await page.evaluate(() => window.normalsLab.bench(2));
    assert.deepEqual([b.vertices, b.faces, b.threads], [5, 4, 1]);
    for (const k of ['plain-loop', 'equally-weighted', 'area-weighted', 'angle-weighted', 'mean-curvature', 'sphere-inscribed', 'all', 'six', 'local-update'])
      assert.ok(Number.isFinite(b.ms[k]) && b.ms[k] >= 0, `${k}: ${b.ms[k]}`);
    assert.deepEqual(await look(), before);  // every vertex the local update moved was put back
  });

  await check('loadObj of a broken mesh returns a located error and keeps the previous mesh', async () => {
    const error = await page.evaluate(() => window.normalsLab.loadObj('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n', 'broken.obj'));
    assert.equal(error, 'broken.obj:4: face uses vertex 7, but there are only 3 vertices');
    const s = await state();
    assert.equal(s.vertices, 5);
    assert.equal(s.faces, 4);
    assert.equal(s.error, error);  // shown in the panel
    await shot('broken-obj-error');
  });

  await check('the file picker loads a real file', async () => {
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'nl-e2e-'));
    const file = path.join(dir, 'two-quads.obj');
    fs.writeFileSync(file, 'v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\nf 1 2 5 4\nf 2 3 6 5\n');
    await page.setInputFiles('#file', file);
    await page.waitForFunction(() => /^obj:[0-9a-f]{16}:two-quads\.obj$/.test(window.normalsLab.state().mesh), null, { timeout: 30000 });
    const s = await state();
    assert.equal(s.vertices, 6);
    assert.equal(s.faces, 2);
    await shot('file-picker');
  });

  await check('a file over the size limit is refused before reading, naming its size and the limit', async () => {
    const before = await state();
    assert.equal(await page.evaluate(() => window.normalsLab.maxFileBytes), 256 * 1024 * 1024);
    await page.evaluate(() => { window.normalsLab.maxFileBytes = 100; });
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'nl-e2e-'));
    const file = path.join(dir, 'big.obj');
    fs.writeFileSync(file, 'v 0 0 0\nv 1 0 0\nv 0 1 0\n'.repeat(10) + 'f 1 2 3\n');
    await page.setInputFiles('#file', file);
    await page.waitForFunction(() => window.normalsLab.state().error !== '', null, { timeout: 30000 });
    const s = await state();
    assert.equal(s.error, 'big.obj: 248 bytes is more than the 100 bytes this page can load');
    assert.equal(s.mesh, before.mesh);
    assert.equal(s.vertices, before.vertices);
    // No memory for the message itself (longer than any before it, so it needs some): nothing is
    // thrown into the page, and no stale message stays.
    const name = 'long'.repeat(5000) + '.obj';
    const said = await page.evaluate((name) => {
      const L = window.normalsLab;
      L.failAllocation(0);
      try { return L.loadObj('v 0 0 0\n'.repeat(20), name); } finally { L.failAllocation(-1); }
    }, name);
    assert.equal(said, `${name}: 160 bytes is more than the 100 bytes this page can load`);
    assert.deepEqual([(await state()).error, (await state()).mesh], ['', before.mesh]);
    await page.evaluate(() => { window.normalsLab.maxFileBytes = 256 * 1024 * 1024; });
  });

  await check('a file\'s bytes are freed once read, before the mesh is set up: a hundred loads of a 4 MB file leave the heap as two did', async () => {
    const [after2, after100] = await page.evaluate(() => {
      const L = window.normalsLab, text = '# ' + 'x'.repeat(4 << 20) + '\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n', heaps = [];
      for (let k = 1; k <= 100; ++k) {
        if (L.loadObj(text, 'long-comment.obj') !== null) throw new Error('not loaded');
        if (k === 2 || k === 100) heaps.push(Module.HEAP8.length);
      }
      return heaps;
    });
    assert.ok(after100 - after2 < 16 << 20, `the heap grew from ${after2} to ${after100} bytes`);  // kept, the bytes would take 400 MB more
    assert.equal((await state()).mesh.replace(/^obj:[0-9a-f]{16}:/, 'obj:'), 'obj:long-comment.obj');
  });

  await check('the teaching set loads from the page, and a link to it reopens it', async () => {
    assert.equal(await page.evaluate(() => window.normalsLab.loadShipped('cube-small.obj')), null);
    const s = await state();
    assert.equal(s.mesh, 'file:cube-small.obj');
    assert.equal(s.vertices, 8);
    assert.equal(s.faces, 12);
    await frames(1);
    const link = await page.evaluate(() => location.href);
    const other = await newPage({ width: 1100, height: 750 });
    await other.goto(link);
    await other.waitForFunction(() => window.normalsLab && window.normalsLab.state() && window.normalsLab.state().mesh === 'file:cube-small.obj',
                                null, { timeout: 60000 });
    await other.close();
    assert.match(await page.evaluate(() => window.normalsLab.loadShipped('no-such.obj')), /no-such.obj: not found \(404\)/);
    assert.equal((await state()).mesh, 'file:cube-small.obj');
  });
}
