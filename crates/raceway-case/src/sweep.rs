//! Parametric studies: a case solved over a grid of values of any numeric case key.
//!
//! An axis is `key=from:to:n` (n ≥ 2 evenly spaced values, or n = 1 for `from` alone), given on
//! the command line (`--vary`) or in the case's `[sweep] vary = [...]`. Every point is the case
//! with those values written into its TOML and validated as any case, so an axis can be any
//! numeric key (speeds, loads, temperature, clearance, ...) and bad values are caught with the
//! key's own message.
//!
//! Points are solved in chunks of [`CHUNK`] consecutive points along the first axis (the grid
//! in row-major order, first axis fastest), each point warm-started from its predecessor in the
//! chunk; chunks run in parallel (rayon). The chunking does not depend on the number of
//! threads, so a serial and a parallel run give identical numbers. A point that fails is kept
//! with `converged = false` and the next one starts cold. [`SweepCase::run_points`] solves a
//! range of the grid with the same chunks, so a study split at chunk boundaries over processes
//! or machines (the Python package's Dask studies) gives the same numbers again.

use crate::output::figure::{self, FigureData};
use crate::output::report::Report;
use crate::output::table::{SweepTables, tables};
use crate::{Case, CaseError, parse_case_in};
use raceway::AnalysisSolution;
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// Points per warm-started chunk.
pub const CHUNK: usize = 8;

/// Largest number of grid points.
pub const MAX_POINTS: usize = 100_000;

/// One swept key.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// Dotted case key (`operating.inner_speed_rpm`).
    pub key: String,
    /// Its values.
    pub values: Vec<f64>,
}

impl Axis {
    /// Parses `key=from:to:n`.
    pub fn parse(text: &str) -> Result<Self, String> {
        let (key, range) = text
            .split_once('=')
            .ok_or_else(|| format!("\"{text}\": expected key=from:to:n"))?;
        let key = key.trim();
        if key.is_empty() || !key.contains('.') {
            return Err(format!(
                "\"{text}\": the key must be a dotted case key such as operating.inner_speed_rpm"
            ));
        }
        let parts: Vec<&str> = range.trim().split(':').collect();
        let number = |s: &str, what: &str| {
            s.trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("\"{text}\": {what} \"{s}\" is not a finite number"))
        };
        let values = match parts.as_slice() {
            [from, to, n] => {
                let (from, to) = (number(from, "from")?, number(to, "to")?);
                let n: usize = n
                    .trim()
                    .parse()
                    .ok()
                    .filter(|&n| (1..=MAX_POINTS).contains(&n))
                    .ok_or_else(|| {
                        format!("\"{text}\": n \"{n}\" must be an integer from 1 to {MAX_POINTS}")
                    })?;
                if n == 1 {
                    vec![from]
                } else {
                    (0..n)
                        .map(|k| from + (to - from) * k as f64 / (n - 1) as f64)
                        .collect()
                }
            }
            [value] => vec![number(value, "value")?],
            _ => return Err(format!("\"{text}\": expected key=from:to:n")),
        };
        // from + (to − from) k/(n − 1) overflows when the ends are far apart near f64::MAX.
        if let Some(bad) = values.iter().find(|v| !v.is_finite()) {
            return Err(format!(
                "\"{text}\": the grid values are not finite ({bad}): from and to must differ \
                 by less than {:e}",
                f64::MAX
            ));
        }
        Ok(Self {
            key: key.to_string(),
            values,
        })
    }
}

/// A case text and where it lives, ready to be varied.
#[derive(Clone, Debug)]
pub struct SweepCase {
    text: String,
    origin: String,
    name: Option<String>,
    directory: Option<PathBuf>,
    /// A kinematic hypothesis replacing the case's `[model] kinematics`.
    hypothesis: Option<raceway::quasi_dynamic::KinematicHypothesis>,
}

/// The result of one grid point.
#[derive(Clone, Debug)]
pub struct Point {
    /// Index in the grid (row-major, first axis fastest).
    pub index: usize,
    /// The axis values.
    pub values: Vec<f64>,
    /// Whether it converged.
    pub converged: bool,
    /// The report (None when the point's case was invalid).
    pub report: Option<Report>,
    /// Why it failed, if it did.
    pub error: Option<String>,
    /// Wall time of the solve \[s\].
    pub seconds: f64,
}

impl SweepCase {
    /// The case text `text` from `origin` (files it names are relative to `directory`).
    pub fn new(text: String, origin: &str, name: Option<&str>, directory: Option<&Path>) -> Self {
        Self {
            text,
            origin: origin.to_string(),
            name: name.map(str::to_string),
            directory: directory.map(Path::to_path_buf),
            hypothesis: None,
        }
    }

    /// The same case solved with the kinematic hypothesis `hypothesis` (quasi-dynamic cases;
    /// for comparisons of hypotheses).
    pub fn with_hypothesis(
        mut self,
        hypothesis: raceway::quasi_dynamic::KinematicHypothesis,
    ) -> Self {
        self.hypothesis = Some(hypothesis);
        self
    }

    /// Reads a case file.
    pub fn read(path: &Path) -> Result<Self, CaseError> {
        let text = crate::error::read_text(path, "case file")?;
        let stem = path.file_stem().map(|s| s.to_string_lossy().into_owned());
        Ok(Self::new(
            text,
            &path.display().to_string(),
            stem.as_deref(),
            path.parent(),
        ))
    }

    /// The axes of the case's `[sweep]` table.
    pub fn own_axes(&self) -> Result<Vec<Axis>, String> {
        let case = self.case_with(&[]).map_err(|e| e.to_string())?;
        case.file
            .sweep
            .map(|s| s.vary.iter().map(|v| Axis::parse(v)).collect())
            .unwrap_or_else(|| Ok(Vec::new()))
    }

    /// The case with `key = value` pairs written into it.
    pub fn case_with(&self, values: &[(&str, f64)]) -> Result<Case, CaseError> {
        if values.is_empty() {
            return parse_case_in(
                &self.text,
                &self.origin,
                self.name.as_deref(),
                self.directory.as_deref(),
            );
        }
        let values: Vec<(&str, toml::Value)> = values
            .iter()
            .map(|&(k, v)| (k, toml::Value::Float(v)))
            .collect();
        self.with_values(&values)?.case_with(&[])
    }

    /// The case text (what is shipped to another process or machine).
    pub fn text(&self) -> &str {
        &self.text
    }

    /// Where the text came from, as named in messages.
    pub fn origin(&self) -> &str {
        &self.origin
    }

    /// The name used when the text has none.
    pub fn default_name(&self) -> Option<&str> {
        self.name.as_deref()
    }

    /// The folder that files named by the case are relative to.
    pub fn directory(&self) -> Option<&Path> {
        self.directory.as_deref()
    }

    /// A new case text with `key = value` pairs written into it (a float into an integer key
    /// must be integral; tables and keys are created as needed). Not validated: see
    /// [`Self::case_with`].
    pub fn with_values(&self, values: &[(&str, toml::Value)]) -> Result<SweepCase, CaseError> {
        let mut table: toml::Table = toml::from_str(&self.text)
            .map_err(|e| crate::syntax_error(&self.text, &self.origin, &e))?;
        for (key, value) in values {
            set(&mut table, key, value.clone()).map_err(|message| CaseError::Invalid {
                origin: self.origin.clone(),
                key: key.to_string(),
                location: None,
                message,
                allowed: None,
            })?;
        }
        let text = toml::to_string(&table).map_err(|e| CaseError::Invalid {
            origin: self.origin.clone(),
            key: "sweep".into(),
            location: None,
            message: e.to_string(),
            allowed: None,
        })?;
        let origin = format!(
            "{} with {}",
            self.origin,
            values
                .iter()
                .map(|(k, v)| match v {
                    toml::Value::Float(x) => format!("{k} = {x}"),
                    other => format!("{k} = {other}"),
                })
                .collect::<Vec<_>>()
                .join(", ")
        );
        Ok(SweepCase {
            text,
            origin,
            name: self.name.clone(),
            directory: self.directory.clone(),
            hypothesis: self.hypothesis,
        })
    }

    /// Checks the axes against the case: every key takes the axis's first and last value.
    pub fn check(&self, axes: &[Axis]) -> Result<(), String> {
        if axes.is_empty() {
            return Err("nothing to sweep: give --vary key=from:to:n or a [sweep] table".into());
        }
        for (i, axis) in axes.iter().enumerate() {
            if axes[..i].iter().any(|a| a.key == axis.key) {
                return Err(format!(
                    "{} is on two axes: each key may be swept by one axis only",
                    axis.key
                ));
            }
        }
        let total: usize = axes.iter().map(|a| a.values.len()).product();
        if total > MAX_POINTS {
            return Err(format!(
                "{total} points are too many (at most {MAX_POINTS})"
            ));
        }
        for axis in axes {
            for value in [axis.values[0], axis.values[axis.values.len() - 1]] {
                self.case_with(&[(&axis.key, value)])
                    .map_err(|e| format!("--vary {}: {e}", axis.key))?;
            }
        }
        Ok(())
    }

    fn with_own_hypothesis(&self, mut case: Case) -> Result<Case, CaseError> {
        if let (Some(h), raceway::Analysis::QuasiDynamic(p)) = (self.hypothesis, &case.analysis) {
            let options = p.options().with_hypothesis(h);
            let p = p
                .clone()
                .with_options(options)
                .map_err(|e| CaseError::Study {
                    message: format!("{}: {e}", self.origin),
                })?;
            case.analysis = raceway::Analysis::QuasiDynamic(p);
        }
        Ok(case)
    }

    /// Solves the grid; `progress` is called after every point (from any thread);
    /// `parallel` false runs the same chunks one after the other.
    pub fn run(&self, axes: &[Axis], parallel: bool, progress: &(dyn Fn() + Sync)) -> Vec<Point> {
        let total: usize = axes.iter().map(|a| a.values.len()).product();
        self.run_points(axes, 0..total, true, parallel, progress)
    }

    /// Solves the grid points `range` (grid indices, see [`grid_values`]) in the chunks of
    /// [`Self::run`]: chunk boundaries are multiples of [`CHUNK`] counted from the grid's start,
    /// so ranges that start at such a multiple give exactly the numbers of the whole grid (how a
    /// study is split over processes or machines). `warm_start` false solves every point from
    /// its model's own start, as a single solve of that case would.
    pub fn run_points(
        &self,
        axes: &[Axis],
        range: std::ops::Range<usize>,
        warm_start: bool,
        parallel: bool,
        progress: &(dyn Fn() + Sync),
    ) -> Vec<Point> {
        let first = axes.first().map_or(1, |a| a.values.len().max(1));
        let chunks: Vec<(usize, usize)> =
            std::iter::successors((range.start < range.end).then_some(range.start), |&start| {
                let next = (start / CHUNK + 1) * CHUNK;
                (next < range.end).then_some(next)
            })
            .map(|start| (start, ((start / CHUNK + 1) * CHUNK).min(range.end)))
            .collect();
        let run_chunk = |&(start, end): &(usize, usize)| {
            let mut previous: Option<AnalysisSolution> = None;
            let mut out = Vec::with_capacity(end - start);
            for index in start..end {
                // A new line of the first axis starts cold.
                if index % first == 0 || !warm_start {
                    previous = None;
                }
                let values = grid_values(axes, index);
                let warm = previous.is_some();
                let (mut point, mut solution) =
                    self.point(axes, index, values.clone(), previous.take());
                if warm && !point.converged {
                    // A warm start can lead the coupling astray: try the point cold.
                    (point, solution) = self.point(axes, index, values, None);
                }
                previous = solution;
                out.push(point);
                progress();
            }
            out
        };
        let nested: Vec<Vec<Point>> = if parallel {
            chunks.par_iter().map(run_chunk).collect()
        } else {
            chunks.iter().map(run_chunk).collect()
        };
        nested.into_iter().flatten().collect()
    }

    fn point(
        &self,
        axes: &[Axis],
        index: usize,
        values: Vec<f64>,
        previous: Option<AnalysisSolution>,
    ) -> (Point, Option<AnalysisSolution>) {
        let started = std::time::Instant::now();
        let pairs: Vec<(&str, f64)> = axes
            .iter()
            .map(|a| a.key.as_str())
            .zip(values.iter().copied())
            .collect();
        let case = match self
            .case_with(&pairs)
            .and_then(|c| self.with_own_hypothesis(c))
        {
            Ok(c) => c,
            Err(e) => {
                let point = Point {
                    index,
                    values,
                    converged: false,
                    report: None,
                    error: Some(e.to_string()),
                    seconds: 0.0,
                };
                return (point, None);
            }
        };
        let solution = match &previous {
            Some(p) => case.analysis.solve_from(&case.solver, p),
            None => case.solve(),
        };
        let report = Report::of(&case, &solution);
        let converged = report.converged;
        let error = (!converged).then(|| {
            report
                .kinematics
                .as_ref()
                .filter(|k| !k.converged)
                .map_or_else(|| report.message.clone(), |k| k.message.clone())
        });
        let point = Point {
            index,
            values,
            converged,
            report: Some(report),
            error,
            seconds: started.elapsed().as_secs_f64(),
        };
        (point, converged.then_some(solution))
    }
}

/// The axis values of grid point `index` (first axis fastest).
pub fn grid_values(axes: &[Axis], mut index: usize) -> Vec<f64> {
    axes.iter()
        .map(|a| {
            let n = a.values.len();
            let v = a.values[index % n];
            index /= n;
            v
        })
        .collect()
}

/// Writes `value` at dotted `key` of a TOML table (creating the table and key if needed; an
/// integer key takes an integral value, a float key an integer).
fn set(table: &mut toml::Table, key: &str, value: toml::Value) -> Result<(), String> {
    let mut parts: Vec<&str> = key.split('.').collect();
    let last = parts.pop().ok_or("empty key")?;
    let mut current = table;
    for part in parts {
        current = current
            .entry(part.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()))
            .as_table_mut()
            .ok_or_else(|| format!("{part} is not a table"))?;
    }
    let number = match value {
        toml::Value::Float(x) => Some(x),
        toml::Value::Integer(i) => Some(i as f64),
        _ => None,
    };
    let new = match (current.get(last), number) {
        (Some(toml::Value::Integer(_)), Some(value)) => {
            if value.fract() != 0.0 || value.abs() > 9.0e15 {
                return Err(format!(
                    "{value} is not an integer (the key takes integers)"
                ));
            }
            toml::Value::Integer(value as i64)
        }
        (Some(toml::Value::Float(_)), Some(value)) => toml::Value::Float(value),
        (None, _) => value,
        (Some(other), Some(_)) => {
            return Err(format!(
                "the key holds a {} and cannot be swept",
                other.type_str()
            ));
        }
        (Some(_), None) => value,
    };
    current.insert(last.to_string(), new);
    Ok(())
}

/// A finished sweep written to its folder.
pub struct SweepOutput {
    /// Where it was written.
    pub directory: PathBuf,
    /// The points.
    pub points: Vec<Point>,
    /// The tables.
    pub tables: SweepTables,
    /// Wall time of the solves \[s\].
    pub seconds: f64,
}

impl SweepOutput {
    /// The points that failed.
    pub fn failed(&self) -> Vec<&Point> {
        self.points.iter().filter(|p| !p.converged).collect()
    }
}

impl SweepCase {
    /// Solves `axes` and writes `directory`: points.csv, balls.csv, contacts.csv and
    /// points/NNNNN.json (the figures are the caller's: [`default_figures`]). `progress` is
    /// called after every point.
    pub fn run_to_folder(
        &self,
        axes: &[Axis],
        directory: &Path,
        parallel: bool,
        progress: &(dyn Fn() + Sync),
    ) -> Result<SweepOutput, CaseError> {
        self.check(axes)
            .map_err(|message| CaseError::Study { message })?;
        let points_dir = directory.join("points");
        std::fs::create_dir_all(&points_dir).map_err(|e| CaseError::write(&points_dir, e))?;
        let started = std::time::Instant::now();
        let points = self.run(axes, parallel, progress);
        let seconds = started.elapsed().as_secs_f64();
        for p in &points {
            let path = points_dir.join(format!("{:05}.json", p.index));
            let text = match &p.report {
                Some(r) => serde_json::to_string_pretty(r),
                None => serde_json::to_string_pretty(
                    &serde_json::json!({ "converged": false, "error": p.error }),
                ),
            }
            .map_err(|e| CaseError::write(&path, e))?;
            std::fs::write(&path, text).map_err(|e| CaseError::write(&path, e))?;
        }
        let t = tables(axes, &points);
        t.points.write(&directory.join("points.csv"))?;
        t.balls.write(&directory.join("balls.csv"))?;
        t.contacts.write(&directory.join("contacts.csv"))?;
        Ok(SweepOutput {
            directory: directory.to_path_buf(),
            points,
            tables: t,
            seconds,
        })
    }
}

/// The displacement (and stiffness) columns that answer a swept key: the axial displacement
/// for an axial load or displacement, the radial one for a radial load, the tilt for a moment;
/// for any other axis (speed, clearance, preload by fits, temperatures) the displacements and
/// stiffnesses along the loaded directions.
pub fn response_columns(axis: &str) -> Vec<&'static str> {
    let pick: &[&str] = match axis {
        "loads.axial_n" | "displacements.axial_um" => {
            &["ring_displacement.axial_um", "stiffness.axial_n_um"]
        }
        "loads.radial_y_n" | "displacements.radial_y_um" => {
            &["ring_displacement.radial_y_um", "stiffness.radial_y_n_um"]
        }
        "loads.radial_z_n" | "displacements.radial_z_um" => {
            &["ring_displacement.radial_z_um", "stiffness.radial_z_n_um"]
        }
        "loads.moment_y_nm" | "displacements.tilt_y_mrad" => {
            &["ring_displacement.tilt_y_mrad", "stiffness.tilt_y_nm_mrad"]
        }
        "loads.moment_z_nm" | "displacements.tilt_z_mrad" => {
            &["ring_displacement.tilt_z_mrad", "stiffness.tilt_z_nm_mrad"]
        }
        _ => &[
            "ring_displacement.axial_um",
            "ring_displacement.radial_y_um",
            "stiffness.axial_n_um",
            "stiffness.radial_y_n_um",
        ],
    };
    pick.to_vec()
}

/// The figures of every sweep, against its first axis (one curve per value of the second axis
/// when there is one), as (file stem in `plots/`, data): cage speed ratio, skidding, power loss,
/// friction torque, the displacement and stiffness the swept key acts on, the rating life, the
/// ring and oil temperatures of a heat balance; and,
/// for a one-axis sweep, ball 0's contact loads, angles, films, speeds and rotation-axis angle.
/// Failed points are marked, not drawn.
pub fn default_figures(
    out: &SweepOutput,
    axes: &[Axis],
) -> Result<Vec<(String, FigureData)>, CaseError> {
    let study = |message| CaseError::Study { message };
    let x = &axes[0].key;
    let group: Vec<&str> = axes.get(1).map(|a| a.key.as_str()).into_iter().collect();
    let t = &out.tables;
    let varies = |table: &crate::output::table::Table, y: &str| {
        table.numbers(y).is_some_and(|v| {
            let finite: Vec<f64> = v.into_iter().filter(|x| x.is_finite()).collect();
            let lo = finite.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let size = lo.abs().max(hi.abs());
            // Round-off (a radial displacement of 1e-12 µm under a pure axial load) is no change.
            hi - lo > 1e-6 * size && size > 1e-6
        })
    };
    let points = figure::Selection {
        group: group.clone(),
        ball: None,
    };
    let mut figures = Vec::new();
    let mut ys = vec![
        "kinematics.cage_speed_ratio",
        "kinematics.skidding_percent",
        "kinematics.total_power_loss_w",
        "kinematics.friction_torque_nm",
    ];
    if t.points.numbers("kinematics.cage_speed_ratio").is_none() {
        ys.insert(0, "cage_speed_ratio");
    }
    ys.extend(response_columns(x));
    // Life against the swept axis (preload, clearance, speed, …; docs/model.md §13).
    ys.push("rating.l10r_h");
    // With a heat balance (docs/model.md §14): the ring temperatures and the outlet oil.
    ys.extend([
        "kinematics.heat_balance.inner_ring_temperature_c",
        "kinematics.heat_balance.outer_ring_temperature_c",
        "kinematics.heat_balance.oil_outlet_temperature_c",
    ]);
    for y in ys {
        // A quantity the sweep does not change (a displacement held at zero) is no figure.
        if y != x && varies(&t.points, y) {
            figures.push((
                y.replace('.', "_"),
                figure::sweep_figure(t, &t.points, x, y, &points).map_err(study)?,
            ));
        }
    }
    if axes.len() == 1 {
        let contacts = figure::Selection {
            group: vec!["id"],
            ball: Some(0),
        };
        for y in [
            "load_n",
            "contact_angle_deg",
            "film.h_min_nm",
            "rolling_speed_m_s",
            "sliding_speed_m_s",
        ] {
            if t.contacts.numbers(y).is_some() {
                figures.push((
                    format!("ball0_{}", y.replace('.', "_")),
                    figure::sweep_figure(t, &t.contacts, x, y, &contacts).map_err(study)?,
                ));
            }
        }
        let ball = figure::Selection {
            group: Vec::new(),
            ball: Some(0),
        };
        if t.balls.numbers("pitch_angle_deg").is_some() {
            figures.push((
                "ball0_pitch_angle_deg".to_string(),
                figure::sweep_figure(t, &t.balls, x, "pitch_angle_deg", &ball).map_err(study)?,
            ));
        }
    }
    Ok(figures)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_parse_and_reject() {
        let a = Axis::parse("operating.inner_speed_rpm=0:20000:5").expect("valid");
        assert_eq!(a.values, vec![0.0, 5000.0, 10000.0, 15000.0, 20000.0]);
        assert_eq!(
            Axis::parse("loads.axial_n=500").expect("one value").values,
            vec![500.0]
        );
        for bad in [
            "speed=0:1:2",
            "operating.inner_speed_rpm",
            "loads.axial_n=a:1:2",
            "loads.axial_n=0:1:0",
            "loads.axial_n=0:1:2.5",
            "loads.axial_n=0:inf:3",
            "loads.axial_n=1:2",
            "loads.axial_n=1e308:-1e308:3",
        ] {
            assert!(Axis::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn grid_is_row_major_first_axis_fastest() {
        let axes = [
            Axis {
                key: "a.x".into(),
                values: vec![1.0, 2.0, 3.0],
            },
            Axis {
                key: "a.y".into(),
                values: vec![10.0, 20.0],
            },
        ];
        let all: Vec<Vec<f64>> = (0..6).map(|i| grid_values(&axes, i)).collect();
        assert_eq!(all[0], vec![1.0, 10.0]);
        assert_eq!(all[2], vec![3.0, 10.0]);
        assert_eq!(all[3], vec![1.0, 20.0]);
    }

    #[test]
    fn values_are_written_with_the_key_type() {
        let mut t: toml::Table =
            toml::from_str("[geometry]\nball_count = 9\n[loads]\naxial_n = 1.0\n").expect("toml");
        let f = toml::Value::Float;
        set(&mut t, "loads.axial_n", f(5.0)).expect("float");
        set(&mut t, "loads.radial_y_n", f(2.5)).expect("new key");
        set(&mut t, "geometry.ball_count", f(12.0)).expect("integer");
        assert!(set(&mut t, "geometry.ball_count", f(12.5)).is_err());
        set(&mut t, "loads.moment_y_nm", toml::Value::Integer(3)).expect("integer as given");
        set(&mut t, "model.analysis", "quasi-static".into()).expect("text");
        assert_eq!(t["geometry"]["ball_count"].as_integer(), Some(12));
        assert_eq!(t["loads"]["radial_y_n"].as_float(), Some(2.5));
    }

    const DEEP_GROOVE: &str = "[geometry]\nball_count = 12\nball_diameter_mm = 12.7\n\
        pitch_diameter_mm = 60.0\nradial_clearance_um = 20.0\ninner_groove_curvature = 0.52\n\
        outer_groove_curvature = 0.52\n[material]\nyoungs_modulus_gpa = 208.0\n\
        poisson_ratio = 0.3\ndensity_kg_m3 = 7850.0\n[operating]\ninner_speed_rpm = 5000.0\n\
        [loads]\naxial_n = 1000.0\nradial_y_n = 500.0\n";

    #[test]
    fn ranges_on_chunk_boundaries_give_the_whole_grid() {
        let case = SweepCase::new(DEEP_GROOVE.to_string(), "dgbb", None, None);
        let axes = [
            Axis::parse("operating.inner_speed_rpm=1000:12000:10").expect("axis"),
            Axis::parse("loads.axial_n=500:1500:2").expect("axis"),
        ];
        let json = |points: &[Point]| -> Vec<String> {
            points
                .iter()
                .map(|p| serde_json::to_string(&p.report).expect("json"))
                .collect()
        };
        let whole = case.run(&axes, false, &|| {});
        assert_eq!(whole.len(), 20);
        assert!(whole.iter().all(|p| p.converged));
        let mut split = Vec::new();
        for range in [0..8, 8..16, 16..20] {
            split.extend(case.run_points(&axes, range, true, true, &|| {}));
        }
        assert_eq!(json(&split), json(&whole));
        // A range from inside a chunk still solves the right points.
        let tail = case.run_points(&axes, 13..17, true, false, &|| {});
        assert_eq!(
            tail.iter().map(|p| p.index).collect::<Vec<_>>(),
            vec![13, 14, 15, 16]
        );
        assert_eq!(tail[0].values, grid_values(&axes, 13));
        // Without warm starts every point is its own single solve.
        let cold = case.run_points(&axes, 0..20, false, true, &|| {});
        for p in &cold {
            let pairs: Vec<(&str, f64)> = axes
                .iter()
                .map(|a| a.key.as_str())
                .zip(p.values.iter().copied())
                .collect();
            let single = case.case_with(&pairs).expect("valid");
            let report = Report::of(&single, &single.solve());
            assert_eq!(
                serde_json::to_string(&p.report).expect("json"),
                serde_json::to_string(&Some(report)).expect("json")
            );
        }
    }

    #[test]
    fn with_values_writes_text_and_keeps_the_origin() {
        let case = SweepCase::new(DEEP_GROOVE.to_string(), "dgbb", Some("d"), None);
        let edited = case
            .with_values(&[
                ("loads.axial_n", toml::Value::Float(2000.0)),
                ("model.hertz", "hamrock-brewe".into()),
            ])
            .expect("written");
        assert!(edited.text().contains("axial_n = 2000.0"));
        assert_eq!(
            edited.origin(),
            "dgbb with loads.axial_n = 2000, model.hertz = \"hamrock-brewe\""
        );
        assert_eq!(edited.default_name(), Some("d"));
        let parsed = edited.case_with(&[]).expect("valid");
        assert_eq!(parsed.name, "d");
        assert!(case.case_with(&[("loads.axial_n", 2000.0)]).is_ok());
    }
}
