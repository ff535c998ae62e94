//! A scene whose run can never end is refused before it starts: the step count the end time
//! takes at the solver's own expected time step (`solver::expected_time_step`, what `check`
//! prints) must stay below [`MAX_STEPS`]. A unit slip (`viscosity = 1e30 Pa*s`, a sound speed
//! of 10^30 m/s) gives 10^20 steps or more; the finest seed case (5 mm, 2 s) takes about 10^5.

use crate::scenario::syntax::{Document, Item};
use crate::scenario::{Diagnostic, DiagnosticKind, Span};
use crate::scene::{BuildOptions, Scene};
use sphwave_core::solver::{expected_time_step, StepLimit};

/// The most steps of the expected time step a run may need; `--no-step-limit` lifts it.
pub const MAX_STEPS: f64 = 1e8;

/// The value of `key` in the first `keyword` entity, or that entity's keyword.
fn span_of(doc: &Document, keyword: &str, key: &str) -> Option<Span> {
    doc.items.iter().find_map(|item| match item {
        Item::Entity(e) if e.keyword.text == keyword => Some(
            e.body.entries.iter().find(|entry| entry.key.text == key).map_or(e.keyword.span, |entry| entry.value.span),
        ),
        _ => None,
    })
}

/// An error when the scene needs more than [`MAX_STEPS`] steps (a warning when the limit is
/// lifted), pointing at the value that limits the step.
pub fn check(doc: &Document, scene: &Scene, options: &BuildOptions) -> Option<Diagnostic> {
    let (dt, limit) = expected_time_step(scene);
    let end = scene.solver.end_time;
    let steps = end / dt;
    // A NaN or infinite count (a zero step) is refused too.
    if steps <= MAX_STEPS {
        return None;
    }
    let f = &scene.fluid;
    let (keyword, key, cause) = match limit {
        StepLimit::Viscous => ("fluid", "viscosity", format!("the viscosity {:e} Pa*s", f.viscosity)),
        StepLimit::Acoustic => ("fluid", "sound_speed", format!("the sound speed {:e} m/s", f.sound_speed)),
        StepLimit::BodyForce => ("solver", "gravity", format!("the gravity {:e} m/s^2", scene.solver.gravity.norm())),
    };
    let span = span_of(doc, keyword, key).unwrap_or_default();
    let message = format!(
        "this scene needs about {steps:.1e} steps of {dt:.2e} s to reach its end time {end} s, more than the \
         {MAX_STEPS:.0e} a run may take: the step is limited by {} with {cause}",
        limit.describe()
    );
    let mut d = if options.no_step_limit {
        Diagnostic::warning(DiagnosticKind::TooManySteps, span, message)
    } else {
        Diagnostic::error(DiagnosticKind::TooManySteps, span, message).with_hint(
            "check this value and its unit (water: 0.001 Pa*s, a sound speed of 10 x max_speed); a run this long \
             is started anyway with --no-step-limit",
        )
    };
    if let Some(end_span) = span_of(doc, "solver", "end_time") {
        d = d.with_label(end_span, "the end time");
    }
    Some(d)
}
