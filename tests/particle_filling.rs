//! The particle fill obeys the geometry it is built on: lattice spacing, solid exclusion, unit
//! inward normals, layer depths, exact volumes, and counts known before allocating.

use std::collections::HashMap;
use std::time::Instant;

use sphwave::math::{Aabb, Cylinder, Real, Solid, Vec3};
use sphwave::particles::{estimate_counts, fill, FillWarning, FilledParticles};
use sphwave::scene::*;

fn aabb(min: [Real; 3], max: [Real; 3]) -> Aabb {
    Aabb::new(Vec3::from(min), Vec3::from(max))
}

fn plugin(name: &str) -> PluginChoice {
    let name = name.into();
    PluginChoice { name, settings: vec![] }
}

/// A scene with just the geometry the fill reads: the tank is body 0, then `solids` in order.
fn scene(dp: Real, tank: Aabb, open_top: bool, water: &[(Aabb, bool)], solids: Vec<BodyKind>) -> Scene {
    let body = |i: usize, kind: BodyKind| Body::new(format!("body{i}"), kind, None);
    let bodies = [BodyKind::Tank].into_iter().chain(solids).enumerate();
    let water = water.iter().enumerate().map(|(i, &(region, is_bed))| {
        let name = format!("water{i}");
        WaterVolume { name, region, is_bed }
    });
    let fluid = Fluid {
        name: "water".into(),
        density: 1000.0,
        viscosity: 1e-3,
        sound_speed: 20.0,
        sound_speed_rule: SoundSpeedRule::Given,
        max_speed: 2.0,
        eos: plugin("tait"),
    };
    let solver = SolverSettings {
        spacing: dp,
        smoothing_length: 1.3 * dp,
        kernel: Default::default(),
        diffusion: Default::default(),
        artificial_viscosity: 0.0,
        wall_artificial_viscosity: 0.0,
        integrator: Default::default(),
        viscous_term: Default::default(),
        cfl: 0.3,
        end_time: 1.0,
        gravity: Vec3::new(0.0, 0.0, -9.81),
        boundary: plugin("repulsive"),
        health: HealthLimits::default(),
    };
    Scene {
        name: "test".into(),
        params: vec![],
        dimension: Dimension::Three,
        fluid,
        tank: Tank { body: BodyId(0), shape: tank, open_top, periodic_x: false },
        bodies: bodies.map(|(i, kind)| body(i, kind)).collect(),
        water: water.collect(),
        symmetry: vec![],
        damping: vec![],
        boundary: plugin("repulsive"),
        solver,
        probes: vec![],
        output: OutputSettings::default(),
        variants: vec![],
    }
}

/// SPHERIC Test 1: tank, column (body 1), reservoir, 10 mm bed, gate at x = 0.4 (body 2).
fn spheric_test1(dp: Real, motion: GateMotion) -> Scene {
    let column = BodyKind::Obstacle { shape: Solid::Box(aabb([0.90, 0.25, 0.0], [1.02, 0.37, 0.75])) };
    let (position, top, layer_side) = (0.4, 0.4, 1.0);
    let gate = BodyKind::Gate(Gate { axis: 0, position, top, layer_side, motion });
    let reservoir = (aabb([0.0; 3], [0.4, 0.61, 0.3]), false);
    let bed = (aabb([0.0; 3], [1.6, 0.61, 0.01]), true);
    let tank = aabb([0.0; 3], [1.6, 0.61, 0.75]);
    scene(dp, tank, true, &[reservoir, bed], vec![column, gate])
}

fn lift() -> GateMotion {
    let (speed, start) = (3.0, 0.0);
    GateMotion::Lift { speed, start }
}

fn layout(layers: usize) -> BoundaryLayout {
    BoundaryLayout { layers, first_layer_depth: 0.5, joins_sums: false }
}

/// For every point, the distance to its nearest other point (a hash grid of cell `cell`, so
/// only distances below `cell` are found; `inf` otherwise).
fn nearest_neighbour_distances(points: &[Vec3], cell: Real) -> Vec<Real> {
    let key = |p: &Vec3| [0, 1, 2].map(|a| (p[a] / cell).floor() as i64);
    let mut grid: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
    for (i, p) in points.iter().enumerate() {
        grid.entry(key(p)).or_default().push(i);
    }
    points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let k = key(p);
            let mut best = Real::INFINITY;
            for d in 0..27 {
                let c = [k[0] + d % 3 - 1, k[1] + (d / 3) % 3 - 1, k[2] + d / 9 - 1];
                for &j in grid.get(&c).into_iter().flatten() {
                    if j != i {
                        best = best.min((points[j] - p).norm());
                    }
                }
            }
            best
        })
        .collect()
}

fn boundary_of(filled: &FilledParticles, body: BodyId) -> impl Iterator<Item = (Vec3, Vec3, u8)> + '_ {
    let b = &filled.boundary;
    (0..b.len()).filter(move |&i| b.body[i] == body).map(move |i| (b.positions[i], b.normals[i], b.layer[i]))
}

#[test]
fn fluid_lattice_spacing_is_exactly_dp_and_cell_centred() {
    let dp = 0.012;
    let filled = fill(&spheric_test1(dp, lift()), &layout(2));
    for p in &filled.fluid.positions {
        for a in 0..3 {
            let cells = p[a] / dp - 0.5;
            assert!((cells - cells.round()).abs() < 1e-9, "{p:?} is off the lattice");
        }
    }
    for d in nearest_neighbour_distances(&filled.fluid.positions, 1.5 * dp) {
        assert!((d - dp).abs() < 1e-12, "nearest neighbour at {d}, not dp");
    }
}

#[test]
fn no_fluid_inside_a_solid_or_outside_the_tank() {
    for (motion, layers) in [(GateMotion::Instant, 1), (lift(), 1), (lift(), 2), (lift(), 3)] {
        let s = spheric_test1(0.012, motion);
        let layout = layout(layers);
        let filled = fill(&s, &layout);
        let mut solids: Vec<Aabb> = s.obstacles().map(|(_, b)| b.bounds()).collect();
        solids.extend(s.gates().filter_map(|(_, g)| g.solid(&s.tank.shape, 0.012, &layout)));
        for p in &filled.fluid.positions {
            assert!(s.tank.shape.contains_half_open(p), "{p:?} outside the tank");
            assert!(solids.iter().all(|b| !b.contains_half_open(p)), "{p:?} inside a solid");
        }
    }
}

/// The distance from `p` to the nearest face of `solid` when `p` is outside it (L-infinity:
/// the box grown by d holds p exactly when the distance is below d).
fn box_distance(solid: &Aabb, p: &Vec3) -> Real {
    (0..3).map(|a| (solid.min[a] - p[a]).max(p[a] - solid.max[a])).fold(Real::NEG_INFINITY, Real::max)
}

#[test]
fn no_fluid_point_stands_within_a_quarter_spacing_of_a_wall() {
    // 14 mm was the case that broke: rows 0.07 spacings off the far side wall (y = 0.61 m), the
    // column's y = 0.37 m face and the gate; 15 and 16 mm had 0.17 and 0.125.
    for dp in [0.010, 0.012, 0.014, 0.015, 0.016, 0.018] {
        let s = spheric_test1(dp, lift());
        let layout = layout(2);
        let filled = fill(&s, &layout);
        let mut solids: Vec<Aabb> = s.obstacles().map(|(_, b)| b.bounds()).collect();
        solids.extend(s.gates().filter_map(|(_, g)| g.solid(&s.tank.shape, dp, &layout)));
        let tank = s.tank.shape;
        let mut nearest = Real::INFINITY;
        for p in &filled.fluid.positions {
            let walls = [p[0] - tank.min[0], tank.max[0] - p[0], p[1] - tank.min[1], tank.max[1] - p[1], p[2]];
            let solid = solids.iter().map(|b| box_distance(b, p)).fold(Real::INFINITY, Real::min);
            nearest = nearest.min(walls.into_iter().fold(solid, Real::min) / dp);
        }
        assert!(nearest >= 0.25 - 1e-9, "{dp} m: a point {nearest:.3} spacings off a wall");
    }
}

#[test]
fn boundary_normals_are_unit_and_point_into_the_fluid() {
    let s = spheric_test1(0.012, lift());
    let filled = fill(&s, &layout(3));
    let tank_centre = (s.tank.shape.min + s.tank.shape.max) * 0.5;
    let column = aabb([0.90, 0.25, 0.0], [1.02, 0.37, 0.75]);
    let column_centre = (column.min + column.max) * 0.5;
    for i in 0..filled.boundary.len() {
        let (p, n) = (filled.boundary.positions[i], filled.boundary.normals[i]);
        assert!((n.norm() - 1.0).abs() < 1e-12, "|n| = {}", n.norm());
        match filled.boundary.body[i] {
            BodyId(0) => assert!(n.dot(&(tank_centre - p)) > 0.0, "tank normal {n:?} at {p:?}"),
            BodyId(1) => assert!(n.dot(&(p - column_centre)) > 0.0, "column normal {n:?} at {p:?}"),
            _ => assert_eq!(n, Vec3::new(-1.0, 0.0, 0.0), "the gate's water is at smaller x"),
        }
    }
}

#[test]
fn each_body_has_the_requested_layers_at_depth_first_plus_k_spacings() {
    let dp = 0.012;
    let s = spheric_test1(dp, lift());
    let (tank, column) = (s.tank.shape, aabb([0.90, 0.25, 0.0], [1.02, 0.37, 0.75]));
    for layers in 1..=3 {
        let filled = fill(&s, &layout(layers));
        for body in 0..3 {
            let mut seen: Vec<u8> = boundary_of(&filled, BodyId(body)).map(|(_, _, k)| k).collect();
            seen.sort_unstable();
            seen.dedup();
            assert_eq!(seen, (0..layers as u8).collect::<Vec<_>>(), "body {body}");
        }
        for body in 0..3 {
            for (p, _, k) in boundary_of(&filled, BodyId(body)) {
                let want = (0.5 + k as Real) * dp;
                let depth = match body {
                    // Chebyshev distance outside the tank, the open top not counting.
                    0 => (0..3)
                        .flat_map(|a| [tank.min[a] - p[a], if a < 2 { p[a] - tank.max[a] } else { Real::MIN }])
                        .fold(Real::MIN, Real::max),
                    // Distance inside the column to its side faces (top and bottom lie on tank walls).
                    1 => (0..2).flat_map(|a| [p[a] - column.min[a], column.max[a] - p[a]]).fold(Real::MAX, Real::min),
                    _ => p.x - 0.4,
                };
                assert!((depth - want).abs() < 1e-12, "body {body} layer {k}: depth {depth}, want {want}");
            }
        }
    }
}

#[test]
fn boundary_particles_of_one_body_never_coincide() {
    let dp = 0.01;
    let filled = fill(&spheric_test1(dp, lift()), &layout(3));
    for body in 0..3 {
        let points: Vec<Vec3> = boundary_of(&filled, BodyId(body)).map(|(p, _, _)| p).collect();
        let closest = nearest_neighbour_distances(&points, dp).into_iter().fold(Real::MAX, Real::min);
        assert!(closest > 0.4 * dp, "body {body}: two particles {closest} apart");
    }
}

#[test]
fn obstacle_faces_on_tank_walls_carry_no_particles_and_none_leave_the_tank() {
    let filled = fill(&spheric_test1(0.01, lift()), &layout(2));
    let tank = aabb([0.0; 3], [1.6, 0.61, 0.75]);
    let column: Vec<_> = boundary_of(&filled, BodyId(1)).collect();
    assert!(!column.is_empty());
    for (p, n, _) in column {
        assert_eq!(n.z, 0.0, "a normal at {p:?} belongs to the column's floor or top face");
        assert!(tank.contains_closed(&p, 1e-12), "{p:?} outside the tank");
    }
}

#[test]
fn spheric_test1_exact_water_volume_is_reservoir_plus_bed_minus_column() {
    let filled = fill(&spheric_test1(0.01, GateMotion::Instant), &layout(1));
    let exact = 0.0732 + 1.2 * 0.61 * 0.01 - 0.12 * 0.12 * 0.01;
    assert!((exact - 0.080376_f64).abs() < 1e-15);
    assert!((filled.report.water_volume - exact).abs() < 1e-12, "{}", filled.report.water_volume);
    // A lifted gate is solid at t = 0: its slab (1 dp thick with one layer) takes bed water.
    let filled = fill(&spheric_test1(0.01, lift()), &layout(1));
    let with_gate = exact - 0.01 * 0.61 * 0.01;
    assert!((filled.report.water_volume - with_gate).abs() < 1e-12, "{}", filled.report.water_volume);
}

#[test]
fn spheric_test1_fluid_count_is_within_two_percent_of_volume_over_dp_cubed() {
    println!("gate     dp[mm] layers   fluid  expected  diff%    tank column  gate  fill[ms]");
    let cases = [(12, 1, false), (12, 2, false), (10, 1, false), (10, 2, false), (5, 2, false)];
    for (mm, layers, lifted) in cases.into_iter().chain([(12, 1, true), (10, 2, true)]) {
        let s = spheric_test1(mm as Real * 1e-3, if lifted { lift() } else { GateMotion::Instant });
        let estimate = estimate_counts(&s, &layout(layers));
        let started = Instant::now();
        let filled = fill(&s, &layout(layers));
        let ms = started.elapsed().as_secs_f64() * 1e3;
        let r = &filled.report;
        let [tank, column, gate] = [0, 1, 2].map(|b| r.boundary_counts[b].count);
        let (fluid, expected) = (r.fluid_count, r.expected_fluid_count);
        let (diff, motion) = (100.0 * r.fluid_count_relative_difference, if lifted { "lift" } else { "instant" });
        println!(
            "{motion:8} {mm:6} {layers:6} {fluid:7} {expected:9.0} {diff:6.3} {tank:7} {column:6} {gate:5} {ms:9.1}"
        );
        assert_eq!(fluid, filled.fluid.positions.len());
        assert_eq!(tank + column + gate, filled.boundary.len());
        assert_eq!(estimate, (filled.fluid.positions.len(), filled.boundary.len()));
        assert!(diff.abs() < 2.0, "{r:?}");
        assert!(r.warnings.is_empty(), "{:?}", r.warnings);
        assert_eq!(gate == 0, !lifted, "an instant gate has no particles");
    }
}

#[test]
fn estimate_counts_equal_the_counts_of_fill() {
    for dp in [0.013, 0.012, 0.0105, 0.01] {
        for motion in [GateMotion::Instant, lift()] {
            for layers in 0..=4 {
                let s = spheric_test1(dp, motion.clone());
                let filled = fill(&s, &layout(layers));
                let counted = (filled.fluid.positions.len(), filled.boundary.len());
                assert_eq!(estimate_counts(&s, &layout(layers)), counted, "dp {dp} layers {layers}");
            }
        }
    }
}

#[test]
fn still_tank_fills_without_gaps() {
    // Every fluid particle's six lattice neighbours are fluid, a boundary particle (the wall
    // lattice continues the fluid lattice when the tank is a whole number of spacings), or
    // above the free surface.
    let (dp, surface) = (0.05, 0.3);
    let tank = aabb([0.0; 3], [1.0, 0.5, 0.6]);
    let water = (aabb([0.0; 3], [1.0, 0.5, surface]), false);
    let s = scene(dp, tank, false, &[water], vec![]);
    let filled = fill(&s, &layout(2));
    assert_eq!(filled.fluid.positions.len(), 20 * 10 * 6);
    // Positions are odd multiples of dp/2: key them by the nearest half-spacing.
    let key = |p: &Vec3| [0, 1, 2].map(|a| (2.0 * p[a] / dp).round() as i64);
    let all = filled.fluid.positions.iter().chain(&filled.boundary.positions);
    let occupied: std::collections::HashSet<[i64; 3]> = all.map(key).collect();
    for p in &filled.fluid.positions {
        for d in 0..6 {
            let mut q = *p;
            q[d / 2] += if d % 2 == 0 { dp } else { -dp };
            let filled_there = occupied.contains(&key(&q));
            assert!(filled_there || q.z > surface, "gap next to {p:?} at {q:?}");
        }
    }
}

#[test]
fn degenerate_spacing_fills_nothing_and_does_not_panic() {
    for dp in [0.0, -0.01, Real::NAN, Real::INFINITY] {
        let s = spheric_test1(dp, lift());
        let filled = fill(&s, &layout(2));
        assert!(filled.fluid.positions.is_empty() && filled.boundary.is_empty());
        assert!(matches!(filled.report.warnings[..], [FillWarning::InvalidSpacing(_)]));
        assert_eq!(estimate_counts(&s, &layout(2)), (0, 0));
    }
    // Absurdly fine spacing is counted in closed form without allocating or looping.
    let (fluid, boundary) = estimate_counts(&spheric_test1(1e-7, lift()), &layout(2));
    assert!(fluid > 1e19 as usize && boundary > 1e13 as usize, "{fluid} {boundary}");
}

#[test]
fn obstacle_too_thin_for_all_layers_stops_and_warns_naming_the_obstacle() {
    // 30 mm at dp = 10 mm: layer 0 is 20 mm wide, layer 1 would be 0 mm.
    let thin = BodyKind::Obstacle { shape: Solid::Box(aabb([0.5, 0.2, 0.0], [0.53, 0.3, 0.75])) };
    let water = (aabb([0.0; 3], [1.0, 0.5, 0.2]), false);
    let s = scene(0.01, aabb([0.0; 3], [1.0, 0.5, 0.75]), true, &[water], vec![thin]);
    let filled = fill(&s, &layout(3));
    assert!(boundary_of(&filled, BodyId(1)).all(|(_, _, k)| k == 0));
    let warning = FillWarning::ObstacleTooThin { body: BodyId(1), name: "body1".into(), placed: 1, wanted: 3 };
    assert_eq!(filled.report.warnings, vec![warning.clone()]);
    // Issue 15, item 4: the note names the body, as the scenario does.
    assert_eq!(warning.to_string(), "obstacle `body1` is too thin for 3 boundary layers; only 1 laid");
}

/// A vertical pile through 0.2 m of water (r = 5 cm, dp = 1 cm), and a horizontal pipe under
/// water (r = 4 cm, its ends short of the side walls).
fn pile_and_pipe() -> Scene {
    let pile = Cylinder { axis: 2, base: Vec3::new(0.15, 0.15, 0.0), radius: 0.05, length: 0.3 };
    let pipe = Cylinder { axis: 1, base: Vec3::new(0.45, 0.05, 0.1), radius: 0.04, length: 0.2 };
    let water = (aabb([0.0; 3], [0.6, 0.3, 0.2]), false);
    let solids = [pile, pipe].map(|c| BodyKind::Obstacle { shape: Solid::Cylinder(c) }).to_vec();
    scene(0.01, aabb([0.0; 3], [0.6, 0.3, 0.3]), true, &[water], solids)
}

#[test]
fn a_cylinder_keeps_the_fluid_a_quarter_spacing_off_its_surface_and_is_counted_in_advance() {
    let s = pile_and_pipe();
    let filled = fill(&s, &layout(3));
    let (fluid, boundary) = estimate_counts(&s, &layout(3));
    assert_eq!((fluid, boundary), (filled.fluid.positions.len(), filled.boundary.len()));
    for (_, body) in s.obstacles() {
        let grown = body.expanded(0.25 * 0.01 - 1e-12);
        assert!(filled.fluid.positions.iter().all(|p| !grown.contains(p)), "a point within Δp/4 of {body:?}");
    }
    // The fill is the water less the cylinders' wetted volume (and the clearance shell round them).
    let report = &filled.report;
    let wetted = std::f64::consts::PI * (0.05f64.powi(2) * 0.2 + 0.04f64.powi(2) * 0.2);
    assert!((report.water_volume - (0.6 * 0.3 * 0.2 - wetted)).abs() < 2e-3 * wetted, "{report:?}");
    assert!(report.fluid_count_relative_difference.abs() < 0.02, "{report:?}");
}

#[test]
fn a_pile_s_layers_are_rings_at_their_depths_with_radial_normals_and_a_pipe_has_end_discs() {
    let s = pile_and_pipe();
    let filled = fill(&s, &layout(3));
    let pile = boundary_of(&filled, BodyId(1)).collect::<Vec<_>>();
    assert!(!pile.is_empty());
    for (p, n, k) in &pile {
        let r = Vec3::new(p.x - 0.15, p.y - 0.15, 0.0);
        let depth = (0.5 + *k as Real) * 0.01;
        assert!((r.norm() - (0.05 - depth)).abs() < 1e-12, "{p} of layer {k}");
        assert!((n - r / r.norm()).norm() < 1e-12, "{n} at {p}");
    }
    // Neighbours along a ring stand about a spacing apart: 2π r / round(2π r / Δp).
    let spacing = nearest_neighbour_distances(&pile.iter().map(|(p, _, _)| *p).collect::<Vec<_>>(), 0.02);
    assert!(
        spacing.iter().all(|&d| (0.0085..=0.0101).contains(&d)),
        "{:?}",
        spacing.iter().fold((1.0, 0.0), |(lo, hi): (Real, Real), &d| (lo.min(d), hi.max(d)))
    );
    // The pipe's ends are discs normal to y, each at its depth inside the end.
    let pipe: Vec<_> = boundary_of(&filled, BodyId(2)).collect();
    let end: Vec<_> = pipe.iter().filter(|(p, _, k)| *k == 0 && (p.y - 0.245).abs() < 1e-12).collect();
    assert!(end.len() > 30, "{}", end.len());
    assert!(end.iter().filter(|(_, n, _)| n.y == 1.0).count() > 20);
}
