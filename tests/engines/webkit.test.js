// The cross-engine suite in WebKitGTK (the engine of Safari): Debian's WebKitWebDriver
// and MiniBrowser, driven by selenium-webdriver. Run inside one `xvfb-run -a` with the
// driver (scripts/engines.sh does): both need the display.
import { engineSuite } from './suite.js';
import { launchWebKit } from './drivers/webkit.js';

engineSuite({
  engine: 'webkit',
  title: 'WebKitGTK',
  launch: launchWebKit,
  extraSkips: [{
    name: 'console errors before the load event',
    reason: 'WebKitWebDriver 2.50 has neither a log endpoint nor WebDriver BiDi, and MiniBrowser '
      + 'under automation ignores --enable-write-console-messages-to-stdout: errors are collected '
      + 'by a hook installed after each load; before it only the start-up state (data-boot, '
      + '#boot-alert) is checked',
  }],
});
