//! The one place core errors become JavaScript `Error`s, all prefixed `eigengait: `.

use std::fmt::Display;
use wasm_bindgen::JsValue;

/// The message a JavaScript caller sees.
pub(crate) fn message(e: impl Display) -> String {
    format!("eigengait: {e}")
}

/// Converts any error into a JavaScript `Error` (only callable where JavaScript is present).
pub(crate) fn js(e: impl Display) -> JsValue {
    js_sys::Error::new(&message(e)).into()
}

/// `Result` of a JavaScript-facing method.
pub(crate) type JsResult<T> = Result<T, JsValue>;
