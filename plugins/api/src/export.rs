//! What a plugin needs to export itself: the two entry symbols and its state behind an opaque
//! handle.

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn handles_round_trip() {
        let h = into_handle(41_u64);
        assert_eq!(unsafe { *handle_ref::<u64>(h).unwrap() }, 41);
        unsafe { destroy_handle::<u64>(h) };
        assert!(unsafe { handle_ref::<u64>(std::ptr::null()) }.is_err());
    }
}
