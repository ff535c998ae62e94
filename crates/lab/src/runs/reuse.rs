//! `sphwave study --reuse DIR`: a run another study already made is taken over instead of run
//! again, when it is the same run: a completed run of the same scenario bytes with every
//! parameter at the same value (where each value came from does not matter: case A of the
//! cases study is the grid point `boundary=repulsive,dp=12mm` of the speed–accuracy study).
//! Its folder is copied by hard links (no extra disk for the VTK frames) and its origin noted in
//! `<name>.reused`.

use std::path::{Path, PathBuf};

use crate::output::{Manifest, ParamRecord, RunStatus};

/// A completed run in one of `from`'s run folders whose scenario hash is `hash` and whose
/// parameters equal `want` (name, value, unit; in any order).
pub fn find_same_run(from: &[PathBuf], hash: &str, want: &[ParamRecord]) -> Option<PathBuf> {
    from.iter()
        .filter_map(|dir| std::fs::read_dir(dir).ok())
        .flat_map(|entries| entries.filter_map(|e| e.ok()).map(|e| e.path()))
        .filter(|folder| folder.is_dir())
        .find(|folder| {
            let Ok(text) = std::fs::read_to_string(folder.join("manifest.json")) else { return false };
            let Ok(m) = Manifest::from_json(&text) else { return false };
            m.run.status == RunStatus::Completed && m.scenario.fnv1a64 == hash && same_parameters(&m.parameters, want)
        })
}

/// The same parameters at the same values, in any order, wherever each value was set.
fn same_parameters(a: &[ParamRecord], b: &[ParamRecord]) -> bool {
    let key = |p: &ParamRecord| (p.name.clone(), format!("{:?}", p.value), p.unit.clone());
    let sorted = |ps: &[ParamRecord]| {
        let mut keys: Vec<_> = ps.iter().map(key).collect();
        keys.sort();
        keys
    };
    sorted(a) == sorted(b)
}

/// Copy the run folder `from` to `to` (which must not exist) by hard links, falling back to
/// copies across file systems.
pub fn copy_run(from: &Path, to: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(to)?;
    for entry in std::fs::read_dir(from)? {
        let entry = entry?;
        let target = to.join(entry.file_name());
        if entry.file_type()?.is_dir() {
            copy_run(&entry.path(), &target)?;
        } else if std::fs::hard_link(entry.path(), &target).is_err() {
            std::fs::copy(entry.path(), &target)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::RecordedValue;

    fn param(name: &str, value: RecordedValue, source: &str) -> ParamRecord {
        ParamRecord { name: name.into(), value, unit: None, source: source.into() }
    }

    #[test]
    fn a_copied_run_has_every_file_of_the_original() {
        let dir = std::env::temp_dir().join(format!("sphwave-reuse-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("a/probes")).unwrap();
        std::fs::write(dir.join("a/manifest.json"), "{}").unwrap();
        std::fs::write(dir.join("a/probes/force.csv"), "t,fx\n0,1\n").unwrap();
        copy_run(&dir.join("a"), &dir.join("b")).unwrap();
        assert_eq!(std::fs::read_to_string(dir.join("b/probes/force.csv")).unwrap(), "t,fx\n0,1\n");
        assert!(find_same_run(std::slice::from_ref(&dir), "0", &[]).is_none(), "an unreadable manifest is no match");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn parameters_match_whatever_set_them_but_not_other_values() {
        let dp = |x: f64| param("dp", RecordedValue::Number(x), "scenario");
        let word = |w: &str, source: &str| param("boundary", RecordedValue::Word(w.into()), source);
        assert!(same_parameters(
            &[word("repulsive", "variant"), dp(0.012)],
            &[dp(0.012), word("repulsive", "command line")]
        ));
        assert!(!same_parameters(&[word("repulsive", "variant"), dp(0.012)], &[word("dynamic", "variant"), dp(0.012)]));
        assert!(!same_parameters(&[dp(0.012)], &[dp(0.010)]));
        assert!(!same_parameters(&[dp(0.012)], &[dp(0.012), word("dynamic", "variant")]));
    }
}
