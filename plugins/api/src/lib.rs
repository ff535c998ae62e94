//! The C ABI shared by the sphwave host and its plugins (boundary models, equations of state).
//!
//! Only plain data crosses this boundary: `#[repr(C)]` structs, pointers and lengths. The version
//! is checked before anything else is read; descriptors only ever grow by appending fields.
//! The descriptor and batch-call tables arrive with the solver (issue 3); this crate reserves the
//! shape so that plugin crates under `plugins/` depend on it and on nothing else.

/// ABI version; a plugin built against another version is refused before any other symbol is read.
pub const ABI_VERSION: u32 = 1;

/// Name of the symbol every plugin exports, returning its [`ABI_VERSION`].
pub const VERSION_SYMBOL: &[u8] = b"sphwave_plugin_abi_version\0";
