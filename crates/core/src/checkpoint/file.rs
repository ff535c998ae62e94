//! The checkpoint file: a magic line, the format version, a JSON header saying what run it
//! belongs to, the binary payload (`codec`), and an FNV-1a fingerprint of all of it, so a
//! truncated or altered file is refused instead of resuming from garbage. Written atomically
//! (a temporary file, synced, renamed over the old one): a kill at any moment leaves the
//! previous checkpoint or the new one, never half of one.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::files::hash::fnv1a64;
use crate::files::write_atomically;

const MAGIC: &[u8] = b"SPHWAVE CHECKPOINT\n";
/// Bumped whenever the payload's layout changes. 2: the wall sites of a scene whose walls move
/// (their order changes as the walls are re-sorted; format 1 left them in the fresh order, which
/// mismatched a repulsive wall's re-sorted particles on resume).
pub const FORMAT_VERSION: u32 = 2;
/// The oldest format this sphwave still reads.
pub const OLDEST_FORMAT: u32 = 1;
/// The file's name in a run folder.
pub const FILE_NAME: &str = "checkpoint.bin";

/// What run a checkpoint belongs to, and where it stands.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Header {
    pub sphwave_version: String,
    /// The scenario copy's file name in the run folder.
    pub scenario_file: String,
    /// The scenario as the run was started with (its folder resolves `output.experiment`).
    pub scenario_path: String,
    pub scenario_fnv1a64: String,
    pub variant: Option<String>,
    /// The run's `--set` changes, as given.
    pub sets: Vec<String>,
    pub fluid: usize,
    pub boundary: usize,
    pub time_s: f64,
    pub steps: u64,
    /// The time the run was to stop at (its `--until`, or the scenario's end time) [s].
    pub end_s: f64,
    /// Wall time the run had taken when the checkpoint was written [s].
    pub wall_s: f64,
    /// The health monitor's warnings so far, as the manifest lists them.
    pub warnings: Vec<String>,
}

pub fn write(path: &Path, header: &Header, payload: &[u8]) -> Result<(), String> {
    let json = serde_json::to_vec(header).map_err(|e| e.to_string())?;
    let mut bytes = Vec::with_capacity(MAGIC.len() + 28 + json.len() + payload.len());
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    bytes.extend_from_slice(&(json.len() as u64).to_le_bytes());
    bytes.extend_from_slice(&json);
    bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    bytes.extend_from_slice(payload);
    let sum = fnv1a64(&bytes);
    bytes.extend_from_slice(&sum.to_le_bytes());
    write_atomically(path, &bytes).map_err(|e| e.to_string())
}

/// The header and payload of the checkpoint at `path`, or why it cannot be used.
pub fn read(path: &Path) -> Result<(Header, Vec<u8>), String> {
    read_with_format(path).map(|(header, payload, _)| (header, payload))
}

/// [`read`], with the format the payload was written in (read it with `Decoder::of_format`).
pub fn read_with_format(path: &Path) -> Result<(Header, Vec<u8>, u32), String> {
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    parse(&bytes).map_err(|why| format!("{} is not a usable checkpoint: {why}", path.display()))
}

fn parse(bytes: &[u8]) -> Result<(Header, Vec<u8>, u32), String> {
    if !bytes.starts_with(MAGIC) {
        return Err("it is not a sphwave checkpoint".into());
    }
    if bytes.len() < MAGIC.len() + 4 + 8 + 8 + 8 {
        return Err("it is truncated".into());
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    if fnv1a64(body).to_le_bytes() != sum {
        return Err("it is corrupt (its fingerprint does not match its content)".into());
    }
    let mut at = MAGIC.len();
    let version = u32::from_le_bytes(body[at..at + 4].try_into().expect("4 bytes"));
    at += 4;
    if !(OLDEST_FORMAT..=FORMAT_VERSION).contains(&version) {
        return Err(format!("it has format {version}, this sphwave reads formats {OLDEST_FORMAT} to {FORMAT_VERSION}"));
    }
    let mut take = |what: &str| -> Result<&[u8], String> {
        let len = body.get(at..at + 8).ok_or(format!("its {what} is missing"))?;
        let len = u64::from_le_bytes(len.try_into().expect("8 bytes")) as usize;
        let part = body.get(at + 8..at + 8 + len).ok_or(format!("its {what} is cut short"))?;
        at += 8 + len;
        Ok(part)
    };
    let header: Header =
        serde_json::from_slice(take("header")?).map_err(|e| format!("its header is unreadable: {e}"))?;
    let payload = take("payload")?.to_vec();
    Ok((header, payload, version))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn header() -> Header {
        Header {
            sphwave_version: "0.1.0".into(),
            scenario_file: "a.wave".into(),
            scenario_path: "scenarios/a.wave".into(),
            scenario_fnv1a64: "0123".into(),
            variant: Some("A".into()),
            sets: vec!["dp=30mm".into()],
            fluid: 10,
            boundary: 5,
            time_s: 0.25,
            steps: 100,
            end_s: 2.0,
            wall_s: 3.0,
            warnings: vec![],
        }
    }

    #[test]
    fn a_checkpoint_reads_back_and_any_damage_is_refused() {
        let dir = std::env::temp_dir().join(format!("sphwave-ckpt-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(FILE_NAME);
        write(&path, &header(), &[1, 2, 3, 4]).unwrap();
        assert_eq!(read(&path).unwrap(), (header(), vec![1, 2, 3, 4]));
        let good = std::fs::read(&path).unwrap();
        for at in [0, MAGIC.len() + 1, good.len() / 2, good.len() - 3] {
            let mut bad = good.clone();
            bad[at] ^= 0x40;
            std::fs::write(&path, &bad).unwrap();
            assert!(read(&path).is_err(), "a flipped byte at {at} went unnoticed");
        }
        std::fs::write(&path, &good[..good.len() - 20]).unwrap();
        assert!(read(&path).unwrap_err().contains("corrupt"));
        std::fs::write(&path, b"hello").unwrap();
        assert!(read(&path).unwrap_err().contains("not a sphwave checkpoint"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
