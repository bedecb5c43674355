//! End-to-end tests of the `raceway` binary on the shipped case files and on bad input.

mod common;
use common::{raceway, temporary_case, text, workspace};

use std::path::PathBuf;

#[test]
fn run_prints_a_summary() {
    let out = raceway(&["run", "cases/4pcbb-1234.toml"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let s = text(&out.stdout);
    for expected in [
        "converged in",
        "Ring displacement",
        "Stiffness",
        "Balls and contacts",
        "contacts 1234",
    ] {
        assert!(s.contains(expected), "missing {expected:?} in\n{s}");
    }
}

#[test]
fn json_has_the_fixed_fields() {
    let out = raceway(&["run", "cases/4pcbb-1234.toml", "--json"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON document");
    assert_eq!(v["converged"], true);
    assert!(v["iterations"].as_u64().is_some());
    assert!(v["residual_n"].as_f64().is_some_and(|r| r < 1e-4));
    for key in [
        "axial_um",
        "radial_y_um",
        "radial_z_um",
        "tilt_y_mrad",
        "tilt_z_mrad",
    ] {
        assert!(v["ring_displacement"][key].is_number(), "{key}");
    }
    assert!(
        v["cage_speed_rpm"]
            .as_f64()
            .is_some_and(|n| n > 4000.0 && n < 5000.0)
    );
    let k = v["stiffness"]["matrix"].as_array().expect("matrix");
    assert_eq!(k.len(), 5);
    assert!(
        k.iter()
            .all(|row| row.as_array().is_some_and(|r| r.len() == 5))
    );
    let balls = v["balls"].as_array().expect("balls");
    assert_eq!(balls.len(), 20);
    for ball in balls {
        for key in [
            "index",
            "azimuth_deg",
            "centrifugal_force_n",
            "gyroscopic_moment_nm",
        ] {
            assert!(ball[key].is_number(), "{key}");
        }
        let ids: Vec<u64> = ball["contacts"]
            .as_array()
            .expect("contacts")
            .iter()
            .map(|c| c["id"].as_u64().unwrap_or(0))
            .collect();
        assert_eq!(ids, [1, 2, 3, 4], "every contact of the geometry is listed");
        for c in ball["contacts"].as_array().expect("contacts") {
            for key in [
                "load_n",
                "contact_angle_deg",
                "deflection_um",
                "semi_major_mm",
                "semi_minor_mm",
                "max_pressure_mpa",
                "truncation_ratio",
            ] {
                assert!(c[key].is_number(), "{key}");
            }
            assert!(c["truncated"].is_boolean());
        }
    }
    // Axial load: F_x = 10 kN is carried by the balls' reaction.
    assert!((v["reaction"]["axial_n"].as_f64().unwrap_or(0.0) - 10_000.0).abs() < 1e-3);
}

#[test]
fn deep_groove_lists_contacts_one_and_three() {
    let out = raceway(&["run", "cases/4pcbb-13.toml", "--json"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let ids: Vec<u64> = v["balls"][0]["contacts"]
        .as_array()
        .expect("contacts")
        .iter()
        .map(|c| c["id"].as_u64().unwrap_or(0))
        .collect();
    assert_eq!(ids, [1, 3]);
}

/// A case of a paper analysis with its sweep reduced to `axis` (three points): the
/// end-to-end tests run the real cases on a coarse grid.
fn reduced(case: &str, axis: &str) -> PathBuf {
    let text = std::fs::read_to_string(workspace().join("cases").join(case)).expect("read");
    let head = text.split("[sweep]").next().unwrap_or_default().to_string();
    let name = format!("reduced-{case}");
    temporary_case(&name, &format!("{head}\n[sweep]\nvary = [\"{axis}\"]\n"))
}

fn temporary_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// Issue #5 §3, end to end on a reduced grid: `raceway paper` writes figures 5–13 (PNG and
/// SVG) and REPORT.md, and the trends the paper states hold: the third contact with speed
/// (A1), and skidding at light load falling with load (A2).
#[test]
fn paper_writes_figures_and_report() {
    let out = temporary_dir("paper");
    let a1 = reduced("4pcbb-1234.toml", "operating.inner_speed_rpm=4000:12000:3");
    let a2 = reduced("4pcbb-13.toml", "loads.axial_n=250:1000:3");
    let run = raceway(&[
        "paper",
        "--out",
        out.to_str().unwrap_or_default(),
        "--a1",
        a1.to_str().unwrap_or_default(),
        "--a2",
        a2.to_str().unwrap_or_default(),
    ]);
    assert!(run.status.success(), "{}", text(&run.stderr));
    for n in ["05", "06", "07", "08", "09", "10", "11", "12", "13"] {
        let found = std::fs::read_dir(&out)
            .expect("output")
            .filter_map(Result::ok)
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|f| f.starts_with(&format!("fig{n}_")))
            .count();
        assert_eq!(found, 2, "fig{n}: png and svg");
    }
    let report = std::fs::read_to_string(out.join("REPORT.md")).expect("report");
    assert!(report.contains("contact 4 carries load from"), "{report}");
    assert!(
        report.contains("Skidding at light load (4PCBB-13, Fig. 11)*: reproduced"),
        "{report}"
    );
    assert!(report.contains("Every point converged"), "{report}");
    // The branch changes of ball 0 are named: contact 4 closes between 4 000 and 8 000 rpm
    // (the paper's Fig. 6 shows the third contact from about 7 000 rpm).
    assert!(
        report.contains("## Branch changes of ball 0")
            && report.contains(
                "A1, between the points either side of inner-ring speed n_i [rpm] = 6000: 4 closes"
            ),
        "{report}"
    );
}

/// Issue #5 §1: the sweep's folder (CSV per level with units in the column names, JSON per
/// point, plots), identical numbers in parallel and serial, and `raceway plot`.
#[test]
fn sweep_writes_tables_and_plots() {
    let case = reduced("4pcbb-13.toml", "loads.axial_n=250:1000:3");
    let parallel = temporary_dir("sweep-parallel");
    let serial = temporary_dir("sweep-serial");
    for (dir, extra) in [(&parallel, None), (&serial, Some("--serial"))] {
        let mut args = vec![
            "sweep",
            case.to_str().unwrap_or_default(),
            "--vary",
            "loads.axial_n=250:1000:3",
            "--vary",
            "operating.inner_speed_rpm=50000:60000:2",
            "--out",
            dir.to_str().unwrap_or_default(),
        ];
        args.extend(extra);
        let out = raceway(&args);
        assert!(out.status.success(), "{}", text(&out.stderr));
    }
    let points = std::fs::read_to_string(parallel.join("points.csv")).expect("points.csv");
    let header = points.lines().next().unwrap_or_default();
    for column in [
        "loads.axial_n",
        "operating.inner_speed_rpm",
        "point_converged",
        "kinematics.cage_speed_ratio",
        "kinematics.total_power_loss_w",
        "ring_displacement.axial_um",
    ] {
        assert!(
            header.split(',').any(|c| c == column),
            "{column} in {header}"
        );
    }
    assert_eq!(points.lines().count(), 1 + 6, "six grid points");
    let contacts = std::fs::read_to_string(parallel.join("contacts.csv")).expect("contacts.csv");
    let header = contacts.lines().next().unwrap_or_default();
    for column in ["ball", "id", "load_n", "film.h_min_nm", "sliding_speed_m_s"] {
        assert!(
            header.split(',').any(|c| c == column),
            "{column} in {header}"
        );
    }
    assert!(parallel.join("points/00005.json").exists());
    assert!(
        parallel
            .join("plots/kinematics_cage_speed_ratio.png")
            .exists()
    );
    // The solve times differ, nothing else.
    let strip = |text: String| -> Vec<String> {
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
        let skip = header.iter().position(|c| *c == "solve_seconds");
        lines
            .map(|l| {
                l.split(',')
                    .enumerate()
                    .filter(|(i, _)| Some(*i) != skip)
                    .map(|(_, c)| c)
                    .collect::<Vec<_>>()
                    .join(",")
            })
            .collect()
    };
    let serial_points = std::fs::read_to_string(serial.join("points.csv")).expect("serial");
    assert_eq!(strip(points), strip(serial_points));
    assert_eq!(
        contacts,
        std::fs::read_to_string(serial.join("contacts.csv")).expect("serial")
    );
    let plot = raceway(&[
        "plot",
        parallel.to_str().unwrap_or_default(),
        "--x",
        "loads.axial_n",
        "--y",
        "load_n",
        "--level",
        "contacts",
    ]);
    assert!(plot.status.success(), "{}", text(&plot.stderr));
    assert!(parallel.join("plots/load_n_vs_loads_axial_n.svg").exists());
    let bad = raceway(&[
        "plot",
        parallel.to_str().unwrap_or_default(),
        "--x",
        "loads.axial_n",
        "--y",
        "no_such_column",
    ]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(text(&bad.stderr).contains("no column no_such_column"));
}

/// `raceway sweep --point-diagrams`: every converged point gets the diagrams of `raceway run
/// --plots` in points/NNNNN/ (PNG and SVG).
#[test]
fn sweep_writes_each_points_diagrams() {
    let case = reduced("4pcbb-13.toml", "loads.axial_n=500:1000:2");
    let dir = temporary_dir("sweep-point-diagrams");
    let out = raceway(&[
        "sweep",
        case.to_str().unwrap_or_default(),
        "--point-diagrams",
        "--out",
        dir.to_str().unwrap_or_default(),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    for point in ["00000", "00001"] {
        for stem in [
            "ball_loads",
            "contact_angles",
            "cross_section",
            "power_losses",
        ] {
            for ext in ["png", "svg"] {
                let path = dir.join("points").join(point).join(format!("{stem}.{ext}"));
                let size = std::fs::metadata(&path).map_or(0, |m| m.len());
                assert!(size > 1000, "{} ({size} bytes)", path.display());
            }
        }
    }
}

/// Bad axes are errors naming the axis (exit 2); a point that fails is recorded, the sweep
/// goes on, and the command exits 1 naming the failed points.
#[test]
fn sweep_errors_and_failed_points() {
    let case = reduced("4pcbb-13.toml", "loads.axial_n=250:1000:3");
    let dir = temporary_dir("sweep-errors");
    let c = case.to_str().unwrap_or_default();
    let d = dir.to_str().unwrap_or_default();
    for (axis, needle) in [
        ("loads.axial_x=1:2:2", "axial_x"),
        ("loads.axial_n=1:2", "key=from:to:n"),
        ("loads.axial_n=1:2:0", "n \"0\""),
        (
            "operating.inner_speed_rpm=-2e7:0:2",
            "operating.inner_speed_rpm",
        ),
    ] {
        let out = raceway(&["sweep", c, "--vary", axis, "--out", d]);
        assert_eq!(out.status.code(), Some(2), "{axis}");
        assert!(
            text(&out.stderr).contains(needle),
            "{axis}: {}",
            text(&out.stderr)
        );
    }
    // The last load is beyond the shoulder: that point fails, the others are solved.
    let out = raceway(&[
        "sweep",
        c,
        "--vary",
        "loads.axial_n=500:200000:2",
        "--out",
        d,
    ]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("1 of 2 points failed") && stderr.contains("loads.axial_n = 200000"),
        "{stderr}"
    );
    let points = std::fs::read_to_string(dir.join("points.csv")).expect("points.csv");
    assert_eq!(
        points.lines().filter(|l| l.contains(",true,")).count(),
        1,
        "{points}"
    );
}

#[test]
fn bad_input_exits_2_naming_key_and_line() {
    let case = std::fs::read_to_string(workspace().join("cases/4pcbb-13.toml")).expect("read");
    let bad = temporary_case(
        "bad-curvature.toml",
        &case.replace(
            "inner_groove_curvature = 0.525",
            "inner_groove_curvature = 0.49",
        ),
    );
    let out = raceway(&["run", bad.to_str().unwrap_or_default()]);
    assert_eq!(out.status.code(), Some(2));
    let e = text(&out.stderr);
    assert!(
        e.contains("geometry.inner_groove_curvature")
            && e.contains("(0.5, 1]")
            && e.contains("bad-curvature.toml:"),
        "{e}"
    );

    let unknown = temporary_case(
        "unknown-key.toml",
        &case.replace("[operating]", "[operating]\nouter_speed = 3.0"),
    );
    let out = raceway(&["run", unknown.to_str().unwrap_or_default()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("operating.outer_speed: unknown key `outer_speed`"),
        "{}",
        text(&out.stderr)
    );

    let out = raceway(&["run", "no/such/file.toml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("no/such/file.toml"));

    let out = raceway(&["frobnicate"]);
    assert_eq!(out.status.code(), Some(2));
}

/// A quasi-static case that takes hundreds of iterations (case 6289 of the library's corpus),
/// here allowed one Newton iteration per attempt and no continuation.
const HARD_CASE: &str = r#"
name = "hard"
[geometry]
ball_count = 15
ball_diameter_mm = 13.839593833551711
pitch_diameter_mm = 103.40146241994043
radial_clearance_um = 166.99460633167162
inner_groove_curvature = 0.505587819189074
outer_groove_curvature = 0.5246474465379437
inner_shim_angle_deg = 32.85044224862157
outer_shim_angle_deg = 32.19627514177786
azimuth_offset_deg = 52.769634002531255
[material]
youngs_modulus_gpa = 208.0
poisson_ratio = 0.3
density_kg_m3 = 7850.0
[operating]
inner_speed_rpm = 15695.271187283037
[loads]
axial_n = 357.2748183432608
radial_y_n = 113.46402802033823
radial_z_n = -23.89107424109991
[displacements]
tilt_y_mrad = 0.0
tilt_z_mrad = 0.0
[model]
hertz = "hamrock-brewe"
[solver]
max_iterations = 1
load_steps = 0
"#;

#[test]
fn non_convergence_exits_1_with_residual() {
    // Case 6289 of the library's corpus (a four-point bearing with a stiff shaft at
    // 1.6·10⁶ d_m n), which needs hundreds of iterations, allowed one per attempt.
    let path = temporary_case("one-iteration.toml", HARD_CASE);
    let out = raceway(&["run", path.to_str().unwrap_or_default(), "--json"]);
    assert_eq!(out.status.code(), Some(1));
    let v: serde_json::Value =
        serde_json::from_slice(&out.stdout).expect("the result is still printed");
    assert_eq!(v["converged"], false);
    assert!(v["residual_n"].as_f64().is_some_and(|r| r > 0.0));
    assert!(text(&out.stderr).contains("not converged"));
}

/// Kinematics that fail on a converged quasi-static state
/// (cases/regression/dgbb-random-inner-land-floating.toml: under power minimisation every ball
/// floats and no cage speed balances the cage) are counted in coupling iterations, not in the
/// quasi-static Newton's iterations and force residual (which had read "after 12 iterations,
/// residual 2.5e-10 N" for a failure), on stderr and in the summary.
#[test]
fn failed_kinematics_are_counted_in_coupling_iterations() {
    let path = "cases/regression/dgbb-random-inner-land-floating.toml";
    let out = raceway(&["run", path]);
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(
        err.contains("not converged (cage-not-converged) after 0 completed coupling iterations: "),
        "{err}"
    );
    assert!(!err.contains("iterations, residual"), "{err}");
    let summary = text(&out.stdout);
    assert!(
        summary.contains("solver: quasi-static state converged in ")
            && summary.contains("the kinematics did NOT converge (cage-not-converged, below)"),
        "{summary}"
    );
}

#[test]
fn load_beyond_the_shoulder_exits_1() {
    let case = std::fs::read_to_string(workspace().join("cases/4pcbb-13.toml")).expect("read");
    // The quasi-static analysis of the case (at rest there are no kinematics).
    let quasi_static = case.split("[cage]").next().unwrap_or_default().replace(
        "analysis = \"quasi-dynamic\"",
        "analysis = \"quasi-static\"",
    );
    let path = temporary_case(
        "overload.toml",
        &quasi_static
            .replace("axial_n = 3000.0", "axial_n = 200000.0")
            .replace("inner_speed_rpm = 60000.0", "inner_speed_rpm = 0.0"),
    );
    let out = raceway(&["run", path.to_str().unwrap_or_default()]);
    assert_eq!(out.status.code(), Some(1));
    let s = text(&out.stdout) + &text(&out.stderr);
    assert!(s.contains("cannot carry") && s.contains("shoulder"), "{s}");
}

#[test]
fn check_validates_without_solving() {
    let out = raceway(&["check", "cases/4pcbb-13.toml"]);
    assert!(out.status.success());
    assert!(text(&out.stdout).contains("valid"));
}

/// Issue #3 §4: the lubricant state at the top level and the film of every loaded contact.
#[test]
fn json_reports_lubricant_and_films() {
    let out = raceway(&["run", "cases/4pcbb-1234.toml", "--json"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON document");
    let l = &v["lubricant"];
    for key in [
        "inlet_viscosity_pa_s",
        "pressure_viscosity_coefficient_per_gpa",
        "density_kg_m3",
        "thermal_conductivity_w_mk",
    ] {
        assert!(l[key].as_f64().is_some_and(|x| x > 0.0), "{key}");
    }
    let mut films = 0;
    for c in v["balls"]
        .as_array()
        .expect("balls")
        .iter()
        .flat_map(|b| b["contacts"].as_array().expect("contacts"))
    {
        let loaded = c["load_n"].as_f64().unwrap_or(0.0) > 0.0;
        assert_eq!(c["film"].is_object(), loaded, "{c}");
        if loaded {
            films += 1;
            for key in [
                "entrainment_speed_m_s",
                "h_min_nm",
                "h_cen_nm",
                "thermal_factor",
                "lambda",
            ] {
                assert!(c["film"][key].as_f64().is_some_and(|x| x > 0.0), "{key}");
            }
        }
    }
    assert_eq!(films, 60, "20 balls with contacts 1, 3 and 4 loaded");
    let summary = text(&raceway(&["run", "cases/4pcbb-1234.toml"]).stdout);
    assert!(
        summary.contains("Lubricant mobil-jet-ii at 120.0 °C") && summary.contains("h_min[nm]")
    );
}

/// `raceway traction` prints a traction curve that starts at zero and rises (CSV too), and
/// rejects a bad option value with exit code 2.
#[test]
fn traction_command_prints_a_curve() {
    let out = raceway(&[
        "traction",
        "--csv",
        "--points",
        "6",
        "--max-slide-to-roll",
        "0.05",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let csv = text(&out.stdout);
    let mut lines = csv.lines();
    assert!(
        lines
            .next()
            .is_some_and(|h| h.starts_with("slide_to_roll,traction_coefficient"))
    );
    let mu: Vec<f64> = lines
        .map(|l| {
            l.split(',')
                .nth(1)
                .and_then(|x| x.parse().ok())
                .expect("number")
        })
        .collect();
    assert_eq!(mu.len(), 6);
    assert!(
        mu[0].abs() < 1e-12,
        "no traction in pure rolling: {}",
        mu[0]
    );
    assert!(mu.windows(2).all(|w| w[1] > w[0]) && mu[5] < 0.1, "{mu:?}");
    let table = text(&raceway(&["traction", "--spin-rad-s", "100", "--points", "3"]).stdout);
    assert!(table.contains("Traction curve: mobil-jet-ii") && table.contains("Hertz: a ="));
    let bad = raceway(&["traction", "--load-n=-5"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(
        text(&bad.stderr).contains("--load-n -5 is out of range"),
        "{}",
        text(&bad.stderr)
    );
    let bad_model = raceway(&["traction", "--thermal-reduction", "magic"]);
    assert_eq!(bad_model.status.code(), Some(2));
}

/// `raceway lubricant` tabulates an oil, and `--fit` reruns the Mobil Jet II fit with the
/// residuals stated in its data file.
#[test]
fn lubricant_command_shows_properties_and_fit() {
    let out = raceway(&["lubricant", "mobil-jet-ii", "--temperatures-c", "40,120"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let s = text(&out.stdout);
    assert!(s.contains("27.6000"), "ν(40 °C) = 27.6 cSt, the datum: {s}");
    let fit = text(&raceway(&["lubricant", "data/lubricants/mobil-jet-ii.toml", "--fit"]).stdout);
    for residual in ["-2.15%", "+1.96%", "-1.49%"] {
        assert!(fit.contains(residual), "{residual} in {fit}");
    }
    let none = raceway(&["lubricant", "no-such-oil"]);
    assert_eq!(none.status.code(), Some(2));
}

/// Issue #4 §3: the quasi-dynamic fields of the JSON report (the shipped cases are
/// quasi-dynamic).
#[test]
fn json_reports_quasi_dynamic_kinematics() {
    let out = raceway(&["run", "cases/4pcbb-1234.toml", "--json"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON document");
    let k = &v["kinematics"];
    assert_eq!(k["hypothesis"], "power-minimisation");
    for key in [
        "cage_speed_ratio",
        "pure_rolling_cage_speed_ratio",
        "skidding_percent",
        "cage_land_force_n",
        "eccentricity",
        "total_power_loss_w",
        "friction_torque_nm",
        "energy_balance_error",
        "coupling_iterations",
    ] {
        assert!(k[key].is_number(), "{key}");
    }
    assert!(k.get("cage_land_friction").is_some());
    assert!(k["energy_balance_error"].as_f64().is_some_and(|e| e < 1e-6));
    let ball = &v["balls"][0];
    for key in [
        "angular_speed_rad_s",
        "pitch_angle_deg",
        "yaw_angle_deg",
        "cage_force_n",
        "drag_force_n",
        "power_loss_w",
    ] {
        assert!(ball[key].is_number(), "{key}");
    }
    let loaded = ball["contacts"]
        .as_array()
        .expect("contacts")
        .iter()
        .find(|c| c["load_n"].as_f64().unwrap_or(0.0) > 0.0)
        .expect("a loaded contact");
    for key in [
        "rolling_speed_m_s",
        "sliding_speed_m_s",
        "spin_to_roll",
        "traction_n",
        "asperity_traction_n",
        "rolling_force_n",
        "hydrodynamic_force_n",
        "power_loss_w",
    ] {
        assert!(loaded[key].is_number(), "{key}");
    }
    assert!(loaded["film"]["h_min_nm"].is_number());
    let summary = text(&raceway(&["run", "cases/4pcbb-1234.toml"]).stdout);
    assert!(summary.contains("Quasi-dynamic kinematics") && summary.contains("energy balance"));
}

/// Out-of-range options of `traction`, `lubricant` and `sweep` exit 2 naming the option and its
/// allowed range (no NaN table with exit 0).
#[test]
fn out_of_range_options_exit_2_with_the_range() {
    let cases: [(&[&str], &str); 6] = [
        (
            &["traction", "--load-n", "1e300"],
            "--load-n 1e300 is out of range (allowed (0, 1000000])",
        ),
        (
            &["traction", "--spin-rad-s", "nan"],
            "--spin-rad-s NaN is out of range",
        ),
        (
            &["traction", "--load-n", "1e5", "--rolling-radius-mm", "0.01"],
            "Hertz pressure",
        ),
        (
            &["lubricant", "mobil-jet-ii", "--temperatures-c", "nan"],
            "--temperatures-c NaN is out of range (allowed (-100, 400) °C",
        ),
        (
            &[
                "sweep",
                "cases/4pcbb-13.toml",
                "--vary",
                "loads.axial_n=1e308:-1e308:3",
            ],
            "not finite",
        ),
        (
            &[
                "sweep",
                "cases/4pcbb-13.toml",
                "--vary",
                "loads.axial_n=100:200:2",
                "--vary",
                "loads.axial_n=1:2:2",
            ],
            "loads.axial_n is on two axes",
        ),
    ];
    for (args, expected) in cases {
        let out = raceway(args);
        let e = text(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {e}");
        assert!(e.contains(expected), "{args:?}: {e}");
        assert!(!text(&out.stdout).contains("NaN"), "{args:?}");
    }
}

/// Negative numbers are option values, not flags.
#[test]
fn negative_option_values_are_accepted() {
    let out = raceway(&["lubricant", "mobil-jet-ii", "--temperatures-c", "-40,40"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(text(&out.stdout).contains("-40.0"), "{}", text(&out.stdout));
    for args in [
        ["traction", "--temperature-c", "-20"],
        ["traction", "--spin-rad-s", "-300"],
        ["traction", "--max-slide-to-roll", "-0.05"],
    ] {
        let out = raceway(&args);
        assert!(out.status.success(), "{args:?}: {}", text(&out.stderr));
        let s = text(&out.stdout);
        assert!(!s.contains("NaN") && !s.contains("inf"), "{args:?}: {s}");
    }
}

/// Every I/O error names the path it concerns.
#[test]
fn io_errors_name_the_path() {
    let file = temporary_case("a-file.toml", "name = \"x\"\n");
    let under = file.join("out");
    let under = under.to_str().unwrap_or_default();
    let cases: Vec<(Vec<&str>, String)> = vec![
        (
            vec!["run", "/no/such/case.toml"],
            "/no/such/case.toml".into(),
        ),
        (
            vec!["check", "/no/such/case.toml"],
            "/no/such/case.toml".into(),
        ),
        (
            vec![
                "sweep",
                "cases/4pcbb-13.toml",
                "--vary",
                "loads.axial_n=100:200:2",
                "--out",
                under,
            ],
            under.to_string(),
        ),
        (
            vec!["plot", under, "--x", "a", "--y", "b"],
            under.to_string(),
        ),
        (
            vec!["lubricant", "/no/such/oil.toml"],
            "/no/such/oil.toml".into(),
        ),
    ];
    for (args, path) in cases {
        let out = raceway(&args);
        let e = text(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {e}");
        assert!(e.contains(&path), "{args:?}: the message names {path}: {e}");
    }
}

/// The JSON of converged, failed and unloaded runs holds no null where a number should be:
/// the only nulls are the documented absences (no lubricant, no kinematics in a quasi-static
/// analysis, no film on an open contact, no truncating edge, no land friction coefficient on
/// an unloaded land, no coupling change before a first coupling iteration, no sliding state
/// of a cage that balances in one state; the ratings'
/// lives and safeties where a point is not ratable, no duty cycle, no clearance group, no
/// derived shim angles).
#[test]
fn json_holds_no_null_numbers() {
    const ABSENT: [&str; 12] = [
        "heat_balance",
        "sliding_state",
        "lubricant",
        "kinematics",
        "film",
        "truncation_edge",
        "cage_land_friction",
        "coupling_change",
        "group_min_um",
        "group_max_um",
        "derived_inner_shim_angle_deg",
        "derived_outer_shim_angle_deg",
    ];
    /// Subtrees whose nulls are documented absences (README, Ratings).
    const ABSENT_UNDER: [&str; 2] = [".rating", ".duty"];
    fn walk(v: &serde_json::Value, key: &str, path: &str, bad: &mut Vec<String>) {
        match v {
            serde_json::Value::Null
                if !ABSENT.contains(&key) && !ABSENT_UNDER.iter().any(|p| path.starts_with(p)) =>
            {
                bad.push(path.to_string())
            }
            serde_json::Value::Object(m) => {
                for (k, x) in m {
                    walk(x, k, &format!("{path}.{k}"), bad);
                }
            }
            serde_json::Value::Array(a) => {
                for (i, x) in a.iter().enumerate() {
                    walk(x, key, &format!("{path}[{i}]"), bad);
                }
            }
            _ => {}
        }
    }
    let shipped = std::fs::read_to_string(workspace().join("cases/4pcbb-13.toml")).expect("read");
    let quasi_static = shipped.split("[cage]").next().unwrap_or_default().replace(
        "analysis = \"quasi-dynamic\"",
        "analysis = \"quasi-static\"",
    );
    let at_rest = quasi_static.replace("inner_speed_rpm = 60000.0", "inner_speed_rpm = 0.0");
    let unloaded = at_rest.replace("axial_n = 3000.0", "axial_n = 0.0");
    let cases = [
        ("13", shipped.clone()),
        ("13-static", quasi_static),
        ("13-rest", at_rest),
        ("13-unloaded", unloaded),
        ("hard", HARD_CASE.to_string()),
    ];
    for (name, contents) in cases {
        let path = temporary_case(&format!("nulls-{name}.toml"), &contents);
        let out = raceway(&["run", path.to_str().unwrap_or_default(), "--json"]);
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON document");
        let mut bad = Vec::new();
        walk(&v, "", "", &mut bad);
        assert!(bad.is_empty(), "{name}: null numbers at {bad:?}");
        // A run that did not converge never calls itself converged.
        if v["converged"] == false {
            assert_ne!(v["termination"], "converged", "{name}");
            assert!(!text(&out.stderr).contains("(converged)"), "{name}");
        }
    }
}
