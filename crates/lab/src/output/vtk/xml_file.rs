//! Encode a vtkio model as a VTK XML file (inline binary, zlib-compressed) and put it in place
//! atomically, so ParaView never opens half a frame.

use std::path::Path;

use vtkio::model::Vtk;
use vtkio::xml::{Compressor, VTKFile};

use crate::output::write_atomically;
use crate::output::OutputError;

/// zlib level: 6 is zlib's own default, most of the size gain for a fraction of level 9's time.
const ZLIB_LEVEL: u32 = 1;

/// Write `vtk` to `path` (`.vtu`, `.vtp`: the data set type decides) as zlib-compressed XML.
/// zlib rather than lz4 or lzma: every VTK reader has it, and ParaView's Python readers, among
/// others, fail on lz4 blocks.
pub fn write_vtk_xml(path: &Path, vtk: Vtk) -> Result<(), OutputError> {
    let encode_error = |e: vtkio::xml::Error| OutputError::Io {
        action: "encode VTK data for",
        path: path.to_path_buf(),
        source: std::io::Error::other(e.to_string()),
    };
    let file: VTKFile = vtk.try_into_xml_format(Compressor::ZLib, ZLIB_LEVEL).map_err(encode_error)?;
    let mut bytes = Vec::new();
    file.write(&mut bytes).map_err(encode_error)?;
    write_atomically(path, &bytes)
}
