//! A wave flume scored against linear theory: the wave maker's target, the gauges' records and
//! the windows in which each record is clean. Distances run from the paddle's wet face at rest
//! along the direction the waves travel.
//!
//! Windows (group velocity c_g, ramp time t_r, gauge at distance s, reflector at distance s_r):
//! - **clean**: from the fully ramped train's arrival, t_r + s / c_g, to the first reflection's
//!   return, (2 s_r - s) / c_g, the reflector being the nearest damping zone's start or else
//!   the far wall (so no reflected energy is in it);
//! - **reflected**: from the fully ramped train's reflection off the far wall back at the gauge,
//!   t_r + (2 s_wall - s) / c_g, to the record's end: incident and reflected both steady.

use super::harmonic::{fit_harmonic, zero_up_crossing_heights, Harmonic};
use super::reflection::{separate, wave_number_from_lag};
use sphwave_core::scene::{BodyKind, DisplacementLaw, ProbeKind, Scene, TargetWave};

/// The flume's geometry and target, read from its scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Flume {
    pub paddle: String,
    pub target: TargetWave,
    pub ramp: f64,
    /// x of the paddle's wet face at rest [m].
    pub paddle_face: f64,
    /// +1 when the waves travel towards +x, -1 towards -x.
    pub sign: f64,
    /// Distance from the paddle face to the far wall [m].
    pub far_wall: f64,
    /// Distance to the nearest damping zone's start, if the flume has one [m].
    pub absorber: Option<f64>,
    /// The surface gauges: name and distance from the paddle face [m], nearest first.
    pub gauges: Vec<(String, f64)>,
}

impl Flume {
    /// The scene's one wave maker (an obstacle with `motion = wave`, moved along x) and its
    /// surface gauges in front of it; an error says what is missing.
    pub fn of(scene: &Scene) -> Result<Flume, String> {
        let mut makers = scene.bodies.iter().filter_map(|b| match &b.motion {
            Some(m) => match &m.law {
                DisplacementLaw::Wave(w) => Some((b, m.push_direction(), *w)),
                _ => None,
            },
            None => None,
        });
        let Some((body, direction, wave)) = makers.next() else {
            return Err("the scene has no wave maker (an obstacle with `motion = wave { .. }`)".into());
        };
        if makers.next().is_some() {
            return Err("the scene has several wave makers; a flume is scored with one".into());
        }
        if (direction.x.abs() - 1.0).abs() > 1e-9 {
            return Err(format!("wave maker `{}` does not move along x: a flume is scored along x", body.name));
        }
        let BodyKind::Obstacle { shape } = &body.kind else {
            return Err(format!("wave maker `{}` is not an obstacle", body.name));
        };
        let shape = shape.bounds();
        let sign = direction.x.signum();
        let tank = scene.tank.shape;
        let (paddle_face, wall) = if sign > 0.0 { (shape.max.x, tank.max.x) } else { (shape.min.x, tank.min.x) };
        let distance = |x: f64| sign * (x - paddle_face);
        let absorber =
            scene.damping.iter().map(|z| distance(z.from).min(distance(z.to))).filter(|s| *s > 0.0).reduce(f64::min);
        let mut gauges: Vec<(String, f64)> = scene
            .probes
            .iter()
            .filter_map(|p| match p.kind {
                ProbeKind::SurfaceHeight { x, .. } if distance(x) > 0.0 => Some((p.name.clone(), distance(x))),
                _ => None,
            })
            .collect();
        gauges.sort_by(|a, b| a.1.total_cmp(&b.1));
        if gauges.is_empty() {
            return Err("the flume has no surface gauge in front of its wave maker".into());
        }
        Ok(Flume {
            paddle: body.name.clone(),
            target: wave.target,
            ramp: wave.ramp,
            paddle_face,
            sign,
            far_wall: distance(wall),
            absorber,
            gauges,
        })
    }

    /// The clean window at distance `s`, or `None` when the reflection is back before the train.
    pub fn clean_window(&self, s: f64) -> Option<(f64, f64)> {
        let cg = self.target.group_velocity();
        let reflector = self.absorber.unwrap_or(self.far_wall);
        let (from, to) = (self.ramp + s / cg, (2.0 * reflector - s) / cg);
        (to > from).then_some((from, to))
    }

    /// When incident and reflected waves are both fully there at distance `s`.
    pub fn reflected_from(&self, s: f64) -> f64 {
        self.ramp + (2.0 * self.far_wall - s) / self.target.group_velocity()
    }
}

/// One gauge's record: times [s] and free-surface heights above the floor [m].
#[derive(Debug, Clone, PartialEq)]
pub struct GaugeRecord {
    pub t: Vec<f64>,
    pub height: Vec<f64>,
}

/// One gauge over its clean window.
#[derive(Debug, Clone, PartialEq)]
pub struct GaugeScore {
    pub name: String,
    pub distance: f64,
    /// The window fitted (whole periods), or `None` when the gauge has no clean window or the
    /// record does not reach it.
    pub window: Option<(f64, f64)>,
    /// Mean zero-up-crossing height [m] and the number of waves in it.
    pub mean_height: Option<f64>,
    pub waves: usize,
    /// Twice the first harmonic's amplitude [m].
    pub first_harmonic_height: Option<f64>,
    /// Mean level in the window less the gauge's reading at t = 0 [m], and its drift [m/s].
    pub set_down: Option<f64>,
    pub drift: Option<f64>,
}

impl GaugeScore {
    /// (mean height / target) - 1.
    pub fn height_error(&self, target: &TargetWave) -> Option<f64> {
        self.mean_height.map(|h| h / target.height - 1.0)
    }
}

/// The celerity between two gauges from their phase lag over the windows they share.
#[derive(Debug, Clone, PartialEq)]
pub struct CelerityScore {
    pub from: String,
    pub to: String,
    pub window: (f64, f64),
    pub celerity: f64,
}

/// Incident and reflected waves at a pair of gauges, past the far wall's reflection.
#[derive(Debug, Clone, PartialEq)]
pub struct ReflectionScore {
    pub gauges: (String, String),
    pub window: (f64, f64),
    pub spacing_in_wavelengths: f64,
    pub incident_height: f64,
    pub coefficient: f64,
}

/// Everything a flume run is judged by.
#[derive(Debug, Clone, PartialEq)]
pub struct FlumeScore {
    pub gauges: Vec<GaugeScore>,
    pub celerities: Vec<CelerityScore>,
    /// `None` when no pair of gauges lies well apart (Goda and Suzuki's 0.05 < D/L < 0.45), or
    /// the record ends before the reflection is established.
    pub reflection: Option<ReflectionScore>,
}

/// Score the records (`records[i]` for `flume.gauges[i]`).
pub fn score_flume(flume: &Flume, records: &[GaugeRecord]) -> FlumeScore {
    let period = flume.target.period;
    let end_of = |r: &GaugeRecord| r.t.last().copied().unwrap_or(0.0);
    let fit = |r: &GaugeRecord, (from, to): (f64, f64)| fit_harmonic(&r.t, &r.height, period, from, to.min(end_of(r)));
    let gauges: Vec<GaugeScore> = flume
        .gauges
        .iter()
        .zip(records)
        .map(|((name, s), r)| {
            let h = flume.clean_window(*s).and_then(|w| fit(r, w));
            let heights =
                h.map(|h| zero_up_crossing_heights(&r.t, &r.height, h.mean, h.from, h.to)).unwrap_or_default();
            let rest = r.height.first().copied().unwrap_or(f64::NAN);
            GaugeScore {
                name: name.clone(),
                distance: *s,
                window: h.map(|h| (h.from, h.to)),
                mean_height: (!heights.is_empty()).then(|| heights.iter().sum::<f64>() / heights.len() as f64),
                waves: heights.len(),
                first_harmonic_height: h.map(|h| 2.0 * h.amplitude.norm()),
                set_down: h.map(|h| h.mean - rest),
                drift: h.map(|h| h.drift),
            }
        })
        .collect();

    let k = flume.target.wave_number();
    let omega = flume.target.angular_frequency();
    let mut celerities = Vec::new();
    let n = flume.gauges.len();
    let mut pairs: Vec<(usize, usize)> = (1..n).map(|j| (j - 1, j)).collect();
    if n > 2 {
        pairs.push((0, n - 1));
    }
    for (a, b) in pairs {
        let (Some(wa), Some(wb)) = (flume.clean_window(flume.gauges[a].1), flume.clean_window(flume.gauges[b].1))
        else {
            continue;
        };
        let shared = (wa.0.max(wb.0), wa.1.min(wb.1));
        let (Some(ha), Some(hb)) = (fit(&records[a], shared), fit(&records[b], shared)) else { continue };
        let (sa, sb) = (flume.gauges[a].1, flume.gauges[b].1);
        let k_found = wave_number_from_lag(ha.amplitude, sa, hb.amplitude, sb, k);
        celerities.push(CelerityScore {
            from: flume.gauges[a].0.clone(),
            to: flume.gauges[b].0.clone(),
            window: (ha.from, ha.to),
            celerity: omega / k_found,
        });
    }
    let reflection = best_reflection_pair(flume).and_then(|(a, b)| {
        let (sa, sb) = (flume.gauges[a].1, flume.gauges[b].1);
        let from = flume.reflected_from(sa.min(sb));
        let to = end_of(&records[a]).min(end_of(&records[b]));
        let (ha, hb): (Harmonic, Harmonic) = (fit(&records[a], (from, to))?, fit(&records[b], (from, to))?);
        let sep = separate(ha.amplitude, sa, hb.amplitude, sb, k).ok()?;
        Some(ReflectionScore {
            gauges: (flume.gauges[a].0.clone(), flume.gauges[b].0.clone()),
            window: (ha.from, ha.to),
            spacing_in_wavelengths: (sb - sa).abs() * k / (2.0 * std::f64::consts::PI),
            incident_height: 2.0 * sep.incident.norm(),
            coefficient: sep.coefficient(),
        })
    });
    FlumeScore { gauges, celerities, reflection }
}

/// The pair of gauges whose spacing is nearest a quarter wavelength, if one lies within Goda and
/// Suzuki's 0.05-0.45 (modulo one half).
fn best_reflection_pair(flume: &Flume) -> Option<(usize, usize)> {
    let l = flume.target.wavelength();
    let n = flume.gauges.len();
    let mut best: Option<((usize, usize), f64)> = None;
    for a in 0..n {
        for b in a + 1..n {
            let d = (flume.gauges[b].1 - flume.gauges[a].1) / l;
            let within_half = d - (2.0 * d).floor() / 2.0; // 0 .. 0.5
            let off_quarter = (within_half - 0.25).abs();
            if off_quarter <= 0.2 && best.is_none_or(|(_, o)| off_quarter < o) {
                best = Some(((a, b), off_quarter));
            }
        }
    }
    best.map(|(pair, _)| pair)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Complex;

    /// The record of an incident wave and its reflection (coefficient `kr`) at distance `s`.
    fn synthetic(flume: &Flume, s: f64, kr: f64, dt: f64, end: f64) -> GaugeRecord {
        let t: Vec<f64> = (0..=(end / dt).round() as usize).map(|i| i as f64 * dt).collect();
        let (k, w) = (flume.target.wave_number(), flume.target.angular_frequency());
        let a = 0.5 * flume.target.height;
        let z = Complex::from_polar(a, -k * s) + Complex::from_polar(kr * a, k * s + 0.4);
        let mut height: Vec<f64> =
            t.iter().map(|&ti| flume.target.depth + (z * Complex::from_polar(1.0, w * ti)).re).collect();
        height[0] = flume.target.depth; // the gauge's reading at rest
        GaugeRecord { t, height }
    }

    fn flume() -> Flume {
        Flume {
            paddle: "paddle".into(),
            target: TargetWave { height: 0.04, period: 1.2, depth: 0.5, gravity: 9.81 },
            ramp: 2.4,
            paddle_face: 0.45,
            sign: 1.0,
            far_wall: 6.05,
            absorber: None,
            gauges: vec![("wg1".into(), 1.55), ("wg2".into(), 2.05), ("wg3".into(), 2.55)],
        }
    }

    #[test]
    fn windows_run_from_the_ramped_train_to_the_reflection() {
        let f = flume();
        let cg = f.target.group_velocity();
        let (from, to) = f.clean_window(1.55).unwrap();
        assert!((from - (2.4 + 1.55 / cg)).abs() < 1e-12 && (to - (2.0 * 6.05 - 1.55) / cg).abs() < 1e-12);
        let short = Flume { absorber: Some(1.0), ..f };
        assert!(short.clean_window(1.55).is_none());
    }

    #[test]
    fn a_steady_incident_and_reflected_pair_is_scored_back() {
        let f = flume();
        // Incident everywhere, plus a reflection of 0.2 (the clean window would hold none in a
        // real flume; this checks the arithmetic, each figure against what was put in).
        let records: Vec<GaugeRecord> = f.gauges.iter().map(|(_, s)| synthetic(&f, *s, 0.2, 0.01, 30.0)).collect();
        let score = score_flume(&f, &records);
        let r = score.reflection.expect("a pair 0.24 L apart");
        assert!((r.coefficient - 0.2).abs() < 1e-6, "{}", r.coefficient);
        assert!((r.incident_height - 0.04).abs() < 1e-8);
        let pure: Vec<GaugeRecord> = f.gauges.iter().map(|(_, s)| synthetic(&f, *s, 0.0, 0.01, 30.0)).collect();
        let score = score_flume(&f, &pure);
        for g in &score.gauges {
            assert!(g.waves >= 2, "{g:?}");
            assert!(g.height_error(&f.target).unwrap().abs() < 1e-3, "{g:?}");
            assert!(g.set_down.unwrap().abs() < 1e-9 && g.drift.unwrap().abs() < 1e-9, "{g:?}");
        }
        assert_eq!(score.celerities.len(), 3);
        for c in &score.celerities {
            assert!((c.celerity / f.target.celerity() - 1.0).abs() < 1e-9, "{c:?}");
        }
    }
}
