//! `solver { ... }` lowered into the solver's settings: spacing, smoothing, the scheme (`scheme.rs`), CFL factor, end time,
//! gravity, the wall model's name and the health monitor's limits.

use super::scheme::{lower_scheme, SCHEME_KEYS};
use crate::scenario::syntax::{Entity, Value, ValueKind};
use crate::scenario::{Diagnostic, DiagnosticKind, Span};
use crate::scene::context::Cx;
use crate::scene::fields::Fields;
use crate::scene::{HealthLimits, PluginChoice, SolverSettings};
use sphwave_core::math::Vec3;
use sphwave_core::units::Dim;

/// `solver { spacing smoothing scheme kernel density_diffusion delta integrator cfl end_time gravity boundary
/// health { ... } }`. The boundary plugin's settings
/// are attached later from its `plugin` block.
/// Returns the settings and the span of the boundary model's name.
pub fn lower_solver(cx: &mut Cx, e: &Entity) -> Option<(SolverSettings, Span)> {
    let keys = ["spacing", "smoothing", "cfl", "end_time", "gravity", "boundary", "health"];
    let keys: Vec<&str> = keys.into_iter().chain(SCHEME_KEYS).collect();
    let f = Fields::new(cx, &e.body, "the solver", e.keyword.span, &keys);
    let spacing = f.require(cx, "spacing", "12 mm").and_then(|v| cx.positive(v, "spacing", Dim::LENGTH));
    let end_time = f.require(cx, "end_time", "2 s").and_then(|v| cx.positive(v, "end_time", Dim::TIME));
    let boundary = f.require(cx, "boundary", "repulsive").and_then(|v| cx.word(v, "boundary"));
    let cfl = match f.get("cfl") {
        Some(v) => cx.positive(v, "cfl", Dim::NONE),
        None => Some(0.3),
    };
    let gravity = match f.get("gravity") {
        Some(v) => cx.vec3(v, "gravity", Dim::ACCELERATION),
        None => Some(Vec3::new(0.0, 0.0, -9.81)),
    };
    let scheme = lower_scheme(cx, &f);
    let spacing = spacing?;
    // The smoothing length: the kernel's usual multiple of the spacing, `1.3 x spacing`, or a length.
    let usual = scheme.map_or(1.3, |s| s.kernel.usual_smoothing());
    let smoothing_length = match f.get("smoothing") {
        None => Some(usual * spacing),
        Some(v) => match &v.kind {
            ValueKind::Multiple { factor, of } if of.text == "spacing" => {
                cx.positive(factor, "smoothing", Dim::NONE).map(|k| k * spacing)
            }
            ValueKind::Multiple { of, .. } => cx.fail(
                Diagnostic::error(
                    DiagnosticKind::UnknownName,
                    of.span,
                    format!("`smoothing` is a multiple of `spacing`, not of `{}`", of.text),
                )
                .with_hint("write `smoothing = 1.3 x spacing`"),
            ),
            _ => cx.positive(v, "smoothing", Dim::LENGTH),
        },
    };
    let health = match f.get("health") {
        Some(v) => lower_health(cx, v),
        None => Some(HealthLimits::default()),
    };
    let (boundary, boundary_span) = boundary?;
    let settings = SolverSettings {
        spacing,
        smoothing_length: smoothing_length?,
        kernel: scheme?.kernel,
        diffusion: scheme?.diffusion,
        artificial_viscosity: scheme?.artificial_viscosity,
        wall_artificial_viscosity: scheme?.wall_artificial_viscosity,
        integrator: scheme?.integrator,
        viscous_term: scheme?.viscous_term,
        cfl: cfl?,
        end_time: end_time?,
        gravity: gravity?,
        boundary: PluginChoice { name: boundary, settings: Vec::new() },
        health: health?,
    };
    Some((settings, boundary_span))
}

/// `health { enabled log density_warning density_limit density_share dt_collapse energy_warning energy_limit
/// crossing_limit leaving_limit }`: each a share (`1 %` or `0.01`); what is not written keeps
/// its default. A warning level must lie below its limit.
fn lower_health(cx: &mut Cx, v: &Value) -> Option<HealthLimits> {
    let ValueKind::Block(block) = &v.kind else {
        return cx.fail(
            Diagnostic::error(DiagnosticKind::WrongValueType, v.span, "`health` needs a block")
                .with_hint("write `health { density_warning = 1 %  density_limit = 5 % }`"),
        );
    };
    let keys = [
        "enabled",
        "log",
        "density_warning",
        "density_limit",
        "density_share",
        "dt_collapse",
        "energy_warning",
        "energy_limit",
        "crossing_limit",
        "leaving_limit",
    ];
    let f = Fields::new(cx, block, "the health monitor", v.span, &keys);
    let mut limits = HealthLimits::default();
    if let Some(x) = f.get("enabled") {
        limits.enabled = cx.boolean(x, "enabled")?;
    }
    if let Some(x) = f.get("log") {
        limits.log = cx.boolean(x, "log")?;
    }
    let mut ok = true;
    for (key, slot) in [
        ("density_warning", &mut limits.density_warning),
        ("density_limit", &mut limits.density_limit),
        ("density_share", &mut limits.density_share),
        ("dt_collapse", &mut limits.dt_collapse),
        ("energy_warning", &mut limits.energy_warning),
        ("energy_limit", &mut limits.energy_limit),
        ("crossing_limit", &mut limits.crossing_limit),
        ("leaving_limit", &mut limits.leaving_limit),
    ] {
        if let Some(x) = f.get(key) {
            match cx.positive(x, key, Dim::NONE) {
                Some(share) => *slot = share,
                None => ok = false,
            }
        }
    }
    for (warning, limit) in [("density_warning", "density_limit"), ("energy_warning", "energy_limit")] {
        let value = |k: &str| match k {
            "density_warning" => limits.density_warning,
            "density_limit" => limits.density_limit,
            "energy_warning" => limits.energy_warning,
            _ => limits.energy_limit,
        };
        if value(warning) >= value(limit) {
            let span = f.get(warning).or(f.get(limit)).map_or(v.span, |x| x.span);
            cx.error(
                DiagnosticKind::InvalidValue,
                span,
                format!(
                    "`{warning}` ({:.3} %) must be below `{limit}` ({:.3} %)",
                    100.0 * value(warning),
                    100.0 * value(limit)
                ),
            );
            ok = false;
        }
    }
    if limits.dt_collapse >= 1.0 {
        let span = f.get("dt_collapse").map_or(v.span, |x| x.span);
        cx.error(DiagnosticKind::InvalidValue, span, "`dt_collapse` is a share of the first time step: below 100 %");
        ok = false;
    }
    ok.then_some(limits)
}
