//! Which runs a study makes: the scenario's declared variants (the seed's cases), or with
//! `--grid NAME=V1,V2,...` every combination of the listed parameter values (a resolution ×
//! boundary × sound speed sweep for the speed–accuracy chart), each at every `--case` (a named
//! set of values that belong together, such as a scheme with the boundary it needs, which a
//! cross product of single parameters cannot express). Each planned run has a name that is also
//! its folder's, and the `--set` changes it is run with.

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

/// One `--case "NAME: A=V1 B=V2"`: values of several parameters run together, under one name.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    pub name: String,
    /// `A=V1`, `B=V2`, in the order written.
    pub sets: Vec<String>,
}

impl Case {
    pub fn parse(text: &str) -> Result<Case, String> {
        let hint = "write `--case \"NAME: A=V1 B=V2\"`, e.g. `--case \"modern: scheme=delta_sph boundary=mdbc\"`";
        let Some((name, sets)) = text.split_once(':') else {
            return Err(format!("`--case {text}` has no name: {hint}"));
        };
        let name = name.trim();
        if name.is_empty() || name.contains([',', '=', '/']) || name.chars().any(char::is_whitespace) {
            return Err(format!("`--case {text}`: the name `{name}` must be one word without `,`, `=` or `/`: {hint}"));
        }
        let sets: Vec<String> = sets.split_whitespace().map(str::to_string).collect();
        if sets.is_empty() {
            return Err(format!("`--case {text}` sets no parameter: {hint}"));
        }
        if let Some(bad) = sets.iter().find(|s| s.split_once('=').is_none_or(|(n, v)| n.is_empty() || v.is_empty())) {
            return Err(format!("`--case {text}`: `{bad}` is not `NAME=VALUE`: {hint}"));
        }
        Ok(Case { name: name.to_string(), sets })
    }

    fn names(&self) -> impl Iterator<Item = &str> {
        self.sets.iter().filter_map(|s| s.split_once('=').map(|(n, _)| n))
    }
}

/// The grid's runs at each case in turn (the cases varying slowest), named `case=NAME,...`;
/// without cases, the grid's runs.
pub fn case_runs(cases: &[Case], axes: &[GridAxis], sets: &[String]) -> Result<Vec<PlannedRun>, String> {
    let grid = grid_runs(axes, sets)?;
    if cases.is_empty() {
        return Ok(grid);
    }
    if let Some(twice) = cases.iter().enumerate().find(|(i, c)| cases[..*i].iter().any(|d| d.name == c.name)) {
        return Err(format!("`--case {}` is given twice", twice.1.name));
    }
    for case in cases {
        if let Some(name) = case.names().find(|n| axes.iter().any(|a| a.name == *n)) {
            return Err(format!("`{name}` is both in `--case {}` and swept (`--grid`): keep one", case.name));
        }
        if let Some(name) = case.names().find(|n| sets.iter().any(|s| s.split('=').next().map(str::trim) == Some(n))) {
            return Err(format!("`{name}` is both in `--case {}` and set (`--set`): keep one", case.name));
        }
    }
    Ok(cases
        .iter()
        .flat_map(|case| {
            grid.iter().map(move |run| {
                let mut point = vec![("case".to_string(), case.name.clone())];
                point.extend(run.grid.iter().cloned());
                let name = point.iter().map(|(n, v)| format!("{n}={v}")).collect::<Vec<_>>().join(",");
                // The study's sets, then the case's, then the grid point's.
                let study = &run.sets[..sets.len()];
                let sets = study.iter().chain(&case.sets).chain(&run.sets[sets.len()..]).cloned().collect();
                PlannedRun { name, variant: None, sets, grid: point }
            })
        })
        .collect())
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
    fn cases_run_at_every_grid_point_with_their_own_values() {
        let cases = [
            Case::parse("seed: boundary=repulsive").unwrap(),
            Case::parse("modern: scheme=delta_sph boundary=mdbc").unwrap(),
        ];
        let dp = GridAxis::parse("dp=20mm,12mm").unwrap();
        let runs = case_runs(&cases, &[dp], &["sound_factor=10".into()]).unwrap();
        let names: Vec<&str> = runs.iter().map(|r| r.name.as_str()).collect();
        assert_eq!(names, ["case=seed,dp=20mm", "case=seed,dp=12mm", "case=modern,dp=20mm", "case=modern,dp=12mm"]);
        assert_eq!(runs[3].sets, ["sound_factor=10", "scheme=delta_sph", "boundary=mdbc", "dp=12mm"]);
        assert_eq!(runs[3].grid, [("case".to_string(), "modern".to_string()), ("dp".into(), "12mm".into())]);
        let alone = case_runs(&cases[..1], &[], &[]).unwrap();
        assert_eq!(
            (alone[0].name.as_str(), alone[0].sets.as_slice()),
            ("case=seed", ["boundary=repulsive".to_string()].as_slice())
        );
    }

    #[test]
    fn bad_cases_are_refused_with_the_reason() {
        assert!(Case::parse("boundary=mdbc").unwrap_err().contains("no name"));
        assert!(Case::parse("a,b: dp=1mm").unwrap_err().contains("one word"));
        assert!(Case::parse("modern:").unwrap_err().contains("sets no parameter"));
        assert!(Case::parse("modern: delta_sph").unwrap_err().contains("not `NAME=VALUE`"));
        let case = Case::parse("m: dp=12mm").unwrap();
        let dp = GridAxis::parse("dp=20mm,10mm").unwrap();
        assert!(case_runs(&[case.clone(), case.clone()], &[], &[]).unwrap_err().contains("given twice"));
        assert!(case_runs(std::slice::from_ref(&case), &[dp], &[]).unwrap_err().contains("swept"));
        assert!(case_runs(&[case], &[], &["dp=5mm".into()]).unwrap_err().contains("set (`--set`)"));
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
