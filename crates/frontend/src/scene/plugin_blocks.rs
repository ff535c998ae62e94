//! The scene's `plugin NAME { ... }` blocks: gathered once each, handed to the plugins the scene
//! picks, and every one checked against its plugin whether the scene uses it or not, so that a
//! typo in a block kept for a one-word switch (`--set boundary=dynamic`) is found by `check`,
//! at the block's own line.

use super::context::Cx;
use super::entities::plugin::{lower_plugin_block, PluginBlock};
use crate::scenario::syntax::{Document, Item};
use crate::scenario::{did_you_mean, Diagnostic, DiagnosticKind, Span};
use crate::scene::{PluginCatalog, PluginRole, SettingsVerdict};
use crate::scene::{PluginChoice, Scene};

/// The plugin names of each role that can be loaded.
pub(super) struct KnownPlugins {
    pub boundary: Vec<String>,
    pub eos: Vec<String>,
}

impl KnownPlugins {
    pub fn of(catalog: &dyn PluginCatalog) -> Self {
        KnownPlugins { boundary: catalog.names(PluginRole::Boundary), eos: catalog.names(PluginRole::Eos) }
    }

    fn names(&self, role: PluginRole) -> &[String] {
        match role {
            PluginRole::Boundary => &self.boundary,
            PluginRole::Eos => &self.eos,
        }
    }

    /// The roles that have a plugin called `name`.
    fn roles_of(&self, name: &str) -> Vec<PluginRole> {
        [PluginRole::Boundary, PluginRole::Eos]
            .into_iter()
            .filter(|r| self.names(*r).iter().any(|n| n == name))
            .collect()
    }

    fn all(&self) -> Vec<&str> {
        self.boundary.iter().chain(&self.eos).map(String::as_str).collect()
    }
}

/// Every `plugin` block, the second block for one name refused. A block whose name no plugin
/// has is an error: it is a typo or a plugin that is not installed, and either way its
/// settings cannot be checked.
pub(super) fn gather(cx: &mut Cx, doc: &Document, known: &KnownPlugins) -> Vec<PluginBlock> {
    let mut out: Vec<PluginBlock> = Vec::new();
    for item in &doc.items {
        let Item::Entity(e) = item else { continue };
        if e.keyword.text != "plugin" {
            continue;
        }
        let Some(block) = lower_plugin_block(cx, e) else { continue };
        if let Some(first) = out.iter().find(|b| b.name == block.name) {
            cx.diags.push(
                Diagnostic::error(
                    DiagnosticKind::DuplicateName,
                    block.span,
                    format!("plugin `{}` has two settings blocks", block.name),
                )
                .with_label(first.span, "the first"),
            );
            continue;
        }
        if known.roles_of(&block.name).is_empty() {
            let all = known.all();
            let hint = did_you_mean(&block.name, all.iter().copied())
                .unwrap_or_else(|| format!("installed plugins: {}", all.join(", ")));
            cx.diags.push(
                Diagnostic::error(
                    DiagnosticKind::UnknownPlugin,
                    block.span,
                    format!("settings for `{}`, which is not an installed plugin", block.name),
                )
                .with_hint(hint),
            );
            continue;
        }
        out.push(block);
    }
    out
}

/// Check a chosen plugin's name and hand it the settings of its `plugin` block.
pub(super) fn attach(
    cx: &mut Cx,
    choice: &mut PluginChoice,
    span: Span,
    blocks: &[PluginBlock],
    known: &KnownPlugins,
    role: PluginRole,
) -> bool {
    let names = known.names(role);
    if !names.contains(&choice.name) {
        let hint = did_you_mean(&choice.name, names.iter().map(String::as_str)).unwrap_or_else(|| {
            if names.is_empty() {
                "no plugin of this kind was found: build them with `cargo build --workspace`, or set SPHWAVE_PLUGIN_PATH"
                    .to_string()
            } else {
                format!("available: {}", names.join(", "))
            }
        });
        cx.diags.push(
            Diagnostic::error(
                DiagnosticKind::UnknownPlugin,
                span,
                format!("no {} plugin called `{}`", role.describe(), choice.name),
            )
            .with_hint(hint),
        );
        return false;
    }
    if let Some(block) = blocks.iter().find(|b| b.name == choice.name) {
        choice.settings = block.settings.clone();
    }
    true
}

/// Ask each block's plugin about its settings, as `scene` would create it. A finding points at
/// the setting it is about (the key for an unknown key, the value when the plugin's message
/// names the key), else at the block's name. Returns the names of the plugins that refused.
pub(super) fn check_all(
    cx: &mut Cx,
    blocks: &[PluginBlock],
    known: &KnownPlugins,
    catalog: &dyn PluginCatalog,
    scene: &Scene,
) -> Vec<String> {
    let mut refused = Vec::new();
    for block in blocks {
        for role in known.roles_of(&block.name) {
            match catalog.check_settings(role, &block.name, &block.settings, scene) {
                SettingsVerdict::Accepted => {}
                SettingsVerdict::UnknownKey { key, accepted } => {
                    refused.push(block.name.clone());
                    let at = block.settings.iter().position(|s| s.key == key).map_or(block.span, |i| block.spans[i].0);
                    let hint = did_you_mean(&key, accepted.iter().map(String::as_str)).unwrap_or_else(|| {
                        if accepted.is_empty() {
                            format!("`{}` takes no settings", block.name)
                        } else {
                            format!("`{}` takes: {}", block.name, accepted.join(", "))
                        }
                    });
                    cx.diags.push(
                        Diagnostic::error(
                            DiagnosticKind::UnknownKey,
                            at,
                            format!("plugin `{}` has no setting `{key}`", block.name),
                        )
                        .with_hint(hint),
                    );
                }
                SettingsVerdict::Refused(why) => {
                    refused.push(block.name.clone());
                    let at = block
                        .settings
                        .iter()
                        .position(|s| why.contains(&format!("`{}`", s.key)))
                        .map_or(block.span, |i| block.spans[i].1);
                    cx.diags.push(Diagnostic::error(
                        DiagnosticKind::InvalidValue,
                        at,
                        format!("plugin `{}` refuses its settings: {why}", block.name),
                    ));
                }
            }
        }
    }
    refused
}
