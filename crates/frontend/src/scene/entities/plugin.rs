//! `plugin NAME { key = value ... }`: the settings of one plugin, checked against that plugin
//! (used by the scene or not) by `scene::plugin_blocks`.

use crate::scenario::syntax::{Entity, ValueKind};
use crate::scenario::{Diagnostic, DiagnosticKind, Span};
use crate::scene::context::Cx;
use crate::scene::values::{describe, wrong_type};
use crate::scene::{ParamValue, PluginSetting, PluginValue};

/// One `plugin` block as written: the plugin's name and its settings, each with the span of its
/// key and of its value so that a finding can point at the one it is about.
#[derive(Debug, Clone)]
pub struct PluginBlock {
    pub name: String,
    /// The name label.
    pub span: Span,
    pub settings: Vec<PluginSetting>,
    /// (key, value) spans of `settings[i]`.
    pub spans: Vec<(Span, Span)>,
}

/// The block's settings, numbers converted to SI; the plugin itself judges which keys and values
/// it accepts.
pub fn lower_plugin_block(cx: &mut Cx, e: &Entity) -> Option<PluginBlock> {
    let name = super::bodies::name_label(cx, e, "plugin repulsive { b = 1  s = 8 }")?;
    let mut block = PluginBlock { name: name.text.clone(), span: name.span, settings: Vec::new(), spans: Vec::new() };
    for (i, entry) in e.body.entries.iter().enumerate() {
        let key = entry.key.text.as_str();
        if let Some(first) = e.body.entries[..i].iter().find(|x| x.key.text == key) {
            cx.diags.push(
                Diagnostic::error(
                    DiagnosticKind::DuplicateKey,
                    entry.key.span,
                    format!("`{key}` is set twice for plugin `{}`", name.text),
                )
                .with_label(first.key.span, "first set here"),
            );
            continue;
        }
        let value = match &entry.value.kind {
            ValueKind::Word { word, settings: None } => Some(PluginValue::Word(word.text.clone())),
            ValueKind::Number { .. } => cx.any_quantity(&entry.value, key).map(|q| PluginValue::Number(q.value)),
            ValueKind::ParamRef(id) => cx.param(&id.text, entry.value.span).map(|p| match p {
                ParamValue::Quantity(q) => PluginValue::Number(q.value),
                ParamValue::Word(w) => PluginValue::Word(w),
            }),
            other => cx.fail(wrong_type(entry.value.span, key, "a number or a word", describe(other))),
        };
        if let Some(value) = value {
            block.settings.push(PluginSetting { key: key.to_string(), value });
            block.spans.push((entry.key.span, entry.value.span));
        }
    }
    Some(block)
}
