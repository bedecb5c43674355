//! The cage: every ball solved at a trial cage speed, the cage torque balance (paper eq. 14)
//! with the land journal, and its root ω_c (docs/model.md §8.3–8.4).
//!
//! T(ω_c) = Σ_j T_j + T_land, T_j = r_j F_CBC,j + μ_RC σ_j F_CBC,j (D/2) ω_x,j/|ω_xr,j| the
//! torque of ball j on its pocket (normal force and friction), T_land the land friction
//! μF (D_r/2) sign(ω_guide − ω_c) under the resultant of the pocket forces. Its slope
//! dT/dω_c is exact: every ball's dω_j/dω_c comes from its hypothesis (implicit derivative),
//! the land's from [`crate::cage::ShortJournal::state_with_slopes`].
//!
//! The root is searched over the whole range between the ring speeds by a safeguarded Newton
//! method: Newton steps (the balls warm-started from the nearest solved cage speed with the
//! first-order predictor ω_j + dω_j/dω_c Δω_c), growing steps towards the sign of T until the
//! root is bracketed, then Newton inside the bracket with bisection whenever a step leaves it or
//! |T| does not halve. T is continuous but kinked where a ball changes pocket regime (set-valued
//! in the limit of many balls changing together), which is what the bracket is for. The
//! balance holds when |T| ≤ 10⁻⁹ (Σ_j |T_j| + |T_land|) (plus the torque of the ball solves'
//! force resolution); a cage speed is reported as converged only at |T| ≤ 10⁻⁶ of that.
//!
//! Where T jumps across zero (the balls change branch) and neither the branch across the jump
//! nor a mixture of balls on the two branches has a root, the cage chatters across the jump:
//! the result is the Filippov sliding state of `sliding_state`, the two states with the share
//! of time that makes the mean torque vanish.

use super::hypothesis::{KNOWN_MINIMA, KnownMinimum, PocketRegime, same_minimum};
use super::{BallForceModel, BallKinematics, BallStart, KinematicHypothesis, QuasiDynamicProblem};
use crate::cage::{CageGuidance, JournalState};
use crate::quasi_static::QuasiStaticSolution;
use nalgebra::Vector3;
use rayon::prelude::*;

/// A cage speed [rad/s], the cage torque there [N m] and its slope dT/dω_c [N m s].
type Sample = (f64, f64, f64);

/// A cage root and every evaluation of its search.
type CageRoot = (CageEvaluation, Vec<CageEvaluation>);

/// Relative cage torque residual at which the cage search stops (the ball solves resolve the
/// torque to ~10⁻⁸ of its scale).
const TARGET: f64 = 1e-8;
/// Relative cage torque residual below which a cage speed is accepted.
pub(super) const CAGE_TOLERANCE: f64 = 1e-6;
/// Cage speeds tried at most in one search.
const MAX_EVALUATIONS: usize = 60;

/// Which other steady states the cage solve checks at its root (power minimisation).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum GlobalCheck {
    /// None: the branch the search continues.
    None,
    /// The local minima met so far and the starts of control by every loaded contact.
    Discover,
    /// The local minima met so far (every ball's own and its known other minima).
    Known,
}

/// The balls of one quasi-static state and which of them share a kinematic solve.
pub(super) struct BallSet<'a> {
    pub(super) balls: Vec<BallForceModel<'a>>,
    /// For every ball the first ball with the same state.
    pub(super) groups: Vec<usize>,
}

/// The kinematics of all balls at one cage speed.
#[derive(Clone, Debug)]
pub(super) struct CageEvaluation {
    pub(super) cage_speed: f64,
    pub(super) motions: Vec<BallKinematics>,
    /// T(ω_c) [N m].
    pub(super) torque: f64,
    /// dT/dω_c [N m s].
    pub(super) torque_slope: f64,
    pub(super) land: JournalState,
    pub(super) land_force: [f64; 2],
    pub(super) land_torque: f64,
    /// Σ_j |T_j| + |T_land| + the resolution floor: the scale of the cage torque [N m].
    pub(super) torque_scale: f64,
    /// A Filippov sliding state at a jump of T across zero (docs/model.md §8.4): the cage
    /// chatters across the jump; these motions are the state it spends most of its time in,
    /// `sliding.other` the state across the jump and `sliding.share` the time in it. `torque`
    /// and `torque_scale` are then the time means; the other fields are the main state's.
    pub(super) sliding: Option<Box<Sliding>>,
}

/// The other state of a sliding cage and the share of time s in it, s = T/(T − T_other) with T
/// the torque of the reported state and T_other the other's (either side of the jump), so that
/// the time-mean torque (1 − s)T + s T_other vanishes; s ≤ 0.5.
#[derive(Clone, Debug)]
pub(super) struct Sliding {
    pub(super) other: CageEvaluation,
    pub(super) share: f64,
}

/// The time mean (1 − s) `main` + s `other` of a quantity of a sliding cage's two states, s the
/// share of time in the other.
pub(super) fn time_mean(main: f64, other: f64, share: f64) -> f64 {
    (1.0 - share) * main + share * other
}

impl CageEvaluation {
    /// |T| relative to its scale.
    pub(super) fn relative_torque(&self) -> f64 {
        self.torque.abs() / self.torque_scale
    }

    /// The first ball whose solve failed.
    pub(super) fn failed_ball(&self) -> Option<usize> {
        self.motions.iter().position(|m| !m.converged)
    }

    /// Every ball remembers the state of the same ball in `other` (the same balls solved by
    /// another search) and the minima it knows ([`BallKinematics::remember`]).
    pub(super) fn remember(&mut self, other: &Self) {
        for (m, o) in self.motions.iter_mut().zip(&other.motions) {
            m.remember(o);
        }
    }
}

impl QuasiDynamicProblem {
    /// The balls of a quasi-static state, built once for all the cage speeds tried on it.
    pub(super) fn ball_set<'a>(&'a self, qs: &QuasiStaticSolution) -> BallSet<'a> {
        BallSet {
            balls: self.ball_models(qs),
            groups: identical_balls(qs),
        }
    }

    /// Every ball at `cage_speed` (kinematics solved unless `given`), and the cage torque.
    pub(super) fn evaluate_cage(
        &self,
        qs: &QuasiStaticSolution,
        set: &BallSet,
        cage_speed: f64,
        starts: &[BallStart],
        given: bool,
    ) -> CageEvaluation {
        let (balls, groups) = (&set.balls, &set.groups);
        let hypothesis = if given {
            KinematicHypothesis::RaceControl
        } else {
            self.options.hypothesis
        };
        // A ball shares its group leader's solve only when it also starts from the leader's
        // state (at a branch jump identical balls may follow different branches).
        let leader = |j: usize| {
            let l = groups[j];
            let (a, b) = (&starts[l], &starts[j]);
            let same = a.pocket == b.pocket
                && a.global == b.global
                && a.discover == b.discover
                && (a.omega - b.omega).norm() <= 1e-9 * a.omega.norm();
            if same { l } else { j }
        };
        let leaders: Vec<usize> = (0..balls.len()).filter(|&j| leader(j) == j).collect();
        let solved: Vec<(usize, BallKinematics)> = leaders
            .par_iter()
            .map(|&j| (j, hypothesis.solve(&balls[j], cage_speed, starts[j])))
            .collect();
        let mut by_leader = vec![None; balls.len()];
        for (j, m) in solved {
            by_leader[j] = Some(m);
        }
        let motions: Vec<BallKinematics> = (0..balls.len())
            .map(|j| by_leader[leader(j)].expect("every group has its leader solved"))
            .collect();
        self.cage_balance(qs, balls, cage_speed, motions)
    }

    /// The cage torque, its slope and the land state for the balls' motions.
    pub(super) fn cage_balance(
        &self,
        qs: &QuasiStaticSolution,
        balls: &[BallForceModel],
        cage_speed: f64,
        motions: Vec<BallKinematics>,
    ) -> CageEvaluation {
        let mut torque = 0.0;
        let mut slope = 0.0;
        let mut scale = 0.0;
        let mut resultant = [0.0; 2];
        let mut resultant_slope = [0.0; 2];
        for ((motion, result), ball) in motions.iter().zip(&qs.balls).zip(balls) {
            let c = &motion.cage;
            torque += c.torque;
            slope += c.torque_slope;
            scale += c.torque.abs() + torque_floor(ball);
            let (sin, cos) = result.azimuth.sin_cos();
            // (F_r e_r + F_t e_t) in (y, z): e_r = (cos ψ, sin ψ), e_t = (−sin ψ, cos ψ).
            resultant[0] += c.force.y * cos - c.force.z * sin;
            resultant[1] += c.force.y * sin + c.force.z * cos;
            resultant_slope[0] += c.force_slope.y * cos - c.force_slope.z * sin;
            resultant_slope[1] += c.force_slope.y * sin + c.force_slope.z * cos;
        }
        let (land, land_torque, land_slope) =
            self.land(balls, cage_speed, resultant, resultant_slope);
        CageEvaluation {
            cage_speed,
            motions,
            torque: torque + land_torque,
            torque_slope: slope + land_slope,
            land,
            land_force: resultant,
            land_torque,
            torque_scale: scale + land_torque.abs(),
            sliding: None,
        }
    }

    /// The land journal under the resultant pocket force, its torque on the cage and that
    /// torque's slope d/dω_c.
    pub(super) fn land(
        &self,
        balls: &[BallForceModel],
        cage_speed: f64,
        resultant: [f64; 2],
        resultant_slope: [f64; 2],
    ) -> (JournalState, f64, f64) {
        let speeds = self.quasi_static.speeds();
        let (journal, guide) = match (self.cage.guidance, self.cage.journal) {
            (CageGuidance::InnerRing, Some(j)) => (j, speeds.inner),
            (CageGuidance::OuterRing, Some(j)) => (j, speeds.outer),
            _ => {
                return (
                    JournalState {
                        sommerfeld: f64::INFINITY,
                        eccentricity: 0.0,
                        friction_coefficient: 0.0,
                        friction_force: 0.0,
                    },
                    0.0,
                    0.0,
                );
            }
        };
        let viscosity = balls.first().map_or(0.0, BallForceModel::cavity_viscosity);
        let load = resultant[0].hypot(resultant[1]);
        let load_slope = if load > 0.0 {
            (resultant[0] * resultant_slope[0] + resultant[1] * resultant_slope[1]) / load
        } else {
            0.0
        };
        let relative = guide - cage_speed;
        let (state, slopes) = journal.state_with_slopes(load, viscosity, relative);
        let arm = journal.land_diameter / 2.0 * relative.signum();
        (
            state,
            state.friction_force * arm,
            arm * (slopes.load * load_slope - slopes.speed),
        )
    }

    /// The range of cage speeds strictly between the ring speeds.
    pub(super) fn cage_speed_range(&self) -> (f64, f64) {
        let speeds = self.quasi_static.speeds();
        let (lo, hi) = (
            speeds.inner.min(speeds.outer),
            speeds.inner.max(speeds.outer),
        );
        let margin = 1e-6 * (hi - lo);
        (lo + margin, hi - margin)
    }

    /// The cage speed that balances the cage (eq. 14), every ball solved at each trial, from
    /// the guess `guess` and the ball starts `starts` (updated to the solution's).
    pub(super) fn solve_cage(
        &self,
        qs: &QuasiStaticSolution,
        guess: f64,
        starts: &mut [BallStart],
        global_check: GlobalCheck,
    ) -> std::result::Result<CageEvaluation, String> {
        let set = self.ball_set(qs);
        let (mut x, mut solved) = match self.cage_root(qs, &set, guess, starts) {
            Ok(found) => found,
            Err(CageFailure::Failed(message)) => return Err(message),
            Err(CageFailure::Jump {
                message,
                other,
                at,
                sides,
            }) => {
                // The search ran into the end of its branch: the other branch, from the far
                // side of the jump; failing that, the balls shared between the two branches.
                let mut retried = other.and_then(|mut other| {
                    self.cage_root(qs, &set, at, &mut other)
                        .ok()
                        .map(|found| (found, other))
                });
                if retried.is_none()
                    && let Some(sides) = &sides
                {
                    retried = self.mixed_root(qs, &set, sides);
                }
                match (retried, sides) {
                    (Some((found, other)), _) => {
                        starts.copy_from_slice(&other);
                        found
                    }
                    // No branch and no mixture of branches balances the cage: the cage
                    // chatters across the jump, the Filippov sliding state.
                    (None, Some(sides)) => {
                        let repelling = sides.0.cage_speed > sides.1.cage_speed;
                        match sliding_state(*sides) {
                            Some(x) => {
                                for (s, m) in starts.iter_mut().zip(&x.motions) {
                                    *s = BallStart::from_solution(m);
                                }
                                (x, Vec::new())
                            }
                            None if repelling => {
                                return Err(format!(
                                    "{message}; the jump repels the cage (T < 0 below it, T > 0 above), so no sliding state holds it there either"
                                ));
                            }
                            None => return Err(message),
                        }
                    }
                    (None, None) => return Err(message),
                }
            }
        };
        if self.options.hypothesis != KinematicHypothesis::PowerMinimisation
            || global_check == GlobalCheck::None
        {
            return Ok(x);
        }
        // Several steady states may exist (a ball can have several local minima of its
        // power, e.g. rolling controlled by the inner or by the outer contacts). At the cage
        // root every ball is also solved from the other minima met during the search and from
        // control by each contact; where a ball has a state of lower power, the cage root is
        // sought again from those states, and the steady state of least power is kept. A
        // ball-level minimum that leaves no cage balance (its branch ends before the cage
        // torque changes sign) is not a steady state.
        for _ in 0..3 {
            let mut global: Vec<BallStart> =
                x.motions.iter().map(BallStart::from_solution).collect();
            pool_known_minima(&mut global, &solved, x.cage_speed);
            for g in &mut global {
                g.global = true;
                g.discover = global_check == GlobalCheck::Discover;
            }
            let checked = self.evaluate_cage(qs, &set, x.cage_speed, &global, false);
            let moved = x.motions.iter().zip(&checked.motions).any(|(a, b)| {
                b.converged
                    && b.forces.power < a.forces.power * (1.0 - 1e-9)
                    && (b.pocket != a.pocket || (b.omega - a.omega).norm() > 0.02 * a.omega.norm())
            });
            if !moved {
                // The state stays; the other minima the search met are carried with it (a
                // continuation, e.g. the second pass of §8.5, revisits them).
                x.remember(&checked);
                break;
            }
            let mut other: Vec<BallStart> = checked
                .motions
                .iter()
                .map(BallStart::from_solution)
                .collect();
            match self.cage_root(qs, &set, x.cage_speed, &mut other) {
                Ok((y, more)) if self.bearing_power(&y) < self.bearing_power(&x) => {
                    (x, solved) = (y, more);
                    starts.copy_from_slice(&other);
                }
                _ => break,
            }
        }
        Ok(x)
    }

    /// The steady state at a jump of the cage torque across zero where the balls' least-power
    /// kinematics change branch (docs/model.md §8.4): at the jump both branches are minima of
    /// nearly equal power, and the cage balances with some balls on each. From the states just
    /// below (`sides.0`, T > 0) and above (`sides.1`, T < 0) the jump, the balls are moved one
    /// by one from the upper side's branch to the lower side's, those whose torque changes most
    /// first, until the torque at the jump changes sign; the cage root is then sought with
    /// each ball continuing its own branch (k and k − 1 balls moved). None if neither balances.
    fn mixed_root(
        &self,
        qs: &QuasiStaticSolution,
        set: &BallSet,
        sides: &(CageEvaluation, CageEvaluation),
    ) -> Option<(CageRoot, Vec<BallStart>)> {
        let (below, above) = sides;
        let n = below.motions.len();
        let change = |j: usize| below.motions[j].cage.torque - above.motions[j].cage.torque;
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&a, &b| change(b).total_cmp(&change(a)));
        let mut torque = above.torque;
        let mut moved: usize = 0;
        for &j in &order {
            if torque >= 0.0 {
                break;
            }
            torque += change(j);
            moved += 1;
        }
        let mid = 0.5 * (below.cage_speed + above.cage_speed);
        for k in [moved, moved.saturating_sub(1)] {
            if k == 0 || k == n {
                continue;
            }
            let mut starts: Vec<BallStart> =
                above.motions.iter().map(BallStart::from_solution).collect();
            for &j in &order[..k] {
                starts[j] = BallStart::from_solution(&below.motions[j]);
            }
            for s in &mut starts {
                s.global = false;
            }
            if let Ok(found) = self.cage_root(qs, set, mid, &mut starts) {
                return Some((found, starts));
            }
        }
        None
    }

    /// The dissipation of the balls (contacts, pocket, drag) and the land of an evaluation
    /// \[W\] (the steady states are compared by it); of a sliding state, the time mean.
    pub(super) fn bearing_power(&self, e: &CageEvaluation) -> f64 {
        match &e.sliding {
            Some(s) => time_mean(self.state_power(e), self.state_power(&s.other), s.share),
            None => self.state_power(e),
        }
    }

    /// Whether two evaluations are sliding states at the same jump (their cage speeds within
    /// 2·10⁻⁶ of the range: the jump is isolated to 10⁻⁶): their mean powers differ by where the
    /// ends of the bracket fell, not by a state.
    pub(super) fn same_jump(&self, a: &CageEvaluation, b: &CageEvaluation) -> bool {
        let (lo, hi) = self.cage_speed_range();
        a.sliding.is_some()
            && b.sliding.is_some()
            && (a.cage_speed - b.cage_speed).abs() <= 2e-6 * (hi - lo)
    }

    /// [`Self::bearing_power`] of the state of the motions alone.
    fn state_power(&self, e: &CageEvaluation) -> f64 {
        let speeds = self.quasi_static.speeds();
        let guide = match self.cage.guidance {
            CageGuidance::InnerRing => speeds.inner,
            CageGuidance::OuterRing => speeds.outer,
            CageGuidance::Ball => e.cage_speed,
        };
        let land = self.cage.journal.map_or(0.0, |j| {
            e.land.friction_force * j.land_diameter / 2.0 * (guide - e.cage_speed).abs()
        });
        e.motions
            .iter()
            .map(|m| m.forces.power + m.forces.drag_power)
            .sum::<f64>()
            + land
    }

    /// The root of the cage torque, every ball continued from its start along the search.
    fn cage_root(
        &self,
        qs: &QuasiStaticSolution,
        set: &BallSet,
        guess: f64,
        starts: &mut [BallStart],
    ) -> std::result::Result<(CageEvaluation, Vec<CageEvaluation>), CageFailure> {
        let (lo, hi) = self.cage_speed_range();
        let span = hi - lo;
        let mut solved: Vec<CageEvaluation> = Vec::new();
        // Solves at `w`, the balls warm-started from the nearest solved cage speed.
        let at = |w: f64, solved: &mut Vec<CageEvaluation>, starts: &mut [BallStart]| {
            if let Some(near) = solved.iter().min_by(|a, b| {
                (a.cage_speed - w)
                    .abs()
                    .total_cmp(&(b.cage_speed - w).abs())
            }) {
                predict(starts, near, w);
            }
            let e = self.evaluate_cage(qs, set, w, starts, false);
            solved.push(e.clone());
            e
        };
        let check = |e: &CageEvaluation| match e.failed_ball() {
            Some(j) => Err(CageFailure::Failed(format!(
                "the kinematics of ball {} did not converge at ω_c = {:.4} rad/s (residual {:.3e}, {} iterations)",
                j + 1,
                e.cage_speed,
                e.motions[j].residual,
                e.motions[j].iterations
            ))),
            None => Ok(()),
        };
        let mut x = at(guess.clamp(lo, hi), &mut solved, starts);
        check(&x)?;
        // The bracket: the speeds with T > 0 (the balls drive the cage: the root is faster)
        // and T < 0.
        // The nearest evaluated (cage speed, torque) below and above the root.
        let (mut below, mut above): (Option<Sample>, Option<Sample>) = (None, None);
        let mut free_step = 1e-3 * span;
        let mut bisect = false;
        let mut previous: Option<(f64, f64)> = None;
        let mut previous_regimes: Vec<PocketRegime> = Vec::new();
        let mut creeping = 0;
        for _ in 0..MAX_EVALUATIONS {
            if x.relative_torque() <= TARGET {
                break;
            }
            let w = x.cage_speed;
            if x.torque > 0.0 {
                below = Some((w, x.torque, x.torque_slope));
            } else {
                above = Some((w, x.torque, x.torque_slope));
            }
            // The exact slope, or the secant of the last two cage speeds once they are close
            // (the slope carries the error of the ball Hessians; the secant converges
            // superlinearly on the smooth stretches of T).
            let regimes: Vec<PocketRegime> = x.motions.iter().map(|m| m.pocket).collect();
            let slope = match previous {
                Some((wp, tp)) if (wp - w).abs() < 0.05 * span && previous_regimes == regimes => {
                    let secant = (x.torque - tp) / (w - wp);
                    if secant.is_finite() && secant * x.torque_slope > 0.0 {
                        secant
                    } else {
                        x.torque_slope
                    }
                }
                _ => x.torque_slope,
            };
            previous = Some((w, x.torque));
            previous_regimes = regimes;
            let newton = w - x.torque / slope;
            let bracketed = below.is_some() && above.is_some();
            let next = match (below, above) {
                (Some((a, ta, sa)), Some((b, tb, sb))) => {
                    let (l, h) = (a.min(b), a.max(b));
                    if (h - l) <= 1e-12 * span {
                        break;
                    }
                    // A jump of T across zero (the balls' kinematics change branch): no root.
                    // Recognised once the bracket is so narrow that the slopes at its ends
                    // explain less than 1 % of the torque change across it (the torque of a
                    // ball that moves continuously onto a wall changes with the wall's slope,
                    // which the end on the wall carries), or at 10⁻⁹ of the range once they
                    // explain less than 10 % of it.
                    let floor = CAGE_TOLERANCE * x.torque_scale;
                    let explained = (h - l) * sa.abs().max(sb.abs());
                    let unexplained = ((h - l) <= 1e-6 * span
                        && (ta - tb).abs() > 100.0 * explained)
                        || ((h - l) <= 1e-9 * span && (ta - tb).abs() > 10.0 * explained);
                    if unexplained && ta.abs() > floor && tb.abs() > floor {
                        // The states on the side the search did not start from: another
                        // branch, whose own root may lie elsewhere.
                        let start_sign = solved.first().map_or(1.0, |e| e.torque.signum());
                        let far = if start_sign > 0.0 { b } else { a };
                        let other = solved
                            .iter()
                            .find(|e| e.cage_speed == far)
                            .map(|e| e.motions.iter().map(BallStart::from_solution).collect());
                        let side = |v: f64| solved.iter().find(|e| e.cage_speed == v).cloned();
                        let sides = side(a).zip(side(b));
                        return Err(CageFailure::Jump {
                            message: format!(
                                "the cage torque jumps from {ta:+.3e} to {tb:+.3e} N m at ω_c = {w:.6} rad/s (the ball kinematics change branch): no cage balance there"
                            ),
                            other,
                            at: far,
                            sides: sides.map(Box::new),
                        });
                    }
                    if !bisect && newton.is_finite() && newton > l && newton < h {
                        newton
                    } else {
                        0.5 * (l + h)
                    }
                }
                _ => {
                    let mut step = if newton.is_finite() && x.torque_slope < 0.0 {
                        (newton - w).clamp(-free_step, free_step)
                    } else {
                        x.torque.signum() * free_step
                    };
                    // Not beyond the nearest change of a ball's pocket regime (5 % past it):
                    // T changes slope there (flat while the balls float, steep on a wall).
                    let change = x
                        .motions
                        .iter()
                        .map(|m| m.regime_change)
                        .filter(|d| d.is_finite() && d * step > 0.0)
                        .fold(f64::INFINITY, |a, d| a.min(d.abs()));
                    // The first-order estimate of the change lags where it moves with ω_c:
                    // after consecutive limited steps the margin doubles (no creeping).
                    let mut limited = false;
                    if change.is_finite() {
                        let limit = 1.05 * 2f64.powi(creeping) * change + 1e-9 * span;
                        if step.abs() > limit || (newton.is_finite() && (newton - w).abs() > limit)
                        {
                            // (Also a Newton step from a flat stretch: to the regime change.)
                            step = step.signum() * limit;
                            limited = true;
                        }
                    }
                    creeping = if limited { (creeping + 1).min(20) } else { 0 };
                    free_step *= 4.0;
                    (w + step).clamp(lo, hi)
                }
            };
            if next == w {
                // Every ball floating: under power minimisation a floating ball follows any
                // cage speed with no pocket force, so the land's drag alone acts on the cage
                // and vanishes only at the guiding ring's speed (docs/model.md §8.4).
                // Or at some of the cage speeds the search tried before it ran on to states
                // in which the balls leave their float: those are named.
                let floated: Vec<f64> = solved
                    .iter()
                    .filter(|e| only_land_drag(e))
                    .map(|e| e.cage_speed)
                    .collect();
                let (a, b) = floated
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                        (a.min(v), b.max(v))
                    });
                let reason = match floated.len() {
                    _ if only_land_drag(&x) => format!("; {FLOATING}"),
                    0 => String::new(),
                    1 => format!("; at the cage speed {a:.4} rad/s the search tried, {FLOATED}"),
                    n => format!(
                        "; at {n} of the cage speeds the search tried, {a:.4} to {b:.4} rad/s, {FLOATED}"
                    ),
                };
                return Err(CageFailure::Failed(format!(
                    "the cage torque balance has no root between the ring speeds {lo:.3} and {hi:.3} rad/s (torque {:.3e} N m at ω_c = {w:.4} rad/s){reason}",
                    x.torque
                )));
            }
            let previous = x.torque.abs();
            // A ball that finds no valid state at the trial speed (its branch ends between, or
            // the step carried it out of its basin): the trial moves back towards the last
            // solved speed, halving the step (at most 8 times).
            let mut trial = next;
            let mut y = at(trial, &mut solved, starts);
            for _ in 0..8 {
                if y.failed_ball().is_none() {
                    break;
                }
                solved.pop();
                trial = 0.5 * (w + trial);
                y = at(trial, &mut solved, starts);
            }
            check(&y)?;
            x = y;
            // Bisect next if a bracketed step did not halve |T| (a kink of T).
            bisect = bracketed && x.torque.abs() > 0.5 * previous;
        }
        if x.relative_torque() > CAGE_TOLERANCE {
            return Err(CageFailure::Failed(format!(
                "the cage torque balance did not converge: residual {:.3e} of the pocket and land torques at ω_c = {:.4} rad/s after {} cage speeds",
                x.relative_torque(),
                x.cage_speed,
                solved.len()
            )));
        }
        for (s, m) in starts.iter_mut().zip(&x.motions) {
            *s = BallStart::from_solution(m);
        }
        Ok((x, solved))
    }
}

/// Why power minimisation can leave the cage unbalanced (docs/model.md §8.4).
pub(super) const FLOATING: &str = "every ball floats in its pocket (no pocket force) and the land's drag alone acts on the cage, driving it to the guiding ring's speed: the hypothesis has no steady state here, the equilibrium hypothesis balances the cage through the balls' tangential force balance";

/// The same, of states met before (at other cage speeds, or on another geometry).
pub(super) const FLOATED: &str = "every ball floated in its pocket (no pocket force) and only the land's drag acted on the cage, driving it towards the guiding ring's speed: a floating ball follows any cage speed, so power minimisation does not hold the cage there; the equilibrium hypothesis balances the cage through the balls' tangential force balance";

/// Whether every ball of `e` floats in its pocket (the state carried; of a sliding state the
/// side with the larger share), so that in that state only the land's drag acts on the cage.
pub(super) fn only_land_drag(e: &CageEvaluation) -> bool {
    e.land_torque != 0.0 && e.motions.iter().all(|m| m.pocket == PocketRegime::Floating)
}

/// The Filippov sliding state of a jump of the cage torque across zero (Filippov 1988, §4 of
/// ch. 2: on a discontinuity surface whose two sides both point at it, the motion slides along
/// it with the convex combination of the two vector fields that is tangent to it). Here the
/// surface is the cage speed ω* of the jump and the field the cage's angular acceleration,
/// J ω̇_c = T(ω_c): T₊ > 0 below ω*, T₋ < 0 above, so the cage is driven back to ω* from both
/// sides and stays there, the balls switching between the two states so that the time-mean
/// torque (1 − θ)T₊ + θT₋ vanishes, θ = T₊/(T₊ − T₋) the share of time above. `sides` are the
/// evaluations at the ends of the bracket that isolated the jump (T > 0 below, T < 0 above).
/// The state returned carries the motions of the side with the larger share and the other
/// side in `sliding`; None unless the jump attracts the cage (T₊ > 0 at the lower cage speed,
/// T₋ < 0 at the higher: a repelling jump has no sliding state) and every ball converged on
/// both sides.
fn sliding_state((below, above): (CageEvaluation, CageEvaluation)) -> Option<CageEvaluation> {
    let (t_plus, t_minus) = (below.torque, above.torque);
    if !(t_plus > 0.0 && t_minus < 0.0 && below.cage_speed < above.cage_speed)
        || below.failed_ball().is_some()
        || above.failed_ball().is_some()
    {
        return None;
    }
    let above_share = t_plus / (t_plus - t_minus);
    let (mut main, other, share) = if above_share >= 0.5 {
        (above, below, 1.0 - above_share)
    } else {
        (below, above, above_share)
    };
    main.torque = time_mean(main.torque, other.torque, share);
    main.torque_scale = time_mean(main.torque_scale, other.torque_scale, share);
    main.sliding = Some(Box::new(Sliding { other, share }));
    Some(main)
}

/// Why a cage root search stopped.
pub(super) enum CageFailure {
    /// T jumps across zero where the ball kinematics change branch; `other` holds the ball
    /// states on the far side (at cage speed `at`), the start of another branch.
    Jump {
        message: String,
        other: Option<Vec<BallStart>>,
        at: f64,
        /// The evaluations just below and just above the jump.
        sides: Option<Box<(CageEvaluation, CageEvaluation)>>,
    },
    /// Any other failure.
    Failed(String),
}

/// Ball starts at cage speed `w` from a solved evaluation: ω_j + dω_j/dω_c (w − ω_c), the
/// pocket regimes remembered.
pub(super) fn predict(starts: &mut [BallStart], from: &CageEvaluation, w: f64) {
    let dw = w - from.cage_speed;
    for (s, m) in starts.iter_mut().zip(&from.motions) {
        // The first-order change, at most 5 % of |ω_j| (beyond, the linear prediction is not
        // to be trusted and may carry the start into another basin).
        let mut change: Vector3<f64> = m.sensitivity * dw;
        let cap = 0.05 * m.omega.norm();
        if change.norm() > cap {
            change *= cap / change.norm();
        }
        let predicted: Vector3<f64> = m.omega + change;
        *s = BallStart {
            omega: if predicted.iter().all(|v| v.is_finite()) && predicted.norm() > 0.0 {
                predicted
            } else {
                m.omega
            },
            ..BallStart::from_solution(m)
        };
    }
}

/// Every local minimum found for each ball during a cage search, continued at every trial
/// cage speed (the global minimum is taken among them): the distinct states (pocket regime, ω
/// within 2 %) of the solved cage speeds, the nearest version of each, besides the start.
fn pool_known_minima(starts: &mut [BallStart], solved: &[CageEvaluation], w: f64) {
    let mut order: Vec<&CageEvaluation> = solved.iter().collect();
    order.sort_by(|a, b| {
        (a.cage_speed - w)
            .abs()
            .total_cmp(&(b.cage_speed - w).abs())
    });
    for (j, start) in starts.iter_mut().enumerate() {
        // The start's own state and the minima it carries (all that is known at a root
        // without a search of its own, e.g. a sliding state's), then the searched ones.
        let mut states: Vec<KnownMinimum> = vec![(start.omega, start.pocket)];
        let searched = order.iter().flat_map(|e| {
            let m = &e.motions[j];
            std::iter::once((m.omega, m.pocket)).chain(m.known.iter().flatten().copied())
        });
        for state in start.known.iter().flatten().copied().chain(searched) {
            if !states.iter().any(|s| same_minimum(s, &state)) && states.len() <= KNOWN_MINIMA {
                states.push(state);
            }
        }
        start.known = [None; KNOWN_MINIMA];
        for (slot, state) in start.known.iter_mut().zip(states.into_iter().skip(1)) {
            *slot = Some(state);
        }
    }
}

/// For every ball the first ball with the same quasi-static state (contact loads, normals,
/// ellipses and truncation equal to 10⁻¹⁰ relative, the round-off of the quasi-static solve
/// between symmetric balls): those share their kinematics.
pub(super) fn identical_balls(qs: &QuasiStaticSolution) -> Vec<usize> {
    let same = |a: &crate::quasi_static::BallResult, b: &crate::quasi_static::BallResult| {
        let close = |x: f64, y: f64, s: f64| (x - y).abs() <= 1e-10 * s;
        let scale = a
            .contacts
            .iter()
            .map(|c| c.load)
            .fold(0.0, f64::max)
            .max(1e-300);
        close(a.axial_position, b.axial_position, 1e-3)
            && close(a.radial_offset, b.radial_offset, 1e-3)
            && a.contacts.iter().zip(&b.contacts).all(|(c, d)| {
                close(c.load, d.load, scale)
                    && close(c.normal[0], d.normal[0], 1.0)
                    && close(c.normal[1], d.normal[1], 1.0)
                    && close(c.semi_major, d.semi_major, 1e-3)
                    && c.resting == d.resting
                    && close(
                        c.truncation.transverse_limits.0,
                        d.truncation.transverse_limits.0,
                        1.0,
                    )
                    && close(
                        c.truncation.transverse_limits.1,
                        d.truncation.transverse_limits.1,
                        1.0,
                    )
            })
    };
    let mut groups: Vec<usize> = Vec::with_capacity(qs.balls.len());
    for (j, ball) in qs.balls.iter().enumerate() {
        let leader = groups
            .iter()
            .copied()
            .filter(|&l| l == groups[l])
            .find(|&l| same(&qs.balls[l], ball))
            .unwrap_or(j);
        groups.push(leader);
    }
    groups
}

/// The part of the cage torque scale that stands for the resolution of the ball solves:
/// 10⁻² of the ball's load times its pitch radius, so that the cage tolerance (10⁻⁶ relative)
/// allows an absolute torque of 10⁻⁸ of the loads' torque, the acceptance of the ball solves
/// themselves. Without it, balls floating on F_CBC = 0 (a ball-guided cage under thrust, where
/// T vanishes over a whole range of cage speeds) would measure round-off against round-off.
pub(super) fn torque_floor(ball: &BallForceModel) -> f64 {
    1e-2 * ball.load_scale() * ball.centre().y
}
