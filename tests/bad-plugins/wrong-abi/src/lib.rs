//! Claims ABI version `ABI_VERSION + 1`; the host must refuse it before reading the descriptor.

/// The wrong version.
#[unsafe(no_mangle)]
pub extern "C" fn sphwave_plugin_abi_version() -> u32 {
    sphwave_plugin_api::ABI_VERSION + 1
}

/// Must never be called: panics across `extern "C"` abort the process, failing the test loudly.
#[unsafe(no_mangle)]
pub extern "C" fn sphwave_plugin_descriptor() -> *const sphwave_plugin_api::PluginDescriptor {
    panic!("the host read the descriptor of a plugin with the wrong ABI version")
}
