// The site's static server for the browser test and large_mesh.mjs: cross-origin isolated as
// script/server serves it (COOP and COEP on every response, the pthreads build's worker script among
// them), not (`isolation: false`, as a static host without those headers serves it), or with the
// headers on the page alone (`isolation: 'page'`). `files` maps request paths to other files;
// `prefix` serves the site under a sub-path (as GitHub Pages serves https://USER.github.io/REPO/).
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';

const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm', '.css': 'text/css' };

// Listens on a free port of 127.0.0.1; resolves to the server, whose `url` is its address.
export async function serveSite(site, { isolation = true, files = {}, prefix = '/' } = {}) {
  const server = http.createServer((req, res) => {
    const full = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    if (!full.startsWith(prefix)) { res.writeHead(404); res.end(); return; }
    const name = '/' + full.slice(prefix.length);
    const file = files[name] ?? path.join(site, name.replace(/\/$/, '/index.html'));
    fs.readFile(file, (err, data) => {
      if (err) { res.writeHead(404); res.end(); return; }
      const headers = { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' };
      if (isolation === true || (isolation === 'page' && file.endsWith('.html')))
        headers['Cross-Origin-Opener-Policy'] = 'same-origin', headers['Cross-Origin-Embedder-Policy'] = 'require-corp';
      res.writeHead(200, headers);
      res.end(data);
    });
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  server.url = `http://127.0.0.1:${server.address().port}${prefix}`;
  return server;
}
