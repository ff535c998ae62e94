//! The numerical scheme of `solver { ... }`: a preset (`scheme = seed | delta_sph`) and the
//! choices it stands for (the kernel, density diffusion and its δ, the integrator, the form of the
//! laminar viscous term), each of which
//! may also be written on its own to change that one choice of the preset.

use crate::scenario::syntax::Value;
use crate::scenario::{Diagnostic, DiagnosticKind};
use crate::scene::context::Cx;
use crate::scene::fields::Fields;
use crate::scene::{DensityDiffusion, Integrator, KernelChoice, ViscousTerm};
use sphwave_core::units::Dim;

/// The keys of `solver { ... }` this file reads.
pub const SCHEME_KEYS: [&str; 8] = [
    "scheme",
    "kernel",
    "density_diffusion",
    "delta",
    "artificial_viscosity",
    "wall_artificial_viscosity",
    "integrator",
    "viscous_term",
];

/// What a scene's step is made of, besides its boundary model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SchemeChoices {
    pub kernel: KernelChoice,
    pub diffusion: DensityDiffusion,
    /// α of Monaghan's artificial viscosity (0: none).
    pub artificial_viscosity: f64,
    /// α in the fluid–wall pairs (the fluid's unless written).
    pub wall_artificial_viscosity: f64,
    pub integrator: Integrator,
    pub viscous_term: ViscousTerm,
}

/// The presets `scheme = ...` names.
const PRESETS: [(&str, SchemeChoices); 2] = [
    // The seed's 2006 scheme: what `scenarios/spheric_test1.wave` reproduces.
    (
        "seed",
        SchemeChoices {
            kernel: KernelChoice::CubicSpline,
            diffusion: DensityDiffusion::None,
            artificial_viscosity: 0.0,
            wall_artificial_viscosity: 0.0,
            integrator: Integrator::PredictorCorrector,
            viscous_term: ViscousTerm::Cleary,
        },
    ),
    // The combination of today's WCSPH codes: Wendland C2, Fourtakas et al.'s density diffusion
    // with δ = 0.1, the symplectic integrator.
    (
        "delta_sph",
        SchemeChoices {
            kernel: KernelChoice::WendlandC2,
            diffusion: DensityDiffusion::Fourtakas { delta: DensityDiffusion::USUAL_DELTA },
            artificial_viscosity: 0.0,
            wall_artificial_viscosity: 0.0,
            integrator: Integrator::Symplectic,
            // Not yet Morris's (better calibrated: `tests/poiseuille.rs`): the committed
            // delta_sph reports were run with the seed's term.
            viscous_term: ViscousTerm::Cleary,
        },
    ),
];

const DIFFUSION_WORDS: [&str; 3] = ["none", "molteni", "fourtakas"];

/// The scheme from the preset (the seed's unless `scheme` is written) and the keys written beside it.
pub fn lower_scheme(cx: &mut Cx, f: &Fields) -> Option<SchemeChoices> {
    let names: Vec<&str> = PRESETS.iter().map(|(name, _)| *name).collect();
    let mut choices = match f.get("scheme") {
        Some(v) => {
            let name = cx.choice(v, "scheme", &names)?;
            PRESETS.iter().find(|(n, _)| *n == name).map(|(_, c)| *c)?
        }
        None => PRESETS[0].1,
    };
    let mut ok = true;
    if let Some(v) = f.get("kernel") {
        match cx.choice(v, "kernel", &[KernelChoice::CubicSpline.word(), KernelChoice::WendlandC2.word()]) {
            Some(w) if w == KernelChoice::WendlandC2.word() => choices.kernel = KernelChoice::WendlandC2,
            Some(_) => choices.kernel = KernelChoice::CubicSpline,
            None => ok = false,
        }
    }
    if let Some(v) = f.get("integrator") {
        let words = [Integrator::PredictorCorrector.word(), Integrator::Symplectic.word()];
        match cx.choice(v, "integrator", &words) {
            Some(w) if w == Integrator::Symplectic.word() => choices.integrator = Integrator::Symplectic,
            Some(_) => choices.integrator = Integrator::PredictorCorrector,
            None => ok = false,
        }
    }
    if let Some(v) = f.get("viscous_term") {
        match cx.choice(v, "viscous_term", &[ViscousTerm::Cleary.word(), ViscousTerm::Morris.word()]) {
            Some(w) if w == ViscousTerm::Morris.word() => choices.viscous_term = ViscousTerm::Morris,
            Some(_) => choices.viscous_term = ViscousTerm::Cleary,
            None => ok = false,
        }
    }
    let delta = match f.get("delta") {
        Some(v) => lower_delta(cx, v),
        None => Some(choices.diffusion.delta().unwrap_or(DensityDiffusion::USUAL_DELTA)),
    };
    let model = match f.get("density_diffusion") {
        Some(v) => cx.choice(v, "density_diffusion", &DIFFUSION_WORDS),
        None => Some(choices.diffusion.word().to_string()),
    };
    let (Some(delta), Some(model)) = (delta, model) else { return None };
    choices.diffusion = match model.as_str() {
        "molteni" => DensityDiffusion::Molteni { delta },
        "fourtakas" => DensityDiffusion::Fourtakas { delta },
        _ => DensityDiffusion::None,
    };
    if let (Some(v), DensityDiffusion::None) = (f.get("delta"), choices.diffusion) {
        cx.fail::<()>(
            Diagnostic::error(
                DiagnosticKind::InvalidValue,
                v.span,
                "`delta` is the coefficient of density diffusion, which this scheme does not have",
            )
            .with_hint("add `density_diffusion = fourtakas` (or `molteni`), or remove `delta`"),
        );
        ok = false;
    }
    // The fluid's α is the walls' too unless `wall_artificial_viscosity` is written.
    for key in ["artificial_viscosity", "wall_artificial_viscosity"] {
        let Some(v) = f.get(key) else { continue };
        match lower_alpha(cx, v, key) {
            Some(alpha) if alpha > 0.0 && choices.diffusion == DensityDiffusion::None => {
                cx.fail::<()>(
                    Diagnostic::error(
                        DiagnosticKind::InvalidValue,
                        v.span,
                        format!(
                            "`{key}` belongs to the momentum half of δ-SPH, which this scheme does not have \
                             (no density diffusion)"
                        ),
                    )
                    .with_hint("add `density_diffusion = fourtakas` (or write `scheme = delta_sph`)"),
                );
                ok = false;
            }
            Some(alpha) if key == "artificial_viscosity" => {
                choices.artificial_viscosity = alpha;
                choices.wall_artificial_viscosity = alpha;
            }
            Some(alpha) => choices.wall_artificial_viscosity = alpha,
            None => ok = false,
        }
    }
    if choices.integrator == Integrator::Symplectic && choices.diffusion == DensityDiffusion::None {
        warn_undamped(cx, f);
    }
    ok.then_some(choices)
}

/// Kick–drift–kick integrates the density and the velocity, the acoustic pair, without the numerical
/// damping of the seed's predictor–corrector: for one acoustic mode it multiplies the amplitude by
/// about 1 + (ω dt)⁴/8 a step (the seed's divides it), so without density diffusion the
/// sound waves grow. Measured: a still tank (10 mm, dynamic wall) reaches |v|rms 1.4 m/s in 2 s.
fn warn_undamped(cx: &mut Cx, f: &Fields) {
    let at = f.get("integrator").or(f.get("scheme")).or(f.get("density_diffusion"));
    let Some(at) = at else { return };
    cx.diags.push(
        Diagnostic::warning(
            DiagnosticKind::InvalidValue,
            at.span,
            "the symplectic integrator without density diffusion leaves sound waves undamped: they grow \
             (a still tank is unstable within 2 s)",
        )
        .with_hint("add `density_diffusion = fourtakas`, or use `integrator = predictor_corrector`"),
    );
}

/// α: a plain number in [0, 1]. δ-SPH codes use 0.01–0.1 (Marrone et al. 2011: 0.01–0.05;
/// DualSPHysics's dam breaks: 0.01–0.1); past 1 it is a viscosity no water has.
/// A body's own `wall_artificial_viscosity`, the α of the fluid pairs with its wall particles:
/// `Some(None)` where it is not written, `None` after an error. `diffusion` is the solver's
/// (`None` when the solver block failed: nothing to check against).
pub fn lower_body_wall_alpha(cx: &mut Cx, f: &Fields, diffusion: Option<DensityDiffusion>) -> Option<Option<f64>> {
    let key = "wall_artificial_viscosity";
    let Some(v) = f.get(key) else { return Some(None) };
    let alpha = lower_alpha(cx, v, key)?;
    if alpha > 0.0 && diffusion == Some(DensityDiffusion::None) {
        return cx.fail(
            Diagnostic::error(
                DiagnosticKind::InvalidValue,
                v.span,
                format!(
                    "{}'s `{key}` belongs to the momentum half of δ-SPH, which this scheme does not have \
                     (no density diffusion)",
                    f.what()
                ),
            )
            .with_hint("write `scheme = delta_sph` (or `density_diffusion = fourtakas`) in `solver`, or remove it"),
        );
    }
    Some(Some(alpha))
}

fn lower_alpha(cx: &mut Cx, v: &Value, key: &str) -> Option<f64> {
    let alpha = cx.quantity(v, key, Dim::NONE)?;
    if !(0.0..=1.0).contains(&alpha) {
        return cx.fail(
            Diagnostic::error(DiagnosticKind::InvalidValue, v.span, format!("`{key}` = {alpha} is not from 0 to 1"))
                .with_hint(format!("δ-SPH uses α from 0.01 to 0.1 (write `{key} = 0.01`)")),
        );
    }
    Some(alpha)
}

/// δ: a plain number in (0, 1]. Past 1 the diffusion's own time-step bound (δ h c0 below
/// h²/dt) falls under the acoustic one at the seed's CFL, and no code uses it.
fn lower_delta(cx: &mut Cx, v: &Value) -> Option<f64> {
    let delta = cx.positive(v, "delta", Dim::NONE)?;
    if delta > 1.0 {
        return cx.fail(
            Diagnostic::error(DiagnosticKind::InvalidValue, v.span, format!("`delta` = {delta} is past 1"))
                .with_hint("δ-SPH uses δ = 0.1 (write `delta = 0.1`)"),
        );
    }
    Some(delta)
}
