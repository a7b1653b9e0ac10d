//! The test harness's hook into the page: an object `window.__aeropadTest` that a test
//! defines before the page loads (Playwright's `addInitScript`). No link can create it:
//! with the page's Content-Security-Policy only the page's own scripts run.
//!
//! Read once at start, with serde-wasm-bindgen (a JS object into [`HookOptions`]):
//! `workerTimeoutMs` (number, 100 … 600000) replaces the answer timeout of
//! [`crate::core::worker::schedule::ANSWER_TIMEOUT_MS`]; `faults: true` starts the worker under the
//! name that makes it honour [`aeropad_worker::protocol::Fault`]s and puts
//! `panicWorker()` and `hangWorker(ms)` on the object. An object that does not read as
//! these options (a field of another type) is taken as no options: the defaults.

use crate::core::worker::schedule::ANSWER_TIMEOUT_MS;
use crate::shell::dom::JsResult;
use js_sys::{Object, Reflect};
use serde::Deserialize;
use wasm_bindgen::{JsCast, JsValue};

/// Name of the hook object on `window`.
pub const HOOK_NAME: &str = "__aeropadTest";

/// Shortest and longest answer timeout the hook may set \[ms\].
pub const TIMEOUT_RANGE_MS: (f64, f64) = (100.0, 600_000.0);

/// The options a test writes on the hook object; other properties are ignored.
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct HookOptions {
    /// `faults`: honour test faults.
    #[serde(default)]
    pub faults: bool,
    /// `workerTimeoutMs`: the answer timeout \[ms\].
    #[serde(default)]
    pub worker_timeout_ms: Option<f64>,
}

/// What the hook asked for (defaults when there is no hook).
#[derive(Debug, Clone)]
pub struct TestHook {
    /// The hook object, if there is one.
    object: Option<Object>,
    /// Enable the test faults.
    pub faults: bool,
    /// Answer timeout of the worker \[ms\].
    pub answer_timeout_ms: f64,
}

impl TestHook {
    /// Read `window.__aeropadTest` (anything but an object is ignored).
    pub fn read(window: &web_sys::Window) -> Self {
        let object = Reflect::get(window, &JsValue::from_str(HOOK_NAME))
            .ok()
            .filter(|v| v.is_object())
            .map(|v| v.unchecked_into::<Object>());
        let options: HookOptions = object
            .as_ref()
            .and_then(|o| serde_wasm_bindgen::from_value(o.clone().into()).ok())
            .unwrap_or_default();
        TestHook {
            object,
            faults: options.faults,
            answer_timeout_ms: timeout_ms(options.worker_timeout_ms),
        }
    }

    /// Put a function on the hook object (nothing happens without one).
    pub fn define(&self, name: &str, f: &JsValue) -> JsResult<()> {
        if let Some(o) = &self.object {
            Reflect::set(o, &JsValue::from_str(name), f)?;
        }
        Ok(())
    }
}

/// The answer timeout for a requested value: inside [`TIMEOUT_RANGE_MS`], else the default.
pub fn timeout_ms(requested: Option<f64>) -> f64 {
    match requested {
        Some(ms) if (TIMEOUT_RANGE_MS.0..=TIMEOUT_RANGE_MS.1).contains(&ms) => ms,
        _ => ANSWER_TIMEOUT_MS,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_sane_timeouts_are_taken() {
        assert_eq!(timeout_ms(None), ANSWER_TIMEOUT_MS);
        assert_eq!(timeout_ms(Some(1500.0)), 1500.0);
        for bad in [f64::NAN, 0.0, 99.0, -5.0, 1e9, f64::INFINITY] {
            assert_eq!(timeout_ms(Some(bad)), ANSWER_TIMEOUT_MS, "{bad}");
        }
    }
}
