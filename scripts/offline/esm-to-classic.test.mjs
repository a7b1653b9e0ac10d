// Tests of the ES-module → classic-script rewrite (`node --test scripts/offline/`).
// The fixture has the shape of wasm-bindgen's `--target web` glue; the rewritten text
// is run in a fresh `vm` context (a classic script, no module loader) and must expose
// the same exports, in strict mode.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import vm from 'node:vm';
import { esmToClassic } from './esm-to-classic.mjs';

const GLUE = `let wasm;
export function add(a, b) { return a + b; }
export class Counter { constructor() { this.n = 0; } bump() { return ++this.n; } }
export const VERSION = '1';
function initSync(module) { wasm = module; return 'sync'; }
async function __wbg_init(module_or_path) {
    if (typeof module_or_path === 'undefined') {
        module_or_path = new URL('x_bg.wasm', import.meta.url);
    }
    wasm = module_or_path;
    return 'async';
}
function strictProbe() { return this === undefined; }
export { initSync, strictProbe as probe };
export default __wbg_init;
`;

function run(source, name) {
  const context = vm.createContext({ self: { location: { href: 'file:///x/y.html' } }, URL });
  vm.runInContext(source, context);
  return context[name];
}

test('the rewrite defines one global with every export, in strict mode', async () => {
  const glue = run(esmToClassic(GLUE, 'glue', 'fixture.js'), 'glue');
  assert.deepEqual(Object.keys(glue).sort(),
    ['Counter', 'VERSION', 'add', 'default', 'initSync', 'probe'].sort());
  assert.equal(glue.add(2, 3), 5);
  assert.equal(new glue.Counter().bump(), 1);
  assert.equal(glue.VERSION, '1');
  assert.equal(glue.initSync({}), 'sync');
  assert.equal(await glue.default(new Uint8Array(1)), 'async');
  // Called without a receiver: undefined in strict code (a module), the global otherwise.
  const probe = glue.probe;
  assert.equal(probe(), true);
  // The default wasm path still resolves (import.meta.url became self.location.href).
  assert.equal(await glue.default(), 'async');
});

test('the rewrite leaves no export, import or import.meta behind', () => {
  const out = esmToClassic(GLUE, 'glue', 'fixture.js');
  assert.doesNotMatch(out, /^\s*export\b/m);
  assert.doesNotMatch(out, /import\.meta/);
  assert.doesNotThrow(() => new vm.Script(out));
});

test('glue it cannot rewrite is refused with the file named', () => {
  assert.throws(() => esmToClassic(`import { f } from './snippets/a.js';\n${GLUE}`, 'g', 'snip.js'),
    /snip\.js: imports another module/);
  assert.throws(() => esmToClassic(`export * from './b.js';\n${GLUE}`, 'g', 're.js'),
    /re\.js: re-exports/);
  assert.throws(() => esmToClassic('export function f() {}\n', 'g', 'nodefault.js'),
    /nodefault\.js: no default export/);
  assert.throws(() => esmToClassic(`${GLUE}\nconst m = await import('./c.js');\n`, 'g', 'dyn.js'),
    /dyn\.js: uses import\.meta or import\(\)/);
});
