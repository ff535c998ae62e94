//! The walls of a half scene (one cut by `symmetry` planes): the wall particles of the whole,
//! symmetric scene, kept where the fluid of the half can see them, up to `reach` beyond each
//! plane. So a wall running up to a symmetry plane goes on through it, as it does in the whole
//! scene, and the fluid near the plane has the same walls on both sides: the images across the
//! plane stand for the missing fluid, these particles for the missing walls.

use crate::math::{Aabb, Real};
use crate::scene::{SymmetryPlane, Tank};

use super::layer::BodyLayer;

/// The whole tank: the half mirrored across each of its symmetry planes.
pub(crate) fn whole_tank(tank: &Tank, planes: &[SymmetryPlane]) -> Tank {
    Tank { shape: planes.iter().fold(tank.shape, |shape, p| p.mirrored_union(&shape)), ..*tank }
}

/// A solid (obstacle, gate plate) of the whole scene: joined with its mirror image when it
/// touches or crosses a plane; one away from the plane has its image out of reach.
pub(crate) fn whole_solid(shape: &Aabb, planes: &[SymmetryPlane], tol: Real) -> Aabb {
    planes.iter().fold(*shape, |s, p| {
        let touches = s.min[p.axis] <= p.at + tol && s.max[p.axis] >= p.at - tol;
        if touches {
            p.mirrored_union(&s)
        } else {
            s
        }
    })
}

/// `shell` without its samples farther than `reach` beyond any plane.
pub(crate) fn within_reach(shell: BodyLayer, planes: &[SymmetryPlane], reach: Real) -> BodyLayer {
    planes.iter().fold(shell, |s, p| {
        let limit = p.at - p.inward * reach;
        let (lo, hi) = if p.inward > 0.0 { (limit, Real::INFINITY) } else { (Real::NEG_INFINITY, limit) };
        s.clipped_along(p.axis, lo, hi)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec3;
    use crate::scene::BodyId;

    fn plane_at_high_y(at: Real) -> SymmetryPlane {
        SymmetryPlane { name: "c".into(), axis: 1, at, inward: -1.0 }
    }

    #[test]
    fn the_whole_tank_is_the_half_mirrored_and_a_column_on_the_plane_is_whole_again() {
        let half = Tank {
            body: BodyId(0),
            shape: Aabb::new(Vec3::zeros(), Vec3::new(1.6, 0.305, 0.75)),
            open_top: true,
            periodic_x: false,
        };
        let planes = [plane_at_high_y(0.305)];
        let whole = whole_tank(&half, &planes);
        assert!((whole.shape.max.y - 0.61).abs() < 1e-12 && whole.shape.min.y == 0.0);
        let half_column = Aabb::new(Vec3::new(0.9, 0.245, 0.0), Vec3::new(1.02, 0.305, 0.75));
        let column = whole_solid(&half_column, &planes, 1e-12);
        assert!((column.max.y - 0.365).abs() < 1e-12 && (column.min.y - 0.245).abs() < 1e-12);
        let far = Aabb::new(Vec3::new(0.9, 0.0, 0.0), Vec3::new(1.0, 0.1, 0.1));
        assert_eq!(whole_solid(&far, &planes, 1e-12), far);
    }
}
