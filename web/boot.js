// Aeropad's boot module: starts the page's wasm. It replaces the inline script Trunk
// would inject, which the page's Content-Security-Policy (script-src 'self') forbids.
// Trunk.toml's pattern_script writes the hashed file names into this script tag.
// web/watchdog.js (classic, runs first) defines window.aeropadBoot: this module tells
// it that it started, and whether the wasm started; a failure shows the page's plain
// "could not start" message. On http(s), once the page has finished starting, it then
// registers the service worker (sw.js, stamped with the build hash by
// scripts/postbuild.mjs) and offers a reload when a new build is waiting.
const boot = window.aeropadBoot || { started() {}, ok() {}, fail() {} };
boot.started();
const tag = document.querySelector('script[data-aeropad-js][data-aeropad-wasm]');

function fail(reason) {
  const status = document.getElementById('status');
  if (status) status.textContent = `The page could not start its WebAssembly: ${reason}`;
  console.error('aeropad: the page could not start', reason);
  boot.fail(`its WebAssembly could not be loaded or started (${reason}).`);
}

/** Show the "new version" offer; the button activates the waiting worker. */
function offerUpdate(waiting) {
  const banner = document.getElementById('update-banner');
  const button = document.getElementById('update-reload');
  if (!banner || !button || !navigator.serviceWorker.controller) return;
  banner.hidden = false;
  button.addEventListener('click', () => {
    button.disabled = true;
    navigator.serviceWorker.addEventListener('controllerchange', () => location.reload());
    waiting.postMessage({ type: 'skip-waiting' });
  }, { once: true });
}

/** Precache for offline use (hosted copy only; file:// has no service workers). */
async function registerServiceWorker() {
  if (!('serviceWorker' in navigator) || !/^https?:$/.test(location.protocol)) return;
  let reg;
  try {
    reg = await navigator.serviceWorker.register('sw.js');
  } catch (err) {
    console.warn('aeropad: no offline copy (service worker not registered)', err);
    return;
  }
  // Playwright's `serviceWorkers: 'block'` makes register() resolve to nothing.
  if (!reg) return;
  if (reg.waiting) offerUpdate(reg.waiting);
  reg.addEventListener('updatefound', () => {
    const incoming = reg.installing;
    if (!incoming) return;
    incoming.addEventListener('statechange', () => {
      if (incoming.state === 'installed') offerUpdate(incoming);
    });
  });
}

/**
 * The worker script: the loader instantiates the page's own glue and wasm (one module
 * for page and workers), named in its query. Same URL as crates/web/src/shell/worker/link.rs.
 */
function workerUrl() {
  const q = (v) => encodeURIComponent(v);
  return `./aeropad-worker_loader.js?js=${q(tag.dataset.aeropadJs)}&wasm=${q(tag.dataset.aeropadWasm)}`;
}

/**
 * Start the model worker now, while the page's own wasm still downloads and compiles
 * (the worker no longer waits for the page to start, which put it last on the
 * way to the first chart; its request for the same wasm is answered by the HTTP cache
 * once the page's download is in). The page's code adopts it as worker number 1
 * (crates/web/src/shell/worker/link.rs): `take()` hands the worker over, `replay()` then delivers
 * what it said before the page listened (its Ready). Same URL and name as link.rs.
 */
function startWorkerEarly() {
  if (!('Worker' in window)) return;
  let worker;
  try {
    worker = new Worker(workerUrl(), { type: 'module', name: 'aeropad-model' });
  } catch (err) {
    return; // the page's code starts its own and reports what goes wrong
  }
  const early = [];
  const keep = (ev) => early.push(ev);
  for (const type of ['message', 'messageerror', 'error']) worker.addEventListener(type, keep);
  window.aeropadEarlyWorker = {
    take() {
      delete window.aeropadEarlyWorker;
      for (const type of ['message', 'messageerror', 'error']) worker.removeEventListener(type, keep);
      return worker;
    },
    replay() {
      for (const ev of early.splice(0)) {
        const again = ev.type === 'message' ? new MessageEvent('message', { data: ev.data })
          : ev.type === 'error' ? new ErrorEvent('error', { message: ev.message || '' })
          : new Event(ev.type);
        worker.dispatchEvent(again);
      }
    },
  };
}

/**
 * Run `then` once the page has finished starting: its first curves and their lab are
 * drawn (`data-curves-seq` > 0, `#charts` no longer `aria-busy`), a second has passed
 * for the pressure map that follows them, and the main thread is idle; at the latest
 * 20 s after the boot. The service worker's install downloads every built
 * file again (its precache, the offline file included); registered as soon as the wasm
 * started, that download ran beside the model worker's wasm and the first answers
 * (README, "Dragging, and a slow laptop").
 */
function afterStartup(then) {
  let done = false;
  const once = () => {
    if (done) return;
    done = true;
    then();
  };
  setTimeout(once, 20_000);
  const started = () => Number(document.body.dataset.curvesSeq || 0) > 0
    && document.getElementById('charts')?.getAttribute('aria-busy') === 'false';
  const idle = () => setTimeout(() => {
    if ('requestIdleCallback' in window) requestIdleCallback(once, { timeout: 5_000 });
    else once();
  }, 1_000);
  if (started()) {
    idle();
    return;
  }
  const watch = new MutationObserver(() => {
    if (!started()) return;
    watch.disconnect();
    idle();
  });
  watch.observe(document.body, { attributes: true, subtree: true, attributeFilter: ['data-curves-seq', 'aria-busy'] });
}

if (!tag) {
  fail('the boot tag with the file names is missing (build with `trunk build`)');
} else {
  try {
    startWorkerEarly();
    const glue = await import(tag.dataset.aeropadJs);
    await glue.default({ module_or_path: tag.dataset.aeropadWasm });
    boot.ok();
    afterStartup(registerServiceWorker);
  } catch (err) {
    fail(err && err.message ? err.message : String(err));
  }
}
