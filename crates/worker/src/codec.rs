//! Protocol messages as bytes across the JS boundary: a message crosses as ONE
//! `Uint8Array`, the message's [postcard] bytes, whose buffer is transferred, not
//! copied. Postcard is compact and exact: every `f64` is its 8 bits, so ±∞ stiffness at
//! folds and NaN survive (unlike JSON), and decoding makes no call into JS. Used by the
//! worker, by the page (through the same functions) and by the wasm-bindgen tests.

use crate::protocol::{FromWorker, WorkerError};
use js_sys::Uint8Array;
use serde::de::DeserializeOwned;
use serde::Serialize;
use thiserror::Error;
use wasm_bindgen::{JsCast, JsValue};

/// A message that could not be encoded or decoded.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CodecError {
    /// What arrived is not a byte array (a message of another program, or a stale
    /// worker of a version before 12).
    #[error("a protocol message is a Uint8Array, not {0} (a worker of another version? reload the page)")]
    NotBytes(String),
    /// The bytes are not a message of this protocol version.
    #[error("protocol message: {0}")]
    Postcard(#[from] postcard::Error),
}

/// A message's bytes as a `Uint8Array`.
pub fn to_js<T: Serialize>(msg: &T) -> Result<JsValue, CodecError> {
    let bytes = to_bytes(msg)?;
    Ok(Uint8Array::from(&bytes[..]).into())
}

/// Read a message from the `Uint8Array` made by [`to_js`].
pub fn from_js<T: DeserializeOwned>(value: JsValue) -> Result<T, CodecError> {
    match value.dyn_into::<Uint8Array>() {
        Ok(array) => from_bytes(&array.to_vec()),
        Err(other) => Err(CodecError::NotBytes(
            other.js_typeof().as_string().unwrap_or_default(),
        )),
    }
}

/// A message's bytes (what [`to_js`] puts in its `Uint8Array`).
pub fn to_bytes<T: Serialize>(msg: &T) -> Result<Vec<u8>, CodecError> {
    Ok(postcard::to_allocvec(msg)?)
}

/// Read a message from the bytes made by [`to_bytes`]; bytes left over are an error.
pub fn from_bytes<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, CodecError> {
    let (msg, rest) = postcard::take_from_bytes(bytes)?;
    if rest.is_empty() {
        Ok(msg)
    } else {
        Err(CodecError::Postcard(
            postcard::Error::DeserializeBadEncoding,
        ))
    }
}

/// Encode an answer; if that fails (a bug), a [`FromWorker::Failed`] saying so, or at
/// worst a plain string the page reports as unreadable.
pub fn encode_answer(answer: &FromWorker) -> JsValue {
    to_js(answer).unwrap_or_else(|e| {
        // Every protocol type serialises; reaching this is a bug worth a readable message.
        let fallback = FromWorker::Failed {
            id: None,
            error: WorkerError::protocol(format!("could not encode the answer: {e}")),
        };
        to_js(&fallback)
            .unwrap_or_else(|_| JsValue::from_str("aeropad-worker: could not encode the answer"))
    })
}

/// `postMessage`'s transfer list for an encoded message: the buffer of its
/// `Uint8Array` (a fresh `ArrayBuffer` of its own, so the receiver gets it without a
/// structured-clone copy). Empty for anything else.
pub fn transferables(message: &JsValue) -> js_sys::Array {
    let list = js_sys::Array::new();
    if let Some(bytes) = message.dyn_ref::<Uint8Array>() {
        list.push(&bytes.buffer());
    }
    list
}
