//! Exports the version symbol but not `sphwave_plugin_descriptor`.

/// The right version.
#[unsafe(no_mangle)]
pub extern "C" fn sphwave_plugin_abi_version() -> u32 {
    sphwave_plugin_api::ABI_VERSION
}
