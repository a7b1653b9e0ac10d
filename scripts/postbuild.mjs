#!/usr/bin/env node
// Post-build step of Aeropad's static site, run after `trunk build --release` (by
// scripts/serve.sh and scripts/e2e.sh; by hand: `node scripts/postbuild.mjs [dist]`):
//
// 1. dist/aeropad-offline.html — the whole app in one HTML file that works when opened
//    from file:// with no other file beside it (see scripts/offline/bundle.mjs);
// 2. dist/sw.js — web/sw.js stamped with the build hash and the list of built files
//    (the service worker's precache; a new build gets a new cache name).
//
// Prints the offline file's size, raw and gzip.
import { readFile, writeFile, readdir, stat } from 'node:fs/promises';
import { createHash } from 'node:crypto';
import { gzipSync } from 'node:zlib';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { buildOfflineHtml } from './offline/bundle.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const dist = path.resolve(process.argv[2] || path.join(root, 'dist'));
const OFFLINE = 'aeropad-offline.html';

/** Every file under `dir`, as paths relative to it with `/` separators, sorted. */
async function listFiles(dir, prefix = '') {
  const out = [];
  for (const entry of await readdir(path.join(dir, prefix), { withFileTypes: true })) {
    const rel = prefix ? `${prefix}/${entry.name}` : entry.name;
    if (entry.isDirectory()) out.push(...await listFiles(dir, rel));
    else out.push(rel);
  }
  return out.sort();
}

/** dist/sw.js from the template: BUILD = hash of every precached file, FILES = them. */
async function stampServiceWorker(files) {
  const hash = createHash('sha256');
  for (const f of files) {
    hash.update(f);
    hash.update('\0');
    hash.update(await readFile(path.join(dist, f)));
  }
  const build = hash.digest('hex').slice(0, 16);
  const template = await readFile(path.join(root, 'web', 'sw.js'), 'utf8');
  const stamp = (text, from, to) => {
    if (!text.includes(from)) throw new Error(`web/sw.js: the line \`${from}\` is missing`);
    return text.replace(from, to);
  };
  let sw = stamp(template, 'const BUILD = null;', `const BUILD = ${JSON.stringify(build)};`);
  sw = stamp(sw, 'const FILES = [];', `const FILES = ${JSON.stringify(files)};`);
  await writeFile(path.join(dist, 'sw.js'), sw);
  return build;
}

async function main() {
  const indexPath = path.join(dist, 'index.html');
  if (!(await stat(indexPath).catch(() => null))) {
    throw new Error(`${indexPath} is missing: run \`trunk build --release\` first`);
  }
  const html = await buildOfflineHtml(dist);
  await writeFile(path.join(dist, OFFLINE), html);
  const raw = Buffer.byteLength(html);
  const gz = gzipSync(html, { level: 9 }).length;
  const kib = (n) => `${(n / 1024).toFixed(1)} KiB`;
  console.log(`[postbuild] dist/${OFFLINE}: ${raw} bytes (${kib(raw)}) raw, ${gz} bytes (${kib(gz)}) gzip`);

  const files = (await listFiles(dist)).filter((f) => f !== 'sw.js');
  const build = await stampServiceWorker(files);
  console.log(`[postbuild] dist/sw.js: build ${build}, ${files.length} files precached`);
}

main().catch((err) => {
  console.error(`postbuild: ${err.message}`);
  process.exit(1);
});
