// Rewrites wasm-bindgen's `--target web` glue (an ES module) into a classic script that
// defines one global object: `var NAME = { default: __wbg_init, initSync, ...exports }`.
//
// The glue is a flat module: no imports (unless the crate has JS snippets), top-level
// `export function|class|const|let`, `export { a, b as c }` and `export default x`, and
// `import.meta.url` only to find the default wasm path (never used here: the wasm bytes
// are passed in). Anything else is refused with an error naming the file, so a new
// wasm-bindgen version that changes the glue fails the build instead of the page.
// Strict mode is kept ('use strict' inside the wrapper), as modules are strict.

const DECL = /^export\s+(?:async\s+)?(function\*?|class|const|let|var)\s+([A-Za-z_$][\w$]*)/gm;
const LIST = /^export\s*\{([^}]*)\}\s*;?[ \t]*$/gm;
const DEFAULT = /^export\s+default\s+([A-Za-z_$][\w$]*)\s*;?[ \t]*$/gm;

/** The classic-script text of `source` (glue of `file`), defining global `name`. */
export function esmToClassic(source, name, file) {
  if (/^\s*import\s*(?:[\w*{]|["'])/m.test(source)) {
    throw new Error(`${file}: imports another module (JS snippets?): cannot inline it`);
  }
  if (/^\s*export\s*\*/m.test(source)) {
    throw new Error(`${file}: re-exports a module: cannot inline it`);
  }
  const exported = [];
  let body = source.replace(DECL, (m, kind, id) => {
    exported.push([id, id]);
    return m.replace(/^export\s+/, '');
  });
  body = body.replace(LIST, (_m, list) => {
    for (const item of list.split(',').map((s) => s.trim()).filter(Boolean)) {
      const [local, as] = item.split(/\s+as\s+/).map((s) => s.trim());
      exported.push([as || local, local]);
    }
    return '';
  });
  body = body.replace(DEFAULT, (_m, id) => {
    exported.push(['default', id]);
    return '';
  });
  if (/^\s*export\b/m.test(body)) {
    const line = body.split('\n').find((l) => /^\s*export\b/.test(l));
    throw new Error(`${file}: an export form this rewrite does not know: ${line.trim()}`);
  }
  if (!exported.some(([as]) => as === 'default')) {
    throw new Error(`${file}: no default export (wasm-bindgen's init): not --target web glue?`);
  }
  // Only the default wasm path uses it; any valid base URL does.
  body = body.replace(/\bimport\.meta\.url\b/g, 'self.location.href');
  if (/\bimport\s*[.(]/.test(body)) {
    throw new Error(`${file}: uses import.meta or import(): cannot run as a classic script`);
  }
  const fields = exported.map(([as, local]) => `  ${JSON.stringify(as)}: ${local},`).join('\n');
  return `var ${name} = (function () {\n'use strict';\n${body}\nreturn {\n${fields}\n};\n})();\n`;
}
