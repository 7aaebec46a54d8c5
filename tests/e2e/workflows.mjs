// The GitHub workflows, which cannot run here: actionlint finds nothing in them, CI runs the README's
// test command in debian:bookworm, and Pages publishes build/web/site/ from main.
// Usage: node workflows.mjs REPO_ROOT (beside the node_modules that hold actionlint).
import { createLinter } from 'actionlint';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';

const root = process.argv[2];
const lint = await createLinter();
const read = (name) => fs.readFileSync(path.join(root, '.github/workflows', name), 'utf8');
let failed = 0;
const check = (name, fn) => {
  try { fn(); console.log(`ok   ${name}`); } catch (e) { failed++; console.log(`FAIL ${name}\n     ${e.message.split('\n').join('\n     ')}`); }
};
for (const name of ['ci.yml', 'pages.yml'])
  check(`actionlint finds nothing in ${name}`, () => {
    const found = lint(read(name), name).map((r) => `${r.file}:${r.line}:${r.column}: ${r.message} [${r.kind}]`);
    assert.deepEqual(found, []);
  });
const readme = fs.readFileSync(path.join(root, 'README.md'), 'utf8');
check('ci.yml runs the README\'s test command in debian:bookworm on pushes and pull requests', () => {
  const ci = read('ci.yml');
  const command = readme.match(/^(script\/test)\b/m);
  assert.ok(command, 'the README names no test command');
  assert.match(ci, /container: debian:bookworm/);
  assert.match(ci, new RegExp(`run: ${command[1]}$`, 'm'));
  assert.match(ci, /^on:\n {2}push:\n {2}pull_request:/m);
});
check('pages.yml builds the site in debian:bookworm and deploys build/web/site/ from main', () => {
  const pages = read('pages.yml');
  assert.match(pages, /container: debian:bookworm/);
  assert.match(pages, /branches: \[main\]/);
  assert.match(pages, /cmake --build --preset web/);
  assert.match(pages, /uses: actions\/upload-pages-artifact@v\d+\n\s+with:\n\s+path: build\/web\/site\//);
  assert.match(pages, /uses: actions\/deploy-pages@v\d+/);
});
process.exit(failed ? 1 : 0);
