//! What a force probe derives from its raw series at the end (or when asked mid-run): the
//! filtered force and the cumulative impulse, and the figures a user looks at first.

use std::collections::BTreeMap;

use crate::math::{Real, Vec3};
use crate::probes::SampleTable;
use crate::scene::Filter;
use crate::signal::{filter, impulse};

/// Header of the raw force file; the checker reads the first `t*` and the first `fx*` column.
pub const RAW_HEADER: &[&str] = &["t", "fx", "fy", "fz"];
/// Header of `<name>.filtered.csv` (a probe with a filter).
pub const FILTERED_HEADER: &[&str] = &["t", "fx_filtered", "fy_filtered", "fz_filtered", "impulse"];
/// Header of `<name>.impulse.csv` (a probe without a filter).
pub const IMPULSE_HEADER: &[&str] = &["t", "impulse"];

/// The raw series split into times and force vectors.
pub fn series(table: &SampleTable) -> (Vec<Real>, Vec<Vec3>) {
    let times = table.times();
    let forces = table.rows().map(|r| Vec3::new(r[1], r[2], r[3])).collect();
    (times, forces)
}

/// The derived table: filtered force and impulse with a filter, impulse alone without.
pub fn derived(table: &SampleTable, filter: Option<Filter>) -> (&'static [&'static str], Vec<Vec<Real>>) {
    let (times, forces) = series(table);
    let impulse = impulse::of_magnitude(&times, &forces);
    match filter {
        Some(Filter::Triangular { width }) => {
            let filtered = filter::triangular(&times, &forces, width);
            let rows = (0..times.len())
                .map(|i| vec![times[i], filtered[i].x, filtered[i].y, filtered[i].z, impulse[i]])
                .collect();
            (FILTERED_HEADER, rows)
        }
        None => (IMPULSE_HEADER, times.iter().zip(&impulse).map(|(&t, &i)| vec![t, i]).collect()),
    }
}

/// Peak |F|, peak filtered Fx, final impulse of |F| (the seed's) and of |Fx| (the checker's).
pub fn figures(table: &SampleTable, filter: Option<Filter>) -> BTreeMap<String, Real> {
    let mut out = BTreeMap::new();
    let (times, forces) = series(table);
    if times.is_empty() {
        return out;
    }
    let (i_peak, peak) = arg_max(forces.iter().map(|f| f.norm()));
    out.insert("peak_force_N".into(), peak);
    out.insert("peak_force_t_s".into(), times[i_peak]);
    if let Some(Filter::Triangular { width }) = filter {
        let fx: Vec<Real> = forces.iter().map(|f| f.x).collect();
        let (i, peak_fx) = arg_max(filter::triangular(&times, &fx, width).into_iter());
        out.insert("peak_filtered_fx_N".into(), peak_fx);
        out.insert("peak_filtered_fx_t_s".into(), times[i]);
    }
    let final_of = |g: Vec<Real>| *impulse::cumulative(&times, &g).last().unwrap_or(&0.0);
    out.insert("impulse_Ns".into(), final_of(forces.iter().map(|f| f.norm()).collect()));
    out.insert("impulse_abs_fx_Ns".into(), final_of(forces.iter().map(|f| f.x.abs()).collect()));
    out
}

/// Index and value of the first maximum.
pub(crate) fn arg_max(values: impl Iterator<Item = Real>) -> (usize, Real) {
    values.enumerate().fold((0, Real::NEG_INFINITY), |best, (i, v)| if v > best.1 { (i, v) } else { best })
}
