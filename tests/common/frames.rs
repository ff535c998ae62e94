//! Stepping a simulation until its VTK writer has written a number of frames.

#![allow(dead_code)] // not every test binary uses every helper

use sphwave::output::vtk::VtkWriter;
use sphwave::solver::Simulation;
use std::path::Path;

/// Offer `sim` to `writer` after every step until `count` files have appeared in `folder`
/// (`vtk/` for particle frames); returns the simulated time of each new frame.
pub fn step_until_frames(writer: &mut VtkWriter, sim: &mut Simulation, folder: &Path, count: usize) -> Vec<f64> {
    let files = |dir: &Path| std::fs::read_dir(dir).map_or(0, |d| d.count());
    let mut times = Vec::new();
    while times.len() < count {
        let before = files(folder);
        writer.write_frame(sim).expect("a frame is written");
        if files(folder) > before {
            times.push(sim.time);
        } else {
            sim.step().expect("stable");
        }
    }
    times
}
