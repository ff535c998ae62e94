//! Smoothing kernels: the seed's cubic spline and the Wendland C2, both of radius 2h. A scene
//! picks one (`solver { kernel = ... }`); `Kernel` carries the choice to where it is read now
//! and then (probes, the time step), and the pair loops are compiled once per kernel
//! (`SmoothingKernel` as a type parameter), so none asks "which kernel" per pair.

mod cubic_spline;
mod wendland;

pub use cubic_spline::CubicSpline;
pub use wendland::WendlandC2;

use crate::math::Real;

/// What a pair loop needs of a kernel.
pub trait SmoothingKernel: Copy + Send + Sync {
    fn h(&self) -> Real;
    /// The support radius: W and its gradient vanish beyond it.
    fn radius(&self) -> Real;
    fn w(&self, r: Real) -> Real;
    /// dW/dr divided by r (∇_a W_ab = r_ab · this).
    fn grad_over_r(&self, r: Real) -> Real;
}

/// Each kernel's own methods as the trait's (they are written once, in its file).
macro_rules! smoothing_kernel {
    ($($kernel:ty),*) => {$(
        impl SmoothingKernel for $kernel {
            #[inline(always)]
            fn h(&self) -> Real {
                <$kernel>::h(self)
            }
            #[inline(always)]
            fn radius(&self) -> Real {
                <$kernel>::radius(self)
            }
            #[inline(always)]
            fn w(&self, r: Real) -> Real {
                <$kernel>::w(self, r)
            }
            #[inline(always)]
            fn grad_over_r(&self, r: Real) -> Real {
                <$kernel>::grad_over_r(self, r)
            }
        }
    )*};
}

smoothing_kernel!(CubicSpline, WendlandC2);

/// The scene's kernel, for the code that reads it outside a pair loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kernel {
    CubicSpline(CubicSpline),
    WendlandC2(WendlandC2),
}

impl Kernel {
    pub fn h(&self) -> Real {
        match self {
            Kernel::CubicSpline(k) => k.h(),
            Kernel::WendlandC2(k) => k.h(),
        }
    }

    pub fn radius(&self) -> Real {
        match self {
            Kernel::CubicSpline(k) => k.radius(),
            Kernel::WendlandC2(k) => k.radius(),
        }
    }

    pub fn w(&self, r: Real) -> Real {
        match self {
            Kernel::CubicSpline(k) => k.w(r),
            Kernel::WendlandC2(k) => k.w(r),
        }
    }

    pub fn grad_over_r(&self, r: Real) -> Real {
        match self {
            Kernel::CubicSpline(k) => k.grad_over_r(r),
            Kernel::WendlandC2(k) => k.grad_over_r(r),
        }
    }
}
