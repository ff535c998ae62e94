//! Whole-scene checks that run before any particle exists: everything inside the tank, solids
//! apart, probes in the fluid domain, spacing fine enough, particle count affordable.

use super::context::Cx;
use crate::scenario::{Diagnostic, DiagnosticKind, Span};
use crate::scene::{BodyKind, BodyMotion, BoundaryLayout, DisplacementLaw, MotionPath, Paddle, ProbeKind, Scene};
use sphwave_core::math::{Real, Solid};
use sphwave_core::probes::{solids_over, still_water_level, stretch_at};

/// Spans of the entities, in the scene's order, to point the findings at.
#[derive(Default)]
pub struct EntitySpans {
    pub bodies: Vec<Span>,
    pub water: Vec<Span>,
    pub probes: Vec<Span>,
}

/// Refuse scenes whose particles would not fit any machine this code targets.
pub const MAX_PARTICLES: f64 = 100.0e6;

const TOL: Real = 1e-9;

/// A box's thinnest side; a 2D scene's slab is one spacing thick by construction, so only x and
/// z count there.
fn thinnest_side(scene: &Scene, shape: &sphwave_core::math::Aabb) -> Real {
    let size = shape.size();
    if scene.dimension.is_plane() {
        size.x.min(size.z)
    } else {
        size.min()
    }
}

/// Whether `side` holds fewer than `n` spacings `dp`, to within rounding: a 20 mm slab written
/// as `0.93` to `0.95` m is 19.999999999999 mm in floating point, and holds two 10 mm spacings.
fn fewer_spacings_than(side: Real, n: Real, dp: Real) -> bool {
    side < n * dp * (1.0 - 1e-9)
}

pub fn check_scene(cx: &mut Cx, scene: &Scene, layout: &BoundaryLayout, spans: &EntitySpans) {
    let tank = scene.tank.shape;
    let dp = scene.solver.spacing;
    let smallest_tank_side = thinnest_side(scene, &tank);
    if fewer_spacings_than(smallest_tank_side, 4.0, dp) {
        cx.error(
            DiagnosticKind::InvalidValue,
            spans.bodies[0],
            format!(
                "the spacing {:.4} m leaves fewer than 4 particles across the tank ({smallest_tank_side:.4} m)",
                dp
            ),
        );
        return;
    }
    for (i, w) in scene.water.iter().enumerate() {
        if !tank.contains_box(&w.region, TOL) {
            cx.error(
                DiagnosticKind::OutsideTank,
                spans.water[i],
                format!("water `{}` reaches outside the tank", w.name),
            );
        } else if fewer_spacings_than(thinnest_side(scene, &w.region), 2.0, dp) {
            cx.warn(
                DiagnosticKind::TooCoarse,
                spans.water[i],
                format!(
                    "water `{}` is {:.1} mm thin: fewer than 2 particles across at spacing {:.1} mm",
                    w.name,
                    thinnest_side(scene, &w.region) * 1e3,
                    dp * 1e3
                ),
            );
        }
    }
    let solids: Vec<(usize, Solid)> = scene
        .bodies
        .iter()
        .enumerate()
        .filter_map(|(i, b)| match &b.kind {
            // A moving obstacle takes every place of its stroke (its box's, for a cylinder).
            BodyKind::Obstacle { shape } => {
                Some((i, b.motion.as_ref().map_or(shape.clone(), |m| Solid::Box(m.swept(&shape.bounds())))))
            }
            BodyKind::Gate(g) => g.solid(&tank, dp, layout).map(|s| (i, Solid::Box(s))),
            BodyKind::Tank => None,
        })
        .collect();
    // Said where a body moves, so the error tells why a box that fits at t = 0 is refused.
    let moving = |i: usize| scene.bodies[i].motion.is_some();
    let turns = |i: usize| scene.bodies[i].motion.as_ref().is_some_and(BodyMotion::turns);
    let stroke = |i: usize| if moving(i) { " over its motion" } else { "" };
    // A solid may reach across a symmetry plane: it is then half of a solid of the whole.
    let whole = scene.symmetry.iter().fold(tank, |t, p| p.mirrored_union(&t));
    for (n, &(i, ref shape)) in solids.iter().enumerate() {
        let name = &scene.bodies[i].name;
        // A body turning about a hinge on a wall (a flap hinged on the floor) dips its foot
        // into that wall: it may reach as far as the wall's own particles do.
        let reach = if turns(i) { layout.layers as Real * dp } else { TOL };
        if !whole.contains_box(&shape.bounds(), reach) {
            let message = format!("`{name}` reaches outside the tank{}", stroke(i));
            let d = Diagnostic::error(DiagnosticKind::OutsideTank, spans.bodies[i], message);
            cx.diags.push(match turns(i) {
                true => d.with_hint(format!(
                    "a turning body may reach {:.1} mm into the tank's walls (its {} layers of particles); put the \
                     hinge nearer the body, or turn it less",
                    reach * 1e3,
                    layout.layers
                )),
                false => d,
            });
        }
        let thickness = thinnest_side(scene, &shape.bounds());
        if matches!(scene.bodies[i].kind, BodyKind::Obstacle { .. }) && fewer_spacings_than(thickness, 2.0, dp) {
            cx.warn(
                DiagnosticKind::TooCoarse,
                spans.bodies[i],
                format!(
                    "obstacle `{name}` is {:.1} mm thin: thinner than 2 particle spacings ({:.1} mm)",
                    thickness * 1e3,
                    dp * 1e3
                ),
            );
        }
        for &(j, ref other) in &solids[..n] {
            if shape.overlaps(other) {
                cx.diags.push(
                    Diagnostic::error(
                        DiagnosticKind::Overlap,
                        spans.bodies[i],
                        format!(
                            "`{name}` overlaps `{}`{}",
                            scene.bodies[j].name,
                            if moving(i) || moving(j) { " as it moves" } else { "" }
                        ),
                    )
                    .with_label(spans.bodies[j], "the other solid"),
                );
            }
        }
    }
    for (i, p) in scene.probes.iter().enumerate() {
        // The obstacle a point lies in (its body index), if any.
        let solid_at = |at: &sphwave_core::math::Vec3| scene.obstacles().find(|(_, o)| o.inside_by(at, 0.0));
        let obstacle_name = |id: usize| scene.bodies[id].name.clone();
        match &p.kind {
            ProbeKind::Velocity { at } | ProbeKind::Pressure { at, .. } => {
                if !tank.contains_closed(at, TOL) {
                    cx.error(
                        DiagnosticKind::ProbeOutside,
                        spans.probes[i],
                        format!("probe `{}` lies outside the tank", p.name),
                    );
                } else if let Some((id, _)) = solid_at(at) {
                    cx.diags.push(
                        Diagnostic::error(
                            DiagnosticKind::ProbeOutside,
                            spans.probes[i],
                            format!("probe `{}` lies inside obstacle `{}`", p.name, obstacle_name(id.0)),
                        )
                        .with_label(spans.bodies[id.0], "the obstacle")
                        .with_hint("a point probe reads the fluid: move `at` into the water, outside every solid"),
                    );
                }
            }
            ProbeKind::SurfaceHeight { x, y } => {
                if *x < tank.min.x || *x > tank.max.x || *y < tank.min.y || *y > tank.max.y {
                    cx.error(
                        DiagnosticKind::ProbeOutside,
                        spans.probes[i],
                        format!("probe `{}` lies outside the tank's floor", p.name),
                    );
                } else if stretch_at(scene, *x, *y).is_none() {
                    let over = solids_over(scene, *x, *y);
                    let names: Vec<String> = over.iter().map(|(id, _)| format!("`{}`", obstacle_name(*id))).collect();
                    let mut d = Diagnostic::error(
                        DiagnosticKind::ProbeOutside,
                        spans.probes[i],
                        format!(
                            "probe `{}` has no water to measure: {} {} its vertical line everywhere above the \
                             still-water level (z = {:.3} m)",
                            p.name,
                            names.join(" and "),
                            if names.len() == 1 { "covers" } else { "cover" },
                            still_water_level(scene)
                        ),
                    )
                    .with_hint(
                        "a surface gauge measures in the open stretch of its line that rises above the still water: \
                         move `at` off the solid",
                    );
                    for (id, _) in &over {
                        d = d.with_label(spans.bodies[*id], "over the gauge's line");
                    }
                    cx.diags.push(d);
                }
            }
            ProbeKind::Force { .. } | ProbeKind::Front => {}
        }
    }
    check_gate_speeds(cx, scene, spans);
    check_obstacle_speeds(cx, scene, spans);
    check_wave_makers(cx, scene, spans);
    check_wall_depth(cx, scene, layout, spans);
    check_periodic(cx, scene, layout, spans);
    check_count(cx, scene, layout, spans);
}

/// A periodic x axis as `solver/periodic.rs` builds it: the walls along x run on past the faces
/// as copies of themselves, so they must be the same all along (no obstacle, gate or symmetry
/// plane), the period a whole number of spacings (so the lattice closes on itself), and the wall
/// model one whose particles join the sums (a repulsive wall's corner and edge sites at the
/// faces would push the fluid where no wall is).
fn check_periodic(cx: &mut Cx, scene: &Scene, layout: &BoundaryLayout, spans: &EntitySpans) {
    if !scene.tank.periodic_x {
        return;
    }
    let at = spans.bodies[0];
    let dp = scene.solver.spacing;
    let length = scene.tank.shape.max.x - scene.tank.shape.min.x;
    let spacings = length / dp;
    if (spacings - spacings.round()).abs() > 1e-6 * spacings.max(1.0) {
        cx.diags.push(
            Diagnostic::error(
                DiagnosticKind::InvalidValue,
                at,
                format!(
                    "a periodic tank must be a whole number of spacings long: {:.4} m is {spacings:.3} spacings of {:.2} mm",
                    length,
                    dp * 1e3
                ),
            )
            .with_hint(format!("make the tank {:.4} m long", spacings.round().max(1.0) * dp)),
        );
    }
    if scene.bodies.len() > 1 || !scene.symmetry.is_empty() {
        cx.error(
            DiagnosticKind::InvalidValue,
            at,
            "a periodic tank holds no obstacle, gate or symmetry plane yet: its walls run on past the faces as copies of themselves",
        );
    }
    if !layout.joins_sums {
        cx.diags.push(
            Diagnostic::error(
                DiagnosticKind::InvalidValue,
                at,
                format!("a periodic tank needs walls that join the sums; `{}` does not", scene.solver.boundary.name),
            )
            .with_hint("write `boundary = dynamic`"),
        );
    }
}

/// Walls that join the sums stand in for the fluid beyond the wall only as deep as their layers
/// reach: a fluid particle half a spacing from the wall sees 2h − Δp/2 past it. The seed's two
/// layers fall 0.1 Δp short of its 2.6 Δp support (accepted: the last layer carries half a
/// spacing of its own); a kernel support past the layers by more than half a spacing leaves the
/// fluid near every wall with a truncated kernel (measured: Wendland at h = 2 Δp with 2 layers).
fn check_wall_depth(cx: &mut Cx, scene: &Scene, layout: &BoundaryLayout, spans: &EntitySpans) {
    if !layout.joins_sums {
        return;
    }
    let dp = scene.solver.spacing;
    let reach = layout.first_layer_depth + layout.layers as Real;
    let support = 2.0 * scene.solver.smoothing_length / dp;
    if support - reach > 0.5 + TOL {
        let needed = (support - layout.first_layer_depth - 0.5).ceil().max(1.0);
        cx.diags.push(
            Diagnostic::warning(
                DiagnosticKind::InvalidValue,
                spans.bodies[0],
                format!(
                    "the wall's {} layers of boundary particles reach {reach:.1} spacings behind the wall, the kernel \
                     {support:.1}: fluid near a wall sees a truncated kernel",
                    layout.layers
                ),
            )
            .with_hint(format!("write `plugin {} {{ layers = {needed} }}`", scene.solver.boundary.name)),
        );
    }
}

/// A gate that moves faster than the sound speed outruns the pressure waves that push the water
/// aside, and moves more than the Courant fraction of h in a step (the step is sized for the
/// fluid, not for the gate): the water is dragged or left behind. The seed's fastest lift (its
/// 50 ms case) is 6 m/s against a sound speed of 24 m/s.
fn check_gate_speeds(cx: &mut Cx, scene: &Scene, spans: &EntitySpans) {
    let c = scene.fluid.sound_speed;
    for (i, body) in scene.bodies.iter().enumerate() {
        let BodyKind::Gate(g) = &body.kind else { continue };
        let speed = g.motion.top_speed();
        if speed > c {
            cx.diags.push(
                Diagnostic::warning(
                    DiagnosticKind::InvalidValue,
                    spans.bodies[i],
                    format!(
                        "gate `{}` moves at up to {speed:.3} m/s, faster than the sound speed {c:.3} m/s: it outruns \
                         the pressure waves that move the water aside and travels more than the CFL share of h \
                         in a step (the time step is sized for the fluid), so water is dragged or left behind",
                        body.name
                    ),
                )
                .with_hint(
                    "check the motion's unit; a measured gate takes 0.05-0.1 s to clear a 0.3 m column (3-6 m/s), \
                     and `motion = instant` removes it at t = 0",
                ),
            );
        }
    }
}

/// An obstacle moved faster than the sound speed has the same trouble as such a gate.
fn check_obstacle_speeds(cx: &mut Cx, scene: &Scene, spans: &EntitySpans) {
    let c = scene.fluid.sound_speed;
    for (i, body) in scene.bodies.iter().enumerate() {
        let Some(motion) = &body.motion else { continue };
        let speed = motion.law.top_speed();
        if speed > c {
            cx.warn(
                DiagnosticKind::InvalidValue,
                spans.bodies[i],
                format!(
                    "obstacle `{}` moves at up to {speed:.3} m/s, faster than the sound speed {c:.3} m/s: \
                     it outruns the pressure waves that move the water aside",
                    body.name
                ),
            );
        }
    }
}

/// A wave maker's target against the scene: its depth is the still water's, the wave does not
/// break, and it is resolved. Linear generation is only accurate for gentle waves, so steeper
/// targets are flagged too.
fn check_wave_makers(cx: &mut Cx, scene: &Scene, spans: &EntitySpans) {
    let dp = scene.solver.spacing;
    let still = still_water_level(scene) - scene.tank.shape.min.z;
    for (i, body) in scene.bodies.iter().enumerate() {
        let Some(BodyMotion { law: DisplacementLaw::Wave(w), .. }) = &body.motion else {
            continue;
        };
        let t = w.target;
        let span = spans.bodies[i];
        let name = &body.name;
        // Biesel's flap turns about a hinge on the bed, the depth below the still water.
        if let (Paddle::Flap, Some(MotionPath::About { hinge, .. })) = (w.paddle, body.motion.as_ref().map(|m| m.path))
        {
            let bed = still_water_level(scene) - t.depth;
            if (hinge.z - bed).abs() > 0.5 * dp {
                cx.warn(
                    DiagnosticKind::InvalidValue,
                    span,
                    format!(
                        "flap wave maker `{name}` turns about a hinge at z = {:.4} m, but the theory's flap is hinged on \
                         the bed, {:.4} m (the still water less the depth written): the wave made differs from the target",
                        hinge.z, bed
                    ),
                );
            }
        }
        if (t.depth - still).abs() > 0.5 * dp {
            cx.warn(
                DiagnosticKind::InvalidValue,
                span,
                format!(
                    "wave maker `{name}` is set for a depth of {:.4} m, but the still water stands {still:.4} m deep: \
                     the stroke and the wave it makes follow the depth written",
                    t.depth
                ),
            );
        }
        // Miche's limit of a progressive wave: H / L = 0.142 tanh(kd).
        let kd = t.wave_number() * t.depth;
        let limit = 0.142 * kd.tanh();
        if t.steepness() > limit {
            cx.warn(
                DiagnosticKind::InvalidValue,
                span,
                format!(
                    "wave maker `{name}`: H / L = {:.3} is past the breaking limit {limit:.3} (Miche, 0.142 tanh kd): \
                     the wave breaks at the paddle",
                    t.steepness()
                ),
            );
        } else if t.steepness() > 0.02 {
            cx.warn(
                DiagnosticKind::InvalidValue,
                span,
                format!(
                    "wave maker `{name}`: H / L = {:.3}; first-order generation is accurate to H / L of about 0.02, \
                     steeper waves come with spurious second harmonics (expect heights off by several per cent)",
                    t.steepness()
                ),
            );
        }
        if t.height < 10.0 * dp {
            cx.warn(
                DiagnosticKind::InvalidValue,
                span,
                format!(
                    "wave maker `{name}`: the wave is {:.1} spacings high, fewer than the 10 usual for SPH waves: expect its height to decay along the flume",
                    t.height / dp
                ),
            );
        }
    }
}

/// A cheap upper estimate of the particle count, before any particle is made.
fn check_count(cx: &mut Cx, scene: &Scene, layout: &BoundaryLayout, spans: &EntitySpans) {
    let dp = scene.solver.spacing;
    let fluid: f64 = scene.water.iter().map(|w| w.region.volume()).sum::<f64>() / dp.powi(3);
    let s = scene.tank.shape.size();
    let area = 2.0 * (s.x * s.y + s.y * s.z + s.x * s.z);
    let boundary = area / (dp * dp) * layout.layers as f64;
    let total = fluid + boundary;
    if total > MAX_PARTICLES {
        cx.error(
            DiagnosticKind::TooManyParticles,
            spans.bodies[0],
            format!("this scene needs about {:.0} million particles at spacing {:.2} mm, more than the {:.0} million sphwave accepts", total / 1e6, dp * 1e3, MAX_PARTICLES / 1e6),
        );
    }
}
