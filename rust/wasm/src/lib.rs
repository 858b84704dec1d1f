//! WebAssembly facade over `eigengait-core`: one long-lived handle, batched calls, typed arrays.
