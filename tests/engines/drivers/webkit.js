// The driver interface (see ../driver.js) over selenium-webdriver: Debian's WebKitGTK
// (the engine of Safari) through /usr/bin/WebKitWebDriver, which starts MiniBrowser.
// Both need a display: the caller runs this process inside `xvfb-run -a`.
//
// WebKitWebDriver 2.50 has no log endpoint and no WebDriver BiDi, so the console is
// not visible from here; a hook installed right after each page load (`ERROR_HOOK`)
// collects the page's uncaught errors, unhandled rejections and console.error calls
// from then on. What happens before the load event is seen only through the page's
// own start-up state (data-boot, #boot-alert): the suite reports that part as a skip.
//
// MiniBrowser's window cannot be made narrower than its toolbar (about 450 px), so a
// page over http is opened in a frame: a same-origin host page (the static server's
// plain 404 page, which has no script of its own) holds one borderless iframe at the
// top left, of exactly the requested viewport size, and the session works inside that
// frame (media queries, vw/vh and position: fixed follow the frame's viewport). A
// file:// page is opened in the window itself (frames of file:// do not share an
// origin), at the window's own size.
import { Builder, By, Key, Origin } from 'selenium-webdriver';
import { spawn } from 'node:child_process';
import net from 'node:net';
import { freePort } from '../local.js';

const DRIVER = '/usr/bin/WebKitWebDriver';
const MINIBROWSER = '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';
/** The window around a framed page: room for the widest frame of the width sweep. */
const WINDOW = { w: 1940, h: 900 };

/** Resolve once `port` accepts connections (or reject after `ms`). */
async function waitForPort(port, ms) {
  const end = Date.now() + ms;
  while (Date.now() < end) {
    const ok = await new Promise((resolve) => {
      const s = net.connect(port, '127.0.0.1', () => { s.end(); resolve(true); });
      s.once('error', () => resolve(false));
    });
    if (ok) return;
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`WebKitWebDriver did not listen on port ${port} within ${ms} ms`);
}

/** Installed in the page after each load: collects errors into window.__enginesErrors. */
function ERROR_HOOK() {
  if (window.__enginesErrors) return;
  const errors = [];
  window.__enginesErrors = errors;
  window.addEventListener('error', (ev) => {
    const el = ev.target;
    if (el && el !== window && el.tagName) {
      errors.push(`resource: <${el.tagName.toLowerCase()}> ${el.src || el.href || ''} failed`);
    } else {
      errors.push(`pageerror: ${ev.message}`);
    }
  }, true);
  window.addEventListener('unhandledrejection', (ev) => {
    errors.push(`unhandledrejection: ${ev.reason && ev.reason.message ? ev.reason.message : ev.reason}`);
  });
  const original = console.error;
  console.error = function (...args) {
    errors.push(`console: ${args.map(String).join(' ')}`);
    return original.apply(this, args);
  };
}

/** Start WebKitWebDriver and a MiniBrowser session; `onPid` receives the driver's pid. */
export async function launchWebKit({ onPid }) {
  if (!process.env.DISPLAY) {
    throw new Error('WebKitGTK needs a display: run the driver and this test inside one ' +
      '`xvfb-run -a` (scripts/engines.sh does)');
  }
  const port = await freePort();
  // Without compositing, a frame after a resize takes about 40 ms instead of 250-550 ms
  // under Xvfb (software GL); pages draw the same.
  const env = { ...process.env, WEBKIT_DISABLE_COMPOSITING_MODE: '1' };
  const driver = spawn(DRIVER, [`--port=${port}`], { stdio: ['ignore', 'ignore', 'pipe'], env });
  let driverLog = '';
  driver.stderr.on('data', (b) => { driverLog = (driverLog + b).slice(-4000); });
  if (onPid) onPid(driver.pid);
  const stopDriver = () => { if (driver.exitCode === null) driver.kill('SIGKILL'); };
  let d;
  try {
    await waitForPort(port, 10_000);
    d = await new Builder()
      .usingServer(`http://127.0.0.1:${port}`)
      .withCapabilities({
        browserName: 'MiniBrowser',
        'webkitgtk:browserOptions': { binary: MINIBROWSER, args: ['--automation'] },
      })
      .build();
  } catch (err) {
    stopDriver();
    throw new Error(`${err.message}\n${driverLog}`);
  }
  const caps = await d.getCapabilities();
  const version = `${caps.get('browserName')} (WebKitGTK) ${caps.get('browserVersion')}`;
  await d.manage().setTimeouts({ script: 120_000, pageLoad: 60_000 });
  // The window's height includes MiniBrowser's toolbar; its width is the viewport's.
  let chrome = { w: 0, h: 0 };

  const run = (fn, ...args) => d.executeScript(`return (${fn}).apply(null, arguments);`, ...args);
  const viewport = { w: 1280, h: 900 };
  let framed = false;

  /** Size the browser window so that its viewport is w × h (MiniBrowser's minimum aside). */
  async function sizeWindow(w, h) {
    await d.manage().window().setRect({ width: w + chrome.w, height: h + chrome.h });
    const inner = await run(() => ({ w: window.innerWidth, h: window.innerHeight }));
    if (inner.w !== w || inner.h !== h) {
      chrome = { w: chrome.w + w - inner.w, h: chrome.h + h - inner.h };
      await d.manage().window().setRect({ width: w + chrome.w, height: h + chrome.h });
    }
  }

  /** Open http(s) `url` in a frame of `viewport`'s size on a same-origin host page. */
  async function gotoFramed(url) {
    const host = new URL('/engines-frame-host-404', url).href;
    await d.switchTo().defaultContent();
    await d.get(host);
    // Wide enough for every frame size the suite asks for: resizing the window is slow.
    await sizeWindow(Math.max(viewport.w, WINDOW.w), Math.max(viewport.h, WINDOW.h));
    await run((src, w, h) => new Promise((resolve, reject) => {
      document.documentElement.style.overflow = 'hidden';
      document.body.replaceChildren();
      const f = document.createElement('iframe');
      f.id = 'engines-viewport';
      f.style.cssText = `position: fixed; left: 0; top: 0; border: 0; margin: 0; padding: 0; width: ${w}px; height: ${h}px;`;
      f.onload = () => resolve(true);
      f.onerror = () => reject(new Error(`frame ${src} did not load`));
      f.src = src;
      document.body.append(f);
    }), url, viewport.w, viewport.h);
    await d.switchTo().frame(await d.findElement(By.id('engines-viewport')));
    framed = true;
  }

  return {
    engine: 'webkit',
    version,
    async goto(url) {
      if (/^https?:/.test(url)) {
        await gotoFramed(url);
      } else {
        await d.switchTo().defaultContent();
        framed = false;
        await d.get(url);
        await sizeWindow(viewport.w, viewport.h);
      }
      await run(ERROR_HOOK);
    },
    async errors() {
      return (await run(() => window.__enginesErrors || [])).slice();
    },
    eval: run,
    async resize(width, height) {
      viewport.w = width;
      viewport.h = height;
      if (!framed) {
        await sizeWindow(width, height);
        return;
      }
      // From inside the frame (its element is same-origin); the window only grows.
      if (width > WINDOW.w || height > WINDOW.h) {
        await d.switchTo().defaultContent();
        await sizeWindow(Math.max(width, WINDOW.w), Math.max(height, WINDOW.h));
        await d.switchTo().frame(await d.findElement(By.id('engines-viewport')));
      }
      await run((w, h) => {
        window.frameElement.style.width = `${w}px`;
        window.frameElement.style.height = `${h}px`;
      }, width, height);
    },
    async click(selector) {
      await d.findElement(By.css(selector)).click();
    },
    async typeInto(selector, text) {
      // As a user replaces a field's text: the old text gone at once (as when it is all
      // selected), then typed over, then Enter. WebDriver's clear() would blur the emptied
      // field, and the page puts the value in force back into an empty field it leaves.
      const el = await d.findElement(By.css(selector));
      await d.executeScript("arguments[0].focus(); arguments[0].value = '';", el);
      await el.sendKeys(String(text), Key.ENTER);
    },
    async drag(points, stepMs) {
      const [first, ...rest] = points;
      const actions = d.actions({ async: true });
      actions.move({ x: Math.round(first.x), y: Math.round(first.y), origin: Origin.VIEWPORT }).press();
      for (const p of rest) {
        actions.move({ x: Math.round(p.x), y: Math.round(p.y), origin: Origin.VIEWPORT, duration: stepMs });
      }
      actions.release();
      await actions.perform();
    },
    async close() {
      try {
        await d.quit();
      } finally {
        stopDriver();
      }
    },
  };
}
