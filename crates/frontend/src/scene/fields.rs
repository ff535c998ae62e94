//! Reading the `key = value` entries of one block against the keys that block allows.

use super::context::Cx;
use crate::scenario::syntax::{Block, Value};
use crate::scenario::{did_you_mean, Diagnostic, DiagnosticKind, Span};

/// The entries of one block, checked once for unknown and repeated keys.
pub struct Fields<'a> {
    block: &'a Block,
    /// What the block belongs to, for messages ("tank", "probe `column_force`").
    what: String,
    /// Where to point when a required key is missing.
    anchor: Span,
}

impl<'a> Fields<'a> {
    /// Check `block` against `allowed` keys, reporting unknown and duplicate keys.
    pub fn new(cx: &mut Cx, block: &'a Block, what: impl Into<String>, anchor: Span, allowed: &[&str]) -> Self {
        let what = what.into();
        for (i, entry) in block.entries.iter().enumerate() {
            let key = entry.key.text.as_str();
            if !allowed.contains(&key) {
                let hint = did_you_mean(key, allowed.iter().copied())
                    .unwrap_or_else(|| format!("{what} takes: {}", allowed.join(", ")));
                cx.diags.push(
                    Diagnostic::error(
                        DiagnosticKind::UnknownKey,
                        entry.key.span,
                        format!("{what} has no setting `{key}`"),
                    )
                    .with_hint(hint),
                );
            } else if let Some(first) = block.entries[..i].iter().find(|e| e.key.text == key) {
                cx.diags.push(
                    Diagnostic::error(
                        DiagnosticKind::DuplicateKey,
                        entry.key.span,
                        format!("`{key}` is set twice in {what}"),
                    )
                    .with_label(first.key.span, "first set here"),
                );
            }
        }
        Fields { block, what, anchor }
    }

    /// The value of `key`, if written.
    pub fn get(&self, key: &str) -> Option<&'a Value> {
        self.block.entries.iter().find(|e| e.key.text == key).map(|e| &e.value)
    }

    /// The value of `key`, or an error saying it is missing (with an example).
    pub fn require(&self, cx: &mut Cx, key: &str, example: &str) -> Option<&'a Value> {
        let v = self.get(key);
        if v.is_none() {
            cx.diags.push(
                Diagnostic::error(DiagnosticKind::MissingKey, self.anchor, format!("{} needs `{key}`", self.what))
                    .with_hint(format!("add `{key} = {example}`")),
            );
        }
        v
    }

    pub fn what(&self) -> &str {
        &self.what
    }
}
