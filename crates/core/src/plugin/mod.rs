//! Host side of the plugin ABI: find plugin libraries by name, load them once, check their
//! version and descriptor, and call them in batches. The solver names no plugin; it asks for a
//! role and a name from the scene. See `docs/plugins.md`.

mod boundary;
mod catalog;
mod descriptor;
mod eos;
mod error;
mod instance;
mod library;
mod search;
mod settings_check;
mod v1;

pub use boundary::{BoundaryPlugin, BoundaryTraits};
pub use catalog::{plugin_env, HostCatalog};
pub use eos::EosPlugin;
pub use error::{PluginError, PluginErrorKind};
pub use instance::PluginEnv;
pub use search::{available, library_file_name, PluginSearch, Role, PLUGIN_PATH_VAR};
pub use settings_check::check_settings;
