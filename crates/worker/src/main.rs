//! The Aeropad model worker (built by Trunk's `data-type="worker"` link and started by
//! the page as a module worker): announces [`FromWorker::Ready`], then answers every
//! message with [`aeropad_worker::js::handle_js`].

#[cfg(target_arch = "wasm32")]
fn main() {
    use aeropad_worker::js::{handle_js, to_js};
    use aeropad_worker::protocol::{FromWorker, PROTOCOL_VERSION};
    use wasm_bindgen::prelude::*;
    use web_sys::{DedicatedWorkerGlobalScope, MessageEvent};

    console_error_panic_hook::set_once();
    let scope: DedicatedWorkerGlobalScope = js_sys::global().unchecked_into();
    let perf = scope.performance();
    let clock = move || perf.as_ref().map_or_else(js_sys::Date::now, |p| p.now());
    let reply_scope = scope.clone();
    let on_message = Closure::<dyn FnMut(MessageEvent)>::new(move |ev: MessageEvent| {
        let answer = handle_js(ev.data(), &clock);
        if let Err(e) = reply_scope.post_message(&answer) {
            web_sys::console::error_2(&"aeropad-worker: postMessage failed".into(), &e);
        }
    });
    scope.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
    // The handler lives as long as the worker.
    on_message.forget();
    let ready = FromWorker::Ready {
        protocol: PROTOCOL_VERSION,
    };
    match to_js(&ready) {
        Ok(v) => {
            if let Err(e) = scope.post_message(&v) {
                web_sys::console::error_2(&"aeropad-worker: cannot announce readiness".into(), &e);
            }
        }
        Err(e) => web_sys::console::error_1(&format!("aeropad-worker: {e}").into()),
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    eprintln!("aeropad-worker is a web worker: build the site with `trunk build --release` and open it in a browser.");
    std::process::exit(2);
}
