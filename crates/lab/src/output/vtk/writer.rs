//! The VTK output of a run: `vtk/geometry.vtp` and `vtk/probes.vtp` once at the start, then a
//! `vtk/particles_NNNNN.vtu` at every multiple of the scene's interval, each followed by a
//! rewrite of `vtk/particles.pvd`; with a moving gate or obstacle, the moving solids too
//! (`vtk/moving_NNNNN.vtp`, listed in `vtk/moving.pvd`). Holds one frame in memory at a time, while it is written.

use std::path::{Path, PathBuf};

use crate::output::vtk::collection::Collection;
use crate::output::vtk::frames::particle_frame;
use crate::output::vtk::geometry::{moving_surfaces, probe_points, solid_surfaces};
use crate::output::vtk::xml_file::write_vtk_xml;
use crate::output::OutputError;
use sphwave_core::checkpoint::{Decoder, Encoder};
use sphwave_core::math::Real;
use sphwave_core::probes::SampleClock;
use sphwave_core::solver::Simulation;
use sphwave_frontend::scene::{Field, Scene};

/// Writes the VTK files of a run; does nothing at all when the scene has no `output.vtk`.
pub struct VtkWriter {
    active: Option<Active>,
}

struct Active {
    dir: PathBuf,
    fields: Vec<Field>,
    clock: SampleClock,
    collection: Collection,
    /// The scene, for the moving solids; with the collection of their frames, when a gate or an
    /// obstacle moves.
    moving: Option<(Scene, Collection)>,
    /// Time of the last frame written, so a closing frame is not a copy of it.
    last_time: Option<Real>,
}

impl VtkWriter {
    /// Create `vtk/` under the run folder `root` and write the geometry and probe files, when
    /// the scene asks for VTK output.
    pub fn new(scene: &Scene, root: &Path) -> Result<Self, OutputError> {
        let Some(vtk) = &scene.output.vtk else { return Ok(VtkWriter { active: None }) };
        let dir = root.join("vtk");
        std::fs::create_dir_all(&dir).map_err(OutputError::io("create the folder", &dir))?;
        write_vtk_xml(&dir.join("geometry.vtp"), solid_surfaces(scene))?;
        if let Some(points) = probe_points(scene) {
            write_vtk_xml(&dir.join("probes.vtp"), points)?;
        }
        let collection = Collection::new(dir.join("particles.pvd"));
        let moving = moving_surfaces(scene, &[], &[]).map(|_| (scene.clone(), Collection::new(dir.join("moving.pvd"))));
        let active = Active {
            dir,
            fields: vtk.fields.clone(),
            clock: SampleClock::new(vtk.every),
            collection,
            moving,
            last_time: None,
        };
        Ok(VtkWriter { active: Some(active) })
    }

    /// Write a frame of `sim` if one is due at its time (t = 0, then each multiple of `every`).
    pub fn write_frame(&mut self, sim: &Simulation) -> Result<(), OutputError> {
        match &mut self.active {
            Some(a) if a.clock.is_due(sim.time) => a.write(sim),
            _ => Ok(()),
        }
    }

    /// Write a frame of `sim` now, due or not, unless the last frame is already of this time:
    /// the state a run stopped in (Ctrl-C, a failure) is the one worth looking at.
    pub fn write_last_frame(&mut self, sim: &Simulation) -> Result<(), OutputError> {
        match &mut self.active {
            Some(a) if a.last_time != Some(sim.time) => a.write(sim),
            _ => Ok(()),
        }
    }

    /// Append the writer's clock, its collections and its last frame's time to `e`.
    pub fn save(&self, e: &mut Encoder) {
        let Some(a) = &self.active else {
            e.u64(0);
            return;
        };
        e.u64(1);
        e.u64(a.clock.next_index());
        save_frames(e, a.collection.frames());
        save_frames(e, a.moving.as_ref().map_or(&[][..], |(_, c)| c.frames()));
        e.reals(&a.last_time.into_iter().collect::<Vec<_>>());
    }

    /// The writer of `scene` as a checkpoint saved it ([`VtkWriter::save`]): it goes on
    /// numbering frames where the checkpoint stood; frames written after it are written again.
    pub fn resume(scene: &Scene, root: &Path, d: &mut Decoder) -> Result<Self, String> {
        let mut w = VtkWriter::new(scene, root).map_err(|e| e.to_string())?;
        let saved = d.u64()? == 1;
        match (&mut w.active, saved, &scene.output.vtk) {
            (Some(a), true, Some(vtk)) => {
                a.clock = SampleClock::resumed(vtk.every, d.u64()?);
                a.collection = Collection::resumed(a.collection.path().to_path_buf(), load_frames(d)?);
                let plates = load_frames(d)?;
                if let Some((_, c)) = &mut a.moving {
                    *c = Collection::resumed(c.path().to_path_buf(), plates);
                }
                a.last_time = d.reals()?.first().copied();
                Ok(w)
            }
            (None, false, _) => Ok(w),
            _ => Err("the checkpoint and the scene disagree on VTK output".into()),
        }
    }

    /// Where the collection is (or will be) written; `None` without VTK output.
    pub fn collection_path(&self) -> Option<&Path> {
        self.active.as_ref().map(|a| a.collection.path())
    }
}

fn save_frames(e: &mut Encoder, frames: &[(Real, String)]) {
    e.u64(frames.len() as u64);
    for (t, file) in frames {
        e.f64(*t);
        e.text(file);
    }
}

fn load_frames(d: &mut Decoder) -> Result<Vec<(Real, String)>, String> {
    let n = d.u64()? as usize;
    let mut frames = Vec::with_capacity(n.min(1 << 20));
    for _ in 0..n {
        frames.push((d.f64()?, d.text()?));
    }
    Ok(frames)
}

impl Active {
    fn write(&mut self, sim: &Simulation) -> Result<(), OutputError> {
        let file = format!("particles_{:05}.vtu", self.collection.len());
        write_vtk_xml(&self.dir.join(&file), particle_frame(sim, &self.fields))?;
        self.collection.add(sim.time, file)?;
        if let Some((scene, plates)) = &mut self.moving {
            if let Some(vtk) = moving_surfaces(scene, &sim.gate_lifts(), &sim.obstacle_poses()) {
                let file = format!("moving_{:05}.vtp", plates.len());
                write_vtk_xml(&self.dir.join(&file), vtk)?;
                plates.add(sim.time, file)?;
            }
        }
        self.clock.advance(sim.time);
        self.last_time = Some(sim.time);
        Ok(())
    }
}
