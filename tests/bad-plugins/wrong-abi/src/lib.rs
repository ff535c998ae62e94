//! Claims ABI version 99, which no sphwave reads (it reads the current version and version 1);
//! the host must refuse it before reading the descriptor.

/// The wrong version: far from any real one, so the test stays meaningful as versions are added.
#[unsafe(no_mangle)]
pub extern "C" fn sphwave_plugin_abi_version() -> u32 {
    99
}

/// Must never be called: panics across `extern "C"` abort the process, failing the test loudly.
#[unsafe(no_mangle)]
pub extern "C" fn sphwave_plugin_descriptor() -> *const sphwave_plugin_api::PluginDescriptor {
    panic!("the host read the descriptor of a plugin with the wrong ABI version")
}
