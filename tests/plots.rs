//! `sphwave plot RUN_DIR`: the PNG files it draws from a run folder's probe CSVs, with the
//! shipped SPHERIC Test 1 data on the same axes.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

mod common;
use common::sphwave;

use sphwave::output::plots::{HEIGHT, WIDTH};

const PNG_SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', b'\r', b'\n', 0x1a, b'\n'];
/// The colours the plots give the filtered simulation and the experiment.
const SIMULATION: [u8; 3] = [20, 60, 170];
const EXPERIMENT: [u8; 3] = [200, 50, 30];
/// More pixels than a legend sample holds (28 × 3 px): only a drawn curve has this many.
const CURVE_PIXELS: usize = 500;

/// A fresh run folder with a force probe `f` (raw and filtered) and a velocity probe `v`.
fn synthetic_run(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("probes")).unwrap();
    let (mut raw, mut filtered, mut velocity) = (
        String::from("t,fx,fy,fz\n"),
        String::from("t,fx_filtered,fy_filtered,fz_filtered,impulse\n"),
        String::from("t,u,v,w,kernel_sum\n"),
    );
    let mut impulse = 0.0;
    let mut last = (0.0, 0.0);
    for i in 0..1500 {
        let t = i as f64 * 1e-3;
        let smooth = 30.0 * (-((t - 0.4) / 0.05f64).powi(2)).exp() + 15.0 * (t > 0.4) as u8 as f64;
        let fx = smooth + 4.0 * (t * 900.0).sin();
        if i > 0 {
            impulse += 0.5 * (last.1 + fx.abs()) * (t - last.0);
        }
        last = (t, fx.abs());
        writeln!(raw, "{t},{fx},0,0").unwrap();
        writeln!(filtered, "{t},{smooth},0,0,{impulse}").unwrap();
        writeln!(velocity, "{t},{},0,0,1", 2.0 * (t * 3.0).sin()).unwrap();
    }
    std::fs::write(dir.join("probes/f.csv"), raw).unwrap();
    std::fs::write(dir.join("probes/f.filtered.csv"), filtered).unwrap();
    std::fs::write(dir.join("probes/v.csv"), velocity).unwrap();
    dir
}

/// Width and height from the IHDR chunk, after checking the signature.
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(bytes[..8], PNG_SIGNATURE, "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR", "IHDR comes first");
    let be = |b: &[u8]| u32::from_be_bytes(b.try_into().unwrap());
    (be(&bytes[16..20]), be(&bytes[20..24]))
}

/// How many pixels have exactly each of `colors`, and how many are not white.
fn count_pixels(path: &Path, colors: &[[u8; 3]]) -> (Vec<usize>, usize) {
    let mut decoder = png::Decoder::new(std::fs::File::open(path).unwrap());
    decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    assert!(channels >= 3, "{:?}", info.color_type);
    let mut counts = vec![0; colors.len()];
    let mut not_white = 0;
    for px in buf[..info.buffer_size()].chunks_exact(channels) {
        let rgb = [px[0], px[1], px[2]];
        not_white += usize::from(rgb != [255, 255, 255]);
        for (c, n) in colors.iter().zip(&mut counts) {
            *n += usize::from(rgb == *c);
        }
    }
    (counts, not_white)
}

fn check_plot(path: &Path) -> Vec<usize> {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert_eq!(png_size(&bytes), (WIDTH, HEIGHT), "{}", path.display());
    let (counts, not_white) = count_pixels(path, &[SIMULATION, EXPERIMENT]);
    // Axes, text and curves: a blank or nearly blank image has far fewer.
    assert!(not_white > 10_000, "{}: only {not_white} pixels drawn", path.display());
    counts
}

#[test]
fn plot_draws_force_impulse_and_velocity_with_the_experiment() {
    let run = synthetic_run("plot_with_experiment");
    let o = sphwave(&["plot", run.to_str().unwrap(), "--experiment", "data/spheric-test1"]);
    let (out, err) = (String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    assert_eq!(o.status.code(), Some(0), "{out}\n{err}");
    assert!(!err.contains("warning"), "{err}");
    for file in ["f.force.png", "f.impulse.png", "v.velocity.png"] {
        let path = run.join("probes").join(file);
        assert!(out.contains(&path.display().to_string()), "{file} reported: {out}");
        let [sim, exp] = check_plot(&path)[..] else { unreachable!() };
        assert!(sim > CURVE_PIXELS, "{file}: simulation curve has {sim} pixels");
        assert!(exp > CURVE_PIXELS, "{file}: experiment curve has {exp} pixels");
    }
}

#[test]
fn plot_without_experiment_draws_the_simulation_alone() {
    let run = synthetic_run("plot_without_experiment");
    let o = sphwave(&["plot", run.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    let [sim, exp] = check_plot(&run.join("probes/f.force.png"))[..] else { unreachable!() };
    assert!(sim > CURVE_PIXELS, "{sim}");
    assert_eq!(exp, 0, "no experiment was asked for");
}

#[test]
fn plot_of_a_folder_without_probes_is_a_usage_error() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("plot_no_probes");
    std::fs::create_dir_all(&dir).unwrap();
    let o = sphwave(&["plot", dir.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("probes"));
}

#[test]
fn plot_with_a_missing_experiment_folder_is_a_usage_error() {
    let run = synthetic_run("plot_missing_experiment");
    let o = sphwave(&["plot", run.to_str().unwrap(), "--experiment", "data/no-such-data"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("no-such-data"));
}
