//! The exact derivatives of a ball's functions (`BallForceModel::functions`, dual numbers of
//! second order) against central differences on the paper's 4PCBB-1234 at 10 000 rpm, at
//! rotation vectors around the power minimum: the gradients of the power P, of ω·M and of
//! the pocket force F_CBC that the power-minimisation solver steers with, and the Hessian of P.

use nalgebra::Vector3;
use raceway::quasi_dynamic::ball_forces::{Order, Smooth};
use raceway::traction::Quadrature;
use raceway_case::read_case;
use std::path::Path;

/// Largest |a − b| over the row, relative to the largest |b|.
fn relative_error(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let diff = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    diff / scale.max(f64::MIN_POSITIVE)
}

/// Checks the gradients (tolerance `gradient`), the power Hessian (`hessian` for its rows,
/// `diagonal` for its diagonal) and the diagonals of the Hessians of ω·M and F_CBC
/// (`constraints`) of the first ball of the 4PCBB-1234 at 10 000 rpm under `quadrature`.
fn check(quadrature: Quadrature, gradient: f64, hessian: f64, diagonal: f64, constraints: f64) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/4pcbb-1234.toml");
    let case = read_case(&path).expect("case");
    let p = case.quasi_dynamic().cloned().expect("qd");
    let mut options = *p.options();
    options.tribology.quadrature = quadrature;
    let p = p.with_options(options).expect("valid options");
    let qs = p.quasi_static().solve(&case.solver);
    let balls = p.ball_models(&qs);
    let ball = &balls[0];
    let w_c = qs.cage_speed;
    let eval = |x: [f64; 4]| -> [Smooth; 3] {
        let (_, g) = ball.functions(&Vector3::new(x[0], x[1], x[2]), x[3], Order::Second);
        [g.power, g.axial_moment, g.cage_force]
    };
    // Rotation vectors [rad/s] near the power minimum of the first ball at this point (from
    // a power-minimisation run), with the pitch both small and large.
    for omega in [
        Vector3::new(-3574.18, 2090.40, 0.025),
        Vector3::new(-4598.85, 622.33, 0.0027),
        Vector3::new(-3793.68, 1757.88, 0.018),
    ] {
        let x0 = [omega.x, omega.y, omega.z, w_c];
        let exact = eval(x0);
        for k in 0..4 {
            // A step of 10⁻⁵ of the variable's scale: truncation error O(h²) ≈ 10⁻¹⁰ of the
            // curvature scale, rounding ≈ 10⁻¹⁶/10⁻⁵ of the values' scale.
            let h = 1e-5 * if k < 3 { omega.norm() } else { w_c.abs() };
            let (mut xp, mut xm) = (x0, x0);
            xp[k] += h;
            xm[k] -= h;
            let (fp, fm) = (eval(xp), eval(xm));
            for (name, i) in [("P", 0), ("ω·M", 1), ("F_CBC", 2)] {
                let fd = (fp[i].re - fm[i].re) / (2.0 * h);
                let scale = exact[i].grad.iter().map(|v| v.abs()).fold(0.0, f64::max);
                let err = (fd - exact[i].grad[k]).abs() / scale;
                assert!(
                    err < gradient,
                    "{name}: ∂/∂x{k} fd {fd:e} exact {:e} ({err:e})",
                    exact[i].grad[k]
                );
            }
            // The Hessians of the constraints ω·M and F_CBC: their diagonals.
            for (name, i) in [("ω·M", 1), ("F_CBC", 2)] {
                let fd = (fp[i].grad[k] - fm[i].grad[k]) / (2.0 * h);
                let ex = exact[i].hess[k][k];
                let err = (fd - ex).abs() / ex.abs();
                assert!(
                    err < constraints,
                    "∂²{name}/∂x{k}²: fd {fd:e} exact {ex:e} ({err:e})"
                );
            }
            let fd: Vec<f64> = (0..4)
                .map(|l| (fp[0].grad[l] - fm[0].grad[l]) / (2.0 * h))
                .collect();
            let ex: Vec<f64> = (0..4).map(|l| exact[0].hess[l][k]).collect();
            let err = relative_error(&fd, &ex);
            assert!(
                err < hessian,
                "∂²P/∂x∂x{k}: fd {fd:?} exact {ex:?} ({err:e})"
            );
            let err = (fd[k] - ex[k]).abs() / ex[k].abs();
            assert!(
                err < diagonal,
                "∂²P/∂x{k}²: fd {} exact {} ({err:e})",
                fd[k],
                ex[k]
            );
        }
    }
}

/// With a fixed tensor rule (nodes independent of the kinematics) the dual numbers must
/// reproduce the difference quotients to the differences' own accuracy (3·10⁻⁵ of the scale
/// seen, 10⁻⁴ asserted; 10⁻³ for the diagonals of the constraints' Hessians, 1.7·10⁻⁴ seen on
/// the small yaw curvature of ω·M): a missing term of the chain (film, fluid share, thermal
/// factor, drag, rolling force) is of the order of the term itself and shows.
#[test]
fn derivatives_of_a_fixed_rule_are_exact() {
    check(Quadrature::tensor(12, 12), 1e-4, 1e-4, 1e-4, 1e-3);
}

/// With the default split rule the dual numbers differentiate the rule with its nodes held
/// where the kinematics placed them, the difference quotient sees the nodes move too; the two
/// differ by the rule's accuracy (≈ 10⁻³ of the forces in ω, more in ω_c, which moves the spin
/// pole the nodes are graded to: 2.3 % seen on ∂P/∂ω_c): 5·10⁻² of the gradient's scale. The power
/// Hessian's diagonal agrees to 10⁻³ (10⁻² asserted); its small cross terms, two orders
/// below the diagonal, only to ≈ 9 % of the row (15 % asserted): the solver corrects its
/// Hessian with secant updates (docs/model.md §8). The Hessians of ω·M and F_CBC are principal
/// values across the pole lines (docs/model.md §7.2): with the parts next to those cuts
/// mirrored their diagonals agree to ≤ 3.3 % (5 % asserted); before, they were off by 4 % to a
/// factor of 6.
#[test]
fn derivatives_of_the_default_rule_follow_the_values() {
    check(Quadrature::DEFAULT, 5e-2, 0.15, 1e-2, 5e-2);
}

/// The values of an evaluation do not depend on the derivatives asked for: the power
/// minimisation's restorations evaluate a predicted last point with the Hessians at once and
/// keep it, which changes no number only if the values of a second-order, a first-order and
/// a values-only evaluation are the same bits. Checked on every ball of the 4PCBB-1234 at
/// 10 000 rpm (two, three or four loaded contacts), at rotation vectors around the minimum,
/// with the default split rule (nodes placed from the kinematics) and a tensor rule.
#[test]
fn values_do_not_depend_on_the_order_of_derivatives() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/4pcbb-1234.toml");
    let case = read_case(&path).expect("case");
    let p = case.quasi_dynamic().cloned().expect("qd");
    for quadrature in [Quadrature::DEFAULT, Quadrature::tensor(10, 8)] {
        let mut options = *p.options();
        options.tribology.quadrature = quadrature;
        let p = p.clone().with_options(options).expect("valid options");
        let qs = p.quasi_static().solve(&case.solver);
        let w_c = qs.cage_speed;
        let mut compared = 0;
        for ball in p.ball_models(&qs).iter().filter(|b| b.is_loaded()) {
            for omega in [
                Vector3::new(-3574.18, 2090.40, 0.025),
                Vector3::new(-4598.85, 622.33, -0.0027),
            ] {
                let values = |order| {
                    let (forces, f) = ball.functions(&omega, w_c, order);
                    [
                        f.power.re,
                        f.axial_moment.re,
                        f.cage_force.re,
                        forces.power,
                        forces.total_moment().x,
                        forces.total_moment().y,
                        forces.total_moment().z,
                    ]
                };
                let v = values(Order::Values);
                for order in [Order::First, Order::Second] {
                    let w = values(order);
                    for (a, b) in v.iter().zip(&w) {
                        assert_eq!(a.to_bits(), b.to_bits(), "{order:?}: {a:e} against {b:e}");
                    }
                }
                compared += 1;
            }
        }
        assert!(compared >= 2, "no loaded ball compared");
    }
}
