//! The fluid–fluid sums of continuity (eq. 3) and momentum (eq. 5, with Π_ab of eq. 6), each
//! pair computed once and applied to both particles: the continuity term of a pair is the same
//! for a and b, the momentum term opposite (∇_a W_ab = −∇_b W_ab), so half the work of visiting
//! every pair from both sides.
//!
//! Why the writes to the second particle are safe in parallel: particles are sorted by cell with
//! x slowest, then y, so a block of cells (one x slab, `BLOCK_ROWS` ≥ 2 rows in y, all z) is a
//! contiguous range, and the forward neighbours (j > i) of its particles lie in the block, the
//! next block in y, or the three blocks at y − 1, y, y + 1 of the next slab. Blocks of one colour
//! (x mod 2, y mod 2) therefore write disjoint particles; the four colours run one after another.
//! Many blocks per colour keep both threads busy even when the water fills few slabs (Test 1's
//! reservoir is 13 cells long). The order of the additions is fixed by the blocks, not by the
//! threads: the sums do not depend on the thread count.

use super::pair_terms::{with_pair_models, DiffusionTerm, LaminarTerm, PairModelVisitor, PairTerms};
use super::physics::Physics;
use crate::kernel::{CubicSpline, Kernel, WendlandC2};
use crate::math::{widen, Stored, StoredVec3};
use crate::neighbors::CellGrid;
use rayon::prelude::*;
use std::ops::Range;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The predicted fluid state the pair sums read, in the grid's sorted order.
pub struct PairInputs<'a> {
    pub pos: &'a [StoredVec3],
    pub vel: &'a [StoredVec3],
    pub rho: &'a [Stored],
    /// P / ρ² of every particle.
    pub pressure_term: &'a [Stored],
    pub grid: &'a CellGrid,
    pub physics: &'a Physics,
}

/// The sums being written: `acc[i]` and `drho[i]` of every fluid particle.
struct Sums {
    acc: *mut StoredVec3,
    drho: *mut Stored,
    len: usize,
}

// SAFETY: the slab colouring (module docs) guarantees that tasks running at the same time write
// disjoint index ranges; every index is checked against `len`.
unsafe impl Sync for Sums {}

impl Sums {
    /// Add to particle `j`'s sums. Only a task whose block may write `j` (module docs) calls this.
    #[inline(always)]
    fn add(&self, j: usize, acc: StoredVec3, drho: Stored) {
        assert!(j < self.len);
        // SAFETY: in bounds (checked above); no other task touches j at this time (colouring).
        unsafe {
            *self.acc.add(j) += acc;
            *self.drho.add(j) += drho;
        }
    }
}

/// Overwrite `acc` and `drho` with the fluid–fluid sums; returns the number of pairs within the
/// kernel support (each pair once). The loop is compiled once per kernel and diffusion model
/// and chosen here, once.
pub fn fluid_pair_sums(input: &PairInputs, acc: &mut [StoredVec3], drho: &mut [Stored]) -> u64 {
    match input.physics.kernel {
        Kernel::CubicSpline(k) => {
            with_pair_models(input.physics, PairPass { kernel: StoredCubic::new(&k), input, acc, drho })
        }
        Kernel::WendlandC2(k) => {
            with_pair_models(input.physics, PairPass { kernel: StoredWendland::new(&k), input, acc, drho })
        }
    }
}

/// The pass with its kernel chosen, waiting for its diffusion model and laminar form.
struct PairPass<'a, 'b, K> {
    kernel: K,
    input: &'a PairInputs<'b>,
    acc: &'a mut [StoredVec3],
    drho: &'a mut [Stored],
}

impl<K: StoredKernel> PairModelVisitor<Stored, u64> for PairPass<'_, '_, K> {
    fn visit<D: DiffusionTerm<Stored>, L: LaminarTerm<Stored>>(self, diffusion: D, laminar: L) -> u64 {
        pair_sums_with(self.kernel, diffusion, laminar, self.input, self.acc, self.drho)
    }
}

fn pair_sums_with<K: StoredKernel, D: DiffusionTerm<Stored>, L: LaminarTerm<Stored>>(
    kernel: K,
    diffusion: D,
    laminar: L,
    input: &PairInputs,
    acc: &mut [StoredVec3],
    drho: &mut [Stored],
) -> u64 {
    acc.par_iter_mut().for_each(|a| *a = StoredVec3::zeros());
    drho.par_iter_mut().for_each(|d| *d = 0.0);
    let sums = Sums { acc: acc.as_mut_ptr(), drho: drho.as_mut_ptr(), len: acc.len().min(drho.len()) };
    let (nx, ny) = input.grid.block_counts();
    let mut pairs = 0;
    for (cx, cy) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
        // The colour's blocks, largest first, handed out one at a time to whichever thread is
        // free (longest-first scheduling): the last block to finish is then a small one, so the
        // threads reach the colour's barrier together.
        let mut blocks: Vec<Range<usize>> = (cx..nx)
            .step_by(2)
            .flat_map(|bx| (cy..ny).step_by(2).map(move |by| (bx, by)))
            .map(|(bx, by)| input.grid.block(bx, by))
            .filter(|b| !b.is_empty())
            .collect();
        blocks.sort_by_key(|b| std::cmp::Reverse(b.len()));
        let next = AtomicUsize::new(0);
        pairs += (0..rayon::current_num_threads())
            .into_par_iter()
            .map(|_| {
                let mut pairs = 0;
                while let Some(block) = blocks.get(next.fetch_add(1, Ordering::Relaxed)) {
                    pairs += block_pairs(kernel, diffusion, laminar, input, block.clone(), &sums);
                }
                pairs
            })
            .sum::<u64>();
    }
    pairs
}

/// ∇W/r in `Stored` arithmetic, for the pair loop.
trait StoredKernel: Copy + Send + Sync {
    fn grad_over_r(&self, r: Stored) -> Stored;
}

/// The cubic spline's ∇W/r with its constants in `Stored`.
#[derive(Clone, Copy)]
struct StoredCubic {
    inv_h: Stored,
    /// σ / h^(d+2).
    scale: Stored,
}

impl StoredCubic {
    fn new(k: &CubicSpline) -> Self {
        let inv_h = 1.0 / k.h();
        // grad_over_r(q h) at q = 1/2 is scale · (−3 + 9/8): read the scale back from the kernel.
        let scale = k.grad_over_r(0.5 * k.h()) / (-3.0 + 2.25 * 0.5);
        StoredCubic { inv_h: inv_h as Stored, scale: scale as Stored }
    }
}

impl StoredKernel for StoredCubic {
    #[inline(always)]
    fn grad_over_r(&self, r: Stored) -> Stored {
        let q = r * self.inv_h;
        if q < 1.0 {
            self.scale * (-3.0 + 2.25 * q)
        } else if q < 2.0 {
            let t = 2.0 - q;
            self.scale * (-0.75 * t * t / q)
        } else {
            0.0
        }
    }
}

/// The Wendland C2 kernel's ∇W/r with its constants in `Stored`.
#[derive(Clone, Copy)]
struct StoredWendland {
    inv_h: Stored,
    /// −5 α / h², ∇W/r at r = 0.
    scale: Stored,
}

impl StoredWendland {
    fn new(k: &WendlandC2) -> Self {
        StoredWendland { inv_h: (1.0 / k.h()) as Stored, scale: k.grad_over_r(0.0) as Stored }
    }
}

impl StoredKernel for StoredWendland {
    #[inline(always)]
    fn grad_over_r(&self, r: Stored) -> Stored {
        let q = r * self.inv_h;
        if q < 2.0 {
            let t = 1.0 - 0.5 * q;
            self.scale * t * t * t
        } else {
            0.0
        }
    }
}

/// All forward pairs of the particles in one block (a sorted range). Arithmetic in `Stored`: the
/// operands are stored so, and a pair's terms need no more than its inputs carry (the pair test
/// checks the sums against an f64 evaluation).
fn block_pairs<K: StoredKernel, D: DiffusionTerm<Stored>, L: LaminarTerm<Stored>>(
    kernel: K,
    diffusion: D,
    laminar: L,
    input: &PairInputs,
    block: Range<usize>,
    sums: &Sums,
) -> u64 {
    let ph = input.physics;
    let radius = ph.kernel.radius();
    let radius2 = (radius * radius) as Stored;
    let terms = PairTerms::<Stored>::new(ph);
    let (pos, vel, rho, pterm) = (input.pos, input.vel, input.rho, input.pressure_term);
    let mut pairs = 0u64;
    // Neighbours within the support are collected first without branching on the distance test
    // (whose outcome no branch predictor can guess), then computed in a tight loop.
    let mut near: Vec<u32> = Vec::with_capacity(256);
    for i in block {
        let (ra, va, rho_a, pterm_a) = (pos[i], vel[i], rho[i], pterm[i]);
        near.clear();
        input.grid.forward_ranges(&widen(&ra), i, radius, |range| {
            let base = near.len();
            near.resize(base + range.len(), 0);
            let mut n = base;
            for j in range {
                near[n] = j as u32;
                n += ((ra - pos[j]).norm_squared() < radius2) as usize;
            }
            near.truncate(n);
        });
        let mut f = StoredVec3::zeros();
        let mut d: Stored = 0.0;
        for &j in &near {
            let j = j as usize;
            let rab = ra - pos[j];
            let r2 = rab.norm_squared();
            let g = kernel.grad_over_r(r2.sqrt());
            let vab = va - vel[j];
            let v_dot_r = vab.dot(&rab);
            let dd = terms.continuity(v_dot_r, g);
            let (mut dd_a, mut dd_b) = (dd, dd);
            diffusion.add(rho_a, rho[j], &rab, g, &mut dd_a, &mut dd_b);
            let pi = diffusion.viscosity(laminar.along_r(v_dot_r, rho_a, rho[j], r2), v_dot_r, rho_a, rho[j], r2);
            let mut fa = rab * terms.momentum(pterm_a + pterm[j] + pi, g);
            if let Some(along_v) = laminar.along_v(&vab, rho_a, rho[j], r2, g) {
                fa += along_v;
            }
            f -= fa;
            d += dd_a;
            sums.add(j, fa, dd_b);
        }
        pairs += near.len() as u64;
        sums.add(i, f, d);
    }
    pairs
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{narrow, Aabb, Real, Vec3};
    use crate::scene::{DensityDiffusion, ViscousTerm};

    /// A jittered lattice of 20 × 12 × 10 particles with random velocities and densities (and
    /// one far outside the grid's domain, clamped into a border cell), sorted into its grid.
    struct Cloud {
        pos: Vec<StoredVec3>,
        vel: Vec<StoredVec3>,
        rho: Vec<Stored>,
        pterm: Vec<Stored>,
        grid: CellGrid,
        physics: Physics,
    }

    fn cloud() -> Cloud {
        let dp = 0.01;
        let h = 1.3 * dp;
        let mut seed = 0x2545f4914f6cdd1du64;
        let mut rnd = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed % 20001) as Real / 10000.0 - 1.0
        };
        let mut pos = Vec::new();
        for i in 0..20 {
            for j in 0..12 {
                for k in 0..10 {
                    let jitter = Vec3::new(rnd(), rnd(), rnd()) * 0.2 * dp;
                    pos.push(Vec3::new(i as Real, j as Real, k as Real) * dp + jitter);
                }
            }
        }
        pos.push(Vec3::new(0.25, 0.05, -0.3));
        let n = pos.len();
        let vel: Vec<Vec3> = (0..n).map(|_| Vec3::new(rnd(), rnd(), rnd())).collect();
        let rho: Vec<Real> = (0..n).map(|_| 1000.0 * (1.0 + 0.01 * rnd())).collect();
        let pterm: Vec<Real> = rho.iter().map(|r| 2000.0 * (r / 1000.0 - 0.99) / (r * r)).collect();
        let domain = Aabb::new(Vec3::zeros(), Vec3::new(0.2, 0.12, 0.1));
        let mut grid = CellGrid::new(&domain, 2.0 * h);
        let stored: Vec<StoredVec3> = pos.iter().map(narrow).collect();
        let order = grid.sort(&stored).to_vec();
        let pick = |v: &Vec<Vec3>| order.iter().map(|&i| narrow(&v[i as usize])).collect::<Vec<_>>();
        let (pos, vel) = (pick(&pos), pick(&vel));
        let rho: Vec<Stored> = order.iter().map(|&i| rho[i as usize] as Stored).collect();
        let pterm: Vec<Stored> = order.iter().map(|&i| pterm[i as usize] as Stored).collect();
        let physics = Physics {
            mass: 1000.0 * dp * dp * dp,
            rho0: 1000.0,
            sound_speed: 20.0,
            spacing: dp,
            kernel: Kernel::CubicSpline(CubicSpline::new(h, 3)),
            diffusion: DensityDiffusion::None,
            gravity: Vec3::zeros(),
            viscous_term: ViscousTerm::Cleary,
            viscous_coefficient: 5.0 * 2.0 * 0.01,
            eta2: 0.01 * h * h,
            artificial_viscosity: 0.0,
            viscosity: 0.01,
            dimension: 3,
        };
        Cloud { pos, vel, rho, pterm, grid, physics }
    }

    fn pair_sums(c: &Cloud) -> (Vec<StoredVec3>, Vec<Stored>, u64) {
        let input = PairInputs {
            pos: &c.pos,
            vel: &c.vel,
            rho: &c.rho,
            pressure_term: &c.pterm,
            grid: &c.grid,
            physics: &c.physics,
        };
        let mut acc = vec![StoredVec3::new(1.0, 2.0, 3.0); c.pos.len()];
        let mut drho = vec![7.0; c.pos.len()];
        let pairs = fluid_pair_sums(&input, &mut acc, &mut drho);
        (acc, drho, pairs)
    }

    #[test]
    fn pair_sums_equal_eqs_3_and_5_summed_over_every_neighbour_of_every_particle() {
        assert_pair_sums_are_the_brute_sums(&cloud());
    }

    #[test]
    fn with_delta_sph_the_pair_sums_add_the_diffusion_and_the_artificial_viscosity() {
        let mut c = cloud();
        c.physics.gravity = Vec3::new(0.0, 0.0, -9.81);
        c.physics.diffusion = DensityDiffusion::Fourtakas { delta: 0.1 };
        // α = 0.05: α c0 h.
        c.physics.artificial_viscosity = 0.05 * c.physics.sound_speed * c.physics.kernel.h();
        assert_pair_sums_are_the_brute_sums(&c);
    }

    #[test]
    fn with_morris_viscous_term_the_pair_sums_take_it_along_the_relative_velocity() {
        let mut c = cloud();
        c.physics.viscous_term = ViscousTerm::Morris;
        // A viscosity large enough for the term to matter beside the pressure: μ = 10 Pa s.
        c.physics.viscous_coefficient = 2.0 * 10.0;
        assert_pair_sums_are_the_brute_sums(&c);
        c.physics.diffusion = DensityDiffusion::Molteni { delta: 0.1 };
        c.physics.artificial_viscosity = 0.05 * c.physics.sound_speed * c.physics.kernel.h();
        assert_pair_sums_are_the_brute_sums(&c);
    }

    /// Eqs. (3) and (5) per pair over every neighbour, with the diffusion of `brute_diffusion`
    /// and Monaghan's artificial viscosity where the cloud's physics has them.
    fn assert_pair_sums_are_the_brute_sums(c: &Cloud) {
        let (acc, drho, pairs) = pair_sums(c);
        let ph = &c.physics;
        let (m, radius) = (ph.mass, ph.kernel.radius());
        let mut brute_pairs = 0;
        let (pos, vel): (Vec<Vec3>, Vec<Vec3>) = (c.pos.iter().map(widen).collect(), c.vel.iter().map(widen).collect());
        let (rho, pterm): (Vec<Real>, Vec<Real>) =
            (c.rho.iter().map(|&r| r as Real).collect(), c.pterm.iter().map(|&p| p as Real).collect());
        // The sums are stored as `Stored`: compare to its precision (f32: 1e-6 of the largest
        // term added, as a pair term can be much larger than the sum).
        let tolerance = if std::mem::size_of::<Stored>() == 4 { 1e-5 } else { 1e-10 };
        for a in 0..pos.len() {
            let (mut f, mut d, mut f_scale, mut d_scale) = (Vec3::zeros(), 0.0, 1e-3, 1e-3);
            for b in (0..pos.len()).filter(|&b| b != a) {
                // Which pairs are neighbours is decided as the pair loop decides it, in `Stored`.
                if (c.pos[a] - c.pos[b]).norm_squared() >= (radius * radius) as Stored {
                    continue;
                }
                let rab = pos[a] - pos[b];
                let r2 = rab.norm_squared();
                brute_pairs += 1;
                let g = ph.kernel.grad_over_r(r2.sqrt());
                let vab = vel[a] - vel[b];
                let v_dot_r = vab.dot(&rab);
                d += m * v_dot_r * g;
                let (mut pi, along_v) = match ph.viscous_term {
                    ViscousTerm::Cleary => {
                        (-ph.viscous_coefficient * v_dot_r / (rho[a] * rho[b] * (r2 + ph.eta2)), Vec3::zeros())
                    }
                    // Morris et al.: a gains m (μa + μb)/(ρa ρb) (r·∇W)/(r² + η²) v_ab.
                    ViscousTerm::Morris => {
                        (0.0, vab * (m * ph.viscous_coefficient * r2 * g / (rho[a] * rho[b] * (r2 + ph.eta2))))
                    }
                };
                if v_dot_r < 0.0 {
                    pi -= ph.artificial_viscosity * v_dot_r / ((rho[a] + rho[b]) / 2.0 * (r2 + ph.eta2));
                }
                let term = rab * (m * (pterm[a] + pterm[b] + pi) * g) - along_v;
                f -= term;
                f_scale = Real::max(f_scale, term.norm());
                d_scale = Real::max(d_scale, (m * v_dot_r * g).abs());
            }
            let (diffusion, diffusion_scale) = brute_diffusion(c, a);
            d += diffusion;
            d_scale = Real::max(d_scale, diffusion_scale);
            let (got_f, got_d) = (widen(&acc[a]), drho[a] as Real);
            assert!((got_f - f).norm() < tolerance * f_scale, "particle {a}: {got_f:?} against {f:?}");
            assert!((got_d - d).abs() < tolerance * d_scale, "particle {a}: {got_d} against {d}");
        }
        assert_eq!(2 * pairs, brute_pairs);
        assert!(pairs > 1000);
    }

    /// The diffusion of δ-SPH, written out per pair: 2 δ h c0 Σ_b ψ_ab (∇W/r) m/ρ_b with
    /// ψ_ab = ρ_a − ρ_b, less ρ0 g·r_ab / c0² for Fourtakas et al.
    fn brute_diffusion(c: &Cloud, a: usize) -> (Real, Real) {
        let ph = &c.physics;
        let (h, c0, radius) = (ph.kernel.h(), ph.sound_speed, ph.kernel.radius());
        let (delta, hydrostatic) = match ph.diffusion {
            DensityDiffusion::None => return (0.0, 1e-3),
            DensityDiffusion::Molteni { delta } => (delta, false),
            DensityDiffusion::Fourtakas { delta } => (delta, true),
        };
        let (mut sum, mut scale) = (0.0, 1e-3);
        for b in (0..c.pos.len()).filter(|&b| b != a) {
            if (c.pos[a] - c.pos[b]).norm_squared() >= (radius * radius) as Stored {
                continue;
            }
            let rab = widen(&c.pos[a]) - widen(&c.pos[b]);
            let (rho_a, rho_b) = (c.rho[a] as Real, c.rho[b] as Real);
            let mut psi = rho_a - rho_b;
            if hydrostatic {
                psi -= ph.rho0 * ph.gravity.dot(&rab) / (c0 * c0);
            }
            let term = 2.0 * delta * h * c0 * psi * ph.kernel.grad_over_r(rab.norm()) * ph.mass / rho_b;
            sum += term;
            scale = Real::max(scale, term.abs());
        }
        (sum, scale)
    }

    #[test]
    fn density_diffusion_adds_its_laplacian_to_both_particles_of_a_pair_and_creates_no_volume() {
        let mut c = cloud();
        c.physics.gravity = Vec3::new(0.0, 0.0, -9.81);
        let (_, plain, _) = pair_sums(&c);
        let tolerance = if std::mem::size_of::<Stored>() == 4 { 2e-4 } else { 1e-9 };
        for diffusion in [DensityDiffusion::Molteni { delta: 0.1 }, DensityDiffusion::Fourtakas { delta: 0.1 }] {
            c.physics.diffusion = diffusion;
            let (_, with, _) = pair_sums(&c);
            let (mut volume_change, mut volume_scale) = (0.0, 0.0);
            for a in 0..c.pos.len() {
                let (expected, scale) = brute_diffusion(&c, a);
                let got = with[a] as Real - plain[a] as Real;
                assert!(
                    (got - expected).abs() < tolerance * scale,
                    "{diffusion:?}, particle {a}: {got} against {expected}"
                );
                volume_change += c.physics.mass / c.rho[a] as Real * got;
                volume_scale += (c.physics.mass / c.rho[a] as Real * got).abs();
            }
            // Σ_a (m/ρ_a) dρ_a/dt of the diffusion alone: zero but for rounding.
            assert!(volume_change.abs() < 1e-5 * volume_scale, "{diffusion:?}: {volume_change} of {volume_scale}");
            assert!(volume_scale > 0.0);
        }
    }

    #[test]
    fn pair_sums_do_not_depend_on_the_thread_count() {
        let c = cloud();
        let on = |threads| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool");
            pool.install(|| pair_sums(&c))
        };
        let (one, two) = (on(1), on(2));
        assert_eq!(one.2, two.2);
        assert!(one.0.iter().zip(&two.0).all(|(a, b)| a.map(Stored::to_bits) == b.map(Stored::to_bits)));
        assert!(one.1.iter().zip(&two.1).all(|(a, b)| a.to_bits() == b.to_bits()));
    }
}
