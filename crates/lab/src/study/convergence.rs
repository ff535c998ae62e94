//! Self-convergence of a grid study's figures under refinement: every series of three or more
//! spacings (joined as the cost chart joins them: one per setting of the other grid axes) has
//! its three finest runs' impulses, plateau and peak (arrivals lined up) extrapolated to zero
//! spacing (Richardson) with the grid-convergence index of the finest run, by the procedure of
//! Celik et al. (2008, J. Fluids Eng. 130, 078001) for refinement ratios that differ
//! (20 / 14 / 10 mm: 1.43 and 1.40).

use crate::markdown::{table, Align};
use crate::study::report::VariantRun;
use crate::validation::force_score::ForceFigures;

/// One figure's extrapolation from three spacings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Richardson {
    /// The observed order of convergence p.
    pub order: f64,
    /// The figure at zero spacing.
    pub extrapolated: f64,
    /// The finest run's grid-convergence index: Fs |φ1 − φ2| / |φ1| / (r21^p' − 1), a band (as
    /// a fraction of φ1) that holds the converged value with about 95 % confidence when the
    /// runs are in the asymptotic range. p' = min(p, 2), SPH's formal order at best, so an
    /// accidental agreement of two runs (a huge p) does not shrink the band to nothing; the
    /// safety factor Fs is 1.25 in the asymptotic range and 3 outside it (Roache 1998).
    pub gci_fine: f64,
    /// 0.5 ≤ p ≤ 4 and not oscillatory: the three runs look like a converging sequence.
    pub asymptotic: bool,
    /// The differences change sign between the pairs of runs: the figure oscillates under
    /// refinement, and p, the extrapolation and the GCI are not to be trusted.
    pub oscillatory: bool,
}

/// The order a GCI's band is computed with at most: SPH's formal order with these kernels.
const FORMAL_ORDER: f64 = 2.0;

/// Why three values give no extrapolation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NoExtrapolation {
    /// Two neighbouring runs agree exactly: nothing to extrapolate from.
    EqualValues,
    /// The fixed-point iteration for p found no order (diverged or not a number).
    NoOrder,
}

/// `h` the spacings and `phi` the figure, finest first (h1 < h2 < h3).
pub fn richardson(h: [f64; 3], phi: [f64; 3]) -> Result<Richardson, NoExtrapolation> {
    let (r21, r32) = (h[1] / h[0], h[2] / h[1]);
    let (e21, e32) = (phi[1] - phi[0], phi[2] - phi[1]);
    if e21 == 0.0 || e32 == 0.0 {
        return Err(NoExtrapolation::EqualValues);
    }
    let s = (e32 / e21).signum();
    let ratio = (e32 / e21).abs().ln();
    // p = |ln|ε32/ε21| + q(p)| / ln r21 with q(p) = ln((r21^p − s) / (r32^p − s)), by
    // fixed-point iteration from q = 0 (Celik et al.'s eqs. 3–5).
    let mut p = ratio.abs() / r21.ln();
    for _ in 0..200 {
        let q = ((r21.powf(p) - s) / (r32.powf(p) - s)).ln();
        let next = (ratio + q).abs() / r21.ln();
        if !next.is_finite() {
            return Err(NoExtrapolation::NoOrder);
        }
        let done = (next - p).abs() < 1e-10 * p.max(1.0);
        p = next;
        if done {
            break;
        }
    }
    if !p.is_finite() || p <= 0.0 {
        return Err(NoExtrapolation::NoOrder);
    }
    let rp = r21.powf(p);
    let oscillatory = s < 0.0;
    let asymptotic = !oscillatory && (0.5..=4.0).contains(&p);
    let safety = if asymptotic { 1.25 } else { 3.0 };
    Ok(Richardson {
        order: p,
        extrapolated: (rp * phi[0] - phi[1]) / (rp - 1.0),
        gci_fine: safety * (e21 / phi[0]).abs() / (r21.powf(p.min(FORMAL_ORDER)) - 1.0),
        oscillatory,
        asymptotic,
    })
}

/// How to read one figure from a run's (aligned) figures.
type Pick = fn(&ForceFigures) -> f64;

/// The figures extrapolated: label and how to read it.
const FIGURES: [(&str, Pick); 4] = [
    ("impulse 1.2 s [N s]", |f| f.impulse_ns[1]),
    ("impulse 2.0 s [N s]", |f| f.impulse_ns[2]),
    ("plateau [N]", |f| f.plateau_n),
    ("peak [N]", |f| f.peak_n),
];

/// The report's section, or nothing when no series has three scored spacings.
pub fn section(runs: &[VariantRun]) -> String {
    let mut series: Vec<(String, Vec<&VariantRun>)> = Vec::new();
    for r in runs.iter().filter(|r| r.aligned.is_some() && r.spacing_m > 0.0) {
        let Some((name, _)) = r.series_and_point() else { continue };
        match series.iter_mut().find(|(n, _)| *n == name) {
            Some((_, members)) => members.push(r),
            None => series.push((name, vec![r])),
        }
    }
    series.retain(|(_, members)| members.len() >= 3);
    if series.is_empty() {
        return String::new();
    }
    let mut md = String::from(
        "\n## Convergence under refinement\n\nThe three finest spacings of each series, arrivals lined up: \
         each figure extrapolated to zero spacing (Richardson) with its observed order p and the finest \
         run's grid-convergence index (GCI, Celik et al. 2008, for unequal refinement ratios), the band \
         around the finest run's value that should hold the converged one, computed with p at most 2 \
         (SPH's formal order) and a safety factor of 1.25, or 3 where the runs are not asymptotic \
         (Roache). *oscillatory*: the figure's changes flip sign between the pairs of runs; *not \
         asymptotic*: p is outside 0.5-4. In both cases p and the extrapolation are not to be \
         trusted, and the spread of the three runs is the honest error bar.\n",
    );
    for (name, mut members) in series {
        members.sort_by(|a, b| a.spacing_m.total_cmp(&b.spacing_m));
        let three = &members[..3];
        let h = [three[0].spacing_m, three[1].spacing_m, three[2].spacing_m];
        md.push_str(&format!(
            "\n### {}\n\nSpacings {:.0} / {:.0} / {:.0} mm (fine / medium / coarse).\n\n",
            if name.is_empty() { "sphwave" } else { &name },
            1e3 * h[0],
            1e3 * h[1],
            1e3 * h[2]
        ));
        md.push_str(&figure_table(three, h));
    }
    md
}

fn figure_table(three: &[&VariantRun], h: [f64; 3]) -> String {
    let columns = [
        ("figure", Align::Left),
        ("coarse", Align::Right),
        ("medium", Align::Right),
        ("fine", Align::Right),
        ("order p", Align::Right),
        ("extrapolated", Align::Right),
        ("vs experiment", Align::Right),
        ("GCI fine", Align::Right),
        ("", Align::Left),
    ];
    let rows: Vec<Vec<String>> = FIGURES
        .iter()
        .filter_map(|(label, pick)| {
            let scores: Vec<_> = three.iter().filter_map(|r| r.aligned.as_ref()).collect();
            let phi = [pick(&scores[0].sim), pick(&scores[1].sim), pick(&scores[2].sim)];
            let measured = pick(&scores[0].exp);
            let mut row = vec![label.to_string(), format!("{:.3}", phi[2]), format!("{:.3}", phi[1])];
            row.push(format!("{:.3}", phi[0]));
            match richardson(h, phi) {
                Ok(r) => row.extend([
                    format!("{:.2}", r.order),
                    format!("{:.3}", r.extrapolated),
                    format!("{:+.1} %", 100.0 * (r.extrapolated / measured - 1.0)),
                    format!("{:.1} %", 100.0 * r.gci_fine),
                    match (r.oscillatory, r.asymptotic) {
                        (true, _) => "oscillatory".into(),
                        (false, false) => "p outside 0.5-4: not asymptotic".into(),
                        _ => String::new(),
                    },
                ]),
                Err(why) => row.extend([
                    "-".into(),
                    "-".into(),
                    "-".into(),
                    "-".into(),
                    match why {
                        NoExtrapolation::EqualValues => "two runs agree exactly".into(),
                        NoExtrapolation::NoOrder => "no order of convergence".into(),
                    },
                ]),
            }
            phi.iter().all(|x| x.is_finite()).then_some(row)
        })
        .collect();
    table(&columns, &rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_order_figure_is_extrapolated_to_its_limit() {
        let h = [0.010, 0.014, 0.020];
        let phi = h.map(|h| 1.0 + 500.0 * h * h);
        let r = richardson(h, phi).unwrap();
        assert!((r.order - 2.0).abs() < 1e-6, "p = {}", r.order);
        assert!((r.extrapolated - 1.0).abs() < 1e-9, "extrapolated {}", r.extrapolated);
        // GCI = 1.25 |φ1 − φ2| / φ1 / (r^p − 1) with r = 1.4 and p = 2.
        let expected = 1.25 * (phi[1] - phi[0]) / phi[0] / (1.4f64.powi(2) - 1.0);
        assert!((r.gci_fine - expected).abs() < 1e-9);
        assert!(!r.oscillatory && r.asymptotic);
        // Two runs that agree by accident: a huge p, but the band keeps p = 2 and Fs = 3.
        let r = richardson(h, [1.0, 1.0 + 1e-6, 1.3]).unwrap();
        assert!(r.order > 4.0 && !r.asymptotic, "{r:?}");
        assert!((r.gci_fine - 3.0 * 1e-6 / (1.4f64.powi(2) - 1.0)).abs() < 1e-9, "{r:?}");
    }

    #[test]
    fn a_first_order_figure_on_unequal_ratios_is_found_first_order() {
        let h = [0.010, 0.014, 0.020];
        let r = richardson(h, h.map(|h| 3.0 - 40.0 * h)).unwrap();
        assert!((r.order - 1.0).abs() < 1e-6 && (r.extrapolated - 3.0).abs() < 1e-9, "{r:?}");
    }

    #[test]
    fn a_figure_that_flips_between_refinements_is_marked_oscillatory() {
        let r = richardson([0.010, 0.014, 0.020], [1.0, 1.1, 0.9]).unwrap();
        assert!(r.oscillatory && !r.asymptotic);
        assert_eq!(richardson([0.010, 0.014, 0.020], [1.0, 1.0, 0.9]), Err(NoExtrapolation::EqualValues));
    }
}
