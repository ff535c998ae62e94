//! The C ABI shared by the sphwave host and its plugins (boundary models, equations of state).
//!
//! Only plain data crosses this boundary: `#[repr(C)]` structs, pointers and lengths, `extern "C"`
//! functions. Nothing here is a Rust trait object or a Rust-owned collection.
//!
//! # Rules of the ABI
//! - **Version first.** Every plugin exports [`VERSION_SYMBOL`] (`sphwave_plugin_abi_version`,
//!   returning [`ABI_VERSION`]) and [`DESCRIPTOR_SYMBOL`] (`sphwave_plugin_descriptor`, returning
//!   `*const PluginDescriptor`). The host calls the version function before it reads any other
//!   symbol and refuses a plugin built against another version.
//! - **Append only.** [`PluginDescriptor`] and [`Environment`] start with their own size as built
//!   (`size`). They only ever grow by appending fields at the end; no field is ever removed,
//!   reordered or retyped without bumping [`ABI_VERSION`]. A reader checks `size` before it reads
//!   a field added later and treats a field beyond `size` as absent ([`read_prefix`] does this).
//! - **Batches.** Every call processes a whole array or a chunk of one, never one particle pair.
//! - **Threads.** Plugin state is immutable after `create`. The host calls a plugin's batch
//!   functions concurrently from its own threads on disjoint chunks; a plugin never starts threads.
//! - **No unwinding.** No panic crosses `extern "C"`: every exported function wraps its body in
//!   [`guard`], which turns a panic into [`STATUS_PANICKED`] and a message in the [`ErrorBuf`].
//! - **Errors.** Functions return an `i32` status ([`STATUS_OK`] = 0) and write a message into the
//!   caller's [`ErrorBuf`].
//! - **Never unloaded.** A library, once loaded by the host, stays loaded until the process exits.
//!
//! A plugin declares itself from plain Rust: implement [`EquationOfState`] or [`BoundaryModel`]
//! for its state and call [`eos_plugin!`] or [`boundary_plugin!`] once; the macro writes every
//! `extern "C"` function, the descriptor and the entry symbols.
//!
//! `docs/plugins.md` in the sphwave repository walks through writing a plugin out of tree.

mod abi;
mod export;
mod guard;
mod macros;
mod plugin;
mod settings;

pub use abi::*;
pub use export::{destroy_handle, handle_ref, into_handle, read_prefix};
pub use guard::{guard, input, output, ErrorBuf, Failure, ERROR_CAPACITY};
pub use plugin::{
    boundary_create, boundary_layout, boundary_wall_acceleration, eos_create, eos_pressure, plugin_destroy,
    BoundaryModel, EquationOfState,
};
pub use settings::{create, SettingValue, Settings};

/// ABI version; a plugin built against another version is refused before any other symbol is read.
pub const ABI_VERSION: u32 = 1;

/// Name of the symbol every plugin exports, returning its [`ABI_VERSION`].
pub const VERSION_SYMBOL: &[u8] = b"sphwave_plugin_abi_version\0";

/// Name of the symbol every plugin exports, returning `*const PluginDescriptor` (static data).
pub const DESCRIPTOR_SYMBOL: &[u8] = b"sphwave_plugin_descriptor\0";

/// Status: the call succeeded.
pub const STATUS_OK: i32 = 0;
/// Status: the call failed; the error buffer says why.
pub const STATUS_FAILED: i32 = 1;
/// Status: the settings given to `create` are unusable; the error buffer says why.
pub const STATUS_BAD_SETTINGS: i32 = 2;
/// Status: the plugin panicked; the error buffer holds the panic message.
pub const STATUS_PANICKED: i32 = 3;

/// Role code of a boundary model in [`PluginDescriptor::role`].
pub const ROLE_BOUNDARY: u32 = 1;
/// Role code of an equation of state in [`PluginDescriptor::role`].
pub const ROLE_EOS: u32 = 2;
