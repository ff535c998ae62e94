//! What a plugin needs to export itself: the two entry symbols, its state behind an opaque handle,
//! and the append-only read of a struct whose writer may be older or newer than the reader.

use std::ffi::c_void;
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::guard::Failure;

/// Exports the two entry symbols of a plugin: `sphwave_plugin_abi_version` (returning
/// [`ABI_VERSION`](crate::ABI_VERSION)) and `sphwave_plugin_descriptor` (returning a pointer to
/// the given `static` [`PluginDescriptor`](crate::PluginDescriptor)).
///
/// ```ignore
/// static DESCRIPTOR: PluginDescriptor = PluginDescriptor { role: ROLE_EOS, ..PluginDescriptor::EMPTY };
/// sphwave_plugin_api::export_plugin!(DESCRIPTOR);
/// ```
#[macro_export]
macro_rules! export_plugin {
    ($descriptor:path) => {
        /// The ABI version this plugin was built with.
        #[unsafe(no_mangle)]
        pub extern "C" fn sphwave_plugin_abi_version() -> u32 {
            $crate::ABI_VERSION
        }

        /// This plugin's static descriptor.
        #[unsafe(no_mangle)]
        pub extern "C" fn sphwave_plugin_descriptor() -> *const $crate::PluginDescriptor {
            &$descriptor
        }
    };
}

/// Moves `state` to the heap and returns it as the opaque handle that `create` hands out.
pub fn into_handle<T: Send + Sync + 'static>(state: T) -> *mut c_void {
    Box::into_raw(Box::new(state)).cast()
}

/// The state behind a handle made by [`into_handle`], or a failure for a null handle.
///
/// # Safety
/// `handle` is null or came from `into_handle::<T>` and has not been destroyed.
pub unsafe fn handle_ref<'a, T>(handle: *const c_void) -> Result<&'a T, Failure> {
    // SAFETY: the caller vouches that a non-null handle points to a live `T`.
    unsafe { handle.cast::<T>().as_ref() }.ok_or_else(|| Failure::failed("null plugin handle"))
}

/// Drops the state behind a handle made by [`into_handle`]; a panic in its `Drop` is swallowed
/// so that it never unwinds into the host. A null handle is ignored.
///
/// # Safety
/// `handle` is null or came from `into_handle::<T>`, and is not used again.
pub unsafe fn destroy_handle<T>(handle: *mut c_void) {
    if handle.is_null() {
        return;
    }
    // SAFETY: the caller vouches that the handle is a live `Box<T>` used for the last time.
    let state = unsafe { Box::from_raw(handle.cast::<T>()) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(state)));
}

/// Copies the first `declared_size` bytes of `*src` over `into` (at most `size_of::<T>()`): the
/// append-only rule. Fields the writer did not know keep `into`'s values ("absent").
///
/// # Safety
/// `src` points to at least `min(declared_size, size_of::<T>())` readable bytes, and `T` is a
/// `#[repr(C)]` struct for which any prefix copied over a valid value is still valid (plain
/// numbers, raw pointers, `Option<fn>`).
pub unsafe fn read_prefix<T: Copy>(src: *const T, declared_size: usize, into: &mut T) {
    let n = declared_size.min(std::mem::size_of::<T>());
    // SAFETY: the caller vouches for `n` readable bytes; `into` is a valid, distinct `T`.
    unsafe { std::ptr::copy_nonoverlapping(src.cast::<u8>(), (into as *mut T).cast::<u8>(), n) };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Environment;

    #[test]
    fn a_shorter_struct_leaves_later_fields_absent() {
        let written = Environment { density: 1000.0, sound_speed: 24.0, ..Environment::EMPTY };
        let mut read = Environment::EMPTY;
        let up_to_density = std::mem::offset_of!(Environment, sound_speed);
        unsafe { read_prefix(&written, up_to_density, &mut read) };
        assert_eq!(read.density, 1000.0);
        assert!(read.sound_speed.is_nan());
    }

    #[test]
    fn handles_round_trip() {
        let h = into_handle(41_u64);
        assert_eq!(unsafe { *handle_ref::<u64>(h).unwrap() }, 41);
        unsafe { destroy_handle::<u64>(h) };
        assert!(unsafe { handle_ref::<u64>(std::ptr::null()) }.is_err());
    }
}
