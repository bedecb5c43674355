//! Regression cases of the quasi-dynamic solve (cases/regression/, built from the geometry of
//! published test bearings and typical values for the rest, stated in each file): the failures
//! the old cage solve and power minimisation showed, and what must hold instead.

use raceway::quasi_dynamic::QuasiDynamicSolution;
use raceway_case::Case;
use raceway_case::sweep::SweepCase;
use std::path::Path;

/// The regression case `file` with `values` set.
fn case(file: &str, values: &[(&str, f64)]) -> Case {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../cases/regression")
        .join(file);
    SweepCase::read(&path)
        .expect("readable")
        .case_with(values)
        .expect("valid case")
}

/// `p` solved under the equilibrium hypothesis instead of its own, which must converge.
fn under_equilibrium(
    p: &raceway::quasi_dynamic::QuasiDynamicProblem,
    case: &Case,
) -> QuasiDynamicSolution {
    let options = p
        .options()
        .with_hypothesis(raceway::quasi_dynamic::KinematicHypothesis::Equilibrium);
    let eq = p
        .clone()
        .with_options(options)
        .expect("valid")
        .solve(&case.solver);
    assert!(eq.status.converged(), "{:?}", eq.status);
    eq
}

/// Solves the regression case `file` under power minimisation, asserts that it fails the cage
/// balance with a message containing each of `words`, and returns that failed solution and the
/// equilibrium one (asserted converged).
fn fails_the_cage_balance_saying(
    file: &str,
    words: &[&str],
) -> (QuasiDynamicSolution, QuasiDynamicSolution) {
    let case = case(file, &[]);
    let p = case.quasi_dynamic().cloned().expect("quasi-dynamic");
    let s = p.solve(&case.solver);
    assert!(!s.status.converged());
    assert_eq!(s.status.reason, raceway::Termination::CageNotConverged);
    for w in words {
        assert!(s.status.message.contains(w), "{}", s.status.message);
    }
    let eq = under_equilibrium(&p, &case);
    (s, eq)
}

fn solve(file: &str, values: &[(&str, f64)]) -> QuasiDynamicSolution {
    let case = case(file, values);
    let p = case.quasi_dynamic().cloned().expect("quasi-dynamic");
    p.solve(&case.solver)
}

/// The 120-mm angular-contact bearing under 22 240 N thrust at 5 000 rpm (outer-land cage,
/// power minimisation). The old solve stopped on a jump of the cage torque and reported −35 N
/// on every pocket, a friction torque of −13.8 N m and a drive power of −7 200 W as converged.
/// Under pure thrust the pockets carry only what the land and the drag need (≪ 1 N here: the
/// land's Petroff torque over Z pitch radii), the rings must drive the bearing (drive power
/// > 0) and the cage runs within a few per cent of its balls' rolling speed.
#[test]
fn thrust_loaded_120_mm_bearing_balances_its_cage() {
    let s = solve("acbb-120mm-thrust.toml", &[]);
    assert!(s.status.converged(), "{:?}", s.status);
    for b in &s.balls {
        assert!(b.cage_force.abs() < 1.0, "pocket force {} N", b.cage_force);
    }
    assert!(s.drive_power > 0.0 && s.friction_torque > 0.0);
    assert!(s.cage_slip.abs() < 0.02, "cage slip {}", s.cage_slip);
    assert!(s.cage.torque_residual_relative <= 1e-6);
}

/// Harris' 209 under 4 450 N radial (ball-guided cage, power minimisation): at 1 000, 4 000,
/// 7 000 and 10 000 rpm (the old solve failed at three of four) the cage runs at the epicyclic
/// speed of its loaded balls within 0.5 % (the loaded zone's traction dominates the unloaded
/// balls' drag and the pocket friction).
#[test]
fn radially_loaded_209_runs_near_rolling() {
    for rpm in [1_000.0, 4_000.0, 7_000.0, 10_000.0] {
        let s = solve(
            "harris-209-radial.toml",
            &[("operating.inner_speed_rpm", rpm)],
        );
        assert!(s.status.converged(), "{rpm} rpm: {:?}", s.status);
        let ratio = s.cage_speed / s.pure_rolling_cage_speed;
        assert!(
            (ratio - 1.0).abs() < 5e-3,
            "{rpm} rpm: ω_c/ω_c,rc = {ratio}"
        );
    }
}

/// A light combined load on a ball-guided cage with balls on both pocket walls
/// (cases/regression/dgbb-random-ball-guided-light-load.toml, seed 12 bearing 2 of the random
/// study). On the first pass's final geometry a state of lower power exists whose own coupling
/// fails (two balls change wall within 10⁻⁸ rad/s of its cage root); the state left must then
/// stand, so that the point converges (with the floating balls' solver of 2026-12-25 and
/// without that fallback it failed, "the cage torque balance did not converge"). The values are
/// those of the solver before 2026-12-25, a different path (23.33 W, 0.02944 N m,
/// ω_c/ω_i = 0.44341); the states the two paths end on coexist (docs/model.md §8.4) and differ by
/// 0.07 % in power and 0.3 % in friction torque, so 0.5 % and 1 % (0.01 % in cage speed). Since
/// floats from cold starts wait for the other wall (docs/model.md §8.2, 2026-12-25) the point
/// ends on that earlier state again (23.330 W, 0.029440 N m, 0.443412), with no switch left in
/// its report.
#[test]
fn a_ball_guided_cage_with_balls_on_both_walls_converges() {
    let s = solve("dgbb-random-ball-guided-light-load.toml", &[]);
    assert!(s.status.converged(), "{:?}", s.status);
    assert!(s.energy_balance_error < 1e-6, "{}", s.energy_balance_error);
    // 7 552.4 rpm on the inner ring.
    let ratio = s.cage_speed / (7552.4 * std::f64::consts::PI / 30.0);
    assert!((ratio / 0.44341 - 1.0).abs() < 1e-4, "ω_c/ω_i = {ratio}");
    let power = s.power.total();
    assert!((power / 23.33 - 1.0).abs() < 5e-3, "{power} W");
    assert!(
        (s.friction_torque / 0.02944 - 1.0).abs() < 1e-2,
        "{} N m",
        s.friction_torque
    );
}

/// Coexisting coupled states (cases/regression/dgbb-random-coexisting-states.toml, seed 13
/// bearing 9 of the random study). With the default budget it converges on a state that is the
/// power minimum on its own geometry after leaving coupled states of 53.8 and 53.9 W (until
/// 2026-12-25 every state it reached was left, 55.2, 53.8, 53.9 and 53.8 W, and the budget ran
/// out: a failure, max-iterations). With a budget of one switch the budget runs out, and the
/// coupled state of least power left is reported, flagged: every balance holds on it (the
/// energy balance recomputed from the ring torques and the dissipations, 10⁻⁶; the cage torque,
/// 10⁻⁶), its diagnostic names the lower uncoupled state and the coupled states left, and its
/// power is the least of those listed (to the 5 digits printed: 10⁻⁴; the report's loss and the
/// solver's state power differ by 10⁻⁵ of it).
#[test]
fn coexisting_coupled_states_report_the_least_power_one() {
    let s = solve("dgbb-random-coexisting-states.toml", &[]);
    assert!(s.status.converged(), "{:?}", s.status);
    assert!(
        s.quasi_static
            .diagnostics
            .iter()
            .any(|d| d.contains("other coupled states exist")),
        "{:?}",
        s.quasi_static.diagnostics
    );
    let case = case("dgbb-random-coexisting-states.toml", &[]);
    let p = case.quasi_dynamic().cloned().expect("quasi-dynamic");
    let mut options = *p.options();
    options.max_state_switches = 1;
    let s = p.with_options(options).expect("valid").solve(&case.solver);
    assert!(s.status.converged(), "{:?}", s.status);
    assert!(s.energy_balance_error < 1e-6, "{}", s.energy_balance_error);
    assert!(s.cage.torque_residual_relative <= 1e-6);
    let note = s
        .quasi_static
        .diagnostics
        .iter()
        .find(|d| d.contains("not the least-power state on its geometry"))
        .expect("the flag of a state left for a lower one");
    let listed = |text: &str, from: &str, to: &str| -> Vec<f64> {
        let start = text.find(from).expect(from) + from.len();
        let end = start + text[start..].find(to).expect(to);
        text[start..end]
            .split(", ")
            .map(|v| v.trim().parse::<f64>().expect("a power"))
            .collect()
    };
    let left = listed(note, "the coupled states [W] ", " were each left");
    let lower = listed(note, "a state of lower power was found (", " W against")[0];
    let power = s.power.total();
    let least = left.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(left.len() >= 2, "{note}");
    assert!(
        (power / least - 1.0).abs() < 1e-4,
        "{power} W against {left:?}"
    );
    assert!(lower < power, "{lower} W below {power} W");
}

/// Issue 9's target of a land-guided cage under light thrust at very high speed: the 35-mm
/// TP-2275 bearing (667 N, d_m = 46.5 mm) with an inner-land cage at 72 000 rpm, 3.3·10⁶ d_m·n,
/// converges under power minimisation with every balance, near rolling: measured against the
/// rolling of its own balls the cage slips 0.5 % and it runs within 1 % of the race-control
/// cage speed (0.487 against 0.482 ω_i); asserted below 2 % each, far from the high-slip
/// branches (20–70 %) that the same bearing reaches at 28 000 rpm or with an outer land.
#[test]
fn inner_land_guided_35_mm_bearing_converges_at_3_million_dmn() {
    let s = solve(
        "acbb-35mm-tp2275-inner-land.toml",
        &[("operating.inner_speed_rpm", 72_000.0)],
    );
    assert!(s.status.converged(), "{:?}", s.status);
    assert!(s.cage_slip.abs() < 0.02, "cage slip {}", s.cage_slip);
    assert!(s.skidding.abs() < 0.02, "skidding {}", s.skidding);
    assert!(s.cage.torque_residual_relative <= 1e-6);
    assert!(s.energy_balance_error < 1e-5, "{}", s.energy_balance_error);
}

/// KNOWN FAILURE (docs/model.md §8, open): the 35-mm NASA TP-2275 bearing at 667 N with a
/// land-guided cage. Inner land: converges at 28 000–72 000 rpm but at 28 000 rpm with the cage
/// at 0.65 ω_i against 0.44 for pure rolling (a high-loss branch; 0.49 against 0.48 at
/// 72 000 rpm); outer land: converges at 28 000 and 50 000 rpm with the cage braked to 0.35 and
/// 0.23 ω_i (the balls float while the land brakes the cage), and at 72 000 rpm, from the sliding
/// state of the first geometry's torque jump, with the 12 × 10 rule on a branch braked to
/// 0.18 ω_i (cage slip −9 %, skidding 63 %), with the default 24 × 20 not at all (the coupling
/// alternates between 0.17 and 0.18 ω_i; docs/model.md §8.4).
#[test]
#[ignore = "known failure: branch selection of land-guided cages at 2 million d_m·n (docs/model.md §8)"]
fn land_guided_35_mm_bearing_runs_near_rolling() {
    for file in [
        "acbb-35mm-tp2275-outer-land.toml",
        "acbb-35mm-tp2275-inner-land.toml",
    ] {
        for rpm in [28_000.0, 72_000.0] {
            let s = solve(file, &[("operating.inner_speed_rpm", rpm)]);
            assert!(s.status.converged(), "{file} {rpm}: {:?}", s.status);
            assert!(s.cage_slip.abs() < 0.05, "{file} {rpm}: {}", s.cage_slip);
        }
    }
}

/// A converged state far from rolling (cases/regression/4pcbb-random-outer-land.toml: the power
/// minimisation ends with the cage at a few per cent of the ring speed) is never reported
/// silently: with |cage slip| above 20 % its report carries the high-slip note, and under
/// equilibrium the same bearing runs close to rolling (|cage slip| < 5 %) without the note.
#[test]
fn a_high_slip_state_is_flagged() {
    use raceway_case::report::{HIGH_CAGE_SLIP, Report};
    let case = case("4pcbb-random-outer-land.toml", &[]);
    let p = case.quasi_dynamic().cloned().expect("quasi-dynamic");
    let note = |r: &Report| r.diagnostics.iter().any(|d| d.contains("high-slip state"));
    let s = p.solve(&case.solver);
    let report = Report::quasi_dynamic(&case, &s);
    if s.status.converged()
        && (s.cage_slip.abs() > HIGH_CAGE_SLIP || s.skidding.abs() > HIGH_CAGE_SLIP)
    {
        assert!(note(&report), "{:?}", report.diagnostics);
    } else {
        assert!(!note(&report));
    }
    let eq = under_equilibrium(&p, &case);
    assert!(eq.cage_slip.abs() < 0.05, "cage slip {}", eq.cage_slip);
    assert!(!note(&Report::quasi_dynamic(&case, &eq)));
}

/// A light thrust with an outer-land cage (cases/regression/dgbb-random-outer-land-light-thrust.toml):
/// the balls float from rolling down to ≈ 0.38 of it, the land brakes the cage, and the root
/// lies where the balls reach their front walls. The old search overshot it in one free step
/// and failed on a ball without a valid state. Checked from the reported quantities: every
/// ball on its front wall pushing the cage, the pocket torques Σ F_j d_m/2 equal to the land's
/// friction torque F_land d_land/2 within 10⁻³ (the torque balance, eq. 14, from the report's
/// forces with the nominal arms: the balls' centres sit 10 µm = 6·10⁻⁴ d_m/2 outside the
/// pitch circle and the pocket friction adds its moment, both inside the solver's balance,
/// which `torque_residual_relative` checks to 10⁻⁶), the drive power positive, and the
/// high-slip note on the report (skidding > 20 %); equilibrium converges without the note.
#[test]
fn a_braked_floating_cage_balances_where_its_balls_reach_the_walls() {
    use raceway::quasi_dynamic::PocketRegime;
    use raceway_case::report::{HIGH_CAGE_SLIP, Report};
    let case = case("dgbb-random-outer-land-light-thrust.toml", &[]);
    let p = case.quasi_dynamic().cloned().expect("quasi-dynamic");
    let s = p.solve(&case.solver);
    assert!(s.status.converged(), "{:?}", s.status);
    let pitch_radius = 33.175e-3 / 2.0;
    let land_radius = 36.304e-3 / 2.0;
    let mut pockets = 0.0;
    for b in &s.balls {
        assert_eq!(b.pocket, PocketRegime::Wall(1.0), "ball {}", b.index);
        assert!(b.cage_force > 0.0);
        pockets += b.cage_force * pitch_radius;
    }
    let land = s.cage.friction_force * land_radius;
    assert!(land > 0.0);
    assert!(
        (pockets - land).abs() <= 1e-3 * land,
        "pockets {pockets} N m, land {land} N m"
    );
    assert!(s.cage.torque_residual_relative <= 1e-6);
    assert!(s.drive_power > 0.0);
    assert!(s.skidding > HIGH_CAGE_SLIP, "skidding {}", s.skidding);
    let note = |r: &Report| r.diagnostics.iter().any(|d| d.contains("high-slip state"));
    assert!(note(&Report::quasi_dynamic(&case, &s)));
    let eq = under_equilibrium(&p, &case);
    assert!(eq.skidding.abs() < 0.05, "skidding {}", eq.skidding);
    assert!(!note(&Report::quasi_dynamic(&case, &eq)));
}

/// A cage whose balls all float (cases/regression/dgbb-random-inner-land-floating.toml): under
/// power minimisation no pocket force acts at any cage speed tried, the inner land's drag alone
/// drives the cage towards the inner ring's speed, and no steady state exists. The point fails
/// (never a result) and the message says why; equilibrium converges.
#[test]
fn a_cage_no_ball_drives_has_no_power_minimisation_state() {
    fails_the_cage_balance_saying(
        "dgbb-random-inner-land-floating.toml",
        &["every ball floats in its pocket"],
    );
}

/// A cage braked along floating balls (cases/regression/dgbb-random-outer-land-braked-cage.toml):
/// the first geometry balances at 0.443 ω_i with five balls on their front walls; on the next
/// every ball floats there, the outer land's drag alone brakes the cage, the search follows the
/// floating balls down to 0.14 % of ω_i, and on the geometry of that state one ball's power
/// minimisation does not converge.
/// The point fails (never a result), and the message names the class: the state the coupling
/// came from was carried by floating balls (until 2026-12-25 it only named the ball that did not
/// converge). Equilibrium converges with a small cage slip.
#[test]
fn a_cage_braked_along_floating_balls_fails_and_says_why() {
    let (s, eq) = fails_the_cage_balance_saying(
        "dgbb-random-outer-land-braked-cage.toml",
        &[
            "in the state of the previous geometry",
            "a sliding state, on the side of its longer share",
            "every ball floated in its pocket",
        ],
    );
    // Named once, whichever search met the floating balls.
    let m = &s.status.message;
    assert_eq!(
        m.matches("floats in its pocket").count() + m.matches("floated in its pocket").count(),
        1,
        "{m}"
    );
    assert!(eq.cage_slip.abs() < 0.05, "cage slip {}", eq.cage_slip);
}

/// A light-load skidding cage (cases/regression/dgbb-random-outer-land-light-load.toml): on the
/// fed-back geometry power minimisation balances the cage at no speed, its balls floating from
/// about 0.5 to 270 rad/s and braking it on their back walls above. The search ends at the
/// lowest cage speed on a state in which not every ball floats; the message still names the
/// class, with the range of cage speeds where the search met it (until 2026-12-25 it gave only
/// the torque at the end of the range). Equilibrium converges on a skidding cage.
#[test]
fn a_light_load_cage_without_a_balance_names_where_its_balls_float() {
    let (s, eq) = fails_the_cage_balance_saying(
        "dgbb-random-outer-land-light-load.toml",
        &[
            "the cage torque balance has no root",
            "of the cage speeds the search tried",
            "every ball floated in its pocket",
        ],
    );
    // Its first geometry's state had every ball on its front wall: nothing is said of it.
    assert!(
        !s.status.message.contains("previous geometry"),
        "{}",
        s.status.message
    );
    // The balls' centrifugal force (≈ 470 N each) dwarfs the thrust share (≈ 24 N per ball):
    // the cage lags their rolling markedly (18.8 % measured), though not by half.
    assert!(
        eq.cage_slip > 0.05 && eq.cage_slip < 0.5,
        "cage slip {}",
        eq.cage_slip
    );
}

/// A cage chattering across a jump of its torque, the Filippov sliding state of docs/model.md
/// §8.4, isolated on the first geometry: the 35-mm TP-2275 bearing with an outer-land cage at
/// 72 000 rpm, whose cage torque on the race-control geometry jumps across zero near
/// 0.39 ω_i (docs/validation.md §6: ≈ +1.1 N m with the balls on their front walls below,
/// ≈ −0.03 N m above), solved on that geometry alone (`solve_uncoupled`: the coupled iteration
/// leaves this state, docs/model.md §8.4). Checked from the reported quantities:
/// - the two states' cage torques have opposite signs, with T > 0 (driving) on the slower
///   state, so that the cage is pushed back to the jump from either side;
/// - the reported time-mean cage torque is (1 − θ)T + θT_other with the reported share θ, θ
///   equals T/(T − T_other) up to that residual, lies in (0, 0.5], and the residual is ≤ 10⁻⁶
///   of its scale;
/// - the other state was solved within 2·10⁻⁶ ω_i of the reported cage speed (the jump is
///   isolated; measured 0.0074 rad/s = 9.8·10⁻⁷ ω_i);
/// - the energy balance closes to 10⁻⁵: `energy_balance_error` is there the largest of each
///   state's own identity, drive − losses − unbalanced = ω_c T with its cage torque T, and the
///   balance of the time means (measured 1.0·10⁻⁷ with 12 × 10); the cage term is not small, ω_c T is
///   −0.032 and +0.917 N m at 3 272 rad/s against 1 369 W of mean losses (8 % and 219 %;
///   measured 2026-12-25 with the default split 24 × 20: with 12 × 10 the jump was at
///   2 929 rad/s, −0.029 and +1.124 N m, 2 063 W),
///   asserted above 10⁻² for the other state's, so a wrong sign or weight fails;
/// - the reported loss is the θ-mean of the two states' losses to 10⁻¹², and the report
///   carries the sliding-state note.
#[test]
fn a_cage_chattering_across_a_torque_jump_is_a_time_mean_state() {
    use raceway_case::report::Report;
    let case = case(
        "acbb-35mm-tp2275-outer-land.toml",
        &[("operating.inner_speed_rpm", 72_000.0)],
    );
    let p = case.quasi_dynamic().cloned().expect("quasi-dynamic");
    let s = p.solve_uncoupled(&case.solver);
    assert!(s.status.converged(), "{:?}", s.status);
    let sliding = s.sliding_state.as_ref().expect("a sliding state");
    let inner = 72_000.0 * std::f64::consts::PI / 30.0;
    let (t, t_other) = (sliding.torque, sliding.other_torque);
    assert!(t * t_other < 0.0, "torques {t} and {t_other}");
    let driving_is_slower = if t > 0.0 {
        s.cage_speed < sliding.other_cage_speed
    } else {
        sliding.other_cage_speed < s.cage_speed
    };
    assert!(
        driving_is_slower,
        "{} / {}",
        s.cage_speed, sliding.other_cage_speed
    );
    let share = t / (t - t_other);
    // The reported time-mean torque is (1 − θ)T + θT_other with the reported θ (the same
    // formula on the same numbers: round-off), and θ is the share that balances the two
    // torques up to that residual (≤ 10⁻⁶ of the scale, below): measured 2026-12-25 with the
    // default 24 × 20 rule, residual −2.2·10⁻¹⁰ N m, θ = 0.0339421291 both ways to 2.3·10⁻¹⁰.
    let theta = sliding.other_share;
    let mean = (1.0 - theta) * t + theta * t_other;
    let residual = s.cage.torque_residual;
    assert!(
        (mean - residual).abs() <= 1e-12 * (t.abs() + t_other.abs()),
        "{mean} against {residual}"
    );
    assert!(
        (share - theta).abs() <= residual.abs() / (t - t_other).abs() + 1e-12,
        "{share} against {theta}"
    );
    assert!(share > 0.0 && share <= 0.5, "{share}");
    assert!(s.cage.torque_residual_relative <= 1e-6, "{:?}", s.cage);
    // The search recognises a jump once its bracket is within 10⁻⁶ of the range (0, ω_i).
    assert!((s.cage_speed - sliding.other_cage_speed).abs() <= 2e-6 * inner);
    assert!(s.energy_balance_error <= 1e-5, "{}", s.energy_balance_error);
    let losses = s.power.total();
    assert!(s.cage_speed * t_other.abs() > 1e-2 * losses);
    let mean = (1.0 - theta) * sliding.power_w + theta * sliding.other_power_w;
    assert!(
        (losses - mean).abs() <= 1e-12 * losses,
        "{losses} vs {mean}"
    );
    assert_eq!(sliding.other_balls.len(), s.balls.len());
    let report = Report::quasi_dynamic(&case, &s);
    assert!(
        report
            .diagnostics
            .iter()
            .any(|d| d.contains("Filippov sliding state")),
        "{:?}",
        report.diagnostics
    );
    let k = report.kinematics.expect("kinematics");
    assert!(k.sliding_state.is_some());
}

/// The heat of a sliding cage is the time mean of its two states' (docs/model.md §8.4): on the
/// state of the previous test, with the 35 × 58 × 12 mm ring section and adiabatic seats of the
/// validation's heat balance added (`[thermal]`), the heat sources of the network sum to the
/// reported (time-mean) loss to 10⁻¹², while the reported balls' own contacts, pocket and drag
/// with the land would miss it by their difference from the mean (2 071 against 2 063 W with
/// the 12 × 10 rule,
/// asserted above 10⁻³): the sources take both states, weighted by their shares of time.
#[test]
fn a_sliding_cage_heats_the_bearing_with_the_mean_of_its_states() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../cases/regression/acbb-35mm-tp2275-outer-land.toml");
    let text = std::fs::read_to_string(&path).expect("readable");
    let head = text.split("[sweep]").next().unwrap_or_default();
    let text = head.replace("inner_speed_rpm = 28000.0", "inner_speed_rpm = 72000.0")
        + "\n[bearing]\nbore_mm = 35.0\noutside_diameter_mm = 58.0\nwidth_mm = 12.0\n\n[thermal]\n";
    let case = raceway_case::parse_case(&text, "<tp2275 outer land with [thermal]>", None)
        .expect("valid case");
    let p = case.quasi_dynamic().expect("quasi-dynamic");
    let s = p.solve_uncoupled(&case.solver);
    assert!(s.status.converged(), "{:?}", s.status);
    let sliding = s.sliding_state.as_ref().expect("a sliding state");
    let heat = p.heat_balance().expect("a heat balance");
    let q = raceway::quasi_dynamic::heat_sources(p, &s, heat);
    let total = s.power.total();
    assert!(
        (q.total() - total).abs() <= 1e-12 * total,
        "{} vs {total}",
        q.total()
    );
    let reported_balls: f64 = s.balls.iter().map(|b| b.power.total()).sum::<f64>() + s.power.land_w;
    assert!((reported_balls - total).abs() > 1e-3 * total);
    assert!((sliding.power_w - total).abs() > 1e-3 * total);
}
