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
use crate::output::vtk::VtkWriter;
use crate::output::{Manifest, RunFolder, RunStatus};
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
        if let Err(e) = probes.sample(&sim.view()) {
            break RunStatus::Failed(format!("writing probes: {e}"));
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
