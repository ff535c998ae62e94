//! One pass over the fluid's end-of-step state that gathers everything the monitor judges:
//! values that are not finite, the largest density error (against ρ0, and against the density at
//! rest at each particle's depth), particles outside the domain or
//! through a wall, and the mechanical energy. Chunks of fixed size are reduced in order, so the
//! census (and what the monitor decides from it) is the same on any number of threads.

use rayon::prelude::*;

use super::hydrostatic::WaterColumns;
use super::walls::WallSurfaces;
use crate::math::{widen, Aabb, Real, Vec3};
use crate::solver::{is_own, FluidState};

/// Particles per chunk of the parallel pass.
const CHUNK: usize = 4096;

/// What one pass found. Particle indices are positions in the state's current (cell) order.
/// Halo copies (`solver/halo.rs`) are not counted: each subdomain counts its own particles, and
/// the censuses of all subdomains combine into the whole's (`combine`; the indices stay each
/// subdomain's own).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Census {
    /// The first particle with a position, velocity or density that is not finite.
    pub non_finite: Option<usize>,
    /// The largest |ρ/ρ0 − 1| and the particle that has it: how far from incompressible.
    pub density_error: (Real, usize),
    /// The largest |ρ/ρ_h − 1|, ρ_h the density at rest at the particle's depth, and the
    /// particle that has it: the compression the flow adds to the water's own weight. Only
    /// particles that may be past `Bounds::departure_floor` are looked at (0 if none is).
    pub departure_from_rest: (Real, usize),
    /// How many particles are past the density limit.
    pub beyond_density_limit: usize,
    /// How many particles are outside the domain, and the first.
    pub outside: (usize, Option<usize>),
    /// How many particles are through a wall, and the first with its body.
    pub crossed: (usize, Option<(usize, u32)>),
    /// Σ ½ |v|² and Σ −g·r, per unit particle mass [J/kg].
    pub kinetic: Real,
    pub potential: Real,
}

impl Census {
    /// Two censuses as one: the first non-finite value, the largest errors, counts and energies
    /// added. Chunks of one pass, or the subdomains of one scene.
    pub fn combine(mut self, other: Census) -> Census {
        self.non_finite = self.non_finite.or(other.non_finite);
        if other.density_error.0 > self.density_error.0 {
            self.density_error = other.density_error;
        }
        if other.departure_from_rest.0 > self.departure_from_rest.0 {
            self.departure_from_rest = other.departure_from_rest;
        }
        self.beyond_density_limit += other.beyond_density_limit;
        self.outside = (self.outside.0 + other.outside.0, self.outside.1.or(other.outside.1));
        self.crossed = (self.crossed.0 + other.crossed.0, self.crossed.1.or(other.crossed.1));
        self.kinetic += other.kinetic;
        self.potential += other.potential;
        self
    }
}

/// What the census compares against.
pub struct Bounds<'a> {
    pub rho0: Real,
    /// |ρ/ρ0 − 1| past which a particle is counted.
    pub density_limit: Real,
    /// The hydrostatic density of each particle's depth, and the free surface it is read from
    /// (empty: the departure from rest is not watched).
    pub columns: &'a WaterColumns,
    pub surface: &'a [Real],
    /// Only a departure from rest above this is of interest (the warning level): a particle
    /// that cannot be past it, by a bound that needs no column, is not looked up.
    pub departure_floor: Real,
    pub gravity: Vec3,
    pub domain: &'a Aabb,
    pub walls: &'a WallSurfaces,
    /// Which particles are halo copies, not counted (empty: none is).
    pub halo: &'a [bool],
}

/// Count `fluid`'s end-of-step state (`pos`, `vel`, `rho`).
pub fn take(fluid: &FluidState, bounds: &Bounds) -> Census {
    let parts: Vec<Census> = fluid
        .pos
        .par_chunks(CHUNK)
        .zip(fluid.vel.par_chunks(CHUNK))
        .zip(fluid.rho.par_chunks(CHUNK))
        .enumerate()
        .map(|(c, ((pos, vel), rho))| chunk(c * CHUNK, pos, vel, rho, bounds))
        .collect();
    parts.into_iter().fold(Census::default(), Census::combine)
}

fn chunk(first: usize, pos: &[Vec3], vel: &[crate::math::StoredVec3], rho: &[Real], b: &Bounds) -> Census {
    let mut c = Census::default();
    let (watching, largest_factor) = (!b.surface.is_empty(), b.columns.largest_factor());
    let halo = b.halo.get(first..first + pos.len()).unwrap_or(&[]);
    for (k, ((p, v), &r)) in pos.iter().zip(vel).zip(rho).enumerate() {
        if !is_own(halo, k) {
            continue;
        }
        let i = first + k;
        let v = widen(v);
        let finite = p.iter().all(|x| x.is_finite()) && v.iter().all(|x| x.is_finite()) && r.is_finite();
        if !finite {
            c.non_finite = c.non_finite.or(Some(i));
            continue;
        }
        let error = (r / b.rho0 - 1.0).abs();
        if error > c.density_error.0 {
            c.density_error = (error, i);
        }
        // ρ0 ≤ ρ_h ≤ ρ0 f_max, so |ρ/ρ_h − 1| ≤ max(ρ/ρ0 − 1, 1 − ρ/(ρ0 f_max)).
        let ratio = r / b.rho0;
        if watching && (ratio - 1.0).max(1.0 - ratio / largest_factor) > b.departure_floor {
            let departure = (ratio / b.columns.rest_density_factor(b.surface, p) - 1.0).abs();
            if departure > c.departure_from_rest.0 {
                c.departure_from_rest = (departure, i);
            }
        }
        c.beyond_density_limit += usize::from(error > b.density_limit);
        if !b.domain.contains_closed(p, 0.0) {
            c.outside = (c.outside.0 + 1, c.outside.1.or(Some(i)));
        } else if let Some(body) = b.walls.crossed(p) {
            c.crossed = (c.crossed.0 + 1, c.crossed.1.or(Some((i, body))));
        }
        c.kinetic += 0.5 * v.norm_squared();
        c.potential -= b.gravity.dot(p);
    }
    c
}
