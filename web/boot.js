// Aeropad's boot module: starts the page's wasm. It replaces the inline script Trunk
// would inject, which the page's Content-Security-Policy (script-src 'self') forbids.
// Trunk.toml's pattern_script writes the hashed file names into this script tag.
const tag = document.querySelector('script[data-aeropad-js][data-aeropad-wasm]');

function fail(reason) {
  const status = document.getElementById('status');
  if (status) status.textContent = `The page could not start its WebAssembly: ${reason}`;
  console.error('aeropad: the page could not start', reason);
}

if (!tag) {
  fail('the boot tag with the file names is missing (build with `trunk build`)');
} else {
  try {
    const glue = await import(tag.dataset.aeropadJs);
    await glue.default({ module_or_path: tag.dataset.aeropadWasm });
  } catch (err) {
    fail(err && err.message ? err.message : String(err));
  }
}
