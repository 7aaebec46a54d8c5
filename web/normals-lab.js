// Page glue: the Emscripten Module, file picking and drag-and-drop, and window.normalsLab, the
// scripting API for instructors' consoles and for the browser tests.
(function () {
  'use strict';
  // Files larger than this are refused before reading: reading needs four to five times the file's
  // size of the WebAssembly heap (its copy, the line index and face text, the mesh, six normals; the
  // 115 MB OBJ of the 1M-face torus left a heap of 494 MB, 4.3 times, the 268 MB one of the 2.4M-face
  // torus 1.05 GB, 3.9 times: tests/e2e/large_mesh.mjs's heapPerFileByte), and the heap is at most
  // 2 GiB. (normalsLab.maxFileBytes changes it, for tests.)
  let maxFileBytes = 256 * 1024 * 1024;
  const megabytes = (n) => (n < 1048576 ? `${n} bytes` : `${(n / 1048576).toFixed(0)} MB`);
  const tooLarge = (name, size) => `${name}: ${megabytes(size)} is more than the ${megabytes(maxFileBytes)} this page can load`;
  const canvas = document.getElementById('canvas');
  const status = document.getElementById('status');
  const fileInput = document.getElementById('file');
  let resolveReady, firstFrameMs = null;
  const ready = new Promise((resolve) => { resolveReady = resolve; });

  function setStatus(text) { status.textContent = text || ''; }

  let runtimeReady = false;
  window.Module = {
    canvas,
    onRuntimeInitialized: () => { runtimeReady = true; },
    print: (text) => console.log(text),
    printErr: (text) => console.warn(text),
    onAbort: (what) => setStatus('Normals Lab stopped: ' + what),
  };

  function cString(text) {
    const n = Module.lengthBytesUTF8(text) + 1;
    const p = Module._malloc(n);
    Module.stringToUTF8(text, p, n);
    return p;
  }

  // Shows an error in the app's panel (where the core's own errors appear) and returns it.
  function reportError(message) {
    const p = cString(message);
    Module._nl_report_error(p);
    Module._free(p);
    return message;
  }

  // Hands bytes to the core's `take(data, length, name)`, which frees them once read; returns null or
  // the error it gives (the previous mesh stays), or why they could not be handed over.
  function handBytes(bytes, name, take) {
    if (bytes.length > maxFileBytes) return reportError(tooLarge(name, bytes.length));
    const data = Module._malloc(Math.max(bytes.length, 1));
    if (!data) return reportError(`${name}: not enough memory to load ${megabytes(bytes.length)}`);
    Module.HEAPU8.set(bytes, data);
    const namePtr = cString(name);
    try {
      const error = take(data, bytes.length, namePtr);
      return error ? Module.UTF8ToString(error) : null;
    } finally {
      Module._free(namePtr);
    }
  }

  // Loads bytes in one call; returns null or the located error.
  function loadBytes(bytes, name, shipped = false) {
    return handBytes(bytes, name, (data, length, namePtr) => Module._nl_load_obj(data, length, namePtr, shipped ? 1 : 0));
  }

  // Loads bytes in steps, a few each frame with its progress drawn over the view (the page stays
  // responsive); resolves with null once the mesh is shown, or with the located error (the previous
  // mesh stays). A load begun before is dropped: its promise says so.
  let loadEnded = null;
  function beginLoad(bytes, name) {
    const error = handBytes(bytes, name, (data, length, namePtr) => Module._nl_begin_load(data, length, namePtr, 0));
    if (error !== null) return Promise.resolve(error);
    if (loadEnded) loadEnded(`${name} was opened before this file had loaded`);
    return new Promise((resolve) => { loadEnded = resolve; });
  }
  function readingProgress(name, fraction) {
    if (runtimeReady) Module.ccall('nl_reading_progress', null, ['string', 'number'], [name, fraction]);
  }

  function loadFile(file) {
    if (file.size > maxFileBytes) return Promise.resolve(reportError(tooLarge(file.name, file.size)));
    return new Promise((resolve) => {
      const reader = new FileReader();
      reader.onprogress = (e) => {
        if (!e.lengthComputable) return;
        setStatus(`Reading ${file.name}: ${Math.round((100 * e.loaded) / e.total)}%`);
        readingProgress(file.name, e.loaded / e.total);
      };
      reader.onerror = () => {
        setStatus('');
        readingProgress('', -1);
        resolve(reportError(`${file.name}: cannot read the file`));
      };
      reader.onload = () => {
        setStatus('');
        resolve(beginLoad(new Uint8Array(reader.result), file.name));
      };
      reader.readAsArrayBuffer(file);
    });
  }

  fileInput.addEventListener('change', () => {
    if (fileInput.files.length) loadFile(fileInput.files[0]).then(() => { fileInput.value = ''; });
  });
  window.addEventListener('dragover', (e) => { e.preventDefault(); document.body.classList.add('dragging'); });
  window.addEventListener('dragleave', () => document.body.classList.remove('dragging'));
  window.addEventListener('drop', (e) => {
    e.preventDefault();
    document.body.classList.remove('dragging');
    if (e.dataTransfer.files.length) loadFile(e.dataTransfer.files[0]);
  });
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());  // right-drag pans

  // Touch, for tablets and phones. Emscripten's GLFW reads no position from a touch, so touches
  // become the mouse events it does read: one finger is the left button (orbit, the active tool, the
  // panel's widgets; a tap is a click), two fingers the right button at their midpoint (pan; orbit
  // with a tool) and their spread a pinch (zoom). After a two-finger gesture the remaining finger
  // does nothing until all are lifted, so the view does not jump. A tap leaves the pointer where it
  // was (the tapped vertex's table shows); a gesture that moved takes it off the canvas.
  let gesture = 'none', last = null, spread = 0, start = null, moved = false;
  const away = { x: -1e4, y: -1e4 };
  const mouse = (type, p, button) => canvas.dispatchEvent(new MouseEvent(type, { clientX: p.x, clientY: p.y, button, bubbles: true, cancelable: true }));
  function onTouch(e) {
    if (e.target !== canvas) return;
    e.preventDefault();   // no emulated mouse events, page scrolling or page zoom
    e.stopPropagation();  // nor GLFW's own touch handlers (registered on the canvas, below this one)
    const t = e.touches, n = t.length;
    const p = n >= 2 ? { x: (t[0].clientX + t[1].clientX) / 2, y: (t[0].clientY + t[1].clientY) / 2 } : n === 1 ? { x: t[0].clientX, y: t[0].clientY } : last;
    const apart = n >= 2 ? Math.hypot(t[0].clientX - t[1].clientX, t[0].clientY - t[1].clientY) : 0;
    if (gesture === 'one' && n !== 1) { mouse('mouseup', last, 0); gesture = 'none'; }
    if (gesture === 'two' && n < 2) { mouse('mouseup', last, 2); gesture = n ? 'done' : 'none'; }
    if (gesture === 'done' && n === 0) gesture = 'none';
    if (gesture === 'none' && n === 0 && moved) mouse('mousemove', away);
    if (gesture === 'none' && n >= 1) { start = p, moved = n >= 2; }
    if (gesture === 'none' && n === 1) { mouse('mousemove', p); mouse('mousedown', p, 0); gesture = 'one'; }
    else if (gesture === 'none' && n >= 2) { mouse('mousemove', p); mouse('mousedown', p, 2); gesture = 'two'; spread = apart; }
    else if (gesture === 'one') mouse('mousemove', p);
    else if (gesture === 'two') {
      mouse('mousemove', p);
      if (spread > 0 && apart > 0 && runtimeReady) Module._nl_pinch(apart / spread);
      spread = apart;
    }
    if (p) last = p;
    if (p && start && Math.hypot(p.x - start.x, p.y - start.y) > 10) moved = true;
  }
  for (const type of ['touchstart', 'touchmove', 'touchend', 'touchcancel']) window.addEventListener(type, onTouch, { capture: true, passive: false });
  // A link pasted over the current one (only its hash differs): the page does not reload, so the app
  // applies it (its own replaceState calls fire no such event). The event's own address, not
  // location's: a frame between the paste and the event may have written the app's link over it.
  window.addEventListener('hashchange', (e) => {
    if (runtimeReady) Module.ccall('nl_apply_hash', null, ['string'], [new URL(e.newURL).hash]);
  });

  // The teaching set ships beside the page, in meshes/ (listed in meshes/index.json).
  async function loadShipped(name) {
    setStatus(`Loading ${name}…`);
    try {
      const response = await fetch('meshes/' + encodeURIComponent(name));
      if (!response.ok) return reportError(`${name}: not found (${response.status})`);
      return loadBytes(new Uint8Array(await response.arrayBuffer()), name, true);
    } catch (e) {
      return reportError(`${name}: cannot fetch (${e.message})`);
    } finally {
      setStatus('');
    }
  }
  async function listShipped() {
    try {
      const response = await fetch('meshes/index.json');
      const names = response.ok ? await response.json() : [];
      const p = cString(names.join('\n'));
      Module._nl_set_shipped(p);
      Module._free(p);
    } catch (e) {
      console.warn('teaching set unavailable: ' + e.message);
    }
  }

  const api = {
    ready,
    _resolveReady() {
      firstFrameMs = performance.now();  // since the page's navigation began
      setStatus('');
      listShipped().then(() => resolveReady(api));
    },
    _loaded(error) {
      const resolve = loadEnded;
      loadEnded = null;
      if (resolve) resolve(error);
    },
    // null until the WebAssembly runtime is up (await normalsLab.ready for the first frame).
    // The app's state; firstFrameMs: from the page's navigation to the app's first frame.
    state: () => (runtimeReady ? { ...JSON.parse(Module.UTF8ToString(Module._nl_state())), firstFrameMs } : null),
    setScheme: (id) => Module.ccall('nl_set_scheme', 'number', ['string'], [id]) === 1,
    setGlyphLength: (edges) => Module._nl_set_glyph_length(edges),
    // Times the mesh shown as `normals-lab bench` does, `repeat` rounds on `threads` threads (at most
    // state().passThreads): {vertices, faces, threads, ms: {plain-loop, each scheme, all (the five),
    // six (and Gauss curvature), local-update}} (medians), or null with no mesh (or no memory).
    bench: (repeat = 5, threads = 1) => {
      const p = Module._nl_bench(repeat, threads);
      return p ? JSON.parse(Module.UTF8ToString(p)) : null;
    },
    loadShape: (id) => Module.ccall('nl_load_shape', 'number', ['string'], [id]) === 1,
    // Runs the convergence study of the panel's shape and tessellation (the panel's button):
    // {shape, tessellation, levels: [{resolution, vertices, faces, h, rms: {scheme: degrees|null}}],
    // order: {scheme: order|null}}, or null out of memory.
    study: () => {
      const p = Module._nl_study();
      return p ? JSON.parse(Module.UTF8ToString(p)) : null;
    },
    loadObj: (text, name = 'pasted.obj') => loadBytes(new TextEncoder().encode(text), name),
    loadFile,
    loadShipped,
    // Where vertex i is on the page, in CSS pixels ({x, y}), or null when it is not visible.
    vertexScreenPosition: (i) => toPage(Module._nl_vertex_screen(i)),
    // Where Exercise 2.1's point q is on the page ({x, y}), or null outside that scene.
    sceneQScreenPosition: () => toPage(Module._nl_scene_q_screen()),
    // Where the last frame laid out the nth (from 0) panel item with this label (a button's,
    // checkbox's or header's text before any '##'): {x, y, width, height, whole} in CSS pixels (of
    // the part shown; whole: none of it scrolled out of view; open: a section's header, open), or null.
    panelItem: (label, nth = 0) => {
      const p = Module.ccall('nl_panel_item', 'number', ['string', 'number'], [label, nth]) / 8, a = Module.HEAPF64;
      if (!a[p + 4]) return null;
      const r = canvas.getBoundingClientRect(), scale = r.width / canvas.width;
      return { x: r.left + a[p] * scale, y: r.top + a[p + 1] * scale, width: (a[p + 2] - a[p]) * scale, height: (a[p + 3] - a[p + 1]) * scale, whole: a[p + 5] === 1, open: a[p + 6] === 1 };
    },
    // The position of vertex i (0-based), or null for a vertex that does not exist.
    vertexPosition: (i) => {
      const p = Module._nl_vertex_position(i) / 8, a = Module.HEAPF64;
      return a[p + 3] ? [a[p], a[p + 1], a[p + 2]] : null;
    },
    // The vertices of face f (0-based), in order; [] for a face that does not exist.
    faceVertices: (f) => {
      const n = Module._nl_face_degree(f), p = Module._nl_face_vertices(f) / 4;
      return n ? Array.from(Module.HEAPU32.subarray(p, p + n)) : [];
    },
    // The normal of vertex i under a scheme (CLI id), or null where it is undefined.
    vertexNormal: (i, scheme) => {
      const s = cString(scheme);
      const p = Module._nl_vertex_normal(i, s) / 8, a = Module.HEAPF64;
      Module._free(s);
      return a[p + 3] ? [a[p], a[p + 1], a[p + 2]] : null;
    },
    // Moves vertex i to p = [x, y, z] as a step of a drag does (undoable): true when it moved.
    moveVertex: (i, p) => Module._nl_move_vertex(i, p[0], p[1], p[2]) === 1,
    // The last edit of any kind (a move, one flipEdges call, a clicked edge, a region) taken back, as
    // Ctrl+Z does, and made again, as Ctrl+Shift+Z does: true where there was one.
    undo: () => Module._nl_undo() === 1,
    // The mesh shown with a scheme's normals (the one shown by default) as `normals-lab export` writes
    // it, and the normals as `normals-lab normals` prints them (CSV); null for no such scheme.
    exportObj: (scheme) => exportText(scheme, 0),
    exportCsv: (scheme) => exportText(scheme, 1),
    // A PNG of the canvas (its width × height pixels) as the next frame draws it without the panel,
    // with a caption and, under the heatmap, its colour bar: resolves with its data URL.
    screenshot: () => new Promise((resolve) => {
      pictureWaiters.push(resolve);
      Module._nl_keep_picture(0);
    }),
    _pictureTaken(url, name, download) {
      for (const resolve of pictureWaiters.splice(0)) resolve(url);
      if (!download) return;
      const a = document.createElement('a');
      a.href = url;
      a.download = name;
      a.click();
    },
    // Everything back to the page as first opened, as the panel's "reset everything" (R resets the camera).
    reset: () => Module._nl_reset(),
    redo: () => Module._nl_redo() === 1,
    // Flips keeping the surface ('preserve-geometry': only edges between coplanar triangles of a convex
    // quad) or of any edge ('any': the surface changes too); returns how many flipped.
    flipEdges: (seed, count, mode = 'preserve-geometry') => {
      if (mode !== 'preserve-geometry' && mode !== 'any') throw new Error(`flipEdges: mode '${mode}' is neither 'preserve-geometry' nor 'any'`);
      return Module._nl_flip_edges(seed, count, mode === 'any' ? 1 : 0);
    },
    // Retriangulates the faces within `rings` rings of face `face` (0-based), 'delaunay' or 'random',
    // no vertex moving: {polygonsSplit, flips}, or null for a face that does not exist.
    retriangulateRegion: (face, rings = 2, mode = 'delaunay') => {
      const p = Module._nl_retriangulate_region(face, rings, mode === 'random' ? 1 : 0) / 8, a = Module.HEAPF64;
      return a[p] < 0 ? null : { polygonsSplit: a[p], flips: a[p + 1] };
    },
    openFilePicker: () => fileInput.click(),
    // For the browser tests: the n-th C++ allocation from now on (0: the next) fails, once, as when
    // the heap cannot grow; -1 turns it off.
    failAllocation: (n) => Module._nl_fail_allocation(n),
    get maxFileBytes() { return maxFileBytes; },
    set maxFileBytes(n) { maxFileBytes = n; },
  };
  const pictureWaiters = [];
  function exportText(scheme, kind) {
    const id = scheme === undefined ? api.state().scheme : scheme;
    const p = Module.ccall('nl_export', 'number', ['string', 'number'], [id, kind]);
    return p ? Module.UTF8ToString(p) : null;
  }
  // A canvas position the core returned ([x, y, visible] in device pixels) as CSS pixels of the page.
  function toPage(address) {
    const p = address / 8, a = Module.HEAPF64;
    if (!a[p + 2]) return null;
    const r = canvas.getBoundingClientRect(), scale = r.width / canvas.width;
    return { x: r.left + a[p] * scale, y: r.top + a[p + 1] * scale };
  }
  window.normalsLab = api;

  // The app itself: with pthreads where the page is cross-origin isolated (served with COOP and COEP
  // headers: shared memory, so the normals' pass runs on two threads), else on one thread, as any
  // static host serves it. The pthreads build's worker must be served with COEP too, or the browser
  // refuses it and that build never starts: where it is not, the one-thread build. The heap grows
  // only on this thread (the workers' pass allocates nothing), so the views Module.HEAP* stay
  // current here.
  async function appScript() {
    if (!window.crossOriginIsolated) return 'app.js';
    try {
      const worker = await fetch('app-threads.worker.js', { method: 'HEAD' });
      if (worker.ok && /require-corp|credentialless/.test(worker.headers.get('Cross-Origin-Embedder-Policy') || '')) return 'app-threads.js';
    } catch (e) {
      console.warn('app-threads.worker.js: ' + e.message);
    }
    return 'app.js';
  }
  // On a host that sends no isolation headers (GitHub Pages), the site's own service worker adds
  // them (web/service-worker.js): registered, it controls the page once it reloads, once. It also
  // keeps the site for a visit without network, so it is registered where the page is isolated
  // already too. ?coi=0 turns the isolation off (the one-thread build, as the host serves it).
  async function isolate() {
    const coiOff = /[?&]coi=0(?![^&#?])/.test(location.search);
    if (coiOff || !('serviceWorker' in navigator) || !window.isSecureContext) return false;
    try {
      await navigator.serviceWorker.register('service-worker.js');  // relative: under any sub-path
    } catch (e) {
      console.warn('service-worker.js: ' + e.message);
      return false;
    }
    if (window.crossOriginIsolated || sessionStorage.getItem('normals-lab-reloaded')) return false;
    if (!navigator.serviceWorker.controller)
      await new Promise((resolve) => navigator.serviceWorker.addEventListener('controllerchange', resolve, { once: true }));
    sessionStorage.setItem('normals-lab-reloaded', '1');  // once: where the headers do not take, on one thread
    location.reload();
    return true;
  }
  isolate().then((reloading) => (reloading ? new Promise(() => {}) : appScript())).then((src) => {
    const app = document.createElement('script');
    app.src = src;
    app.onerror = () => setStatus(`Normals Lab could not load ${src}`);
    document.body.appendChild(app);
  });
})();
