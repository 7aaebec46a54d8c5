// Opens each link of the corpus cold in a built site and records what the app shows, one JSON
// object a line: tests/lab/link_corpus.jsonl was recorded so from the app before src/lab existed
// (node tools/record_links.mjs build/web/site OUT.jsonl), and the lab's test opens the same links.
import { chromium } from '../tests/e2e/node_modules/playwright-core/index.mjs';
import { serveSite } from '../tests/e2e/site_server.mjs';
import fs from 'node:fs';
const [site, out] = process.argv.slice(2);
const server = await serveSite(site, { isolation: false });
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--headless', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'] });
const links = [
  '', '#mesh=cube:2:random-flips:1', '#mesh=cube:2:random-flips:1&cam=1e99,0,1e99,0,0,0', '#mesh=cube:2:random-flips:1&cam=0.5,-9,-5,0,0,0',
  '#mesh=icosphere:2:regular:1&ui=2.00', '#mesh=icosphere:2:regular:1&ui=nan&glen=nan', '#mesh=blob:3', '#mesh=scene:nope', '#mesh=obj:', '#mesh=+++',
  '#mesh=torus:-5', '#mesh=torus:8:fans:3:quads', '#mesh=icosphere:3:fans:1', '#mesh=cube:3:random-flips:7+flips:5:4&scheme=angle-weighted',
  '#mesh=torus:16:regular:1+flips:3:20+region:5:2:random:4', '#mesh=cylinder:10+flip:3-4', '#mesh=cylinder:10+flip:1-1', '#mesh=cylinder:10+flip:1-2+flips:1:3',
  '#mesh=torus:8+move:5:0.1:0.2:0.3+move:6:1e-3:-2:0.5', '#mesh=torus:8+move:5:0.1:0.2:0.3+move:99999:0:0:0+flips:1:2', '#mesh=torus:8+flips:1:3+garbage',
  '#mesh=torus:8++flips:1:3', '#mesh=cube:2:regular:1:quads+flips:1:3', '#mesh=cube:2:regular:1:quads+region:2:1:delaunay:1',
  '#mesh=scene:polygon', '#mesh=scene:one-ring+move:1:0:0:0.5', '#mesh=scene:patch&scheme=mean-curvature&heat=1&ha=0&hb=6',
  '#mesh=torus:8&heat=1&ha=2&hb=6', '#mesh=scene:band&hb=6', '#mesh=plane:6:jitter:2&glyphs=all&wire=0&flat=1&glen=3',
  '#mesh=obj:0123456789abcdef:my%20mesh.obj+flips:1:2+garbage+flip:1-2', '#mesh=obj:old.obj', '#scheme=sphere-inscribed&wire=0',
  '#mesh=uv-sphere:12&cam=0.2,0.3,4,0,0,0', '#mesh=saddle:10:alternating:1&cam=1,2,3,4,5,6&ui=9&glen=0', '#mesh=schwarz-lantern:6:regular:1+region:3:9999:random:2',
  '#mesh=monkey-saddle:8:jitter:5+flips:4:10', '#mesh=bump:8:anisotropic:1', '#mesh=ellipsoid:8+move:1:nan:0:0', '#mesh=torus:8+move:1:1e80:0:0',
  '#mesh=icosphere:2:regular:1&mesh=torus:6', '#mesh=icosphere:1&cam=nan&cam=0.1,0.2,3,0,0,0', '#mesh=cube:2:regular:1&scheme=x&ha=exact&hb=x',
];
let seed = 20261222;
const pick = (a) => { seed = (seed * 1103515245 + 12345) % 2147483648; return a[Math.floor((seed / 2147483648) * a.length)]; };
const numbers = ['0', '1', '-1', '3', '1e99', 'nan', 'inf', '-inf', '', 'abc', '99999999999999999999', '0.5', '-0', '1e-320', '4294967296', '7', '12'];
const n = () => pick(numbers);
const edit = () => pick([`flips:${n()}:${n()}`, `flip:${n()}-${n()}`, `region:${n()}:${n()}:${pick(['delaunay', 'random', 'x'])}:${n()}`, `move:${n()}:${n()}:${n()}:${n()}`, '', ':']);
const mesh = () => pick([`${pick(['icosphere', 'torus', 'cube', 'plane', 'schwarz-lantern', 'blob'])}:${pick(['1', '2', '0', '-1', '99', 'x'])}:${pick(['regular', 'random-flips', 'fans', 'x'])}:${n()}`,
                         `scene:${pick(['polygon', 'band', 'x'])}`, `obj:${pick(['0123456789abcdef:a.obj', 'b.obj', ''])}`]) + `+${edit()}+${edit()}`;
for (let i = 0; i < 40; ++i) links.push(`#mesh=${mesh()}&scheme=${pick(['angle-weighted', 'mean-curvature', 'x'])}&ha=${n()}&hb=${n()}&cam=${[n(), n(), n(), n(), n(), n()].join(',')}&ui=${n()}&glen=${n()}&heat=${pick(['0', '1'])}&glyphs=${pick(['0', '1', 'all'])}`);
const rows = [];
const page = await browser.newPage({ viewport: { width: 1100, height: 750 } });
for (const link of links) {
  await page.goto('about:blank');
  await page.goto(server.url + link);
  await page.waitForFunction(() => window.normalsLab && window.normalsLab.state() !== null, null, { timeout: 60000 });
  await page.evaluate(() => window.normalsLab.ready);
  const f = (await page.evaluate(() => window.normalsLab.state())).frame;
  await page.waitForFunction((t) => window.normalsLab.state().frame >= t + 1, f, { timeout: 60000 });
  const [hash, s] = await page.evaluate(() => [location.hash, window.normalsLab.state()]);
  const cam = (hash.match(/cam=([^&]*)/) || [])[1] || '', glyphMode = (hash.match(/glyphs=([^&]*)/) || [])[1];
  rows.push({ link, mesh: s.mesh, vertices: s.vertices, faces: s.faces, error: s.error, awaiting: s.awaiting, scheme: s.scheme, wireframe: s.wireframe, flat: s.flat,
              glyphs: s.glyphs, heatmap: s.heatmap, glyphMode, heatA: s.stats.a, heatB: s.stats.b, uiScale: s.uiScale, glyphLength: s.glyphLength, cam, scene: s.scene });
  process.stdout.write('.');
}
fs.writeFileSync(out, rows.map((r) => JSON.stringify(r)).join('\n') + '\n');
await browser.close(); server.close();
console.log(`\n${rows.length} links`);
