// Aeropad's start-up watchdog: a classic (non-module) script that runs first, so that a
// page that cannot start says so in plain words instead of "Loading…" forever.
// It shows #boot-alert (static text in index.html: open aeropad-offline.html, or serve
// the folder) with the reason when:
//   - the page was opened as a file (file://): browsers refuse its module scripts there;
//   - the browser lacks WebAssembly or web workers;
//   - the boot module failed to load (an error event on its <script>);
//   - the boot module did not start within START_TIMEOUT_MS;
//   - the boot module reports a failure (wasm fetch or start failed): aeropadBoot.fail().
// The single-file copy (aeropad-offline.html, <html data-aeropad-offline>) runs the
// same script inline; there file:// is fine.
(function () {
  'use strict';
  var START_TIMEOUT_MS = 10000;
  var state = { started: false, ok: false, failed: false };
  var offline = document.documentElement.hasAttribute('data-aeropad-offline');
  // A query is another state than the default page's: no default-chart previews
  // (style.css), set before the body is parsed, so none is even fetched. Without one,
  // the load chart's preview (the file style.css picks: phone, theme) is asked for now,
  // with the page's first requests, not once the styles have been applied.
  if (location.search) {
    document.documentElement.setAttribute('data-query', '');
  } else if (!offline) {
    var phone = window.matchMedia('(max-width: 719px)').matches;
    var dark = window.matchMedia('(prefers-color-scheme: dark)').matches;
    var preload = document.createElement('link');
    preload.rel = 'preload';
    preload.as = 'image';
    preload.href = 'preview/load' + (phone ? '-phone' : '') + (dark ? '-dark' : '-light') + '.svg';
    document.head.appendChild(preload);
    if (phone) whenReady(previewsWhenNear);
  }

  /**
   * On a phone, style.css shows the previews of the charts below the load chart only
   * once their box is marked `data-near`: within half a screen of the viewport.
   */
  function previewsWhenNear() {
    var boxes = document.querySelectorAll('.plot[data-preview]:not([data-preview="load"])');
    var near = function (box) { box.setAttribute('data-near', ''); };
    if (typeof IntersectionObserver !== 'function') {
      Array.prototype.forEach.call(boxes, near);
      return;
    }
    var watch = new IntersectionObserver(function (entries) {
      entries.forEach(function (e) {
        if (e.isIntersecting) {
          near(e.target);
          watch.unobserve(e.target);
        }
      });
    }, { rootMargin: '50% 0px' });
    Array.prototype.forEach.call(boxes, function (box) { watch.observe(box); });
  }

  function show(reason) {
    if (state.failed || state.ok) return;
    state.failed = true;
    var box = document.getElementById('boot-alert');
    var why = document.getElementById('boot-reason');
    if (why) why.textContent = reason;
    if (box) box.hidden = false;
    var status = document.getElementById('status');
    if (status) status.textContent = 'Aeropad did not start: see the message at the top of the page.';
    var charts = document.getElementById('charts');
    if (charts) charts.setAttribute('aria-busy', 'false');
    document.documentElement.setAttribute('data-boot', 'failed');
    if (window.console) console.error('aeropad: the page could not start:', reason);
  }

  function whenReady(fn) {
    if (document.readyState === 'loading') {
      document.addEventListener('DOMContentLoaded', fn);
    } else {
      fn();
    }
  }

  /** The page's boot code calls these (web/boot.js, or the offline file's inline boot). */
  window.aeropadBoot = {
    /** The boot code runs (it has not loaded the wasm yet). */
    started: function () {
      state.started = true;
      document.documentElement.setAttribute('data-boot', 'started');
    },
    /** The page's wasm started. */
    ok: function () {
      state.ok = true;
      document.documentElement.setAttribute('data-boot', 'ok');
    },
    /** The boot failed; `reason` is one plain sentence. */
    fail: function (reason) {
      whenReady(function () { show(reason); });
    },
  };

  var problem = null;
  if (location.protocol === 'file:' && !offline) {
    problem = 'this page was opened as a file (file://), and browsers do not run its ' +
      'JavaScript modules from files.';
  } else if (typeof WebAssembly !== 'object' || typeof WebAssembly.instantiate !== 'function') {
    problem = 'this browser does not run WebAssembly (or it is turned off).';
  } else if (typeof Worker !== 'function') {
    problem = 'this browser does not run web workers.';
  }
  if (problem) {
    window.aeropadBoot.fail(problem);
    return;
  }

  // A module script that cannot be fetched or is blocked fires `error` on its element
  // (it does not bubble: listen in the capture phase).
  window.addEventListener('error', function (ev) {
    var el = ev.target;
    if (el && el.tagName === 'SCRIPT' && !state.started) {
      window.aeropadBoot.fail('its start-up script (' + (el.getAttribute('src') || 'inline') +
        ') could not be loaded.');
    }
  }, true);

  setTimeout(function () {
    if (!state.started) {
      window.aeropadBoot.fail('its start-up script did not run within ' +
        START_TIMEOUT_MS / 1000 + ' s (it was blocked, or this browser does not run ' +
        'JavaScript modules).');
    }
  }, START_TIMEOUT_MS);
})();
