//! The status, role and setting-kind codes: plain numbers that mean the same in every ABI
//! version, so that both generated headers (`include/sphwave_plugin.h` and the frozen
//! `include/sphwave_plugin_v1.h`) take them from this one file.

/// Status: the call succeeded.
pub const STATUS_OK: i32 = 0;
/// Status: the call failed; the error buffer says why.
pub const STATUS_FAILED: i32 = 1;
/// Status: the settings given to `create` are unusable; the error buffer says why.
pub const STATUS_BAD_SETTINGS: i32 = 2;
/// Status: the plugin panicked; the error buffer holds the panic message.
pub const STATUS_PANICKED: i32 = 3;

/// Role code of a boundary model in the descriptor's `role`.
pub const ROLE_BOUNDARY: u32 = 1;
/// Role code of an equation of state in the descriptor's `role`.
pub const ROLE_EOS: u32 = 2;

/// `Setting::kind` of a numeric setting: read `number`.
pub const SETTING_NUMBER: u32 = 0;
/// `Setting::kind` of a word setting: read `word`.
pub const SETTING_WORD: u32 = 1;
