//! The viscous term against an analytic flow: plane Poiseuille flow between two plates, driven by
//! a body force along a periodic x axis (`tank { periodic = x }`), as Morris et al. (1997) test
//! it. At steady state u(z) = F z (d − z) / (2ν), u_max = F d² / (8ν). The row-averaged profile is
//! fitted by u = slip + F z (d − z) / (2 ν_eff), which separates the laminar term's calibration
//! (ν_eff / ν: ξ = d + 2 of `physics.rs`, exact in the continuum limit) from the dynamic wall's
//! slip.
//!
//! Measured (2D, d = 0.1 m, 20 and 40 particles across, after six decay times d²/(π²ν)):
//!   cubic spline, h = 1.3 Δp: ν_eff/ν = 0.886 (5 mm), 0.900 (2.5 mm); slip 0.70, 0.48 mm/s
//!   Wendland C2, h = 2 Δp:    ν_eff/ν = 0.949 (5 mm), 0.957 (2.5 mm); slip 0.95, 0.63 mm/s
//! against u_max = 12.5 mm/s: the largest profile error is 18 % and 13 % at 5 mm (15 % and 9.5 %
//! at 2.5 mm). The calibration does not converge to 1 with resolution: on a lattice at these
//! h/Δp the sums fall short of the continuum integrals the ξ = d + 2 argument takes (Cleary's
//! 2D calibration, ξ = 4.963 rather than 4, is the same effect, measured for his kernel). The
//! lattice sums say as much: on a square lattice Σ x² z² W'/r³ is 0.870 (cubic, 1.3 Δp) and
//! 0.959 (Wendland, 2 Δp) of its continuum integral. So ξ = d + 2 cannot meet issue 17's
//! "within 2 %"; these tests pin what the seed's term does.
//!
//! Morris et al.'s form (`viscous_term = morris`) sums Σ W' z²/r instead, 1.011 and 0.999 of
//! its integral on the same lattices, and with their no-slip wall (the wall particles' velocity
//! extrapolated to zero at the surface, `rates.rs`) the profile is within 2 %. Measured:
//!   cubic spline: ν_eff/ν = 0.997 (5 mm), 0.999 (2.5 mm); worst row 1.07 %, 0.68 % of u_max
//!   Wendland C2:  ν_eff/ν = 0.981 (5 mm), 0.984 (2.5 mm); worst row 0.97 %, 1.43 % of u_max
//! Without the no-slip wall (β = 1) the same form slips by 0.88 / 1.14 mm/s at 5 mm (worst
//! 8.4 % / 11.5 %), and with Morris's cap of β at 1.5 by 0.26 / 0.40 mm/s (2.5 % / 4.6 %).

mod common;

use common::scenes::simulation;
use sphwave::math::widen;

const DEPTH: f64 = 0.1;
const FORCE: f64 = 0.01;
const NU: f64 = 1e-3;

/// A 2D channel 0.05 m long (periodic) and DEPTH high, full of a fluid of ν = 1e-3 m²/s driven
/// by FORCE along x, dynamic walls of four layers, `solver` settings added.
fn channel(solver: &str) -> String {
    format!(
        r#"
dimension 2
param dp = 5 mm
fluid oil {{ density = 1000 kg/m^3  viscosity = 1 Pa*s  sound_speed = 0.5 m/s  eos = tait }}
plugin dynamic {{ layers = 4 }}
tank {{ min = (0, 0) m  max = (0.05, {DEPTH}) m  top = closed  periodic = x }}
water channel {{ min = (0, 0) m  max = (0.05, {DEPTH}) m }}
solver {{ {solver}  spacing = $dp  end_time = 6 s  gravity = ({FORCE}, 0) m/s^2  boundary = dynamic }}
"#
    )
}

/// The row-averaged u(z) after 6 s (six times the slowest mode's decay time d²/(π² ν)) against
/// the analytic profile; every particle kept once and inside the period.
/// What a run's steady profile shows.
struct Profile {
    /// The largest |u − u_exact| of a row, over u_max.
    worst: f64,
    /// ν_eff / ν of the fit.
    viscosity: f64,
    /// The fit's slip at the walls, over u_max.
    slip: f64,
}

fn steady_profile(solver: &str) -> Profile {
    let (scene, mut sim) = simulation(&channel(solver), &[]);
    let n0 = sim.fluid.len();
    while sim.time < 6.0 {
        sim.step().unwrap_or_else(|e| panic!("{solver}: {e:?}"));
    }
    assert_eq!(sim.fluid.len(), n0, "particles are neither lost nor doubled at the faces");
    let tank = scene.tank.shape;
    assert!(sim.fluid.pos.iter().all(|p| p.x >= tank.min.x && p.x < tank.max.x), "every particle inside");
    let dp = scene.solver.spacing;
    let rows = (DEPTH / dp).round() as usize;
    let (mut sum, mut count) = (vec![0.0; rows], vec![0usize; rows]);
    for (p, v) in sim.fluid.pos.iter().zip(&sim.fluid.vel) {
        let row = ((p.z / dp).floor().max(0.0) as usize).min(rows - 1);
        sum[row] += widen(v).x;
        count[row] += 1;
    }
    let u_max = FORCE * DEPTH * DEPTH / (8.0 * NU);
    let mut worst: f64 = 0.0;
    let mut line = String::new();
    for row in 0..rows {
        let z = (row as f64 + 0.5) * dp;
        let expected = FORCE * z * (DEPTH - z) / (2.0 * NU);
        let got = sum[row] / count[row].max(1) as f64;
        worst = worst.max((got - expected).abs() / u_max);
        if row % 4 == 0 {
            line += &format!(" z {:.1} mm: {:.3}/{:.3}", z * 1e3, got * 1e3, expected * 1e3);
        }
    }
    // The least-squares fit u = slip + k z (d − z): k = F / (2 ν_eff).
    let (mut sxx, mut sx, mut sxy, mut sy, mut n) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for row in 0..rows {
        let z = (row as f64 + 0.5) * dp;
        let x = z * (DEPTH - z);
        let y = sum[row] / count[row].max(1) as f64;
        (sxx, sx, sxy, sy, n) = (sxx + x * x, sx + x, sxy + x * y, sy + y, n + 1.0);
    }
    let k = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    let slip = (sy - k * sx) / n;
    println!(
        "{solver}: worst |u − u_exact| / u_max = {:.4}; fit: ν_eff / ν = {:.4}, slip {:.3} mm/s (u in mm/s:{line})",
        worst,
        FORCE / (2.0 * k) / NU,
        slip * 1e3
    );
    Profile { worst, viscosity: FORCE / (2.0 * k) / NU, slip: slip / u_max }
}

#[test]
fn poiseuille_flow_with_the_cubic_spline_has_nine_tenths_of_the_viscosity() {
    let p = steady_profile("kernel = cubic_spline");
    assert!((0.86..0.92).contains(&p.viscosity), "ν_eff / ν = {}", p.viscosity);
    assert!((0.0..0.08).contains(&p.slip), "slip {}", p.slip);
    assert!(p.worst < 0.21, "{}", p.worst);
}

#[test]
fn poiseuille_flow_with_the_wendland_kernel_has_nineteen_twentieths_of_the_viscosity() {
    let p = steady_profile("kernel = wendland");
    assert!((0.93..0.98).contains(&p.viscosity), "ν_eff / ν = {}", p.viscosity);
    assert!((0.0..0.09).contains(&p.slip), "slip {}", p.slip);
    assert!(p.worst < 0.15, "{}", p.worst);
}

#[test]
fn a_periodic_tank_is_refused_where_its_walls_could_not_repeat() {
    use sphwave::frontend::check_scenario;
    use sphwave::plugin::HostCatalog;
    use sphwave::scene::BuildOptions;
    let catalog = HostCatalog::from_env();
    let errors = |text: &str| -> Vec<String> {
        let checked = check_scenario("channel.wave", text.as_bytes(), &BuildOptions::default(), &catalog);
        checked
            .diagnostics
            .iter()
            .filter(|d| d.severity == sphwave::scenario::Severity::Error)
            .map(|d| d.message.clone())
            .collect()
    };
    assert!(errors(&channel("")).is_empty(), "{:?}", errors(&channel("")));
    let uneven = channel("").replace("max = (0.05, 0.1) m  top", "max = (0.0512, 0.1) m  top");
    assert!(errors(&uneven).iter().any(|m| m.contains("whole number of spacings")), "{:?}", errors(&uneven));
    let repulsive = channel("").replace("boundary = dynamic", "boundary = repulsive");
    assert!(errors(&repulsive).iter().any(|m| m.contains("join the sums")), "{:?}", errors(&repulsive));
    let obstacle = channel("") + "obstacle pile { min = (0.02, 0.0) m  max = (0.03, 0.02) m }\n";
    assert!(errors(&obstacle).iter().any(|m| m.contains("no obstacle")), "{:?}", errors(&obstacle));
}

#[test]
fn poiseuille_flow_with_morris_term_and_the_cubic_spline_is_within_two_percent() {
    let p = steady_profile("kernel = cubic_spline  viscous_term = morris");
    assert!((0.985..1.015).contains(&p.viscosity), "ν_eff / ν = {}", p.viscosity);
    assert!(p.slip.abs() < 0.02, "slip {}", p.slip);
    assert!(p.worst < 0.02, "{}", p.worst);
}

#[test]
fn poiseuille_flow_with_morris_term_and_the_wendland_kernel_is_within_two_percent() {
    let p = steady_profile("kernel = wendland  viscous_term = morris");
    assert!((0.97..1.01).contains(&p.viscosity), "ν_eff / ν = {}", p.viscosity);
    assert!(p.slip.abs() < 0.02, "slip {}", p.slip);
    assert!(p.worst < 0.02, "{}", p.worst);
}
