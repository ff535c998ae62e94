//! The folder a run writes into: a copy of the scenario (and of the files it read, in
//! `inputs/`), `manifest.json`, `probes/`.
//! An existing folder with files in it is refused unless forced, so a finished run is never
//! overwritten by accident; forcing writes into it, replacing files of the same name only.

use std::path::{Path, PathBuf};

use crate::output::write_atomically;
use crate::output::{Manifest, OutputError};
use sphwave_frontend::scene::inputs::{kept_name, InputFile, KEPT_FOLDER};

#[derive(Debug, Clone)]
pub struct RunFolder {
    root: PathBuf,
}

impl RunFolder {
    /// The folder a run of `scenario_file` uses when none is given: `runs/<file stem>/`.
    pub fn default_for(scenario_file: &Path) -> PathBuf {
        let stem = scenario_file.file_stem().map_or_else(|| "run".into(), |s| s.to_string_lossy().into_owned());
        Path::new("runs").join(stem)
    }

    /// A run folder that exists already (a run being resumed); nothing is created or copied.
    pub fn existing(dir: &Path) -> Self {
        RunFolder { root: dir.to_path_buf() }
    }

    /// Create `dir` (and its parents), copy the scenario in and create `probes/`.
    pub fn create(dir: &Path, scenario_file: &Path, force: bool) -> Result<Self, OutputError> {
        if dir.exists() {
            if !dir.is_dir() {
                return Err(OutputError::NotAFolder { path: dir.to_path_buf() });
            }
            let mut entries = std::fs::read_dir(dir).map_err(OutputError::io("read", dir))?;
            if entries.next().is_some() && !force {
                return Err(OutputError::NotEmpty { path: dir.to_path_buf() });
            }
        }
        std::fs::create_dir_all(dir).map_err(OutputError::io("create the folder", dir))?;
        let folder = RunFolder { root: dir.to_path_buf() };
        let probes = folder.probes_dir();
        std::fs::create_dir_all(&probes).map_err(OutputError::io("create the folder", &probes))?;
        let name = scenario_file.file_name().ok_or_else(|| OutputError::Io {
            action: "copy",
            path: scenario_file.to_path_buf(),
            source: std::io::Error::new(std::io::ErrorKind::InvalidInput, "not a file name"),
        })?;
        let copy = dir.join(name);
        // Running a scenario that already lives in its own run folder: it is its own copy.
        let same = matches!((scenario_file.canonicalize(), copy.canonicalize()), (Ok(a), Ok(b)) if a == b);
        if !same {
            std::fs::copy(scenario_file, &copy).map_err(OutputError::io("copy the scenario to", &copy))?;
        }
        Ok(folder)
    }

    /// Keep a copy of each file the scenario read, so a resumed run (which reads the folder's
    /// copy of the scenario) reads the same bytes.
    pub fn keep_inputs(&self, inputs: &[InputFile]) -> Result<(), OutputError> {
        if inputs.is_empty() {
            return Ok(());
        }
        let dir = self.root.join(KEPT_FOLDER);
        std::fs::create_dir_all(&dir).map_err(OutputError::io("create the folder", &dir))?;
        for input in inputs {
            write_atomically(&dir.join(kept_name(&input.written)), &input.bytes)?;
        }
        Ok(())
    }

    pub fn root(&self) -> &Path {
        &self.root
    }

    /// Where the probe CSVs go.
    pub fn probes_dir(&self) -> PathBuf {
        self.root.join("probes")
    }

    pub fn manifest_path(&self) -> PathBuf {
        self.root.join("manifest.json")
    }

    /// Write (or replace, atomically) `manifest.json`.
    pub fn write_manifest(&self, manifest: &Manifest) -> Result<(), OutputError> {
        write_atomically(&self.manifest_path(), manifest.to_json().as_bytes())
    }
}
