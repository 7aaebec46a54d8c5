// Links of edited meshes: replayed on a shape, on a shipped mesh, and on a file opened from disk.
import assert from 'node:assert/strict';

export default async function ({ page, state, frames, differ, normalsOf, browser, check, retriangulateWith, newPage }) {
  await check('a link replays the edits of the mesh it shows: random flips, a clicked edge, a region', async () => {
    assert.ok(await page.evaluate(() => window.normalsLab.loadShape('icosphere:2:regular:1')));
    assert.ok(await page.evaluate(() => window.normalsLab.flipEdges(5, 30, 'any')) > 0, 'no edge flipped');
    await retriangulateWith('e', 'edge');
    await page.keyboard.press('e');
    assert.ok((await page.evaluate(() => window.normalsLab.retriangulateRegion(40, 2, 'random'))).flips > 0, 'no flip in the region');
    // And a vertex moved (as a drag's step), to coordinates a link must carry to the bit.
    const moved = await page.evaluate(() => { const p = window.normalsLab.vertexPosition(7); return [p[0] * 1.1 + 1e-17, p[1] - 2.5e-7, -p[2] / 3]; });
    assert.ok(await page.evaluate((p) => window.normalsLab.moveVertex(7, p), moved));
    await frames(1);
    const s = await state();
    assert.match(s.mesh, /^icosphere:2:regular:1\+flips:5:30\+flip:\d+-\d+\+region:41:2:random:\d+\+move:8:[^+:]+:[^+:]+:[^+:]+$/);
    // The panel names the mesh without the link's digits: the edits counted by kind.
    assert.equal(s.label, 'icosphere:2:regular:1, edited: 1 run of random flips, 1 edge flip, 1 region retriangulated, 1 vertex move');
    const normals = await normalsOf(page);
    const link = await page.evaluate(() => location.href);
    const other = await newPage({ width: 1100, height: 750 });
    try {
      await other.goto(link);
      await other.waitForFunction((id) => window.normalsLab && window.normalsLab.state() && window.normalsLab.state().mesh === id, s.mesh, { timeout: 60000 });
      assert.equal(await normalsOf(other), normals, 'the link gave other triangles, or another move');
      // The flips, the edge and the region were made on a mesh of their own and shown once.
      assert.equal((await other.evaluate(() => window.normalsLab.state())).meshesShown, 2, 'the shape, then the three edits shown one by one');
      assert.deepEqual(await other.evaluate(() => window.normalsLab.vertexPosition(7)), moved);
      // Undoing the move there takes it out of the link.
      await other.mouse.move(900, 400);
      await other.keyboard.press('Control+z');
      await other.waitForFunction((id) => window.normalsLab.state().mesh === id, s.mesh.replace(/\+move:[^+]*$/, ''));
      // The panel's shape controls show the link's shape: Generate starts from it.
      assert.equal((await other.evaluate(() => window.normalsLab.state())).generate, 'icosphere:2:regular:1');
      // A shipped mesh's edits are replayed once it has arrived; an edit that does not apply says so.
      await other.goto(link.replace(/mesh=[^&]*/, 'mesh=file:cube-small.obj+flips:2:5'));
      await other.waitForFunction(() => window.normalsLab && window.normalsLab.state() && window.normalsLab.state().mesh === 'file:cube-small.obj+flips:2:5', null, { timeout: 60000 });
      assert.equal(await other.evaluate(() => window.normalsLab.loadShape('icosphere:1:regular:1+flips:1:3+flip:1-1')), true, 'the mesh did not load');
      const bad = await other.evaluate(() => window.normalsLab.state());
      assert.equal(bad.mesh, 'icosphere:1:regular:1+flips:1:3');
      assert.match(bad.error, /edge 1-1 cannot flip/);
    } finally {
      await other.close();
    }
  });

  await check('a link to a file opened from disk waits for that file, then replays its edits on it', async () => {
    // A bumpy grid of triangles, its name with characters a link's id and hash must escape.
    const grid = (bump) => {
      const n = 7, lines = [];
      for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) lines.push(`v ${i} ${j} ${(bump * Math.sin(i * 1.3) * Math.cos(j * 0.7)).toFixed(6)}`);
      for (let j = 0; j + 1 < n; j++) for (let i = 0; i + 1 < n; i++) {
        const a = j * n + i + 1;
        lines.push(`f ${a} ${a + 1} ${a + n + 1}`, `f ${a} ${a + n + 1} ${a + n}`);
      }
      return lines.join('\n') + '\n';
    };
    const name = 'my scan+1 #2&.obj';
    assert.equal(await page.evaluate(([t, n]) => window.normalsLab.loadObj(t, n), [grid(0.3), name]), null);
    assert.ok(await page.evaluate(() => window.normalsLab.flipEdges(3, 12, 'any')) > 0, 'no edge flipped');
    const moved = await page.evaluate(() => { const p = window.normalsLab.vertexPosition(24); return [p[0] + 0.25, p[1] - 0.125, p[2] + 0.5]; });
    assert.ok(await page.evaluate((p) => window.normalsLab.moveVertex(24, p), moved));
    await frames(1);
    const s = await state();
    assert.match(s.mesh, /^obj:[0-9a-f]{16}:my%20scan%2B1%20%232%26\.obj\+flips:3:12\+move:25:[^+]+$/);
    assert.equal(s.label, 'my scan+1 #2&.obj, edited: 1 run of random flips, 1 vertex move');
    const normals = await normalsOf(page);
    const link = await page.evaluate(() => location.href);
    assert.ok(link.includes('#mesh=' + s.mesh + '&'), `the link does not name the file: ${link}`);
    const other = await newPage({ width: 1100, height: 750 });
    try {
      await other.goto(link);
      await other.waitForFunction(() => window.normalsLab && window.normalsLab.state() && window.normalsLab.state().frame > 1, null, { timeout: 60000 });
      const waiting = await other.evaluate(() => window.normalsLab.state());
      assert.deepEqual(waiting.awaiting, { name, edits: 2 });
      assert.doesNotMatch(waiting.mesh, /^obj:/, 'a mesh shown that the link cannot carry');
      // Meanwhile the address bar keeps the link, and the panel asks for the file.
      assert.equal(await other.evaluate(() => location.href), link);
      const panel = await other.screenshot({ clip: { x: 0, y: 0, width: 400, height: 200 } });
      // The same file opened there: the flips and the move replay, to the bit.
      assert.equal(await other.evaluate(([t, n]) => window.normalsLab.loadObj(t, n), [grid(0.3), name]), null);
      const opened = await other.evaluate(() => window.normalsLab.state());
      assert.equal(opened.mesh, s.mesh);
      assert.equal(opened.awaiting, null);
      assert.equal(await normalsOf(other), normals, 'other triangles, or another move');
      assert.deepEqual(await other.evaluate(() => window.normalsLab.vertexPosition(24)), moved);
      await other.waitForFunction((l) => location.href === l, link);
      const after = await other.screenshot({ clip: { x: 0, y: 0, width: 400, height: 200 } });
      assert.ok(differ(panel, after), 'the panel looked the same waiting for the file and with it');
      // A file of that name with other contents: shown as it is, the edits not replayed, and said.
      await other.goto(link.replace('#', '?again#'));
      await other.waitForFunction(() => window.normalsLab && window.normalsLab.state() && window.normalsLab.state().awaiting, null, { timeout: 60000 });
      assert.equal(await other.evaluate(([t, n]) => window.normalsLab.loadObj(t, n), [grid(0.2), name]), null);
      const wrong = await other.evaluate(() => window.normalsLab.state());
      assert.match(wrong.mesh, /^obj:[0-9a-f]{16}:my%20scan%2B1%20%232%26\.obj$/);
      assert.notEqual(wrong.mesh, s.mesh.split('+')[0], 'other contents, the same fingerprint');
      assert.match(wrong.warning, /is not the file the link was made with \(my scan\+1 #2&\.obj, other contents\): its 2 edits were not replayed/);
      // A link from before links had fingerprints (obj:NAME): the file of that name takes its edits.
      await other.goto(link.replace('#', '?old#').replace(/mesh=[^&]*/, 'mesh=obj:old.obj+flips:3:12'));
      await other.waitForFunction(() => window.normalsLab && window.normalsLab.state() && window.normalsLab.state().awaiting, null, { timeout: 60000 });
      assert.deepEqual((await other.evaluate(() => window.normalsLab.state())).awaiting, { name: 'old.obj', edits: 1 });
      assert.equal(await other.evaluate((t) => window.normalsLab.loadObj(t, 'old.obj'), grid(0.3)), null);
      assert.match((await other.evaluate(() => window.normalsLab.state())).mesh, /^obj:[0-9a-f]{16}:old\.obj\+flips:3:12$/);
      // And a link to another mesh ends the wait.
      await other.goto(link.replace('#', '?third#'));
      await other.waitForFunction(() => window.normalsLab && window.normalsLab.state() && window.normalsLab.state().awaiting, null, { timeout: 60000 });
      await other.evaluate(() => { location.hash = '#mesh=icosphere:1:regular:1'; });
      await other.waitForFunction(() => window.normalsLab.state().mesh === 'icosphere:1:regular:1' && window.normalsLab.state().awaiting === null);
    } finally {
      await other.close();
    }
  });
}
