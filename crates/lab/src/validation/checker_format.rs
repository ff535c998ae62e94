//! A [`ForceScore`] written the way the independent checker (`test1_force.py`) writes its
//! result: the same JSON keys (`shift_s`, `sim`, `exp`, `nrmse`, `covered_s`, `err_*`) and the
//! same table, so a script or a reader can take either. One difference: JSON has no NaN, so a
//! figure that is not a number (a window no sample falls in) is written `null` here.

use serde::Serialize;

use super::force_score::{ForceFigures, ForceScore};
use sphwave_core::math::Real;

/// The figures of one history, under the checker's names, in its order.
const FIGURES: [&str; 8] =
    ["arrival_s", "peak_N", "peak_t_s", "plateau_N", "trough_N", "impulse_0.6_Ns", "impulse_1.2_Ns", "impulse_2.0_Ns"];
/// The figures whose relative error the checker reports, in its order.
const ERRORS: [&str; 5] = ["peak_N", "plateau_N", "impulse_0.6_Ns", "impulse_1.2_Ns", "impulse_2.0_Ns"];

/// One figure by its checker name.
fn figure(f: &ForceFigures, name: &str) -> Option<Real> {
    match name {
        "arrival_s" => f.arrival_s,
        "peak_N" => Some(f.peak_n),
        "peak_t_s" => Some(f.peak_t_s),
        "plateau_N" => Some(f.plateau_n),
        "trough_N" => Some(f.trough_n),
        "impulse_0.6_Ns" => Some(f.impulse_ns[0]),
        "impulse_1.2_Ns" => Some(f.impulse_ns[1]),
        "impulse_2.0_Ns" => Some(f.impulse_ns[2]),
        _ => None,
    }
}

/// A finite number, else `null`.
fn number(v: Option<Real>) -> Option<Real> {
    v.filter(|x| x.is_finite())
}

/// One history's figures under the checker's keys, in its order.
#[derive(Debug, Clone, Serialize)]
pub struct CheckerFigures {
    pub arrival_s: Option<Real>,
    #[serde(rename = "peak_N")]
    pub peak_n: Option<Real>,
    pub peak_t_s: Option<Real>,
    #[serde(rename = "plateau_N")]
    pub plateau_n: Option<Real>,
    #[serde(rename = "trough_N")]
    pub trough_n: Option<Real>,
    #[serde(rename = "impulse_0.6_Ns")]
    pub impulse_0_6: Option<Real>,
    #[serde(rename = "impulse_1.2_Ns")]
    pub impulse_1_2: Option<Real>,
    #[serde(rename = "impulse_2.0_Ns")]
    pub impulse_2_0: Option<Real>,
}

/// The checker's `--json` object, key for key.
#[derive(Debug, Clone, Serialize)]
pub struct CheckerJson {
    pub shift_s: Option<Real>,
    pub sim: CheckerFigures,
    pub exp: CheckerFigures,
    pub nrmse: Option<Real>,
    pub covered_s: Option<[Real; 2]>,
    #[serde(rename = "err_peak_N")]
    pub err_peak_n: Option<Real>,
    #[serde(rename = "err_plateau_N")]
    pub err_plateau_n: Option<Real>,
    #[serde(rename = "err_impulse_0.6_Ns")]
    pub err_impulse_0_6: Option<Real>,
    #[serde(rename = "err_impulse_1.2_Ns")]
    pub err_impulse_1_2: Option<Real>,
    #[serde(rename = "err_impulse_2.0_Ns")]
    pub err_impulse_2_0: Option<Real>,
}

fn checker_figures(f: &ForceFigures) -> CheckerFigures {
    let get = |k| number(figure(f, k));
    CheckerFigures {
        arrival_s: get("arrival_s"),
        peak_n: get("peak_N"),
        peak_t_s: get("peak_t_s"),
        plateau_n: get("plateau_N"),
        trough_n: get("trough_N"),
        impulse_0_6: get("impulse_0.6_Ns"),
        impulse_1_2: get("impulse_1.2_Ns"),
        impulse_2_0: get("impulse_2.0_Ns"),
    }
}

/// (simulated − measured) / |measured| of a figure, as the checker computes it.
fn relative_error(s: &ForceScore, name: &str) -> Option<Real> {
    let (sim, exp) = (figure(&s.sim, name)?, figure(&s.exp, name)?);
    Some(if exp != 0.0 { (sim - exp) / exp.abs() } else { Real::NAN })
}

/// The checker's `--json` object.
pub fn to_json(s: &ForceScore) -> CheckerJson {
    let err = |k| number(relative_error(s, k));
    CheckerJson {
        shift_s: number(Some(s.shift_s)),
        sim: checker_figures(&s.sim),
        exp: checker_figures(&s.exp),
        nrmse: number(Some(s.nrmse)),
        covered_s: s.covered_s.map(|(a, b)| [a, b]),
        err_peak_n: err("peak_N"),
        err_plateau_n: err("plateau_N"),
        err_impulse_0_6: err("impulse_0.6_Ns"),
        err_impulse_1_2: err("impulse_1.2_Ns"),
        err_impulse_2_0: err("impulse_2.0_Ns"),
    }
}

/// The checker's table: the shift, each figure simulated and measured with its error, the nrmse.
pub fn to_table(s: &ForceScore, shift_named: &str) -> String {
    let cell = |v: Option<Real>| match v.filter(|x| x.is_finite()) {
        Some(x) => format!("{x:12.4}"),
        None => format!("{:>12}", "n/a"),
    };
    let mut out = format!("shift applied to simulation: {:+.4} s ({shift_named})\n", s.shift_s);
    out.push_str(&format!("{:<16} {:>12} {:>12} {:>9}\n", "figure", "simulation", "experiment", "rel.err"));
    for k in FIGURES {
        let err = if ERRORS.contains(&k) { relative_error(s, k).filter(|e| e.is_finite()) } else { None };
        let err = err.map_or(String::new(), |e| format!("{:+8.1}%", 100.0 * e));
        out.push_str(&format!("{k:<16} {} {} {err:>9}\n", cell(figure(&s.sim, k)), cell(figure(&s.exp, k))));
    }
    let span = s.covered_s.map_or("none".to_string(), |(a, b)| format!("[{a:?}, {b:?}]"));
    out.push_str(&format!("nrmse (filtered force, 0.3-2.0 s, / exp. peak): {:.3} over {span}\n", s.nrmse));
    out
}
