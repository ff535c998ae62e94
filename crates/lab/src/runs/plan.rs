//! Which runs a study makes: the scenario's declared variants (the seed's cases), or with
//! `--grid NAME=V1,V2,...` every combination of the listed parameter values (a resolution ×
//! boundary × sound speed sweep for the speed–accuracy chart). Each planned run has a name that
//! is also its folder's, and the `--set` changes it is run with.

/// One run of a study.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannedRun {
    /// The variant's name, or the grid point written `dp=12mm,boundary=dynamic`; also the name
    /// of its run folder.
    pub name: String,
    /// The declared variant it applies first, if any.
    pub variant: Option<String>,
    /// Every `--set NAME=VALUE` of the run: the study's own, then the grid point's.
    pub sets: Vec<String>,
    /// The grid point as (parameter, value) in the order of the `--grid` options; empty for a
    /// variant.
    pub grid: Vec<(String, String)>,
}

/// One `--grid NAME=V1,V2,...`.
#[derive(Debug, Clone, PartialEq)]
pub struct GridAxis {
    pub name: String,
    pub values: Vec<String>,
}

impl GridAxis {
    pub fn parse(text: &str) -> Result<GridAxis, String> {
        let hint = "write `--grid NAME=V1,V2,...`, e.g. `--grid dp=20mm,12mm`";
        let Some((name, values)) = text.split_once('=') else {
            return Err(format!("`--grid {text}` names no values: {hint}"));
        };
        let name = name.trim();
        let values: Vec<String> = values.split(',').map(|v| v.trim().to_string()).collect();
        if name.is_empty() || values.iter().any(String::is_empty) {
            return Err(format!("`--grid {text}` has an empty name or value: {hint}"));
        }
        if let Some(twice) = values.iter().enumerate().find(|(i, v)| values[..*i].contains(v)) {
            return Err(format!("`--grid {text}` lists `{}` twice", twice.1));
        }
        Ok(GridAxis { name: name.to_string(), values })
    }
}

/// The declared variants `chosen`, each with the study's sets.
pub fn variant_runs(chosen: &[String], sets: &[String]) -> Vec<PlannedRun> {
    chosen
        .iter()
        .map(|v| PlannedRun { name: v.clone(), variant: Some(v.clone()), sets: sets.to_vec(), grid: Vec::new() })
        .collect()
}

/// Every combination of the axes' values, the last axis varying fastest (so with
/// `--grid boundary=... --grid dp=20mm,...,10mm` the cheap coarse runs of a series come first).
pub fn grid_runs(axes: &[GridAxis], sets: &[String]) -> Result<Vec<PlannedRun>, String> {
    if let Some(twice) = axes.iter().enumerate().find(|(i, a)| axes[..*i].iter().any(|b| b.name == a.name)) {
        return Err(format!("`--grid {}` is given twice; list all its values in one", twice.1.name));
    }
    if let Some(a) = axes.iter().find(|a| sets.iter().any(|s| s.split('=').next().map(str::trim) == Some(&a.name))) {
        return Err(format!("`{}` is both set (`--set`) and swept (`--grid`): keep one", a.name));
    }
    let mut points: Vec<Vec<(String, String)>> = vec![Vec::new()];
    for axis in axes {
        points = points
            .into_iter()
            .flat_map(|p| {
                axis.values.iter().map(move |v| {
                    let mut q = p.clone();
                    q.push((axis.name.clone(), v.clone()));
                    q
                })
            })
            .collect();
    }
    Ok(points
        .into_iter()
        .map(|grid| {
            let assignments: Vec<String> = grid.iter().map(|(n, v)| format!("{n}={v}")).collect();
            PlannedRun {
                name: assignments.join(","),
                variant: None,
                sets: sets.iter().cloned().chain(assignments).collect(),
                grid,
            }
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_grid_is_every_combination_with_the_last_axis_fastest() {
        let axes = [GridAxis::parse("boundary=repulsive,dynamic").unwrap(), GridAxis::parse("dp=20mm,12mm").unwrap()];
        let runs = grid_runs(&axes, &["viscosity=0.01Pa*s".into()]).unwrap();
        let names: Vec<&str> = runs.iter().map(|r| r.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "boundary=repulsive,dp=20mm",
                "boundary=repulsive,dp=12mm",
                "boundary=dynamic,dp=20mm",
                "boundary=dynamic,dp=12mm"
            ]
        );
        assert_eq!(runs[2].sets, ["viscosity=0.01Pa*s", "boundary=dynamic", "dp=20mm"]);
        assert_eq!(runs[3].grid, [("boundary".to_string(), "dynamic".to_string()), ("dp".into(), "12mm".into())]);
        assert!(runs.iter().all(|r| r.variant.is_none()));
    }

    #[test]
    fn bad_grids_are_refused_with_the_reason() {
        assert!(GridAxis::parse("dp").unwrap_err().contains("names no values"));
        assert!(GridAxis::parse("dp=20mm,,10mm").unwrap_err().contains("empty"));
        assert!(GridAxis::parse("dp=20mm,20mm").unwrap_err().contains("twice"));
        let dp = GridAxis::parse("dp=20mm,10mm").unwrap();
        assert!(grid_runs(&[dp.clone(), dp.clone()], &[]).unwrap_err().contains("given twice"));
        assert!(grid_runs(&[dp], &["dp=5mm".into()]).unwrap_err().contains("both set"));
    }

    #[test]
    fn variants_keep_their_names_and_the_study_sets() {
        let runs = variant_runs(&["A".into(), "C".into()], &["sound_factor=20".into()]);
        assert_eq!(
            runs[1],
            PlannedRun {
                name: "C".into(),
                variant: Some("C".into()),
                sets: vec!["sound_factor=20".into()],
                grid: vec![]
            }
        );
    }
}
