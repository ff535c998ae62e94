//! Equation-of-state plugins: density to pressure, a batch at a time.

use super::descriptor::Function;
use super::error::{check_finite, PluginError, PluginErrorKind};
use super::instance::{Instance, PluginEnv};
use super::library::open;
use super::search::{PluginSearch, Role};
use crate::scene::PluginChoice;

/// A loaded and created equation of state. Callable from many threads at once on disjoint chunks.
#[derive(Debug)]
pub struct EosPlugin {
    instance: Instance,
}

impl EosPlugin {
    /// Finds the plugin `choice.name`, checks it and creates it with `choice`'s settings.
    pub fn load(search: &PluginSearch, choice: &PluginChoice, env: &PluginEnv) -> Result<Self, PluginError> {
        let library = open(search, Role::Eos, &choice.name)?;
        if !library.descriptor.has(Function::Pressure) {
            return Err(PluginError::new(
                &choice.name,
                PluginErrorKind::MissingSymbol,
                "the descriptor has no `pressure` function",
            ));
        }
        Ok(EosPlugin { instance: Instance::create(library, choice, env)? })
    }

    /// The plugin's name.
    pub fn name(&self) -> &str {
        self.instance.name()
    }

    /// The library file it was loaded from.
    pub fn path(&self) -> &std::path::Path {
        self.instance.path()
    }

    /// Pressures [Pa] for `density` [kg/m³], one call for the whole slice; fails on any
    /// non-finite output, naming the first bad index. Panics if the lengths differ.
    pub fn pressure(&self, density: &[f64], pressure: &mut [f64]) -> Result<(), PluginError> {
        assert_eq!(density.len(), pressure.len(), "density and pressure batches differ in length");
        // SAFETY: the handle is live and the lengths match.
        self.instance.call("pressure", |d, handle, err| unsafe { d.pressure(handle, density, pressure, err) })?;
        check_finite(self.name(), "pressure", pressure).map_err(|mut e| {
            if let Some(i) = pressure.iter().position(|p| !p.is_finite()) {
                e.message.push_str(&format!(" for density {}", density[i]));
            }
            e
        })
    }
}
