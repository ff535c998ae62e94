//! docs/performance.md from its template, a developer's task (`cargo run --release --example
//! performance_page`, called by scripts/performance_report.sh). The template is markdown;
//! a line `<!-- sphwave:KIND FILE... -->` is replaced by what the named files (in the data folder)
//! measured, everything else is copied. Kinds:
//! - `scaling FILE`: the sweep table of a `scaling.json`, with its spread;
//! - `bench FILE...`: the figures and the stage profile of `bench --json` reports, a column each;
//! - `chart FILE`: the image, linked relative to the page;
//! - `history FILE...`: one row per `bench --json` report of a build (`LABEL_Nt.json`): its
//!   speed, memory and, on N threads, its speed-up over the same build's 1-thread report.
//!
//! A file not measured yet leaves a marked placeholder, so the page can be written before the
//! numbers exist and regenerated once they do.

use std::path::{Path, PathBuf};

use serde::de::DeserializeOwned;

use crate::bench::BenchReport;
use crate::markdown::{count, rate, significant, table, Align};
use crate::output::write_atomically;
use crate::scaling::report::ScalingReport;
use crate::LabError;

const MARKER_START: &str = "<!-- sphwave:";
const MARKER_END: &str = "-->";
const KINDS: &str = "`scaling FILE`, `bench FILE...`, `chart FILE`, `history FILE...`";

/// Fill `template` from the files in `data` and write the page to `out`; the files its markers
/// named that are not measured yet (each left as a placeholder).
pub fn write_page(template: &Path, data: &Path, out: &Path) -> Result<Vec<PathBuf>, LabError> {
    let text = std::fs::read_to_string(template)
        .map_err(|e| LabError::Request(format!("cannot read the template {}: {e}", template.display())))?;
    let page = fill(&text, template, data, out).map_err(LabError::Request)?;
    write_atomically(out, page.text.as_bytes()).map_err(|e| LabError::Files(e.to_string()))?;
    Ok(page.missing)
}

/// A filled page and the files its markers named that do not exist yet.
pub struct Page {
    pub text: String,
    pub missing: Vec<PathBuf>,
}

/// The template with every marker line replaced; an unknown marker is an error naming its line.
pub fn fill(template: &str, template_path: &Path, data: &Path, page: &Path) -> Result<Page, String> {
    let mut out = format!(
        "<!-- Written by scripts/performance_report.sh (the performance_page example) from {} and the files in {}: \
         edit the template, then run the script. -->\n",
        template_path.display(),
        data.display()
    );
    let mut missing = Vec::new();
    for (i, line) in template.lines().enumerate() {
        let Some(marker) = line.trim().strip_prefix(MARKER_START).and_then(|m| m.strip_suffix(MARKER_END)) else {
            out.push_str(line);
            out.push('\n');
            continue;
        };
        let mut words = marker.split_whitespace();
        let kind = words.next().unwrap_or_default();
        let files: Vec<PathBuf> = words.map(|w| data.join(w)).collect();
        let at = |message: String| format!("{}:{}: {message}", template_path.display(), i + 1);
        let absent: Vec<PathBuf> = files.iter().filter(|f| !f.is_file()).cloned().collect();
        let rendered = match (kind, files.len()) {
            ("scaling" | "chart", 1) | ("bench" | "history", 1..) if !absent.is_empty() => placeholder(&absent),
            ("scaling", 1) => read::<ScalingReport>(&files[0]).map_err(at)?.markdown(),
            ("bench", 1..) => {
                let reports = files.iter().map(|f| read::<BenchReport>(f)).collect::<Result<Vec<_>, _>>();
                bench_tables(&reports.map_err(at)?)
            }
            ("history", 1..) => {
                let reports = files.iter().map(|f| read::<BenchReport>(f)).collect::<Result<Vec<_>, _>>();
                let labels: Vec<String> = files.iter().map(|f| build_label(f)).collect();
                history_table(&labels, &reports.map_err(at)?)
            }
            ("chart", 1) => format!("![Cost per particle-step and per interaction]({})\n", link(&files[0], page)),
            _ => return Err(at(format!("unknown marker `{}`; the markers are {KINDS}", marker.trim()))),
        };
        missing.extend(absent);
        out.push_str(&rendered);
    }
    Ok(Page { text: out, missing })
}

fn read<T: DeserializeOwned>(path: &Path) -> Result<T, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// What stands where numbers will be: says which files and which command bring them.
fn placeholder(absent: &[PathBuf]) -> String {
    let names: Vec<String> = absent.iter().map(|p| format!("`{}`", p.display())).collect();
    format!("> **Not measured yet** ({}): `scripts/performance_report.sh` fills this in.\n", names.join(", "))
}

/// `file` as the page links it: relative to the page's folder where it lies below it.
fn link(file: &Path, page: &Path) -> String {
    let base = page.parent().unwrap_or(Path::new(""));
    file.strip_prefix(base).unwrap_or(file).display().to_string()
}

/// The build a history file is of: its name up to the last `_` (`0b8624b_2t.json` → `0b8624b`).
fn build_label(file: &Path) -> String {
    let stem = file.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    stem.rsplit_once('_').map_or(stem.clone(), |(label, _)| label.to_string())
}

/// One row per build and thread count, with the speed-up over the same build on 1 thread.
fn history_table(labels: &[String], reports: &[BenchReport]) -> String {
    let columns = [
        ("build", Align::Left),
        ("threads", Align::Right),
        ("particle-steps/s", Align::Right),
        ("interactions/s", Align::Right),
        ("bytes / particle", Align::Right),
        ("speed-up", Align::Right),
    ];
    let rows: Vec<Vec<String>> = labels
        .iter()
        .zip(reports)
        .map(|(label, r)| {
            let one_thread = labels.iter().zip(reports).find(|(l, o)| *l == label && o.threads == 1).map(|(_, o)| o);
            let speed_up = match one_thread {
                Some(o) if r.threads > 1 => {
                    format!("{:.2}", r.particle_steps_per_s / o.particle_steps_per_s.max(1e-12))
                }
                _ => String::new(),
            };
            vec![
                format!("`{label}`"),
                r.threads.to_string(),
                rate(r.particle_steps_per_s),
                rate(r.interactions_per_s),
                r.bytes_per_particle.map_or("?".into(), |b| format!("{b:.0}")),
                speed_up,
            ]
        })
        .collect();
    table(&columns, &rows)
}

/// The headline figures, then the stage profile, one column per report.
fn bench_tables(reports: &[BenchReport]) -> String {
    let heads: Vec<String> =
        reports.iter().map(|r| format!("{} thread{}", r.threads, if r.threads == 1 { "" } else { "s" })).collect();
    let mut columns = vec![("", Align::Left)];
    columns.extend(heads.iter().map(|h| (h.as_str(), Align::Right)));
    let figure = |name: &str, value: fn(&BenchReport) -> String| {
        let mut row = vec![name.to_string()];
        row.extend(reports.iter().map(value));
        row
    };
    let rows = vec![
        figure("particles", |r| count(r.particles)),
        figure("fluid, boundary", |r| format!("{}, {}", count(r.fluid), count(r.boundary))),
        figure("mean neighbours", |r| format!("{:.1}", r.mean_neighbours)),
        figure("steps timed (warm-up)", |r| format!("{} ({})", r.steps, r.warmup)),
        figure("wall time [s]", |r| format!("{:.3}", r.wall_s)),
        figure("particle-steps/s", |r| rate(r.particle_steps_per_s)),
        figure("neighbour interactions/s", |r| rate(r.interactions_per_s)),
        figure("ns per particle-step", |r| significant(1e9 / r.particle_steps_per_s.max(1e-12))),
        figure("peak memory [MiB]", |r| {
            r.peak_memory_bytes.map_or("?".into(), |b| format!("{:.1}", b as f64 / 1048576.0))
        }),
        figure("bytes per particle", |r| r.bytes_per_particle.map_or("?".into(), |b| format!("{b:.0}"))),
    ];
    let mut out = table(&columns, &rows);
    out.push('\n');

    let stage_heads: Vec<String> = heads.iter().flat_map(|h| [format!("{h} [s]"), "share".to_string()]).collect();
    let mut columns = vec![("stage", Align::Left)];
    columns.extend(stage_heads.iter().map(|h| (h.as_str(), Align::Right)));
    let names: Vec<&str> = reports.first().map_or(vec![], |r| r.stages.iter().map(|s| s.name.as_str()).collect());
    let mut rows: Vec<Vec<String>> = names
        .iter()
        .map(|&name| {
            let mut row = vec![name.to_string()];
            for r in reports {
                match r.stages.iter().find(|s| s.name == name) {
                    Some(s) => row.extend([format!("{:.3}", s.seconds), format!("{:.1} %", s.percent)]),
                    None => row.extend(["".to_string(), "".to_string()]),
                }
            }
            row
        })
        .collect();
    let mut other = vec!["other".to_string()];
    for r in reports {
        other.extend([format!("{:.3}", r.other_s), format!("{:.1} %", 100.0 * r.other_s / r.wall_s.max(1e-12))]);
    }
    rows.push(other);
    out.push_str(&table(&columns, &rows));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEMPLATE: &str = "# Performance\n\ntext\n<!-- sphwave:bench a_1t.json a_2t.json -->\n\
                            <!-- sphwave:chart scaling.png -->\nend\n";

    #[test]
    fn markers_whose_files_are_missing_become_placeholders_and_the_rest_is_copied() {
        let data = Path::new("/nonexistent/perf");
        let page = fill(TEMPLATE, Path::new("t.md"), data, Path::new("/nonexistent/perf.md")).unwrap();
        assert!(
            page.text
                .starts_with("<!-- Written by scripts/performance_report.sh (the performance_page example) from t.md"),
            "{}",
            page.text
        );
        assert!(page.text.contains("\n# Performance\n\ntext\n> **Not measured yet** (`/nonexistent/perf/a_1t.json`, "));
        assert!(page.text.ends_with("fills this in.\nend\n"), "{}", page.text);
        assert_eq!(page.missing.len(), 3);
    }

    #[test]
    fn an_unknown_marker_is_an_error_naming_its_line() {
        let e = fill("a\n<!-- sphwave:plot x -->\n", Path::new("t.md"), Path::new("d"), Path::new("p.md"));
        let e = e.err().unwrap();
        assert!(e.starts_with("t.md:2: unknown marker `plot x`"), "{e}");
    }

    #[test]
    fn a_bench_marker_renders_a_column_per_report_and_a_row_per_stage() {
        let dir = std::env::temp_dir().join(format!("sphwave-page-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let times = sphwave_core::solver::StageTimes {
            rates: std::time::Duration::from_millis(600),
            evaluations: 2,
            interactions: 2000,
            ..Default::default()
        };
        for threads in [1, 2] {
            let r = BenchReport::new("s.wave".into(), threads, (10, 5), (2, 1), 1.0, (&times, 0.0), Some(1 << 20));
            std::fs::write(dir.join(format!("b{threads}.json")), serde_json::to_string(&r).unwrap()).unwrap();
        }
        std::fs::write(dir.join("c.png"), b"png").unwrap();
        let template = "<!-- sphwave:bench b1.json b2.json -->\n<!-- sphwave:chart c.png -->\n";
        let page = fill(template, Path::new("t.md"), &dir, &dir.parent().unwrap().join("page.md")).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
        let text = page.text;
        assert!(page.missing.is_empty());
        assert!(text.contains("|                          | 1 thread | 2 threads |"), "{text}");
        assert!(text.contains("| mean neighbours          |    100.0 |     100.0 |"), "{text}");
        assert!(text.contains("| walls, gravity, forces"), "{text}");
        assert!(text.contains("60.0 %"), "{text}");
        let name = dir.file_name().unwrap().to_string_lossy();
        assert!(text.contains(&format!("]({name}/c.png)")), "{text}");
    }

    #[test]
    fn a_history_marker_renders_a_row_per_build_and_thread_count_with_the_speed_up() {
        let dir = std::env::temp_dir().join(format!("sphwave-history-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let times = sphwave_core::solver::StageTimes { evaluations: 2, interactions: 2000, ..Default::default() };
        // The same work on 2 threads in 0.4 s instead of 1.0 s: a speed-up of 2.50.
        for (threads, wall) in [(1, 1.0), (2, 0.4)] {
            let r = BenchReport::new("s.wave".into(), threads, (10, 5), (2, 1), wall, (&times, 0.0), Some(1500));
            let file = dir.join(format!("abc1234_{threads}t.json"));
            std::fs::write(file, serde_json::to_string(&r).unwrap()).unwrap();
        }
        let template = "<!-- sphwave:history abc1234_1t.json abc1234_2t.json -->\n";
        let page = fill(template, Path::new("t.md"), &dir, &dir.join("page.md")).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
        let rows: Vec<&str> = page.text.lines().filter(|l| l.starts_with("| `abc1234`")).collect();
        assert_eq!(rows.len(), 2, "{}", page.text);
        assert!(rows[0].trim_end().ends_with("|          |"), "no speed-up on 1 thread: {}", rows[0]);
        assert!(rows[1].contains(" 2.50 |"), "{}", rows[1]);
        assert!(rows[1].contains(" 100 |"), "1500 bytes over 15 particles: {}", rows[1]);
    }
}
