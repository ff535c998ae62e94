//! `sphwave run FILE`: check, fill, load the plugins, step to the end time, and write the run
//! folder (scenario copy, manifest, probe CSVs, VTK frames, probe plots). Ctrl-C and failures stop cleanly and keep
//! everything written so far.

use super::args::RunArgs;
use super::load::load;
use super::plot::plot_after_run;
use super::progress::Progress;
use super::run_summary::{summary_of_run, RunReport};
use super::setup::{load_plugins, set_threads, start_simulation};
use super::summary::print_summary;
use super::Exit;
use crate::health::{failure_text, Failure, HealthMonitor};
use crate::output::csv::CsvWriter;
use crate::output::vtk::VtkWriter;
use crate::output::{write_atomically, Manifest, RunFolder, RunStatus};
use crate::particles::fill;
use crate::probes::ProbeSet;
use crate::units::{parse_unit, Dim};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

pub fn run(args: &RunArgs) -> Exit {
    set_threads(args.threads);
    let until = match args.until.as_deref().map(parse_time) {
        Some(Err(e)) => {
            eprintln!("error: --until {e}");
            return Exit::Usage;
        }
        Some(Ok(t)) => Some(t),
        None => None,
    };
    let loaded = match load(&args.scenario) {
        Ok(l) => l,
        Err(exit) => return exit,
    };
    let scene = &loaded.scene;
    print_summary(scene, &loaded.layout, &loaded.source.name);

    let dir = args.out.clone().unwrap_or_else(|| RunFolder::default_for(&args.scenario.file));
    let folder = match RunFolder::create(&dir, &args.scenario.file, args.force) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("error: {e}");
            return Exit::Usage;
        }
    };
    let particles = fill(scene, &loaded.layout);
    let plugins = match load_plugins(scene) {
        Ok(p) => p,
        Err(exit) => return exit,
    };
    let mut manifest = Manifest::new(
        scene,
        &loaded.source.name,
        &loaded.bytes,
        args.scenario.changes.variant.as_deref(),
        &particles.report,
    );
    let mut probes = match ProbeSet::new(scene, folder.root()) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("error: cannot create the probe files in {}: {e}", folder.root().display());
            return Exit::Usage;
        }
    };
    if let Err(e) = folder.write_manifest(&manifest) {
        eprintln!("error: {e}");
        return Exit::Usage;
    }
    let mut sim = match start_simulation(scene, particles, plugins) {
        Ok(s) => s,
        Err(exit) => return exit,
    };
    let mut vtk = match VtkWriter::new(scene, folder.root()) {
        Ok(w) => w,
        Err(e) => {
            eprintln!("error: {e}");
            return Exit::Usage;
        }
    };

    let mut health = HealthMonitor::new(scene, &loaded.layout, &sim);
    let mut failure: Option<Box<Failure>> = None;
    let mut health_log = match health_log(scene, folder.root()) {
        Ok(log) => log,
        Err(e) => {
            eprintln!("error: cannot create health.csv in {}: {e}", folder.root().display());
            return Exit::Usage;
        }
    };

    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    // Without a handler (e.g. one already installed in this process) Ctrl-C simply kills.
    let _ = ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst));

    let end = until.unwrap_or(scene.solver.end_time).min(scene.solver.end_time);
    let particle_count = sim.fluid.len() + sim.boundary.len();
    let mut progress = Progress::new(end, particle_count);
    let started = Instant::now();
    let status = loop {
        if let Err(e) = vtk.write_frame(&sim) {
            break RunStatus::Failed(format!("writing VTK output: {e}"));
        }
        if sim.time >= end - 1e-12 {
            break RunStatus::Completed;
        }
        if stop.load(Ordering::SeqCst) {
            break RunStatus::Interrupted;
        }
        sim.land_on(end);
        if let Err(e) = sim.step() {
            break RunStatus::Failed(e.to_string());
        }
        // The failing state is sampled too: the probes then end where the run did.
        let verdict = health.check(&sim);
        if let Err(e) = probes.sample(&sim.view()) {
            break RunStatus::Failed(format!("writing probes: {e}"));
        }
        if let (Some(log), Some(r)) = (health_log.as_mut(), health.last_record()) {
            let row =
                [r.time_s, r.step as f64, r.dt_s, r.density_error, r.energy_drift, r.crossed as f64, r.outside as f64];
            if let Err(e) = log.row(&row) {
                break RunStatus::Failed(format!("writing health.csv: {e}"));
            }
        }
        match verdict {
            Ok(warnings) => {
                for w in warnings {
                    let line = format!("t = {:.6} s: {}: {}", w.time_s, w.monitor.name(), w.message);
                    progress.note(&format!("warning: {line}"));
                    manifest.run.warnings.push(line);
                }
            }
            Err(f) => {
                let status = RunStatus::Failed(format!(
                    "{}: {} (step {}, t = {:.6} s)",
                    f.monitor.name(),
                    f.message,
                    f.step,
                    f.time_s
                ));
                failure = Some(f);
                break status;
            }
        }
        progress.update(sim.time, sim.steps, sim.dt, sim.dt_limit);
    };
    progress.finish();
    // A stopped or failed run ends with a frame of the state it stopped in.
    let last_frame = match status {
        RunStatus::Completed => Ok(()),
        _ => vtk.write_last_frame(&sim),
    };
    let wall = started.elapsed().as_secs_f64();
    let failure_report = failure.as_deref().map(|f| write_failure(folder.root(), f));
    if let Some(Err(e)) = health_log.as_mut().map(|log| log.flush()) {
        eprintln!("error: writing health.csv: {e}");
    }
    let summaries = probes.finish();
    if let Ok(s) = &summaries {
        manifest.probes = s.clone();
    }
    manifest.finish(status.clone(), wall, sim.steps, sim.time);
    let manifest_written = folder.write_manifest(&manifest);

    // Drawn from the CSV files just written, whatever the status: a stopped run is worth a look too.
    if summaries.is_ok() && scene.output.probe_csv && !scene.probes.is_empty() {
        // The command line's folder wins over the scenario's, which is relative to its file.
        let scenario_dir = args.scenario.file.parent().unwrap_or(std::path::Path::new(""));
        let experiment =
            args.experiment.clone().or_else(|| scene.output.experiment.as_ref().map(|p| scenario_dir.join(p)));
        plot_after_run(folder.root(), experiment.as_deref(), &args.scenario.file);
    }
    let mut outputs = vec![("run folder", folder.root().to_path_buf()), ("manifest", folder.manifest_path())];
    outputs.extend(probes.files().into_iter().map(|p| ("probe", p)));
    outputs.extend(vtk.collection_path().map(|p| ("paraview", p.to_path_buf())));
    let report = RunReport {
        status: status.clone(),
        wall_s: wall,
        steps: sim.steps,
        time: sim.time,
        end,
        particles: particle_count,
        interactions: sim.interactions,
        outputs,
    };
    print!("{}", summary_of_run(&report));
    if let Err(e) = last_frame {
        eprintln!("error: writing the last VTK frame: {e}");
    }
    if let Err(e) = summaries {
        eprintln!("error: writing the probe files: {e}");
        return Exit::RunFailed;
    }
    if let Err(e) = manifest_written {
        eprintln!("error: {e}");
        return Exit::RunFailed;
    }
    if let (Some(f), Some(written)) = (failure.as_deref(), failure_report) {
        eprint!("{}", failure_text(f));
        match written {
            Ok(path) => eprintln!("       the report is in {}", path.display()),
            Err(e) => eprintln!("error: writing the failure report: {e}"),
        }
        eprintln!(
            "       everything written until then is in {}, with a last VTK frame of this state",
            folder.root().display()
        );
        return Exit::Unstable;
    }
    match status {
        RunStatus::Completed => Exit::Success,
        RunStatus::Interrupted => Exit::Interrupted,
        RunStatus::Failed(why) => {
            eprintln!("error: the run failed: {why}");
            eprintln!("       everything written until then is in {}", folder.root().display());
            Exit::RunFailed
        }
        RunStatus::Running => Exit::Internal,
    }
}

/// `health.csv`, when the scene asks for it (`health { log = true }`).
fn health_log(scene: &crate::scene::Scene, root: &std::path::Path) -> std::io::Result<Option<CsvWriter>> {
    if !(scene.solver.health.enabled && scene.solver.health.log) {
        return Ok(None);
    }
    let header = ["t", "step", "dt", "density_error", "energy_drift", "crossed", "outside"];
    CsvWriter::create(&root.join("health.csv"), &header).map(Some)
}

/// `failure.txt` (as printed) and `failure.json` in the run folder; the text file's path.
fn write_failure(root: &std::path::Path, f: &Failure) -> Result<std::path::PathBuf, String> {
    let text = root.join("failure.txt");
    write_atomically(&text, failure_text(f).as_bytes()).map_err(|e| e.to_string())?;
    let json = serde_json::to_string_pretty(f).map_err(|e| e.to_string())?;
    write_atomically(&root.join("failure.json"), json.as_bytes()).map_err(|e| e.to_string())?;
    Ok(text)
}

fn parse_time(text: &str) -> Result<f64, String> {
    let t = text.trim();
    let split = t.find(|c: char| c.is_ascii_alphabetic()).unwrap_or(t.len());
    let value: f64 = t[..split].trim().parse().map_err(|_| format!("`{text}` is not a time such as `0.5s`"))?;
    let unit = t[split..].trim();
    if unit.is_empty() {
        return Err(format!("`{text}` needs a unit, e.g. `{text}s`"));
    }
    match parse_unit(unit) {
        Ok((f, d)) if d == Dim::TIME => Ok(value * f),
        _ => Err(format!("`{text}` is not a time such as `0.5s` or `300ms`")),
    }
}
