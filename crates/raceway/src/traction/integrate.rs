//! The traction integral of one contact: the shear stresses integrated over the (truncated)
//! contact ellipse (docs/model.md §7.2), with the exact derivatives the kinematic solvers need.
//!
//! ## Coordinates and the sliding field
//! ξ = a sin χ across the rolling direction, ζ = b cos χ sin φ along it, so that
//! dA = ab cos²χ cos φ dχ dφ and the Hertz pressure p = p_max cos χ cos φ are smooth. On a line
//! of constant ξ the surface normal ν is fixed (the deformed surface is a cylinder about e_t),
//! and in the tangent basis (ŵ, e_t), ŵ = ν × e_t, the sliding velocity is
//! v = (v₀w + ζ ω_s, v₀t): only its ŵ component varies, at the rate of the spin ω_s about ν.
//! Every component is a linear form in x = (ω_x, ω_r, ω_t, ω_c) (the ball's angular velocity
//! relative to the cage, and the cage speed, through the race speed ω_ring − ω_c).
//!
//! ## Quadrature ([`QuadratureScheme::Split`], the default)
//! The integrand is not smooth where the sliding reverses: along a line, the direction of v
//! turns through 180° around ζ* = −v₀w/ω_s within a width δ = |v₀t/ω_s|; across lines, the
//! line integrals have a logarithmic kink where v₀t(ξ) = 0 (the spin pole, or Heathcote's
//! lines of pure rolling), and the viscosity has a kink at the glass-transition pressure. A
//! tensor Gauss rule converges like 1/n on such integrands (a 96 × 96 rule is still up to 13 %
//! off in force on the hard contacts of the paper's bearings, 18 % with a data-sheet oil). The
//! split rule puts the cuts there: χ is cut at the zeros of v₀t(ξ) (bracketed on 16 samples,
//! refined by Illinois) and at the lines whose peak fluid pressure is the glass pressure; each
//! line's φ at ζ* (with the nodes next to it graded by φ = φ* ± δ_φ sinh t,
//! δ_φ = δ/(b cos χ cos φ*)) and at the glass pressure; every piece gets its own Gauss–Legendre
//! rule. Against a 600 × 450 split reference (itself converged to 1e-11 on these contacts),
//! over the contacts of both paper bearings at light and heavy load and low and high speed,
//! each in race control, pitched by 1°, yawed by 0.5° and spun 0.3 % fast, the default 12 × 10
//! points per piece is within 0.34 % in force and moment and 0.09 % in power with Houpert shear
//! (10 × 8: 0.35 % and 0.28 %; 16 × 12: 0.03 % and 0.02 %). The test `quadrature_convergence` of
//! the case crate asserts the criterion (0.5 % and 0.2 %) on 896 such contacts, also under
//! combined load, against a 72 × 60 split rule (itself within 7·10⁻⁷ of 96 × 80): Houpert
//! 0.34 % and 0.09 %, the Newtonian law (a check law, its stress uncapped) 0.09 % and 0.05 %,
//! with shear heating 0.31 % and 0.07 %, with a Roelands data-sheet oil 0.15 % and 0.02 %. The
//! centre cut's blend is set by the viscosity at the fluid's share of the pressure: set by the
//! contact pressure, it missed the viscosity's steep rise just below the glass pressure in mixed
//! films, and the Newtonian force of the yawed inner contact of the 4PCBB-13 at 6 kN,
//! 10 000 rpm was 23 % off.
//!
//! ## Derivatives
//! The cuts and node positions follow the kinematics, so the quadrature sum is not a fixed
//! linear combination of the integrand; but the integrand is continuous across every cut, so
//! the derivative of the integral is the integral of the derivative (no boundary terms), which
//! is what is evaluated, with the same nodes: ∂/∂x of the force, the moment and the power, and
//! the Hessians of the power and of the components of force and moment along given axes.
//! Per node they follow from the local derivatives of f = −σ(s, h) v/s and π = σ s with
//! respect to v (2-D, s = |v|), the central film h and the fluid share ψ (σ the viscous plus
//! asperity stress); the lines accumulate their ζ-moments, which the linear forms map to x.
//! The second derivatives include every term in v, h and ψ (through the fluid pressure ψp of the
//! viscosity and the limiting stress, and the asperity share 1 − ψ); with shear heating they use
//! the isothermal curvature of the heated stress (exact first derivatives).
//!
//! ## Principal values at the pole lines
//! The node force is f = −∇_v W(s), W′ = σ (the dissipation potential), so its second
//! derivatives are the third derivatives of W. Where a Coulomb-like stress (asperity friction,
//! a capped Eyring stress) keeps its magnitude as the sliding vanishes, W_ttt ≈ −3σ v_t v_w²/s⁵
//! near the spin pole, and its integral along a line is ≈ −2σ*/(|ω_s| v₀t(ξ)): a pole
//! 1/(ξ − ξ*), odd across the pole line ξ* where the spin pole lies inside the ellipse (the
//! power's second derivatives, ∝ 1/s, only have an integrable logarithmic peak). The Hessians of
//! the force and the moment are its principal value, which a rule graded differently on the two
//! sides of the cut misses: with 12 × 10 points the Hessians of ω·M and of the pocket force
//! along the yaw of a floating ball of the combined-load 4PCBB-1234 were off by factors of 3–10
//! at every order (48 × 40 as much), the power's within 10⁻³. So, for a rule with
//! [`Quadrature::principal_values`] (power minimisation's), the two parts next to a pole
//! cut are made mirror images (`Cuts::pieces`), with the weight `pole_weight` (full where
//! the spin pole's Hertz pressure is a tenth of the peak, none outside the ellipse, where the
//! line integrals are smooth, so that the rule is continuous): the diagonals of those Hessians
//! then agree with difference quotients of the gradients to ≤ 3.3 % and the power's curvature
//! along a floating ball's constraint curve to 5·10⁻⁴ (tests `ball_derivatives` of the case
//! crate and `the_curvature_along_the_floating_curve_is_exact`), and the values stay within
//! the criterion above (force 0.34 %, moment 0.12 %, power 0.09 % on the same 896 contacts).

use super::{ContactPatch, FilmState, SurfaceVelocities, TractionResult};
use crate::lubricant::shear::{StressDerivatives, asinh_positive, heated_shear_stress};
use crate::lubricant::{Lubricant, ShearLaw, Viscosity};
use nalgebra::{Matrix2, Matrix3x4, Matrix4, Vector2, Vector3, Vector4};
use std::f64::consts::FRAC_PI_2;
use std::sync::OnceLock;

/// How the contact ellipse is divided for Gauss–Legendre quadrature.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum QuadratureScheme {
    /// Cut at the sliding reversal, the pole lines and the glass pressure (module docs).
    #[default]
    Split,
    /// One tensor rule over the whole ellipse (converges slowly in spinning contacts; for
    /// comparisons).
    Tensor,
}

/// Quadrature of the traction integral: the scheme and the points per piece across (χ) and
/// along (φ) the rolling direction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Quadrature {
    /// Scheme.
    pub scheme: QuadratureScheme,
    /// Points across the rolling direction, per piece.
    pub transverse: usize,
    /// Points along the rolling direction, per piece.
    pub rolling: usize,
    /// Split rules: mirror the parts next to the pole cuts where the spin pole lies inside the
    /// ellipse, so that the second derivatives of the force and the moment are their principal
    /// values (module docs). Power minimisation, which steers by those Hessians, sets it; it
    /// adds a part per such cut, which the other hypotheses (values and first derivatives
    /// only) do not need.
    pub principal_values: bool,
}

impl Quadrature {
    /// The default split rule, 12 × 10 points per piece: the least order that meets 0.5 % in
    /// force and moment and 0.2 % in power with Houpert shear on the hard contacts (module docs;
    /// 10 × 8 is 0.28 % off in power on one of them).
    pub const DEFAULT: Self = Self::split(12, 10);

    /// A split rule with `transverse` × `rolling` points per piece.
    pub const fn split(transverse: usize, rolling: usize) -> Self {
        Self {
            scheme: QuadratureScheme::Split,
            transverse,
            rolling,
            principal_values: false,
        }
    }

    /// A tensor rule of `transverse` × `rolling` points.
    pub const fn tensor(transverse: usize, rolling: usize) -> Self {
        Self {
            scheme: QuadratureScheme::Tensor,
            transverse,
            rolling,
            principal_values: false,
        }
    }

    /// The same rule, with the principal values of the Hessians or without.
    pub const fn with_principal_values(self, principal_values: bool) -> Self {
        Self {
            principal_values,
            ..self
        }
    }
}

impl Default for Quadrature {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Largest number of points per piece (and of a tensor rule).
pub const MAX_POINTS: usize = 600;

type NodesAndWeights = (Vec<f64>, Vec<f64>);

/// Gauss–Legendre nodes and weights on [−1, 1] (gauss-quad, Bogaert's algorithm), cached per
/// order (2 ≤ n ≤ [`MAX_POINTS`]).
fn gauss_legendre(n: usize) -> &'static NodesAndWeights {
    const CACHED: usize = MAX_POINTS + 1;
    static RULES: OnceLock<Vec<OnceLock<NodesAndWeights>>> = OnceLock::new();
    let rules = RULES.get_or_init(|| (0..CACHED).map(|_| OnceLock::new()).collect());
    let n = n.clamp(2, CACHED - 1);
    rules[n].get_or_init(|| match gauss_quad::GaussLegendre::new(n) {
        Ok(rule) => (
            rule.nodes().copied().collect(),
            rule.weights().copied().collect(),
        ),
        Err(_) => (vec![0.0], vec![2.0]),
    })
}

/// The variation of the film with the kinematic unknowns x = (ω_x, ω_r, ω_t, ω_c).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FilmSensitivity {
    /// ∂h_cen/∂x [m per unit of x].
    pub d_thickness: Vector4<f64>,
    /// ∂²h_cen/∂x².
    pub d2_thickness: Matrix4<f64>,
    /// ∂ψ_f/∂x.
    pub d_fluid_share: Vector4<f64>,
    /// ∂²ψ_f/∂x².
    pub d2_fluid_share: Matrix4<f64>,
}

/// Which derivatives to compute.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Derivatives {
    /// Values only.
    None,
    /// ∂/∂x of force, moment and power.
    First,
    /// Also the Hessians of the power, of the moment along `moment_axis` and of the force
    /// along `force_axis`.
    Second {
        /// Axis of the moment component whose Hessian is wanted.
        moment_axis: Vector3<f64>,
        /// Axis of the force component whose Hessian is wanted.
        force_axis: Vector3<f64>,
    },
}

/// The integrals of one contact with their derivatives with respect to
/// x = (ω_x, ω_r, ω_t, ω_c) (zero where not asked for).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactIntegral {
    /// Forces, moment, powers and area.
    pub values: TractionResult,
    /// ∂F/∂x of the total (viscous + asperity) force.
    pub d_force: Matrix3x4<f64>,
    /// ∂M/∂x of the moment about the ball centre.
    pub d_moment: Matrix3x4<f64>,
    /// ∂P/∂x of the total dissipated power.
    pub d_power: Vector4<f64>,
    /// ∂²P/∂x².
    pub d2_power: Matrix4<f64>,
    /// ∂²(e·M)/∂x² for the requested moment axis e.
    pub d2_moment_along: Matrix4<f64>,
    /// ∂²(a·F)/∂x² for the requested force axis a.
    pub d2_force_along: Matrix4<f64>,
}

/// Integrates the shear stresses over the contact ellipse (docs/model.md §7.2–7.3): values
/// only. See [`integrate_with`].
pub fn integrate(
    patch: &ContactPatch,
    motion: &SurfaceVelocities,
    film: &FilmState,
    lubricant: &Lubricant,
    quadrature: Quadrature,
) -> TractionResult {
    integrate_with(
        patch,
        motion,
        film,
        None,
        lubricant,
        quadrature,
        Derivatives::None,
        None,
    )
    .values
}

/// Integrates the shear stresses over the contact ellipse, with derivatives.
///
/// At each node: v_s from the kinematics, projected on the local tangent plane; the fluid
/// pressure ψ_f p and the shear rate |v_s|/h_cen give the lubricant shear stress τ (the
/// lubricant's [`crate::lubricant::ShearModel`]); the asperities carry (1 − ψ_f) p with
/// friction μ_a; both oppose the ball's sliding. `sensitivity` gives how h_cen and ψ_f vary
/// with x (None: they are constants). `placement` places the cuts and nodes for another motion
/// and film than `motion` and `film` (tests freeze the nodes with it; None: these).
#[allow(clippy::too_many_arguments)]
pub fn integrate_with(
    patch: &ContactPatch,
    motion: &SurfaceVelocities,
    film: &FilmState,
    sensitivity: Option<&FilmSensitivity>,
    lubricant: &Lubricant,
    quadrature: Quadrature,
    derivatives: Derivatives,
    placement: Option<(&SurfaceVelocities, &FilmState)>,
) -> ContactIntegral {
    let (a, b) = (patch.transverse_semi_axis, patch.rolling_semi_axis);
    let mut out = ContactIntegral::default();
    if a <= 0.0 || b <= 0.0 || patch.max_pressure <= 0.0 {
        return out;
    }
    let (chi_lo, chi_hi) = (
        patch.transverse_limits.0.clamp(-1.0, 1.0).asin(),
        patch.transverse_limits.1.clamp(-1.0, 1.0).asin(),
    );
    if chi_hi <= chi_lo {
        return out;
    }
    let level = match derivatives {
        Derivatives::None => 0,
        Derivatives::First => 1,
        Derivatives::Second { .. } => 2,
    };
    let (node_motion, node_film) = placement.unwrap_or((motion, film));
    let context = Context {
        patch,
        motion,
        film,
        node_film,
        sensitivity: sensitivity.copied().unwrap_or_default(),
        lubricant,
        level,
        glass_pressure: lubricant.viscosity.glass_pressure(film.temperature),
        principal_values: quadrature.principal_values,
    };
    let split = quadrature.scheme == QuadratureScheme::Split;
    let truncated = (chi_lo > -FRAC_PI_2 + 1e-12, chi_hi < FRAC_PI_2 - 1e-12);
    let mut cuts = Cuts::new(chi_lo, chi_hi, truncated);
    if split {
        context.add_pole_cuts(node_motion, &mut cuts);
        context.add_pressure_cuts(node_motion, &mut cuts);
    }
    // The rule with a centre cut, blended in by the peakedness (see `centre_blend`).
    let beta = if split {
        centre_blend(&context, patch.max_pressure)
    } else {
        0.0
    };
    let mut centred = Cuts { ..cuts };
    if beta > 0.0 {
        let centre = LineGeometry::new(patch, 0.0).velocities(node_motion);
        centre_feature(
            &context,
            patch.max_pressure,
            (centre.0 * centre.0 + centre.1 * centre.1).sqrt(),
            &mut centred,
        );
    }
    let (moment_axis, force_axis) = match derivatives {
        Derivatives::Second {
            moment_axis,
            force_axis,
        } => (moment_axis, force_axis),
        _ => (Vector3::zeros(), Vector3::zeros()),
    };
    let mut totals = Totals {
        sensitivity: context.sensitivity,
        moment_axis,
        force_axis,
        ..Totals::default()
    };
    let rule = gauss_legendre(quadrature.transverse);
    for (rules, weight) in [(&cuts, 1.0 - beta), (&centred, beta)] {
        if weight > 0.0 {
            rules.nodes(rule, weight, |chi, dchi| {
                context.line(
                    chi,
                    a * chi.cos() * dchi,
                    node_motion,
                    quadrature,
                    &mut totals,
                );
            });
        }
    }
    totals.finish(&context, derivatives, &mut out);
    out
}

/// The features of an integrand along one coordinate (at most 12): positions where it is not
/// smooth (a kink, or a turn of the sliding direction over a small width), each with the width
/// over which the nodes next to it are graded.
///
/// The rule varies continuously with the features, so that the quadrature sums have no jumps as
/// the kinematics change (a jump of the rule's error, ~10⁻³, would stall the Newton solvers and
/// the cage balance): every feature inside the interval is a cut; the grading width at a cut is
/// g = min_f (w_f + |x − x_f|) over the features; a piece between cuts graded with g₀, g₁ is
/// split at the fraction g₀⁻¹/(g₀⁻¹ + g₁⁻¹) and each part graded towards its end, so that a
/// part vanishes continuously as its grading fades. A feature leaves through an end of the
/// ellipse or line (±π/2) with an unbounded width (the semi-axis of its line or its coordinate
/// shrinks there), so nothing jumps; at a truncated end it leaves with a finite width, and the
/// features beyond such an end grade it, with g = (w + d)/(1 − d/D)² fading out over
/// D = [`END_FADE`] rad. A feature much narrower than the rule resolves (a Coulomb jump at a
/// pole line without spin) is graded as w + (cL)²/w, c = [`UNRESOLVED`]: wide for w ≪ cL, when
/// a cut alone is best and what is left unresolved within w of the cut weighs w/L.
struct Cuts {
    lo: f64,
    hi: f64,
    features: [(f64, f64); 12],
    count: usize,
    /// Whether the ends are truncations (graded from the features beyond them).
    truncated: (bool, bool),
    /// How far the two parts next to each cut are made mirror images, μ ∈ [0, 1] (0: not at
    /// all; see [`Self::pieces`]).
    mirrored: [f64; 12],
}

/// Fade distance of the grading of a truncated end by the features beyond it \[rad\].
const END_FADE: f64 = 0.25;

/// The relative feature width below which a feature is graded less (see [`Cuts`]).
const UNRESOLVED: f64 = 1e-2;

impl Cuts {
    fn new(lo: f64, hi: f64, truncated: (bool, bool)) -> Self {
        Self {
            lo,
            hi,
            features: [(0.0, 0.0); 12],
            count: 0,
            truncated,
            mirrored: [0.0; 12],
        }
    }

    /// Adds a feature at `x` of width `width` > 0 (∞: a cut without grading).
    fn feature(&mut self, x: f64, width: f64) {
        if self.count < self.features.len() && x.is_finite() && width > 0.0 {
            let c = UNRESOLVED * (self.hi - self.lo);
            self.features[self.count] = (x, width + c * c / width);
            self.count += 1;
        }
    }

    /// A feature as [`Self::feature`] whose adjacent parts are mirrored by `weight` μ ∈ [0, 1]
    /// (nothing is marked if the feature is not added).
    fn mirrored_feature(&mut self, x: f64, width: f64, weight: f64) {
        let before = self.count;
        self.feature(x, width);
        if self.count > before {
            self.mirrored[before] = weight.clamp(0.0, 1.0);
        }
    }

    /// The cuts inside (lo, hi), sorted, with their mirroring weights.
    fn interior(&self) -> ([(f64, f64); 12], usize) {
        let mut out = [(0.0, 0.0); 12];
        let mut n = 0;
        for (&(x, _), &mirrored) in self.features[..self.count].iter().zip(&self.mirrored) {
            if x > self.lo && x < self.hi {
                out[n] = (x, mirrored);
                n += 1;
            }
        }
        out[..n].sort_by(|a, b| a.0.total_cmp(&b.0));
        (out, n)
    }

    /// g at the cut `x`.
    fn grading(&self, x: f64) -> f64 {
        self.features[..self.count]
            .iter()
            .map(|&(p, w)| w + (x - p).abs())
            .fold(f64::INFINITY, f64::min)
    }

    /// g at the end `x` from the features beyond it (∞ for an untruncated end).
    fn end_grading(&self, x: f64, truncated: bool, beyond: impl Fn(f64) -> bool) -> f64 {
        if !truncated {
            return f64::INFINITY;
        }
        self.features[..self.count]
            .iter()
            .filter(|f| beyond(f.0))
            .map(|&(p, w)| {
                let d = (x - p).abs();
                if d < END_FADE {
                    (w + d) / (1.0 - d / END_FADE).powi(2)
                } else {
                    f64::INFINITY
                }
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// The parts of the rule: (start, signed length, grading width at the start; 0 for a plain
    /// part) for [`PieceMap`].
    ///
    /// Each interval between cuts is split into a part graded towards either end. At a mirrored
    /// cut the longer of the two parts next to it is cut to the length ℓ of the shorter, so that
    /// their nodes are mirror images about the cut, and what is left of it becomes a part of
    /// its own, graded towards its end nearer the cut over g + ℓ (g the cut's grading width, as
    /// a feature's grading grows with the distance from it). As the two lengths meet, that part
    /// vanishes: the rule stays continuous.
    fn pieces(&self, mut visit: impl FnMut(f64, f64, f64)) {
        let (cuts, n) = self.interior();
        let (lo, hi) = (self.lo, self.hi);
        // (position, grading width, mirroring weight).
        let mut points = [(0.0, 0.0, 0.0); 14];
        points[0] = (lo, self.end_grading(lo, self.truncated.0, |x| x <= lo), 0.0);
        for k in 0..n {
            points[k + 1] = (cuts[k].0, self.grading(cuts[k].0), cuts[k].1);
        }
        points[n + 1] = (hi, self.end_grading(hi, self.truncated.1, |x| x >= hi), 0.0);
        // Per interval: the point between its parts graded towards its start and its end; None
        // for one plain part (neither end graded).
        let mut splits: [Option<f64>; 13] = [None; 13];
        for k in 0..=n {
            let ((x0, g0, _), (x1, g1, _)) = (points[k], points[k + 1]);
            let (e0, e1) = (1.0 / g0, 1.0 / g1);
            if e0 + e1 > 0.0 {
                splits[k] = Some(x0 + (x1 - x0) * (e0 / (e0 + e1)));
            }
        }
        // Parts shorter than 10⁻¹² of the interval are left out (their share of the integral
        // is below that).
        let negligible = 1e-12 * (hi - lo);
        for k in 0..=n {
            let ((x0, g0, m0), (x1, g1, m1)) = (points[k], points[k + 1]);
            if x1 - x0 <= negligible {
                continue;
            }
            let Some(split) = splits[k] else {
                visit(x0, x1 - x0, 0.0);
                continue;
            };
            let (mut first, mut last) = (split - x0, x1 - split);
            // At a mirrored end, the part next to it is cut to the length of the part on the
            // cut's other side (by the weight μ), the rest a part of its own.
            let before = if k > 0 && m0 > 0.0 {
                splits[k - 1].map(|s| x0 - s)
            } else {
                None
            };
            let after = if m1 > 0.0 {
                splits[k + 1].map(|s| s - x1)
            } else {
                None
            };
            if let Some(l) = before.filter(|&l| l < first) {
                let rest = m0 * (first - l);
                first -= rest;
                if rest > negligible {
                    visit(x0 + first, rest, g0 + first);
                }
            }
            if let Some(l) = after.filter(|&l| l < last) {
                let rest = m1 * (last - l);
                last -= rest;
                if rest > negligible {
                    visit(x1 - last, -rest, g1 + last);
                }
            }
            if first > negligible {
                visit(x0, first, g0);
            }
            if last > negligible {
                // (Unshortened, −last is split − x1 to the bit: rounding is odd in the sign.)
                visit(x1, -last, g1);
            }
        }
    }

    /// Every node of the rule: (θ, dθ weight × `scale`), a Gauss–Legendre rule per part.
    fn nodes(&self, rule: &NodesAndWeights, scale: f64, mut visit: impl FnMut(f64, f64)) {
        let (nodes, weights) = rule;
        self.pieces(|start, length, grading| {
            let map = PieceMap::new(start, length, grading);
            for (&u, &w) in nodes.iter().zip(weights) {
                let (x, dx) = map.node(u, w);
                visit(x, dx * scale);
            }
        });
    }
}

/// The weight β of the rule with a cut at the pressure maximum, against the rule without, at
/// peak contact pressure `p`: β = s((m − 3)/3), s(t) = t²(3 − 2t) on [0, 1], with
/// m = p_f ∂ln η/∂p(p_f, T), at the fluid pressure p_f = ψ_f p the nodes see, the peakedness
/// of a Newtonian stress (the steepest the stress can peak with the pressure; Eyring stresses
/// are flatter). The cut is used above m = 6, not below m = 3, and the two rules are blended in
/// between. β depends on the kinematics only through ψ_f of a mixed film, as the glass cuts do
/// (both from the film the nodes are placed for); like the motion of the cuts, its derivative
/// term ∂β/∂x (I_centred − I_plain) is left out: it is of the order of the two rules'
/// difference, a quadrature error (with ψ_f = 1, a full film, β is a constant of the contact).
fn centre_blend(context: &Context, p: f64) -> f64 {
    // The viscosity sees the fluid's share of the pressure (as at the nodes).
    let fluid_pressure = context.node_film.fluid_share * p;
    let (_, slope) = context
        .lubricant
        .viscosity
        .viscosity_and_slope(fluid_pressure, context.node_film.temperature);
    smoothstep((fluid_pressure * slope - 3.0) / 3.0)
}

/// s(t) = t²(3 − 2t) of t clamped to [0, 1]: the blends of the rule (0 to 1 with zero slope at
/// both ends, so that the rule's derivative in the blended quantity is continuous too).
fn smoothstep(t: f64) -> f64 {
    let t = t.clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// The position of a feature at u = (coordinate value)/(semi-axis) in the angle θ = asin(u),
/// extended beyond |u| = 1 by mirroring the distance: θ = ±(π/2 + √(2(|u| − 1))), the
/// continuation for which the distance to θ = ±π/2 grows like √ on both sides (near the end
/// asin(u) = π/2 − √(2(1 − u)) + …). Returns (θ, the factor d u/dθ used for widths, √|1 − u²|).
fn extended_angle(u: f64) -> (f64, f64) {
    if u.abs() < 1.0 {
        (u.asin(), (1.0 - u * u).sqrt())
    } else {
        (
            u.signum() * (FRAC_PI_2 + (2.0 * (u.abs() - 1.0)).sqrt()),
            (u * u - 1.0).sqrt(),
        )
    }
}

/// The glass-pressure features of one coordinate whose peak fluid pressure is ψ`peak` at sliding
/// speed `speed`: the lines or points where it is the glass pressure, where the viscosity has a
/// kink, graded over 1/(m_g tan θ_g) (they appear in pairs at the centre as the peak reaches the
/// glass pressure).
fn glass_features(context: &Context, peak: f64, speed: f64, cuts: &mut Cuts) {
    let psi = context.node_film.fluid_share;
    let glass = context.glass_pressure;
    if psi * peak > glass {
        let angle = (glass / (psi * peak)).acos();
        let p = glass / psi * (1.0 - 1e-9);
        let slope = context.pressure_log_slope(p, speed) * angle.tan();
        let width = if slope > 0.0 {
            1.0 / slope
        } else {
            f64::INFINITY
        };
        cuts.feature(-angle, width);
        cuts.feature(angle, width);
    }
}

/// The centre feature (the pressure maximum, graded over 1/√m, m = p ∂ln σ/∂p of the stress
/// there: the width of its peak).
fn centre_feature(context: &Context, peak: f64, speed: f64, cuts: &mut Cuts) {
    let m = context.pressure_log_slope(peak, speed);
    cuts.feature(
        0.0,
        if m > 0.0 {
            1.0 / m.sqrt()
        } else {
            f64::INFINITY
        },
    );
}

/// The map of a Gauss–Legendre rule on [−1, 1] to the piece from `start` over `length`
/// (signed): linearly, or graded towards `start` by x = start ± δ sinh t over the width
/// δ = `grading` (the map of a feature of that width at the cut, e.g. a reversal of the
/// sliding), t ∈ [0, asinh(|length|/δ)].
#[derive(Clone, Copy, Debug)]
struct PieceMap {
    start: f64,
    length: f64,
    /// δ, or 0 for the linear map.
    scale: f64,
    /// asinh(|length|/δ).
    top: f64,
}

impl PieceMap {
    fn new(start: f64, length: f64, grading: f64) -> Self {
        if grading <= 0.0 || !grading.is_finite() {
            return Self {
                start,
                length,
                scale: 0.0,
                top: 0.0,
            };
        }
        let scale = grading.max(MIN_GRADING * length.abs());
        Self {
            start,
            length,
            scale,
            top: asinh_positive(length.abs() / scale),
        }
    }

    /// Node `u` of weight `w`: (x, dx).
    #[inline]
    fn node(&self, u: f64, w: f64) -> (f64, f64) {
        let t = 0.5 * (u + 1.0);
        if self.scale == 0.0 {
            return (self.start + self.length * t, 0.5 * self.length.abs() * w);
        }
        let s = t * self.top;
        // sinh and cosh from one expm1: sinh s = (m + m/(1 + m))/2, cosh s = 1 + m²/(2(1 + m)).
        let m = s.exp_m1();
        let (sinh, cosh) = (0.5 * (m + m / (1.0 + m)), 1.0 + 0.5 * m * m / (1.0 + m));
        (
            self.start + self.length.signum() * self.scale * sinh,
            self.scale * cosh * 0.5 * self.top * w,
        )
    }
}

/// The narrowest grading width relative to its piece.
const MIN_GRADING: f64 = 1e-9;

/// The geometry of one line of constant ξ: position, basis, and the linear forms in x of the
/// sliding components v₀w, v₀t and of the spin ω_s, each as (ω part, ω_c part).
#[derive(Clone, Copy, Debug)]
struct LineGeometry {
    /// R₀ = P₀ − b.
    lever: Vector3<f64>,
    /// ŵ = ν × e_t.
    across: Vector3<f64>,
    /// v₀w = a_w·x − Ω d_w, etc.: a_w, a_t, a_s.
    a_w: Vector4<f64>,
    a_t: Vector4<f64>,
    a_s: Vector4<f64>,
}

impl LineGeometry {
    fn new(patch: &ContactPatch, xi: f64) -> Self {
        let (p0, nu) = patch.point(xi, 0.0);
        let along = Vector3::z();
        let across = nu.cross(&along);
        let lever = p0 - patch.ball_centre;
        // e_x × P for the race surface velocity (ω_ring − ω_c) e_x × P.
        let race_dir = Vector3::x().cross(&p0);
        let race_along = Vector3::x().cross(&along);
        let form = |c: Vector3<f64>, d: f64| Vector4::new(c.x, c.y, c.z, d);
        Self {
            a_w: form(lever.cross(&across), across.dot(&race_dir)),
            a_t: form(lever.cross(&along), along.dot(&race_dir)),
            a_s: form(along.cross(&across), across.dot(&race_along)),
            lever,
            across,
        }
    }

    /// (v₀w, v₀t, ω_s) for the motion: a·(ω, ω_c) − Ω d with Ω − ω_c = race, i.e.
    /// c·ω − race·d.
    fn velocities(&self, motion: &SurfaceVelocities) -> (f64, f64, f64) {
        let eval = |a: &Vector4<f64>| {
            a.x * motion.ball.x + a.y * motion.ball.y + a.z * motion.ball.z - a.w * motion.race
        };
        (eval(&self.a_w), eval(&self.a_t), eval(&self.a_s))
    }
}

/// Everything a contact integration reads.
struct Context<'a> {
    patch: &'a ContactPatch,
    motion: &'a SurfaceVelocities,
    film: &'a FilmState,
    /// The film the features are placed for.
    node_film: &'a FilmState,
    sensitivity: FilmSensitivity,
    lubricant: &'a Lubricant,
    level: u8,
    glass_pressure: f64,
    /// Whether the pole cuts are mirrored ([`Quadrature::principal_values`]).
    principal_values: bool,
}

/// Partial derivatives of the node stress σ(s, h, ψ) = τ + μ_a (1 − ψ) p.
#[derive(Clone, Copy, Debug, Default)]
struct StressPartials {
    viscous: f64,
    asperity: f64,
    s: f64,
    h: f64,
    psi: f64,
    ss: f64,
    sh: f64,
    hh: f64,
    s_psi: f64,
    h_psi: f64,
    psi_psi: f64,
}

/// The mirroring weight μ of a pole line at ξ (see [`Cuts::pieces`]): s(P/0.1), s(t) = t²(3 − 2t)
/// on [0, 1], with P the Hertz pressure, relative to the peak, at the line's reversal point
/// ζ* = −v₀w/ω_s (the spin pole), 0 where that lies outside the ellipse. The line integrals of
/// the second derivatives of the force and the moment have a pole 1/v₀t(ξ) there of a strength
/// proportional to the stress at the spin pole (the turn of the sliding direction about a point
/// of vanishing sliding); elsewhere on a pole line the sliding does not vanish and the integrals
/// are smooth. The weight fades with the pressure at the spin pole, so that the rule stays
/// continuous as the pole leaves the ellipse.
fn pole_weight(patch: &ContactPatch, motion: &SurfaceVelocities, xi: f64) -> f64 {
    let (w0, _, spin) = LineGeometry::new(patch, xi).velocities(motion);
    let u = xi / patch.transverse_semi_axis;
    let line = (1.0 - u * u).max(0.0);
    let reach = patch.rolling_semi_axis * line.sqrt();
    if spin == 0.0 || reach <= 0.0 {
        return 0.0;
    }
    let v = -w0 / spin / reach;
    let pressure = (line * (1.0 - v * v).max(0.0)).sqrt();
    smoothstep(pressure / 0.1)
}

impl Context<'_> {
    /// Cuts of χ at the zeros of v₀t(ξ) (the pole lines), found exactly.
    ///
    /// On the deformed surface P₀(ξ) = b + (q(ξ) + k₀) n + ξ t with q = √(R_d² − ξ²) and
    /// k₀ = √((D/2)² − a²) − √(R_d² − a²), and v₀t = ω·(R₀ × e_t) − (ω_ring − ω_c) P₀·e_r, so
    /// v₀t(ξ) = c₀ + c₁ξ + c₂q(ξ) with c₂ = ω·(n × e_t) − race n_r, c₁ = ω·(t × e_t) − race t_r,
    /// c₀ = k₀c₂ − race b_r. Its zeros solve (c₁² + c₂²)ξ² + 2c₀c₁ξ + c₀² − c₂²R_d² = 0 with
    /// sign(c₂ q) = −sign(c₀ + c₁ξ).
    fn add_pole_cuts(&self, motion: &SurfaceVelocities, cuts: &mut Cuts) {
        let patch = self.patch;
        let (a, rd) = (patch.transverse_semi_axis, patch.deformed_radius);
        let (n, t) = (patch.normal, patch.tangent());
        let along = Vector3::z();
        let race = motion.race;
        let k0 = (patch.ball_radius * patch.ball_radius - a * a)
            .max(0.0)
            .sqrt()
            - (rd * rd - a * a).max(0.0).sqrt();
        let c2 = motion.ball.dot(&n.cross(&along)) - race * n.y;
        let c1 = motion.ball.dot(&t.cross(&along)) - race * t.y;
        let c0 = k0 * c2 - race * patch.ball_centre.y;
        let (qa, qb, qc) = (
            c1 * c1 + c2 * c2,
            2.0 * c0 * c1,
            c0 * c0 - c2 * c2 * rd * rd,
        );
        if qa <= 0.0 {
            return;
        }
        let discriminant = (qb * qb - 4.0 * qa * qc).max(0.0);
        let root = discriminant.sqrt();
        let scale = c0.abs() + c1.abs() * a + c2.abs() * rd;
        // The extremum of v₀t(ξ), c₁q = c₂ξ: where it nearly touches zero (a pole line of
        // double multiplicity, e.g. the centre line of a symmetric, nearly rolling contact) the
        // line integrals have a kink without a sign change; a cut there costs little anyway.
        // Grading widths: a zero of v₀t turns the sliding direction across lines over
        // δ_ξ = |ω_s| b_ξ / |v₀t'| (b_ξ the line's half-width); the extremum over
        // √((2|v₀t| + |ω_s| b_ξ)/|v₀t''|).
        // The features are kept where they lie beyond the ellipse too (in the extended angle,
        // see `Cuts`), within R_d (the deformed surface's extent), lines of half-width b cos χ
        // continued as b√|1 − u²|.
        let b = patch.rolling_semi_axis;
        let width_at = |xi: f64, extremum: bool| -> (f64, f64) {
            let q = (rd * rd - xi * xi).max(1e-24 * rd * rd).sqrt();
            let (chi, cos) = extended_angle(xi / a);
            let spin = LineGeometry::new(patch, xi).velocities(motion).2.abs() * b * cos;
            let width = if extremum {
                let curvature = (c2 * rd * rd / (q * q * q)).abs();
                let value = (c0 + c1 * xi + c2 * q).abs();
                ((2.0 * value + spin) / curvature.max(f64::MIN_POSITIVE)).sqrt()
            } else {
                spin / (c1 - c2 * xi / q).abs().max(f64::MIN_POSITIVE)
            };
            (
                chi,
                (width / (a * cos).max(f64::MIN_POSITIVE)).max(f64::MIN_POSITIVE),
            )
        };
        // The extremum runs off to ±R_d as c₂ → 0 (v₀t becomes linear), and jumps sides when c₂
        // changes sign: beyond the ellipse its width is widened by [1 − (|ξ| − a)/(R_d − a)]⁻²,
        // so that it fades out continuously before it gets there.
        let c_norm = c1.hypot(c2);
        if c_norm > 0.0 {
            let xi = rd * c1.abs() / c_norm * (c1 * c2).signum();
            let fade = if xi.abs() <= a {
                1.0
            } else {
                (1.0 - (xi.abs() - a) / (rd - a)).max(0.0).powi(2)
            };
            if fade > 0.0 {
                let (chi, width) = width_at(xi, true);
                cuts.feature(chi, width / fade);
            }
        }
        for xi in [(-qb - root) / (2.0 * qa), (-qb + root) / (2.0 * qa)] {
            if xi.abs() >= rd || discriminant <= 0.0 {
                continue;
            }
            let q = (rd * rd - xi * xi).max(0.0).sqrt();
            // Squaring admits the zeros of c₀ + c₁ξ − c₂q as well: keep the true ones.
            if (c0 + c1 * xi + c2 * q).abs() <= 1e-9 * scale {
                let (chi, width) = width_at(xi, false);
                let weight = if self.principal_values {
                    pole_weight(patch, motion, xi)
                } else {
                    0.0
                };
                cuts.mirrored_feature(chi, width, weight);
            }
        }
    }

    /// p ∂ln σ/∂p of the node stress σ = τ(ψp, s/h) + μ_a(1 − ψ)p at contact pressure `p` and
    /// sliding speed `s`: how sharply the integrand peaks with the pressure (≈ α p for a
    /// Newtonian film, ≈ 1 for asperity friction, small for Eyring stress at high ηγ̇/τ₀).
    fn pressure_log_slope(&self, p: f64, s: f64) -> f64 {
        let film = self.node_film;
        let psi = film.fluid_share;
        let fluid_pressure = psi * p;
        let (eta, slope) = self
            .lubricant
            .viscosity
            .viscosity_and_slope(fluid_pressure, film.temperature);
        let d = self.lubricant.shear.stress_derivatives(
            eta,
            slope,
            0.0,
            fluid_pressure,
            s / film.central_thickness,
        );
        let mu = self.lubricant.boundary_friction * (1.0 - psi);
        let sigma = d.stress + mu * p;
        if sigma > 0.0 {
            p * (psi * d.d_pressure + mu) / sigma
        } else {
            0.0
        }
    }

    /// The glass-pressure features of χ (the centre cut is blended in by the caller).
    fn add_pressure_cuts(&self, motion: &SurfaceVelocities, cuts: &mut Cuts) {
        let centre = LineGeometry::new(self.patch, 0.0).velocities(motion);
        glass_features(
            self,
            self.patch.max_pressure,
            (centre.0 * centre.0 + centre.1 * centre.1).sqrt(),
            cuts,
        );
    }

    /// σ and its partials at sliding speed `s`, contact pressure `p`.
    fn stress(&self, s: f64, p: f64) -> StressPartials {
        let film = self.film;
        let lubricant = self.lubricant;
        let h = film.central_thickness;
        let psi = film.fluid_share;
        let fluid_pressure = psi * p;
        let rate = s / h;
        let asperity = lubricant.boundary_friction * (1.0 - psi) * p;
        let (tau, d): (f64, StressDerivatives) = if film.shear_heating {
            let heating = s * h / (8.0 * lubricant.thermal_conductivity);
            let (tau, rise) = heated_shear_stress(
                &lubricant.shear,
                &lubricant.viscosity,
                fluid_pressure,
                film.temperature,
                rate,
                heating,
            );
            if self.level == 0 {
                (tau, StressDerivatives::default())
            } else {
                // Implicit differentiation of τ = τ_iso(η(p, T + cτ), p, γ̇), c = s h/(8k).
                let t = film.temperature + rise;
                let (eta, slope) = lubricant.viscosity.viscosity_and_slope(fluid_pressure, t);
                let mut d =
                    lubricant
                        .shear
                        .stress_derivatives(eta, slope, 0.0, fluid_pressure, rate);
                let d_temperature = d.d_viscosity
                    * lubricant
                        .viscosity
                        .temperature_derivative(fluid_pressure, t);
                let g = 1.0 - d_temperature * heating;
                // dτ/ds and dτ/dh include the heating's own dependence on s and h: returned
                // through d_rate (per unit γ̇ = s/h) and an extra h term below.
                let k = 8.0 * lubricant.thermal_conductivity;
                let ds = (d.d_rate / h + d_temperature * tau * h / k) / g;
                let dh = (-d.d_rate * rate / h + d_temperature * tau * s / k) / g;
                d.d_pressure /= g;
                return self.partials_heated(tau, asperity, ds, dh, d, p, h, rate);
            }
        } else {
            if self.level == 0 {
                let eta = lubricant
                    .viscosity
                    .viscosity(fluid_pressure, film.temperature);
                (
                    lubricant.shear.shear_stress(eta, fluid_pressure, rate),
                    StressDerivatives::default(),
                )
            } else if self.level == 1 {
                let (eta, slope) = lubricant
                    .viscosity
                    .viscosity_and_slope(fluid_pressure, film.temperature);
                let d = lubricant
                    .shear
                    .stress_derivatives(eta, slope, 0.0, fluid_pressure, rate);
                (d.stress, d)
            } else {
                let (eta, slope, curvature) = lubricant
                    .viscosity
                    .viscosity_slope_curvature(fluid_pressure, film.temperature);
                let d =
                    lubricant
                        .shear
                        .stress_derivatives(eta, slope, curvature, fluid_pressure, rate);
                (d.stress, d)
            }
        };
        if self.level == 0 {
            return StressPartials {
                viscous: tau,
                asperity,
                ..StressPartials::default()
            };
        }
        // σ(s, h, ψ) = τ(ψp, s/h) + μ_a(1 − ψ)p: σ_s = τ_γ/h, σ_h = −τ_γ γ̇/h,
        // σ_ψ = τ_p p − μ_a p, σ_ss = τ_γγ/h², σ_sh = −(τ_γ + τ_γγ γ̇)/h²,
        // σ_hh = (2τ_γ γ̇ + τ_γγ γ̇²)/h², σ_sψ = τ_γp p/h, σ_hψ = −τ_γp p γ̇/h, σ_ψψ = τ_pp p².
        let h2 = h * h;
        StressPartials {
            viscous: tau,
            asperity,
            s: d.d_rate / h,
            h: -d.d_rate * rate / h,
            psi: d.d_pressure * p - self.lubricant.boundary_friction * p,
            ss: d.d2_rate / h2,
            sh: -(d.d_rate + d.d2_rate * rate) / h2,
            hh: (2.0 * d.d_rate * rate + d.d2_rate * rate * rate) / h2,
            s_psi: d.d_rate_pressure * p / h,
            h_psi: -d.d_rate_pressure * p * rate / h,
            psi_psi: d.d2_pressure * p * p,
        }
    }

    /// The partials of a heated stress: exact first derivatives, isothermal-form curvature.
    #[allow(clippy::too_many_arguments)]
    fn partials_heated(
        &self,
        tau: f64,
        asperity: f64,
        ds: f64,
        dh: f64,
        d: StressDerivatives,
        p: f64,
        h: f64,
        rate: f64,
    ) -> StressPartials {
        let h2 = h * h;
        StressPartials {
            viscous: tau,
            asperity,
            s: ds,
            h: dh,
            psi: d.d_pressure * p - self.lubricant.boundary_friction * p,
            ss: d.d2_rate / h2,
            sh: -ds / h,
            hh: -2.0 * dh / h,
            s_psi: d.d_rate_pressure * p / h,
            h_psi: -d.d_rate_pressure * p * rate / h,
            psi_psi: d.d2_pressure * p * p,
        }
    }

    /// Integrates one line at χ with transverse weight `width` (dξ) into `totals`.
    fn line(
        &self,
        chi: f64,
        width: f64,
        node_motion: &SurfaceVelocities,
        quadrature: Quadrature,
        totals: &mut Totals,
    ) {
        let patch = self.patch;
        let (a, b) = (patch.transverse_semi_axis, patch.rolling_semi_axis);
        let xi = a * chi.sin();
        let half_width = b * chi.cos();
        let line_pressure = patch.max_pressure * chi.cos();
        if half_width <= 0.0 || width == 0.0 {
            return;
        }
        let geometry = LineGeometry::new(patch, xi);
        let (v0w, v0t, spin) = geometry.velocities(self.motion);
        // Features in φ: the reversal φ* (graded over the turn width of the sliding direction,
        // which grows without bound as φ* reaches an end), the glass pressure, and the centre
        // blended in by the line's peakedness.
        let mut marks = Cuts::new(-FRAC_PI_2, FRAC_PI_2, (false, false));
        let mut beta = 0.0;
        let mut centred = Cuts { ..marks };
        if quadrature.scheme == QuadratureScheme::Split {
            let (pw, pt, ps) = geometry.velocities(node_motion);
            if ps != 0.0 {
                let zeta = -pw / ps;
                if zeta.abs() < half_width {
                    let phi = (zeta / half_width).asin();
                    let turn = (pt / ps).abs() / (half_width * phi.cos()).max(1e-300);
                    marks.feature(phi, turn.max(f64::MIN_POSITIVE));
                }
            }
            // √ rather than hypot (as at the nodes): speeds are far from over- or underflow.
            let speed = (pw * pw + pt * pt).sqrt();
            glass_features(self, line_pressure, speed, &mut marks);
            beta = centre_blend(self, line_pressure);
            if beta > 0.0 {
                centred = Cuts { ..marks };
                centre_feature(self, line_pressure, speed, &mut centred);
            }
        }
        let rule = gauss_legendre(quadrature.rolling);
        let mut sums = LineSums::default();
        for (rules, share) in [(&marks, 1.0 - beta), (&centred, beta)] {
            if share <= 0.0 {
                continue;
            }
            rules.nodes(rule, share, |phi, dphi| {
                let (sin_phi, cos_phi) = phi.sin_cos();
                let zeta = half_width * sin_phi;
                let weight = half_width * cos_phi * dphi;
                let pressure = line_pressure * cos_phi;
                self.node(v0w + zeta * spin, v0t, zeta, weight, pressure, &mut sums);
            });
        }
        totals.add_line(&geometry, width, &sums, self.level);
    }

    /// One node: sliding (v_w, v_t) in the tangent basis, position ζ on the line, weight dζ.
    fn node(&self, vw: f64, vt: f64, zeta: f64, w: f64, p: f64, sums: &mut LineSums) {
        sums.area += w;
        // √ rather than hypot (5× slower): sliding speeds are far from over- or underflow.
        let s = (vw * vw + vt * vt).sqrt();
        if s.is_nan() || s <= 1e-300 || p <= 0.0 {
            return;
        }
        let sigma = self.stress(s, p);
        let total = sigma.viscous + sigma.asperity;
        let (uw, ut) = (vw / s, vt / s);
        // Values: f = −σ v̂, π = σ s.
        let (fw, ft) = (-total * uw * w, -total * ut * w);
        sums.viscous_w -= sigma.viscous * uw * w;
        sums.viscous_t -= sigma.viscous * ut * w;
        sums.fw += fw;
        sums.ft += ft;
        sums.zfw += zeta * fw;
        sums.pv += sigma.viscous * s * w;
        sums.pa += sigma.asperity * s * w;
        if self.level == 0 {
            return;
        }
        let (ss, sh, sp) = (sigma.s, sigma.h, sigma.psi);
        let phi = total / s;
        // K = σ_s v̂v̂ᵀ + φ (I − v̂v̂ᵀ) (= −∂f/∂v).
        let k = [
            ss * uw * uw + phi * (1.0 - uw * uw),
            (ss - phi) * uw * ut,
            ss * ut * ut + phi * (1.0 - ut * ut),
        ];
        add_moments(&mut sums.k, &k, w, zeta, 3);
        sums.fh[0] -= sh * uw * w;
        sums.fh[1] -= sh * ut * w;
        sums.zfh_w -= zeta * sh * uw * w;
        sums.fp[0] -= sp * uw * w;
        sums.fp[1] -= sp * ut * w;
        sums.zfp_w -= zeta * sp * uw * w;
        // g = ∂π/∂v = (σ_s s + σ) v̂.
        let gm = ss * s + total;
        sums.g[0] += gm * uw * w;
        sums.g[1] += gm * ut * w;
        sums.zg_w += zeta * gm * uw * w;
        sums.ph += sh * s * w;
        sums.pp += sp * s * w;
        if self.level < 2 {
            return;
        }
        // ∂²π/∂v² = (σ_ss s + 2σ_s) v̂v̂ᵀ + (g/s)(I − v̂v̂ᵀ).
        let (c1, c2) = (sigma.ss * s + 2.0 * ss, gm / s);
        let kp = [
            c1 * uw * uw + c2 * (1.0 - uw * uw),
            (c1 - c2) * uw * ut,
            c1 * ut * ut + c2 * (1.0 - ut * ut),
        ];
        add_moments(&mut sums.kp, &kp, w, zeta, 3);
        let cvh = sigma.sh * s + sh;
        sums.pvh[0] += cvh * uw * w;
        sums.pvh[1] += cvh * ut * w;
        sums.zpvh_w += zeta * cvh * uw * w;
        sums.phh += sigma.hh * s * w;
        // ψ: ∂²π/∂v∂ψ = (σ_sψ s + σ_ψ) v̂, ∂²π/∂h∂ψ = σ_hψ s, ∂²π/∂ψ² = σ_ψψ s.
        let cvp = sigma.s_psi * s + sp;
        sums.pvp[0] += cvp * uw * w;
        sums.pvp[1] += cvp * ut * w;
        sums.zpvp_w += zeta * cvp * uw * w;
        sums.php += sigma.h_psi * s * w;
        sums.ppp += sigma.psi_psi * s * w;
        // For u·f = −φ(s, h)(u·v), u = e_w, e_t: the Hessians in v, the v–h and h–h terms.
        let phi_s = (ss - phi) / s;
        let phi_ss = (sigma.ss - 2.0 * phi_s) / s;
        let phi_h = sh / s;
        let phi_sh = (sigma.sh - phi_h) / s;
        let phi_hh = sigma.hh / s;
        let phi_p = sp / s;
        let phi_sp = (sigma.s_psi - phi_p) / s;
        let phi_hp = sigma.h_psi / s;
        let phi_pp = sigma.psi_psi / s;
        for (unit, vi) in [(0usize, vw), (1, vt)] {
            let (ew, et) = if unit == 0 { (1.0, 0.0) } else { (0.0, 1.0) };
            let a = phi_ss * vi;
            let c = phi_s * vi / s;
            let h3 = [
                -(a * uw * uw + c * (1.0 - uw * uw) + 2.0 * phi_s * uw * ew),
                -(a * uw * ut - c * uw * ut + phi_s * (uw * et + ut * ew)),
                -(a * ut * ut + c * (1.0 - ut * ut) + 2.0 * phi_s * ut * et),
            ];
            add_moments(&mut sums.h3[unit], &h3, w, zeta, 4);
            let vh = [
                -(phi_sh * vi * uw + phi_h * ew),
                -(phi_sh * vi * ut + phi_h * et),
            ];
            let mut z = w;
            for m in &mut sums.uvh[unit] {
                m[0] += vh[0] * z;
                m[1] += vh[1] * z;
                z *= zeta;
            }
            sums.uhh[unit][0] -= phi_hh * vi * w;
            sums.uhh[unit][1] -= phi_hh * vi * w * zeta;
            let vp = [
                -(phi_sp * vi * uw + phi_p * ew),
                -(phi_sp * vi * ut + phi_p * et),
            ];
            let mut z = w;
            for m in &mut sums.uvp[unit] {
                m[0] += vp[0] * z;
                m[1] += vp[1] * z;
                z *= zeta;
            }
            sums.uhp[unit][0] -= phi_hp * vi * w;
            sums.uhp[unit][1] -= phi_hp * vi * w * zeta;
            sums.upp[unit][0] -= phi_pp * vi * w;
            sums.upp[unit][1] -= phi_pp * vi * w * zeta;
        }
    }
}

/// Adds w ζᵏ m to the moments m_k, k < `orders`, of a symmetric 2 × 2 matrix.
#[inline]
fn add_moments<const K: usize>(
    moments: &mut [[f64; 3]; K],
    m: &[f64; 3],
    w: f64,
    zeta: f64,
    orders: usize,
) {
    let mut z = w;
    for moment in moments.iter_mut().take(orders) {
        moment[0] += m[0] * z;
        moment[1] += m[1] * z;
        moment[2] += m[2] * z;
        z *= zeta;
    }
}

/// The ζ-moments of one line (weights dζ).
#[derive(Default)]
struct LineSums {
    area: f64,
    viscous_w: f64,
    viscous_t: f64,
    fw: f64,
    ft: f64,
    zfw: f64,
    pv: f64,
    pa: f64,
    k: [[f64; 3]; 3],
    fh: [f64; 2],
    zfh_w: f64,
    fp: [f64; 2],
    zfp_w: f64,
    g: [f64; 2],
    zg_w: f64,
    ph: f64,
    pp: f64,
    kp: [[f64; 3]; 3],
    pvh: [f64; 2],
    zpvh_w: f64,
    phh: f64,
    h3: [[[f64; 3]; 4]; 2],
    uvh: [[[f64; 2]; 3]; 2],
    uhh: [[f64; 2]; 2],
    pvp: [f64; 2],
    zpvp_w: f64,
    php: f64,
    ppp: f64,
    uvp: [[[f64; 2]; 3]; 2],
    uhp: [[f64; 2]; 2],
    upp: [[f64; 2]; 2],
}

/// A symmetric 2 × 2 matrix from (ww, wt, tt).
fn sym(m: &[f64; 3]) -> Matrix2<f64> {
    Matrix2::new(m[0], m[1], m[1], m[2])
}

/// Bᵀ S C for B = [b_w; b_t], C = [c_w; c_t] (rows as 4-vectors).
fn sandwich(
    bw: &Vector4<f64>,
    bt: &Vector4<f64>,
    s: &Matrix2<f64>,
    cw: &Vector4<f64>,
    ct: &Vector4<f64>,
) -> Matrix4<f64> {
    bw * (cw * s[(0, 0)] + ct * s[(0, 1)]).transpose()
        + bt * (cw * s[(1, 0)] + ct * s[(1, 1)]).transpose()
}

/// The Hessian Σ w B(ζ)ᵀ S(ζ) B(ζ) from the moments S_k = Σ w ζᵏ S(ζ), B(ζ) = B₀ + ζB₁,
/// B₀ = [a_w; a_t], B₁ = [a_s; 0].
fn quadratic(
    g: &LineGeometry,
    s0: &Matrix2<f64>,
    s1: &Matrix2<f64>,
    s2: &Matrix2<f64>,
) -> Matrix4<f64> {
    let zero = Vector4::zeros();
    let m01 = sandwich(&g.a_w, &g.a_t, s1, &g.a_s, &zero);
    sandwich(&g.a_w, &g.a_t, s0, &g.a_w, &g.a_t)
        + m01
        + m01.transpose()
        + g.a_s * g.a_s.transpose() * s2[(0, 0)]
}

/// The contact's totals, assembled line by line.
#[derive(Default)]
struct Totals {
    values: TractionResult,
    d_force: Matrix3x4<f64>,
    d_moment: Matrix3x4<f64>,
    d_power: Vector4<f64>,
    d2_power: Matrix4<f64>,
    d2_moment_along: Matrix4<f64>,
    d2_force_along: Matrix4<f64>,
    /// ∂P/∂h, ∂(e·M)/∂h, ∂(a·F)/∂h (for the ∇²h terms).
    power_h: f64,
    moment_h: f64,
    force_h: f64,
    /// The same for ψ (for the ∇²ψ terms).
    power_psi: f64,
    moment_psi: f64,
    force_psi: f64,
    /// The film's sensitivity to x.
    sensitivity: FilmSensitivity,
    /// The probe axes (second derivatives).
    moment_axis: Vector3<f64>,
    force_axis: Vector3<f64>,
}

impl Totals {
    fn add_line(&mut self, g: &LineGeometry, width: f64, s: &LineSums, level: u8) {
        let along = Vector3::z();
        let lever_across = g.lever.cross(&g.across);
        let lever_along = g.lever.cross(&along);
        let along_across = along.cross(&g.across);
        let v = &mut self.values;
        v.area += width * s.area;
        let viscous = g.across * s.viscous_w + along * s.viscous_t;
        let total = g.across * s.fw + along * s.ft;
        v.viscous_force += viscous * width;
        v.asperity_force += (total - viscous) * width;
        v.moment += (lever_across * s.fw + lever_along * s.ft + along_across * s.zfw) * width;
        v.viscous_power += s.pv * width;
        v.asperity_power += s.pa * width;
        if level == 0 {
            return;
        }
        let sens = self.sensitivity;
        let k0 = sym(&s.k[0]);
        let k1 = sym(&s.k[1]);
        // ∂(Σ w f)/∂x = −(K₀B₀ + K₁B₁) + f_h ∇hᵀ + f_ψ ∇ψᵀ (rows w, t).
        let row = |i: usize| -> Vector4<f64> {
            -(g.a_w * k0[(i, 0)] + g.a_t * k0[(i, 1)] + g.a_s * k1[(i, 0)])
                + sens.d_thickness * s.fh[i]
                + sens.d_fluid_share * s.fp[i]
        };
        let (jw, jt) = (row(0), row(1));
        let jz = -(g.a_w * s.k[1][0] + g.a_t * s.k[1][1] + g.a_s * s.k[2][0])
            + sens.d_thickness * s.zfh_w
            + sens.d_fluid_share * s.zfp_w;
        self.d_force += (g.across * jw.transpose() + along * jt.transpose()) * width;
        self.d_moment += (lever_across * jw.transpose()
            + lever_along * jt.transpose()
            + along_across * jz.transpose())
            * width;
        self.d_power += (g.a_w * s.g[0]
            + g.a_t * s.g[1]
            + g.a_s * s.zg_w
            + sens.d_thickness * s.ph
            + sens.d_fluid_share * s.pp)
            * width;
        if level < 2 {
            return;
        }
        let dh = sens.d_thickness;
        let dp = sens.d_fluid_share;
        // y y'ᵀ + y' yᵀ.
        let both = |a: &Vector4<f64>, b: &Vector4<f64>| a * b.transpose() + b * a.transpose();
        // Power: B(ζ)ᵀ ∂²π/∂v² B(ζ) + cross terms with h and ψ + their second derivatives.
        let mut hp = quadratic(g, &sym(&s.kp[0]), &sym(&s.kp[1]), &sym(&s.kp[2]));
        let cross = g.a_w * s.pvh[0] + g.a_t * s.pvh[1] + g.a_s * s.zpvh_w;
        let cross_p = g.a_w * s.pvp[0] + g.a_t * s.pvp[1] + g.a_s * s.zpvp_w;
        hp += both(&cross, &dh) + dh * dh.transpose() * s.phh;
        hp += both(&cross_p, &dp) + both(&dh, &dp) * s.php + dp * dp.transpose() * s.ppp;
        self.d2_power += hp * width;
        self.power_h += s.ph * width;
        self.power_psi += s.pp * width;
        // A component u(ζ)·f with u = (α + γζ, β) in the tangent basis.
        let probe = |alpha: f64, beta: f64, gamma: f64| -> (Matrix4<f64>, f64, f64) {
            let m = |k: usize| -> Matrix2<f64> {
                let mut out = sym(&s.h3[0][k]) * alpha + sym(&s.h3[1][k]) * beta;
                if gamma != 0.0 {
                    out += sym(&s.h3[0][k + 1]) * gamma;
                }
                out
            };
            let mixed = |u: &[[[f64; 2]; 3]; 2], k: usize| -> Vector2<f64> {
                Vector2::new(
                    alpha * u[0][k][0] + beta * u[1][k][0] + gamma * u[0][k + 1][0],
                    alpha * u[0][k][1] + beta * u[1][k][1] + gamma * u[0][k + 1][1],
                )
            };
            let along_probe =
                |u: &[[f64; 2]; 2]| alpha * u[0][0] + beta * u[1][0] + gamma * u[0][1];
            let mut h = quadratic(g, &m(0), &m(1), &m(2));
            let (v0, v1) = (mixed(&s.uvh, 0), mixed(&s.uvh, 1));
            let cross = g.a_w * v0.x + g.a_t * v0.y + g.a_s * v1.x;
            let (p0, p1) = (mixed(&s.uvp, 0), mixed(&s.uvp, 1));
            let cross_p = g.a_w * p0.x + g.a_t * p0.y + g.a_s * p1.x;
            h += both(&cross, &dh) + dh * dh.transpose() * along_probe(&s.uhh);
            h += both(&cross_p, &dp)
                + both(&dh, &dp) * along_probe(&s.uhp)
                + dp * dp.transpose() * along_probe(&s.upp);
            let first_h = alpha * s.fh[0] + beta * s.fh[1] + gamma * s.zfh_w;
            let first_p = alpha * s.fp[0] + beta * s.fp[1] + gamma * s.zfp_w;
            (h, first_h, first_p)
        };
        let e = self.moment_axis;
        let (hm, mh, mp) = probe(
            e.dot(&lever_across),
            e.dot(&lever_along),
            e.dot(&along_across),
        );
        self.d2_moment_along += hm * width;
        self.moment_h += mh * width;
        self.moment_psi += mp * width;
        let f = self.force_axis;
        let (hf, fh, fp) = probe(f.dot(&g.across), f.dot(&along), 0.0);
        self.d2_force_along += hf * width;
        self.force_h += fh * width;
        self.force_psi += fp * width;
    }

    fn finish(self, context: &Context, derivatives: Derivatives, out: &mut ContactIntegral) {
        let d2h = context.sensitivity.d2_thickness;
        let d2p = context.sensitivity.d2_fluid_share;
        out.values = self.values;
        out.d_force = self.d_force;
        out.d_moment = self.d_moment;
        out.d_power = self.d_power;
        if let Derivatives::Second { .. } = derivatives {
            out.d2_power = self.d2_power + d2h * self.power_h + d2p * self.power_psi;
            out.d2_moment_along =
                self.d2_moment_along + d2h * self.moment_h + d2p * self.moment_psi;
            out.d2_force_along = self.d2_force_along + d2h * self.force_h + d2p * self.force_psi;
        }
    }
}

/// Traction coefficient of a contact: |F| / Q, with Q = (2/3) p_max π a b.
pub fn traction_coefficient(result: &TractionResult, patch: &ContactPatch) -> f64 {
    let load = 2.0 / 3.0
        * patch.max_pressure
        * std::f64::consts::PI
        * patch.transverse_semi_axis
        * patch.rolling_semi_axis;
    if load > 0.0 {
        result.force().norm() / load
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lubricant::{
        Barus, Density, Houpert, Lubricant, Newtonian, ShearModel, ViscosityModel, WlfYasutomi,
    };
    use std::f64::consts::PI;

    fn oil(viscosity: ViscosityModel, shear: ShearModel) -> Lubricant {
        let density = Density::new(1000.0, 288.15, 7e-4).expect("density");
        Lubricant::new("test", viscosity, density, 0.14, 2000.0, shear, 0.1).expect("oil")
    }

    fn newtonian_oil(eta: f64) -> Lubricant {
        let barus = Barus::new(eta, 0.0, 0.0, 373.15).expect("barus");
        oil(
            ViscosityModel::Barus(barus),
            ShearModel::Houpert(Houpert::new(1e12, 1e12, 0.0).expect("shear")),
        )
    }

    /// A contact below the ball (an inner-ring contact at zero contact angle), large radii so
    /// that the surface is flat: the sliding is uniform when the ball spins about e_x.
    fn flat_patch(a: f64, b: f64, p_max: f64) -> ContactPatch {
        ContactPatch {
            ball_centre: Vector3::new(0.0, 0.07, 0.0),
            normal: Vector3::new(0.0, -1.0, 0.0),
            transverse_semi_axis: a,
            rolling_semi_axis: b,
            max_pressure: p_max,
            deformed_radius: 1e3,
            ball_radius: 1e3 - 1e-9,
            transverse_limits: (-1.0, 1.0),
        }
    }

    /// Ball spin ω about e_x and race speed Ω chosen so that the centre slides at `slip` m/s
    /// along e_t: v_s,t = −ωρ − Ω r_c with ρ the lever and r_c the contact radius.
    fn uniform_slip(patch: &ContactPatch, slip: f64, rolling: f64) -> SurfaceVelocities {
        let (p, _) = patch.point(0.0, 0.0);
        let lever = (p - patch.ball_centre).norm();
        let race = rolling / p.y;
        let omega = -(slip + race * p.y) / lever;
        SurfaceVelocities {
            ball: Vector3::new(omega, 0.0, 0.0),
            race,
        }
    }

    fn film(h: f64) -> FilmState {
        FilmState {
            central_thickness: h,
            temperature: 373.15,
            fluid_share: 1.0,
            shear_heating: false,
        }
    }

    /// Newtonian limit: constant viscosity, small uniform sliding, no spin:
    /// F = η Δu π a b / h exactly, opposite to the ball's sliding; the power is F Δu.
    #[test]
    fn newtonian_limit_matches_closed_form() {
        let (a, b, h, eta, slip) = (1.5e-3, 0.2e-3, 0.3e-6, 0.01, 0.02);
        let patch = flat_patch(a, b, 1.5e9);
        let motion = uniform_slip(&patch, slip, 10.0);
        let houpert = newtonian_oil(eta).shear;
        for model in [ShearModel::Newtonian(Newtonian), houpert] {
            let lubricant = Lubricant {
                shear: model,
                ..newtonian_oil(eta)
            };
            let r = integrate(
                &patch,
                &motion,
                &film(h),
                &lubricant,
                Quadrature::tensor(16, 12),
            );
            let expected = eta * slip * PI * a * b / h;
            assert!(
                (r.viscous_force.z + expected).abs() < 1e-9 * expected,
                "{model:?}: {:?}",
                r.viscous_force
            );
            assert!(
                r.viscous_force.x.abs() < 1e-9 * expected
                    && r.viscous_force.y.abs() < 1e-6 * expected
            );
            assert!((r.viscous_power / (expected * slip) - 1.0).abs() < 1e-9);
            assert!((r.area / (PI * a * b) - 1.0).abs() < 1e-12);
        }
    }

    /// Pure spin about the contact normal: the net force vanishes by symmetry, the moment is
    /// along the normal and opposes the spin, and the power is positive.
    #[test]
    fn pure_spin_gives_zero_net_force() {
        let patch = flat_patch(1.2e-3, 0.25e-3, 1.8e9);
        let motion = SurfaceVelocities {
            ball: patch.normal * 300.0,
            race: 0.0,
        };
        let oil = oil(
            ViscosityModel::WlfYasutomi(WlfYasutomi::five_p4e()),
            ShearModel::Houpert(Houpert::new(5e6, 2e6, 0.08).expect("shear")),
        );
        let r = integrate(
            &patch,
            &motion,
            &film(0.2e-6),
            &oil,
            Quadrature::tensor(16, 12),
        );
        let scale = r.moment.norm() / patch.transverse_semi_axis;
        assert!(r.force().norm() < 1e-9 * scale, "{:?}", r.force());
        assert!(
            r.moment.dot(&patch.normal) < 0.0,
            "the moment opposes the spin"
        );
        assert!((r.moment.dot(&patch.normal).abs() / r.moment.norm() - 1.0).abs() < 1e-9);
        assert!(r.power() > 0.0);
    }

    /// The limiting shear stress caps the traction coefficient at (τ_L0 πab + Λ_L ψ Q
    /// + μ_a (1 − ψ) Q)/Q however large the sliding.
    #[test]
    fn limiting_shear_caps_the_traction_coefficient() {
        let patch = flat_patch(1.5e-3, 0.2e-3, 2.0e9);
        let shear = Houpert::new(4e6, 1e6, 0.07).expect("shear");
        let oil = oil(
            ViscosityModel::WlfYasutomi(WlfYasutomi::five_p4e()),
            ShearModel::Houpert(shear),
        );
        let q = 2.0 / 3.0 * 2.0e9 * PI * 1.5e-3 * 0.2e-3;
        for share in [1.0, 0.7] {
            let bound = (shear.limiting_stress * PI * 1.5e-3 * 0.2e-3
                + shear.limiting_pressure_coefficient * share * q
                + 0.1 * (1.0 - share) * q)
                / q;
            let mut last = 0.0;
            for slip in [0.001, 0.01, 0.1, 1.0, 10.0] {
                let f = FilmState {
                    fluid_share: share,
                    ..film(0.3e-6)
                };
                let r = integrate(
                    &patch,
                    &uniform_slip(&patch, slip, 10.0),
                    &f,
                    &oil,
                    Quadrature::tensor(16, 12),
                );
                let mu = traction_coefficient(&r, &patch);
                assert!(
                    mu <= bound * (1.0 + 1e-9),
                    "ψ {share}, slip {slip}: μ = {mu} > {bound}"
                );
                assert!(mu >= last, "traction grows with sliding");
                last = mu;
            }
            assert!(
                last > 0.95 * bound,
                "large sliding reaches the cap: {last} vs {bound}"
            );
        }
    }

    /// Quadrature convergence: the default order is within 0.5 % and the fast one within 0.2 %
    /// of a 64 × 64 rule for a contact with sliding and spin on a curved (groove) surface.
    #[test]
    fn default_quadrature_converges() {
        let patch = ContactPatch {
            ball_centre: Vector3::new(0.0, 0.0745, 0.0),
            normal: Vector3::new(-0.6, -0.8, 0.0),
            transverse_semi_axis: 1.4e-3,
            rolling_semi_axis: 0.19e-3,
            max_pressure: 1.3e9,
            deformed_radius: 2.0 * 0.525 * 19.05e-3 / (2.0 * 0.525 + 1.0),
            ball_radius: 19.05e-3 / 2.0,
            transverse_limits: (-1.0, 1.0),
        };
        let motion = SurfaceVelocities {
            ball: Vector3::new(-3900.0, 2100.0, 0.0),
            race: 570.0,
        };
        let oil = oil(
            ViscosityModel::WlfYasutomi(WlfYasutomi::five_p4e()),
            ShearModel::Houpert(Houpert::new(5e6, 2e6, 0.08).expect("shear")),
        );
        let run = |q| integrate(&patch, &motion, &film(0.25e-6), &oil, q);
        let fine = run(Quadrature::tensor(64, 64));
        for (quadrature, tolerance) in [
            (Quadrature::tensor(16, 12), 5e-3),
            (Quadrature::DEFAULT, 2e-3),
        ] {
            let coarse = run(quadrature);
            let scale = fine.force().norm();
            assert!(
                (coarse.force() - fine.force()).norm() < tolerance * scale,
                "{:?} vs {:?}",
                coarse.force(),
                fine.force()
            );
            assert!((coarse.power() / fine.power() - 1.0).abs() < tolerance);
            assert!((coarse.moment - fine.moment).norm() < tolerance * fine.moment.norm());
        }
    }

    /// Truncation clips the integration domain: half an ellipse has half the area.
    #[test]
    fn truncated_domain_is_clipped() {
        let mut patch = flat_patch(1.0e-3, 0.2e-3, 1.0e9);
        patch.transverse_limits = (-1.0, 0.0);
        let motion = uniform_slip(&patch, 0.01, 5.0);
        let r = integrate(
            &patch,
            &motion,
            &film(0.3e-6),
            &Lubricant {
                shear: ShearModel::Newtonian(Newtonian),
                ..newtonian_oil(0.01)
            },
            Quadrature::tensor(16, 12),
        );
        assert!((r.area / (0.5 * PI * 1.0e-3 * 0.2e-3) - 1.0).abs() < 1e-10);
    }
}

#[cfg(test)]
mod pole_tests {
    use super::*;
    use crate::lubricant::{Density, Houpert, Lubricant, ShearModel, ViscosityModel, WlfYasutomi};

    /// The exact pole lines are the sign changes of v₀t(ξ) found by dense sampling of the line
    /// geometry (an independent evaluation), for random groove contacts and motions.
    #[test]
    fn pole_lines_are_the_zeros_of_the_rolling_slip() {
        let oil = Lubricant::new(
            "t",
            ViscosityModel::WlfYasutomi(WlfYasutomi::five_p4e()),
            Density::new(1000.0, 288.15, 7e-4).expect("density"),
            0.14,
            2000.0,
            ShearModel::Houpert(Houpert::new(4e6, 2e6, 0.07).expect("shear")),
            0.1,
        )
        .expect("oil");
        let film = FilmState {
            central_thickness: 2e-7,
            temperature: 393.15,
            fluid_share: 1.0,
            shear_heating: false,
        };
        let mut seed = 12345u64;
        let mut uniform = |lo: f64, hi: f64| {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            lo + (hi - lo) * ((seed >> 11) as f64 / (1u64 << 53) as f64)
        };
        let mut found = 0;
        for _ in 0..400 {
            let angle: f64 = uniform(0.2, 1.2);
            let sign = if uniform(0.0, 1.0) < 0.5 { 1.0 } else { -1.0 };
            let d = 0.019;
            let patch = ContactPatch {
                ball_centre: Vector3::new(0.0, 0.0745, 0.0),
                normal: Vector3::new(sign * angle.sin(), -angle.cos(), 0.0),
                transverse_semi_axis: uniform(0.5e-3, 2.5e-3),
                rolling_semi_axis: 0.2e-3,
                max_pressure: 1.5e9,
                deformed_radius: 2.0 * 0.52 * d / (2.0 * 0.52 + 1.0),
                ball_radius: d / 2.0,
                transverse_limits: (-1.0, 1.0),
            };
            // A race speed that nearly rolls at the contact centre (v₀t(0) within ±5 % of the
            // ball's surface speed), where the pole lines lie inside the ellipse.
            let ball = Vector3::new(
                uniform(-4000.0, -2000.0),
                uniform(-2500.0, 2500.0),
                uniform(-50.0, 50.0),
            );
            let centre = LineGeometry::new(&patch, 0.0);
            let (_, ball_part, _) = centre.velocities(&SurfaceVelocities { ball, race: 0.0 });
            let race = ball_part * (1.0 + uniform(-0.05, 0.05)) / centre.a_t.w;
            let motion = SurfaceVelocities { ball, race };
            let context = Context {
                patch: &patch,
                motion: &motion,
                film: &film,
                node_film: &film,
                sensitivity: FilmSensitivity::default(),
                lubricant: &oil,
                level: 0,
                glass_pressure: f64::INFINITY,
                principal_values: true,
            };
            let a = patch.transverse_semi_axis;
            let mut cuts = Cuts::new(-FRAC_PI_2, FRAC_PI_2, (false, false));
            context.add_pole_cuts(&motion, &mut cuts);
            let slip = |xi: f64| LineGeometry::new(&patch, xi).velocities(&motion).1;
            let scale = slip(0.0).abs().max(1e-3);
            // Cuts are the zeros of the slip, plus its extremum (derivative zero).
            let mut exact = Vec::new();
            let (interior, n) = cuts.interior();
            for &(c, mirrored) in &interior[..n] {
                let xi = a * c.sin();
                let h = 1e-7 * a;
                let derivative = (slip(xi + h) - slip(xi - h)) / (2.0 * h);
                // Only zeros are mirrored (the principal values of the Hessians).
                assert!(
                    mirrored == 0.0 || slip(xi).abs() < 1e-9 * scale,
                    "cut at {xi}"
                );
                if slip(xi).abs() < 1e-9 * scale {
                    exact.push(xi);
                } else {
                    assert!(
                        derivative.abs() < 1e-5 * scale / a,
                        "cut at {xi}: neither a zero nor the extremum"
                    );
                }
            }
            let n = 20_000;
            let mut sampled = Vec::new();
            let mut previous = slip(-a);
            for k in 1..=n {
                let xi = -a + 2.0 * a * k as f64 / n as f64;
                let value = slip(xi);
                if previous * value < 0.0 {
                    sampled.push(xi);
                }
                previous = value;
            }
            exact.sort_by(f64::total_cmp);
            assert_eq!(exact.len(), sampled.len(), "{exact:?} vs {sampled:?}");
            for (e, s) in exact.iter().zip(&sampled) {
                assert!(
                    (e - s).abs() <= 2.0 * a / n as f64,
                    "{exact:?} vs {sampled:?}"
                );
            }
            found += exact.len();
        }
        assert!(
            found > 100,
            "the random set must contain pole lines: {found}"
        );
    }
}

#[cfg(test)]
mod derivative_tests {
    use super::*;
    use crate::lubricant::{Density, Houpert, Lubricant, ShearModel, ViscosityModel, WlfYasutomi};

    fn oil() -> Lubricant {
        // Mobil Jet II's WLF–Yasutomi set (data/lubricants/mobil-jet-ii.toml), Houpert shear.
        let viscosity = WlfYasutomi::mobil_jet_ii();
        Lubricant::new(
            "test",
            ViscosityModel::WlfYasutomi(viscosity),
            Density::new(1003.5, 288.15, 7.5e-4).expect("density"),
            0.14,
            2000.0,
            ShearModel::Houpert(Houpert::new(4e6, 2e6, 0.07).expect("shear")),
            0.1,
        )
        .expect("oil")
    }

    /// A spinning groove contact of the 4PCBB-1234 class with its spin pole inside the ellipse
    /// (`rolling_semi_axis` 0.18 mm), or a nearly circular one (1.2 mm) whose rolling-direction
    /// moments weigh as much as the transverse ones.
    fn contact(rolling_semi_axis: f64) -> (ContactPatch, SurfaceVelocities) {
        let d = 19.05e-3;
        let patch = ContactPatch {
            ball_centre: Vector3::new(1e-5, 0.0745, 0.0),
            normal: Vector3::new(-0.6, -0.8, 0.0),
            transverse_semi_axis: 1.6e-3,
            rolling_semi_axis,
            max_pressure: 1.25e9,
            deformed_radius: 2.0 * 0.525 * d / (2.0 * 0.525 + 1.0),
            ball_radius: d / 2.0,
            transverse_limits: (-1.0, 0.95),
        };
        let ball = Vector3::new(-3900.0, 2100.0, 35.0);
        let centre = LineGeometry::new(&patch, 0.0);
        let (_, rolling, _) = centre.velocities(&SurfaceVelocities { ball, race: 0.0 });
        // 1 % slip at the centre line.
        let race = rolling * 1.01 / centre.a_t.w;
        (patch, SurfaceVelocities { ball, race })
    }

    /// h(x) and ψ(x) as explicit functions of x (a quadratic and a linear model), so that
    /// finite differences can follow them.
    struct Model {
        h0: f64,
        dh: Vector4<f64>,
        d2h: Matrix4<f64>,
        psi0: f64,
        dpsi: Vector4<f64>,
        d2psi: Matrix4<f64>,
    }

    impl Model {
        fn at(&self, dx: &Vector4<f64>) -> (FilmState, FilmSensitivity) {
            let h = self.h0 + self.dh.dot(dx) + 0.5 * dx.dot(&(self.d2h * dx));
            let film = FilmState {
                central_thickness: h,
                temperature: 393.15,
                fluid_share: self.psi0 + self.dpsi.dot(dx) + 0.5 * dx.dot(&(self.d2psi * dx)),
                shear_heating: false,
            };
            let sensitivity = FilmSensitivity {
                d_thickness: self.dh + self.d2h * dx,
                d2_thickness: self.d2h,
                d_fluid_share: self.dpsi + self.d2psi * dx,
                d2_fluid_share: self.d2psi,
            };
            (film, sensitivity)
        }
    }

    fn shifted(motion: &SurfaceVelocities, dx: &Vector4<f64>) -> SurfaceVelocities {
        SurfaceVelocities {
            ball: motion.ball + Vector3::new(dx[0], dx[1], dx[2]),
            race: motion.race - dx[3],
        }
    }

    /// The analytic derivatives against central differences of the same quadrature with its
    /// nodes frozen (the derivative of the sum the code evaluates), h and ψ following x.
    #[test]
    fn derivatives_match_frozen_node_differences() {
        for b in [0.18e-3, 1.2e-3] {
            check_derivatives(b);
        }
    }

    fn check_derivatives(rolling_semi_axis: f64) {
        let (patch, motion) = contact(rolling_semi_axis);
        let lubricant = oil();
        let e = Vector3::new(0.3, -0.5, 0.8).normalize();
        let a = Vector3::new(0.0, 0.0, 1.0);
        let order = Derivatives::Second {
            moment_axis: e,
            force_axis: a,
        };
        let mut d2h = Matrix4::zeros();
        for i in 0..4 {
            for j in 0..4 {
                d2h[(i, j)] = 3e-15 * ((i + 1) * (j + 1)) as f64 / 16.0;
            }
        }
        // Realistic film sensitivities, then ones 30 and 300 times larger so that the h terms
        // dominate and a slip in any of them shows; ψ fixed, varying, and varying 30 times
        // more (mixed lubrication near Λ = 1).
        for (psi_gain, h_gain) in [
            (0.0, 0.0),
            (1.0, 1.0),
            (0.0, 1.0),
            (0.0, 30.0),
            (0.0, 300.0),
            (30.0, 0.0),
            (30.0, 30.0),
        ] {
            let model = Model {
                h0: 2.0e-7,
                dh: Vector4::new(3e-11, -2e-11, 1e-11, 4e-11) * h_gain,
                d2h: d2h * h_gain,
                psi0: 0.9,
                dpsi: Vector4::new(2e-4, 1e-4, -3e-4, 1e-4) * psi_gain,
                d2psi: d2h * (1e5 * psi_gain),
            };
            let base_film = model.at(&Vector4::zeros()).0;
            let evaluate = |dx: &Vector4<f64>| {
                let (film, sens) = model.at(dx);
                integrate_with(
                    &patch,
                    &shifted(&motion, dx),
                    &film,
                    Some(&sens),
                    &lubricant,
                    Quadrature::DEFAULT,
                    order,
                    Some((&motion, &base_film)),
                )
            };
            let base = evaluate(&Vector4::zeros());
            let steps = [2e-4, 2e-4, 2e-4, 5e-5];
            for k in 0..4 {
                let mut dx = Vector4::zeros();
                dx[k] = steps[k];
                let (plus, minus) = (evaluate(&dx), evaluate(&-dx));
                let h = 2.0 * steps[k];
                let df = (plus.values.force() - minus.values.force()) / h;
                let dm = (plus.values.moment - minus.values.moment) / h;
                let dp = (plus.values.power() - minus.values.power()) / h;
                // Component-wise: |analytic − difference| ≤ 1e-5 |difference| + 1e-7 × (the
                // norm of the whole derivative), central differences being accurate to ~1e-7.
                let close = |analytic: f64, numeric: f64, norm: f64| {
                    (analytic - numeric).abs() <= 1e-5 * numeric.abs() + 1e-7 * norm
                };
                for i in 0..3 {
                    assert!(
                        close(base.d_force[(i, k)], df[i], base.d_force.norm()),
                        "dF{i}/dx{k}: {} vs {}",
                        base.d_force[(i, k)],
                        df[i]
                    );
                    assert!(
                        close(base.d_moment[(i, k)], dm[i], base.d_moment.norm()),
                        "dM{i}/dx{k}: {} vs {}",
                        base.d_moment[(i, k)],
                        dm[i]
                    );
                }
                assert!(
                    close(base.d_power[k], dp, base.d_power.norm()),
                    "dP/dx{k}: {} vs {dp}",
                    base.d_power[k]
                );
                {
                    let d2p = (plus.d_power - minus.d_power) / h;
                    let d2m = (plus.d_moment.transpose() * e - minus.d_moment.transpose() * e) / h;
                    let d2f = (plus.d_force.transpose() * a - minus.d_force.transpose() * a) / h;
                    for i in 0..4 {
                        let near = |m: &Matrix4<f64>, numeric: f64| {
                            (m[(i, k)] - numeric).abs() <= 1e-4 * numeric.abs() + 1e-6 * m.norm()
                        };
                        assert!(
                            near(&base.d2_power, d2p[i]),
                            "d2P/dx{i}dx{k}: {} vs {}",
                            base.d2_power[(i, k)],
                            d2p[i]
                        );
                        assert!(
                            near(&base.d2_moment_along, d2m[i]),
                            "d2(e·M)/dx{i}dx{k}: {} vs {}",
                            base.d2_moment_along[(i, k)],
                            d2m[i]
                        );
                        assert!(
                            near(&base.d2_force_along, d2f[i]),
                            "gain {h_gain} b {rolling_semi_axis}: d2(a·F)/dx{i}dx{k}: {} vs {}",
                            base.d2_force_along[(i, k)],
                            d2f[i]
                        );
                    }
                }
            }
            // The Hessians are symmetric (each is assembled as Bᵀ S B plus symmetric terms).
            for m in [base.d2_power, base.d2_moment_along, base.d2_force_along] {
                assert!((m - m.transpose()).norm() < 1e-9 * m.norm());
            }
        }
    }
}
