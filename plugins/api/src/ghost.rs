//! The plugin's safe view of a [`GhostBatch`]: the host's arrays as slices, checked for null
//! once, so that a wall-state model reads `ghosts.kernel_sum[i]` and never a raw pointer.

use crate::abi::GhostBatch;
use crate::append_only::read_whole_fields;
use crate::guard::{input, Failure};

/// What the host sampled at the ghost nodes of a batch of boundary particles (see
/// [`GhostBatch`] for the meaning of each array). Every slice has [`len`](Self::len) entries.
#[derive(Debug, Clone, Copy)]
pub struct GhostView<'a> {
    /// Shepard density Σ m_j W_gj / Σ V_j W_gj [kg/m³].
    pub shepard_density: &'a [f64],
    /// First-order corrected density ρ_g [kg/m³].
    pub corrected_density: &'a [f64],
    /// Corrected density gradient ∇ρ_g [kg/m⁴].
    pub density_gradient: &'a [[f64; 3]],
    /// Σ_j V_j W_gj (≈ 1 with a full kernel support, 0 dry).
    pub kernel_sum: &'a [f64],
    /// Determinant of the correction matrix A.
    pub determinant: &'a [f64],
    /// x_k − x_g [m].
    pub wall_offset: &'a [[f64; 3]],
    /// x_g [m].
    pub ghost_position: &'a [[f64; 3]],
    /// Unit wall normal into the fluid.
    pub normal: &'a [[f64; 3]],
    /// Wall velocity [m/s].
    pub wall_velocity: &'a [[f64; 3]],
}

impl<'a> GhostView<'a> {
    /// The number of boundary particles in the batch.
    pub fn len(&self) -> usize {
        self.shepard_density.len()
    }

    /// Whether the batch is empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The view of the host's batch, read with whole fields only; an array the host left null
    /// (or did not know) fails, naming it.
    ///
    /// # Safety
    /// `batch` is null or points to the host's batch, at least its own `size` long, whose arrays
    /// hold `n` (scalars) or `3 n` (vectors) values that outlive `'a` and are not written meanwhile.
    pub unsafe fn from_raw(batch: *const GhostBatch) -> Result<Self, Failure> {
        if batch.is_null() {
            return Err(Failure::failed("null ghost batch"));
        }
        let mut b = GhostBatch::EMPTY;
        // SAFETY: non-null; `size` is the first field of every version of the batch.
        unsafe { read_whole_fields(batch, std::ptr::addr_of!((*batch).size).read() as usize, &mut b) };
        let n = b.n;
        let named = |what: &str, e: Failure| Failure::failed(format!("ghost batch `{what}`: {}", e.message));
        // SAFETY: the caller vouches for `n` readable scalars behind each scalar array.
        let scalar = |ptr, what: &str| unsafe { input(ptr, n) }.map_err(|e| named(what, e));
        let vector = |ptr: *const f64, what: &str| {
            // SAFETY: as above, `3 n` values behind each vector array.
            let flat = unsafe { input(ptr, 3 * n) }.map_err(|e| named(what, e))?;
            // SAFETY: `[f64; 3]` has the alignment of `f64`, and `3 n` values are `n` triples.
            Ok::<_, Failure>(unsafe { std::slice::from_raw_parts(flat.as_ptr().cast::<[f64; 3]>(), n) })
        };
        Ok(GhostView {
            shepard_density: scalar(b.shepard_density, "shepard_density")?,
            corrected_density: scalar(b.corrected_density, "corrected_density")?,
            density_gradient: vector(b.density_gradient, "density_gradient")?,
            kernel_sum: scalar(b.kernel_sum, "kernel_sum")?,
            determinant: scalar(b.determinant, "determinant")?,
            wall_offset: vector(b.wall_offset, "wall_offset")?,
            ghost_position: vector(b.ghost_position, "ghost_position")?,
            normal: vector(b.normal, "normal")?,
            wall_velocity: vector(b.wall_velocity, "wall_velocity")?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_batch_becomes_slices_with_vectors_as_triples() {
        let scalars = [1.0, 2.0];
        let vectors = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let batch = GhostBatch {
            n: 2,
            shepard_density: scalars.as_ptr(),
            corrected_density: scalars.as_ptr(),
            density_gradient: vectors.as_ptr(),
            kernel_sum: scalars.as_ptr(),
            determinant: scalars.as_ptr(),
            wall_offset: vectors.as_ptr(),
            ghost_position: vectors.as_ptr(),
            normal: vectors.as_ptr(),
            wall_velocity: vectors.as_ptr(),
            ..GhostBatch::EMPTY
        };
        let view = unsafe { GhostView::from_raw(&batch) }.unwrap();
        assert_eq!(view.len(), 2);
        assert_eq!(view.wall_offset, &[[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
        assert_eq!(view.kernel_sum, &scalars);

        let missing = GhostBatch { normal: std::ptr::null(), ..batch };
        let err = unsafe { GhostView::from_raw(&missing) }.unwrap_err();
        assert_eq!(err.message, "ghost batch `normal`: null input array for 6 values");
        // A host batch that ends before `normal` leaves it, and what follows, absent.
        let short = GhostBatch { size: std::mem::offset_of!(GhostBatch, normal) as u32, ..batch };
        assert!(unsafe { GhostView::from_raw(&short) }.unwrap_err().message.contains("`normal`"));
        assert!(unsafe { GhostView::from_raw(std::ptr::null()) }.is_err());
    }
}
