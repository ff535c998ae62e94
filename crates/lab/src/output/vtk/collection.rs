//! `particles.pvd`: the ParaView collection that lists every frame file with its simulated time,
//! so ParaView's time slider shows seconds, not frame numbers. Rewritten whole (atomically)
//! after each frame: a run stopped at any point leaves a valid collection of what it wrote.

use std::path::{Path, PathBuf};

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use crate::output::write_atomically;
use crate::output::OutputError;
use sphwave_core::math::Real;

/// The frames written so far: a time and a file name each, a few bytes per frame.
#[derive(Debug, Clone)]
pub struct Collection {
    path: PathBuf,
    frames: Vec<(Real, String)>,
}

impl Collection {
    /// An empty collection to be written to `path`; frame files are named relative to its folder.
    pub fn new(path: PathBuf) -> Self {
        Collection { path, frames: Vec::new() }
    }

    /// The frames listed so far, (time, file name), for a checkpoint.
    pub fn frames(&self) -> &[(Real, String)] {
        &self.frames
    }

    /// A collection that already lists `frames` (a resumed run's), rewritten at the next add.
    pub fn resumed(path: PathBuf, frames: Vec<(Real, String)>) -> Self {
        Collection { path, frames }
    }

    /// Frames listed so far.
    pub fn len(&self) -> usize {
        self.frames.len()
    }

    pub fn is_empty(&self) -> bool {
        self.frames.is_empty()
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Add a frame (its file name beside the collection) and rewrite the collection.
    pub fn add(&mut self, time: Real, file: String) -> Result<(), OutputError> {
        self.frames.push((time, file));
        write_atomically(&self.path, &self.to_xml())
    }

    /// The collection as XML (times in Rust's shortest round-trip form).
    fn to_xml(&self) -> Vec<u8> {
        let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
        // Writing into a Vec<u8> cannot fail.
        let _ = w.write_event(Event::Decl(BytesDecl::new("1.0", None, None)));
        let _ = w
            .create_element("VTKFile")
            .with_attributes([("type", "Collection"), ("version", "0.1"), ("byte_order", "LittleEndian")])
            .write_inner_content(|w| {
                w.create_element("Collection").write_inner_content(|w| {
                    for (time, file) in &self.frames {
                        let t = time.to_string();
                        w.create_element("DataSet")
                            .with_attributes([("timestep", t.as_str()), ("group", ""), ("part", "0"), ("file", file)])
                            .write_empty()?;
                    }
                    Ok::<(), quick_xml::Error>(())
                })?;
                Ok::<(), quick_xml::Error>(())
            });
        let mut bytes = w.into_inner();
        bytes.push(b'\n');
        bytes
    }
}
