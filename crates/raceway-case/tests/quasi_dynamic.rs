//! The quasi-dynamic analysis on the paper's bearings: energy balance, limits,
//! trends of the paper's figures, symmetry, agreement of the hypotheses, the race-control
//! reference, and honest failure.

use raceway::Termination;
use raceway::lubricant::{Newtonian, ShearModel};
use raceway::quasi_dynamic::KinematicHypothesis;
use raceway::quasi_dynamic::QuasiDynamicOptions;
use raceway::quasi_dynamic::{QuasiDynamicProblem, QuasiDynamicSolution};
use raceway::traction::LoadSharing;
use raceway::{DofControl, LoadCase, Speeds};
use raceway_case::{Case, read_case};
use std::f64::consts::PI;
use std::path::Path;

fn paper(name: &str) -> Case {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../cases")
        .join(name);
    read_case(&path).expect("the shipped case is valid")
}

/// The case's quasi-dynamic problem at `rpm` and axial load `fx` [N].
fn at(case: &Case, rpm: f64, fx: f64) -> QuasiDynamicProblem {
    let p = case.quasi_dynamic().cloned().expect("a quasi-dynamic case");
    let mut dofs = p.quasi_static().load_case().dofs;
    dofs[0] = DofControl::Load(fx);
    let speeds = Speeds {
        inner: rpm * PI / 30.0,
        ..p.quasi_static().speeds()
    };
    let qs = p
        .quasi_static()
        .clone()
        .with_speeds(speeds)
        .and_then(|q| q.with_load_case(LoadCase { dofs }))
        .expect("valid operating point");
    p.with_quasi_static(qs).expect("valid")
}

/// The problem with its options changed by `change`.
fn with(
    p: QuasiDynamicProblem,
    change: impl FnOnce(&mut QuasiDynamicOptions),
) -> QuasiDynamicProblem {
    let mut options = *p.options();
    change(&mut options);
    p.with_options(options).expect("valid options")
}

fn solve(case: &Case, p: &QuasiDynamicProblem) -> QuasiDynamicSolution {
    let s = p.solve(&case.solver);
    assert!(s.status.converged(), "{:?}", s.status);
    s
}

/// docs/model.md §8.6: the drive power T_i ω_i, with T_i summed from the tangential forces on the
/// ring, equals the dissipation of every interaction plus the power of the ball moments the
/// hypothesis leaves unbalanced (zero under equilibrium), to 1e-6; and no interaction
/// generates energy.
#[test]
fn energy_balance_closes() {
    let case = paper("4pcbb-1234.toml");
    for hypothesis in [
        KinematicHypothesis::PowerMinimisation,
        KinematicHypothesis::Equilibrium,
    ] {
        let p = with(at(&case, 10_000.0, 10_000.0), |o| {
            *o = o.with_hypothesis(hypothesis)
        });
        let s = solve(&case, &p);
        assert!(
            s.energy_balance_error < 1e-6,
            "{hypothesis:?}: {}",
            s.energy_balance_error
        );
        let losses = s.power.total();
        assert!(losses > 0.0);
        if hypothesis == KinematicHypothesis::Equilibrium {
            assert!(
                s.unbalanced_moment_power.abs() < 1e-6 * losses,
                "{}",
                s.unbalanced_moment_power
            );
        }
        // The torque fed to the inner ring is what the losses need.
        assert!(
            (s.friction_torque * p.quasi_static().speeds().inner / s.drive_power - 1.0).abs()
                < 1e-9
        );
        for ball in &s.balls {
            assert!(ball.power.pocket_w >= 0.0 && ball.power.drag_w >= 0.0);
            for c in &ball.contacts {
                assert!(c.traction.viscous_power >= 0.0 && c.traction.asperity_power >= 0.0);
            }
        }
    }
}

/// Heavily loaded and slow (1 000 rpm, 40 kN): traction dominates drag and land friction and
/// the cage runs at the pure-rolling speed (|skidding| below 0.5 %), unlike at 10 000 rpm and
/// 10 kN (above 1 %).
#[test]
fn slow_heavily_loaded_cage_rolls() {
    let case = paper("4pcbb-1234.toml");
    let slow = solve(&case, &at(&case, 1_000.0, 40_000.0));
    assert!(slow.skidding.abs() < 5e-3, "{}", slow.skidding);
    let fast = solve(&case, &at(&case, 10_000.0, 10_000.0));
    assert!(fast.skidding.abs() > 1e-2, "{}", fast.skidding);
}

/// The 4PCBB-13 at 60 000 rpm under pure thrust (the paper's analysis A2, equilibrium
/// hypothesis) against an independent re-implementation of the model with a converged
/// 96 × 96-class traction integral (the values quoted in issue 9 of the project's tracker):
/// ball pitch β = 0.63° at 200 N and skidding −0.5 % at 1 kN. The tolerances (0.05°, 0.1
/// percentage point) are those two-digit values' rounding plus the remaining quadrature error
/// of both codes (≤ 0.5 % in the forces).
#[test]
fn thrust_at_60000_rpm_matches_the_independent_reference() {
    let case = paper("4pcbb-13.toml");
    let eq = |f: f64| {
        let p = with(at(&case, 60_000.0, f), |o| {
            *o = o.with_hypothesis(KinematicHypothesis::Equilibrium)
        });
        solve(&case, &p)
    };
    let light = eq(200.0);
    for b in &light.balls {
        let beta = b.pitch_angle.to_degrees().abs();
        assert!((beta - 0.63).abs() < 0.05, "β = {beta}°");
    }
    let heavy = eq(1_000.0);
    assert!(
        (heavy.skidding - (-0.005)).abs() < 1e-3,
        "skidding {}",
        heavy.skidding
    );
}

/// The paper's Fig. 6: under F_x = 10 kN the 4PCBB-1234 runs on two contacts (1, 3) at
/// 4 000 rpm and gains the third (4) by 10 000 rpm, the centrifugal force pushing the ball
/// into the second outer half.
#[test]
fn third_contact_appears_with_speed() {
    let case = paper("4pcbb-1234.toml");
    let load = |rpm| {
        let s = solve(&case, &at(&case, rpm, 10_000.0));
        s.quasi_static.balls[0]
            .contacts
            .iter()
            .find(|c| c.id == 4)
            .map_or(0.0, |c| c.load)
    };
    assert_eq!(load(4_000.0), 0.0);
    assert!(load(10_000.0) > 50.0);
}

/// Under pure axial load every ball has the same state, so the same kinematics (ω_b exactly,
/// being solved once; forces to round-off of the balls' azimuths: the pocket force, a small
/// balance of contact tractions, to 10⁻¹² of the largest contact load).
#[test]
fn identical_balls_get_identical_kinematics() {
    let case = paper("4pcbb-1234.toml");
    let s = solve(&case, &at(&case, 10_000.0, 10_000.0));
    let first = &s.balls[0];
    let largest_load = s.quasi_static.balls[0]
        .contacts
        .iter()
        .map(|c| c.load)
        .fold(0.0, f64::max);
    for b in &s.balls[1..] {
        assert_eq!(b.omega, first.omega);
        assert!(
            (b.cage_force - first.cage_force).abs() <= 1e-12 * largest_load,
            "{} vs {}",
            b.cage_force,
            first.cage_force
        );
        assert!((b.power.total() - first.power.total()).abs() <= 1e-12 * first.power.total());
    }
    // The pocket forces cancel around the cage: the land carries nothing.
    assert!(s.cage.land_force < 1e-9 * first.cage_force.abs().max(1.0));
}

/// Where traction is nearly linear (Newtonian film, full film, 3 000 rpm so that the
/// gyroscopic moment is small), minimising the power and balancing the moments give the same
/// kinematics: the power gradient is then twice the traction moment (∂(τ|v|)/∂|v| = 2τ), so
/// stationarity under eq. (3) is the moment balance. Cage speed within 0.05 %, pitch within
/// 0.1°, losses within 1 %.
#[test]
fn hypotheses_agree_for_linear_traction() {
    let case = paper("4pcbb-13.toml");
    let run = |hypothesis| {
        let p = at(&case, 3_000.0, 1_000.0);
        let mut lubrication = p.lubrication().clone();
        lubrication.lubricant.shear = ShearModel::Newtonian(Newtonian);
        let qs = p.quasi_static().clone().with_lubrication(lubrication);
        let p = with(p.with_quasi_static(qs).expect("valid"), |o| {
            *o = o.with_hypothesis(hypothesis);
            o.tribology.load_sharing = LoadSharing::FullFilm;
        });
        solve(&case, &p)
    };
    let pm = run(KinematicHypothesis::PowerMinimisation);
    let eq = run(KinematicHypothesis::Equilibrium);
    assert!((pm.cage_speed / eq.cage_speed - 1.0).abs() < 5e-4);
    assert!(
        (pm.balls[0].pitch_angle - eq.balls[0].pitch_angle)
            .abs()
            .to_degrees()
            < 0.1
    );
    assert!((pm.power.total() / eq.power.total() - 1.0).abs() < 1e-2);
}

/// The race-control hypothesis is the foundation issue's model: its quasi-static state is the
/// quasi-static solution, exactly.
#[test]
fn race_control_reproduces_the_quasi_static_solution() {
    let case = paper("4pcbb-1234.toml");
    let p = with(at(&case, 10_000.0, 10_000.0), |o| {
        *o = o.with_hypothesis(KinematicHypothesis::RaceControl)
    });
    let s = solve(&case, &p);
    let qs = p.quasi_static().solve(&case.solver);
    for (a, b) in s.quasi_static.balls.iter().zip(&qs.balls) {
        for (c, d) in a.contacts.iter().zip(&b.contacts) {
            assert_eq!(c.load, d.load);
            assert_eq!(c.contact_angle, d.contact_angle);
        }
    }
    assert_eq!(s.cage_speed, qs.cage_speed);
    assert_eq!(s.skidding, 0.0);
}

/// A coupling that cannot converge in its iterations says so, with its last change.
#[test]
fn unconverged_coupling_is_reported() {
    // Under a combined load (10 kN axial, 2 kN radial) the pocket and transverse traction
    // forces move the geometry: the equilibrium coupling needs three iterations.
    let case = paper("4pcbb-1234.toml");
    let base = at(&case, 10_000.0, 10_000.0);
    let mut dofs = base.quasi_static().load_case().dofs;
    dofs[1] = DofControl::Load(2_000.0);
    let qs = base
        .quasi_static()
        .clone()
        .with_load_case(LoadCase { dofs })
        .expect("valid load");
    let p = with(base.with_quasi_static(qs).expect("valid"), |o| {
        *o = o.with_hypothesis(KinematicHypothesis::Equilibrium);
        o.max_coupling_iterations = 1
    });
    let s = p.solve(&case.solver);
    assert!(!s.status.converged());
    assert_eq!(s.status.reason, Termination::MaxIterations);
    assert!(
        s.status.residual > p.options().coupling_tolerance && s.status.residual.is_finite(),
        "{:?}",
        s.status
    );
    assert!(s.status.message.contains("did not converge"));
}

/// A quasi-dynamic case needs a cage and a lubricant; a cage under the quasi-static analysis
/// is noted as unused (switching the analysis is one key, issue 12).
#[test]
fn quasi_dynamic_input_is_checked() {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/4pcbb-1234.toml"),
    )
    .expect("readable");
    let without_cage = text.split("[cage]").next().expect("head").to_string();
    let e = raceway_case::parse_case(&without_cage, "c.toml", None)
        .expect_err("needs a cage")
        .to_string();
    assert!(e.contains("cage"), "{e}");
    let quasi_static = text.replace(
        "analysis = \"quasi-dynamic\"",
        "analysis = \"quasi-static\"",
    );
    let case =
        raceway_case::parse_case(&quasi_static, "c.toml", None).expect("a note, not an error");
    assert!(case.quasi_dynamic().is_none());
    assert!(
        case.notes.iter().any(|n| n.contains("[cage] is not used")),
        "{:?}",
        case.notes
    );
    let bad = text.replace("pocket_friction = 0.05", "pocket_friction = 1.5");
    let e = raceway_case::parse_case(&bad, "c.toml", None)
        .expect_err("bad friction")
        .to_string();
    assert!(
        e.contains("cage.pocket_friction") && e.contains("1.5"),
        "{e}"
    );
    let no_land = text.replace("land_width_mm = 6.0", "");
    let e = raceway_case::parse_case(&no_land, "c.toml", None)
        .expect_err("land width")
        .to_string();
    assert!(e.contains("cage.land_width_mm"), "{e}");
}

/// The cage's land is checked against the rings (4PCBB-1234: inner land 137.6 mm, outer land
/// 160.4 mm, d_m = 149 mm, D = 19.05 mm): a negative or oversized land clearance, a land outside
/// the rings or on the wrong side of the pitch circle, a pocket clearance of half the ball or
/// more are errors naming the key; the shipped values and an outer-ring guidance inside the
/// outer land are accepted.
#[test]
fn cage_geometry_is_checked_against_the_rings() {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/4pcbb-1234.toml"),
    )
    .expect("readable");
    let bad = [
        (
            "land_clearance_um = 300.0",
            "land_clearance_um = -300.0",
            "cage.land_clearance_um",
            "allowed (0, 13760) µm",
        ),
        (
            "land_clearance_um = 300.0",
            "land_clearance_um = 0.0",
            "cage.land_clearance_um",
            "allowed (0",
        ),
        (
            "land_clearance_um = 300.0",
            "land_clearance_um = 20000.0",
            "cage.land_clearance_um",
            "below 10 %",
        ),
        // A bore on the inner land that reaches past the pitch circle... and beyond the outer land.
        (
            "land_diameter_mm = 137.6 ",
            "land_diameter_mm = 150.0 ",
            "cage.land_diameter_mm",
            "allowed [137.6, 149] mm",
        ),
        (
            "land_diameter_mm = 137.6 ",
            "land_diameter_mm = 120.0 ",
            "cage.land_diameter_mm",
            "inner ring's land",
        ),
        (
            "guidance = \"inner-ring\"",
            "guidance = \"outer-ring\"",
            "cage.land_diameter_mm",
            "allowed [149, 160.4] mm",
        ),
        (
            "pocket_clearance_mm = 0.3 ",
            "pocket_clearance_mm = 9.6 ",
            "cage.pocket_clearance_mm",
            "9.6",
        ),
    ];
    for (from, to, key, detail) in bad {
        assert!(text.contains(from), "{from}");
        let e = raceway_case::parse_case(&text.replace(from, to), "c.toml", None)
            .expect_err(to)
            .to_string();
        assert!(e.contains(key) && e.contains(detail), "{to}: {e}");
        assert!(e.starts_with("c.toml:"), "{to}: the line is given: {e}");
    }
    raceway_case::parse_case(&text, "c.toml", None).expect("the shipped cage");
    let outer = text
        .replace("guidance = \"inner-ring\"", "guidance = \"outer-ring\"")
        .replace("land_diameter_mm = 137.6 ", "land_diameter_mm = 160.4 ");
    raceway_case::parse_case(&outer, "c.toml", None).expect("a cage in the outer land");
}

/// A failed quasi-dynamic analysis on a converged quasi-static state reports the analysis's
/// termination (not "converged") and a coupling change that is absent (null), not infinite,
/// when no coupling iteration completed.
#[test]
fn a_failed_analysis_reports_its_own_termination() {
    let case =
        raceway_case::parse_case(raceway_case::PAPER_CASE_13, "13.toml", None).expect("valid");
    let raceway::AnalysisSolution::QuasiDynamic(mut s) = case.solve() else {
        panic!("a quasi-dynamic case")
    };
    assert!(s.quasi_static.status.converged());
    s.status = raceway::Outcome::failed(
        raceway::Termination::CageNotConverged,
        3,
        f64::INFINITY,
        1e-5,
        "the cage speed could not be solved",
    );
    let r = raceway_case::report::Report::quasi_dynamic(&case, &s);
    assert!(!r.converged);
    assert_eq!(r.termination, raceway::Termination::CageNotConverged);
    let k = r.kinematics.as_ref().expect("kinematics");
    assert_eq!(k.coupling_change, None);
    let json = serde_json::to_value(&r).expect("json");
    assert_eq!(json["termination"], "cage-not-converged");
    assert!(json["kinematics"]["coupling_change"].is_null());
}

/// The first pass of a cold solve (docs/model.md §8.5: split 6 × 4 under equilibrium, 12 × 10
/// under power minimisation) only supplies the start: the result equals the single-pass solve
/// with the case's own rule to the coupling tolerance (10⁻⁴ of the loads and of ω_c; the two
/// converge on the same state from different sides, so the cage speed and the losses agree to
/// that order), on the two paper bearings.
#[test]
fn first_pass_does_not_change_the_result() {
    let cases = [
        ("4pcbb-13.toml", 60_000.0, 1_000.0),
        ("4pcbb-1234.toml", 10_000.0, 10_000.0),
    ];
    for (name, rpm, fx) in cases {
        let case = paper(name);
        for hypothesis in [
            KinematicHypothesis::Equilibrium,
            KinematicHypothesis::PowerMinimisation,
        ] {
            let p = with(at(&case, rpm, fx), |o| *o = o.with_hypothesis(hypothesis));
            let two = solve(&case, &p);
            let one = p.solve_single_pass(&case.solver);
            assert!(
                one.status.converged(),
                "{name} {hypothesis}: {:?}",
                one.status
            );
            let close = |a: f64, b: f64, tol: f64| (a - b).abs() <= tol * b.abs();
            assert!(
                close(two.cage_speed, one.cage_speed, 1e-4),
                "{name} {hypothesis}: ω_c {} vs {}",
                two.cage_speed,
                one.cage_speed
            );
            assert!(
                close(two.power.total(), one.power.total(), 1e-3),
                "{name} {hypothesis}: P {} vs {}",
                two.power.total(),
                one.power.total()
            );
            for (a, b) in two.balls.iter().zip(&one.balls) {
                assert!(
                    (a.pitch_angle - b.pitch_angle).abs()
                        <= 1e-3_f64.to_radians().max(1e-3 * b.pitch_angle.abs()),
                    "{name} {hypothesis}: β {} vs {}",
                    a.pitch_angle,
                    b.pitch_angle
                );
            }
        }
    }
}

/// A converged state is a coupled one, checked from the reported quantities: on the final
/// quasi-static geometry every ball was held by the in-plane tangential forces its own
/// kinematics produce, and by the centrifugal force at the cage speed it reports. For each
/// loaded contact the friction the quasi-static equilibrium carried, f along t = e_t × n,
/// i.e. (−f n_r, f n_x) on the ball, equals the in-plane part (axial, radial) of the contact's
/// traction force F_L + F_A from the kinematics; and the ball's centrifugal force is
/// m (d_m/2) ω_c². Tolerances: the coupling tolerance (10⁻⁴ of the largest contact load, and
/// of the cage speed) doubled, for the last relaxed step. Pure thrust at 6 000 and 20 000 rpm
/// under both hypotheses, and a combined load (F_y = 2 kN, 10 000 rpm, where the race-control
/// orbital speeds differ from ball to ball) under equilibrium. Under power minimisation at speed the
/// balls leave the gyroscopic moment unbalanced and produce almost no in-plane traction, while
/// the race-control geometry the coupling starts from carries Jones's gyroscopic friction
/// (36 N on a controlling contact of 909 N at 6 000 rpm): a state accepted on that geometry
/// fails this test (the defect it was written for).
#[test]
fn the_coupled_geometry_carries_the_loading_of_its_kinematics() {
    let case = paper("4pcbb-1234.toml");
    for hypothesis in [
        KinematicHypothesis::PowerMinimisation,
        KinematicHypothesis::Equilibrium,
    ] {
        for (rpm, radial) in [(6_000.0, 0.0), (20_000.0, 0.0), (10_000.0, 2_000.0)] {
            if radial > 0.0 && hypothesis == KinematicHypothesis::PowerMinimisation {
                continue; // the combined load under power minimisation takes ~7 s
            }
            let mut p = with(at(&case, rpm, 10_000.0), |o| {
                *o = o.with_hypothesis(hypothesis)
            });
            if radial > 0.0 {
                let mut dofs = p.quasi_static().load_case().dofs;
                dofs[1] = DofControl::Load(radial);
                let qs = p
                    .quasi_static()
                    .clone()
                    .with_load_case(LoadCase { dofs })
                    .expect("valid load");
                p = p.with_quasi_static(qs).expect("valid");
            }
            let s = solve(&case, &p);
            let bearing = p.quasi_static().bearing();
            let largest = s
                .quasi_static
                .balls
                .iter()
                .flat_map(|b| b.contacts.iter().map(|c| c.load))
                .fold(0.0, f64::max);
            let mut compared = 0;
            for (qs_ball, ball) in s.quasi_static.balls.iter().zip(&s.balls) {
                assert_eq!(qs_ball.index, ball.index);
                let centrifugal =
                    bearing.ball_mass() * bearing.pitch_diameter() / 2.0 * s.cage_speed.powi(2);
                assert!(
                    (qs_ball.centrifugal_force / centrifugal - 1.0).abs() < 2e-4,
                    "{hypothesis:?} {rpm} rpm ball {}: centrifugal {} N against m r ω_c² = {centrifugal} N",
                    ball.index,
                    qs_ball.centrifugal_force
                );
                for c in qs_ball
                    .contacts
                    .iter()
                    .filter(|c| c.load > 0.0 && !c.resting)
                {
                    let [n_x, n_r] = c.normal;
                    let held = [-c.gyroscopic_friction * n_r, c.gyroscopic_friction * n_x];
                    let produced =
                        ball.contacts
                            .iter()
                            .find(|k| k.id == c.id)
                            .map_or([0.0, 0.0], |k| {
                                let f = k.traction.force();
                                [f.x, f.y]
                            });
                    for axis in 0..2 {
                        assert!(
                            (held[axis] - produced[axis]).abs() <= 2e-4 * largest,
                            "{hypothesis:?} {rpm} rpm ball {} contact {}: the geometry was solved with {:?} N, the kinematics produce {:?} N",
                            ball.index,
                            c.id,
                            held,
                            produced
                        );
                    }
                    compared += 1;
                }
            }
            assert!(compared >= 40, "{compared} contacts compared");
        }
    }
}

/// The state of `case` at `rpm` (F_x = 10 kN) continued from `start` in speed steps of at most
/// 20 % (a sweep's continuation: a neighbour more than 25 % away is solved cold).
fn continued_to(
    case: &Case,
    start: QuasiDynamicSolution,
    from: f64,
    rpm: f64,
) -> QuasiDynamicSolution {
    let steps = ((rpm / from).ln() / 1.2f64.ln()).ceil().max(1.0) as i32;
    let mut state = start;
    for k in 1..=steps {
        let n = from * (rpm / from).powf(f64::from(k) / f64::from(steps));
        state = at(case, n, 10_000.0).solve_from(&case.solver, &state);
        assert!(state.status.converged(), "{n} rpm: {:?}", state.status);
    }
    state
}

/// docs/model.md §8.4–8.5: a point solved alone ends in the family of states a sweep continues
/// to. The 4PCBB-1234 (F_x = 10 kN, power minimisation) continued from 1 000 rpm has 110.52 W at
/// 2 000 rpm (β 40.73°), and solved cold the same state; continued from 1 500 rpm it has
/// 92.414 W at 1 700 rpm (β 41.0°), solved cold 92.414 W (β 41.7°) (measured 2026-12-25 with
/// the default split 24 × 20, both continuations searched with 12 × 10 first). Before, with the
/// 12 × 10 rule, the cold solve at 1 700 rpm first ended on a state of 121.0 W on whose own
/// geometry a ball minimum of lower power exists, and the search on the final geometry had to
/// leave it (a state is accepted only where that search finds none). Tolerance: 5 % of the
/// power and 3° of ball 0's β — the two families (β ≈ 40° and 28°) are 20–30 % apart in power
/// and 12° in β, while within a family the cold and the continued solves can end on
/// near-degenerate states (at 1 700 rpm 2·10⁻⁶ apart in power and 0.65° in β: the cage speed
/// and the friction torque do not tell them).
#[test]
fn a_point_solved_alone_ends_on_the_continued_state() {
    let case = paper("4pcbb-1234.toml");
    for (from, rpm) in [(1_000.0, 2_000.0), (1_500.0, 1_700.0)] {
        let start = solve(&case, &at(&case, from, 10_000.0));
        let continued = continued_to(&case, start, from, rpm);
        let cold = solve(&case, &at(&case, rpm, 10_000.0));
        let (pc, pa) = (continued.power.total(), cold.power.total());
        assert!(
            (pa / pc - 1.0).abs() < 0.05,
            "{rpm} rpm: power {pa} W alone, {pc} W continued"
        );
        let beta = |s: &QuasiDynamicSolution| s.balls[0].pitch_angle.to_degrees();
        assert!(
            (beta(&cold) - beta(&continued)).abs() < 3.0,
            "{rpm} rpm: β {} ° alone, {} ° continued",
            beta(&cold),
            beta(&continued)
        );
    }
}

/// Issue 9: a state moves with the quadrature by no more than the contact criterion (0.2 % in
/// power, 0.5 % in forces and torques). Points of both paper grids under both hypotheses, solved
/// with the hypothesis' default rule and continued from that state (single pass, without a
/// search) with a rule 2× finer in each direction (split 48 × 40 after power minimisation's 24 × 20, 24 × 20 after equilibrium's
/// 12 × 10; on the hard contacts 24 × 20 is within 4·10⁻⁶ of 72 × 60 in power, measured): cage
/// speed within 10⁻³, total power within 0.2 %, friction torque within 0.5 %, ball 0's β within
/// 0.1°. (This is how a state moves with the rule, not which state a cold solve picks where
/// there are several: that may change with the rule, docs/model.md §8.4.) Measured
/// (2026-12-25): under equilibrium at most 1.1·10⁻⁴ in power and 0.002° in β; under power
/// minimisation at most 0.08 % in power, 0.07 % in friction torque, 10⁻⁴ in cage speed and
/// 0.02° in β (A2 at 3 500 N). With the 12 × 10 rule power minimisation moved that point by
/// 0.50 % in power and 0.12° in β (its minimum is placed by the derivative integrals, which
/// converge more slowly than the values): hence its default of 24 × 20.
#[test]
fn reported_quantities_do_not_depend_on_the_rule() {
    use raceway::traction::Quadrature;
    for (file, rpm, fx) in [
        ("4pcbb-13.toml", 60_000.0, 250.0),
        ("4pcbb-13.toml", 60_000.0, 1_000.0),
        ("4pcbb-13.toml", 60_000.0, 3_500.0),
        ("4pcbb-13.toml", 60_000.0, 6_000.0),
        ("4pcbb-1234.toml", 1_000.0, 10_000.0),
        ("4pcbb-1234.toml", 10_000.0, 10_000.0),
        ("4pcbb-1234.toml", 20_000.0, 10_000.0),
    ] {
        for hypothesis in [
            KinematicHypothesis::PowerMinimisation,
            KinematicHypothesis::Equilibrium,
        ] {
            let case = paper(file);
            let p = with(at(&case, rpm, fx), |o| *o = o.with_hypothesis(hypothesis));
            let coarse = solve(&case, &p);
            let finer = match hypothesis {
                KinematicHypothesis::PowerMinimisation => Quadrature::split(48, 40),
                _ => Quadrature::split(24, 20),
            };
            assert_eq!(
                p.options().tribology.quadrature.transverse * 2,
                finer.transverse
            );
            let fine = with(p, |o| o.tribology.quadrature = finer)
                .continue_single_pass(&case.solver, &coarse);
            assert!(fine.status.converged(), "{:?}", fine.status);
            let (power, beta) = (2e-3, 0.1);
            let what = format!("{file} {rpm} rpm {fx} N {hypothesis:?}");
            let relative = |a: f64, b: f64| (a / b - 1.0).abs();
            assert!(
                relative(coarse.cage_speed, fine.cage_speed) < 1e-3,
                "{what}: ω_c {} against {}",
                coarse.cage_speed,
                fine.cage_speed
            );
            assert!(
                relative(coarse.power.total(), fine.power.total()) < power,
                "{what}: power {} against {} W",
                coarse.power.total(),
                fine.power.total()
            );
            assert!(
                relative(coarse.friction_torque, fine.friction_torque) < 5e-3,
                "{what}: friction torque {} against {} N m",
                coarse.friction_torque,
                fine.friction_torque
            );
            let pitch = |s: &QuasiDynamicSolution| s.balls[0].pitch_angle.to_degrees();
            assert!(
                (pitch(&coarse) - pitch(&fine)).abs() < beta,
                "{what}: β {}° against {}°",
                pitch(&coarse),
                pitch(&fine)
            );
        }
    }
}
