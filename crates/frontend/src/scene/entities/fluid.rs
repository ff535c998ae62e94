//! `fluid NAME { density viscosity sound_speed max_speed eos }`.

use crate::scenario::syntax::{Entity, ValueKind};
use crate::scenario::{Diagnostic, DiagnosticKind, Span};
use crate::scene::context::Cx;
use crate::scene::fields::Fields;
use crate::scene::{Fluid, PluginChoice, SoundSpeedRule};
use sphwave_core::math::Real;
use sphwave_core::units::Dim;

/// The fluid, and the span of its EOS plugin's name. `default_max_speed` is sqrt(2 g H) of the
/// tallest water column, used when `max_speed` is not given.
pub fn lower_fluid(cx: &mut Cx, e: &Entity, default_max_speed: Real) -> Option<(Fluid, Span)> {
    let name = e.labels.first().map_or_else(|| "fluid".to_string(), |l| l.text.clone());
    let keys = ["density", "viscosity", "sound_speed", "max_speed", "eos"];
    let f = Fields::new(cx, &e.body, "the fluid", e.keyword.span, &keys);
    let density = f.require(cx, "density", "1000 kg/m^3").and_then(|v| cx.positive(v, "density", Dim::DENSITY));
    let viscosity =
        f.require(cx, "viscosity", "0.001 Pa*s").and_then(|v| cx.quantity(v, "viscosity", Dim::DYNAMIC_VISCOSITY));
    if let (Some(mu), Some(v)) = (viscosity, f.get("viscosity")) {
        if mu < 0.0 {
            cx.error(DiagnosticKind::InvalidValue, v.span, "`viscosity` cannot be negative");
        }
    }
    let max_speed = match f.get("max_speed") {
        Some(v) => cx.positive(v, "max_speed", Dim::SPEED),
        None => Some(default_max_speed),
    };
    let eos = match f.get("eos") {
        Some(v) => cx.word(v, "eos"),
        None => Some(("tait".to_string(), e.keyword.span)),
    };
    let sound = f.require(cx, "sound_speed", "10 x max_speed").and_then(|v| match &v.kind {
        ValueKind::Multiple { factor, of } if of.text == "max_speed" => {
            let k = cx.positive(factor, "sound_speed", Dim::NONE)?;
            Some((k * max_speed?, SoundSpeedRule::FactorOfMaxSpeed(k)))
        }
        ValueKind::Multiple { of, .. } => cx.fail(
            Diagnostic::error(
                DiagnosticKind::UnknownName,
                of.span,
                format!("`sound_speed` is a multiple of `max_speed`, not of `{}`", of.text),
            )
            .with_hint("write `sound_speed = 10 x max_speed` or a speed such as `25 m/s`"),
        ),
        _ => cx.positive(v, "sound_speed", Dim::SPEED).map(|c| (c, SoundSpeedRule::Given)),
    });
    let (sound_speed, sound_speed_rule) = sound?;
    let (eos, eos_span) = eos?;
    let fluid = Fluid {
        name,
        density: density?,
        viscosity: viscosity?.max(0.0),
        sound_speed,
        sound_speed_rule,
        max_speed: max_speed?,
        eos: PluginChoice { name: eos, settings: Vec::new() },
    };
    Some((fluid, eos_span))
}
