//! What the scene layer needs to know about plugins, asked through a trait so that the scene
//! never loads a library itself: which names exist for each role, and the particle layout and
//! settings check of the chosen ones. `plugin::HostCatalog` answers from the plugin files.

use super::model::{BoundaryLayout, PluginSetting, Scene};

/// The two plugin slots of a scene.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PluginRole {
    Boundary,
    Eos,
}

impl PluginRole {
    pub fn describe(self) -> &'static str {
        match self {
            PluginRole::Boundary => "boundary model",
            PluginRole::Eos => "equation of state",
        }
    }
}

/// What a plugin says of the settings of its `plugin NAME { ... }` block.
#[derive(Debug, Clone, PartialEq)]
pub enum SettingsVerdict {
    Accepted,
    /// A key the plugin does not take; `accepted` lists the keys it does.
    UnknownKey {
        key: String,
        accepted: Vec<String>,
    },
    /// The plugin refused the settings (a value out of range, a key it does not take when it
    /// does not list its keys); its own words.
    Refused(String),
}

/// The plugins a scene may pick from.
pub trait PluginCatalog {
    /// Names of the plugins of `role` that can be loaded (without loading them).
    fn names(&self, role: PluginRole) -> Vec<String>;
    /// The particle layout the scene's boundary model asks for, checking its settings.
    fn boundary_layout(&self, scene: &Scene) -> Result<BoundaryLayout, String>;
    /// Check the settings of the scene's equation of state.
    fn check_eos(&self, scene: &Scene) -> Result<(), String>;
    /// Check the settings of a `plugin` block against the plugin of `role` called `name`, as
    /// `scene` would create it, whether the scene uses it or not.
    fn check_settings(
        &self,
        role: PluginRole,
        name: &str,
        settings: &[PluginSetting],
        scene: &Scene,
    ) -> SettingsVerdict;
}
