//! Reading a measurement file in the page: the chosen or dropped `File`'s bytes
//! (`Blob.arrayBuffer()`), handed to the core as [`FitMsg::File`]; a file larger than
//! [`MAX_BYTES`] is not read at all. Nothing is sent anywhere: the bytes stay in the page
//! (and its fit worker).

use crate::core::fit::FitMsg;
use crate::core::msg::Msg;
use crate::shell::send::Sender;
use aeropad_fit::MAX_BYTES;
use js_sys::Uint8Array;
use wasm_bindgen::prelude::*;
use web_sys::File;

/// Read `file` and send what came of it.
pub fn read(file: &File, d: &Sender) {
    let name = file.name();
    let size = file.size();
    if size > MAX_BYTES as f64 {
        d.send(Msg::Fit(FitMsg::FileTooLarge {
            name,
            size: size as u64,
        }));
        return;
    }
    let (d1, d2, name1, name2) = (d.clone(), d.clone(), name.clone(), name);
    let ok = Closure::once(move |buffer: JsValue| {
        let bytes = Uint8Array::new(&buffer).to_vec();
        d1.send(Msg::Fit(FitMsg::File { name: name1, bytes }));
    });
    let failed = Closure::once(move |e: JsValue| {
        let why = e
            .as_string()
            .or_else(|| {
                js_sys::Reflect::get(&e, &"message".into())
                    .ok()
                    .and_then(|m| m.as_string())
            })
            .unwrap_or_else(|| "the browser could not read it".into());
        d2.send(Msg::Fit(FitMsg::FileUnreadable { name: name2, why }));
    });
    let _ = file.array_buffer().then2(&ok, &failed);
    // Each runs at most once, when the promise settles.
    ok.forget();
    failed.forget();
}
