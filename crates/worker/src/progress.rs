//! A running job's progress, posted to the page from inside the worker.

/// Post a progress answer to the page from inside the worker (wasm32); elsewhere
/// (native tests of `crate::compute::handle`) progress is dropped.
pub fn post_progress(answer: crate::protocol::FromWorker) {
    #[cfg(target_arch = "wasm32")]
    {
        use wasm_bindgen::JsCast;
        let scope: web_sys::DedicatedWorkerGlobalScope = js_sys::global().unchecked_into();
        let encoded = crate::codec::encode_answer(&answer);
        let transfer = crate::codec::transferables(&encoded);
        if let Err(e) = scope.post_message_with_transfer(&encoded, &transfer) {
            web_sys::console::error_2(&"aeropad-worker: cannot post a job's progress".into(), &e);
        }
    }
    #[cfg(not(target_arch = "wasm32"))]
    let _ = answer;
}
