//! Which side of its walls a fluid particle is on. A particle is through a wall when it lies
//! behind the wall's surface by more than the depth of the first layer of boundary particles
//! (the boundary model's own layout): it has passed the particles that should have held it.
//! The tank holds fluid inside (its floor and sides, and its lid when closed), an obstacle
//! keeps it outside. Gates are not watched: water may stand on both sides of a plate (the bed
//! of SPHERIC Test 1 runs under and past it), so "behind" is not defined by position alone.

use crate::math::{Aabb, Real, Solid, Vec3};
use crate::scene::{BodyKind, BoundaryLayout, Scene};

/// The wall surfaces of a scene that the monitor checks particles against.
#[derive(Debug, Clone)]
pub struct WallSurfaces {
    tank: Aabb,
    tank_body: u32,
    open_top: bool,
    /// (body index, shape) of every obstacle, where it now stands.
    obstacles: Vec<(u32, Solid)>,
    /// The obstacles' shapes at t = 0, which moving obstacles are displaced from.
    rest: Vec<Solid>,
    /// How far behind a surface a particle may be before it counts as through [m].
    depth: Real,
}

impl WallSurfaces {
    pub fn new(scene: &Scene, layout: &BoundaryLayout) -> Self {
        let obstacles: Vec<(u32, Solid)> = scene
            .bodies
            .iter()
            .enumerate()
            .filter_map(|(i, b)| match &b.kind {
                BodyKind::Obstacle { shape } => Some((i as u32, shape.clone())),
                _ => None,
            })
            .collect();
        let rest = obstacles.iter().map(|(_, b)| b.clone()).collect();
        WallSurfaces {
            rest,
            tank: scene.tank.shape,
            tank_body: scene.tank.body.0 as u32,
            open_top: scene.tank.open_top,
            obstacles,
            depth: layout.first_layer_depth * scene.solver.spacing,
        }
    }

    /// Put the moving obstacles where they now stand: (body index, displacement from t = 0).
    pub fn follow(&mut self, offsets: &[(usize, Vec3)]) {
        for &(body, d) in offsets {
            if let Some(k) = self.obstacles.iter().position(|(b, _)| *b as usize == body) {
                self.obstacles[k].1 = self.rest[k].translated(&d);
            }
        }
    }

    /// The body whose wall `p` has gone through, if any.
    pub fn crossed(&self, p: &Vec3) -> Option<u32> {
        let (lo, hi, d) = (self.tank.min, self.tank.max, self.depth);
        let below_or_beside = p.x < lo.x - d || p.x > hi.x + d || p.y < lo.y - d || p.y > hi.y + d || p.z < lo.z - d;
        if below_or_beside || (!self.open_top && p.z > hi.z + d) {
            return Some(self.tank_body);
        }
        self.obstacles.iter().find(|(_, b)| b.inside_by(p, d)).map(|(body, _)| *body)
    }
}

/// The body nearest to `p` and the distance to its surface [m], for a report's "where": the
/// tank's nearest face from inside, an obstacle's or a gate's box from outside (0 inside).
/// Moving bodies stand where `gate_lifts` and `offsets` (each moving obstacle's displacement)
/// put them.
pub fn nearest_body(
    scene: &Scene,
    gate_lifts: &[(usize, Real)],
    offsets: &[(usize, Vec3)],
    p: &Vec3,
) -> (String, Real) {
    let tank = scene.tank.shape;
    let mut faces = vec![p.x - tank.min.x, tank.max.x - p.x, p.y - tank.min.y, tank.max.y - p.y, p.z - tank.min.z];
    if !scene.tank.open_top {
        faces.push(tank.max.z - p.z);
    }
    let tank_distance = faces.into_iter().fold(Real::INFINITY, Real::min).abs();
    let mut best = (scene.body(scene.tank.body).name.clone(), tank_distance);
    for (i, body) in scene.bodies.iter().enumerate() {
        let shape = match &body.kind {
            BodyKind::Obstacle { shape } => match offsets.iter().find(|(b, _)| *b == i) {
                Some(&(_, d)) => shape.translated(&d),
                None => shape.clone(),
            },
            BodyKind::Gate(g) => {
                let Some(lift) = gate_lifts.iter().find(|(b, _)| *b == i).map(|g| g.1) else { continue };
                let mut min = tank.min;
                let mut max = tank.max;
                min[g.axis] = g.position;
                max[g.axis] = g.position;
                (min.z, max.z) = (tank.min.z + lift, g.top + lift);
                Solid::Box(Aabb::new(min, max))
            }
            BodyKind::Tank => continue,
        };
        let outside = shape.distance_outside(p);
        if outside < best.1 {
            best = (body.name.clone(), outside);
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    fn walls(open_top: bool) -> WallSurfaces {
        let column = Aabb::new(Vec3::new(0.4, 0.2, 0.0), Vec3::new(0.5, 0.3, 0.5));
        WallSurfaces {
            tank: Aabb::new(Vec3::zeros(), Vec3::new(1.0, 0.5, 0.5)),
            tank_body: 0,
            open_top,
            obstacles: vec![(1, Solid::Box(column))],
            rest: vec![Solid::Box(column)],
            depth: 0.005,
        }
    }

    #[test]
    fn a_moving_obstacle_is_watched_where_it_stands() {
        let mut w = walls(true);
        let p = Vec3::new(0.45, 0.25, 0.25);
        assert_eq!(w.crossed(&p), Some(1));
        w.follow(&[(1, Vec3::new(0.2, 0.0, 0.0))]);
        assert_eq!(w.crossed(&p), None);
        assert_eq!(w.crossed(&Vec3::new(0.65, 0.25, 0.25)), Some(1));
    }

    #[test]
    fn a_particle_is_through_a_wall_only_past_the_first_layer_depth() {
        let w = walls(true);
        assert_eq!(w.crossed(&Vec3::new(0.2, 0.1, 0.1)), None, "in the water");
        assert_eq!(w.crossed(&Vec3::new(0.2, 0.1, -0.004)), None, "behind the floor, in front of its particles");
        assert_eq!(w.crossed(&Vec3::new(0.2, 0.1, -0.006)), Some(0), "below the floor's particles");
        assert_eq!(w.crossed(&Vec3::new(1.006, 0.1, 0.1)), Some(0), "through a side wall");
        assert_eq!(w.crossed(&Vec3::new(0.2, 0.1, 0.8)), None, "above an open top: a splash");
        assert_eq!(walls(false).crossed(&Vec3::new(0.2, 0.1, 0.8)), Some(0), "through a lid");
        assert_eq!(w.crossed(&Vec3::new(0.45, 0.25, 0.1)), Some(1), "inside the column");
        assert_eq!(w.crossed(&Vec3::new(0.403, 0.25, 0.1)), None, "at the column's face");
    }
}
