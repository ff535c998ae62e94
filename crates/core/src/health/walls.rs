//! Which side of its walls a fluid particle is on. A particle is through a wall when it lies
//! behind the wall's surface by more than the depth of the first layer of boundary particles
//! (the boundary model's own layout): it has passed the particles that should have held it.
//! The tank holds fluid inside (its floor and sides, and its lid when closed), an obstacle
//! keeps it outside. Gates are not watched: water may stand on both sides of a plate (the bed
//! of SPHERIC Test 1 runs under and past it), so "behind" is not defined by position alone.

use crate::math::{Aabb, Real, Solid, Vec3};
use crate::scene::{BodyKind, BodyPose, BoundaryLayout, Scene};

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
    /// The pose of each obstacle that turns (by the index of `obstacles`; `None` for the others):
    /// its shape stays the rest one, points are taken back to it.
    turned: Vec<Option<BodyPose>>,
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
            turned: vec![None; obstacles.len()],
            tank: scene.tank.shape,
            tank_body: scene.tank.body.0 as u32,
            open_top: scene.tank.open_top,
            obstacles,
            depth: layout.first_layer_depth * scene.solver.spacing,
        }
    }

    /// Put the moving obstacles where they now stand: (body index, pose).
    pub fn follow(&mut self, poses: &[(usize, BodyPose)]) {
        for &(body, pose) in poses {
            if let Some(k) = self.obstacles.iter().position(|(b, _)| *b as usize == body) {
                match pose {
                    BodyPose::Shifted { offset, .. } => self.obstacles[k].1 = self.rest[k].translated(&offset),
                    BodyPose::Turned(_) => self.turned[k] = Some(pose),
                }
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
        // A turned obstacle is its rest shape with the point taken back to the rest pose.
        let inside = |k: usize, b: &Solid| match &self.turned[k] {
            Some(pose) => b.inside_by(&pose.unplace(p), d),
            None => b.inside_by(p, d),
        };
        self.obstacles.iter().enumerate().find(|(k, (_, b))| inside(*k, b)).map(|(_, (body, _))| *body)
    }
}

/// The body nearest to `p` and the distance to its surface [m], for a report's "where": the
/// tank's nearest face from inside, an obstacle's or a gate's box from outside (0 inside).
/// Moving bodies stand where `gate_lifts` and `poses` (each moving obstacle's) put them.
pub fn nearest_body(
    scene: &Scene,
    gate_lifts: &[(usize, Real)],
    poses: &[(usize, BodyPose)],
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
        // A turned obstacle: its rest shape, and the point taken back to the rest pose (a
        // rotation keeps distances).
        let mut at = *p;
        let shape = match &body.kind {
            BodyKind::Obstacle { shape } => match poses.iter().find(|(b, _)| *b == i) {
                Some((_, BodyPose::Shifted { offset, .. })) => shape.translated(offset),
                Some((_, pose)) => {
                    at = pose.unplace(p);
                    shape.clone()
                }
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
        let outside = shape.distance_outside(&at);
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
            turned: vec![None],
            depth: 0.005,
        }
    }

    #[test]
    fn a_moving_obstacle_is_watched_where_it_stands() {
        let mut w = walls(true);
        let p = Vec3::new(0.45, 0.25, 0.25);
        assert_eq!(w.crossed(&p), Some(1));
        w.follow(&[(1, BodyPose::Shifted { offset: Vec3::new(0.2, 0.0, 0.0), velocity: Vec3::zeros() })]);
        assert_eq!(w.crossed(&p), None);
        assert_eq!(w.crossed(&Vec3::new(0.65, 0.25, 0.25)), Some(1));
    }

    #[test]
    fn a_turned_obstacle_is_watched_where_it_stands() {
        let mut w = walls(true);
        // The column (x 0.4-0.5, z 0-0.5) tipped by 0.5 rad towards +x about its foot's
        // face line (0.5, y, 0): its top now leans over x = 0.5 + 0.5 sin 0.5 = 0.74.
        let tipped = crate::scene::Turn::new(Vec3::new(0.5, 0.0, 0.0), Vec3::y(), 0.5, 0.0);
        w.follow(&[(1, BodyPose::Turned(tipped))]);
        assert_eq!(w.crossed(&Vec3::new(0.45, 0.25, 0.45)), None, "where its top stood");
        let inside_top = tipped.place(&Vec3::new(0.45, 0.25, 0.45));
        assert!(inside_top.x > 0.6, "{inside_top}");
        assert_eq!(w.crossed(&inside_top), Some(1), "where its top now stands");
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
