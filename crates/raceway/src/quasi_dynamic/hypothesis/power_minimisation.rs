//! The power-minimisation hypothesis (the paper's; Leblanc & Nélias 2007): the direction of
//! ω_b minimises the ball's dissipated power while its magnitude balances eq. (3),
//!
//!   min P(ω)  subject to  q(ω) = ω·M(ω) = 0,
//!
//! M the moment of the contacts and the pocket about the ball centre (q = |ω| ê·M is eq. 3
//! times |ω|; the gyroscopic moment has no component along ω).
//!
//! ## The pocket kink as a complementarity problem
//! The pocket adds P_p = c|F| and ω·M_p = −c|F| with F = F_CBC and c = μ_RC (D/2)|ω_xr|
//! (`ball_forces`): both are kinked where F changes sign. The problem splits into three smooth
//! ones, solved exactly: on the front wall (|F| → F), on the back wall (|F| → −F), each
//! valid if its minimiser has F of its sign, and floating (F = 0 as a second constraint, the
//! pocket terms vanish), valid if its multiplier ν of F = 0 lies within the pocket friction's
//! subdifferential, |ν| ≤ c(1 − λ) (λ the multiplier of q = 0): then neither wall lowers the
//! power. These are the Karush–Kuhn–Tucker conditions of the nonsmooth problem; no smoothing.
//!
//! ## Each smooth problem
//! First sequential quadratic programming in the full space ([`minimise_sqp`]: the
//! Karush–Kuhn–Tucker step, an ℓ₁ merit, a second-order correction); where it fails, a feasible
//! method on the constraint manifold (q = 0, and F = 0 when floating). On a wall ([`minimise`])
//! the manifold is a surface: the least-squares multipliers, the Lagrangian's Hessian
//! ∇²P + λ∇²q projected on the tangent space (orthonormal basis Z of the constraint's normal),
//! the Newton step there (negative curvature reflected, |step| ≤ 5 % of |ω|), then back to the
//! manifold along the ray of ω (Newton in |ω| with the exact slope, safeguarded by a bracket);
//! a step is kept when the power falls (Armijo) or, within 10⁻⁶ P, when the reduced gradient
//! falls. Floating ([`minimise_on_curve`]) the manifold is a curve: the root of the power's
//! derivative along it, bracketed, every point restored by Gauss–Newton in the normal space of
//! q and F. Iterated to |Zᵀ∇P| ≤ 10⁻⁹|∇P| with the constraints to 10⁻¹⁰, and accepted as
//! converged at |Zᵀ∇P| ≤ 10⁻⁸|∇P|; the reduced Hessian must then be positive definite (a
//! minimum, not a saddle).
//!
//! The power's quadrature sum is not a smooth function of ω to better than ~10⁻⁵ of itself
//! (the split rule's error moves with its cuts: 3·10⁻⁵ between points 0.4 rad/s apart on the
//! combined-load 4PCBB-1234 at 12 × 10), while its exact gradient is the integral's to the
//! rule's accuracy; so the full-space method accepts a step whose power rises by up to 10⁻⁸ P,
//! and the feasible one on a wall by up to 10⁻⁶ P, when the residual they solve for falls, and
//! the floating curve is searched on the gradient alone. (Raising the full-space band to 10⁻⁶ P
//! saves 9 % of the evaluations on the combined-load 4PCBB-1234, 12 900 against 14 200, but it
//! moves the paper's A1 at 1 000 rpm to another coupled state, and it leads the coupling of a
//! random bearing of docs/model.md §8.4, seed 13 bearing 14, along a branch whose power keeps
//! rising, so that it fails; not adopted.)
//!
//! ## Global minimum
//! P can have several local minima (a ball of three or four contacts can roll with one or
//! another pair). Cold solves (`BallStart::global`) also start from "control" by every loaded
//! contact, no spin and no rolling slip at its centre (Jones's race control about that
//! contact), and keep the valid minimum of least power; warm solves of a sweep or a cage
//! iteration continue the minimum they start from.
//!
//! ## Sensitivity
//! dω/dω_c from the Karush–Kuhn–Tucker system at the solution,
//! [∇²L  A; Aᵀ 0] (dω, dλ) = −(∂∇L/∂ω_c, ∂c/∂ω_c), A the constraint gradients.

use super::{
    ACCEPTED, BallKinematics, BallStart, CageLoad, KNOWN_MINIMA, KnownMinimum, MAX_ITERATIONS,
    PocketRegime, TOLERANCE,
};
use crate::quasi_dynamic::ball_forces::{BallForceModel, BallForces, Order, Smooth};
use nalgebra::{Matrix2, Matrix3, SMatrix, SVector, Vector2, Vector3};
use rayon::prelude::*;

/// The smooth problem being solved.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Regime {
    /// On wall σ.
    Wall(f64),
    /// F_CBC = 0.
    Floating,
}

impl Regime {
    fn constraints(self) -> usize {
        match self {
            Self::Wall(_) => 1,
            Self::Floating => 2,
        }
    }

    fn pocket(self) -> PocketRegime {
        match self {
            Self::Wall(s) => PocketRegime::Wall(s),
            Self::Floating => PocketRegime::Floating,
        }
    }
}

/// One evaluated point: the regime's objective and constraints with derivatives.
#[derive(Clone, Copy, Debug)]
struct Point {
    omega: Vector3<f64>,
    forces: BallForces,
    power: Smooth,
    axial: Smooth,
    cage_force: Smooth,
    slip_friction: f64,
}

fn point(ball: &BallForceModel, omega: Vector3<f64>, cage_speed: f64, regime: Regime) -> Point {
    point_to(ball, omega, cage_speed, regime, Order::Second)
}

/// The point with derivatives of `order` only (values for line-search trials, gradients for
/// the restoration's Newton steps: a second-order evaluation costs about ten of values).
fn point_to(
    ball: &BallForceModel,
    omega: Vector3<f64>,
    cage_speed: f64,
    regime: Regime,
    order: Order,
) -> Point {
    let (forces, f) = ball.functions(&omega, cage_speed, order);
    let (power, axial, slip_friction) = match regime {
        Regime::Wall(s) => {
            let p = ball.pocket(&omega, &f.cage_force, s);
            (
                f.power + p.power,
                f.axial_moment + p.axial_moment,
                p.slip_friction.re,
            )
        }
        Regime::Floating => {
            let p = ball.pocket(&omega, &f.cage_force, 1.0);
            (f.power, f.axial_moment, p.slip_friction.re)
        }
    };
    Point {
        omega,
        forces,
        power,
        axial,
        cage_force: f.cage_force,
        slip_friction,
    }
}

fn g3(f: &Smooth) -> Vector3<f64> {
    Vector3::new(f.grad[0], f.grad[1], f.grad[2])
}

fn h3(f: &Smooth) -> Matrix3<f64> {
    Matrix3::from_fn(|i, k| f.hess[i][k])
}

/// ∂∇f/∂ω_c (the mixed second derivatives).
fn mixed(f: &Smooth) -> Vector3<f64> {
    Vector3::new(f.hess[0][3], f.hess[1][3], f.hess[2][3])
}

/// Tolerances of one ball.
#[derive(Clone, Copy, Debug)]
struct Scales {
    /// |q| ≤ this × |ω| [N m].
    moment: f64,
    /// |F| ≤ this \[N\].
    force: f64,
}

impl Scales {
    fn of(ball: &BallForceModel) -> Self {
        Self {
            moment: TOLERANCE * ball.moment_scale(),
            force: TOLERANCE * ball.load_scale(),
        }
    }

    /// Constraint violation in units of the tolerances.
    fn violation(&self, p: &Point, regime: Regime) -> f64 {
        let q = p.axial.re.abs() / (self.moment * p.omega.norm());
        match regime {
            Regime::Wall(_) => q,
            Regime::Floating => q.max(p.cage_force.re.abs() / self.force),
        }
    }
}

/// The first-order optimality data of a feasible point.
#[derive(Clone, Copy, Debug)]
struct Optimality {
    /// Multipliers (λ of q, ν of F).
    multipliers: Vector2<f64>,
    /// Tangent basis (the first `dimension` columns).
    tangent: [Vector3<f64>; 2],
    dimension: usize,
    /// Zᵀ∇P.
    reduced_gradient: Vector2<f64>,
    /// Zᵀ ∇²L Z.
    reduced_hessian: Matrix2<f64>,
    /// ∇²L in ω.
    hessian: Matrix3<f64>,
    /// |∇P| in ω.
    gradient_norm: f64,
}

impl Optimality {
    fn stationarity(&self) -> f64 {
        self.reduced_gradient.norm() / self.gradient_norm.max(f64::MIN_POSITIVE)
    }

    /// At the feasible point `p`, with `correction` added to the reduced Hessian (the secant
    /// correction of [`minimise`], in the tangent basis).
    fn of(p: &Point, regime: Regime, correction: &Matrix2<f64>) -> Self {
        let gp = g3(&p.power);
        let a1 = g3(&p.axial);
        let a2 = g3(&p.cage_force);
        let (multipliers, tangent, dimension) = match regime {
            Regime::Wall(_) => {
                let lambda = -gp.dot(&a1) / a1.norm_squared().max(f64::MIN_POSITIVE);
                let n = a1.normalize();
                // Any vector not parallel to n, orthogonalised.
                let helper = if n.x.abs() < 0.6 {
                    Vector3::x()
                } else if n.y.abs() < 0.6 {
                    Vector3::y()
                } else {
                    Vector3::z()
                };
                let t1 = (helper - n * n.dot(&helper)).normalize();
                let t2 = n.cross(&t1);
                (Vector2::new(lambda, 0.0), [t1, t2], 2)
            }
            Regime::Floating => {
                let gram = Matrix2::new(a1.dot(&a1), a1.dot(&a2), a2.dot(&a1), a2.dot(&a2));
                let rhs = Vector2::new(-gp.dot(&a1), -gp.dot(&a2));
                let m = gram.lu().solve(&rhs).unwrap_or_else(Vector2::zeros);
                let t = a1.cross(&a2).normalize();
                (m, [t, Vector3::zeros()], 1)
            }
        };
        let hessian = analytic_hessian(p, regime, &multipliers);
        let mut reduced_gradient = Vector2::zeros();
        let mut reduced_hessian = Matrix2::identity();
        for i in 0..dimension {
            reduced_gradient[i] = tangent[i].dot(&gp);
            for k in 0..dimension {
                reduced_hessian[(i, k)] =
                    tangent[i].dot(&(hessian * tangent[k])) + correction[(i, k)];
            }
        }
        Self {
            multipliers,
            tangent,
            dimension,
            reduced_gradient,
            reduced_hessian,
            hessian,
            gradient_norm: gp.norm(),
        }
    }

    /// Whether the reduced Hessian is positive definite.
    fn is_minimum(&self) -> bool {
        self.negative_curvature().is_none()
    }

    /// The tangent direction of the most negative curvature, when the reduced Hessian has one
    /// below −10⁻⁸ of its largest eigenvalue (a saddle: the kinematics have passed a
    /// bifurcation, e.g. the yaw of a ball breaking the symmetry of its rolling).
    fn negative_curvature(&self) -> Option<Vector3<f64>> {
        match self.dimension {
            1 => {
                let h = self.reduced_hessian[(0, 0)];
                (h < -1e-8 * self.hessian.norm()).then_some(self.tangent[0])
            }
            _ => {
                let eigen = self.reduced_hessian.symmetric_eigen();
                let (k, lowest) = eigen.eigenvalues.argmin();
                let largest = eigen.eigenvalues.abs().max();
                (lowest < -1e-8 * largest).then(|| {
                    let v = eigen.eigenvectors.column(k);
                    self.tangent[0] * v[0] + self.tangent[1] * v[1]
                })
            }
        }
    }

    /// The tangent Newton step, negative curvature reflected (|eigenvalue|, floored).
    fn step(&self) -> Vector3<f64> {
        let delta = match self.dimension {
            1 => {
                let h = self.reduced_hessian[(0, 0)];
                let g = self.reduced_gradient[0];
                let h = h.abs().max(1e-12 * g.abs());
                Vector2::new(-g / h.max(f64::MIN_POSITIVE), 0.0)
            }
            _ => {
                let eigen = self.reduced_hessian.symmetric_eigen();
                let largest = eigen.eigenvalues.abs().max().max(f64::MIN_POSITIVE);
                let mut delta = Vector2::zeros();
                for i in 0..2 {
                    let v = eigen.eigenvectors.column(i);
                    let lam = eigen.eigenvalues[i].abs().max(1e-10 * largest);
                    delta -= v * (v.dot(&self.reduced_gradient) / lam);
                }
                delta
            }
        };
        self.tangent[0] * delta[0] + self.tangent[1] * delta[1]
    }
}

/// ∇²P + λ∇²q (+ ν∇²F) in ω from the per-node second derivatives.
fn analytic_hessian(p: &Point, regime: Regime, multipliers: &Vector2<f64>) -> Matrix3<f64> {
    let mut hessian = h3(&p.power) + h3(&p.axial) * multipliers[0];
    if regime == Regime::Floating {
        hessian += h3(&p.cage_force) * multipliers[1];
    }
    hessian
}

/// ∇P + λ∇q (+ ν∇F) in ω.
fn lagrangian_gradient(p: &Point, regime: Regime, multipliers: &Vector2<f64>) -> Vector3<f64> {
    let mut g = g3(&p.power) + g3(&p.axial) * multipliers[0];
    if regime == Regime::Floating {
        g += g3(&p.cage_force) * multipliers[1];
    }
    g
}

/// Leaves the saddle `p` along its direction of negative curvature `d`: the point 10⁻³|ω|
/// away on the side of lower power, put back onto the regime's constraints, if its power is
/// below `p`'s (None: no lower power on either side, a degenerate minimum whose curvature's
/// sign is the quadrature's).
fn leave_saddle(
    ball: &BallForceModel,
    p: &Point,
    d: Vector3<f64>,
    cage_speed: f64,
    regime: Regime,
    scales: &Scales,
) -> Option<Point> {
    let length = 1e-3 * p.omega.norm();
    [1.0, -1.0]
        .into_iter()
        .filter_map(|sign| {
            restore(
                ball,
                p.omega + d * (sign * length),
                cage_speed,
                regime,
                scales,
            )
        })
        .min_by(|a, b| a.power.re.total_cmp(&b.power.re))
        .filter(|q| q.power.re < p.power.re)
}

/// Back onto the regime's constraint manifold from `omega`.
fn restore(
    ball: &BallForceModel,
    omega: Vector3<f64>,
    cage_speed: f64,
    regime: Regime,
    scales: &Scales,
) -> Option<Point> {
    match regime {
        Regime::Wall(_) => along_ray(ball, omega, cage_speed, regime, scales),
        Regime::Floating => normal_newton(ball, omega, cage_speed, scales),
    }
}

/// The root of q along the ray of `omega`: Newton in g = |ω| with the exact slope
/// dq/dg = ê·∇q, bisection once the root is bracketed and Newton leaves the bracket.
fn along_ray(
    ball: &BallForceModel,
    omega: Vector3<f64>,
    cage_speed: f64,
    regime: Regime,
    scales: &Scales,
) -> Option<Point> {
    let mut g = omega.norm();
    if !(g > 0.0 && g.is_finite()) {
        return None;
    }
    let e = omega / g;
    let mut p = point_to(ball, omega, cage_speed, regime, Order::First);
    let mut order = Order::First;
    // The last magnitudes with q > 0 and q < 0.
    let (mut above, mut below): (Option<f64>, Option<f64>) = (None, None);
    let mut last_q: Option<f64> = None;
    for _ in 0..40 {
        let q = p.axial.re;
        if !q.is_finite() {
            return None;
        }
        let tolerance = scales.moment * g;
        if q.abs() <= tolerance {
            return Some(with_hessians(ball, p, order, cage_speed, regime));
        }
        if q > 0.0 {
            above = Some(g);
        } else {
            below = Some(g);
        }
        let slope = e.dot(&g3(&p.axial));
        let newton = g - q / slope;
        let next = match (above, below) {
            (Some(a), Some(b)) => {
                let (lo, hi) = (a.min(b), a.max(b));
                if newton.is_finite() && newton > lo && newton < hi {
                    newton
                } else {
                    0.5 * (lo + hi)
                }
            }
            _ if newton.is_finite() && slope < 0.0 => newton.clamp(0.7 * g, 1.4 * g),
            // q falls with |ω| beyond the root (the contacts brake a ball spinning too fast).
            _ if q > 0.0 => 1.2 * g,
            _ => g / 1.2,
        };
        if (next - g).abs() <= 1e-15 * g {
            return Some(with_hessians(ball, p, order, cage_speed, regime));
        }
        // The next point with the Hessians when Newton's quadratic convergence,
        // |q₊| ≈ |q|³/|q₋|², puts it within the tolerance: it is then the result.
        order = match last_q {
            Some(qp) if (q / qp).abs() < 0.5 && (q / qp).powi(2) * q.abs() < 0.1 * tolerance => {
                Order::Second
            }
            _ => Order::First,
        };
        last_q = Some(q);
        g = next;
        p = point_to(ball, e * g, cage_speed, regime, order);
    }
    None
}

/// `p` (evaluated to `order`) with the Hessians: as it is when it has them, else evaluated
/// again. The values do not depend on the order evaluated (the same sums), so predicting
/// the last point of a restoration and evaluating it with the Hessians at once changes no
/// number; it saves an evaluation per restoration.
fn with_hessians(
    ball: &BallForceModel,
    p: Point,
    order: Order,
    cage_speed: f64,
    regime: Regime,
) -> Point {
    if order == Order::Second {
        p
    } else {
        point(ball, p.omega, cage_speed, regime)
    }
}

/// Gauss–Newton on (q, F) = 0 in the normal space of their gradients, with backtracking on the
/// scaled violation.
fn normal_newton(
    ball: &BallForceModel,
    omega: Vector3<f64>,
    cage_speed: f64,
    scales: &Scales,
) -> Option<Point> {
    let regime = Regime::Floating;
    let mut p = point_to(ball, omega, cage_speed, regime, Order::First);
    let mut order = Order::First;
    let mut last_violation: Option<f64> = None;
    for _ in 0..30 {
        let violation = scales.violation(&p, regime);
        if !violation.is_finite() {
            return None;
        }
        if violation <= 1.0 {
            return Some(with_hessians(ball, p, order, cage_speed, regime));
        }
        let a1 = g3(&p.axial);
        let a2 = g3(&p.cage_force);
        let gram = Matrix2::new(a1.dot(&a1), a1.dot(&a2), a2.dot(&a1), a2.dot(&a2));
        let c = Vector2::new(p.axial.re, p.cage_force.re);
        let y = gram.lu().solve(&c)?;
        let mut step = -(a1 * y[0] + a2 * y[1]);
        let cap = 0.2 * p.omega.norm();
        if step.norm() > cap {
            step *= cap / step.norm();
        }
        // The full step (usually taken) is evaluated with the gradients, or with the
        // Hessians when the last fall of the violation, repeated quadratically, ends within
        // the tolerance; shorter trials with values only, the accepted one again with the
        // gradients.
        let full = match last_violation {
            Some(vp) if violation < 0.5 * vp && violation * (violation / vp).powi(2) < 0.1 => {
                Order::Second
            }
            _ => Order::First,
        };
        last_violation = Some(violation);
        let mut accepted = false;
        let mut t = 1.0;
        for attempt in 0..12 {
            let trial_order = if attempt == 0 { full } else { Order::Values };
            let trial = point_to(ball, p.omega + step * t, cage_speed, regime, trial_order);
            if scales.violation(&trial, regime) < violation {
                if attempt == 0 {
                    p = trial;
                    order = full;
                } else {
                    p = point_to(ball, trial.omega, cage_speed, regime, Order::First);
                    order = Order::First;
                }
                accepted = true;
                break;
            }
            t *= 0.5;
        }
        if !accepted {
            return None;
        }
    }
    None
}

/// The band, in units of the ball tolerances ([`TOLERANCE`] of the loads), within which a
/// pocket regime's sign condition counts as holding: 10³ · 10⁻¹⁰ = 10⁻⁷ of the loads, above
/// the quadrature sums' noise and far below any force reported.
const VALIDITY_BAND: f64 = 1e3;

/// The minimum of one smooth problem.
#[derive(Clone, Copy, Debug)]
struct RegimeMinimum {
    regime: Regime,
    point: Point,
    optimality: Optimality,
    iterations: usize,
    converged: bool,
    /// A minimum whose curvature is negative within the quadrature's resolution only.
    degenerate: bool,
}

impl RegimeMinimum {
    /// Residual: the worst of the constraints and the stationarity.
    fn residual(&self, ball: &BallForceModel) -> f64 {
        let p = &self.point;
        let eq3 = p.axial.re.abs() / (p.omega.norm() * ball.moment_scale());
        let mut r = eq3.max(self.optimality.stationarity());
        if self.regime == Regime::Floating {
            r = r.max(p.cage_force.re.abs() / ball.load_scale());
        }
        r
    }

    /// Whether the minimum is the physical pocket's: F of the wall's sign, or, floating, the
    /// multiplier of F = 0 within the friction's subdifferential; and a minimum, not a saddle.
    fn is_valid(&self, scales: &Scales) -> bool {
        if !self.converged || !(self.optimality.is_minimum() || self.degenerate) {
            return false;
        }
        // At the kink (F = 0 with the friction just mobilised) the wall's F and the float's
        // multiplier are both zero to the resolution of the quadrature sums (~10⁻⁸ of the
        // loads): each side's condition holds within that band (VALIDITY_BAND).
        match self.regime {
            Regime::Wall(s) => s * self.point.cage_force.re >= -VALIDITY_BAND * scales.force,
            Regime::Floating => {
                let [lambda, nu] = [
                    self.optimality.multipliers[0],
                    self.optimality.multipliers[1],
                ];
                let bound = self.point.slip_friction * (1.0 - lambda);
                bound > 0.0 && nu.abs() <= bound * (1.0 + VALIDITY_BAND * TOLERANCE)
            }
        }
    }
}

/// The minimum of one smooth problem from `start` (module docs). Where Coulomb-like stresses
/// (asperity friction, Eyring stress near its limit) turn the sliding direction around the
/// spin pole, the line integrals of the second derivatives of F and ω·M have a pole whose
/// principal value power minimisation's rule integrates (docs/model.md §7.2; until 2026-12-25
/// they were off by factors of 3–10 there); with shear heating the curvature is the
/// isothermal one. The Lagrangian's Hessian is therefore the analytic one plus a correction E
/// updated from the exact gradients
/// along the steps (Powell's symmetric Broyden update of a structured secant method,
/// Dennis & Schnabel 1983, §9.3): (H(ω_{k+1}) + E_{k+1}) s = ∇L_{k+1} − ∇L_k.
fn minimise(
    ball: &BallForceModel,
    start: Vector3<f64>,
    cage_speed: f64,
    regime: Regime,
    scales: &Scales,
) -> Option<RegimeMinimum> {
    if regime == Regime::Floating {
        return minimise_on_curve(ball, start, cage_speed, scales);
    }
    let mut correction = Matrix2::zeros();
    let mut p = restore(ball, start, cage_speed, regime, scales)?;
    let mut opt = Optimality::of(&p, regime, &correction);
    let done = |p: Point, opt: Optimality, iterations: usize| RegimeMinimum {
        regime,
        point: p,
        optimality: opt,
        iterations,
        converged: opt.stationarity() <= ACCEPTED,
        degenerate: false,
    };
    let mut escapes = 0;
    for iteration in 0..MAX_ITERATIONS {
        // As in [`minimise_sqp`]: a wall whose descent has crossed the kink well into the
        // other side has not the ball's minimum (the float starts from here).
        if let Regime::Wall(side) = regime
            && side * p.cage_force.re < -1e-3 * ball.load_scale()
        {
            let mut m = done(p, opt, iteration);
            m.converged = false;
            return Some(m);
        }
        if opt.stationarity() <= 1e-9 {
            // A saddle: leave it along the negative curvature, to the side of lower power.
            if let (Some(d), true) = (opt.negative_curvature(), escapes < 3) {
                escapes += 1;
                if let Some(q) = leave_saddle(ball, &p, d, cage_speed, regime, scales) {
                    p = q;
                    correction = Matrix2::zeros();
                    opt = Optimality::of(&p, regime, &correction);
                    continue;
                }
                // No lower power on either side, 10⁻³|ω| away: a degenerate minimum (the
                // curvature's sign is the quadrature's), kept as one.
                let mut m = done(p, opt, iteration);
                m.degenerate = true;
                return Some(m);
            }
            return Some(done(p, opt, iteration));
        }
        let mut step = opt.step();
        let cap = 0.05 * p.omega.norm();
        if step.norm() > cap {
            step *= cap / step.norm();
        }
        let slope = g3(&p.power).dot(&step);
        let mut t = 1.0;
        let mut accepted = None;
        for _ in 0..16 {
            if let Some(trial) = restore(ball, p.omega + step * t, cage_speed, regime, scales) {
                let trial_opt = Optimality::of(&trial, regime, &correction);
                let dp = trial.power.re - p.power.re;
                let armijo = dp <= 1e-4 * t * slope.min(0.0);
                // Near the minimum the power's quadrature sum varies by ~10⁻⁸ of itself
                // between neighbouring kinematics in ways its exact gradient does not follow:
                // there the reduced gradient, the equation being solved, is the merit.
                let flat = dp <= 1e-6 * p.power.re.abs()
                    && trial_opt.reduced_gradient.norm()
                        < (1.0 - 1e-4 * t) * opt.reduced_gradient.norm();
                if armijo || flat {
                    accepted = Some((trial, trial_opt));
                    break;
                }
            }
            t *= 0.5;
        }
        let Some((trial, trial_opt)) = accepted else {
            // No progress: at the resolution of the quadrature sums.
            return Some(done(p, opt, iteration));
        };
        // Secant correction of the reduced Hessian in the new tangent basis:
        // s = Zᵀ(ω₁ − ω₀), y = Zᵀ(∇L₁ − ∇L₀) with the new multipliers.
        let multipliers = trial_opt.multipliers;
        let dw = trial.omega - p.omega;
        let dg = lagrangian_gradient(&trial, regime, &multipliers)
            - lagrangian_gradient(&p, regime, &multipliers);
        let n = trial_opt.dimension;
        let mut sr = Vector2::zeros();
        let mut yr = Vector2::zeros();
        for i in 0..n {
            sr[i] = trial_opt.tangent[i].dot(&dw);
            yr[i] = trial_opt.tangent[i].dot(&dg);
        }
        let ss = sr.norm_squared();
        if ss > 1e-30 * dw.norm_squared().max(f64::MIN_POSITIVE) {
            let r = yr - trial_opt.reduced_hessian * sr;
            let mut update = (r * sr.transpose() + sr * r.transpose()) / ss
                - sr * sr.transpose() * (r.dot(&sr) / (ss * ss));
            if n == 1 {
                update = Matrix2::new(update[(0, 0)], 0.0, 0.0, 0.0);
            }
            if update.iter().all(|v| v.is_finite()) {
                correction += update;
            }
        }
        p = trial;
        opt = Optimality::of(&p, regime, &correction);
    }
    Some(done(p, opt, MAX_ITERATIONS))
}

/// The floating regime's minimum from `start`: on the curve q = 0, F = 0 (one dimension) the
/// root of the power's derivative along it, g = dP/ds = t·∇P (t the curve's unit tangent,
/// oriented continuously along the path), every point restored onto the curve by
/// [`normal_newton`]. Until g changes sign the steps go downhill along t, Newton's step with
/// the secant curvature of the last two points (else the analytic one) within a trust length
/// that starts at 0.25 % of |ω| and doubles while g keeps its sign (up to 5 %); then the
/// bracket (g < 0 at one end, > 0 at the other) holds a minimum, and the next point is the
/// chord's regula falsi point, Illinois variant (Dahlquist & Björck 1974, §6.2), restored.
/// The derivative is the merit, not the power: along this curve the power's quadrature sum
/// varies, between points 0.4 rad/s apart on a ball turning at 4 000 rad/s, by up to 3·10⁻⁵ of
/// itself in ways its exact gradient does not follow (the split 12 × 10 rule's power error
/// moving with the cuts), more than the power change the gradient predicts; a descent test on
/// the power values then stalled at a reduced gradient ~10⁻² of |∇P| (measured on the
/// combined-load 4PCBB-1234, 2026-12-25). The curvature reported is the secant's across the
/// last step where it is positive (else the analytic one), kept as the correction of the
/// reduced Hessian. A stationary point whose analytic curvature is negative and whose search
/// met no positive secant (a saddle, e.g. an unyawed floating ball past its bifurcation to
/// yawed rolling, which the exact Hessians of docs/model.md §7.2 reveal) is left along the
/// curve to the side of lower power, as [`minimise`] does on a wall ([`leave_saddle`]); with
/// no lower power either side it is kept as a degenerate minimum. (Tried on 2026-12-25, while
/// the Hessians of F and ω·M were still wrong at the pole lines, together with negative
/// secants kept as the curvature, a bracket dropped when its ends do not follow the tangent
/// and restored points rejected where the curve turns by more than 60°: a random bearing of
/// docs/model.md §8.4 failed then, seed 13 bearing 9.)
fn minimise_on_curve(
    ball: &BallForceModel,
    start: Vector3<f64>,
    cage_speed: f64,
    scales: &Scales,
) -> Option<RegimeMinimum> {
    let regime = Regime::Floating;
    let zero = Matrix2::zeros();
    let mut p = restore(ball, start, cage_speed, regime, scales)?;
    let mut opt = Optimality::of(&p, regime, &zero);
    let mut orientation = 1.0;
    // The bracket: the last points with g < 0 (the minimum lies ahead along t) and g > 0, and
    // which end the last point replaced (Illinois: an end kept twice has its g halved).
    let mut lower: Option<(Vector3<f64>, f64)> = None;
    let mut upper: Option<(Vector3<f64>, f64)> = None;
    let mut replaced: Option<bool> = None;
    let mut previous: Option<(Vector3<f64>, f64)> = None;
    let mut curvature: Option<f64> = None;
    let mut trust = 2.5e-3 * p.omega.norm();
    let mut escapes = 0;
    let done = |p: Point, opt: Optimality, iterations: usize, curvature: Option<f64>| {
        let mut correction = Matrix2::zeros();
        if let Some(c) = curvature {
            correction[(0, 0)] = c - opt.reduced_hessian[(0, 0)];
        }
        let optimality = Optimality::of(&p, regime, &correction);
        RegimeMinimum {
            regime,
            point: p,
            optimality,
            iterations,
            converged: optimality.stationarity() <= ACCEPTED,
            degenerate: false,
        }
    };
    for iteration in 0..MAX_ITERATIONS {
        let tangent = opt.tangent[0] * orientation;
        let g = opt.reduced_gradient[0] * orientation;
        if let Some((wp, gp)) = previous {
            let ds = tangent.dot(&(p.omega - wp));
            let secant = (g - gp) / ds;
            curvature = (secant.is_finite() && secant > 0.0).then_some(secant);
        }
        if opt.stationarity() <= 1e-9 {
            // A saddle (e.g. a ball rolling without yaw past the bifurcation to yawed rolling):
            // left along the curve, to the side of lower power, as in [`minimise`].
            // (Not where the search met a positive secant: its own evidence of a minimum.)
            if let (Some(d), true, None) = (opt.negative_curvature(), escapes < 3, curvature) {
                escapes += 1;
                if let Some(q) = leave_saddle(ball, &p, d, cage_speed, regime, scales) {
                    p = q;
                    opt = Optimality::of(&p, regime, &zero);
                    orientation = 1.0;
                    (lower, upper, replaced, previous, curvature) = (None, None, None, None, None);
                    continue;
                }
                // No lower power either side 10⁻³|ω| away: a degenerate minimum.
                let mut m = done(p, opt, iteration, curvature);
                m.degenerate = true;
                return Some(m);
            }
            return Some(done(p, opt, iteration, curvature));
        }
        let upper_side = g > 0.0;
        if upper_side {
            upper = Some((p.omega, g));
        } else {
            lower = Some((p.omega, g));
        }
        let next = match (lower, upper) {
            (Some((a, ga)), Some((b, gb))) => {
                if let Some(last) = replaced
                    && last == upper_side
                {
                    // The other end kept twice: its g halved.
                    if upper_side {
                        lower = Some((a, 0.5 * ga));
                    } else {
                        upper = Some((b, 0.5 * gb));
                    }
                }
                let (ga, gb) = (lower.map_or(ga, |l| l.1), upper.map_or(gb, |u| u.1));
                if (b - a).norm() <= 1e-13 * p.omega.norm() {
                    // A kink of the sums' derivative, not a stationary point.
                    return Some(done(p, opt, iteration, curvature));
                }
                a + (b - a) * (ga / (ga - gb))
            }
            _ => {
                let h = curvature.or_else(|| {
                    let analytic = opt.reduced_hessian[(0, 0)];
                    (analytic > 0.0).then_some(analytic)
                });
                let length = h.map_or(trust, |h| (g.abs() / h).min(trust));
                if let Some((wp, gp)) = previous
                    && gp * g > 0.0
                    && (p.omega - wp).norm() >= 0.5 * trust
                {
                    trust = (2.0 * trust).min(0.05 * p.omega.norm());
                }
                p.omega - tangent * (g.signum() * length)
            }
        };
        replaced = Some(upper_side);
        // Restored from the predicted point; a failed restoration halves the move.
        let mut moved = None;
        let mut delta = next - p.omega;
        for _ in 0..8 {
            if let Some(q) = restore(ball, p.omega + delta, cage_speed, regime, scales) {
                moved = Some(q);
                break;
            }
            delta *= 0.5;
        }
        let Some(q) = moved else {
            return Some(done(p, opt, iteration, curvature));
        };
        previous = Some((p.omega, g));
        p = q;
        opt = Optimality::of(&p, regime, &zero);
        orientation = opt.tangent[0].dot(&tangent).signum();
    }
    Some(done(p, opt, MAX_ITERATIONS, curvature))
}

/// The minimum of one smooth problem by sequential quadratic programming in the full space
/// (Nocedal & Wright 2006, §18.1–18.3): from ω, the Karush–Kuhn–Tucker step
/// [H A; Aᵀ 0](d, μ) = −(∇P, c) with H the Lagrangian's Hessian at the least-squares
/// multipliers (raised along the tangent space where its reduced form is not positive
/// definite), d capped at 25 % of |ω|, accepted by backtracking on the ℓ₁ merit
/// P + Σ ρ_i|c_i| (ρ_i = 2|μ_i| + …), or, within the power's quadrature noise, when the
/// residuals fall. One evaluation per iteration: the fast path from warm starts; [`minimise`]
/// (feasible steps) is the fallback.
fn minimise_sqp(
    ball: &BallForceModel,
    start: Vector3<f64>,
    cage_speed: f64,
    regime: Regime,
    scales: &Scales,
) -> Option<RegimeMinimum> {
    let m = regime.constraints();
    let zero = Matrix2::zeros();
    // Far from the constraints (a cold start), onto them first: |ω| is set by eq. (3) much
    // more sharply than its direction.
    let mut p = point(ball, start, cage_speed, regime);
    if scales.violation(&p, regime) > 1e6 {
        p = restore(ball, start, cage_speed, regime, scales).unwrap_or(p);
    }
    let mut rho = [0.0f64; 2];
    let mut correction = Matrix3::zeros();
    let residual =
        |p: &Point, opt: &Optimality| opt.stationarity().max(1e-9 * scales.violation(p, regime));
    let mut hard = 0;
    for iteration in 0..20 {
        if !(p.power.re.is_finite() && p.axial.re.is_finite()) {
            return None;
        }
        let opt = Optimality::of(&p, regime, &zero);
        let violation = scales.violation(&p, regime);
        // A wall whose descent has crossed the kink well into the other side: its minimum
        // is not the ball's (the float starts from here).
        if let Regime::Wall(side) = regime
            && side * p.cage_force.re < -1e-3 * ball.load_scale()
            && violation <= 1e3
        {
            return Some(RegimeMinimum {
                regime,
                point: p,
                optimality: opt,
                iterations: iteration,
                converged: false,
                degenerate: false,
            });
        }
        if violation <= 1.0 && opt.stationarity() <= 1e-9 {
            return Some(RegimeMinimum {
                regime,
                point: p,
                optimality: opt,
                iterations: iteration,
                converged: true,
                degenerate: false,
            });
        }
        // The Hessian (with the secant correction), positive definite on the tangent space.
        let mut h = analytic_hessian(&p, regime, &opt.multipliers) + correction;
        let lowest = match opt.dimension {
            1 => opt.reduced_hessian[(0, 0)],
            _ => opt.reduced_hessian.symmetric_eigenvalues().min(),
        };
        let scale = h.norm().max(f64::MIN_POSITIVE);
        if lowest <= 1e-6 * scale {
            let tau = 1e-6 * scale - lowest;
            for t in &opt.tangent[..opt.dimension] {
                h += t * t.transpose() * tau;
            }
        }
        let gradients = [g3(&p.axial), g3(&p.cage_force)];
        let values = [p.axial.re, p.cage_force.re];
        let mut k = SMatrix::<f64, 5, 5>::identity();
        let mut rhs = SVector::<f64, 5>::zeros();
        let gp = g3(&p.power);
        for i in 0..3 {
            for j in 0..3 {
                k[(i, j)] = h[(i, j)];
            }
            rhs[i] = -gp[i];
        }
        for c in 0..m {
            for i in 0..3 {
                k[(i, 3 + c)] = gradients[c][i];
                k[(3 + c, i)] = gradients[c][i];
            }
            k[(3 + c, 3 + c)] = 0.0;
            rhs[3 + c] = -values[c];
        }
        let solution = k.lu().solve(&rhs)?;
        let mut d = Vector3::new(solution[0], solution[1], solution[2]);
        let cap = 0.25 * p.omega.norm();
        if d.norm() > cap {
            d *= cap / d.norm();
        }
        for c in 0..m {
            rho[c] = rho[c].max(2.0 * solution[3 + c].abs() + 1e-12);
        }
        let merit = |q: &Point| {
            q.power.re
                + rho[0] * q.axial.re.abs()
                + if m > 1 {
                    rho[1] * q.cage_force.re.abs()
                } else {
                    0.0
                }
        };
        let phi = merit(&p);
        let slope = gp.dot(&d)
            - rho[0] * values[0].abs()
            - if m > 1 { rho[1] * values[1].abs() } else { 0.0 };
        let r0 = residual(&p, &opt);
        // Trials after the first are evaluated with values only and the accepted one again
        // with its derivatives; the noise test needs the trial's gradient.
        let acceptable = |trial: Point, t: f64, with_derivatives: bool| -> Option<Point> {
            if !trial.power.re.is_finite() {
                return None;
            }
            let decrease = merit(&trial) - phi;
            let armijo = decrease <= 1e-4 * t * slope.min(0.0);
            if !armijo && decrease > 1e-8 * p.power.re.abs() {
                return None;
            }
            let full = if with_derivatives {
                trial
            } else {
                point(ball, trial.omega, cage_speed, regime)
            };
            let noise =
                || residual(&full, &Optimality::of(&full, regime, &zero)) < (1.0 - 1e-4 * t) * r0;
            (armijo || noise()).then_some(full)
        };
        let mut t = 1.0;
        let mut accepted = None;
        for attempt in 0..6 {
            let order = if attempt == 0 {
                Order::Second
            } else {
                Order::Values
            };
            let trial = point_to(ball, p.omega + d * t, cage_speed, regime, order);
            if let Some(full) = acceptable(trial, t, attempt == 0) {
                accepted = Some(full);
                break;
            }
            if attempt == 0 && trial.power.re.is_finite() {
                // The second-order correction against the Maratos effect (Nocedal & Wright
                // 2006, §18.3): the full step corrected by the least-norm step back onto the
                // constraints' linearisation, −A(AᵀA)⁻¹c(ω + d).
                let c = [trial.axial.re, trial.cage_force.re];
                let correction = match m {
                    1 => gradients[0] * (-c[0] / gradients[0].norm_squared()),
                    _ => {
                        let (a1, a2) = (gradients[0], gradients[1]);
                        let gram = Matrix2::new(a1.dot(&a1), a1.dot(&a2), a2.dot(&a1), a2.dot(&a2));
                        gram.lu()
                            .solve(&Vector2::new(c[0], c[1]))
                            .map_or_else(Vector3::zeros, |y| -(a1 * y[0] + a2 * y[1]))
                    }
                };
                let corrected = point_to(
                    ball,
                    p.omega + d + correction,
                    cage_speed,
                    regime,
                    Order::Values,
                );
                if let Some(full) = acceptable(corrected, 1.0, false) {
                    accepted = Some(full);
                    break;
                }
            }
            t *= 0.5;
        }
        let next = accepted?;
        // Repeatedly short steps: the model is poor here; the feasible method takes over.
        if t < 0.2 {
            hard += 1;
            if hard >= 3 {
                return None;
            }
        }
        // Powell's symmetric Broyden update of the correction: (H(ω₁) + E₁) s = ∇L₁ − ∇L₀
        // with the new multipliers (Dennis & Schnabel 1983, §9.3).
        let multipliers = Optimality::of(&next, regime, &zero).multipliers;
        let step = next.omega - p.omega;
        let y = lagrangian_gradient(&next, regime, &multipliers)
            - lagrangian_gradient(&p, regime, &multipliers);
        let ss = step.norm_squared();
        if ss > 0.0 {
            let r = y - (analytic_hessian(&next, regime, &multipliers) + correction) * step;
            let update = (r * step.transpose() + step * r.transpose()) / ss
                - step * step.transpose() * (r.dot(&step) / (ss * ss));
            if update.iter().all(|v| v.is_finite()) {
                correction += update;
            }
        }
        p = next;
    }
    None
}

/// The pocket regime's minimum from `start`: the remembered regime first; after a wall whose
/// minimum lies across the kink, the float; after a float whose multiplier leaves the friction's
/// bound, the wall it points to (ν > c(1 − λ): the front wall lowers the power), then the other.
fn local_minimum(
    ball: &BallForceModel,
    start: Vector3<f64>,
    cage_speed: f64,
    hint: PocketRegime,
    scales: &Scales,
) -> (Option<RegimeMinimum>, usize) {
    let first_wall = {
        let (forces, _) = ball.functions(&start, cage_speed, Order::Values);
        if forces.cage_force < 0.0 { -1.0 } else { 1.0 }
    };
    let mut queue: std::collections::VecDeque<Regime> = match hint {
        PocketRegime::Floating => [Regime::Floating].into(),
        PocketRegime::Wall(s) => [Regime::Wall(s), Regime::Floating].into(),
        PocketRegime::Unknown => [Regime::Wall(first_wall), Regime::Floating].into(),
    };
    let mut tried: Vec<Regime> = Vec::new();
    let mut best_effort: Option<RegimeMinimum> = None;
    let mut iterations = 0;
    let mut float_start = start;
    let mut deferred = false;
    while let Some(regime) = queue.pop_front() {
        if tried.contains(&regime) {
            continue;
        }
        tried.push(regime);
        let from = if regime == Regime::Floating {
            float_start
        } else {
            start
        };
        let sqp = minimise_sqp(ball, from, cage_speed, regime, scales)
            .filter(|m| m.optimality.is_minimum());
        // From a start of control by a contact (no regime known), a float the SQP does not
        // take to a minimum (mostly a saddle: unyawed rolling past its yaw bifurcation) waits
        // until the other wall has been tried, and the feasible method follows only if that
        // wall has no valid minimum either. On the combined-load 4PCBB-1234 point those
        // floats took their descent far along the curve to a minimum whose pocket multiplier
        // lay outside the friction's bound by a factor of 50–150, the other wall's minimum
        // then being the ball's: 2 150 of 9 300 ball evaluations (now 7 700 in all, the same
        // state). (Trying the other wall before every such float, also one the SQP takes to
        // its minimum at once, costs the pure thrust 26 % more.)
        if sqp.is_none()
            && regime == Regime::Floating
            && hint == PocketRegime::Unknown
            && !deferred
            && !tried.contains(&Regime::Wall(-first_wall))
        {
            deferred = true;
            tried.pop();
            queue.push_front(Regime::Floating);
            queue.push_front(Regime::Wall(-first_wall));
            continue;
        }
        let found = sqp.or_else(|| minimise(ball, from, cage_speed, regime, scales));
        match found {
            Some(m) => {
                iterations += m.iterations;
                if m.is_valid(scales) {
                    return (Some(m), iterations);
                }
                match regime {
                    Regime::Wall(_) => {
                        // The descent ended across the kink: the float starts there.
                        float_start = m.point.omega;
                        queue.push_back(Regime::Floating);
                        queue.push_back(Regime::Wall(-first_wall));
                    }
                    Regime::Floating => {
                        let side = if m.converged && m.optimality.multipliers[1] < 0.0 {
                            -1.0
                        } else if m.converged {
                            1.0
                        } else {
                            first_wall
                        };
                        queue.push_back(Regime::Wall(side));
                        queue.push_back(Regime::Wall(-side));
                    }
                }
                if best_effort.is_none_or(|b| m.residual(ball) < b.residual(ball)) {
                    best_effort = Some(m);
                }
            }
            None => {
                if regime == Regime::Floating {
                    queue.push_back(Regime::Wall(first_wall));
                    queue.push_back(Regime::Wall(-first_wall));
                } else {
                    queue.push_back(Regime::Floating);
                }
            }
        }
    }
    (
        best_effort.map(|mut m| {
            m.converged = false;
            m
        }),
        iterations,
    )
}

pub(super) fn solve(ball: &BallForceModel, cage_speed: f64, start: BallStart) -> BallKinematics {
    let scales = Scales::of(ball);
    let mut starts: Vec<KnownMinimum> = vec![(start.omega, start.pocket)];
    if start.global {
        // The global search also revisits the other minima known from earlier solves; a
        // warm solve follows its own branch only (the cage solve checks the other branches
        // at its root).
        starts.extend(start.known.iter().flatten().copied());
        if start.discover {
            starts.extend(
                ball.contact_control_starts(cage_speed)
                    .into_iter()
                    .map(|w| (w, PocketRegime::Unknown)),
            );
        }
    }
    // Starts closer than 10⁻⁹|ω| to an earlier one (the contact-control start is often the
    // warm start itself) are solved once.
    let mut distinct: Vec<KnownMinimum> = Vec::with_capacity(starts.len());
    for s in starts {
        if !distinct
            .iter()
            .any(|d| d.1 == s.1 && (d.0 - s.0).norm() <= 1e-9 * s.0.norm())
        {
            distinct.push(s);
        }
    }
    let starts = distinct;
    // The valid minima found (distinct), and the best effort.
    let mut found: Vec<RegimeMinimum> = Vec::new();
    let mut fallback: Option<RegimeMinimum> = None;
    let mut iterations = 0;
    // The starts are independent: solved in parallel (a pure-thrust bearing has one ball
    // solve for all its balls, which would otherwise leave the other cores idle), the results
    // then taken in order, as a serial loop would (the same numbers).
    let results: Vec<(Option<RegimeMinimum>, usize)> = starts
        .par_iter()
        .map(|&(omega, hint)| local_minimum(ball, omega, cage_speed, hint, &scales))
        .collect();
    for (result, n) in results {
        iterations += n;
        let Some(m) = result else {
            continue;
        };
        if m.converged {
            let same = |b: &RegimeMinimum| {
                b.regime == m.regime
                    && (b.point.omega - m.point.omega).norm() <= 1e-6 * m.point.omega.norm()
            };
            if !found.iter().any(same) {
                found.push(m);
            }
        } else if fallback.is_none_or(|b| m.residual(ball) < b.residual(ball)) {
            fallback = Some(m);
        }
    }
    if found.is_empty() && !(start.global && start.discover) {
        // A warm start (or a search of the known minima only) that found no valid minimum
        // (it may have been carried into another basin): the global search.
        let mut k = solve(
            ball,
            cage_speed,
            BallStart {
                global: true,
                discover: true,
                pocket: PocketRegime::Unknown,
                ..start
            },
        );
        k.iterations += iterations;
        return k;
    }
    found.sort_by(|a, b| a.point.forces.power.total_cmp(&b.point.forces.power));
    let mut known = if start.global {
        [None; KNOWN_MINIMA]
    } else {
        start.known
    };
    if start.global {
        for (slot, m) in known.iter_mut().zip(found.iter().skip(1)) {
            *slot = Some((m.point.omega, m.regime.pocket()));
        }
    }
    let Some(m) = found.first().copied().or(fallback) else {
        return failed(ball, cage_speed, start.omega, iterations);
    };
    let mut k = finish(ball, &m, iterations);
    k.known = known;
    k
}

fn failed(
    ball: &BallForceModel,
    cage_speed: f64,
    omega: Vector3<f64>,
    iterations: usize,
) -> BallKinematics {
    let mut k = super::given(ball, cage_speed, omega);
    k.iterations = iterations;
    k.residual = f64::INFINITY;
    k.converged = false;
    k
}

/// The result, with the sensitivity from the KKT system.
fn finish(ball: &BallForceModel, m: &RegimeMinimum, iterations: usize) -> BallKinematics {
    let p = &m.point;
    let opt = &m.optimality;
    let constraints = m.regime.constraints();
    // [H A; Aᵀ 0] (dω, dμ) = −(∂∇L/∂ω_c, ∂c/∂ω_c); unused rows are the identity.
    let mut k = SMatrix::<f64, 5, 5>::identity();
    let mut rhs = SVector::<f64, 5>::zeros();
    let gradients = [g3(&p.axial), g3(&p.cage_force)];
    let mut mixed_l = mixed(&p.power) + mixed(&p.axial) * opt.multipliers[0];
    let derivatives = [p.axial.grad[3], p.cage_force.grad[3]];
    if m.regime == Regime::Floating {
        mixed_l += mixed(&p.cage_force) * opt.multipliers[1];
    }
    for i in 0..3 {
        for j in 0..3 {
            k[(i, j)] = opt.hessian[(i, j)];
        }
        rhs[i] = -mixed_l[i];
    }
    for c in 0..constraints {
        for i in 0..3 {
            k[(i, 3 + c)] = gradients[c][i];
            k[(3 + c, i)] = gradients[c][i];
        }
        k[(3 + c, 3 + c)] = 0.0;
        rhs[3 + c] = -derivatives[c];
    }
    let solved = k
        .lu()
        .solve(&rhs)
        .filter(|x| x.iter().all(|v| v.is_finite()));
    let sensitivity = solved.map_or_else(Vector3::zeros, |x| Vector3::new(x[0], x[1], x[2]));
    // The physical pocket's load on the cage.
    let wall = match m.regime {
        Regime::Wall(s) => s,
        Regime::Floating => 1.0,
    };
    let pocket = ball.pocket(&p.omega, &p.cage_force, wall);
    let cage = CageLoad::of(&pocket, &sensitivity);
    // Where the regime ends, to first order in ω_c: a wall where F_CBC reaches 0; the float
    // where ν reaches ±c(1 − λ) (ν' and λ' from the same system, c' from ω').
    let regime_change = match (m.regime, solved) {
        (Regime::Wall(_), _) => {
            let slope = cage.force_slope.z;
            let shift = -p.cage_force.re / slope;
            if shift.is_finite() {
                shift
            } else {
                f64::INFINITY
            }
        }
        (Regime::Floating, Some(x)) => {
            let [lambda, nu] = [opt.multipliers[0], opt.multipliers[1]];
            let (d_lambda, d_nu) = (x[3], x[4]);
            let c = p.slip_friction;
            let xr = p.omega.x.hypot(p.omega.y);
            let dc = if xr > 0.0 {
                c * (p.omega.x * sensitivity.x + p.omega.y * sensitivity.y) / (xr * xr)
            } else {
                0.0
            };
            let bound = c * (1.0 - lambda);
            let d_bound = dc * (1.0 - lambda) - c * d_lambda;
            [1.0, -1.0]
                .into_iter()
                .map(|side| (side * bound - nu) / (d_nu - side * d_bound))
                .filter(|v| v.is_finite())
                .min_by(|a, b| a.abs().total_cmp(&b.abs()))
                .unwrap_or(f64::INFINITY)
        }
        _ => f64::INFINITY,
    };
    BallKinematics {
        omega: p.omega,
        pocket: m.regime.pocket(),
        forces: p.forces,
        sensitivity,
        regime_change,
        cage,
        iterations,
        residual: m.residual(ball),
        converged: m.converged && m.residual(ball) <= ACCEPTED,
        known: [None; KNOWN_MINIMA],
    }
}

// The benches' inputs, for the tests.
#[cfg(test)]
#[path = "../../../benches/common.rs"]
mod inputs;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::SolverOptions;
    use crate::quasi_dynamic::KinematicHypothesis;
    use crate::traction::Quadrature;

    /// The floating minimum of the first ball of the combined-load 4PCBB-1234 of the benches
    /// (race-control geometry, ω_c = 461.950739 rad/s, split 12 × 10: the search rule), where
    /// the power's sums are rough along the floating curve (see
    /// [`minimise_on_curve`]), reached on the curve from starts 0.3–40 rad/s away in yaw and
    /// 0.2 % away in magnitude (the feasible descent on the power values used before
    /// 2026-12-25 stalled from 2.1 rad/s at a stationarity of 8·10⁻³, 50 iterations; this test
    /// then fails). The reference is the minimum of the full-space method
    /// ([`minimise_sqp`], Karush–Kuhn–Tucker steps from the minimum's neighbourhood), a
    /// different path to the same point: both are converged (stationarity ≤ 10⁻⁸ of |∇P|), so
    /// 10⁻⁶ of |ω_b| is far above their differences and far below any kinematic difference
    /// reported.
    #[test]
    fn a_floating_ball_reaches_its_minimum_on_the_curve() {
        let mut p = super::inputs::quasi_dynamic_1234(
            [10_000.0, 5_000.0, 0.0, 0.0, 0.0],
            KinematicHypothesis::PowerMinimisation,
        );
        let mut options = *p.options();
        options.tribology.quadrature = Quadrature::split(12, 10);
        p = p.with_options(options).expect("valid options");
        let qs = p.quasi_static().solve(&SolverOptions::default());
        assert!(qs.status.converged(), "{:?}", qs.status);
        let balls = p.ball_models(&qs);
        let (ball, w) = (&balls[0], 461.950739);
        let scales = Scales::of(ball);
        let reference = minimise_sqp(
            ball,
            Vector3::new(-3661.17, 1747.23, 0.0),
            w,
            Regime::Floating,
            &scales,
        )
        .filter(|m| m.converged && m.is_valid(&scales))
        .expect("the full-space method converges next to the minimum")
        .point
        .omega;
        for (yaw, magnitude) in [
            (2.1, 1.0),
            (-2.1, 1.0),
            (5.0, 1.002),
            (-0.3, 0.998),
            (40.0, 1.0),
        ] {
            let start = (reference + Vector3::new(0.0, 0.0, yaw)) * magnitude;
            let m = minimise_on_curve(ball, start, w, &scales).expect("restored onto the curve");
            assert!(
                m.converged && m.is_valid(&scales),
                "from yaw {yaw}: stationarity {:.3e}",
                m.optimality.stationarity()
            );
            let off = (m.point.omega - reference).norm() / reference.norm();
            assert!(off < 1e-6, "from yaw {yaw}: {off:.3e} from the reference");
            assert!(
                m.iterations <= 15,
                "from yaw {yaw}: {} iterations",
                m.iterations
            );
        }
    }

    /// The curvature of the power along the floating curve at its minimum, from the analytic
    /// Hessians (Zᵀ∇²L Z, with the Hessians of ω·M and F_CBC weighted by their multipliers),
    /// against an independent value: the secant of the reduced gradient between the points
    /// ±0.1 rad/s along the curve with a 48 × 40 rule (only first derivatives, at points restored
    /// onto the curve). The combined-load 4PCBB-1234 at 10 000 rpm, ball 1 floating: reference
    /// 0.015148 W s²; the analytic value with the default 12 × 10 rule is 0.015140 (5·10⁻⁴; 5 %
    /// asserted, the secant's own error over its 0.2 rad/s and the rule's being ≲ 1 %). The
    /// curvature is a small difference of large terms (0.08 from ∇²P, +0.19 from λ∇²q, −0.25
    /// from ν∇²F): before the pole lines were mirrored (docs/model.md §7.2) the
    /// principal-value Hessians of ω·M and F_CBC were off by factors of 3–10 and this value was
    /// 0.095, six times too large (and of either sign along the coupling), so that the solver's
    /// Newton steps and the cage torque's slope were wrong.
    #[test]
    fn the_curvature_along_the_floating_curve_is_exact() {
        let base = super::inputs::quasi_dynamic_1234(
            [10_000.0, 5_000.0, 0.0, 0.0, 0.0],
            KinematicHypothesis::PowerMinimisation,
        );
        // (the analytic curvature, the secant curvature) with `rule`.
        let curvatures = |rule: Quadrature| {
            let mut options = *base.options();
            options.tribology.quadrature = rule;
            let p = base.clone().with_options(options).expect("valid options");
            let qs = p.quasi_static().solve(&SolverOptions::default());
            assert!(qs.status.converged(), "{:?}", qs.status);
            let balls = p.ball_models(&qs);
            let (ball, w) = (&balls[0], 461.950739);
            let scales = Scales::of(ball);
            let m = minimise_on_curve(ball, Vector3::new(-3661.17, 1747.23, 0.0), w, &scales)
                .filter(|m| m.converged && m.is_valid(&scales))
                .expect("the floating minimum");
            let zero = Matrix2::zeros();
            let opt = Optimality::of(&m.point, Regime::Floating, &zero);
            let t = opt.tangent[0];
            let along = |h: f64| {
                let q = restore(ball, m.point.omega + t * h, w, Regime::Floating, &scales)
                    .expect("restored onto the curve");
                let o = Optimality::of(&q, Regime::Floating, &zero);
                (
                    t.dot(&q.omega),
                    o.reduced_gradient[0] * o.tangent[0].dot(&t).signum(),
                )
            };
            let ((s1, g1), (s0, g0)) = (along(0.1), along(-0.1));
            (opt.reduced_hessian[(0, 0)], (g1 - g0) / (s1 - s0))
        };
        let analytic = curvatures(Quadrature::DEFAULT).0;
        let reference = curvatures(Quadrature::split(48, 40)).1;
        assert!(
            (analytic - reference).abs() <= 0.05 * reference,
            "analytic {analytic:.5e} against {reference:.5e}"
        );
    }
}
