//! Why a run stopped early: what went wrong, when and where.

use crate::math::{Real, Vec3};

#[derive(Debug, Clone)]
pub struct SolverError {
    pub message: String,
    pub step: u64,
    pub time: Real,
    /// A particle involved (stable id and position), when one is to blame.
    pub particle: Option<(u32, Vec3)>,
}

impl std::fmt::Display for SolverError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} (step {}, t = {:.6} s", self.message, self.step, self.time)?;
        if let Some((id, p)) = self.particle {
            write!(f, ", particle {id} at ({:.4}, {:.4}, {:.4}) m", p.x, p.y, p.z)?;
        }
        write!(f, ")")
    }
}

impl std::error::Error for SolverError {}
