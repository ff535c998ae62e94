//! Where the grids lie: the domain particles can reach, and the fluid grid's part of it.

use crate::math::{Aabb, Real};
use crate::scene::Scene;

/// Where particles can be: the tank with its boundary layers, and above an open top room for
/// splashes. Particles beyond are clamped into the border cells, never lost.
pub fn grid_domain(scene: &Scene, dp: Real) -> Aabb {
    let tank = scene.tank.shape;
    let mut domain = tank.expanded(6.0 * dp);
    if scene.tank.open_top {
        domain.max.z += 0.5 * (tank.max.z - tank.min.z);
    }
    // A gate may be lifted clear of the tank.
    if scene.gates_move() {
        domain.max.z = domain.max.z.max(2.0 * tank.max.z - tank.min.z + 6.0 * dp);
    }
    // A 2D scene is one slab thick: one row of cells across y.
    if scene.dimension.is_plane() {
        (domain.min.y, domain.max.y) = (tank.min.y, tank.max.y);
    }
    domain
}

/// The fluid's grid: `domain` cut down in height to where the water can climb, the top of the
/// highest water volume plus the rise of the scene's expected maximum speed, v²/2g (for a dam
/// break, as high again as the column), plus a cell. A splash above it is clamped into the top
/// row of cells: found all the same, only slower. Test 1 at 12 mm: 23 rows of cells instead of 53.
pub(super) fn fluid_grid_domain(scene: &Scene, domain: &Aabb, cell: Real) -> Aabb {
    let g = scene.solver.gravity.norm().max(1e-12);
    let water_top = scene.water.iter().map(|w| w.region.max.z).fold(scene.tank.shape.min.z, Real::max);
    let reach = water_top + scene.fluid.max_speed.powi(2) / (2.0 * g) + cell;
    let mut fluid = *domain;
    fluid.max.z = fluid.max.z.min(reach).max(fluid.min.z + cell);
    fluid
}
