//! `sphwave score RUN_DIR [--probe NAME] [--shift auto|S] [--experiment DIR] [--json]`: a run's
//! force probe scored against the experiment, printed as the independent checker prints it.

use super::args::ScoreArgs;
use super::Exit;
use crate::validation::checker_format;
use crate::validation::force_score::Shift;
use crate::validation::noise::{NoiseWindow, TEST1_BANDS_HZ};
use crate::validation::run_score::{score_run, ScoreRequest};

pub fn score(args: &ScoreArgs) -> Exit {
    let shift = match args.shift.trim() {
        "auto" => Shift::AlignArrivals,
        text => match text.parse::<f64>() {
            Ok(s) if s.is_finite() => Shift::Seconds(s),
            _ => {
                eprintln!("error: --shift takes `auto` or a number of seconds (`0`, `-0.02`), not `{text}`");
                return Exit::Usage;
            }
        },
    };
    let request = ScoreRequest { probe: args.probe.as_deref(), experiment: args.experiment.as_deref() };
    let scored = match score_run(&args.run_dir, &request, shift) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {e}");
            return Exit::Usage;
        }
    };
    if args.json {
        let text = serde_json::to_string_pretty(&checker_format::to_json(&scored.score));
        println!("{}", text.unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}")));
    } else {
        println!("probe      {} ({})", scored.probe, scored.csv.display());
        println!("experiment {}", scored.experiment.display());
        print!("{}", checker_format::to_table(&scored.score, args.shift.trim()));
        let w = NoiseWindow::TEST1;
        match scored.noise {
            Some(rms) => println!(
                "noise      raw F_x above {} Hz, {}-{} s (Welch, detrended): {rms:.2} N RMS",
                w.cutoff_hz, w.from, w.to
            ),
            None => println!("noise      not measured: the run does not cover {}-{} s", w.from, w.to),
        }
        if let Some(bands) = &scored.noise_bands {
            let edges = TEST1_BANDS_HZ;
            let parts: Vec<String> = bands
                .iter()
                .enumerate()
                .map(|(i, rms)| match edges.get(i + 1) {
                    Some(hi) => format!("{:.0}-{hi:.0} Hz {rms:.2} N", edges[i]),
                    None => format!("> {:.0} Hz {rms:.2} N", edges[i]),
                })
                .collect();
            println!("bands      {}", parts.join(", "));
        }
    }
    Exit::Success
}
