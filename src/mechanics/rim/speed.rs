//! The flexible-rim machine with the rotor speed and angle as states ([PaperB], with the speed as a state: `docs/models.md`).
//!
//! # Frame and coordinates
//! The frame turns with the hub: its angle is the hub angle Θ(t) (from the stator x axis),
//! Θ̇ = Ω the rotor speed, a state. Every other DOF keeps the meaning of the constant-speed
//! model ([`super`]) but is measured in this frame, relative to the hub: the hub twist φ_R is
//! identically zero (the hub *is* the frame), and the rim's v, ψ are its motion relative to
//! the hub (the plates see v_k alone). The slot of φ_R (DOF 2) is reused for the rotor's own
//! equation, with
//!
//! q₂ = ψ = Θ − Θ_s (mechanical lead of the hub over the stator field, Θ̇_s = ω_s = 4π f_grid/n),
//! q̇₂ = Ω − ω_s (slip), q̈₂ = Ω̇,
//!
//! so the state of the whole machine is the same ring-arrow vector as before and the
//! bordered banded solver applies unchanged: the rotor equation is one more border row and
//! column that couples to every node (angular momentum), exactly like the hub twist did.
//!
//! # Lagrangian (linear kinematics, exact in Ω)
//! A point mass m at p = p₀ + L u (hub frame) moves at L u̇ + Ω S p in the stator, S = [0 −1; 1 0].
//! Summed over hub, rim, poles (and a rotating body's ½J(Ω + ψ̇)²):
//!
//! T = ½ u̇ᵀM u̇ + Ω u̇ᵀ(e₀ + G u) + ½ Ω² J(u),   J(u) = J₀ + 2 f_cᵀu + uᵀ M̃ u,
//!
//! with M = M_t + M_rot, G = Σ m LᵀSL (the gyroscopic matrix, skew), f_c = Σ m Lᵀp₀ (the
//! centrifugal first moment), e₀ = M r and J₀ = J_R + rᵀM r for the rigid rotation r
//! (v = R, ψ = 1 at every node; L r = S p₀, so G r = −f_c), M̃ = M_t − K_g2 (below). The
//! potential is V = ½uᵀK u − F_mᵀu − F_s(Θ)ᵀu (rim, plates, bearing spring, radial magnetic
//! law, the Ω-independent geometric terms; magnetic preload F_m; stator shape and static
//! eccentricity loads F_s(Θ), a function of the hub angle). Lagrange's equations, Θ cyclic
//! apart from F_s:
//!
//! u: M ü + Ω̇ (e₀ + G u) + 2Ω G u̇ − Ω² (f_c + M̃ u) + K u = F_m + F_s(Θ) + Q,
//! Θ: J(u) Ω̇ + (e₀ + G u)ᵀü + 2Ω (f_c + M̃ u)ᵀu̇ = T_hyd + Q_Θ + F_s′(Θ)ᵀu,
//!
//! i.e. the Euler term Ω̇(e₀ + Gu) (the rim is pushed back when the rotor accelerates), the
//! Coriolis 2ΩG at the instantaneous speed, the centrifugal load and softening at Ω², and in
//! the rotor equation the angular momentum H = ∂T/∂Ω = J(u)Ω + (e₀ + Gu)ᵀu̇ with its Coriolis
//! torque 2Ω f_cᵀu̇ (an expanding rim slows the rotor). At Ω = const, Θ = Ω t + ψ these are
//! the constant-speed equations of [`super::assembly`] with φ_R = ψ (tested).
//!
//! Second-order (geometric) terms: the constant-speed model linearises them about its steady
//! state at Ω; they are K_geo(Ω) = K_g0 + Ω² K_g2, taken from that model at Ω = 0 and at the
//! reference speed Ω_ref (the grid speed at start). K_g0 (magnetic and plate prestress) is a
//! potential; Ω² K_g2 (centrifugal hoop tension, pendulum of the offset poles) is kinetic, the
//! second-order part of ½Ω²|p|², hence in M̃. Both are exact at Ω = 0 and Ω_ref; in between
//! the prestress is linear in Ω² up to its own O(Ω²m/k) softening (≈ 1e-4 for the prototype).
//!
//! # Forces
//! - Bearing (isotropic, in the stator): −k h − c(ḣ + Ω S h) on the hub; its damping part
//!   also has a moment (S h)ᵀF on Θ, so that its power is exactly −c|ḣ + ΩSh|².
//! - Tangential magnetic force on pole j (breaker closed): the face of pole j leads the field
//!   by δ_j = ψ + w_j/R_p, w_j = v_j + d_f ψ_j; with the torque law T(δ) of
//!   [`crate::mechanics::electromech`] per pole (K_s,j = e² k_mt R_p², damper
//!   D_j = e² c_mt R_p²): F_t,j = −[T_j(δ_j) + D_j (Ω − ω_s + ẇ_j/R_p)]/R_p. Linear law:
//!   T_j = K_s,j δ (δ's common part reduced to the nearest synchronous position, ψ wrapped to
//!   one pole pitch); sinusoidal: T_j = (K_s,j/p) sin(p δ). Generalised forces by virtual work
//!   of the face point: Θ: R_p F_t, v_j: F_t, ψ_j: d_f F_t, hub: F_t ê_θ,j (as the
//!   constant-speed model). T_el = −R_p Σ F_t,j; P_el = T_el Ω.
//!   Consistency of the two laws: the same per-pole slope k_mt at zero load angle (the small
//!   signal synchronising stiffness K_s = n e² k_mt R_p²), hence the same torque to O((pδ)²);
//!   at a given T_hyd the sinusoidal law has the larger load angle asin(pT/K_s)/p and the
//!   smaller tangent stiffness K_s cos(pδ). Breaker open: no tangential force at all.
//! - Structural damping β(K_rim + K_plates) on the deformation; T_hyd on Θ.
//! - The unbalance as a force (default) is a point mass m_u at radius ε on the hub without its
//!   translational inertia: it adds m_u ε ê_u to f_c, m_u ε S ê_u to e₀ and m_u ε² to J₀, which
//!   gives the force m_u ε (Ω² ê_u − Ω̇ S ê_u) and keeps the energy exact.
//! - Tilting-pad bearings (`bearing.model = 1`, this model's k, c their centre linearisation)
//!   and the Maxwell pole law (`magnetic.model = 1`, this model's radial law its tangent at δ₀):
//!   the remainders are state forces subtracted from [`SpeedModel::residual`] by `sim::rim`,
//!   with their moment and torque on Θ, their tangent, energy and start in `sim::rim_nonlinear`.
//!
//! # Energy
//! E = T + V obeys exactly dE/dt = (T_hyd − T_el) Ω + P_def − P_diss, with
//! P_diss = u̇ᵀβ(K_rim + K_plates)u̇ + c|ḣ + ΩSh|² and P_def = Σ F_t,j (ẇ_j + ê_θ,j·ḣ) the
//! power of the tangential magnetic forces on the rotor's deformation relative to its rigid
//! rotation (zero for a rigid rotor; 1e-6 of the exchanged energy for the prototype).

use super::pole::polar_basis;
use super::{dof, magnetic, RimError, RimModel, RimParams};
use crate::limits;
use crate::mechanics::electromech::{wrap_lead, SyncTorque};
use crate::solver::bordered_banded::{BorderedLu, RingArrow, SingularError};
use crate::solver::ring_kernel::{
    chunked_nodes, mul_fused, ChunkProducts, ChunkSink, Lanes, PackedRing, RingOut, RingVec, SparseRing, LANES,
};
use nalgebra::DVector;
use num_complex::Complex64;

/// The rotor slot: q = ψ (lead over the field), q̇ = Ω − ω_s, q̈ = Ω̇.
pub const SLOT: usize = dof::TWIST;

/// The electrical side of the machine at one point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drive {
    /// Stator field speed ω_s = 4π f_grid / n [rad/s].
    pub omega_s: f64,
    /// Turbine torque [N m].
    pub t_hyd: f64,
    pub breaker: bool,
    /// The salient-pole model's torque at this point (`super::electrical`); `None`: the
    /// `paper_b` torque law [`SpeedModel::pole_law`].
    pub electrical: Option<PoleDrive>,
    /// The radial pull's factor s at this point when it differs from the model's e²
    /// (salient-pole model: |ψ_ag|²); `None`: e² of [`SpeedModel::excitation`].
    pub pull: Option<Pull>,
}

impl Drive {
    /// The `paper_b` law at the model's excitation.
    pub fn law(omega_s: f64, t_hyd: f64, breaker: bool) -> Self {
        Drive {
            omega_s,
            t_hyd,
            breaker,
            electrical: None,
            pull: None,
        }
    }
}

/// The salient-pole model's torque on the poles at one point: every pole carries
/// F_t,j = −[T_el/n + (T′/R_p)(w_j − w̄)]/R_p (`super::electrical`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoleDrive {
    /// T_el [N m] at the mean pole position w̄.
    pub torque: f64,
    /// T′ = (∂T_el/∂ψ)/n [N m/rad]: one pole's share of the synchronising stiffness at
    /// frozen electrical states.
    pub stiffness: f64,
    /// (∂T_el/∂Ω)/n [N m s/rad].
    pub damping: f64,
    /// w̄ [m] at which `torque` was evaluated.
    pub w_mean: f64,
}

/// The radial pull's factor and its slope on the rotor's lead.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pull {
    /// s (the magnetic forces of the model scale with it: e² of `paper_b`).
    pub s: f64,
    /// ∂s/∂ψ [1/rad] at frozen electrical states.
    pub d_psi: f64,
}

/// Powers [W] of the energy balance at one state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Powers {
    /// T_hyd Ω.
    pub hydraulic: f64,
    /// T_el Ω.
    pub electrical: f64,
    /// Power of the tangential magnetic forces on the deformation, Σ F_t,j (ẇ_j + ê_θ,j·ḣ).
    pub deformation: f64,
    /// Structural and bearing damping, ≥ 0.
    pub dissipated: f64,
}

/// Why no operating point could be set up.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum OperatingPointError {
    #[error(transparent)]
    Rim(#[from] RimError),
    #[error("operating point: {0}")]
    Singular(#[from] SingularError),
    #[error("T_hyd = {t_hyd:.4e} N m exceeds the pull-out torque {pull_out:.4e} N m: no synchronous operating point")]
    BeyondPullOut { t_hyd: f64, pull_out: f64 },
    #[error("T_hyd = {0:.4e} N m has no synchronous equilibrium without synchronising torque (breaker open, excitation or magnetic.k_tangential zero)")]
    NoSynchronisingTorque(f64),
    #[error("operating point: Newton iteration did not converge (correction {0:e})")]
    NotConverged(f64),
}

/// Tangential force on one pole and its slopes.
#[derive(Clone, Copy, Debug, Default)]
struct PoleForce {
    /// F_t,j [N].
    f: f64,
    /// −∂F/∂w [N/m] (tangent of the torque law).
    stiffness: f64,
}

/// One pole's attachment: node and tangential direction.
#[derive(Clone, Copy, Debug)]
struct PoleGeom {
    node: usize,
    et: [f64; 2],
}

/// Matrices and vectors of the variable-speed machine at one excitation.
#[derive(Clone, Debug)]
pub struct SpeedModel {
    pub nr: usize,
    pub excitation: f64,
    /// Reference speed of the geometric split K_geo = K_g0 + Ω² K_g2.
    pub omega_ref: f64,
    /// M (translational and rotary), slot 2 empty.
    pub m: RingArrow<f64>,
    /// G, skew.
    pub gyro: RingArrow<f64>,
    /// M̃ = M_t − K_g2.
    pub m_cent: RingArrow<f64>,
    /// Potential stiffness: rim, plates (relative to the hub), bearing spring, radial magnetic
    /// law, K_g0.
    pub k: RingArrow<f64>,
    /// Structural damping β(K_rim + K_plates).
    pub c_struct: RingArrow<f64>,
    pub bearing_c: f64,
    pub e0: DVector<f64>,
    pub f_c: DVector<f64>,
    pub j0: f64,
    /// Constant magnetic load e² F_m.
    pub f_mag: DVector<f64>,
    /// Shape and eccentricity loads (s, F̂ₛ): F_s(Θ) = Re Σ F̂ₛ e^{isΘ}.
    pub harmonics: Vec<(i32, DVector<Complex64>)>,
    /// Torque law of one pole at this excitation (K_s,j = e² k_mt R_p², D_j = e² c_mt R_p²).
    pub pole_law: SyncTorque,
    pub face_radius: f64,
    pub face_offset: f64,
    poles: Vec<PoleGeom>,
    /// The radial magnetic law at excitation 1: stiffness, constant load and shape harmonics
    /// (the salient-pole model scales them with its pull factor, [`Drive::pull`]).
    pub k_mag1: RingArrow<f64>,
    pub f_mag1: DVector<f64>,
    pub harmonics1: Vec<(i32, DVector<Complex64>)>,
    /// The matrices of the residual and the energy ledger repacked for their products
    /// ([`crate::solver::ring_kernel`]), built with them in [`SpeedModel::new`] (the matrices
    /// above are not changed afterwards).
    packed: Packed,
}

/// [`SpeedModel`]'s constant matrices in the layouts of their products.
#[derive(Clone, Debug)]
struct Packed {
    m: PackedRing,
    gyro: PackedRing,
    m_cent: PackedRing,
    k: PackedRing,
    c_struct: PackedRing,
    /// K_m,1 has a few entries per node (radial springs and their hub coupling).
    k_mag1: SparseRing,
    /// The node parts of e₀, f_c and F_m by chunks ([`chunked_nodes`]), per chunk in that
    /// order.
    node_loads: Vec<[[Lanes; 3]; 3]>,
}

/// The node rows of [`SpeedModel::residual_into`] from the fused products (M a, C v, K q,
/// G q, G v, M̃ q), chunk by chunk: R = M a + C v + K q + Ω̇(e₀ + G q) + 2Ω G v −
/// Ω²(f_c + M̃ q) − F_m, with M̃ q, e₀ + G q and f_c + M̃ q kept for the rotor row.
struct RowSink<'a> {
    r: &'a mut [f64],
    mq: &'a mut [f64],
    e_gu: &'a mut [f64],
    fc_mq: &'a mut [f64],
    consts: &'a [[[Lanes; 3]; 3]],
    domega: f64,
    w2: f64,
    o2: f64,
}

impl ChunkSink<6> for RowSink<'_> {
    #[inline(always)]
    fn chunk(&mut self, i0: usize, lanes: usize, y: &ChunkProducts<6>) {
        let [e0, fc, fm] = &self.consts[i0 / LANES];
        let [ma, cv, kq, gq, gv, mq] = y;
        // per output (R, M̃ q, e₀ + G q, f_c + M̃ q), DOF and node of the chunk, four nodes at
        // a time (each operation over the lanes, for the vector unit)
        let add = |a: Lanes, b: Lanes| -> Lanes { std::array::from_fn(|k| a[k] + b[k]) };
        let sub = |a: Lanes, b: Lanes| -> Lanes { std::array::from_fn(|k| a[k] - b[k]) };
        let scale = |a: Lanes, s: f64| -> Lanes { std::array::from_fn(|k| a[k] * s) };
        let mut out = [[[0.0; LANES]; 3]; 4];
        for c in 0..3 {
            let e = add(e0[c], gq[c]);
            let f = add(fc[c], mq[c]);
            let sum = add(add(add(ma[c], cv[c]), kq[c]), scale(e, self.domega));
            out[0][c] = sub(sub(add(sum, scale(gv[c], self.w2)), scale(f, self.o2)), fm[c]);
            out[1][c] = mq[c];
            out[2][c] = e;
            out[3][c] = f;
        }
        // node i0 + k, DOF c is row 3 + 3(i0 + k) + c
        let base = 3 + 3 * i0;
        let dsts = [&mut *self.r, &mut *self.mq, &mut *self.e_gu, &mut *self.fc_mq];
        for (dst, o) in dsts.into_iter().zip(&out) {
            if lanes == LANES {
                let d: &mut [f64; 3 * LANES] = (&mut dst[base..base + 3 * LANES]).try_into().expect("a chunk");
                for k in 0..LANES {
                    for c in 0..3 {
                        d[3 * k + c] = o[c][k];
                    }
                }
            } else {
                for k in 0..lanes {
                    for c in 0..3 {
                        dst[base + 3 * k + c] = o[c][k];
                    }
                }
            }
        }
    }
}

/// The gathered vectors of [`SpeedModel::residual_into`] and the product of
/// [`SpeedModel::powers_with`].
#[derive(Clone, Debug, Default)]
struct RingWork {
    q: RingVec,
    v: RingVec,
    a: RingVec,
    cv: RingOut,
}

/// Work vectors of the speed model's residual and energy functions, kept by the caller so that
/// a time step allocates nothing ([`SpeedModel::residual_into`]); their contents never
/// outlive a call.
#[derive(Clone, Debug, Default)]
pub struct SpeedWork {
    mq: DVector<f64>,
    e_gu: DVector<f64>,
    fc_mq: DVector<f64>,
    t0: DVector<f64>,
    t1: DVector<f64>,
    t3: DVector<f64>,
    ring: Box<RingWork>,
}

impl SpeedWork {
    /// Size every vector to n (allocates only when the size changes).
    fn size(&mut self, n: usize) {
        for v in [
            &mut self.mq,
            &mut self.e_gu,
            &mut self.fc_mq,
            &mut self.t0,
            &mut self.t1,
            &mut self.t3,
        ] {
            if v.len() != n {
                *v = DVector::zeros(n);
            }
        }
    }
}

/// Zero row and column of the rotor slot.
fn strip_slot(mut a: RingArrow<f64>) -> RingArrow<f64> {
    for k in 0..3 {
        a.hh[(SLOT, k)] = 0.0;
        a.hh[(k, SLOT)] = 0.0;
    }
    for i in 0..a.nr {
        for k in 0..3 {
            a.hr[i][(SLOT, k)] = 0.0;
            a.rh[i][(k, SLOT)] = 0.0;
        }
    }
    a
}

/// The rigid rotation of rim and poles relative to the hub: v = R, ψ = 1 at every node.
pub fn rigid_rotation(p: &RimParams) -> DVector<f64> {
    let mut r = DVector::zeros(3 + 3 * p.ring_nodes());
    for i in 0..p.ring_nodes() {
        r[dof::v(i)] = p.rim_radius;
        r[dof::psi(i)] = 1.0;
    }
    r
}

impl SpeedModel {
    /// Build at excitation e; the geometric terms are split at the reference speed Ω_ref > 0.
    pub fn new(model: &RimModel, excitation: f64, omega_ref: f64) -> Result<Self, RimError> {
        let p = &model.p;
        let e2 = excitation * excitation;
        let m = strip_slot(model.mass());
        let r = rigid_rotation(p);
        let mut e0 = m.mul(&r);
        let mut j0 = p.hub_j + r.dot(&e0);
        let mut f_c = model.f_cent.clone();
        if !p.unbalance_on_pole {
            let me = p.unbalance_mass * p.unbalance_radius;
            let (s, c) = p.unbalance_angle.sin_cos();
            f_c[dof::XI] += me * c;
            f_c[dof::ETA] += me * s;
            e0[dof::XI] -= me * s;
            e0[dof::ETA] += me * c;
            j0 += me * p.unbalance_radius;
        }
        let kg0 = model.geometric_stiffness(0.0, excitation)?;
        let kg_ref = model.geometric_stiffness(omega_ref, excitation)?;
        let kg2 = RingArrow::combination(&[
            (1.0 / (omega_ref * omega_ref), &kg_ref),
            (-1.0 / (omega_ref * omega_ref), &kg0),
        ]);
        let m_cent = strip_slot(RingArrow::combination(&[(1.0, &model.m_trans), (-1.0, &kg2)]));
        // radial magnetic law only (the tangential one is the torque law below)
        let mut radial = p.clone();
        radial.mag_k_tangential = 0.0;
        radial.mag_c_tangential = 0.0;
        let mut k_mag = RingArrow::zeros(model.nr);
        let mut c_unused = RingArrow::zeros(model.nr);
        magnetic::add_stiffness_damping(&radial, &mut k_mag, &mut c_unused);
        let k_mag = strip_slot(k_mag);
        let mut k = strip_slot(RingArrow::combination(&[
            (1.0, &model.k_rim),
            (1.0, &model.k_plates),
            (e2, &k_mag),
            (1.0, &kg0),
        ]));
        k.add(dof::XI, dof::XI, p.bearing_k);
        k.add(dof::ETA, dof::ETA, p.bearing_k);
        let c_struct = strip_slot(RingArrow::combination(&[
            (p.structural_damping, &model.k_rim),
            (p.structural_damping, &model.k_plates),
        ]));
        let rp = p.pole_face_radius;
        let pole_law = SyncTorque {
            k_s: e2 * p.mag_k_tangential * rp * rp,
            damping: e2 * p.mag_c_tangential * rp * rp,
            pole_pairs: p.pole_count as f64 / 2.0,
            law: p.torque_law,
        };
        let poles = (0..p.pole_count)
            .map(|j| {
                let (_, et) = polar_basis(magnetic::pole_angle(p, j));
                PoleGeom {
                    node: p.pole_node(j),
                    et: [et[0], et[1]],
                }
            })
            .collect();
        let harmonics1 = magnetic::periodic_forces(p);
        let harmonics = harmonics1
            .iter()
            .map(|(s, f)| (*s, f * Complex64::new(e2, 0.0)))
            .collect();
        let f_mag1 = magnetic::constant_force(p);
        let packed = Packed {
            m: PackedRing::new(&m),
            gyro: PackedRing::new(&model.gyro),
            m_cent: PackedRing::new(&m_cent),
            k: PackedRing::new(&k),
            c_struct: PackedRing::new(&c_struct),
            k_mag1: SparseRing::new(&k_mag),
            node_loads: {
                let (e, f, m) = (
                    chunked_nodes(e0.as_slice(), model.nr),
                    chunked_nodes(f_c.as_slice(), model.nr),
                    chunked_nodes((&f_mag1 * e2).as_slice(), model.nr),
                );
                (0..e.len()).map(|j| [e[j], f[j], m[j]]).collect()
            },
        };
        Ok(SpeedModel {
            nr: model.nr,
            excitation,
            omega_ref,
            m,
            gyro: model.gyro.clone(),
            m_cent,
            k,
            c_struct,
            bearing_c: p.bearing_c,
            e0,
            f_c,
            j0,
            f_mag: &f_mag1 * e2,
            harmonics,
            pole_law,
            face_radius: rp,
            face_offset: magnetic::face_offset(p),
            poles,
            k_mag1: k_mag,
            f_mag1,
            harmonics1,
            packed,
        })
    }

    pub fn ndof(&self) -> usize {
        3 + 3 * self.nr
    }

    /// The synchronising torque law of the whole machine (K_s = n e² k_mt R_p², D = n e² c_mt R_p²).
    pub fn machine_law(&self) -> SyncTorque {
        let n = self.poles.len() as f64;
        SyncTorque {
            k_s: n * self.pole_law.k_s,
            damping: n * self.pole_law.damping,
            ..self.pole_law
        }
    }

    /// Polar moment of inertia of the deformed rotor, J(u) = J₀ + 2 f_cᵀu + uᵀM̃u.
    pub fn inertia(&self, q: &DVector<f64>) -> f64 {
        let mut u = q.clone();
        u[SLOT] = 0.0;
        self.j0 + 2.0 * self.f_c.dot(&u) + u.dot(&self.m_cent.mul(&u))
    }

    /// Total polar moment of inertia of the undeformed rotor, J₀.
    pub fn polar_inertia(&self) -> f64 {
        self.j0
    }

    /// Whether the poles carry a tangential force under the drive `d`.
    pub fn has_tangential(&self, d: &Drive) -> bool {
        d.breaker && (d.electrical.is_some() || self.pole_law.k_s != 0.0 || self.pole_law.damping != 0.0)
    }

    /// w̄ = (1/n) Σ w_j: the mean pole-face lead relative to the hub [m] for the vector x.
    pub fn mean_face(&self, x: &DVector<f64>) -> f64 {
        self.poles.iter().map(|g| self.face(x.as_slice(), g)).sum::<f64>() / self.poles.len() as f64
    }

    /// Number of poles.
    pub fn pole_count(&self) -> usize {
        self.poles.len()
    }

    /// w_j = v_j + d_f ψ_j of pole j for the vector x (displacement or velocity).
    #[inline]
    fn face(&self, x: &[f64], g: &PoleGeom) -> f64 {
        x[dof::v(g.node)] + self.face_offset * x[dof::psi(g.node)]
    }

    fn pole_forces(&self, q: &DVector<f64>, v: &DVector<f64>, d: &Drive) -> Vec<PoleForce> {
        let law = self.pole_force_law(q, d);
        self.poles
            .iter()
            .map(|g| self.pole_force(q.as_slice(), v.as_slice(), g, &law))
            .collect()
    }

    /// What the tangential force of every pole needs at (q, d): `None` with no tangential
    /// force, else ψ wrapped to one pole pitch (`paper_b`) and the drive.
    fn pole_force_law(&self, q: &DVector<f64>, d: &Drive) -> Option<(f64, Drive)> {
        self.has_tangential(d)
            .then(|| (wrap_lead(q[SLOT], self.pole_law.pole_pairs), *d))
    }

    /// The tangential force on pole g ([`SpeedModel::pole_force_law`] of the point in `law`).
    #[inline]
    fn pole_force(&self, q: &[f64], v: &[f64], g: &PoleGeom, law: &Option<(f64, Drive)>) -> PoleForce {
        let Some((psi, d)) = law else {
            return PoleForce::default();
        };
        let rp = self.face_radius;
        if let Some(e) = d.electrical {
            let n = self.poles.len() as f64;
            return PoleForce {
                f: -(e.torque / n + e.stiffness / rp * (self.face(q, g) - e.w_mean)) / rp,
                stiffness: e.stiffness / (rp * rp),
            };
        }
        let delta = psi + self.face(q, g) / rp;
        let slip = v[SLOT] + self.face(v, g) / rp;
        PoleForce {
            f: -self.pole_law.torque(delta, slip) / rp,
            stiffness: self.pole_law.stiffness(delta) / (rp * rp),
        }
    }

    /// `each(g, F_t,g)` for every pole g in order, F_t,g the force of
    /// [`SpeedModel::pole_force`]: the salient-pole model's case decided once for all poles.
    #[inline(always)]
    fn each_pole_force(&self, q: &[f64], v: &[f64], law: &Option<(f64, Drive)>, mut each: impl FnMut(&PoleGeom, f64)) {
        match law {
            Some((
                _,
                Drive {
                    electrical: Some(e), ..
                },
            )) => {
                let (rp, n) = (self.face_radius, self.poles.len() as f64);
                for g in &self.poles {
                    each(
                        g,
                        -(e.torque / n + e.stiffness / rp * (self.face(q, g) - e.w_mean)) / rp,
                    );
                }
            }
            _ => {
                for g in &self.poles {
                    each(g, self.pole_force(q, v, g, law).f);
                }
            }
        }
    }

    /// Tangential magnetic force F_t,j on every pole [N] (zero with the breaker open).
    pub fn tangential_forces(&self, q: &DVector<f64>, v: &DVector<f64>, d: &Drive) -> Vec<f64> {
        self.pole_forces(q, v, d).iter().map(|f| f.f).collect()
    }

    /// Electrical torque T_el = −R_p Σ F_t,j (braking the rotor when positive).
    pub fn electrical_torque(&self, q: &DVector<f64>, v: &DVector<f64>, d: &Drive) -> f64 {
        -self.face_radius * self.pole_forces(q, v, d).iter().map(|f| f.f).sum::<f64>()
    }

    /// Mean electrical load angle p·(1/n)Σδ_j [rad], ψ reduced to one pole pitch.
    pub fn load_angle(&self, q: &DVector<f64>) -> f64 {
        let pp = self.pole_law.pole_pairs;
        let mean = self.poles.iter().map(|g| self.face(q.as_slice(), g)).sum::<f64>() / self.poles.len() as f64;
        pp * (wrap_lead(q[SLOT], pp) + mean / self.face_radius)
    }

    /// F_s(Θ) and ∂F_s/∂Θ.
    pub fn shape_force(&self, theta: f64) -> (DVector<f64>, DVector<f64>) {
        let n = self.ndof();
        let (mut f, mut df) = (DVector::zeros(n), DVector::zeros(n));
        self.shape_force_into(theta, &mut f, &mut df);
        (f, df)
    }

    /// Residual of the equations of motion at (q, v, a), hub angle Θ (module doc); zero on the
    /// trajectory. `shapes = false` leaves out F_s (static operating point).
    pub fn residual(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        a: &DVector<f64>,
        theta: f64,
        d: &Drive,
        shapes: bool,
    ) -> DVector<f64> {
        let mut r = DVector::zeros(self.ndof());
        self.residual_into(q, v, a, theta, d, shapes, r.as_mut_slice(), &mut SpeedWork::default());
        r
    }

    /// [`SpeedModel::residual`] into `r` (of length [`SpeedModel::ndof`]) with the work
    /// vectors `w`: no allocation once `w` is sized.
    #[allow(clippy::too_many_arguments)]
    pub fn residual_into(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        a: &DVector<f64>,
        theta: f64,
        d: &Drive,
        shapes: bool,
        r: &mut [f64],
        w: &mut SpeedWork,
    ) {
        let n = self.ndof();
        assert_eq!(r.len(), n, "SpeedModel::residual_into: length");
        w.size(n);
        let omega = d.omega_s + v[SLOT];
        let domega = a[SLOT];
        let SpeedWork {
            mq,
            e_gu,
            fc_mq,
            t0,
            t1,
            t3,
            ring,
            ..
        } = w;
        let pk = &self.packed;
        let nr = self.nr;
        ring.q.gather(q.as_slice(), nr);
        ring.v.gather(v.as_slice(), nr);
        ring.a.gather(a.as_slice(), nr);
        let (w2, o2) = (2.0 * omega, omega * omega);
        let (rq, rv, ra) = (&ring.q, &ring.v, &ring.a);
        // R = M a + C v + K q + Ω̇(e₀ + G q) + 2Ω G v − Ω²(f_c + M̃ q) − F_m: the six products
        // in one pass over the ring, the node rows assembled as their chunk is done
        // ([`RowSink`]), then the hub rows
        let prods = [
            (&pk.m, ra),
            (&pk.c_struct, rv),
            (&pk.k, rq),
            (&pk.gyro, rq),
            (&pk.gyro, rv),
            (&pk.m_cent, rq),
        ];
        let mut sink = RowSink {
            r: &mut *r,
            mq: &mut mq.as_mut_slice()[..n],
            e_gu: &mut e_gu.as_mut_slice()[..n],
            fc_mq: &mut fc_mq.as_mut_slice()[..n],
            consts: &pk.node_loads,
            domega,
            w2,
            o2,
        };
        let hub = mul_fused(prods, &mut sink);
        for h in 0..3 {
            let [ma, cv, kq, gq, gv, mqi] = std::array::from_fn(|p| hub[p][h]);
            mq[h] = mqi;
            e_gu[h] = self.e0[h] + gq;
            fc_mq[h] = self.f_c[h] + mqi;
            r[h] = ma + cv + kq + e_gu[h] * domega + gv * w2 - fc_mq[h] * o2 - self.f_mag[h];
        }
        let c = self.bearing_c;
        let (x, y, xd, yd) = (q[dof::XI], q[dof::ETA], v[dof::XI], v[dof::ETA]);
        r[dof::XI] += c * (xd - omega * y);
        r[dof::ETA] += c * (yd + omega * x);
        // moment of the bearing damping force about the bearing centre: (S h)ᵀ F
        let tau_b = -c * (x * yd - y * xd + omega * (x * x + y * y));
        let mut tau = d.t_hyd + tau_b;
        if shapes && !self.harmonics.is_empty() {
            self.shape_force_into(theta, t0, t3);
            for i in 0..n {
                r[i] -= t0[i];
            }
            tau += t3.dot(q);
        }
        let rp = self.face_radius;
        let law = self.pole_force_law(q, d);
        let df = self.face_offset;
        self.each_pole_force(q.as_slice(), v.as_slice(), &law, |g, f| {
            r[dof::v(g.node)] -= f;
            r[dof::psi(g.node)] -= df * f;
            r[dof::XI] -= f * g.et[0];
            r[dof::ETA] -= f * g.et[1];
            tau += rp * f;
        });
        let j = self.j0 + 2.0 * self.f_c.dot(q) + q.dot(mq);
        r[SLOT] = j * domega + e_gu.dot(a) + 2.0 * omega * fc_mq.dot(v) - tau;
        if let Some(ds) = self.pull_change(d) {
            self.pull_gradient_into(q, theta, shapes, t1, t0, t3);
            for i in 0..n {
                r[i] += ds * t1[i];
            }
        }
    }

    /// F_s(Θ) into `f` and ∂F_s/∂Θ into `df` (both of length [`SpeedModel::ndof`]).
    fn shape_force_into(&self, theta: f64, f: &mut DVector<f64>, df: &mut DVector<f64>) {
        f.fill(0.0);
        df.fill(0.0);
        for (s, fh) in &self.harmonics {
            let e = Complex64::from_polar(1.0, *s as f64 * theta);
            let ie = e * Complex64::new(0.0, *s as f64);
            for i in 0..f.len() {
                f[i] += (fh[i] * e).re;
                df[i] += (fh[i] * ie).re;
            }
        }
    }

    /// s − e² when the drive's pull differs from the model's own (exactly: `None` leaves the
    /// residual bit for bit that of the model's excitation).
    pub fn pull_change(&self, d: &Drive) -> Option<f64> {
        let e2 = self.excitation * self.excitation;
        d.pull.map(|p| p.s - e2).filter(|ds| *ds != 0.0)
    }

    /// ∂R/∂s of the radial magnetic law at (q, Θ): K_m,1 q − F_m,1 − F_s,1(Θ), with the
    /// shape loads' moment −F_s,1′(Θ)ᵀq in the rotor row (`shapes = false`: without F_s).
    pub fn pull_gradient(&self, q: &DVector<f64>, theta: f64, shapes: bool) -> DVector<f64> {
        let n = self.ndof();
        let (mut g, mut fs, mut dfs) = (DVector::zeros(n), DVector::zeros(n), DVector::zeros(n));
        self.pull_gradient_into(q, theta, shapes, &mut g, &mut fs, &mut dfs);
        g
    }

    /// [`SpeedModel::pull_gradient`] into `g`, with `fs` and `dfs` as work (all of length
    /// [`SpeedModel::ndof`]).
    pub fn pull_gradient_into(
        &self,
        q: &DVector<f64>,
        theta: f64,
        shapes: bool,
        g: &mut DVector<f64>,
        fs: &mut DVector<f64>,
        dfs: &mut DVector<f64>,
    ) {
        let n = self.ndof();
        self.k_mag1.mul_into(q.as_slice(), g.as_mut_slice());
        for i in 0..n {
            g[i] -= self.f_mag1[i];
        }
        if shapes && !self.harmonics1.is_empty() {
            fs.fill(0.0);
            dfs.fill(0.0);
            for (s, fh) in &self.harmonics1 {
                let e = Complex64::from_polar(1.0, *s as f64 * theta);
                let ie = e * Complex64::new(0.0, *s as f64);
                for i in 0..n {
                    fs[i] += (fh[i] * e).re;
                    dfs[i] += (fh[i] * ie).re;
                }
            }
            for i in 0..n {
                g[i] -= fs[i];
            }
            g[SLOT] -= dfs.dot(q);
        }
    }

    /// The radial magnetic law's potential at excitation 1, V₁ = ½uᵀK_m,1u − F_m,1ᵀu −
    /// F_s,1(Θ)ᵀu (its change with the pull factor is the field's work on the rotor).
    pub fn pull_potential(&self, q: &DVector<f64>, theta: f64) -> f64 {
        self.pull_potential_with(q, theta, &mut SpeedWork::default())
    }

    /// [`SpeedModel::pull_potential`] with the work vectors `w` (no allocation once sized).
    pub fn pull_potential_with(&self, q: &DVector<f64>, theta: f64, w: &mut SpeedWork) -> f64 {
        w.size(self.ndof());
        let u = &mut w.t0;
        u.copy_from(q);
        u[SLOT] = 0.0;
        let mut fs = 0.0;
        for (s, fh) in &self.harmonics1 {
            let e = Complex64::from_polar(1.0, *s as f64 * theta);
            fs += (0..u.len()).map(|i| (fh[i] * e).re * u[i]).sum::<f64>();
        }
        0.5 * self.packed.k_mag1.quadratic_form(u.as_slice()) - self.f_mag1.dot(u) - fs
    }

    /// Add coef·(row pattern)(column pattern)ᵀ of pole g: rows v_j, ψ_j, hub ê_θ, slot R_p;
    /// columns v_j, ψ_j, slot R_p (the face lead R_p ψ + w_j).
    fn add_pole_block(&self, mat: &mut RingArrow<f64>, g: &PoleGeom, coef: f64) {
        let (df, rp) = (self.face_offset, self.face_radius);
        let rows = [
            (dof::v(g.node), 1.0),
            (dof::psi(g.node), df),
            (dof::XI, g.et[0]),
            (dof::ETA, g.et[1]),
            (SLOT, rp),
        ];
        let cols = [(dof::v(g.node), 1.0), (dof::psi(g.node), df), (SLOT, rp)];
        for (i, a) in rows {
            for (j, b) in cols {
                mat.add(i, j, coef * a * b);
            }
        }
    }

    /// Add coef·(row pattern of pole g) in column `col`: rows v_j, ψ_j, hub ê_θ, slot R_p.
    fn add_pole_column(&self, mat: &mut RingArrow<f64>, g: &PoleGeom, col: usize, coef: f64) {
        let (df, rp) = (self.face_offset, self.face_radius);
        let rows = [
            (dof::v(g.node), 1.0),
            (dof::psi(g.node), df),
            (dof::XI, g.et[0]),
            (dof::ETA, g.et[1]),
            (SLOT, rp),
        ];
        for (i, a) in rows {
            mat.add(i, col, coef * a);
        }
    }

    /// ∂R/∂T_el at fixed pole deviations: every pole's rows (v_j, ψ_j, hub ê_θ) 1/(nR_p)
    /// times their pattern, the rotor row 1 (the electrical states' columns are this times
    /// ∂T_el/∂x).
    pub fn torque_pattern(&self) -> DVector<f64> {
        let n = self.poles.len() as f64;
        let mut t = DVector::zeros(self.ndof());
        let (df, rp) = (self.face_offset, self.face_radius);
        for g in &self.poles {
            t[dof::v(g.node)] += 1.0 / (n * rp);
            t[dof::psi(g.node)] += df / (n * rp);
            t[dof::XI] += g.et[0] / (n * rp);
            t[dof::ETA] += g.et[1] / (n * rp);
        }
        t[SLOT] += 1.0;
        t
    }

    /// The face pattern: 1 at v_j and d_f at ψ_j of every pole (w̄ = patternᵀx/n).
    pub fn face_pattern(&self) -> DVector<f64> {
        let mut f = DVector::zeros(self.ndof());
        for g in &self.poles {
            f[dof::v(g.node)] += 1.0;
            f[dof::psi(g.node)] += self.face_offset;
        }
        f
    }

    /// Tangent matrices (M, C, K) of the residual in (a, v, q) at the state (q, v, a): exact
    /// mass, the dominant velocity and displacement terms (the second-order terms in u̇ and ü
    /// of the rotor row are left out: the Newton iteration on the exact residual absorbs them).
    pub fn tangent(&self, q: &DVector<f64>, v: &DVector<f64>, a: &DVector<f64>, d: &Drive) -> [RingArrow<f64>; 3] {
        let n = self.ndof();
        let omega = d.omega_s + v[SLOT];
        let gu = self.gyro.mul(q);
        let mq = self.m_cent.mul(q);
        let mut mm = self.m.clone();
        let mut cc = RingArrow::combination(&[(2.0 * omega, &self.gyro), (1.0, &self.c_struct)]);
        let mut kk = RingArrow::combination(&[(1.0, &self.k), (-omega * omega, &self.m_cent), (a[SLOT], &self.gyro)]);
        for i in (0..n).filter(|&i| i != SLOT) {
            let e = self.e0[i] + gu[i];
            if e != 0.0 {
                mm.add(i, SLOT, e);
                mm.add(SLOT, i, e);
            }
            let f = self.f_c[i] + mq[i];
            if f != 0.0 {
                cc.add(i, SLOT, -2.0 * omega * f);
                cc.add(SLOT, i, 2.0 * omega * f);
                kk.add(SLOT, i, 2.0 * a[SLOT] * f);
            }
        }
        mm.add(SLOT, SLOT, self.j0 + 2.0 * self.f_c.dot(q) + q.dot(&mq));
        let c = self.bearing_c;
        let (x, y) = (q[dof::XI], q[dof::ETA]);
        cc.add(dof::XI, dof::XI, c);
        cc.add(dof::ETA, dof::ETA, c);
        cc.add(dof::XI, SLOT, -c * y);
        cc.add(dof::ETA, SLOT, c * x);
        cc.add(SLOT, dof::XI, -c * y);
        cc.add(SLOT, dof::ETA, c * x);
        cc.add(SLOT, SLOT, c * (x * x + y * y));
        kk.add(dof::XI, dof::ETA, -c * omega);
        kk.add(dof::ETA, dof::XI, c * omega);
        if self.has_tangential(d) {
            let damper = self.pole_law.damping / (self.face_radius * self.face_radius);
            for (g, pf) in self.poles.iter().zip(self.pole_forces(q, v, d)) {
                self.add_pole_block(&mut kk, g, pf.stiffness);
                match d.electrical {
                    // T_el(Ω): the slip column of every pole's rows
                    Some(e) => self.add_pole_column(&mut cc, g, SLOT, e.damping / self.face_radius),
                    None => self.add_pole_block(&mut cc, g, damper),
                }
            }
        }
        if let Some(pl) = d.pull {
            // K_m,1 (s − e²) and the pull's slope on the lead: (∂R/∂s)(∂s/∂ψ) in the slot column
            if let Some(ds) = self.pull_change(d) {
                kk.axpy(ds, &self.k_mag1);
            }
            if pl.d_psi != 0.0 {
                let g = self.pull_gradient(q, 0.0, false);
                for i in 0..n {
                    if g[i] != 0.0 {
                        kk.add(i, SLOT, g[i] * pl.d_psi);
                    }
                }
            }
        }
        [mm, cc, kk]
    }

    /// Kinetic energy T (stator frame).
    pub fn kinetic_energy(&self, q: &DVector<f64>, v: &DVector<f64>, omega_s: f64) -> f64 {
        let omega = omega_s + v[SLOT];
        let mut u_dot = v.clone();
        u_dot[SLOT] = 0.0;
        let j = self.j0 + 2.0 * self.f_c.dot(q) + q.dot(&self.m_cent.mul(q));
        0.5 * u_dot.dot(&self.m.mul(&u_dot))
            + omega * u_dot.dot(&(&self.e0 + self.gyro.mul(q)))
            + 0.5 * omega * omega * j
    }

    /// Potential energy V at hub angle Θ (zero at u = 0).
    pub fn potential_energy(&self, q: &DVector<f64>, theta: f64) -> f64 {
        let mut u = q.clone();
        u[SLOT] = 0.0;
        let fs = if self.harmonics.is_empty() {
            0.0
        } else {
            self.shape_force(theta).0.dot(&u)
        };
        0.5 * u.dot(&self.k.mul(&u)) - self.f_mag.dot(&u) - fs
    }

    /// Angular momentum about the bearing centre, H = ∂T/∂Ω = J(u)Ω + (e₀ + Gu)ᵀu̇.
    pub fn angular_momentum(&self, q: &DVector<f64>, v: &DVector<f64>, omega_s: f64) -> f64 {
        let omega = omega_s + v[SLOT];
        let mut u_dot = v.clone();
        u_dot[SLOT] = 0.0;
        let j = self.j0 + 2.0 * self.f_c.dot(q) + q.dot(&self.m_cent.mul(q));
        j * omega + u_dot.dot(&(&self.e0 + self.gyro.mul(q)))
    }

    /// The powers of the energy balance at (q, v).
    pub fn powers(&self, q: &DVector<f64>, v: &DVector<f64>, d: &Drive) -> Powers {
        self.powers_with(q, v, d, &mut SpeedWork::default())
    }

    /// [`SpeedModel::powers`] with the work vectors `w` (no allocation once sized).
    pub fn powers_with(&self, q: &DVector<f64>, v: &DVector<f64>, d: &Drive, w: &mut SpeedWork) -> Powers {
        w.size(self.ndof());
        let omega = d.omega_s + v[SLOT];
        let u_dot = &mut w.t0;
        u_dot.copy_from(v);
        u_dot[SLOT] = 0.0;
        let (x, y) = (q[dof::XI], q[dof::ETA]);
        let (ax, ay) = (v[dof::XI] - omega * y, v[dof::ETA] + omega * x);
        let ring = &mut *w.ring;
        ring.v.gather(u_dot.as_slice(), self.nr);
        self.packed.c_struct.mul_vec(&ring.v, &mut ring.cv);
        let dissipated = ring.v.dot(&ring.cv) + self.bearing_c * (ax * ax + ay * ay);
        let law = self.pole_force_law(q, d);
        let (mut sum_f, mut deformation) = (-0.0, -0.0);
        let (vs, hub) = (v.as_slice(), [v[dof::XI], v[dof::ETA]]);
        self.each_pole_force(q.as_slice(), vs, &law, |g, f| {
            sum_f += f;
            deformation += f * (self.face(vs, g) + g.et[0] * hub[0] + g.et[1] * hub[1]);
        });
        let t_el = -self.face_radius * sum_f;
        Powers {
            hydraulic: d.t_hyd * omega,
            electrical: t_el * omega,
            deformation,
            dissipated,
        }
    }

    /// Effective matrix cm·M + cc·C + ck·K of the tangent at (q, v, a).
    pub fn effective(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        a: &DVector<f64>,
        d: &Drive,
        coef: [f64; 3],
    ) -> RingArrow<f64> {
        let [m, c, k] = self.tangent(q, v, a, d);
        RingArrow::combination(&[(coef[0], &m), (coef[1], &c), (coef[2], &k)])
    }

    /// The acceleration consistent with (q, v): M(q) a = −R(q, v, 0) (R is linear in a).
    pub fn acceleration(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        theta: f64,
        d: &Drive,
    ) -> Result<DVector<f64>, SingularError> {
        let zero = DVector::zeros(self.ndof());
        let r = self.residual(q, v, &zero, theta, d, true);
        let m = self.effective(q, v, &zero, d, [1.0, 0.0, 0.0]);
        Ok(-BorderedLu::new(&m)?.solve(&r))
    }

    /// Whether the breaker is closed on a synchronising (tangential-stiffness) torque.
    pub fn synchronising(&self, d: &Drive) -> bool {
        d.breaker && self.pole_law.k_s != 0.0
    }

    /// Synchronous operating point (Ω = ω_s): u at equilibrium and the lead ψ at which
    /// T_el = T_hyd, by Newton on the static residual with its exact tangent (one step for the
    /// linear law). Shape loads are left out (they give the periodic part).
    pub fn synchronous_point(&self, d: &Drive) -> Result<DVector<f64>, OperatingPointError> {
        if !self.synchronising(d) {
            return Err(OperatingPointError::NoSynchronisingTorque(d.t_hyd));
        }
        let law = self.machine_law();
        if d.t_hyd.abs() >= law.pull_out() {
            return Err(OperatingPointError::BeyondPullOut {
                t_hyd: d.t_hyd,
                pull_out: law.pull_out(),
            });
        }
        let n = self.ndof();
        let mut q = DVector::zeros(n);
        q[SLOT] = law.lead_for_torque(d.t_hyd).expect("below pull-out");
        let zero = DVector::zeros(n);
        self.newton_static(q, &zero, &zero, d, &[])
    }

    /// Quasi-static state at speed Ω without synchronising torque: the rotor accelerates at
    /// Ω̇ = (T_hyd + bearing moment)/J(u) and u is at equilibrium under the centrifugal, magnetic
    /// and Euler loads at Ω (ψ = 0: the lead is arbitrary). Returns (q, v, a) with only the
    /// rotor slot of v and a set.
    pub fn accelerating_point(&self, d: &Drive, omega: f64) -> Result<[DVector<f64>; 3], OperatingPointError> {
        let n = self.ndof();
        let mut v = DVector::zeros(n);
        v[SLOT] = omega - d.omega_s;
        let mut a = DVector::zeros(n);
        let mut q = DVector::zeros(n);
        for _ in 0..3 {
            a[SLOT] = 0.0;
            // at a = 0 the rotor row of the residual is −(torque) + O(u̇) terms
            let r0 = self.residual(&q, &v, &a, 0.0, d, false)[SLOT];
            a[SLOT] = -r0 / (self.j0 + 2.0 * self.f_c.dot(&q) + q.dot(&self.m_cent.mul(&q)));
            q = self.newton_static(q, &v, &a, d, &[SLOT])?;
        }
        Ok([q, v, a])
    }

    fn newton_static(
        &self,
        mut q: DVector<f64>,
        v: &DVector<f64>,
        a: &DVector<f64>,
        d: &Drive,
        pins: &[usize],
    ) -> Result<DVector<f64>, OperatingPointError> {
        let omega = d.omega_s + v[SLOT];
        let scale = self.f_c.norm() * omega * omega + self.f_mag.norm() + d.t_hyd.abs() + 1.0;
        let mut last = f64::INFINITY;
        for it in 0..30 {
            let mut r = self.residual(&q, v, a, 0.0, d, false);
            for &i in pins {
                r[i] = 0.0;
            }
            let k = self.effective(&q, v, a, d, [0.0, 0.0, 1.0]);
            let dx = BorderedLu::with_pins(&k, pins)?.solve(&r);
            q -= &dx;
            let size = dx.norm();
            // the round-off floor: with the exact tangent the corrections contract at least
            // quadratically until the residual is round-off, whose floor grows with the DOFs
            // and the stiffness of the ring (≈ 1e-13 of the loads at 260 poles of one element
            // each); a correction that shrank by less than half and is already a round-off
            // fraction of the state is that floor ([`limits::NEWTON_STAGNATION`])
            let stagnates = it > 0 && size > 0.5 * last && size <= limits::NEWTON_STAGNATION * q.norm();
            last = size;
            if r.norm() <= 1e-13 * scale || last <= 1e-15 * (q.norm() + 1e-12) || stagnates {
                return Ok(q);
            }
        }
        Err(OperatingPointError::NotConverged(last))
    }

    /// Periodic response to the shape loads about the state (q, v, a) at speed Ω:
    /// (K − (sΩ)²M + isΩC) Ûₛ = F̂ₛ with the tangent matrices, F̂ₛ including the rotor row's
    /// moment is F̂ₛᵀq. Returns (Ûₛ, sΩ).
    pub fn periodic_response(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        a: &DVector<f64>,
        d: &Drive,
    ) -> Result<Vec<(DVector<Complex64>, f64)>, SingularError> {
        self.periodic_response_with(q, v, a, d, None)
    }

    /// [`SpeedModel::periodic_response`] with (ΔK, ΔC) added to the tangent: the linearisation
    /// of state forces beyond this model (`sim::rim_nonlinear`).
    pub fn periodic_response_with(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        a: &DVector<f64>,
        d: &Drive,
        extra: Option<(&RingArrow<f64>, &RingArrow<f64>)>,
    ) -> Result<Vec<(DVector<Complex64>, f64)>, SingularError> {
        let omega = d.omega_s + v[SLOT];
        let [m, mut c, mut k] = self.tangent(q, v, a, d);
        if let Some((dk, dc)) = extra {
            k.axpy(1.0, dk);
            c.axpy(1.0, dc);
        }
        let cx = |x: f64| Complex64::new(x, 0.0);
        let mut out = Vec::new();
        for (s, fh) in &self.harmonics {
            let w = *s as f64 * omega;
            let mut mat = k.map(cx);
            mat.axpy(cx(-w * w), &m.map(cx));
            mat.axpy(Complex64::new(0.0, w), &c.map(cx));
            let mut f = fh.clone();
            let mut u = q.map(cx);
            u[SLOT] = cx(0.0);
            f[SLOT] += Complex64::new(0.0, *s as f64) * fh.dot(&u);
            out.push((BorderedLu::new(&mat)?.solve(&f), w));
        }
        Ok(out)
    }
}
