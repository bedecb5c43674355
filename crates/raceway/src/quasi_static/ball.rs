//! The equations of one ball in its meridian plane (docs/model.md §3–4), generic over [`Real`].
//!
//! Inputs: the ball centre b = (X, R) and the local displacement of the inner ring in this
//! meridian plane, w = (a, r, θ): an inner-ring point (x, ρ) moves to (x + a + ρθ, ρ + r − xθ)
//! (docs/model.md §2 with a = δx, r = δy cos ψ + δz sin ψ, θ = γy sin ψ − γz cos ψ).
//!
//! Outputs: the net force on the ball (zero in equilibrium) and the generalised force that the
//! ball exerts on the inner ring, (F_x, F_r, M_θ) with M_θ = F_x ρ − F_r x at the point of
//! application, conjugate to w. Normal forces act along the line through the curvature centre,
//! so their generalised force is taken at the undisplaced centre (x_k, R_ci): this makes the
//! stiffness matrix the Hessian of the elastic energy, hence symmetric without speed effects.

use crate::contact::hertz::HertzContact;
use crate::contact::race_control::{ControlContact, RaceControl, RaceControlKinematics};
use crate::geometry::{Bearing, RacewayArc, Ring, contact_centre_distance};
use crate::numerics::dual::Real;
use crate::quasi_static::{ModelOptions, Speeds};

/// Largest number of contacts of one ball.
pub const MAX_CONTACTS: usize = 4;

/// One contact of one ball.
#[derive(Clone, Copy, Debug)]
pub struct ContactState<T> {
    /// δ = |c − b| − (f − ½)D [m]; negative: gap.
    pub deflection: T,
    /// Normal load Q [N].
    pub load: T,
    /// Unit normal from the ball centre towards the contact, axial component.
    pub n_x: T,
    /// Unit normal, radial component.
    pub n_r: T,
    /// Distance from the ball centre to the contact centre ρ_c [m].
    pub lever: T,
    /// Radius of the contact centre from the bearing axis [m].
    pub radius: T,
    /// Curvatures and Hertz constants (values only: they enter the equations through `load`);
    /// None for an open contact outside reports (not needed by the equations).
    pub hertz: Option<HertzContact<f64>>,
    /// Semi-axes (a, b), a ≥ b [m].
    pub semi_axes: (f64, f64),
    /// Gyroscopic friction force on the ball along t = e_t × n [N] (race control).
    pub friction: f64,
}

impl<T: Real> ContactState<T> {
    /// The semi-axis across the rolling direction (along the groove arc) [m].
    pub fn transverse_semi_axis(&self) -> f64 {
        if self.hertz.is_none_or(|h| h.major_is_transverse) {
            self.semi_axes.0
        } else {
            self.semi_axes.1
        }
    }

    fn empty() -> Self {
        let zero = T::cst(0.0);
        Self {
            deflection: zero,
            load: zero,
            n_x: zero,
            n_r: zero,
            lever: zero,
            radius: zero,
            hertz: None,
            semi_axes: (0.0, 0.0),
            friction: 0.0,
        }
    }

    /// The contact as kinematics sees it; `frozen` drops the derivatives (see
    /// `BallModel::race_control`).
    fn point(&self, ring_speed: f64, frozen: bool) -> ControlContact<T> {
        let keep = |x: T| if frozen { T::cst(x.re()) } else { x };
        ControlContact {
            n_x: keep(self.n_x),
            n_r: keep(self.n_r),
            radius: keep(self.radius),
            lever: keep(self.lever),
            ring_speed,
        }
    }
}

/// Everything about one ball at one position.
#[derive(Clone, Copy, Debug)]
pub struct BallState<T> {
    /// Contacts in the order of `Bearing::arcs`; only the first `count` are meaningful.
    contacts: [ContactState<T>; MAX_CONTACTS],
    /// Number of contacts of the geometry.
    count: usize,
    /// Race-control kinematics (None when both rings are at rest).
    pub kinematics: Option<RaceControlKinematics<T>>,
    /// Centrifugal force F_c = m (d_m/2) ω_c² [N].
    pub centrifugal: T,
    /// Gyroscopic moment J ω_c ω_r about e_t required by the precessing spin [N m].
    pub gyroscopic_moment: T,
    /// Net force on the ball (x, r) [N]: the ball's equilibrium residual.
    pub ball_force: [T; 2],
    /// Generalised force on the inner ring (F_x [N], F_r [N], M_θ [N m]).
    pub ring_force: [T; 3],
}

impl<T: Real> BallState<T> {
    /// An evaluation buffer for `count` contacts (filled by [`BallModel::evaluate_into`]).
    pub fn new(count: usize) -> Self {
        let zero = T::cst(0.0);
        Self {
            contacts: [ContactState::empty(); MAX_CONTACTS],
            count: count.min(MAX_CONTACTS),
            kinematics: None,
            centrifugal: zero,
            gyroscopic_moment: zero,
            ball_force: [zero; 2],
            ring_force: [zero; 3],
        }
    }

    /// The contacts, in the order of `Bearing::arcs`.
    pub fn contacts(&self) -> &[ContactState<T>] {
        &self.contacts[..self.count]
    }
}

/// A set of contacts (bit k: the k-th arc of the bearing) that an evaluation treats as open:
/// the active-set step of the solvers unloads contacts that a Newton step would open.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpenContacts(u8);

impl OpenContacts {
    /// No contact forced open.
    pub const NONE: Self = Self(0);

    /// The set with contact `k` added.
    pub fn with(self, k: usize) -> Self {
        Self(self.0 | (1 << k))
    }

    /// Whether contact `k` is in the set.
    pub fn contains(self, k: usize) -> bool {
        self.0 & (1 << k) != 0
    }

    /// Whether the set is empty.
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }
}

/// How much an evaluation computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Detail {
    /// What the equations need (the solvers' loop).
    Equations,
    /// Also the kinematics that do not enter the equilibrium and the Hertz solution of open
    /// contacts (results, seating).
    Report,
}

/// Deflection scale of the softmax choice of the controlling contact, per unit ball diameter
/// (see `BallModel::controlling_weights`).
pub(super) const CONTROL_BLEND_SCALE: f64 = 2e-5;

/// Gap scale, per unit ball diameter, over which the kinematic contact of a ring that does not
/// touch the ball passes from the contact it is about to make (gap 0) to the point antipodal to
/// its contact on the other ring (see `BallModel::race_control`): weight exp(−gap/s). Large
/// against the gaps of a solve's iterations (µm), so that the frozen kinematics hardly move
/// with the ball and Newton keeps its quadratic convergence.
pub(super) const FREE_RING_BLEND_SCALE: f64 = 0.05;

/// The per-ball model: bearing, options, speeds and the regularising outward force.
#[derive(Clone, Copy, Debug)]
pub struct BallModel<'a> {
    /// The bearing.
    pub bearing: &'a Bearing,
    /// Model switches.
    pub options: &'a ModelOptions,
    /// Ring speeds.
    pub speeds: Speeds,
    /// A small outward force on every ball [N] that keeps an unloaded ball's position defined
    /// at rest (docs/model.md §4); see `QuasiStaticProblem::regularising_force`.
    pub outward_force: f64,
    /// Tangential loading from the quasi-dynamic kinematics, replacing race control in the
    /// equilibrium (None: race control).
    pub imposed: Option<ImposedBall>,
}

/// What the quasi-dynamic kinematics impose on one ball's quasi-static equilibrium
/// (docs/model.md §8.5): the cage speed of its centrifugal force, the meridian-plane (x, r)
/// components of each contact's tangential force as coefficients of its load (so that they
/// vanish continuously when the contact opens, and follow its load during the iteration), and
/// the in-plane pocket-friction force. At the coupled fixed point they equal the forces of the
/// kinematics exactly.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ImposedBall {
    /// Cage (orbital) speed ω_c [rad/s].
    pub cage_speed: f64,
    /// Tangential force on the ball (x, r) per unit load Q_k, per contact in arc order.
    pub traction_coefficients: [[f64; 2]; MAX_CONTACTS],
    /// Further in-plane force on the ball (x, r) \[N\] (the pocket friction).
    pub force: [f64; 2],
}

impl BallModel<'_> {
    /// Whether kinematics enter the ball's equilibrium (centrifugal or gyroscopic at speed).
    fn kinematics_in_equilibrium(&self) -> bool {
        self.speeds.any_rotation() && (self.options.centrifugal || self.options.gyroscopic)
    }

    /// Evaluates the ball at centre `ball` = (X, R) [m] and local ring displacement
    /// `ring` = (a [m], r [m], θ [rad]). Contacts in `opened` carry no load (the solver's
    /// active-set step); `detail` says whether the results' extra quantities are computed.
    pub fn evaluate<T: Real>(
        &self,
        ball: [T; 2],
        ring: [T; 3],
        opened: OpenContacts,
        detail: Detail,
    ) -> BallState<T> {
        let mut out = BallState::new(self.bearing.arcs().len());
        self.evaluate_into(&mut out, ball, ring, opened, detail);
        out
    }

    /// [`Self::evaluate`] into a caller's buffer (the hot loop: no large copies).
    pub fn evaluate_into<T: Real>(
        &self,
        out: &mut BallState<T>,
        ball: [T; 2],
        ring: [T; 3],
        opened: OpenContacts,
        detail: Detail,
    ) {
        let report = detail == Detail::Report;
        let arcs = &self.bearing.arcs();
        let zero = T::cst(0.0);
        out.count = arcs.len();
        out.kinematics = None;
        out.centrifugal = zero;
        out.gyroscopic_moment = zero;
        out.ball_force = [zero; 2];
        out.ring_force = [zero; 3];
        for (k, arc) in arcs.iter().enumerate() {
            let open = opened.contains(k);
            self.fill_contact(&mut out.contacts[k], arc, ball, ring, open, report);
            let c = &out.contacts[k];
            // Force on the ball −Q n; on the inner ring +Q n, at the undisplaced centre.
            out.ball_force[0] -= c.load * c.n_x;
            out.ball_force[1] -= c.load * c.n_r;
            if arc.ring == Ring::Inner {
                let (fx, fr) = (c.load * c.n_x, c.load * c.n_r);
                add_ring_force(
                    &mut out.ring_force,
                    fx,
                    fr,
                    T::cst(arc.centre_x),
                    T::cst(arc.centre_r),
                );
            }
        }
        if let Some(imposed) = self.imposed {
            self.apply_imposed(&imposed, ball, out);
            if report && self.speeds.any_rotation() {
                let wi = self.controlling_weights(out.contacts(), Ring::Inner);
                let wo = self.controlling_weights(out.contacts(), Ring::Outer);
                out.kinematics = Some(self.race_control(out.contacts(), &wi, &wo));
            }
        } else if self.speeds.any_rotation() && (report || self.kinematics_in_equilibrium()) {
            let wi = self.controlling_weights(out.contacts(), Ring::Inner);
            let wo = self.controlling_weights(out.contacts(), Ring::Outer);
            let k = self.race_control(out.contacts(), &wi, &wo);
            out.kinematics = Some(k);
            if self.options.centrifugal {
                let m_rm = self.bearing.ball_mass() * self.bearing.pitch_diameter() / 2.0;
                out.centrifugal = k.orbital_speed * k.orbital_speed * m_rm;
            }
            if self.options.gyroscopic {
                out.gyroscopic_moment = k.orbital_speed * k.spin_r * self.bearing.ball_inertia();
                let controlling = match self.options.race_control {
                    RaceControl::Outer => (Ring::Outer, &wo),
                    RaceControl::Inner => (Ring::Inner, &wi),
                };
                self.apply_gyroscopic_friction(controlling, ball, out);
            }
        }
        out.ball_force[1] += out.centrifugal + self.outward_force;
    }

    /// The quasi-dynamic loading: centrifugal force at the cage speed, tangential force
    /// (μ_x, μ_r) Q_k at each contact point (its reaction on the inner ring), pocket force.
    fn apply_imposed<T: Real>(&self, imposed: &ImposedBall, ball: [T; 2], out: &mut BallState<T>) {
        if self.options.centrifugal {
            let m_rm = self.bearing.ball_mass() * self.bearing.pitch_diameter() / 2.0;
            out.centrifugal = T::cst(imposed.cage_speed * imposed.cage_speed * m_rm);
        }
        let half_d = self.bearing.ball_diameter() / 2.0;
        for (k, arc) in self.bearing.arcs().iter().enumerate() {
            let c = &mut out.contacts[k];
            let [mx, mr] = imposed.traction_coefficients[k];
            if (mx == 0.0 && mr == 0.0) || c.load.re() <= 0.0 {
                continue;
            }
            let (fx, fr) = (c.load * mx, c.load * mr);
            // The component along t = e_t × n = (−n_r, n_x), as race control reports it.
            c.friction = (fr * c.n_x - fx * c.n_r).re();
            out.ball_force[0] += fx;
            out.ball_force[1] += fr;
            if arc.ring == Ring::Inner {
                let px = ball[0] + c.n_x * half_d;
                let pr = ball[1] + c.n_r * half_d;
                add_ring_force(&mut out.ring_force, -fx, -fr, px, pr);
            }
        }
        out.ball_force[0] += T::cst(imposed.force[0]);
        out.ball_force[1] += T::cst(imposed.force[1]);
    }

    /// Geometry, deflection and Hertz solution of one contact.
    fn fill_contact<T: Real>(
        &self,
        out: &mut ContactState<T>,
        arc: &RacewayArc,
        ball: [T; 2],
        ring: [T; 3],
        open: bool,
        report: bool,
    ) {
        let bearing = self.bearing;
        let d = bearing.ball_diameter();
        let (cx, cr) = match arc.ring {
            Ring::Inner => (
                ring[0] + ring[2] * arc.centre_r + arc.centre_x,
                ring[1] - ring[2] * arc.centre_x + arc.centre_r,
            ),
            Ring::Outer => (T::cst(arc.centre_x), T::cst(arc.centre_r)),
        };
        let (dx, dr) = (cx - ball[0], cr - ball[1]);
        let distance = (dx * dx + dr * dr).sqrt();
        let (mut n_x, mut n_r) = if distance.re() > 1e-12 * d {
            (-dx / distance, -dr / distance)
        } else {
            // The ball centre on the curvature centre: every direction is as near; take the
            // groove bottom's, without derivatives (it is open by c = (f − ½)D ≫ 10⁻¹² D).
            (T::cst(0.0), T::cst(arc.radial_sign()))
        };
        let mut deflection = distance - arc.centre_offset;
        // The side of the curvature centre the ball centre lies on, in the ring's own frame (the
        // inner ring is tilted by θ): the groove arc spans |φ| ≤ 90° about its curvature centre,
        // so it touches the ball only from its own side, n·e_r < 0 on the inner ring and > 0 on
        // the outer ring (docs/model.md §4.3). A ball centre beyond that line is nearest to the
        // arc's end at φ = ±90° (the rim, x_c ± fD at the centre's radius, moving with its
        // ring): its gap is |b − P_rim| − D/2 along n = (P_rim − b)/|P_rim − b|. That equals
        // the groove's own law at 90° (continuous for the solver), is open for a ball that
        // the ring has left behind (a ball centre beyond the curvature centre is far from the
        // rim: no ring ever pulls a ball), and a contact loaded there — on the rim, beyond 90° —
        // is a state the bearing cannot carry (reported as such, solution.rs).
        let (ring_axial, ring_radial) = match arc.ring {
            Ring::Inner => (
                n_x.re() - ring[2].re() * n_r.re(),
                n_r.re() + ring[2].re() * n_x.re(),
            ),
            Ring::Outer => (n_x.re(), n_r.re()),
        };
        if ring_radial * arc.radial_sign() <= 0.0 {
            let side = if ring_axial >= 0.0 { 1.0 } else { -1.0 };
            let (x, rho) = (arc.centre_x + side * arc.groove_radius, arc.centre_r);
            let (px, pr) = match arc.ring {
                Ring::Inner => (ring[0] + ring[2] * rho + x, ring[1] - ring[2] * x + rho),
                Ring::Outer => (T::cst(x), T::cst(rho)),
            };
            let (ex, er) = (px - ball[0], pr - ball[1]);
            let rim = (ex * ex + er * er).sqrt();
            if rim.re() > 1e-12 * d {
                (n_x, n_r) = (ex / rim, er / rim);
            }
            deflection = -(rim - d / 2.0);
        }
        // Rolling-direction curvature of the raceway at the contact point (Meusnier):
        // cos α / r_p, convex (+) on the inner ring, concave (−) on the outer ring.
        let point_radius = ball[1] + n_r * (d / 2.0);
        let ring_curvature = n_r.abs() / point_radius;
        let curvature_x = match arc.ring {
            Ring::Inner => ring_curvature + 2.0 / d,
            Ring::Outer => -ring_curvature + 2.0 / d,
        };
        // ISO/TS 16281 freezes the rolling-direction curvature at the nominal contact angle.
        let curvature_x = if self.options.hertz == crate::contact::hertz::HertzModel::IsoTs16281 {
            T::cst(bearing.nominal_rolling_curvature(arc.ring))
        } else {
            curvature_x
        };
        let (zero, half_d) = (T::cst(0.0), T::cst(d / 2.0));
        if (open || deflection.re() <= 0.0) && !report {
            // An open contact contributes nothing to the equations: skip its Hertz solution.
            *out = ContactState {
                deflection,
                load: zero,
                n_x,
                n_r,
                lever: half_d,
                radius: ball[1] + n_r * (d / 2.0),
                hertz: None,
                semi_axes: (0.0, 0.0),
                friction: 0.0,
            };
            return;
        }
        let curvature_y = T::cst(2.0 / d - 1.0 / arc.groove_radius);
        let hertz = HertzContact::new(
            self.options.hertz,
            curvature_x,
            curvature_y,
            bearing.effective_modulus(),
        );
        let load = if open { zero } else { hertz.load(deflection) };
        let semi_axes = hertz.semi_axes(load);
        let transverse = if hertz.major_is_transverse {
            semi_axes.0
        } else {
            semi_axes.1
        };
        let lever = contact_centre_distance(transverse, arc.curvature, d);
        *out = ContactState {
            deflection,
            load,
            n_x,
            n_r,
            lever,
            radius: ball[1] + lever * n_r,
            hertz: Some(hertz.real()),
            semi_axes: (semi_axes.0.re(), semi_axes.1.re()),
            friction: 0.0,
        };
    }

    /// Weights of the contacts of `ring` as its controlling contact (docs/model.md §4.1: "the most
    /// heavily loaded inner and outer contact" of a four-point ball).
    ///
    /// Interpretation: a hard switch between two halves of a split raceway makes the ball
    /// equations discontinuous where both halves carry nearly equal load (a four-point ball
    /// under radial load, or resting on a gothic-arch outer ring at speed) and stalls Newton, so
    /// the choice is a softmax of the deflections, w_k ∝ exp(δ_k/s) with s = 2·10⁻⁵ D. It selects
    /// the most deflected (most loaded) half once deflections differ by a few s (≈ 0.4 µm for
    /// D = 19 mm: loads within ~5 %), and shares equally between equal halves, which keeps
    /// symmetric problems symmetric. An unloaded ring is handled by the same rule.
    fn controlling_weights<T: Real>(
        &self,
        contacts: &[ContactState<T>],
        ring: Ring,
    ) -> [T; MAX_CONTACTS] {
        let arcs = &self.bearing.arcs();
        let on_ring = |k: usize| arcs.get(k).is_some_and(|a| a.ring == ring);
        let largest = (0..MAX_CONTACTS)
            .filter(|&k| on_ring(k))
            .map(|k| contacts[k].deflection.re())
            .fold(f64::NEG_INFINITY, f64::max);
        let scale = CONTROL_BLEND_SCALE * self.bearing.ball_diameter();
        let mut weights = [T::cst(0.0); MAX_CONTACTS];
        let mut total = T::cst(0.0);
        for k in (0..MAX_CONTACTS).filter(|&k| on_ring(k)) {
            let x = (contacts[k].deflection - largest) / scale;
            if x.re() > -40.0 {
                weights[k] = x.exp();
                total += weights[k];
            }
        }
        weights.map(|w| w / total)
    }

    /// Race-control kinematics blended over the controlling-contact weights of both rings.
    ///
    /// A ball not pinched between the rings (no loaded contact on one of them) has race-control
    /// kinematics only by convention — its contact on the free ring is taken antipodal to its
    /// contact on the other ring ([`ControlContact::antipode`]) when the free ring is far (a gap
    /// of several 0.05 D; the contact it is about to make when near), pure rolling about the
    /// diagonal through its centre — and their variation with its position is an artefact: for such a ball the kinematics are evaluated
    /// without derivatives (the Jacobian treats its centrifugal force and spin as given), which
    /// keeps Newton from being steered by it. The residual, and so the solution, are unchanged;
    /// such a ball exerts no force on the inner ring, so the stiffness matrix stays exact.
    fn race_control<T: Real>(
        &self,
        contacts: &[ContactState<T>],
        wi: &[T; MAX_CONTACTS],
        wo: &[T; MAX_CONTACTS],
    ) -> RaceControlKinematics<T> {
        let mut blended = RaceControlKinematics {
            orbital_speed: T::cst(0.0),
            spin_x: T::cst(0.0),
            spin_r: T::cst(0.0),
        };
        let loaded_on = |ring: Ring| {
            let arcs = self.bearing.arcs().iter();
            arcs.zip(contacts)
                .any(|(a, c)| a.ring == ring && c.load.re() > 0.0)
        };
        let (inner_loaded, outer_loaded) = (loaded_on(Ring::Inner), loaded_on(Ring::Outer));
        let frozen = !(inner_loaded && outer_loaded);
        let (wi, wo) = if frozen {
            (&wi.map(|w| T::cst(w.re())), &wo.map(|w| T::cst(w.re())))
        } else {
            (wi, wo)
        };
        let half_d = self.bearing.ball_diameter() / 2.0;
        for (ki, inner) in contacts.iter().enumerate() {
            for (ko, outer) in contacts.iter().enumerate() {
                let w = wi[ki] * wo[ko];
                if w.re() < 1e-15 {
                    continue;
                }
                let (mut pi, mut po) = (
                    inner.point(self.speeds.inner, frozen),
                    outer.point(self.speeds.outer, frozen),
                );
                // A ring that does not touch the ball lends it little geometry: its contact is
                // moved towards the point antipodal to the other ring's contact, so that a ball
                // far from it rolls about the diagonal through its centre
                // (ω_c = (ω_i r_i + ω_e r_e)/(r_i + r_e), between the ring speeds), and a ball
                // about to touch it keeps the geometry of the contact it will make (continuous
                // where the ball becomes pinched).
                let scale = FREE_RING_BLEND_SCALE * self.bearing.ball_diameter();
                if !inner_loaded {
                    let near = (inner.deflection.re().min(0.0) / scale).exp();
                    pi = pi.towards(&po.antipode(half_d, self.speeds.inner), 1.0 - near);
                } else if !outer_loaded {
                    let near = (outer.deflection.re().min(0.0) / scale).exp();
                    po = po.towards(&pi.antipode(half_d, self.speeds.outer), 1.0 - near);
                }
                let k = RaceControlKinematics::race_control(self.options.race_control, &pi, &po);
                blended.orbital_speed += k.orbital_speed * w;
                blended.spin_x += k.spin_x * w;
                blended.spin_r += k.spin_r * w;
            }
        }
        if frozen {
            // A ball that is not pinched has no kinematics of its own (its cage would carry it):
            // the convention is kept within the ring speeds, continuously, even where the open
            // contact it is about to make lies far up its groove.
            let (lo, hi) = (
                self.speeds.inner.min(self.speeds.outer),
                self.speeds.inner.max(self.speeds.outer),
            );
            let w = blended.orbital_speed.re();
            if w < lo || w > hi {
                blended.orbital_speed = T::cst(w.clamp(lo, hi));
            }
        }
        blended
    }

    /// Friction in the meridian plane, perpendicular to the contact line of the controlling
    /// contact, that supplies the gyroscopic moment: f = λ M_g/D with λ = 2 on the controlling
    /// race (Jones 1959; docs/model.md §4.1), acting at b + (D/2) n along t = e_t × n, so that its
    /// moment about the ball centre is (D/2) n × f t = f (D/2) e_t = M_g e_t, the moment
    /// J ω_c e_x × ω_b that the precessing spin requires. On a split controlling raceway the
    /// friction is shared in proportion to w_k Q_k (controlling weight × load) over the loaded
    /// contacts, so that the shares sum to one (the moment is balanced) and vanish continuously
    /// as a contact opens.
    ///
    /// Coulomb limit (beyond docs/model.md, after Harris & Kotzalas's condition for gyroscopic
    /// motion): the friction cannot exceed μ_g Q_min, Q_min the smaller of the controlling
    /// contact's load and the largest load on the other ring (race control presumes a ball
    /// pinched between both rings). Where the moment would need more, the friction saturates
    /// and the ball slips gyroscopically. Without the limit a ball free of the inner ring at
    /// speed — seated on its outer ring by the centrifugal force, its race-control spin taken
    /// from an open contact — may need friction above its normal load, and no equilibrium
    /// exists; with it, such a ball carries no gyroscopic friction, continuously.
    /// μ_g = `ModelOptions::gyroscopic_friction_limit` (default 0.3, boundary friction of
    /// steel; loaded balls of the shipped cases need at most 0.16 at 15 000 rpm).
    fn apply_gyroscopic_friction<T: Real>(
        &self,
        (ring, weights): (Ring, &[T; MAX_CONTACTS]),
        ball: [T; 2],
        out: &mut BallState<T>,
    ) {
        let moment = out.gyroscopic_moment;
        let half_d = self.bearing.ball_diameter() / 2.0;
        let arcs = &self.bearing.arcs();
        // The largest load on the other ring (the pinch that lets the contact hold friction).
        let mut pinch = T::cst(0.0);
        for (arc, c) in arcs.iter().zip(&out.contacts[..out.count]) {
            if arc.ring != ring && c.load.re() > pinch.re() {
                pinch = c.load;
            }
        }
        // Shares w_k Q_k / Σ w_l Q_l over the loaded contacts of the controlling ring: they sum
        // to 1 whenever one is loaded (the whole moment is held unless the Coulomb limit
        // binds), and a contact's share vanishes continuously as it opens.
        let mut total = T::cst(0.0);
        for (c, &w) in out.contacts[..out.count].iter().zip(weights) {
            if c.load.re() > 0.0 && w.re() > 0.0 {
                total += w * c.load;
            }
        }
        for (c, &w) in out.contacts[..out.count].iter_mut().zip(weights) {
            if c.load.re() <= 0.0 || w.re() == 0.0 {
                continue;
            }
            let required = moment * (w * c.load / total) / half_d;
            let held = if pinch.re() < c.load.re() {
                pinch
            } else {
                c.load
            };
            let limit = held * self.options.gyroscopic_friction_limit;
            let f = if required.abs().re() > limit.re() {
                if required.re() >= 0.0 { limit } else { -limit }
            } else {
                required
            };
            c.friction = f.re();
            let (fx, fr) = friction_force(f, c.n_x, c.n_r);
            out.ball_force[0] += fx;
            out.ball_force[1] += fr;
            if ring == Ring::Inner {
                let px = ball[0] + c.n_x * half_d;
                let pr = ball[1] + c.n_r * half_d;
                add_ring_force(&mut out.ring_force, -fx, -fr, px, pr);
            }
        }
    }
}

/// The force on the ball (F_x, F_r) of a meridian-plane friction `f` along t = e_t × n =
/// (−n_r, n_x) at a contact of unit normal (n_x, n_r): the direction of race control's
/// gyroscopic friction (Jones 1959), whose component along t is a contact's reported friction.
pub fn friction_force<T: Real>(f: T, n_x: T, n_r: T) -> (T, T) {
    (-(f * n_r), f * n_x)
}

/// Adds a force (F_x, F_r) applied at (x, ρ) to the generalised ring force (F_x, F_r, M_θ).
fn add_ring_force<T: Real>(ring_force: &mut [T; 3], fx: T, fr: T, x: T, radius: T) {
    ring_force[0] += fx;
    ring_force[1] += fr;
    ring_force[2] += fx * radius - fr * x;
}
