//! The VTK output of a run: `vtk/geometry.vtp` and `vtk/probes.vtp` once at the start, then a
//! `vtk/particles_NNNNN.vtu` at every multiple of the scene's interval, each followed by a
//! rewrite of `vtk/particles.pvd`; with a moving gate, its plate too (`vtk/gate_NNNNN.vtp`,
//! listed in `vtk/gates.pvd`). Holds one frame in memory at a time, while it is written.

use std::path::{Path, PathBuf};

use crate::math::Real;
use crate::output::vtk::collection::Collection;
use crate::output::vtk::frames::particle_frame;
use crate::output::vtk::geometry::{gate_surfaces, probe_points, solid_surfaces};
use crate::output::vtk::xml_file::write_vtk_xml;
use crate::output::OutputError;
use crate::probes::SampleClock;
use crate::scene::{Field, Scene};
use crate::solver::Simulation;

/// Writes the VTK files of a run; does nothing at all when the scene has no `output.vtk`.
pub struct VtkWriter {
    active: Option<Active>,
}

struct Active {
    dir: PathBuf,
    fields: Vec<Field>,
    clock: SampleClock,
    collection: Collection,
    /// The scene, for the gates' plates; with the collection of their frames, when a gate moves.
    gates: Option<(Scene, Collection)>,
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
        let gates = gate_surfaces(scene, &[]).map(|_| (scene.clone(), Collection::new(dir.join("gates.pvd"))));
        let active = Active {
            dir,
            fields: vtk.fields.clone(),
            clock: SampleClock::new(vtk.every),
            collection,
            gates,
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

    /// Where the collection is (or will be) written; `None` without VTK output.
    pub fn collection_path(&self) -> Option<&Path> {
        self.active.as_ref().map(|a| a.collection.path())
    }
}

impl Active {
    fn write(&mut self, sim: &Simulation) -> Result<(), OutputError> {
        let file = format!("particles_{:05}.vtu", self.collection.len());
        write_vtk_xml(&self.dir.join(&file), particle_frame(sim, &self.fields))?;
        self.collection.add(sim.time, file)?;
        if let Some((scene, plates)) = &mut self.gates {
            if let Some(vtk) = gate_surfaces(scene, &sim.gate_lifts()) {
                let file = format!("gate_{:05}.vtp", plates.len());
                write_vtk_xml(&self.dir.join(&file), vtk)?;
                plates.add(sim.time, file)?;
            }
        }
        self.clock.advance(sim.time);
        self.last_time = Some(sim.time);
        Ok(())
    }
}
