// What the browser tests share about this machine: Debian's Chromium flags (no GPU, no
// background traffic) and free ports on 127.0.0.1 for the servers and drivers they start.
import net from 'node:net';

/** The flags Debian's Chromium runs with in every browser test (Playwright and puppeteer). */
export const CHROMIUM_ARGS = [
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

/** A free TCP port on 127.0.0.1. */
export function freePort() {
  return new Promise((resolve, reject) => {
    const srv = net.createServer();
    srv.once('error', reject);
    srv.listen(0, '127.0.0.1', () => {
      const { port } = srv.address();
      srv.close(() => resolve(port));
    });
  });
}
