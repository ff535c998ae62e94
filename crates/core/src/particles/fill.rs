//! Filling a scene: the fluid lattice, the boundary layers of every body, and the report.

use crate::math::{Aabb, Real, Solid};
use crate::scene::{BodyId, BodyKind, BoundaryLayout, Scene};

use super::filled::{BodyCount, FillReport, FillWarning, FilledParticles};
use super::lattice::FluidLattice;
use super::layer::BodyLayer;
use super::mesh_shell::mesh_shells;
use super::symmetry_walls::{whole_solid, whole_tank, within_reach};
use super::wall_shells::{cylinder_shells, gate_shells, obstacle_shells, prism_shells, tank_shells};
use super::water_volume::{curved_solids_water_volume, exact_water_volume};

/// A layer tag is a `u8`.
const MAX_LAYERS: usize = u8::MAX as usize + 1;

/// How near a wall a lattice point may stand, in spacings: nearer, more than a quarter of its
/// cell lies inside the solid. The lattice is anchored at the tank's low corner, so any other
/// face (an obstacle's, a gate's, the tank's far faces when its size is not a whole number of
/// spacings) can cut a row at any gap; at 14 mm Test 1 had rows 0.07 spacings off the tank's
/// far side wall and the column's face, which the repulsive wall blew off at 8 m/s on step 1
/// and through which the modern scheme leaked at 0.29 s. A quarter leaves the rows of the
/// commensurate cases (gap 0.5) and of 12 mm Test 1 (0.33) where they are.
const WALL_CLEARANCE: Real = 0.25;

/// Fills `scene` with fluid and boundary particles laid out as `layout` asks. Pure; never
/// panics: what it cannot place is left out and said in the report's warnings.
pub fn fill(scene: &Scene, layout: &BoundaryLayout) -> FilledParticles {
    let plan = FillPlan::new(scene, layout);
    let mut out = FilledParticles::default();
    if let Some(lattice) = &plan.lattice {
        let _ = out.fluid.positions.try_reserve(usize::try_from(lattice.count()).unwrap_or(0));
        lattice.fill(&mut out.fluid.positions);
        if !plan.curved.is_empty() {
            out.fluid.positions.retain(|p| !plan.curved.iter().any(|s| s.contains(p)));
        }
    }
    let boundary = &mut out.boundary;
    let mut boundary_counts = Vec::with_capacity(plan.bodies.len());
    for (body, shells) in &plan.bodies {
        let before = boundary.len();
        for shell in shells {
            shell.for_each(|p, n| {
                boundary.positions.push(p);
                boundary.normals.push(n);
                boundary.body.push(*body);
                boundary.layer.push(shell.layer());
            });
        }
        boundary_counts.push(BodyCount { body: *body, count: boundary.len() - before });
    }
    out.report = plan.report(out.fluid.positions.len(), boundary_counts);
    out
}

/// The (fluid, boundary) particle counts `fill` would produce, in closed form and without
/// allocating particles, so absurd counts can be refused first. Saturates at `usize::MAX`.
pub fn estimate_counts(scene: &Scene, layout: &BoundaryLayout) -> (usize, usize) {
    let plan = FillPlan::new(scene, layout);
    let fluid = plan.lattice.as_ref().map_or(0, |lattice| lattice.count().saturating_sub(plan.curved_fluid(lattice)));
    let boundary =
        plan.bodies.iter().flat_map(|(_, shells)| shells.iter().map(BodyLayer::count)).fold(0u64, u64::saturating_add);
    let to_usize = |n: u64| usize::try_from(n).unwrap_or(usize::MAX);
    (to_usize(fluid), to_usize(boundary))
}

/// What to place, decided once and shared by `fill` and `estimate_counts` so they agree exactly.
struct FillPlan {
    dp: Real,
    water_volume: Real,
    lattice: Option<FluidLattice>,
    /// The curved solids grown by the wall clearance: the lattice holds boxes only, and the
    /// fill leaves out the points these hold.
    curved: Vec<Solid>,
    bodies: Vec<(BodyId, Vec<BodyLayer>)>,
    warnings: Vec<FillWarning>,
}

impl FillPlan {
    fn new(scene: &Scene, layout: &BoundaryLayout) -> Self {
        let dp = scene.solver.spacing;
        let tank = scene.tank.shape;
        let water: Vec<Aabb> = scene.water.iter().map(|w| w.region).collect();
        let solids: Vec<Aabb> = scene
            .obstacles()
            .filter_map(|(_, shape)| shape.as_box().copied())
            // A gate normal to z is not one the model describes; `gate_shells` skips it too.
            .chain(scene.gates().filter(|(_, g)| g.axis <= 1).filter_map(|(_, g)| g.solid(&tank, dp, layout)))
            .collect();
        let curved: Vec<Solid> = scene.obstacles().map(|(_, s)| s.clone()).filter(|s| s.as_box().is_none()).collect();
        let mut plan = FillPlan {
            dp,
            water_volume: exact_water_volume(&tank, &water, &solids)
                - curved_solids_water_volume(&tank, &water, &solids, &curved),
            lattice: None,
            curved: Vec::new(),
            bodies: Vec::new(),
            warnings: Vec::new(),
        };
        if !(dp > 0.0 && dp.is_finite()) {
            plan.warnings.push(FillWarning::InvalidSpacing(dp));
            return plan;
        }
        let clearance = WALL_CLEARANCE * dp;
        let kept_off: Vec<Aabb> = solids.iter().map(|s| s.expanded(clearance)).collect();
        let water = kept_off_tank_walls(scene, &water, clearance);
        plan.lattice = Some(FluidLattice::new(&tank, dp, &water, &kept_off));
        plan.curved = curved.iter().map(|s| s.expanded(clearance)).collect();
        let layers = layout.layers.min(MAX_LAYERS);
        if layers < layout.layers {
            plan.warnings.push(FillWarning::TooManyLayers { wanted: layout.layers, placed: layers });
        }
        let depths: Vec<Real> = (0..layers).map(|k| (layout.first_layer_depth + k as Real) * dp).collect();
        // A half scene's walls are those of the whole, kept within reach of the half's fluid.
        let planes = &scene.symmetry;
        let whole = whole_tank(&scene.tank, planes);
        let reach = 2.0 * scene.solver.smoothing_length + dp;
        for (i, body) in scene.bodies.iter().enumerate() {
            let id = BodyId(i);
            let shells = match &body.kind {
                BodyKind::Tank => boxes(tank_shells(&whole, dp, &depths, 2.0 * scene.solver.smoothing_length + dp)),
                BodyKind::Obstacle { shape } => {
                    let shells: Vec<BodyLayer> = match shape {
                        Solid::Box(shape) => {
                            boxes(obstacle_shells(&whole_solid(shape, planes, 1e-9 * dp), &whole.shape, dp, &depths))
                        }
                        // A cylinder is written whole in a half scene too (its axis on the plane).
                        Solid::Cylinder(c) => {
                            cylinder_shells(c, &whole.shape, dp, &depths).into_iter().map(BodyLayer::Cylinder).collect()
                        }
                        Solid::Prism(p) => {
                            prism_shells(p, &whole.shape, dp, &depths).into_iter().map(BodyLayer::Prism).collect()
                        }
                        Solid::Mesh(m) => {
                            mesh_shells(m, &whole.shape, dp, &depths).into_iter().map(BodyLayer::Mesh).collect()
                        }
                    };
                    if shells.len() < layers {
                        plan.warnings.push(FillWarning::ObstacleTooThin {
                            body: id,
                            name: body.name.clone(),
                            placed: shells.len(),
                            wanted: layers,
                        });
                    }
                    shells
                }
                BodyKind::Gate(gate) => boxes(gate_shells(gate, &whole.shape, dp, &depths)),
            };
            let shells: Vec<BodyLayer> = shells.into_iter().map(|s| within_reach(s, planes, reach)).collect();
            // A 2D scene's walls are lines in the x-z plane: one sample across y, on no face.
            let shells = match scene.dimension.is_plane() {
                true => shells.into_iter().map(BodyLayer::in_plane).collect(),
                false => shells,
            };
            plan.bodies.push((id, shells));
        }
        plan
    }

    /// The points of `lattice` that the curved solids hold (each once), which `fill` leaves out.
    fn curved_fluid(&self, lattice: &FluidLattice) -> u64 {
        let Some(first) = self.curved.first() else { return 0 };
        let region = self.curved.iter().fold(first.bounds(), |r, s| {
            let b = s.bounds();
            Aabb { min: r.min.inf(&b.min), max: r.max.sup(&b.max) }
        });
        // Visiting the points costs their number: past 5·10⁷ (a spacing no run would take, which
        // the caller refuses) the solids' volume over the cell's stands for them.
        if region.volume() / self.dp.powi(3) > 5e7 {
            let volume: Real = self.curved.iter().map(Solid::volume).sum();
            return (volume / self.dp.powi(3)).min(u64::MAX as Real) as u64;
        }
        lattice.count_within(&region, |p| self.curved.iter().any(|s| s.contains(p)))
    }

    fn report(self, fluid_count: usize, boundary_counts: Vec<BodyCount>) -> FillReport {
        let expected = if self.dp > 0.0 { self.water_volume / self.dp.powi(3) } else { 0.0 };
        let difference = if expected > 0.0 { (fluid_count as Real - expected) / expected } else { 0.0 };
        FillReport {
            fluid_count,
            boundary_counts,
            water_volume: self.water_volume,
            expected_fluid_count: expected,
            fluid_count_relative_difference: difference,
            warnings: self.warnings,
        }
    }
}

fn boxes(shells: Vec<super::shell::LayerShell>) -> Vec<BodyLayer> {
    shells.into_iter().map(BodyLayer::Box).collect()
}

/// The water boxes without their points nearer than `clearance` to a far face of the tank that
/// is a wall (the near faces stand half a spacing off the lattice): not a symmetry plane, not
/// a periodic face, not the open top.
fn kept_off_tank_walls(scene: &Scene, water: &[Aabb], clearance: Real) -> Vec<Aabb> {
    let tank = &scene.tank;
    let is_wall = |axis: usize| {
        let mirror = scene.symmetry.iter().any(|p| p.axis == axis && p.inward < 0.0);
        let open = match axis {
            0 => tank.periodic_x,
            1 => scene.dimension.is_plane(),
            _ => tank.open_top,
        };
        !mirror && !open
    };
    water
        .iter()
        .map(|w| {
            let mut kept = *w;
            for axis in (0..3).filter(|&a| is_wall(a)) {
                kept.max[axis] = kept.max[axis].min(tank.shape.max[axis] - clearance);
            }
            kept
        })
        .collect()
}
