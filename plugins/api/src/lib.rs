//! The C ABI shared by the sphwave host and its plugins (boundary models, equations of state).
//!
//! Only plain data crosses this boundary: `#[repr(C)]` structs, pointers and lengths, `extern "C"`
//! functions. Nothing here is a Rust trait object or a Rust-owned collection. The same ABI is
//! described for C by `include/sphwave_plugin.h`, generated from this crate by cbindgen.
//!
//! # Rules of the ABI
//! - **Version first.** Every plugin exports [`VERSION_SYMBOL`] (`sphwave_plugin_abi_version`,
//!   returning [`ABI_VERSION`]) and [`DESCRIPTOR_SYMBOL`] (`sphwave_plugin_descriptor`, returning
//!   `*const PluginDescriptor`). The host calls the version function before it reads any other
//!   symbol. It reads version 2 (this crate) and version 1 (frozen in [`v1`]) and refuses any
//!   other.
//! - **Size first.** Every struct that may grow starts with its size as its writer built it
//!   (`size: u32`); the descriptor with a fixed 8-byte header, `abi_version` then `size`, the same
//!   in every version. [`StrRef`] and [`ErrorBuf`] are frozen value types and carry no size.
//! - **Append only, whole fields.** A growable struct only ever grows by appending fields at the
//!   end; no field is removed, reordered or retyped without bumping [`ABI_VERSION`]. A reader
//!   copies only the whole fields that lie within the writer's `size` ([`read_whole_fields`]);
//!   a field beyond it, or cut by it, keeps the reader's "absent" value. `layout.rs` pins every
//!   offset at compile time.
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
//! `docs/plugins.md` in the sphwave repository walks through writing a plugin out of tree, in
//! Rust or in C.

mod abi;
mod append_only;
mod codes;
mod export;
mod ghost;
mod guard;
mod layout;
mod macros;
mod plugin;
mod settings;
mod str_ref;
pub mod v1;

pub use abi::*;
#[doc(hidden)]
pub use append_only::{check_field_ends, field_size};
pub use append_only::{read_whole_fields, whole_fields_len, write_whole_fields, AppendOnly};
pub use codes::*;
pub use export::{destroy_handle, handle_ref, into_handle};
pub use ghost::GhostView;
pub use guard::{guard, input, output, ErrorBuf, Failure, ERROR_CAPACITY};
pub use plugin::{
    boundary_create, boundary_layout, boundary_wall_acceleration, boundary_wall_density, eos_create, eos_pressure,
    plugin_destroy, BoundaryModel, EquationOfState,
};
pub use settings::{create, SettingValue, Settings};
pub use str_ref::StrRef;

/// Name of the symbol every plugin exports, returning its [`ABI_VERSION`].
pub const VERSION_SYMBOL: &[u8] = b"sphwave_plugin_abi_version\0";

/// Name of the symbol every plugin exports, returning `*const PluginDescriptor` (static data).
pub const DESCRIPTOR_SYMBOL: &[u8] = b"sphwave_plugin_descriptor\0";
