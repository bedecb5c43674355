//! `raceway run` and `raceway check`: one case solved and summarised (or printed as JSON), or
//! only validated.

use crate::Failure;
use crate::summary;
use anyhow::Context;
use raceway_case::{read_case, report::Report};
use std::path::Path;

/// What `raceway run` writes besides the solve.
pub struct RunOptions<'a> {
    /// The JSON report on stdout instead of the summary.
    pub json: bool,
    /// The diagrams' folder.
    pub plots: Option<&'a Path>,
    /// The report's folder.
    pub report: Option<&'a Path>,
    /// The analysis instead of the case's.
    pub analysis: Option<raceway_case::schema::Analysis>,
    /// No summary.
    pub quiet: bool,
}

/// Parses `--analysis`.
pub fn analysis_name(s: &str) -> Result<raceway_case::schema::Analysis, String> {
    match s {
        "quasi-static" => Ok(raceway_case::schema::Analysis::QuasiStatic),
        "quasi-dynamic" => Ok(raceway_case::schema::Analysis::QuasiDynamic),
        _ => Err(format!("{s}: expected quasi-static or quasi-dynamic")),
    }
}

/// Solves the case at `path` and prints its summary (or the JSON report).
pub fn run(path: &Path, options: &RunOptions) -> Result<(), Failure> {
    let case = raceway_case::read_case_as(path, options.analysis)?;
    let report = Report::of(&case, &case.solve());
    if let Some(dir) = options.plots {
        write_diagrams(&case, &report, dir).map_err(Failure::Input)?;
    }
    if let Some(dir) = options.report {
        let text = std::fs::read_to_string(path).ok();
        write_report(&case, &report, text.as_deref(), dir).map_err(Failure::Input)?;
    }
    if options.json {
        let text = serde_json::to_string_pretty(&report)
            .context("serialising the report")
            .map_err(Failure::Input)?;
        println!("{text}");
    } else if !options.quiet {
        print!("{}", summary::render(&case, &report));
    }
    if report.converged {
        return Ok(());
    }
    match report.failed_kinematics() {
        // The quasi-static state converged and the kinematics did not: their count and
        // change, not the quasi-static Newton's.
        Some(k) => eprintln!(
            "error: not converged ({}) after {} completed coupling iteration{}{}: {}",
            k.termination,
            k.coupling_iterations,
            if k.coupling_iterations == 1 { "" } else { "s" },
            k.coupling_change
                .map_or(String::new(), |c| format!(", coupling change {c:.3e}")),
            report.message
        ),
        None => eprintln!(
            "error: not converged ({}) after {} iterations, residual {:.3e} N: {}",
            report.termination, report.iterations, report.residual_n, report.message
        ),
    }
    Err(Failure::NotConverged)
}

/// Validates the case at `path` without solving it.
pub fn check(path: &Path) -> Result<(), Failure> {
    let case = read_case(path)?;
    println!(
        "{}: valid ({} balls, contacts {}, free contact angle {:.2}°, {} analysis)",
        path.display(),
        case.problem().bearing().ball_count(),
        case.problem().bearing().contact_layout(),
        case.problem().bearing().free_contact_angle().to_degrees(),
        if case.quasi_dynamic().is_some() {
            "quasi-dynamic"
        } else {
            "quasi-static"
        }
    );
    Ok(())
}

/// Writes the diagrams of `report` to `dir` (created), PNG and SVG each; returns their stems.
pub fn write_diagrams(
    case: &raceway_case::Case,
    report: &Report,
    dir: &Path,
) -> anyhow::Result<Vec<std::path::PathBuf>> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let mut stems = Vec::new();
    for (stem, figure) in raceway_case::output::diagrams::diagrams(case, report) {
        let path = dir.join(stem);
        crate::plot::render(&figure, &path)?;
        stems.push(path);
    }
    Ok(stems)
}

/// Writes `report.md`, `report.html` and the diagrams (PNG, SVG) of `report` to `dir`.
pub fn write_report(
    case: &raceway_case::Case,
    report: &Report,
    case_text: Option<&str>,
    dir: &Path,
) -> anyhow::Result<()> {
    use raceway_case::output::document::{document, html, markdown};
    write_diagrams(case, report, dir)?;
    let doc = document(case, report, case_text);
    let md = dir.join("report.md");
    std::fs::write(&md, markdown(&doc))
        .with_context(|| format!("cannot write {}", md.display()))?;
    let page = html(&doc, &|f| crate::plot::svg(f).ok());
    let path = dir.join("report.html");
    std::fs::write(&path, page).with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}
