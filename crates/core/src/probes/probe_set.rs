//! The probes a scene declares, sampled after every step. Each probe writes its raw rows to
//! `probes/<name>.csv` as it goes (when the scene's output asks for CSV) and keeps them in memory
//! for what it derives at the end. A scene without probes costs nothing per step.

use std::collections::BTreeMap;
use std::io;
use std::path::{Path, PathBuf};

use crate::files::csv::{self, CsvWriter};
use crate::math::{Real, Vec3};
use crate::probes::force::{self, RAW_HEADER};
use crate::probes::point::shepard_at;
use crate::probes::{pressure_on_face, FrontGauge, ProbeSummary, SampleClock, SampleTable, SurfaceGauge};
use crate::scene::{BodyId, Filter, ProbeKind, Scene};
use crate::solver::StepView;

const VELOCITY_HEADER: &[&str] = &["t", "u", "v", "w", "kernel_sum"];
const PRESSURE_HEADER: &[&str] = &["t", "p", "kernel_sum"];
const SURFACE_HEADER: &[&str] = &["t", "height"];
const FRONT_HEADER: &[&str] = &["t", "x_front"];

/// All probes of one run.
pub struct ProbeSet {
    recorders: Vec<Recorder>,
}

/// What one probe measures.
enum Gauge {
    Force {
        bodies: Vec<BodyId>,
        filter: Option<Filter>,
    },
    Velocity {
        at: Vec3,
    },
    /// `face`: the point is on a solid's face of this outward normal, read by
    /// `pressure_on_face` from this far (one spacing) inside the water.
    Pressure {
        at: Vec3,
        face: Option<(Vec3, Real)>,
    },
    Surface(SurfaceGauge),
    Front(FrontGauge),
}

struct Recorder {
    name: String,
    gauge: Gauge,
    clock: SampleClock,
    table: SampleTable,
    /// The raw CSV, when the scene writes CSV.
    csv: Option<CsvWriter>,
    /// Where derived files go (`probes/`), when the scene writes CSV.
    dir: Option<PathBuf>,
}

impl ProbeSet {
    /// One recorder per declared probe. With `scene.output.probe_csv`, creates
    /// `dir/probes/<name>.csv` with its header row; otherwise samples stay in memory.
    pub fn new(scene: &Scene, dir: &Path) -> io::Result<Self> {
        if scene.output.probe_csv && !scene.probes.is_empty() {
            csv::create_dir(&dir.join("probes"))?;
        }
        let mut set = ProbeSet::without_files(scene, dir);
        for r in &mut set.recorders {
            if let Some(probes_dir) = &r.dir {
                let path = probes_dir.join(format!("{}.csv", r.name));
                r.csv = Some(CsvWriter::create(&path, r.gauge.header())?);
            }
        }
        Ok(set)
    }

    /// The recorders of `scene`, their CSV files not opened yet.
    fn without_files(scene: &Scene, dir: &Path) -> Self {
        let probes_dir = dir.join("probes");
        let recorders = scene
            .probes
            .iter()
            .map(|probe| {
                let gauge = match probe.kind.clone() {
                    ProbeKind::Force { bodies } => Gauge::Force { bodies, filter: probe.filter },
                    ProbeKind::Velocity { at } => Gauge::Velocity { at },
                    ProbeKind::Pressure { at, on } => Gauge::Pressure {
                        at,
                        face: on.map(|f| {
                            let (axis, upper) = f.face.axis();
                            let mut n = Vec3::zeros();
                            n[axis] = if upper { 1.0 } else { -1.0 };
                            (n, scene.solver.spacing)
                        }),
                    },
                    ProbeKind::SurfaceHeight { x, y } => Gauge::Surface(SurfaceGauge::in_scene(scene, x, y)),
                    ProbeKind::Front => Gauge::Front(FrontGauge { spacing: scene.solver.spacing }),
                };
                Recorder {
                    name: probe.name.clone(),
                    clock: SampleClock::new(probe.every),
                    table: SampleTable::new(gauge.header()),
                    gauge,
                    csv: None,
                    dir: scene.output.probe_csv.then(|| probes_dir.clone()),
                }
            })
            .collect();
        ProbeSet { recorders }
    }

    /// Append every probe's clock, samples and CSV length to `e` (flushing the CSVs first, so
    /// the lengths are what is on disk).
    pub fn save(&mut self, e: &mut crate::checkpoint::Encoder) -> io::Result<()> {
        e.u64(self.recorders.len() as u64);
        for r in &mut self.recorders {
            e.text(&r.name);
            e.u64(r.clock.next_index());
            e.reals(r.table.values());
            let len = match &mut r.csv {
                Some(csv) => csv.flushed_len()?,
                None => u64::MAX,
            };
            e.u64(len);
        }
        Ok(())
    }

    /// The probes of `scene` as a checkpoint saved them ([`ProbeSet::save`]): the raw CSVs in
    /// `dir/probes/` are cut back to what the checkpoint saw and appended to from there.
    pub fn resume(scene: &Scene, dir: &Path, d: &mut crate::checkpoint::Decoder) -> Result<Self, String> {
        let mut set = ProbeSet::without_files(scene, dir);
        let n = d.u64()? as usize;
        if n != set.recorders.len() {
            return Err(format!("the checkpoint holds {n} probes, the scene declares {}", set.recorders.len()));
        }
        for (r, probe) in set.recorders.iter_mut().zip(&scene.probes) {
            let name = d.text()?;
            if name != r.name {
                return Err(format!("the checkpoint's probe `{name}` is not the scene's `{}`", r.name));
            }
            r.clock = SampleClock::resumed(probe.every, d.u64()?);
            r.table = SampleTable::from_values(r.gauge.header(), d.reals()?)?;
            let len = d.u64()?;
            if let Some(dir) = &r.dir {
                let path = dir.join(format!("{}.csv", r.name));
                r.csv = Some(CsvWriter::resume(&path, r.gauge.header().len(), len).map_err(|e| e.to_string())?);
            }
        }
        Ok(set)
    }

    pub fn len(&self) -> usize {
        self.recorders.len()
    }

    pub fn is_empty(&self) -> bool {
        self.recorders.is_empty()
    }

    /// Call after every step: each probe whose due time `view.time` has reached takes one row.
    pub fn sample(&mut self, view: &StepView) -> io::Result<()> {
        let mut row = Vec::with_capacity(5);
        for r in &mut self.recorders {
            if !r.clock.is_due(view.time) {
                continue;
            }
            row.clear();
            row.push(view.time);
            r.gauge.measure(view, &mut row);
            r.clock.advance(view.time);
            r.table.push(&row);
            if let Some(csv) = &mut r.csv {
                csv.row(&row)?;
            }
        }
        Ok(())
    }

    /// Push every raw row written so far to disk.
    pub fn flush(&mut self) -> io::Result<()> {
        self.recorders.iter_mut().filter_map(|r| r.csv.as_mut()).try_for_each(CsvWriter::flush)
    }

    /// Flush the raw files and (re)write the derived ones from the samples so far, so that a run
    /// stopped early still leaves a filtered force and an impulse.
    pub fn flush_derived(&mut self) -> io::Result<()> {
        self.flush()?;
        for r in &self.recorders {
            if let (Gauge::Force { filter, .. }, Some(path)) = (&r.gauge, r.derived_path()) {
                let (header, rows) = force::derived(&r.table, *filter);
                csv::write_table(&path, header, rows.into_iter())?;
            }
        }
        Ok(())
    }

    /// The files the probes write, in declaration order: each raw CSV, then its derived file
    /// if it has one. Empty when the scene writes no CSV.
    pub fn files(&self) -> Vec<PathBuf> {
        let mut files = Vec::new();
        for r in &self.recorders {
            files.extend(r.csv.as_ref().map(|c| c.path().to_path_buf()));
            files.extend(r.derived_path());
        }
        files
    }

    /// Write the derived files and return one summary per probe, in declaration order.
    pub fn finish(&mut self) -> io::Result<Vec<ProbeSummary>> {
        self.flush_derived()?;
        Ok(self.recorders.iter().map(Recorder::summary).collect())
    }

    /// The samples of the probe called `name`, as taken.
    pub fn samples(&self, name: &str) -> Option<&SampleTable> {
        self.recorders.iter().find(|r| r.name == name).map(|r| &r.table)
    }
}

impl Gauge {
    fn header(&self) -> &'static [&'static str] {
        match self {
            Gauge::Force { .. } => RAW_HEADER,
            Gauge::Velocity { .. } => VELOCITY_HEADER,
            Gauge::Pressure { .. } => PRESSURE_HEADER,
            Gauge::Surface(_) => SURFACE_HEADER,
            Gauge::Front(_) => FRONT_HEADER,
        }
    }

    fn kind(&self) -> &'static str {
        match self {
            Gauge::Force { .. } => "force",
            Gauge::Velocity { .. } => "velocity",
            Gauge::Pressure { .. } => "pressure",
            Gauge::Surface(_) => "surface",
            Gauge::Front(_) => "front",
        }
    }

    /// Append this gauge's values (after the time) to `row`.
    fn measure(&self, view: &StepView, row: &mut Vec<Real>) {
        match self {
            Gauge::Force { bodies, .. } => {
                // From the first body's force, not from zero: one body's row stays its force bit
                // for bit (0 + (−0) would write 0).
                let total =
                    bodies[1..].iter().fold(view.body_forces[bodies[0].0], |sum, b| sum + view.body_forces[b.0]);
                row.extend(total.iter())
            }
            Gauge::Velocity { at } => {
                let s = shepard_at(view, at);
                row.extend(s.velocity.iter());
                row.push(s.kernel_sum);
            }
            Gauge::Pressure { at, face } => {
                let s = match face {
                    Some((normal, reach_in)) => pressure_on_face(view, at, normal, *reach_in),
                    None => shepard_at(view, at),
                };
                row.extend([s.pressure, s.kernel_sum]);
            }
            Gauge::Surface(g) => row.push(g.height(view)),
            Gauge::Front(g) => row.push(g.position(view)),
        }
    }
}

impl Recorder {
    /// `probes/<name>.filtered.csv` (or `.impulse.csv` without a filter) for a force probe that
    /// writes CSV; other probes derive no file.
    fn derived_path(&self) -> Option<PathBuf> {
        let (Gauge::Force { filter, .. }, Some(dir)) = (&self.gauge, &self.dir) else { return None };
        let suffix = if filter.is_some() { "filtered" } else { "impulse" };
        Some(dir.join(format!("{}.{suffix}.csv", self.name)))
    }

    fn summary(&self) -> ProbeSummary {
        let t = &self.table;
        let figures = match &self.gauge {
            Gauge::Force { filter, .. } => force::figures(t, *filter),
            Gauge::Velocity { .. } => {
                let speed = t.rows().map(|r| Vec3::new(r[1], r[2], r[3]).norm());
                peak_and_wet(t, speed, ["max_speed_m_per_s", "max_speed_t_s"], Some(4))
            }
            Gauge::Pressure { .. } => {
                peak_and_wet(t, t.rows().map(|r| r[1]), ["max_pressure_Pa", "max_pressure_t_s"], Some(2))
            }
            Gauge::Surface(_) => peak_and_wet(t, t.rows().map(|r| r[1]), ["max_height_m", "max_height_t_s"], None),
            Gauge::Front(_) => peak_and_wet(t, t.rows().map(|r| r[1]), ["max_front_m", "max_front_t_s"], None),
        };
        ProbeSummary { name: self.name.clone(), kind: self.gauge.kind().into(), samples: t.len(), figures }
    }
}

/// The peak of `values` and its time, and the fraction of samples with fluid in reach.
fn peak_and_wet(
    t: &SampleTable,
    values: impl Iterator<Item = Real>,
    [name, time_name]: [&str; 2],
    kernel_sum_column: Option<usize>,
) -> BTreeMap<String, Real> {
    let mut out = BTreeMap::new();
    if t.is_empty() {
        return out;
    }
    let (i, peak) = force::arg_max(values);
    out.insert(name.to_string(), peak);
    out.insert(time_name.to_string(), t.times()[i]);
    if let Some(c) = kernel_sum_column {
        let wet = t.rows().filter(|r| r[c] > 0.0).count();
        out.insert("wet_fraction".into(), wet as Real / t.len() as Real);
    }
    out
}
