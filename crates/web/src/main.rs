//! Entry point of the page's wasm (Trunk's `data-type="main"` link): builds the page
//! and starts the model worker; a failure to start is shown in the page, not only logged.

#[cfg(target_arch = "wasm32")]
fn main() {
    if let Err(e) = aeropad_web::app::start() {
        aeropad_web::dom::log_error("the page could not start", &e);
        // Best effort: say so where the status line is.
        if let Some(el) = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id("status"))
        {
            let what = e.as_string().unwrap_or_else(|| format!("{e:?}"));
            el.set_text_content(Some(&format!("The page could not start: {what}")));
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    eprintln!("aeropad-web is the page's wasm: build the site with `trunk build --release` and open it in a browser.");
    std::process::exit(2);
}
