//! Monaghan's (1995) repulsive boundary force, seed eqs. (8)–(10): one line of boundary
//! particles, each pushing a fluid particle along its normal n̂_k with acceleration
//!
//! a = 0.01 c_s² / h · B(x) · S(q),  q = |r⊥| / h                                  (8)
//!
//! (eq. 8 divided by m_a), where
//!
//! S(q) = [(s b / (s+2)) / q]^s         for 0 ≤ q < s b / (s+2)
//!      = ((s+2) / (2b))² (q − b)²      for s b / (s+2) ≤ q < b                    (9)
//!      = 0                             otherwise
//!
//! B(x) = 1 − |x| / Δp for |x| < Δp, 0 otherwise.                                 (10)
//!
//! (The paper's "1 ≤ |x|" in eq. 10 is an OCR slip for 0 ≤ |x|.) Settings: `s` (default 8) and
//! `b` (default 1). S is capped at q = 1e-3 · s b / (s+2) so that a fluid particle sitting on a
//! boundary particle still gets a finite push.

use sphwave_plugin_api::{BoundaryLayoutC, BoundaryModel, Environment, Failure, Settings};

/// The repulsive force law with its constants resolved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Repulsive {
    /// Exponent s of eq. (9).
    pub s: f64,
    /// Range b of eq. (9), in units of h.
    pub b: f64,
    /// Scale 0.01 c_s² / h [m/s²] of eq. (8).
    pub scale: f64,
    /// Smoothing length h [m].
    pub smoothing_length: f64,
    /// Particle spacing Δp [m].
    pub spacing: f64,
}

impl Repulsive {
    /// S(q) of eq. (9), capped near q = 0.
    pub fn s_of_q(&self, q: f64) -> f64 {
        let knee = self.s * self.b / (self.s + 2.0);
        if q < knee {
            (knee / q.max(1e-3 * knee)).powf(self.s)
        } else if q < self.b {
            let f = (self.s + 2.0) / (2.0 * self.b);
            f * f * (q - self.b) * (q - self.b)
        } else {
            0.0
        }
    }

    /// B(x) of eq. (10).
    pub fn b_of_x(&self, x: f64) -> f64 {
        if x < self.spacing {
            1.0 - x / self.spacing
        } else {
            0.0
        }
    }

    /// Eq. (8) over m_a: the acceleration along n̂_k of a fluid particle at |r⊥|, |x| [m].
    pub fn acceleration(&self, perpendicular: f64, tangential: f64) -> f64 {
        self.scale * self.b_of_x(tangential.abs()) * self.s_of_q(perpendicular.abs() / self.smoothing_length)
    }
}

impl BoundaryModel for Repulsive {
    const PAIR_FORCES: bool = true;

    /// From the settings and the host's environment.
    fn new(settings: &Settings, env: &Environment) -> Result<Self, Failure> {
        let s = settings.number("s", 8.0)?;
        let b = settings.number("b", 1.0)?;
        if s <= 0.0 {
            return Err(settings.error(format!("`s` must be positive, got {s}")));
        }
        if b <= 0.0 {
            return Err(settings.error(format!("`b` must be positive, got {b}")));
        }
        let (c, h, dp) = (env.sound_speed, env.smoothing_length, env.spacing);
        if !(c > 0.0 && c.is_finite() && h > 0.0 && h.is_finite() && dp > 0.0 && dp.is_finite()) {
            return Err(Failure::failed(format!(
                "needs a positive sound speed, smoothing length and spacing, got c_s = {c}, h = {h}, Δp = {dp}"
            )));
        }
        Ok(Repulsive { s, b, scale: 0.01 * c * c / h, smoothing_length: h, spacing: dp })
    }

    fn layout(&self) -> BoundaryLayoutC {
        // One line of particles (seed §3), the fluid lattice continued through the wall.
        BoundaryLayoutC {
            layers: 1,
            first_layer_depth: 0.5,
            pair_forces: 1,
            force_range: self.b,
            ..BoundaryLayoutC::EMPTY
        }
    }

    fn wall_acceleration(&self, perpendicular: &[f64], tangential: &[f64], out: &mut [f64]) -> Result<(), Failure> {
        for ((a, &r), &x) in out.iter_mut().zip(perpendicular).zip(tangential) {
            *a = self.acceleration(r, x);
        }
        Ok(())
    }
}

sphwave_plugin_api::boundary_plugin!(
    Repulsive,
    name = "repulsive",
    keys = ["s", "b"],
    description = "Monaghan's repulsive boundary force on one line of particles (seed eqs. 8-10)",
);
