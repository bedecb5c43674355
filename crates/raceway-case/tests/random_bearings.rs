//! Random lubricated bearings under both kinematic hypotheses (docs/model.md §8.4): every
//! converged point satisfies its balances, recomputed here from the reported quantities, and
//! every failure says why.
//!
//! The bearings follow `scripts/qd-random-study` (built from cases/4pcbb-13.toml: deep-groove
//! or angular-contact, D = 5–25 mm, d_m/D = 4–9, 0.2–2·10⁶ d_m n, thrust with or without a
//! radial load, inner-land, outer-land or ball-guided cages, Mobil Jet II at 40–120 °C), drawn
//! by a Kronecker sequence (u_j(k) = frac((k + 1)·√p_j), p_j the j-th prime: reproducible and
//! evenly spread, no generator state). The target of 98 % is met by equilibrium; power
//! minimisation converges on fewer (the script's 40 bearings: 32 of 36; here 17 of 18), the rest
//! being points where the hypothesis has no steady state (docs/model.md §8.4; here an inner-land
//! cage whose balls all float). The rates asserted are
//! floors below today's, so that a regression fails the test; failures are printed.

use raceway::Termination;
use raceway_case::Case;
use raceway_case::sweep::SweepCase;
use std::path::Path;
use toml::Value;

/// Bearings drawn.
const BEARINGS: usize = 20;

/// √p for the first primes: one irrational step per drawn quantity.
const STEPS: [f64; 12] = [
    std::f64::consts::SQRT_2,
    1.732_050_807_568_877_2,
    2.236_067_977_499_79,
    2.645_751_311_064_590_7,
    3.316_624_790_355_4,
    3.605_551_275_463_989,
    4.123_105_625_617_661,
    4.358_898_943_540_674,
    4.795_831_523_312_719,
    5.385_164_807_134_504,
    5.567_764_362_830_022,
    6.082_762_530_298_219,
];

/// Quantity `j` of bearing `k`, uniform in [lo, hi).
fn draw(k: usize, j: usize, lo: f64, hi: f64) -> f64 {
    let u = ((k + 1) as f64 * STEPS[j]).fract();
    lo + (hi - lo) * u
}

/// The case of bearing `k` under hypothesis `kinematics`, written into the base case with the
/// case crate's own key setter (`SweepCase::with_values`).
fn bearing(k: usize, kinematics: &str) -> Case {
    let d = draw(k, 0, 5.0, 25.0);
    let dm = d * draw(k, 1, 4.0, 9.0);
    let z = ((std::f64::consts::PI * dm / (1.35 * d)) as usize).clamp(6, 30);
    let (fi, fo) = (draw(k, 2, 0.51, 0.54), draw(k, 3, 0.51, 0.54));
    let angular = draw(k, 4, 0.0, 1.0) < 0.5;
    let clearance = if angular {
        let alpha = draw(k, 5, 15.0, 35.0).to_radians();
        2.0 * (fi + fo - 1.0) * d * (1.0 - alpha.cos()) * 1e3
    } else {
        draw(k, 5, 5.0, 30.0)
    };
    let rpm = draw(k, 6, 0.2e6, 2.0e6) / dm;
    let scale = 30.0 * d * d;
    let axial = draw(k, 7, 0.02, 0.3) * scale;
    let radial = if draw(k, 8, 0.0, 1.0) < 0.5 {
        0.0
    } else {
        draw(k, 8, 0.0, 0.3) * scale
    };
    let inlet = draw(k, 9, 40.0, 120.0);
    let guidance = ["inner-ring", "outer-ring", "ball"][(draw(k, 10, 0.0, 3.0) as usize).min(2)];
    let float = Value::Float;
    let mut cage = toml::Table::new();
    cage.insert("guidance".into(), Value::String(guidance.into()));
    if guidance != "ball" {
        let land = if guidance == "inner-ring" {
            dm - 0.6 * d
        } else {
            dm + 0.6 * d
        };
        cage.insert("land_diameter_mm".into(), float(land));
        cage.insert("land_clearance_um".into(), float(3.0 * land));
        cage.insert("land_width_mm".into(), float(0.4 * d));
    }
    cage.insert("pocket_clearance_mm".into(), float(0.03 * d));
    cage.insert("pocket_friction".into(), float(0.05));
    cage.insert("mass_kg".into(), float(0.02 * (d / 8.0).powi(3)));
    cage.insert("journal".into(), Value::String("ocvirk".into()));
    let values = [
        ("geometry.ball_count", float(z as f64)),
        ("geometry.ball_diameter_mm", float(d)),
        ("geometry.pitch_diameter_mm", float(dm)),
        ("geometry.radial_clearance_um", float(clearance.max(2.0))),
        ("geometry.inner_groove_curvature", float(fi)),
        ("geometry.outer_groove_curvature", float(fo)),
        ("geometry.inner_land_diameter_mm", float(dm - 0.6 * d)),
        ("geometry.outer_land_diameter_mm", float(dm + 0.6 * d)),
        ("operating.inner_speed_rpm", float(rpm)),
        ("loads.axial_n", float(axial)),
        ("loads.radial_y_n", float(radial)),
        ("lubricant.inlet_temperature_c", float(inlet)),
        ("model.kinematics", Value::String(kinematics.into())),
        ("cage", Value::Table(cage)),
    ];
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/4pcbb-13.toml");
    SweepCase::read(&base)
        .expect("the base case")
        .with_values(&values)
        .and_then(|c| c.case_with(&[]))
        .unwrap_or_else(|e| panic!("bearing {k} under {kinematics}: {e}"))
}

#[test]
fn random_bearings_converge_and_every_converged_point_balances() {
    let mut tally = [(0usize, 0usize); 2];
    for k in 0..BEARINGS {
        for (h, name) in ["power-minimisation", "equilibrium"]
            .into_iter()
            .enumerate()
        {
            let case = bearing(k, name);
            let p = case.quasi_dynamic().cloned().expect("quasi-dynamic");
            let s = p.solve(&case.solver);
            let label = format!("bearing {k} under {name}");
            if !s.status.converged() {
                // Not carried (a named limit of the quasi-static state) is no kinematic failure.
                let carried = !(s.status.reason == Termination::QuasiStaticFailed
                    && s.status.message.contains("cannot carry"));
                if carried {
                    tally[h].1 += 1;
                    println!("{label}: {}", s.status.message);
                }
                assert!(
                    !s.status.message.is_empty(),
                    "{label}: a failure without a reason"
                );
                continue;
            }
            tally[h].0 += 1;
            tally[h].1 += 1;
            // The energy balance from the reported torques, losses and unbalanced moments
            // (tolerances: the drive power is the same sum in another order, to round-off; the
            // balance closes to the 10⁻⁵ that `converged` promises, docs/model.md §8.6, and the
            // cage and ball residuals to the 10⁻⁶ and 10⁻⁸ of their acceptance, §8.2–8.4).
            let speeds = case.quasi_dynamic().expect("qd").quasi_static().speeds();
            let drive = s.friction_torque * speeds.inner + s.outer_friction_torque * speeds.outer;
            let losses = s.power.total();
            assert!(
                (drive - s.drive_power).abs() <= 1e-9 * drive.abs().max(losses),
                "{label}: drive {drive} W against {} W",
                s.drive_power
            );
            assert!(
                (drive - losses - s.unbalanced_moment_power).abs() <= 1e-5 * losses,
                "{label}: drive {drive} W, losses {losses} W, unbalanced {} W",
                s.unbalanced_moment_power
            );
            assert!(losses > 0.0, "{label}: losses {losses} W");
            // The cage balance and the cage between the ring speeds.
            assert!(
                s.cage.torque_residual_relative <= 1e-6,
                "{label}: cage torque residual {}",
                s.cage.torque_residual_relative
            );
            let (lo, hi) = (
                speeds.inner.min(speeds.outer),
                speeds.inner.max(speeds.outer),
            );
            assert!(
                s.cage_speed > lo && s.cage_speed < hi,
                "{label}: ω_c {}",
                s.cage_speed
            );
            // Each ball's hypothesis to its acceptance.
            for b in &s.balls {
                assert!(
                    b.residual <= 1e-8,
                    "{label}: ball {} residual {}",
                    b.index,
                    b.residual
                );
            }
        }
    }
    let rate = |(ok, carried): (usize, usize)| ok as f64 / carried.max(1) as f64;
    let (pm, eq) = (rate(tally[0]), rate(tally[1]));
    println!(
        "power minimisation {:?}, equilibrium {:?} (converged, carried)",
        tally[0], tally[1]
    );
    assert!(eq >= 0.98, "equilibrium converged on {:?}", tally[1]);
    assert!(pm >= 0.85, "power minimisation converged on {:?}", tally[0]);
}
