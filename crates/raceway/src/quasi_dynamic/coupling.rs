//! The coupled iteration of one operating point (docs/model.md §8.5): quasi-static loads ⇄
//! ball and cage kinematics, until the tangential loading the quasi-static state was solved
//! with is the one its own kinematics produce.
//!
//! Each iteration solves the cage and every ball on the current quasi-static geometry
//! ([`QuasiDynamicProblem::solve_cage`]), turns their forces into the tangential loading of the
//! quasi-static model (contact traction per unit load, pocket friction, cage speed) and
//! compares it with the loading the current geometry was solved with: the coupling residual
//! is the largest difference of a tangential force relative to the largest contact load, or of
//! the cage speed relative to itself. Below the coupling tolerance every equation holds on the
//! reported state: the quasi-static equilibrium (its own tolerance), each ball's hypothesis and
//! the cage balance on that geometry, and the loading consistent with the kinematics. Else the
//! quasi-static state is solved again with the new loading (relaxed if the residual grows) and
//! the kinematics are continued from their last solution.

use super::cage_balance::{CageEvaluation, FLOATED, FLOATING, GlobalCheck, only_land_drag};
use super::solution;
use super::{
    BallForceModel, BallStart, KinematicHypothesis, PocketRegime, QuasiDynamicProblem,
    QuasiDynamicSolution,
};
use crate::numerics::{Outcome, Termination};
use crate::quasi_static::{
    ImposedBall, MAX_CONTACTS, QuasiStaticSolution, SolverOptions, TangentialLoading,
    friction_force,
};
use crate::traction::QuadratureScheme;
use nalgebra::Vector3;

/// A coupled state the coupling left for one of lower power found on its final geometry (power
/// minimisation): every balance holds in it; if the coupling of the lower state fails, it is
/// the answer, flagged (docs/model.md §8.5).
struct LeftState {
    geometry: QuasiStaticSolution,
    evaluation: CageEvaluation,
    imposed: Option<TangentialLoading>,
    iteration: usize,
    residual: f64,
    /// Its power and that of the state found below it [W].
    power: f64,
    lower: f64,
}

/// The largest ratio of pure-rolling cage speeds over which a neighbour's state is continued.
const MAX_CONTINUATION_STEP: f64 = 1.25;

/// The state a coupled solve starts from.
#[derive(Clone, Copy, Debug)]
pub(super) enum Continuation<'a> {
    /// The quasi-static (race-control) start: every ball is solved at the first cage speed
    /// from control by every loaded contact (power minimisation); the other steady states
    /// are searched on the geometries the loading converges on.
    Cold,
    /// A neighbouring operating point's state (a sweep), continued; the other steady states
    /// are searched on the geometries the loading converges on.
    Neighbour(&'a QuasiDynamicSolution),
    /// This point's own state from the first pass with the search rule, on whose final
    /// geometry the search from control by every loaded contact was made: continued with the
    /// problem's rule; under power minimisation, once the loading has converged (also on the
    /// first geometry), every ball is solved again from its own state and the other minima
    /// it carries from the first pass's searches ([`GlobalCheck::Known`]), and the coupling
    /// goes on from a state of lower power. Searched afresh instead (measured before
    /// 2026-12-25, when the first geometry's root was searched too), the combined-load
    /// 4PCBB-1234 point (10 000 rpm) ends on the same state and takes 16.6 s instead of
    /// 11.1 s, the pure thrust 0.74 s instead of 0.43 s (criterion medians, docs/model.md
    /// §8.5).
    Searched(&'a QuasiDynamicSolution),
}

impl<'a> From<Option<&'a QuasiDynamicSolution>> for Continuation<'a> {
    fn from(previous: Option<&'a QuasiDynamicSolution>) -> Self {
        previous.map_or(Self::Cold, Self::Neighbour)
    }
}

impl QuasiDynamicProblem {
    /// One operating point (docs/model.md §8.5). The search for the steady state (cage root,
    /// branch jumps, other minima, coupling) is first run with the hypothesis' coarser
    /// [`KinematicHypothesis::search_quadrature`], and the problem's own rule then continues
    /// from that state: every reported quantity comes from the second pass, converged to the
    /// same tolerances as a single-pass solve (the first pass only supplies the start). Under
    /// equilibrium only a cold solve has the first pass (a neighbour's state is continued
    /// directly), and when a pass fails the single-pass solve with the problem's rule is run.
    /// Under power minimisation a neighbour's state is searched from with the coarse rule too
    /// (continued directly with split 24 × 20, the 4PCBB-1234 step from 1 500 to 1 700 rpm
    /// cycles between ball branches; a paper sweep takes 30 s either way), and the failure of a
    /// pass is the result (a single pass would repeat the search at about 3.5× the cost per
    /// evaluation).
    pub(super) fn solve_with(
        &self,
        solver: &SolverOptions,
        previous: Option<&QuasiDynamicSolution>,
    ) -> QuasiDynamicSolution {
        let minimising = self.options.hypothesis == KinematicHypothesis::PowerMinimisation;
        if (previous.is_none() || minimising)
            && let Some(first) = self.first_pass()
        {
            let start = first.solve_coupled(solver, Continuation::from(previous));
            let continued = start
                .status
                .converged()
                .then(|| self.solve_coupled(solver, Continuation::Searched(&start)));
            match continued {
                Some(c) if c.status.converged() || minimising => return c,
                None if minimising => return start,
                _ => {}
            }
        }
        self.solve_coupled(solver, Continuation::from(previous))
    }

    /// The problem with the hypothesis' search rule, when a first pass applies: a split rule
    /// finer than the search's (none under race control, which has no search).
    fn first_pass(&self) -> Option<Self> {
        let rule = self.options.tribology.quadrature;
        let search = self.options.hypothesis.search_quadrature();
        let finer = rule.scheme == QuadratureScheme::Split
            && rule.transverse * rule.rolling > search.transverse * search.rolling;
        if self.options.hypothesis == KinematicHypothesis::RaceControl || !finer {
            return None;
        }
        let mut options = self.options;
        options.tribology.quadrature = search;
        Some(Self {
            options,
            ..self.clone()
        })
    }

    /// The kinematics on the race-control geometry alone, not fed back to the quasi-static
    /// model: the first step of the coupled iteration (docs/model.md §8.5), what the hypothesis
    /// gives before its tangential loading moves the geometry, at the problem's temperatures
    /// (a heat balance of the problem is not solved). Converged when every ball's hypothesis,
    /// the cage balance and the energy balance hold on that geometry (under race control, the
    /// quasi-static state only); the status residual is the coupling change the state would
    /// cause (how far it is from a coupled state), its tolerance infinite (no coupling is
    /// claimed). The reported tangential loading is None. A diagnostic of the library: the case
    /// files and reports always solve the coupled point.
    pub fn solve_uncoupled(&self, solver: &SolverOptions) -> QuasiDynamicSolution {
        let race_control = self.quasi_static.solve(solver);
        if !race_control.status.converged() {
            return self.race_control_failed(race_control);
        }
        let pure_rolling = race_control.cage_speed;
        let mut starts = cold_starts(&race_control);
        let (lo, hi) = self.cage_speed_range();
        let guess = pure_rolling.clamp(lo, hi);
        let check = if self.options.hypothesis == KinematicHypothesis::PowerMinimisation {
            GlobalCheck::Discover
        } else {
            GlobalCheck::None
        };
        let given = self.options.hypothesis == KinematicHypothesis::RaceControl;
        let evaluation = if given {
            let set = self.ball_set(&race_control);
            Ok(self.evaluate_cage(&race_control, &set, pure_rolling, &starts, true))
        } else {
            self.solve_cage(&race_control, guess, &mut starts, check)
        };
        match evaluation {
            Ok(e) => {
                let produced = self.tangential_loading(&race_control, &e);
                let change = coupling_residual(
                    &race_control,
                    &race_control_loading(&race_control),
                    &produced,
                );
                let status = Outcome::converged_after(0, change, f64::INFINITY);
                solution::assemble(
                    self,
                    race_control.clone(),
                    race_control,
                    e,
                    None,
                    pure_rolling,
                    status,
                )
            }
            Err(message) => self.failed(race_control, Termination::CageNotConverged, message),
        }
    }

    /// The coupled iteration from the quasi-static start or from a previous state (`from`),
    /// under power minimisation the other steady states searched on every geometry the
    /// loading converges on (from the starts of control by every loaded contact and the minima
    /// met so far; from a [`Continuation::Searched`] state among the minima met only).
    pub(super) fn solve_coupled(
        &self,
        solver: &SolverOptions,
        from: Continuation,
    ) -> QuasiDynamicSolution {
        let (previous, searched) = match from {
            Continuation::Cold => (None, false),
            Continuation::Neighbour(p) => (Some(p), false),
            Continuation::Searched(p) => (Some(p), true),
        };
        let qs = &self.quasi_static;
        let race_control = match previous {
            Some(p) => qs.solve_from(solver, &p.race_control),
            None => qs.solve(solver),
        };
        let pure_rolling = race_control.cage_speed;
        if !race_control.status.converged() {
            return self.race_control_failed(race_control);
        }
        // A neighbour's kinematics carried to this point's speeds, the first-order predictor
        // of a speed sweep: the cage speed (and the cage speed of the fed-back loading) in
        // proportion to the pure-rolling cage speed, each ball's angular velocity relative to
        // the cage in proportion to its race-control one (with one ring turning both follow
        // its speed; with both turning the balls follow their difference, the cage a weighted
        // mean). Within a load sweep at constant speed the ratios are 1 up to the contact
        // angles' change. Unscaled, a step of 100 rpm at 2 000 rpm starts the balls 5 % off and
        // the continued branch is often lost. A neighbour more than 25 % away in either ratio
        // is no continuation: the point is solved from the quasi-static start (from 1 000 to
        // 2 000 rpm on the 4PCBB-1234 the scaled start ends, after 17 s, on a torque jump;
        // from the start it takes 2.6 s).
        let within = |r: f64| {
            r.is_finite() && (1.0 / MAX_CONTINUATION_STEP..=MAX_CONTINUATION_STEP).contains(&r)
        };
        let cage_scale = |p: &QuasiDynamicSolution| pure_rolling / p.pure_rolling_cage_speed;
        let ball_scales = |p: &QuasiDynamicSolution| -> Vec<f64> {
            p.race_control
                .balls
                .iter()
                .zip(&race_control.balls)
                .map(|(old, new)| new.spin_speed / old.spin_speed)
                .collect()
        };
        let warm = previous.filter(|p| {
            p.balls.len() == race_control.balls.len()
                && p.race_control.balls.len() == race_control.balls.len()
                && within(cage_scale(p))
                && ball_scales(p).into_iter().all(within)
        });
        let scale = warm.map_or(1.0, cage_scale);
        let spin_scales = warm.map_or_else(Vec::new, ball_scales);
        let mut starts: Vec<BallStart> = match warm {
            Some(p) => p
                .balls
                .iter()
                .zip(&spin_scales)
                .map(|(b, &spin_scale)| BallStart {
                    omega: Vector3::from(b.omega) * spin_scale,
                    pocket: b.pocket,
                    global: false,
                    discover: false,
                    known: b.known,
                })
                .collect(),
            None => cold_starts(&race_control)
                .into_iter()
                .map(|s| BallStart {
                    discover: true,
                    ..s
                })
                .collect(),
        };
        if self.options.hypothesis == KinematicHypothesis::RaceControl {
            let set = self.ball_set(&race_control);
            let evaluation = self.evaluate_cage(&race_control, &set, pure_rolling, &starts, true);
            let status = Outcome::converged_after(0, 0.0, self.options.coupling_tolerance);
            return solution::assemble(
                self,
                race_control.clone(),
                race_control,
                evaluation,
                None,
                pure_rolling,
                status,
            );
        }
        let fail = |qs, reason, message, iteration| {
            self.failed_with(qs, &race_control, reason, message, iteration)
        };
        let (lo, hi) = self.cage_speed_range();
        let mut cage_speed = warm
            .map_or(pure_rolling, |p| p.cage_speed * scale)
            .clamp(lo, hi);
        // The geometry the kinematics are solved on, and the loading it was solved with.
        let carried = warm
            .and_then(|p| p.tangential_loading.clone())
            .map(|mut l| {
                l.cage_speed *= scale;
                for b in &mut l.balls {
                    b.cage_speed *= scale;
                }
                l
            });
        let (mut current, mut imposed) = match carried {
            Some(loading) => match qs.clone().with_tangential_loading(loading.clone()) {
                Ok(problem) => {
                    let start = warm.map_or(&race_control, |p| &p.quasi_static);
                    let next = problem.solve_from(solver, start);
                    if next.status.converged() {
                        (next, Some(loading))
                    } else {
                        (race_control.clone(), None)
                    }
                }
                Err(_) => (race_control.clone(), None),
            },
            None => (race_control.clone(), None),
        };
        let mut relaxation: f64 = 1.0;
        let mut last_residual = f64::INFINITY;
        // The coupled states left for one of lower power found on their final geometry.
        let mut switches: Vec<f64> = Vec::new();
        let mut switch_count = 0;
        let mut falling = 0;
        let tolerance = self.options.coupling_tolerance;
        // The cage speed of every geometry, for the message of a coupling that does not settle.
        let mut history: Vec<f64> = Vec::new();
        // Why the last search for states of lower power on a converged geometry failed.
        let mut unsearched: Option<String> = None;
        // The cage speed of the last geometry's state if every ball floated in it, and whether
        // that state was a sliding one (every ball floating on its side of larger share).
        let mut floated: Option<(f64, bool)> = None;
        // The coupled state of least power among those left for one of lower power.
        let mut left: Option<LeftState> = None;
        // A failure after a coupled state was left for a lower one (the coupling from the lower
        // one failed, or the switches ran out): the state left of least power, flagged,
        // instead, if its assembly confirms its balances (the failure otherwise).
        let fail = |qs: QuasiStaticSolution,
                    reason: Termination,
                    message: String,
                    iteration: usize,
                    left: Option<LeftState>| {
            let Some(l) = left else {
                return fail(qs, reason, message, iteration);
            };
            let mut geometry = l.geometry;
            // The coupling iterations run in all (the failing one included).
            let run = (iteration + 1).min(self.options.max_coupling_iterations);
            geometry.diagnostics.push(format!(
                "power minimisation: on the final geometry of this state a state of lower power was found ({:.1} W against {:.1} W), but the coupled iteration from it ended without an accepted state ({message}; {run} coupling iterations in all); the state reported satisfies every balance and every ball is at a local minimum of its power, but it is not the least-power state on its geometry (docs/model.md §8.5)",
                l.lower, l.power
            ));
            let status = Outcome::converged_after(l.iteration, l.residual, tolerance);
            let kept = solution::assemble(
                self,
                geometry,
                race_control.clone(),
                l.evaluation,
                l.imposed,
                pure_rolling,
                status,
            );
            if kept.status.converged() {
                kept
            } else {
                fail(qs, reason, message, iteration)
            }
        };
        for iteration in 0..self.options.max_coupling_iterations {
            // The other steady states are looked for (power minimisation) on the geometries
            // the loading converges on, below, not at the cage root of the first geometry
            // unless its loading has converged: a cold start solves its balls on the first
            // geometry from control by every loaded contact at its first cage speed, and the
            // continued branch is then taken to the cage root. (Until 2026-12-25 each
            // ball was also solved from its other minima and from control by every contact at
            // the first geometry's root, and the cage root sought again from lower states:
            // on the combined-load 4PCBB-1234 point that took 5 300 of 14 200 ball
            // evaluations, and its second root ended on a jump and was discarded. Without it
            // that point, the pure thrust, every point of A1 and A2 and the validation
            // sweeps end on the same states; of 108 random points 5 end on other coexisting
            // states, within 0.4 % in power, 3 lower and 2 higher — docs/model.md §8.5. The
            // discovery at the first cage speed is needed: started from race control alone, A1
            // at 1 000 rpm ends on a state of 90.4 W instead of 48.4 W, in 36 s.)
            let saved = starts.clone();
            let mut evaluation = match self.solve_cage(
                &current,
                cage_speed,
                &mut starts,
                GlobalCheck::None,
            ) {
                Ok(e) => e,
                Err(message) => {
                    // A continued branch that lost its cage balance on the new geometry (power
                    // minimisation): the search for the other steady states, every ball solved
                    // from its last state, its known minima and control by every loaded
                    // contact at each cage speed tried. (Retried with the same warm starts, as
                    // until 2026-12-25, the deterministic search failed again the same way.)
                    let retry = (iteration > 0 || searched)
                        && self.options.hypothesis == KinematicHypothesis::PowerMinimisation;
                    match retry.then(|| {
                        starts = saved;
                        for s in &mut starts {
                            s.global = true;
                            s.discover = true;
                        }
                        self.solve_cage(&current, cage_speed, &mut starts, GlobalCheck::Discover)
                    }) {
                        Some(Ok(e)) => e,
                        _ => {
                            // The class behind the failure, when the state the coupling came
                            // from was carried by floating balls (docs/model.md §8.4).
                            let ring = qs.speeds().fastest();
                            // (Not twice: a search that met floating balls itself says so.)
                            let named = message.contains(FLOATING) || message.contains(FLOATED);
                            let message = match floated {
                                Some((w, sliding)) if ring > 0.0 && !named => format!(
                                    "{message}; in the state of the previous geometry (ω_c = {w:.4} rad/s, {:.3} % of the ring speed{}) {FLOATED}",
                                    100.0 * w / ring,
                                    if sliding {
                                        "; a sliding state, on the side of its longer share"
                                    } else {
                                        ""
                                    }
                                ),
                                _ => message,
                            };
                            return fail(
                                current,
                                Termination::CageNotConverged,
                                message,
                                iteration,
                                left,
                            );
                        }
                    }
                }
            };
            // The loading the kinematics produce and its coupling residual against the loading
            // the current geometry was solved with; the race-control geometry's own is its
            // gyroscopic friction and the centrifugal force at race-control speed (a first
            // geometry is accepted only if the kinematics reproduce those).
            let measure = |evaluation: &CageEvaluation| {
                let loading = self.tangential_loading(&current, evaluation);
                let residual = match &imposed {
                    Some(old) => coupling_residual(&current, old, &loading),
                    None => coupling_residual(&current, &race_control_loading(&current), &loading),
                };
                (loading, residual)
            };
            let (mut loading, mut residual) = measure(&evaluation);
            if residual <= tolerance
                && self.options.hypothesis == KinematicHypothesis::PowerMinimisation
            {
                // The coupled state continues the branches chosen on the first geometry: on
                // the final one (the first too, if its loading has converged) the other minima
                // met are checked (a cold or neighbour solve also searches them afresh from
                // control by every loaded contact: the discovery at a cold solve's first cage
                // speed can miss the minima the fed-back loading brings, e.g. the
                // 4PCBB-1234 at 1 700 rpm, 121.0 W without, 92.4 W with), and the coupling goes
                // on from a state of lower power if there is one, which is checked on its own
                // final geometry in turn: a state is accepted only where no ball has a
                // minimum of lower power (the hypothesis' global minimum on the geometry it
                // produces). A sweep point continues its neighbour's state.
                let mut other_starts = starts.clone();
                let check = if searched {
                    GlobalCheck::Known
                } else {
                    GlobalCheck::Discover
                };
                let checked =
                    self.solve_cage(&current, evaluation.cage_speed, &mut other_starts, check);
                let lower = |other: &CageEvaluation| {
                    self.bearing_power(other) < self.bearing_power(&evaluation) * (1.0 - 1e-9)
                        && !self.same_jump(other, &evaluation)
                };
                let switch = matches!(&checked, Ok(other) if lower(other));
                unsearched = checked.as_ref().err().cloned();
                if let Ok(other) = &checked
                    && !switch
                {
                    // No state of lower power: the minima the search met are carried with the
                    // state (the second pass, or the next point of a sweep, revisits them).
                    evaluation.remember(other);
                } else if let Ok(other) = checked {
                    // A state left before (the coupling from the lower one drifted back to it)
                    // is named once; every switch counts against the budget.
                    let here = self.bearing_power(&evaluation);
                    let lower_power = self.bearing_power(&other);
                    // Kept with the minima the search met (the lower state's among them), which
                    // a continuation from it revisits.
                    // (The least-power one of the states left is kept: on random bearing
                    // 13/9 of the study, 15 balls of which several have coexisting yawed
                    // minima, the switches pass 55.2, 53.8, 53.9 and 53.8 W.)
                    if left.as_ref().is_none_or(|l| here < l.power) {
                        let mut kept = evaluation.clone();
                        kept.remember(&other);
                        left = Some(LeftState {
                            geometry: current.clone(),
                            evaluation: kept,
                            imposed: imposed.clone(),
                            iteration,
                            residual,
                            power: here,
                            lower: lower_power,
                        });
                    }
                    switch_count += 1;
                    if !switches.iter().any(|p| (p / here - 1.0).abs() < 1e-4) {
                        switches.push(here);
                    }
                    if switch_count > self.options.max_state_switches {
                        let powers: Vec<String> =
                            switches.iter().map(|p| format!("{p:.6e}")).collect();
                        let message = format!(
                            "no coupled state is the power minimum on its own geometry: in {switch_count} switches the coupled states [W] {} were each left for one of lower power found on their final geometry (the last {:.6e} W)",
                            powers.join(", "),
                            lower_power
                        );
                        return fail(
                            current,
                            Termination::MaxIterations,
                            message,
                            iteration,
                            left,
                        );
                    }
                    evaluation = other;
                    starts = other_starts;
                    (loading, residual) = measure(&evaluation);
                    // A new branch: its coupling starts afresh, unrelaxed.
                    relaxation = 1.0;
                    last_residual = f64::INFINITY;
                    falling = 0;
                }
            }
            if residual <= tolerance {
                let status = Outcome::converged_after(iteration, residual, tolerance);
                if let Some(reason) = &unsearched {
                    // Every balance holds; only the comparison with the other states is missing.
                    current.diagnostics.push(format!(
                        "power minimisation: the search for a state of lower power on the final geometry failed ({reason}); the state reported satisfies every balance but is not checked against the other minima (docs/model.md §8.5)"
                    ));
                }
                if !switches.is_empty() {
                    let left: Vec<String> = switches.iter().map(|p| format!("{p:.1} W")).collect();
                    current.diagnostics.push(format!(
                        "power minimisation: other coupled states exist ({}; each left for one of lower power found on its final geometry); the state reported ({:.1} W) is the power minimum on its own geometry, not proven the only one (docs/model.md §8.4)",
                        left.join(", "),
                        self.bearing_power(&evaluation)
                    ));
                }
                return solution::assemble(
                    self,
                    current,
                    race_control,
                    evaluation,
                    imposed,
                    pure_rolling,
                    status,
                );
            }
            // Under-relaxed while the residual does not fall by 0.7 per iteration (a cycle
            // between branches, e.g. a ball changing minimum); once relaxed, a residual that
            // grows halves the step again, and two iterations in a row whose residual fell, but
            // by less than 0.7, double it (on the new branch a step of 1/16 would crawl: 0.94
            // per iteration on the 4PCBB-1234 at 1 000 rpm). Doubling on faster falls makes
            // that case cycle again.
            if residual.is_finite() && residual > 0.7 * last_residual {
                if residual < last_residual && relaxation < 1.0 {
                    falling += 1;
                } else {
                    relaxation = (0.5 * relaxation).max(1.0 / 16.0);
                    falling = 0;
                }
                if falling >= 2 {
                    relaxation = (2.0 * relaxation).min(1.0);
                    falling = 0;
                }
            }
            last_residual = residual;
            if let Some(old) = &imposed {
                blend(&mut loading, old, relaxation);
            }
            let problem = match qs.clone().with_tangential_loading(loading.clone()) {
                Ok(p) => p,
                Err(e) => {
                    return fail(
                        current,
                        Termination::QuasiStaticFailed,
                        e.to_string(),
                        iteration,
                        left,
                    );
                }
            };
            let next = problem.solve_from(solver, &current);
            if !next.status.converged() {
                let message = format!(
                    "the coupled quasi-static solution failed: {}",
                    next.status.message
                );
                return fail(
                    next,
                    Termination::QuasiStaticFailed,
                    message,
                    iteration,
                    left,
                );
            }
            cage_speed = evaluation.cage_speed;
            history.push(cage_speed);
            floated =
                only_land_drag(&evaluation).then_some((cage_speed, evaluation.sliding.is_some()));
            current = next;
            imposed = Some(loading);
        }
        let n = self.options.max_coupling_iterations;
        let message = format!(
            "the coupling did not converge in {n} iterations (coupling residual {last_residual:.3e}, tolerance {tolerance:.1e}){}",
            cycle_note(&history, qs.speeds())
        );
        let mut solution = fail(current, Termination::MaxIterations, message, n, left);
        if !solution.status.converged() {
            solution.status.residual = last_residual;
        }
        solution
    }

    /// The point whose race-control quasi-static solution failed.
    fn race_control_failed(&self, race_control: QuasiStaticSolution) -> QuasiDynamicSolution {
        let message = format!(
            "the race-control quasi-static solution failed: {}",
            race_control.status.message
        );
        self.failed(race_control, Termination::QuasiStaticFailed, message)
    }

    pub(super) fn failed(
        &self,
        qs: QuasiStaticSolution,
        reason: Termination,
        message: String,
    ) -> QuasiDynamicSolution {
        self.failed_with(qs.clone(), &qs, reason, message, 0)
    }

    /// A failed operating point: the state reached, with race-control kinematics for the
    /// reports (never presented as a result: the status says why).
    pub(super) fn failed_with(
        &self,
        qs: QuasiStaticSolution,
        race_control: &QuasiStaticSolution,
        reason: Termination,
        message: String,
        iterations: usize,
    ) -> QuasiDynamicSolution {
        let pure_rolling = race_control.cage_speed;
        let starts = cold_starts(&qs);
        let set = self.ball_set(&qs);
        let evaluation = self.evaluate_cage(&qs, &set, pure_rolling, &starts, true);
        let status = Outcome::failed(
            reason,
            iterations,
            f64::NAN,
            self.options.coupling_tolerance,
            message,
        );
        let mut solution = solution::assemble(
            self,
            qs,
            race_control.clone(),
            evaluation,
            None,
            pure_rolling,
            status,
        );
        for b in &mut solution.balls {
            b.pocket = PocketRegime::Unknown;
        }
        solution
    }

    /// The meridian-plane tangential forces of the kinematics for the quasi-static model; of a
    /// sliding cage, their time mean over its two states.
    pub(super) fn tangential_loading(
        &self,
        qs: &QuasiStaticSolution,
        evaluation: &CageEvaluation,
    ) -> TangentialLoading {
        let mut loading = self.state_loading(qs, evaluation);
        if let Some(sliding) = &evaluation.sliding {
            let other = self.state_loading(qs, &sliding.other);
            blend(&mut loading, &other, 1.0 - sliding.share);
        }
        loading
    }

    /// [`Self::tangential_loading`] of the state of the motions alone.
    fn state_loading(
        &self,
        qs: &QuasiStaticSolution,
        evaluation: &CageEvaluation,
    ) -> TangentialLoading {
        let balls = qs
            .balls
            .iter()
            .zip(&evaluation.motions)
            .map(|(ball, motion)| {
                let mut imposed = ImposedBall {
                    cage_speed: evaluation.cage_speed,
                    ..ImposedBall::default()
                };
                for (k, c) in ball.contacts.iter().enumerate().take(MAX_CONTACTS) {
                    let f = motion.forces.contact_force[k];
                    if c.load > 0.0 {
                        imposed.traction_coefficients[k] = [f.x / c.load, f.y / c.load];
                    }
                }
                imposed.force = [
                    motion.forces.pocket_friction.x,
                    motion.forces.pocket_friction.y,
                ];
                imposed
            })
            .collect();
        TangentialLoading {
            cage_speed: evaluation.cage_speed,
            balls,
        }
    }
}

/// Every ball's cold start from the state `qs` (race-control kinematics, every start of the
/// global search).
fn cold_starts(qs: &QuasiStaticSolution) -> Vec<BallStart> {
    qs.balls
        .iter()
        .map(|b| BallForceModel::start(b).into())
        .collect()
}

/// The tangential loading a race-control solution carries in its ball equilibria (Jones
/// 1959; docs/model.md §4.1): at each controlling contact the gyroscopic friction f along
/// t = e_t × n = (−n_r, n_x), as a force per unit load, no pocket force, and the centrifugal
/// force at each ball's race-control orbital speed; the cage speed is the race-control one.
/// The first geometry of the coupling was solved with it, so that is what the loading of the
/// kinematics on it is compared with (not zero: a hypothesis whose balls leave the gyroscopic
/// moment unbalanced, as power minimisation does, produces no such friction, and its state on
/// the race-control geometry is not a coupled one).
fn race_control_loading(qs: &QuasiStaticSolution) -> TangentialLoading {
    let balls = qs
        .balls
        .iter()
        .map(|ball| {
            let mut imposed = ImposedBall {
                cage_speed: ball.orbital_speed,
                ..ImposedBall::default()
            };
            for (k, c) in ball.contacts.iter().enumerate().take(MAX_CONTACTS) {
                if c.load > 0.0 {
                    let [n_x, n_r] = c.normal;
                    let (fx, fr) = friction_force(c.gyroscopic_friction, n_x, n_r);
                    imposed.traction_coefficients[k] = [fx / c.load, fr / c.load];
                }
            }
            imposed
        })
        .collect();
    TangentialLoading {
        cage_speed: qs.cage_speed,
        balls,
    }
}

/// What the cage speeds of the last four geometries say about a coupling that did not settle:
/// their ω_c/ω_ring values and, when they go up and down in turn, that the kinematics switch
/// between branches from one geometry to the next (a cycle no relaxation of the loading ends).
fn cycle_note(history: &[f64], speeds: crate::Speeds) -> String {
    let reference = speeds.fastest();
    if history.len() < 4 || reference <= 0.0 {
        return String::new();
    }
    let last = &history[history.len() - 4..];
    let steps: Vec<f64> = last.windows(2).map(|w| w[1] - w[0]).collect();
    let alternating = steps.windows(2).all(|d| d[0] * d[1] < 0.0);
    let ratios: Vec<String> = last
        .iter()
        .map(|w| format!("{:.4}", w / reference))
        .collect();
    format!(
        "; the cage speed of the last four geometries, ω_c/ω_ring = {}{}",
        ratios.join(", "),
        if alternating {
            " (alternating: the kinematics switch between branches from one geometry to the next)"
        } else {
            ""
        }
    )
}

/// `new` ← w new + (1 − w) `old`, cage speed and coefficients.
fn blend(new: &mut TangentialLoading, old: &TangentialLoading, w: f64) {
    let mix = |a: f64, b: f64| w * a + (1.0 - w) * b;
    new.cage_speed = mix(new.cage_speed, old.cage_speed);
    for (n, o) in new.balls.iter_mut().zip(&old.balls) {
        n.cage_speed = new.cage_speed;
        for (cn, co) in n
            .traction_coefficients
            .iter_mut()
            .zip(&o.traction_coefficients)
        {
            *cn = [mix(cn[0], co[0]), mix(cn[1], co[1])];
        }
        n.force = [mix(n.force[0], o.force[0]), mix(n.force[1], o.force[1])];
    }
}

/// The coupling residual of a quasi-static state solved with `imposed` whose kinematics give
/// `produced`: the largest difference of a tangential force (contact traction, pocket
/// friction) relative to the largest contact load, and of the cage speed (and of each ball's
/// orbital speed, which sets its centrifugal force) relative to itself.
pub(super) fn coupling_residual(
    qs: &QuasiStaticSolution,
    imposed: &TangentialLoading,
    produced: &TangentialLoading,
) -> f64 {
    let largest = qs
        .balls
        .iter()
        .flat_map(|b| b.contacts.iter().map(|c| c.load))
        .fold(0.0, f64::max);
    if largest <= 0.0 {
        return 0.0;
    }
    let mut change: f64 = 0.0;
    for ((ball, a), b) in qs.balls.iter().zip(&imposed.balls).zip(&produced.balls) {
        for (k, c) in ball.contacts.iter().enumerate().take(MAX_CONTACTS) {
            for axis in 0..2 {
                let d =
                    (a.traction_coefficients[k][axis] - b.traction_coefficients[k][axis]) * c.load;
                change = change.max(d.abs());
            }
        }
        for axis in 0..2 {
            change = change.max((a.force[axis] - b.force[axis]).abs());
        }
    }
    // The cage speed, and each ball's orbital speed of its centrifugal force (the race-control
    // geometry's differ from ball to ball under combined loads).
    let relative = |a: f64, b: f64| (a - b).abs() / b.abs().max(f64::MIN_POSITIVE);
    let speed = imposed
        .balls
        .iter()
        .zip(&produced.balls)
        .map(|(a, b)| relative(a.cage_speed, b.cage_speed))
        .fold(relative(imposed.cage_speed, produced.cage_speed), f64::max);
    (change / largest).max(speed)
}

#[cfg(test)]
mod tests {
    use super::{blend, cycle_note};
    use crate::Speeds;
    use crate::quasi_static::{ImposedBall, MAX_CONTACTS, TangentialLoading};

    const SPEEDS: Speeds = Speeds {
        inner: 1000.0,
        outer: 0.0,
    };

    /// Cage speeds that go up and down in turn are named a switch between branches; a drift
    /// is only listed; fewer than four geometries say nothing (values chosen by hand: the
    /// ratios are the speeds over 1 000 rad/s).
    #[test]
    fn the_note_names_an_alternating_coupling() {
        let alternating = cycle_note(&[450.0, 120.0, 449.0, 121.0, 450.0], SPEEDS);
        assert!(
            alternating.contains("0.1200, 0.4490, 0.1210, 0.4500"),
            "{alternating}"
        );
        assert!(alternating.contains("alternating"), "{alternating}");
        let drifting = cycle_note(&[125.0, 95.0, 83.2, 78.0], SPEEDS);
        assert!(
            drifting.contains("0.1250, 0.0950, 0.0832, 0.0780"),
            "{drifting}"
        );
        assert!(!drifting.contains("alternating"), "{drifting}");
        assert_eq!(cycle_note(&[450.0, 120.0, 449.0], SPEEDS), "");
    }

    fn loading(cage_speed: f64, coefficient: f64, force: f64) -> TangentialLoading {
        let ball = ImposedBall {
            cage_speed,
            traction_coefficients: [[coefficient, -coefficient]; MAX_CONTACTS],
            force: [force, 2.0 * force],
        };
        TangentialLoading {
            cage_speed,
            balls: vec![ball; 3],
        }
    }

    /// The relaxation and the sliding-state mix (docs/model.md §8.4–8.5) take w × new +
    /// (1 − w) × old of every coefficient, force and the cage speed, and give every ball the
    /// mixed cage speed (values by hand: w = 0.25 of 100 and 200 rad/s is 175 rad/s, of 0.04
    /// and 0.08 is 0.07, of 4 and 8 N is 7 N; w = 1 keeps the new, w = 0 the old exactly).
    #[test]
    fn blending_mixes_every_imposed_quantity() {
        let old = loading(200.0, 0.08, 8.0);
        let mut new = loading(100.0, 0.04, 4.0);
        new.balls[1].cage_speed = 90.0; // a ball's own copy is overwritten by the mixed speed
        blend(&mut new, &old, 0.25);
        assert!((new.cage_speed - 175.0).abs() < 1e-12);
        for ball in &new.balls {
            assert!((ball.cage_speed - 175.0).abs() < 1e-12);
            for c in ball.traction_coefficients {
                assert!(
                    (c[0] - 0.07).abs() < 1e-15 && (c[1] + 0.07).abs() < 1e-15,
                    "{c:?}"
                );
            }
            assert!((ball.force[0] - 7.0).abs() < 1e-12 && (ball.force[1] - 14.0).abs() < 1e-12);
        }
        for (w, expected) in [(1.0, loading(100.0, 0.04, 4.0)), (0.0, old.clone())] {
            let mut mixed = loading(100.0, 0.04, 4.0);
            blend(&mut mixed, &old, w);
            assert_eq!(mixed, expected, "w = {w}");
        }
    }
}
