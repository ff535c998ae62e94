//! `shape = ...` of an obstacle: a box turned about its centre, a cylinder (a pile, a pipe, a 2D
//! circle), a polygon (a slope, a seawall's profile, any 2D outline) extruded across the tank, or
//! a closed triangle mesh from an STL file.

use crate::scenario::syntax::{Value, ValueKind};
use crate::scenario::{Diagnostic, DiagnosticKind};
use crate::scene::context::Cx;
use crate::scene::fields::Fields;
use crate::scene::stl::{read_stl_solid, Placement};
use crate::scene::values::{describe, wrong_type};
use nalgebra::Rotation3;
use sphwave_core::math::{box_mesh, Aabb, Cylinder, MeshSolid, Prism, PrismError, Real, Solid, Vec3};
use sphwave_core::units::{parse_unit, Dim};

const SHAPES: [&str; 4] = ["box", "cylinder", "polygon", "mesh"];

/// The solid of `shape = cylinder { .. }` or `shape = polygon { .. }` in `what`, inside `tank`.
pub fn lower_shape(cx: &mut Cx, v: &Value, what: &str, tank: &Aabb) -> Option<Solid> {
    let example = if cx.dimension.is_plane() {
        "shape = cylinder { center = (0.5, 0.1) m  radius = 5 cm }"
    } else {
        "shape = cylinder { axis = z  base = (0.96, 0.31, 0) m  radius = 6 cm  length = 0.75 m }"
    };
    let ValueKind::Word { word, settings } = &v.kind else {
        return cx.fail(wrong_type(v.span, "shape", &format!("a shape such as `{example}`"), describe(&v.kind)));
    };
    if !SHAPES.contains(&word.text.as_str()) {
        let hint = crate::scenario::did_you_mean(&word.text, SHAPES)
            .unwrap_or_else(|| format!("choose one of: {} (`{example}`)", SHAPES.join(", ")));
        return cx.fail(
            Diagnostic::error(DiagnosticKind::InvalidValue, word.span, format!("`{}` is not a shape", word.text))
                .with_hint(hint),
        );
    }
    let empty = Default::default();
    let block = settings.as_ref().unwrap_or(&empty);
    let context = format!("the {} of {what}", word.text);
    if word.text == "box" {
        let f = Fields::new(cx, block, context, word.span, &["center", "size", "rotate"]);
        return lower_turned_box(cx, &f, tank);
    }
    if word.text == "polygon" {
        let f = Fields::new(cx, block, context, word.span, &["points"]);
        let points = f.require(cx, "points", POLYGON_EXAMPLE)?;
        return lower_polygon(cx, points, tank);
    }
    if word.text == "mesh" {
        if cx.dimension.is_plane() {
            return cx.fail(
                Diagnostic::error(DiagnosticKind::InvalidValue, word.span, "a mesh is a 3D body; this scene is 2D")
                    .with_hint(format!("give the outline as `shape = polygon {{ {POLYGON_EXAMPLE} }}`")),
            );
        }
        let f = Fields::new(cx, block, context, word.span, &["file", "units", "rotate", "translate"]);
        return lower_mesh(cx, &f);
    }
    if cx.dimension.is_plane() {
        let f = Fields::new(cx, block, context, word.span, &["center", "radius"]);
        let center = f.require(cx, "center", "center = (0.5, 0.1) m");
        let radius = f.require(cx, "radius", "radius = 5 cm");
        let center = cx.vec3(center?, "center", Dim::LENGTH);
        let radius = cx.positive(radius?, "radius", Dim::LENGTH)?;
        let mut base = center?;
        base.y = -cx.slab_half_width;
        return Some(Solid::Cylinder(Cylinder { axis: 1, base, radius, length: 2.0 * cx.slab_half_width }));
    }
    let f = Fields::new(cx, block, context, word.span, &["axis", "base", "radius", "length"]);
    let axis = f.require(cx, "axis", "axis = z");
    let base = f.require(cx, "base", "base = (0.96, 0.31, 0) m");
    let radius = f.require(cx, "radius", "radius = 6 cm");
    let length = f.require(cx, "length", "length = 0.75 m");
    let axis = cx.choice(axis?, "axis", &["x", "y", "z"]);
    let base = cx.vec3(base?, "base", Dim::LENGTH);
    let radius = cx.positive(radius?, "radius", Dim::LENGTH);
    let length = cx.positive(length?, "length", Dim::LENGTH)?;
    let axis = axis?;
    let axis = ["x", "y", "z"].iter().position(|a| *a == axis)?;
    Some(Solid::Cylinder(Cylinder { axis, base: base?, radius: radius?, length }))
}

/// `box { center = (..) m  size = (..) m  rotate = .. deg }`: a box of `size` turned about its
/// centre. In 3D `rotate = (rx, ry, rz) deg` turns it about x, then y, then z (as a mesh's
/// `rotate`) and the box becomes a 12-triangle mesh; in 2D `rotate = 30 deg` turns it
/// counter-clockwise as drawn with x to the right and z up, and the box becomes a 4-corner polygon.
/// Unturned, it is the plain box of `min`/`max`, with its exact boundary layers.
fn lower_turned_box(cx: &mut Cx, f: &Fields, tank: &Aabb) -> Option<Solid> {
    let plane = cx.dimension.is_plane();
    let (center_example, size_example, rotate_example) = if plane {
        ("center = (1.2, 0.1) m", "size = (0.3, 0.1) m", "rotate = 30 deg")
    } else {
        ("center = (1.2, 0.3, 0.1) m", "size = (0.3, 0.2, 0.1) m", "rotate = (0, 0, 30) deg")
    };
    let center = f.require(cx, "center", center_example);
    let size = f.require(cx, "size", size_example);
    let rotate = f.require(cx, "rotate", rotate_example);
    let center = cx.vec3(center?, "center", Dim::LENGTH);
    let size_v = size?;
    let size = cx.vec3(size_v, "size", Dim::LENGTH);
    let (rotate_v, center) = (rotate?, center?);
    let mut size = size?;
    if plane {
        size.y = 2.0 * cx.slab_half_width;
    }
    if (0..3).any(|i| size[i] <= 0.0) {
        return cx.fail(
            Diagnostic::error(DiagnosticKind::InvalidValue, size_v.span, "every side of the box must be longer than 0")
                .with_hint(size_example),
        );
    }
    let half = size / 2.0;
    if plane {
        let angle = cx.quantity(rotate_v, "rotate", Dim::NONE)?;
        if angle == 0.0 {
            return Some(Solid::Box(Aabb::new(center - half, center + half)));
        }
        let (sin, cos) = angle.sin_cos();
        let corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)].map(|(sx, sz): (Real, Real)| {
            let (dx, dz) = (sx * half.x, sz * half.z);
            [center.x + cos * dx - sin * dz, center.z + sin * dx + cos * dz]
        });
        return match Prism::new(corners.to_vec(), (tank.min.y, tank.max.y)) {
            Ok(prism) => Some(Solid::Prism(prism)),
            Err(why) => cx.fail(Diagnostic::error(
                DiagnosticKind::InvalidValue,
                rotate_v.span,
                format!("the turned box: {why}"),
            )),
        };
    }
    let angles = cx.vec3(rotate_v, "rotate", Dim::NONE)?;
    if angles == Vec3::zeros() {
        return Some(Solid::Box(Aabb::new(center - half, center + half)));
    }
    let turn = Rotation3::from_euler_angles(angles.x, angles.y, angles.z);
    // The box about the origin, turned, then moved to its centre.
    let (corners, triangles) = box_mesh(&Aabb::new(-half, half));
    let vertices = corners.iter().map(|c| center + turn * c).collect();
    match MeshSolid::new(vertices, triangles) {
        Ok(mesh) => Some(Solid::Mesh(mesh)),
        Err(why) => {
            cx.fail(Diagnostic::error(DiagnosticKind::InvalidValue, rotate_v.span, format!("the turned box: {why}")))
        }
    }
}

const POLYGON_EXAMPLE: &str = "points = [(1.0, 0) m, (1.5, 0) m, (1.5, 0.25) m]";

/// `points = [(x, z) m, ...]`: the corners of a profile in the x–z plane, in either turning
/// sense; in 3D the prism spans the tank across y, in 2D it is the outline itself.
fn lower_polygon(cx: &mut Cx, points: &Value, tank: &Aabb) -> Option<Solid> {
    let ValueKind::List(items) = &points.kind else {
        let want = format!("a list of (x, z) corners such as `{POLYGON_EXAMPLE}`");
        return cx.fail(wrong_type(points.span, "points", &want, describe(&points.kind)));
    };
    let mut corners = Vec::with_capacity(items.len());
    for item in items {
        let xz = cx.vector(item, "points", &[Dim::LENGTH, Dim::LENGTH])?;
        corners.push([xz[0], xz[1]]);
    }
    match Prism::new(corners, (tank.min.y, tank.max.y)) {
        Ok(p) => Some(Solid::Prism(p)),
        Err(why) => {
            let hint = match why {
                PrismError::TooFewCorners(_) => "list three corners or more, each `(x, z) m`",
                PrismError::EdgesCross(..) => "list the corners in order around the outline",
                PrismError::RepeatedCorner(_) => "leave out the repeated corner (the outline closes by itself)",
                PrismError::NoArea => "give corners that enclose an area",
            };
            cx.fail(
                Diagnostic::error(
                    DiagnosticKind::InvalidValue,
                    points.span,
                    format!("the polygon is not valid: {why}"),
                )
                .with_hint(hint),
            )
        }
    }
}

const MESH_EXAMPLE: &str = r#"file = "column.stl"  units = mm"#;

/// `mesh { file = "x.stl"  units = mm  [rotate = (0, 0, 30) deg]  [translate = (..) m] }`: the
/// body an STL file encloses, its coordinates in `units`, turned about x, then y, then z
/// through the file's origin, then moved; the file's name relative to the scenario.
fn lower_mesh(cx: &mut Cx, f: &Fields) -> Option<Solid> {
    let file = f.require(cx, "file", MESH_EXAMPLE);
    let units = f.require(cx, "units", "units = mm");
    let (file, units) = (file?, units?);
    let ValueKind::Text(written) = &file.kind else {
        return cx.fail(wrong_type(file.span, "file", "a file name in quotes", describe(&file.kind)));
    };
    let unit = match &units.kind {
        ValueKind::Word { word, settings: None } => match parse_unit(&word.text) {
            Ok((factor, Dim::LENGTH)) => factor,
            _ => {
                let message = format!("`{}` is not a unit of length", word.text);
                return cx.fail(
                    Diagnostic::error(DiagnosticKind::InvalidValue, units.span, message)
                        .with_hint("the unit the file's coordinates are in: `units = m`, `mm` or `cm`"),
                );
            }
        },
        other => return cx.fail(wrong_type(units.span, "units", "a unit of length such as `mm`", describe(other))),
    };
    let rotate = match f.get("rotate") {
        Some(v) => cx.vec3(v, "rotate", Dim::NONE)?,
        None => Vec3::zeros(),
    };
    let translate = match f.get("translate") {
        Some(v) => cx.vec3(v, "translate", Dim::LENGTH)?,
        None => Vec3::zeros(),
    };
    let bytes = cx.read_input(written, file.span)?;
    let solid = match read_stl_solid(&bytes, &Placement { unit, rotate, translate }) {
        Ok(solid) => solid,
        Err(why) => {
            return cx.fail(
                Diagnostic::error(DiagnosticKind::InvalidValue, file.span, format!("`{written}`: {why}"))
                    .with_hint("export the body as one closed surface (in a CAD tool: a solid, not its faces)"),
            )
        }
    };
    Some(Solid::Mesh(solid))
}
