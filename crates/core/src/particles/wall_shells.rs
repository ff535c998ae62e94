//! Where each body's boundary layers lie: layer k sits `d_k = (first_layer_depth + k) dp` behind
//! the wall surface, on the side away from the fluid.

use crate::math::{Aabb, Cylinder, Prism, Real, Vec3};
use crate::scene::{Gate, GateMotion, Tank};

use super::axis_samples::AxisSamples;
use super::cylinder_shell::CylinderShell;
use super::prism_shell::PrismShell;
use super::shell::{LayerShell, NormalRule};

/// The tank's layers: the surface of the tank grown by `d_k` on every present face. An open top
/// has no face, and its walls stop at the tank's top instead of growing upward. A periodic x
/// axis has no x faces: the walls along it run `beyond` past both ends, on the fluid's lattice
/// (x = min + (i + ½) dp), so that what lies past one end is what lies inside the other.
pub(crate) fn tank_shells(tank: &Tank, dp: Real, depths: &[Real], beyond: Real) -> Vec<LayerShell> {
    let (min, max) = (tank.shape.min, tank.shape.max);
    let along_x = |d: Real| match tank.periodic_x {
        false => AxisSamples::spanning(min.x - d, max.x + d, dp, true, true),
        true => {
            let past = (beyond / dp).ceil() * dp;
            AxisSamples::spanning(min.x + 0.5 * dp - past, max.x - 0.5 * dp + past, dp, false, false)
        }
    };
    layers(depths)
        .map(|(layer, d)| {
            let top = if tank.open_top { max.z } else { max.z + d };
            let axes = [
                along_x(d),
                AxisSamples::spanning(min.y - d, max.y + d, dp, true, true),
                AxisSamples::spanning(min.z - d, top, dp, true, !tank.open_top),
            ];
            LayerShell { layer, axes, normals: NormalRule::IntoBox }
        })
        .collect()
}

/// An obstacle's layers: its surface shrunk by `d_k`, without the faces that lie on a tank wall
/// (no fluid can reach them), clipped to the tank. Layers stop where the shrunk box would be
/// thinner than half a spacing (its opposite faces would overlap), so fewer may come back.
pub(crate) fn obstacle_shells(shape: &Aabb, tank: &Aabb, dp: Real, depths: &[Real]) -> Vec<LayerShell> {
    let tol = 1e-9 * dp;
    let on_tank_wall = |c: Real, a: usize| (c - tank.min[a]).abs() <= tol || (c - tank.max[a]).abs() <= tol;
    let faces = [0, 1, 2].map(|a| (!on_tank_wall(shape.min[a], a), !on_tank_wall(shape.max[a], a)));
    let mut shells = Vec::new();
    for (layer, d) in layers(depths) {
        let spans = [0, 1, 2].map(|a| {
            let (low_face, high_face) = faces[a];
            let lo = shape.min[a] + if low_face { d } else { 0.0 };
            let hi = shape.max[a] - if high_face { d } else { 0.0 };
            (lo, hi)
        });
        if spans.iter().any(|&(lo, hi)| (hi - lo).is_nan() || hi - lo < 0.5 * dp) {
            break;
        }
        let axes = [0, 1, 2].map(|a| {
            let (lo, hi) = spans[a];
            AxisSamples::spanning(lo, hi, dp, faces[a].0, faces[a].1).clipped(tank.min[a] - tol, tank.max[a] + tol)
        });
        shells.push(LayerShell { layer, axes, normals: NormalRule::OutOfBox });
    }
    shells
}

/// A cylinder's layers: tubes `d_k` inside its curved side, with discs `d_k` inside each end
/// that does not lie on a tank wall, clipped to the tank. Layers stop where the tube would be
/// thinner than half a spacing, so fewer may come back.
pub(crate) fn cylinder_shells(cylinder: &Cylinder, tank: &Aabb, dp: Real, depths: &[Real]) -> Vec<CylinderShell> {
    let tol = 1e-9 * dp;
    let a = cylinder.axis;
    let (lo, hi) = cylinder.ends();
    let caps = (lo > tank.min[a] + tol, hi < tank.max[a] - tol);
    let keep = tank.expanded(tol);
    layers(depths).map_while(|(layer, d)| CylinderShell::new(layer, cylinder, d, caps, dp, keep)).collect()
}

/// A prism's layers: its outline moved in by `d_k`, without the edges that lie on a tank wall,
/// clipped to the tank. Layers stop where the outline at that depth is empty.
pub(crate) fn prism_shells(prism: &Prism, tank: &Aabb, dp: Real, depths: &[Real]) -> Vec<PrismShell> {
    layers(depths).map_while(|(layer, d)| PrismShell::new(layer, prism, d, dp, tank)).collect()
}

/// A gate's layers: plates normal to its axis at `position + layer_side d_k`, across the whole
/// tank and from the floor to the gate's top, clipped to the tank. None for an instant gate,
/// which is gone at t = 0.
pub(crate) fn gate_shells(gate: &Gate, tank: &Aabb, dp: Real, depths: &[Real]) -> Vec<LayerShell> {
    if gate.motion == GateMotion::Instant || gate.axis > 1 {
        return Vec::new();
    }
    let tol = 1e-9 * dp;
    let side = if gate.layer_side < 0.0 { -1.0 } else { 1.0 };
    let across = 1 - gate.axis;
    let mut normal = Vec3::zeros();
    normal[gate.axis] = -side;
    layers(depths)
        .map(|(layer, d)| {
            let mut axes = [AxisSamples::single(gate.position + side * d); 3];
            axes[across] = AxisSamples::spanning(tank.min[across], tank.max[across], dp, false, false);
            axes[2] = AxisSamples::spanning(tank.min.z, gate.top, dp, false, false);
            let axes = [0, 1, 2].map(|a| axes[a].clipped(tank.min[a] - tol, tank.max[a] + tol));
            LayerShell { layer, axes, normals: NormalRule::Fixed(normal) }
        })
        .collect()
}

/// (layer tag, depth) pairs; `depths` holds at most 256 entries, so the tag fits.
fn layers(depths: &[Real]) -> impl Iterator<Item = (u8, Real)> + '_ {
    depths.iter().enumerate().map(|(k, &d)| (k as u8, d))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::BodyId;

    fn cube(min: [Real; 3], max: [Real; 3]) -> Aabb {
        Aabb::new(Vec3::from(min), Vec3::from(max))
    }

    #[test]
    fn open_top_tank_walls_stop_at_the_top_and_have_no_lid() {
        let shape = cube([0.0; 3], [1.0, 1.0, 1.0]);
        let tank = Tank { body: BodyId(0), shape, open_top: true, periodic_x: false };
        let shells = tank_shells(&tank, 0.1, &[0.05], 0.0);
        let mut top = Real::MIN;
        shells[0].for_each(|p, n| {
            top = top.max(p.z);
            assert!(n.z >= 0.0, "a lid normal at {p:?}");
        });
        assert_eq!(top, 1.0);
    }

    #[test]
    fn obstacle_layers_stop_before_the_shrunk_box_is_thinner_than_half_a_spacing() {
        let tank = cube([0.0; 3], [1.0, 1.0, 1.0]);
        let shape = cube([0.4, 0.4, 0.4], [0.5, 0.6, 0.6]);
        let depths: Vec<Real> = (0..8).map(|k| (0.5 + k as Real) * 0.01).collect();
        // d_k = 0.005, 0.015, ...; the width 0.1 - 2 d_k must stay >= dp / 2.
        assert_eq!(obstacle_shells(&shape, &tank, 0.01, &depths).len(), 5);
        assert_eq!(obstacle_shells(&shape, &tank, 0.04, &depths).len(), 4);
    }

    #[test]
    fn an_instant_gate_has_no_plate() {
        let tank = cube([0.0; 3], [1.0, 1.0, 1.0]);
        let gate = Gate { axis: 0, position: 0.5, top: 0.5, layer_side: 1.0, motion: GateMotion::Instant };
        assert!(gate_shells(&gate, &tank, 0.1, &[0.05]).is_empty());
    }
}
