//! Entry point of the site's one wasm module (Trunk's `data-type="main"` link). In the
//! page it builds the page and starts the model worker, and a failure to start is shown
//! in the page, not only logged. In a worker (started from `aeropad-worker_loader.js`,
//! which instantiates this same module, so the code page and worker share is
//! downloaded once) it serves the model: [`aeropad_worker::serve::run`], and rehearses
//! the page's handling of its first answer there ([`aeropad_web::shell::worker::rehearsal`]).

#[cfg(target_arch = "wasm32")]
fn main() {
    if web_sys::window().is_none() {
        aeropad_worker::serve::run(aeropad_worker::serve::Rehearsals {
            after_ready: aeropad_web::shell::worker::rehearsal::after_ready,
            before_first_done: aeropad_web::shell::worker::rehearsal::before_first_done,
        });
        return;
    }
    if let Err(e) = aeropad_web::shell::app::start() {
        aeropad_web::shell::app::show_start_failure(&e);
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    eprintln!("aeropad-web is the site's wasm: build the site with `trunk build --release` and open it in a browser.");
    std::process::exit(2);
}
