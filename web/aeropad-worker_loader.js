// Aeropad's model and map workers start here (a module worker). The site has one wasm
// module for the page and its workers (the code both need, serde, the model,
// the lessons, is downloaded and compiled once): this loader imports the page's
// wasm-bindgen glue and instantiates the page's wasm, whose start function sees no
// `window` and serves the model (crates/worker/src/serve.rs).
//
// The hashed file names come in the query, `?js=…&wasm=…`, written by web/boot.js and
// crates/web/src/shell/worker/link.rs from the boot tag's data attributes. Only files next to this
// loader are accepted. A failure is thrown out of the module, so that the page sees the
// worker's `error` event and restarts or reports it.
const here = new URL(self.location.href);
const dir = new URL('./', here).href;

/** The URL of query parameter `key`: a `.ext` file in this loader's directory. */
function sibling(key, ext) {
  const value = here.searchParams.get(key);
  const url = value ? new URL(value, here) : null;
  const inside = url && url.href.startsWith(dir) && !url.pathname.slice(new URL(dir).pathname.length).includes('/');
  if (!inside || !url.pathname.endsWith(ext) || url.search || url.hash) {
    throw new Error(`aeropad-worker_loader.js: ?${key}= must name a ${ext} file beside the loader (got ${JSON.stringify(value)})`);
  }
  return url.href;
}

const glue = await import(sibling('js', '.js'));
await glue.default({ module_or_path: sibling('wasm', '.wasm') });
