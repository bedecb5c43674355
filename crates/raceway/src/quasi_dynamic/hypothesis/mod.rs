//! The kinematic hypotheses of the quasi-dynamic model (docs/model.md §8.2): how one ball's angular
//! velocity ω_b follows from its tangential forces at a given cage speed ω_c.
//!
//! - [`KinematicHypothesis::PowerMinimisation`] (the paper's, after Leblanc & Nélias 2007): the
//!   direction of ω_b minimises the ball's dissipated power P while its magnitude satisfies
//!   eq. (3), the balance of moments about the rotation axis, ê·(Σ M_contacts + M_pocket) = 0;
//!   i.e. min P(ω) subject to q(ω) = ω·M(ω) = 0 (`power_minimisation`). The moment components
//!   perpendicular to ê (the gyroscopic moment among them) stay unbalanced; the solution
//!   reports that residual.
//! - [`KinematicHypothesis::Equilibrium`] (Gupta 1979; Harris's high-speed analysis): the three
//!   moment equations Σ M_contacts + M_pocket = J ω_c e_x × ω_b (`equilibrium`).
//! - [`KinematicHypothesis::RaceControl`]: Jones's, the quasi-static reference; ω_b is given.
//!
//! Both solvers use the exact derivatives of [`BallForceModel::functions`] (no finite
//! differences) and return, besides ω_b, its sensitivity dω_b/dω_c at fixed geometry (the
//! implicit derivative of their equations), from which the cage balance gets the exact slope
//! of its torque.

mod equilibrium;
mod power_minimisation;

use super::ball_forces::{BallForceModel, BallForces, PocketFunctions, Smooth};
use crate::traction::Quadrature;
use nalgebra::Vector3;

/// How the ball kinematics are found.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum KinematicHypothesis {
    /// Pitch and yaw minimise the ball's power, the magnitude balances eq. (3) (the paper's).
    #[default]
    PowerMinimisation,
    /// The three moment equations of the ball with its gyroscopic moment.
    Equilibrium,
    /// Jones's race control (no traction in the kinematics).
    RaceControl,
}

impl KinematicHypothesis {
    /// The contact rule a state of this hypothesis is converged with by default
    /// (docs/model.md §7.2). Equilibrium and race control are placed by the values of the
    /// contact integrals (forces, moments), which the split 12 × 10 rule meets to 0.34 % in
    /// force and 0.09 % in power on the hard contacts. A power-minimisation state is placed by
    /// the stationarity of the power on eq. (3), i.e. by the integrals' gradients, which
    /// converge more slowly (0.5–1.1 % off at 12 × 10): the 4PCBB-13 at 3 500 N and
    /// 60 000 rpm moves by 0.50 % in power from 12 × 10 to 24 × 20, and by 0.08 % from 24 × 20
    /// to 48 × 40; its default is split 24 × 20.
    pub const fn converged_quadrature(self) -> Quadrature {
        match self {
            Self::PowerMinimisation => Quadrature::split(24, 20),
            Self::Equilibrium | Self::RaceControl => Quadrature::DEFAULT,
        }
    }

    /// The rule of the first pass of a solve (docs/model.md §8.5): the search for the
    /// steady state (cage root, branch jumps, other minima, coupling) runs with it, and the
    /// problem's own rule continues from that state. For equilibrium split 6 × 4 (forces and
    /// powers within ~1 % of the converged ones on the paper's bearings); for power
    /// minimisation split 12 × 10, whose states lie within 0.5 % in power of the converged
    /// ones (a coarser rule's ball problems are too rough for the search: at 6 × 4 the pass
    /// fails on the combined-load 4PCBB-1234 and on the pure thrust at 1 000 rpm).
    pub const fn search_quadrature(self) -> Quadrature {
        match self {
            Self::PowerMinimisation => Quadrature::DEFAULT,
            Self::Equilibrium | Self::RaceControl => Quadrature::split(6, 4),
        }
    }
}

impl std::fmt::Display for KinematicHypothesis {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::PowerMinimisation => "power minimisation (eq. 3 for |ω_b|)",
            Self::Equilibrium => "moment equilibrium with the gyroscopic moment",
            Self::RaceControl => "race control",
        })
    }
}

/// How the ball sits in its pocket.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum PocketRegime {
    /// Not known yet.
    #[default]
    Unknown,
    /// On the front (+1: the ball drives the cage) or back (−1) wall.
    Wall(f64),
    /// On the kink F_CBC = 0: the ball floats in its pocket.
    Floating,
}

impl PocketRegime {
    /// A short name for reports.
    pub fn name(self) -> &'static str {
        match self {
            Self::Unknown => "unknown",
            Self::Wall(s) if s > 0.0 => "front wall",
            Self::Wall(_) => "back wall",
            Self::Floating => "floating",
        }
    }
}

/// A local minimum of the ball's power found before: (ω_b, its pocket regime).
pub type KnownMinimum = (Vector3<f64>, PocketRegime);

/// Whether `candidate` is the minimum `known` again: the same pocket regime and ω within 2 % of
/// the candidate's.
pub(crate) fn same_minimum(known: &KnownMinimum, candidate: &KnownMinimum) -> bool {
    known.1 == candidate.1 && (known.0 - candidate.0).norm() <= 0.02 * candidate.0.norm()
}

/// How many other local minima a solve carries along.
pub const KNOWN_MINIMA: usize = 3;

/// Where a ball solve starts: the angular velocity and the pocket regime of a previous solve,
/// and the other local minima known for this ball.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BallStart {
    /// ω_b [rad/s].
    pub omega: Vector3<f64>,
    /// Pocket regime.
    pub pocket: PocketRegime,
    /// Search the other local minima too (power minimisation: the starts of race control about
    /// every contact).
    pub global: bool,
    /// With `global`: also start from control by every loaded contact (the discovery of
    /// minima not met before); without, only the known minima are revisited.
    pub discover: bool,
    /// Other local minima found before (power minimisation also continues each of them and
    /// keeps the least power: the global minimum stays consistent along a cage search).
    pub known: [Option<KnownMinimum>; KNOWN_MINIMA],
}

impl From<Vector3<f64>> for BallStart {
    fn from(omega: Vector3<f64>) -> Self {
        Self {
            omega,
            pocket: PocketRegime::Unknown,
            global: true,
            discover: true,
            known: [None; KNOWN_MINIMA],
        }
    }
}

impl BallStart {
    /// A warm start from a solved ball (its regime and other minima).
    pub fn from_solution(kinematics: &BallKinematics) -> Self {
        Self {
            omega: kinematics.omega,
            pocket: kinematics.pocket,
            global: false,
            discover: false,
            known: kinematics.known,
        }
    }
}

/// What a ball does to the cage, with the slopes d/dω_c along the ball's solution.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CageLoad {
    /// Torque on the cage about e_x [N m].
    pub torque: f64,
    /// Its total derivative d/dω_c [N m s].
    pub torque_slope: f64,
    /// Force on the cage in the ball's (e_x, e_r, e_t) \[N\].
    pub force: Vector3<f64>,
    /// Its total derivative [N s].
    pub force_slope: Vector3<f64>,
}

impl CageLoad {
    /// From the pocket functions on the physical wall and the ball's sensitivity.
    fn of(pocket: &PocketFunctions, sensitivity: &Vector3<f64>) -> Self {
        let total = |f: &Smooth| {
            f.grad[3]
                + f.grad[0] * sensitivity.x
                + f.grad[1] * sensitivity.y
                + f.grad[2] * sensitivity.z
        };
        Self {
            torque: pocket.cage_torque.re,
            torque_slope: total(&pocket.cage_torque),
            force: Vector3::new(
                pocket.on_cage[0].re,
                pocket.on_cage[1].re,
                pocket.on_cage[2].re,
            ),
            force_slope: Vector3::new(
                total(&pocket.on_cage[0]),
                total(&pocket.on_cage[1]),
                total(&pocket.on_cage[2]),
            ),
        }
    }
}

/// One ball's kinematics at one cage speed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BallKinematics {
    /// ω_b relative to the cage (meridian frame) [rad/s].
    pub omega: Vector3<f64>,
    /// Pocket regime of the solution.
    pub pocket: PocketRegime,
    /// The forces there.
    pub forces: BallForces,
    /// dω_b/dω_c at fixed geometry [-].
    pub sensitivity: Vector3<f64>,
    /// The change of cage speed at which the pocket regime changes, to first order (signed;
    /// ∞ when unknown or far): the cage search steps to it rather than across it.
    pub regime_change: f64,
    /// The ball's load on the cage.
    pub cage: CageLoad,
    /// Iterations of the solve.
    pub iterations: usize,
    /// The hypothesis' residual: for power minimisation the largest of |eq. 3| relative to
    /// Σ Q_k D/2, the stationarity |Zᵀ∇L|/|∇P| and (floating) |F_CBC|/Σ Q_k; for equilibrium
    /// |Σ M − J ω_c e_x × ω_b| relative to Σ Q_k D/2; 0 for race control.
    pub residual: f64,
    /// Whether the solve met its tolerance (and, for power minimisation, found a minimum that
    /// is consistent with its pocket regime).
    pub converged: bool,
    /// Other local minima of the power found (power minimisation; of higher power).
    pub known: [Option<KnownMinimum>; KNOWN_MINIMA],
}

impl BallKinematics {
    /// Adds the state of `other` (the same ball solved elsewhere, e.g. by a search that found
    /// no state of lower power) and the minima it knows to the minima this state knows:
    /// distinct from this state and from each other (pocket regime, ω within 2 %), at most
    /// [`KNOWN_MINIMA`], the ones already known first.
    pub(crate) fn remember(&mut self, other: &Self) {
        if !other.converged {
            return;
        }
        let own = (self.omega, self.pocket);
        let mut states: Vec<KnownMinimum> = self.known.iter().flatten().copied().collect();
        for state in std::iter::once((other.omega, other.pocket))
            .chain(other.known.iter().flatten().copied())
        {
            if !same_minimum(&own, &state)
                && !states.iter().any(|s| same_minimum(s, &state))
                && states.len() < KNOWN_MINIMA
            {
                states.push(state);
            }
        }
        self.known = [None; KNOWN_MINIMA];
        for (slot, state) in self.known.iter_mut().zip(states) {
            *slot = Some(state);
        }
    }
}

/// Relative tolerance of the ball solves (moments relative to Σ Q_k D/2, forces to Σ Q_k).
pub(crate) const TOLERANCE: f64 = 1e-10;
/// A solve is reported converged when its residual is below this (the tolerance met or the
/// iteration stalled within a few ulps of the quadrature sums).
const ACCEPTED: f64 = 1e-8;
const MAX_ITERATIONS: usize = 50;

impl KinematicHypothesis {
    /// Solves one ball at cage speed `cage_speed`, starting from `start`.
    pub fn solve(self, ball: &BallForceModel, cage_speed: f64, start: BallStart) -> BallKinematics {
        if !ball.is_loaded() || start.omega.norm() == 0.0 {
            return given(ball, cage_speed, start.omega);
        }
        match self {
            Self::PowerMinimisation => power_minimisation::solve(ball, cage_speed, start),
            Self::Equilibrium => equilibrium::solve(ball, cage_speed, start.omega),
            Self::RaceControl => given(ball, cage_speed, start.omega),
        }
    }
}

fn given(ball: &BallForceModel, cage_speed: f64, omega: Vector3<f64>) -> BallKinematics {
    let (forces, f) = ball.functions(&omega, cage_speed, super::ball_forces::Order::First);
    let wall = if forces.cage_force < 0.0 { -1.0 } else { 1.0 };
    let pocket = ball.pocket(&omega, &f.cage_force, wall);
    BallKinematics {
        omega,
        pocket: PocketRegime::Unknown,
        forces,
        sensitivity: Vector3::zeros(),
        regime_change: f64::INFINITY,
        cage: CageLoad::of(&pocket, &Vector3::zeros()),
        iterations: 0,
        residual: 0.0,
        converged: true,
        known: [None; KNOWN_MINIMA],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solved(omega: [f64; 3], pocket: PocketRegime) -> BallKinematics {
        BallKinematics {
            omega: Vector3::from(omega),
            pocket,
            forces: BallForces::default(),
            sensitivity: Vector3::zeros(),
            regime_change: f64::INFINITY,
            cage: CageLoad::default(),
            iterations: 0,
            residual: 0.0,
            converged: true,
            known: [None; KNOWN_MINIMA],
        }
    }

    /// The minima a state carries: its own state never, each distinct one once (pocket regime,
    /// ω within 2 %), those known first, at most KNOWN_MINIMA; an unconverged solve adds none.
    #[test]
    fn remembered_minima_are_distinct_and_bounded() {
        let front = PocketRegime::Wall(1.0);
        let mut state = solved([100.0, 0.0, 0.0], front);
        // The same state found again (1 % away): nothing to remember.
        state.remember(&solved([101.0, 0.0, 0.0], front));
        assert_eq!(state.known, [None; KNOWN_MINIMA]);
        // The same rotation in another pocket regime is another minimum.
        let floating = solved([100.0, 0.0, 0.0], PocketRegime::Floating);
        state.remember(&floating);
        assert_eq!(
            state.known[0],
            Some((floating.omega, PocketRegime::Floating))
        );
        assert_eq!(state.known[1], None);
        // A search that found the floating state again (within 2 %) and knows two others,
        // one of them this state: one new minimum.
        let mut other = solved([100.0, 1.0, 0.0], PocketRegime::Floating);
        other.known[0] = Some((Vector3::new(60.0, 40.0, 0.0), front));
        other.known[1] = Some((state.omega, front));
        state.remember(&other);
        assert_eq!(state.known[1], Some((Vector3::new(60.0, 40.0, 0.0), front)));
        assert_eq!(state.known[2], None);
        // An unconverged solve is no minimum.
        let mut failed = solved([0.0, 100.0, 0.0], front);
        failed.converged = false;
        state.remember(&failed);
        assert_eq!(state.known[2], None);
        // Capacity: the known ones stay, the excess is dropped.
        for k in 0..5 {
            state.remember(&solved([0.0, 100.0 + 10.0 * f64::from(k), 50.0], front));
        }
        assert!(state.known.iter().all(Option::is_some));
        assert_eq!(
            state.known[0],
            Some((floating.omega, PocketRegime::Floating))
        );
        assert_eq!(state.known[2].map(|k| k.0.y), Some(100.0));
    }
}
