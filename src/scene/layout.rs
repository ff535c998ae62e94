//! What the scene layer needs to know about plugins, asked through a trait so that the scene
//! never loads a library itself: which names exist for each role, and the particle layout and
//! settings check of the chosen ones. `plugin::HostCatalog` answers from the plugin files.

use super::model::{BoundaryLayout, PluginChoice, Scene};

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

/// The plugins a scene may pick from.
pub trait PluginCatalog {
    /// Names of the plugins of `role` that can be loaded (without loading them).
    fn names(&self, role: PluginRole) -> Vec<String>;
    /// The particle layout the scene's boundary model asks for, checking its settings.
    fn boundary_layout(&self, scene: &Scene) -> Result<BoundaryLayout, String>;
    /// Check the settings of the scene's equation of state.
    fn check_eos(&self, scene: &Scene) -> Result<(), String>;
    /// Check that `model` makes images across a symmetry plane, and its settings.
    fn check_images(&self, scene: &Scene, model: &PluginChoice) -> Result<(), String>;
}
