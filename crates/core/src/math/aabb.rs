//! Axis-aligned boxes: the shape of every solid and water volume, and the queries on them.

use super::{Real, Vec3};

/// An axis-aligned box `[min, max]`, the shape of tanks, obstacles, water blocks and gates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb {
    pub min: Vec3,
    pub max: Vec3,
}

impl Aabb {
    /// A box from two opposite corners, in any order.
    pub fn new(a: Vec3, b: Vec3) -> Self {
        Aabb { min: a.inf(&b), max: a.sup(&b) }
    }

    /// The eight corners; corner i takes max along x where bit 1 of i is set, along y bit 2,
    /// along z bit 4.
    pub fn corners(&self) -> [Vec3; 8] {
        std::array::from_fn(|i| {
            let pick = |bit: usize, lo: Real, hi: Real| if i & bit == 0 { lo } else { hi };
            Vec3::new(pick(1, self.min.x, self.max.x), pick(2, self.min.y, self.max.y), pick(4, self.min.z, self.max.z))
        })
    }

    /// Edge lengths along x, y and z.
    pub fn size(&self) -> Vec3 {
        self.max - self.min
    }

    pub fn volume(&self) -> Real {
        let s = self.size();
        s.x * s.y * s.z
    }

    /// True when `p` lies in the half-open box `[min, max)`; lattice points on a shared face
    /// then belong to exactly one of two touching boxes.
    pub fn contains_half_open(&self, p: &Vec3) -> bool {
        (0..3).all(|i| p[i] >= self.min[i] && p[i] < self.max[i])
    }

    /// True when `p` lies in the closed box, allowing `tol` outside each face.
    pub fn contains_closed(&self, p: &Vec3, tol: Real) -> bool {
        (0..3).all(|i| p[i] >= self.min[i] - tol && p[i] <= self.max[i] + tol)
    }

    /// True when `other` lies inside this box, allowing `tol` outside each face.
    pub fn contains_box(&self, other: &Aabb, tol: Real) -> bool {
        self.contains_closed(&other.min, tol) && self.contains_closed(&other.max, tol)
    }

    /// The common part of two boxes, if it has positive volume.
    pub fn intersection(&self, other: &Aabb) -> Option<Aabb> {
        let min = self.min.sup(&other.min);
        let max = self.max.inf(&other.max);
        ((0..3).all(|i| max[i] > min[i])).then_some(Aabb { min, max })
    }

    /// The box grown by `d` on every face (shrunk when `d` is negative).
    pub fn expanded(&self, d: Real) -> Aabb {
        let e = Vec3::repeat(d);
        Aabb { min: self.min - e, max: self.max + e }
    }
}
