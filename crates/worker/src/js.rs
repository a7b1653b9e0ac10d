//! The worker's entry: one incoming message, decoded, handled and its answer encoded
//! ([`crate::codec`]).

pub use crate::codec::{
    encode_answer, from_bytes, from_js, to_bytes, to_js, transferables, CodecError,
};
use crate::compute::{handle, Config};
use crate::protocol::{FromWorker, ToWorker, WorkerError};
use wasm_bindgen::JsValue;

/// The worker's answer to one incoming message (`None`: no answer is due, see
/// [`handle`]). An undecodable message is answered with [`FromWorker::Failed`]
/// (`id: None`).
pub fn answer(value: JsValue, config: Config, clock: &dyn Fn() -> f64) -> Option<FromWorker> {
    match from_js::<ToWorker>(value) {
        Ok(msg) => handle(&msg, config, clock),
        Err(e) => Some(FromWorker::Failed {
            id: None,
            error: WorkerError::protocol(format!("undecodable request: {e}")),
        }),
    }
}

/// [`answer`], encoded.
pub fn handle_js(value: JsValue, config: Config, clock: &dyn Fn() -> f64) -> Option<JsValue> {
    answer(value, config, clock).map(|a| encode_answer(&a))
}
