//! A scenario's `plugin NAME { ... }` block checked against its plugin, whether the scene uses
//! it or not: the keys against those the plugin declares, then the values by creating it (and
//! dropping it at once), so a typo is found at `check` time, not when a study switches to it.

use super::instance::{Instance, PluginEnv};
use super::library::open;
use super::search::{PluginSearch, Role};
use crate::scene::{PluginChoice, PluginSetting, SettingsVerdict};

/// What the plugin of `role` called `name` says of `settings`.
pub fn check_settings(
    search: &PluginSearch,
    role: Role,
    name: &str,
    settings: &[PluginSetting],
    env: &PluginEnv,
) -> SettingsVerdict {
    let library = match open(search, role, name) {
        Ok(l) => l,
        Err(e) => return SettingsVerdict::Refused(e.to_string()),
    };
    if let Some(accepted) = library.setting_keys() {
        if let Some(unknown) = settings.iter().find(|s| !accepted.contains(&s.key)) {
            return SettingsVerdict::UnknownKey { key: unknown.key.clone(), accepted };
        }
    }
    let choice = PluginChoice { name: name.to_string(), settings: settings.to_vec() };
    match Instance::create(library, &choice, env) {
        Ok(_) => SettingsVerdict::Accepted,
        // The plugin's own words, without the host's "`create`:" in front.
        Err(e) => SettingsVerdict::Refused(e.message.trim_start_matches("`create`: ").to_string()),
    }
}
