//! Convergence of the traction quadrature on the hard contacts (issue 9, docs/model.md §7.2):
//! every loaded contact of the paper's two bearings (the 4PCBB-1234 and the 4PCBB-13), at light
//! and heavy load and at low and high speed, under pure thrust (one ball: all are alike) and
//! with a radial load of a quarter of the thrust (the most and the least loaded ball), with the
//! ball in race control (spin pole inside the ellipse of the angular-contact contacts, nearly
//! rolling), pitched by 1°, yawed by 0.5° and spun 0.3 % fast (large sliding), with Houpert
//! shear, with Newtonian shear, with the film heated by its shear, and with the data-sheet oil
//! (Walther + Roelands viscosity instead of WLF–Yasutomi). The default split rule (12 × 10
//! points per piece) is compared with a 72 × 60 split rule, itself checked against 96 × 80 on
//! the same set: each contact's traction force, moment and power must be within 0.5 %, 0.5 %
//! and 0.2 % of the reference (issue 9's criterion), relative to the contact's own force,
//! moment and power (none of them is near zero in these states: race control and its
//! perturbations, not a power minimum whose net traction cancels).

use nalgebra::{Rotation3, Vector3};
use raceway::quasi_dynamic::{KinematicHypothesis, QuasiDynamicProblem};
use raceway::quasi_static::MAX_CONTACTS;
use raceway::traction::{Quadrature, TractionResult};
use raceway_case::parse_case_in;
use std::path::Path;

/// The tribology of a contact set.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Tribology {
    /// The case's own: Mobil Jet II (WLF–Yasutomi), Houpert shear, isothermal film.
    Houpert,
    /// `[model] traction = "newtonian"`.
    Newtonian,
    /// `[model] shear_heating = true`.
    ShearHeating,
    /// Mobil Jet II from its data sheet (Walther + Roelands, examples/lubricants).
    DataSheet,
}

/// One operating point of a paper case: its text with the speed, the axial load, a radial load
/// of `radial_share` times it and the tribology set, without its sweep.
fn problem(
    file: &str,
    rpm: f64,
    axial_n: f64,
    radial_share: f64,
    tribology: Tribology,
) -> (QuasiDynamicProblem, raceway::SolverOptions) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases");
    let text = std::fs::read_to_string(dir.join(file)).expect("case file");
    let text = text[..text.find("[sweep]").unwrap_or(text.len())].to_string();
    let mut out = String::new();
    for line in text.lines() {
        let key = line.split('=').next().unwrap_or("").trim();
        match key {
            "inner_speed_rpm" => out.push_str(&format!("inner_speed_rpm = {rpm:.1}\n")),
            "axial_n" => out.push_str(&format!(
                "axial_n = {axial_n:.1}\nradial_y_n = {:.1}\n",
                radial_share * axial_n
            )),
            "radial_y_n" => {}
            "name" if tribology == Tribology::DataSheet && line.contains("mobil-jet-ii") => {
                out.push_str("file = \"../examples/lubricants/mobil-jet-ii-data-sheet.toml\"\n")
            }
            _ => {
                out.push_str(line);
                out.push('\n');
            }
        }
        if line.trim() == "[model]" {
            match tribology {
                Tribology::Newtonian => out.push_str("traction = \"newtonian\"\n"),
                Tribology::ShearHeating => out.push_str("shear_heating = true\n"),
                _ => {}
            }
        }
    }
    let case = parse_case_in(&out, file, None, Some(&dir)).expect("valid case");
    (
        case.quasi_dynamic().cloned().expect("quasi-dynamic"),
        case.solver,
    )
}

/// The problem under `hypothesis` with `rule` (power minimisation's ball models mirror the pole
/// cuts, `Quadrature::principal_values`; the others do not).
fn with_rule(
    p: &QuasiDynamicProblem,
    rule: Quadrature,
    hypothesis: KinematicHypothesis,
) -> QuasiDynamicProblem {
    let mut options = *p.options();
    options.hypothesis = hypothesis;
    options.tribology.quadrature = rule;
    p.clone().with_options(options).expect("valid options")
}

/// The traction of every loaded contact of ball `j` at angular velocity `omega` under `rule`,
/// as the ball models of `hypothesis` integrate it.
fn tractions(
    p: &QuasiDynamicProblem,
    qs: &raceway::quasi_static::QuasiStaticSolution,
    j: usize,
    omega: &Vector3<f64>,
    rule: Quadrature,
    hypothesis: KinematicHypothesis,
) -> Vec<TractionResult> {
    let p = with_rule(p, rule, hypothesis);
    let balls = p.ball_models(qs);
    let mut details: [Option<raceway::quasi_dynamic::ContactForces>; MAX_CONTACTS] =
        Default::default();
    balls[j].evaluate(omega, qs.cage_speed, Some(&mut details));
    details.iter().flatten().map(|c| c.traction).collect()
}

/// Relative errors (force, moment, power) of `a` against the reference `r`.
fn errors(a: &TractionResult, r: &TractionResult) -> [f64; 3] {
    [
        (a.force() - r.force()).norm() / r.force().norm(),
        (a.moment - r.moment).norm() / r.moment.norm(),
        (a.power() / r.power() - 1.0).abs(),
    ]
}

fn triple(e: &[f64; 3]) -> String {
    format!("{:.2e}, {:.2e}, {:.2e}", e[0], e[1], e[2])
}

#[test]
fn default_rule_converges_on_the_hard_contacts() {
    let default = Quadrature::DEFAULT;
    let reference = Quadrature::split(72, 60);
    let check = Quadrature::split(96, 80);
    let laws = [
        Tribology::Houpert,
        Tribology::Newtonian,
        Tribology::ShearHeating,
        Tribology::DataSheet,
    ];
    // Per law, the default rule as power minimisation (pole cuts mirrored) and as the other
    // hypotheses integrate it.
    let mut worst = [[0.0f64; 3]; 4];
    let mut worst_plain = [[0.0f64; 3]; 4];
    let (pm, eq) = (
        KinematicHypothesis::PowerMinimisation,
        KinematicHypothesis::Equilibrium,
    );
    let mut worst_reference = [0.0f64; 3];
    let mut count = 0;
    for (law, &tribology) in laws.iter().enumerate() {
        for (file, speeds, loads) in [
            ("4pcbb-1234.toml", [1_000.0, 10_000.0], [2_000.0, 10_000.0]),
            ("4pcbb-13.toml", [10_000.0, 60_000.0], [250.0, 6_000.0]),
        ] {
            for rpm in speeds {
                for (axial, radial_share) in loads.iter().flat_map(|&a| [(a, 0.0), (a, 0.25)]) {
                    let (p, solver) = problem(file, rpm, axial, radial_share, tribology);
                    let qs = p.quasi_static().solve(&solver);
                    assert!(qs.status.converged(), "{file} {rpm} {axial}");
                    // Under pure thrust one ball (all alike); with the radial load the most and
                    // the least loaded ball.
                    let load = |j: usize| qs.balls[j].contacts.iter().map(|c| c.load).sum::<f64>();
                    let n = qs.balls.len();
                    let most = (0..n)
                        .max_by(|&a, &b| load(a).total_cmp(&load(b)))
                        .expect("balls");
                    let least = (0..n)
                        .min_by(|&a, &b| load(a).total_cmp(&load(b)))
                        .expect("balls");
                    let balls = if radial_share == 0.0 {
                        vec![0]
                    } else {
                        vec![most, least]
                    };
                    for j in balls {
                        let w0 = Vector3::new(
                            qs.balls[j].angular_velocity[0],
                            qs.balls[j].angular_velocity[1],
                            0.0,
                        );
                        let pitch =
                            Rotation3::from_axis_angle(&Vector3::z_axis(), 1f64.to_radians()) * w0;
                        let yaw =
                            Rotation3::from_axis_angle(&Vector3::y_axis(), 0.5f64.to_radians())
                                * w0;
                        let spun = w0 * 1.003;
                        for (variant, omega) in [
                            ("race control", w0),
                            ("pitched", pitch),
                            ("yawed", yaw),
                            ("spun", spun),
                        ] {
                            let r = tractions(&p, &qs, j, &omega, reference, eq);
                            let c = tractions(&p, &qs, j, &omega, check, eq);
                            let d = tractions(&p, &qs, j, &omega, default, pm);
                            let dp = tractions(&p, &qs, j, &omega, default, eq);
                            assert_eq!((d.len(), c.len()), (r.len(), r.len()));
                            assert_eq!(dp.len(), r.len());
                            for k in 0..r.len() {
                                let e = errors(&d[k], &r[k]);
                                let ep = errors(&dp[k], &r[k]);
                                let er = errors(&r[k], &c[k]);
                                for i in 0..3 {
                                    worst[law][i] = worst[law][i].max(e[i]);
                                    worst_plain[law][i] = worst_plain[law][i].max(ep[i]);
                                    worst_reference[i] = worst_reference[i].max(er[i]);
                                }
                                let e = [e[0].max(ep[0]), e[1].max(ep[1]), e[2].max(ep[2])];
                                let what = format!(
                                    "{file} {rpm} rpm {axial} N axial, {} N radial, ball {j} {variant} contact {k} ({:?}): force, moment, power off by {} (reference {})",
                                    radial_share * axial,
                                    tribology,
                                    triple(&e),
                                    triple(&er)
                                );
                                assert!(e[0] <= 5e-3 && e[1] <= 5e-3 && e[2] <= 2e-3, "{what}");
                                // The reference is converged far below the criterion.
                                assert!(er.iter().all(|&x| x <= 1e-5), "{what}");
                                count += 1;
                            }
                        }
                    }
                }
            }
        }
    }
    // Measured (2026-12-24): 896 contacts; Houpert at most 0.34 % (force), 0.12 % (moment),
    // 0.09 % (power), Newtonian 0.09 %, 0.03 %, 0.05 %, with shear heating 0.31 %, 0.10 %,
    // 0.07 %, the data-sheet oil 0.15 %, 0.07 %, 0.02 % (the worst all under pure thrust); the
    // reference within 7·10⁻⁷ of 96 × 80. Measured again (2026-12-25) with power
    // minimisation's rule, whose pole cuts are mirrored for the principal values of the Hessians
    // (§7.2): the same worst errors, but the data-sheet oil's 0.06 %, 0.03 %, 0.02 % against the
    // plain rule's 0.15 %, 0.07 %, 0.02 %. The rule before the centre-cut fix (§7.2) fails it:
    // 23 % in force on the yawed Newtonian contact of the 4PCBB-13 at 6 kN, 10 000 rpm.
    for (what, w) in [("mirrored pole cuts", &worst), ("plain", &worst_plain)] {
        println!(
            "{count} contacts, {what}; worst (force, moment, power): Houpert {}, Newtonian {}, shear heating {}, data-sheet oil {}, reference {}",
            triple(&w[0]),
            triple(&w[1]),
            triple(&w[2]),
            triple(&w[3]),
            triple(&worst_reference)
        );
    }
    assert!(count >= 800, "the set has {count} contacts");
}
