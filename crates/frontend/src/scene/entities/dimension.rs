//! `dimension 2`: the one top-level item without a block. A scene is 3D unless it says so.

use crate::scenario::syntax::{Document, Item, ValueKind};
use crate::scenario::{Diagnostic, DiagnosticKind};
use crate::scene::context::Cx;
use crate::scene::Dimension;

/// The scene's dimension from its `dimension` item (at most one, 2 or 3, a plain number).
pub fn read_dimension(cx: &mut Cx, doc: &Document) -> Dimension {
    let mut found: Option<(Dimension, crate::scenario::Span)> = None;
    for item in &doc.items {
        let Item::Dimension { value, span } = item else { continue };
        if let Some((_, first)) = found {
            cx.diags.push(
                Diagnostic::error(
                    DiagnosticKind::DuplicateName,
                    *span,
                    "a scene has one `dimension`; this is a second",
                )
                .with_label(first, "the first"),
            );
            continue;
        }
        let dimension = match &value.kind {
            ValueKind::Number { value: n, unit: None } if *n == 2.0 => Some(Dimension::Two),
            ValueKind::Number { value: n, unit: None } if *n == 3.0 => Some(Dimension::Three),
            _ => None,
        };
        match dimension {
            Some(d) => found = Some((d, *span)),
            None => cx.diags.push(
                Diagnostic::error(DiagnosticKind::InvalidValue, value.span, "a scene's dimension is 2 or 3")
                    .with_hint("write `dimension 2` for a scene in the x-z plane; leave it out for 3D"),
            ),
        }
    }
    found.map_or(Dimension::Three, |(d, _)| d)
}
