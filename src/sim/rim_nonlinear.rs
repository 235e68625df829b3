//! Nonlinear loads of the flexible-rim machine: tilting-pad guide bearings on the hub
//! (`bearing.model = 1`) and the Maxwell-stress pole pull (`magnetic.model = 1`), as state
//! forces of the variable-speed machine ([`crate::mechanics::rim::speed`], whose frame turns
//! with the hub: angle Θ, speed Ω = Θ̇ a state, rotor equation in DOF slot 2).
//!
//! # Split
//! The speed model keeps a linear bearing (k_B, c_B: `bearing.k`, `bearing.c`, or with tilting
//! pads their centre linearisation at the reference speed, [`centre_linearisation`]) and the
//! linear radial magnetic law. The state force R(q, q̇, Θ, Ω) is what the nonlinear laws add
//! beyond that:
//!
//! - bearings: the hub is the journal. On the hub axes h = (ξ, η); the journal displacement
//!   and velocity in the stator are e = R(Θ)h, ė = R(Θ)w, w = ḣ + ΩSh, the film forces
//!   F(e, ė, Ω) (Paper A's law, `bearing::force`, each bearing its own) act on the hub as
//!   Q = R(Θ)ᵀ ΣF, and R_B = Q + k_B h + c_B w removes the speed model's linear bearing.
//! - Maxwell: r_j = F_j(δ_j) − e²(k_mδ δ_j + F_pre) on (u_j, ξ, η) along c_j = e_{u_j} + ê_r,j
//!   ([`crate::mechanics::rim::maxwell`]).
//!
//! # On the speed model: the rotor row
//! Both forces also act on Θ, found by virtual work at fixed u:
//!
//! - bearing: δe = R(δh + δΘ S h), so a hub force Q has the generalised force (S h)ᵀQ = h × Q on
//!   Θ, its moment about the bearing centre. The speed model carries the linear bearing's,
//!   τ_b = −c_B (S h)ᵀw (the spring's is zero); the remainder adds (S h)ᵀR_B. The power on
//!   (h, Θ) is then R_B·ḣ + Ω(S h)ᵀR_B = R_B·w: with the speed model's part the film's whole
//!   power ΣF·ė.
//! - Maxwell: the remainder derives from the potential V_r(u, Θ) = Σ_j P_j(δ_j), P_j′ = r_j
//!   ([`RimNonlinear::maxwell_energy`]), δ_j = δ_j(Θ) − c_jᵀu; its generalised forces are
//!   r_j c_j on u and −Σ r_j ∂δ_j/∂Θ on Θ (∂δ_j/∂Θ = Δs′(θ_j + Θ) − ∂(R(−Θ)e_s)/∂Θ·ê_r,j, the
//!   stator shape and the static eccentricity; zero on a round, centred stator). This torque is
//!   kept, exactly: it is what makes E + V_r conserved, whereas the linear law's torque
//!   F_s′(Θ)ᵀu is first order in u because the linear law's potential has no other
//!   u-dependent Θ-dependence (its u-independent part, a cogging term of the pole-count
//!   harmonics, is left out of the equations and of V alike). Its mean over a revolution at a
//!   state steady on the hub axes vanishes (a derivative of a periodic function), so it does
//!   not change the operating point.
//!
//! # Energy
//! With V_r added to V and the film's power counted as dissipation (P_diss gains −R_B·w:
//! −ΣF·ė less the rate of the centre-spring energy ½k_B|h|², which V holds), the speed
//! model's balance dE/dt = (T_hyd − T_el)Ω + P_def − P_diss stays exact (tested on tilting pads
//! with and without the Maxwell law, second order in the step).
//!
//! # Tangent
//! −∂R/∂q and −∂R/∂q̇ ([`RimNonlinear::speed_force`]) enter the frozen Newton tangent of
//! `sim::rim` wherever it is factorised: hub block ∂R_B/∂h = Rᵀ(D_e R + D_v RΩS) + k_B I +
//! c_BΩS, ∂R_B/∂ḣ = RᵀD_vR + c_B I (D_e, D_v the law's exact ∂F/∂e, ∂F/∂ė); per pole the rank
//! one −s_j c_j c_jᵀ, s_j = dF_j/dδ − e²k_mδ; the rotor columns ∂/∂ψ = ∂/∂Θ
//! (∂R_B/∂Θ = −SQ + Rᵀ(D_e R S h + D_v R S w), s_j ∂δ_j/∂Θ c_j) and ∂/∂(Ω − ω_s) = ∂/∂Ω
//! (∂R_B/∂Ω = (RᵀD_vR + c_B I)S h + Rᵀ∂F/∂Ω, the last by a central difference of the law); the
//! rotor row's derivatives of (S h)ᵀR_B and −Σ r_j ∂δ_j/∂Θ. All fall into the ring-arrow
//! pattern (hub block, per pole the node diagonal and the hub and rotor borders), so the cost
//! per Newton iteration stays O(n).
//!
//! # One axial bearing position
//! The planar rim has one bearing position, the hub. Both parameter sets `bearing.upper.*` and
//! `bearing.lower.*` act there as two bearings in parallel sharing the hub's displacement (no
//! tilt in a planar model): each is reported in its own `bearing.upper.*` / `bearing.lower.*`
//! outputs, `bearing.Fx/Fy` is their sum. Two identical sets share the load equally.
//!
//! # Start-up (`init.steady_state`)
//! Newton about the speed model's linear start ([`SpeedModel::synchronous_point`], or
//! [`SpeedModel::accelerating_point`] without synchronising torque) on its static residual less
//! the state force averaged over the rotor angle (64 angles per revolution; exact for a
//! load-angle-independent bearing and for the Maxwell law on a round, centred stator), rotor
//! row included: synchronised, the lead ψ at which T_el = T_hyd + the mean bearing moment;
//! accelerating, ψ pinned and Ω̇ from the rotor row. The periodic loads (stator shapes, static
//! eccentricity) are added by the harmonic solution of the system linearised about that state
//! (the mean tangent added to K and C). What remains (the N-pad ripple of the film force, the
//! mixing of the periodic loads in the nonlinear laws) is left to the time integration as a
//! small start transient. The start is refused, with the reason, when no such state exists
//! within the bearings' coefficient map (the film cannot carry the load), when it is
//! statically unstable (the magnetic pull exceeds the bearings' and plates' restraint; the
//! film's stiffness scales with the speed, so a machine on pads at standstill with the field
//! on is), or when the Newton iteration of the Maxwell law does not converge.

use super::{Outputs, SimError};
use crate::bearing::force::{BearingState, JournalForce};
use crate::mechanics::rim::pole::polar_basis;
use crate::mechanics::rim::speed::{Drive, SpeedModel};
use crate::mechanics::rim::{dof, magnetic, RimModel, RimParams};
use crate::solver::bordered_banded::{BorderedLu, RingArrow};
use nalgebra::{DVector, Matrix2, Vector2};
use std::sync::Arc;

/// Rotor angles per revolution of the means of the state force (start-up).
pub const MEAN_ANGLES: usize = 64;

/// The steady start with the nonlinear laws ([`RimNonlinear::speed_start`]).
#[derive(Clone, Debug)]
pub struct SpeedStart {
    pub q: DVector<f64>,
    pub v: DVector<f64>,
    pub a: DVector<f64>,
    /// −∂R̄/∂q and −∂R̄/∂q̇ of the mean state force (added to the tangent K and C of the
    /// periodic response).
    pub k_extra: RingArrow<f64>,
    pub c_extra: RingArrow<f64>,
}

/// Tangent of the state force.
#[derive(Clone, Debug, Default)]
pub struct Tangent {
    /// ∂R/∂h and ∂R/∂ḣ on the hub rows and columns (ξ, η).
    pub hub_q: Matrix2<f64>,
    pub hub_v: Matrix2<f64>,
    /// Per pole j: s_j with ∂R/∂q = −Σ s_j c_j c_jᵀ, c_j = e_{u_j} + ê_r,j on (ξ, η).
    pub poles: Vec<(usize, f64)>,
}

/// The nonlinear laws of one rim machine.
#[derive(Clone)]
pub struct RimNonlinear {
    /// Bearings acting on the hub journal (upper, lower); empty: the linear bearing.
    pub bearings: Vec<Arc<dyn JournalForce>>,
}

fn rot(theta: f64) -> Matrix2<f64> {
    let (s, c) = theta.sin_cos();
    Matrix2::new(c, -s, s, c)
}

const S: Matrix2<f64> = Matrix2::new(0.0, -1.0, 1.0, 0.0);

/// Centre linearisation of the bearings at speed ω: (½ tr ΣK_T(0), ½ tr ΣC_T(0)) — the
/// isotropic part of the film's stiffness and damping at the centred journal (for N ≥ 3
/// symmetric pads the centre matrices are isotropic up to a skew part, which the state force
/// keeps).
pub fn centre_linearisation(bearings: &[Arc<dyn JournalForce>], omega: f64) -> (f64, f64) {
    let (mut k, mut c) = (0.0, 0.0);
    for b in bearings {
        let s = b.evaluate([0.0, 0.0], [0.0, 0.0], omega);
        k += 0.5 * s.k_fixed.trace();
        c += 0.5 * s.c_fixed.trace();
    }
    (k, c)
}

impl RimNonlinear {
    pub fn new(bearings: Vec<Arc<dyn JournalForce>>) -> Self {
        RimNonlinear { bearings }
    }

    /// Whether anything is nonlinear for this machine.
    pub fn active(&self, p: &RimParams) -> bool {
        !self.bearings.is_empty() || p.maxwell.is_some()
    }

    /// Fixed-frame journal state of every bearing for the rotating-frame hub state.
    pub fn bearing_states(&self, q: &[f64], v: &[f64], theta: f64, omega: f64) -> Vec<BearingState> {
        self.bearing_states_iter(q, v, theta, omega).collect()
    }

    /// [`RimNonlinear::bearing_states`] one bearing after the other, without a vector.
    fn bearing_states_iter<'a>(
        &'a self,
        q: &[f64],
        v: &[f64],
        theta: f64,
        omega: f64,
    ) -> impl Iterator<Item = BearingState> + 'a {
        let r = rot(theta);
        let h = Vector2::new(q[dof::XI], q[dof::ETA]);
        let hd = Vector2::new(v[dof::XI], v[dof::ETA]);
        let e = r * h;
        let ed = r * (hd + S * h * omega);
        self.bearings
            .iter()
            .map(move |b| b.evaluate([e[0], e[1]], [ed[0], ed[1]], omega))
    }

    /// ΣF of the films in the stator frame for the rotating-frame hub state: the sum of the
    /// forces of [`RimNonlinear::bearing_states`], to the bit, from
    /// [`JournalForce::evaluate_force`] (no tangent: a residual or a power needs none).
    fn film_force_sum(&self, q: &[f64], v: &[f64], theta: f64, omega: f64) -> Vector2<f64> {
        let r = rot(theta);
        let h = Vector2::new(q[dof::XI], q[dof::ETA]);
        let hd = Vector2::new(v[dof::XI], v[dof::ETA]);
        let e = r * h;
        let ed = r * (hd + S * h * omega);
        self.bearings.iter().fold(Vector2::zeros(), |acc, b| {
            let (f, _) = b.evaluate_force([e[0], e[1]], [ed[0], ed[1]], omega);
            acc + Vector2::new(f[0], f[1])
        })
    }

    /// Pad forces of bearing `i` for the rotating-frame hub state q at hub angle Θ, speed Ω
    /// (the journal displacement in the stator e = R(Θ)h; [`JournalForce::pad_forces`]).
    pub fn pad_forces(&self, i: usize, q: &DVector<f64>, theta: f64, omega: f64, out: &mut Vec<f64>) {
        out.clear();
        if let Some(b) = self.bearings.get(i) {
            let e = rot(theta) * Vector2::new(q[dof::XI], q[dof::ETA]);
            b.pad_forces([e[0], e[1]], omega, out);
        }
    }

    /// Largest eccentricity ratio with coefficient data over the bearings.
    pub fn eps_limit(&self) -> f64 {
        self.bearings.iter().map(|b| b.eps_max()).fold(f64::INFINITY, f64::min)
    }

    /// State force R(q, v, Θ) at speed Ω and excitation e, with its tangent when asked.
    #[allow(clippy::too_many_arguments)]
    pub fn residual(
        &self,
        p: &RimParams,
        q: &DVector<f64>,
        v: &DVector<f64>,
        theta: f64,
        omega: f64,
        excitation: f64,
        tangent: bool,
    ) -> Result<(DVector<f64>, Option<Tangent>), String> {
        let mut r = DVector::zeros(q.len());
        let mut t = Tangent::default();
        if !self.bearings.is_empty() {
            let rt = rot(theta);
            let h = Vector2::new(q[dof::XI], q[dof::ETA]);
            let hd = Vector2::new(v[dof::XI], v[dof::ETA]);
            let (kb, cb) = (p.bearing_k, p.bearing_c);
            let mut fq = (Matrix2::identity() * kb + S * (cb * omega)) * h + hd * cb;
            let (mut de, mut dv) = (Matrix2::zeros(), Matrix2::zeros());
            for s in self.bearing_states(q.as_slice(), v.as_slice(), theta, omega) {
                fq += rt.transpose() * Vector2::new(s.force[0], s.force[1]);
                de += s.dfde;
                dv += s.dfdv;
            }
            r[dof::XI] += fq[0];
            r[dof::ETA] += fq[1];
            if tangent {
                t.hub_q =
                    rt.transpose() * (de * rt + dv * rt * S * omega) + Matrix2::identity() * kb + S * (cb * omega);
                t.hub_v = rt.transpose() * dv * rt + Matrix2::identity() * cb;
            }
        }
        if let Some(mx) = &p.maxwell {
            let e2 = excitation * excitation;
            for (j, (gap, alpha)) in magnetic::gaps(p, q.as_slice(), theta).into_iter().enumerate() {
                let (f, df) = mx.pole_force(gap, excitation).map_err(|_| {
                    format!(
                        "rotor-stator contact: air gap {gap:.4e} m at pole {} (stator angle {alpha:.4} rad)",
                        j + 1
                    )
                })?;
                let g = f - e2 * (p.mag_k_radial * gap + p.mag_preload);
                let (er, _) = polar_basis(magnetic::pole_angle(p, j));
                r[dof::u(p.pole_node(j))] += g;
                r[dof::XI] += g * er[0];
                r[dof::ETA] += g * er[1];
                if tangent {
                    t.poles.push((j, df - e2 * p.mag_k_radial));
                }
            }
        }
        Ok((r, tangent.then_some(t)))
    }

    /// A − s_q ∂R/∂q − s_v ∂R/∂v added into `a` (ring-arrow pattern).
    fn add_tangent(p: &RimParams, a: &mut RingArrow<f64>, t: &Tangent, sq: f64, sv: f64) {
        let h = [dof::XI, dof::ETA];
        for i in 0..2 {
            for k in 0..2 {
                a.add(h[i], h[k], -sq * t.hub_q[(i, k)] - sv * t.hub_v[(i, k)]);
            }
        }
        for &(j, s) in &t.poles {
            let (er, _) = polar_basis(magnetic::pole_angle(p, j));
            let c = [(dof::u(p.pole_node(j)), 1.0), (dof::XI, er[0]), (dof::ETA, er[1])];
            for (a_i, ca) in c {
                for (b_i, cb) in c {
                    a.add(a_i, b_i, sq * s * ca * cb);
                }
            }
        }
    }

    /// Generalised state force of the variable-speed machine ([`crate::mechanics::rim::speed`])
    /// at (q, q̇) in the hub frame, hub angle Θ, speed Ω, excitation e (module doc, "On the
    /// speed model"): the hub and pole rows of [`RimNonlinear::residual`] and, in the rotor
    /// slot, the bearing remainder's moment (S h)ᵀR_B and the Maxwell remainder's torque
    /// −Σ r_j ∂δ_j/∂Θ. With `tangent = Some((A, c_q, c_v, theta))` it adds
    /// −c_q ∂R/∂q − c_v ∂R/∂q̇ into A (ring-arrow pattern, O(n)), the rotor columns included
    /// (∂/∂ψ = ∂/∂Θ when `theta`, ∂/∂(Ω − ω_s) = ∂/∂Ω). The tangent is exact but for the
    /// explicit speed dependence of the film law F(e, ė, Ω) (its stiffness scales with Ω), taken
    /// by a central difference of the law in Ω.
    #[allow(clippy::too_many_arguments)]
    pub fn speed_force(
        &self,
        p: &RimParams,
        q: &DVector<f64>,
        v: &DVector<f64>,
        theta: f64,
        omega: f64,
        excitation: f64,
        tangent: Option<(&mut RingArrow<f64>, f64, f64, bool)>,
    ) -> Result<DVector<f64>, String> {
        let mut r = DVector::zeros(q.len());
        self.speed_force_into(p, q, v, theta, omega, excitation, tangent, true, &mut r)?;
        Ok(r)
    }

    /// [`RimNonlinear::speed_force`] into `r` (resized to q's length when it differs, then
    /// overwritten): the same arithmetic, no vector allocated for the film's state force; the
    /// Maxwell remainder left out unless `maxwell` — the bearings' part reads and writes only the
    /// hub rows and the rotor slot (ξ, η, ψ), so that it applies to any coordinates that keep
    /// those three physical (the reduced rim's).
    #[allow(clippy::too_many_arguments)]
    pub fn speed_force_into(
        &self,
        p: &RimParams,
        q: &DVector<f64>,
        v: &DVector<f64>,
        theta: f64,
        omega: f64,
        excitation: f64,
        mut tangent: Option<(&mut RingArrow<f64>, f64, f64, bool)>,
        maxwell: bool,
        r: &mut DVector<f64>,
    ) -> Result<(), String> {
        if r.len() != q.len() {
            *r = DVector::zeros(q.len());
        }
        r.as_mut_slice().fill(0.0);
        let slot = dof::TWIST;
        let hub = [dof::XI, dof::ETA];
        if !self.bearings.is_empty() {
            let rt = rot(theta);
            let h = Vector2::new(q[dof::XI], q[dof::ETA]);
            let sh = S * h;
            let w = Vector2::new(v[dof::XI], v[dof::ETA]) + sh * omega;
            let (kb, cb) = (p.bearing_k, p.bearing_c);
            let (mut f, mut de, mut dv) = (Vector2::zeros(), Matrix2::zeros(), Matrix2::zeros());
            if tangent.is_some() {
                for st in self.bearing_states_iter(q.as_slice(), v.as_slice(), theta, omega) {
                    f += Vector2::new(st.force[0], st.force[1]);
                    de += st.dfde;
                    dv += st.dfdv;
                }
            } else {
                // a residual alone: the films' forces without their tangent (the same bits)
                f = self.film_force_sum(q.as_slice(), v.as_slice(), theta, omega);
            }
            let qh = rt.transpose() * f;
            let rb = qh + h * kb + w * cb;
            r[dof::XI] += rb[0];
            r[dof::ETA] += rb[1];
            r[slot] += sh.dot(&rb);
            if let Some((a, cq, cv, with_theta)) = tangent.as_mut() {
                let (cq, cv) = (*cq, *cv);
                let dv_h = rt.transpose() * dv * rt + Matrix2::identity() * cb;
                let dq_h =
                    rt.transpose() * (de * rt + dv * rt * S * omega) + Matrix2::identity() * kb + S * (cb * omega);
                // ∂F/∂Ω at fixed (e, ė): central difference of the laws
                let dw = 1e-6 * omega.abs().max(1.0);
                let (e_s, ed_s) = (rt * h, rt * w);
                let mut df_dom = Vector2::zeros();
                for b in &self.bearings {
                    let fp = b.evaluate_force([e_s[0], e_s[1]], [ed_s[0], ed_s[1]], omega + dw).0;
                    let fm = b.evaluate_force([e_s[0], e_s[1]], [ed_s[0], ed_s[1]], omega - dw).0;
                    df_dom += Vector2::new(fp[0] - fm[0], fp[1] - fm[1]) / (2.0 * dw);
                }
                let dom = dv_h * sh + rt.transpose() * df_dom;
                let dth = -S * qh + rt.transpose() * (de * rt * sh + dv * rt * S * w);
                // rotor row: d[(Sh)ᵀR_B] = (Sh)ᵀ dR_B + R_Bᵀ S dh
                let row_q = dq_h.transpose() * sh + S.transpose() * rb;
                let row_v = dv_h.transpose() * sh;
                for i in 0..2 {
                    for k in 0..2 {
                        a.add(hub[i], hub[k], -cq * dq_h[(i, k)] - cv * dv_h[(i, k)]);
                    }
                    a.add(hub[i], slot, -cv * dom[i] - if *with_theta { cq * dth[i] } else { 0.0 });
                    a.add(slot, hub[i], -cq * row_q[i] - cv * row_v[i]);
                }
                a.add(
                    slot,
                    slot,
                    -cv * sh.dot(&dom) - if *with_theta { cq * sh.dot(&dth) } else { 0.0 },
                );
            }
        }
        if let Some(mx) = p.maxwell.as_ref().filter(|_| maxwell) {
            let e2 = excitation * excitation;
            // pole by pole without a vector of the gaps (a step allocates nothing); the first
            // closed gap stops the poles after it
            let mut closed = None;
            let qs = q.as_slice();
            let hub_q = [qs[dof::XI], qs[dof::ETA]];
            let u_j = |j| qs[dof::u(p.pole_node(j))];
            magnetic::gaps_with_slopes_along(p, hub_q, u_j, theta, |j, er, [gap, g1, g2]| {
                if closed.is_some() {
                    return;
                }
                let Ok((f, df)) = mx.pole_force(gap, excitation) else {
                    let alpha = (magnetic::pole_angle(p, j) + theta).rem_euclid(2.0 * std::f64::consts::PI);
                    closed = Some(format!(
                        "rotor-stator contact: air gap {gap:.4e} m at pole {} (stator angle {alpha:.4} rad)",
                        j + 1
                    ));
                    return;
                };
                let rj = f - e2 * (p.mag_k_radial * gap + p.mag_preload);
                let sj = df - e2 * p.mag_k_radial;
                let c = [(dof::u(p.pole_node(j)), 1.0), (dof::XI, er[0]), (dof::ETA, er[1])];
                for (i, ci) in c {
                    r[i] += rj * ci;
                }
                r[slot] -= rj * g1;
                if let Some((a, cq, _, with_theta)) = tangent.as_mut() {
                    let cq = *cq;
                    // ∂δ_j/∂q = −c_j: ∂(r_j c_j)/∂q = −s_j c_j c_jᵀ, ∂(−r_j δ′_j)/∂q = s_j δ′_j c_jᵀ
                    for (i, ci) in c {
                        for (k, ck) in c {
                            a.add(i, k, cq * sj * ci * ck);
                        }
                        a.add(slot, i, -cq * sj * g1 * ci);
                        if *with_theta {
                            a.add(i, slot, -cq * sj * g1 * ci);
                        }
                    }
                    if *with_theta {
                        a.add(slot, slot, cq * (sj * g1 * g1 + rj * g2));
                    }
                }
            });
            if let Some(e) = closed {
                return Err(e);
            }
        }
        Ok(())
    }

    /// Power R_B·(ḣ + ΩSh) of the bearing remainder on the hub (stator-frame velocity seen
    /// on the hub axes): the film power ΣF·ė less the centre law's −k_B h·ė − c_B|ė|².
    pub fn film_power(&self, p: &RimParams, q: &DVector<f64>, v: &DVector<f64>, theta: f64, omega: f64) -> f64 {
        if self.bearings.is_empty() {
            return 0.0;
        }
        let h = Vector2::new(q[dof::XI], q[dof::ETA]);
        let w = Vector2::new(v[dof::XI], v[dof::ETA]) + S * h * omega;
        let f = self.film_force_sum(q.as_slice(), v.as_slice(), theta, omega);
        let rb = rot(theta).transpose() * f + h * p.bearing_k + w * p.bearing_c;
        rb.dot(&w)
    }

    /// Potential of the Maxwell remainder, V_r = Σ_j [A(δ_j) − e²(½k_mδ δ_j² + F_pre δ_j)]
    /// (A′ = F_j, [`crate::mechanics::rim::maxwell::RimMaxwell::pole_energy`]): its gradient is
    /// minus the remainder's generalised force on u and on Θ. Zero with the linear law.
    pub fn maxwell_energy(p: &RimParams, q: &DVector<f64>, theta: f64, excitation: f64) -> f64 {
        let Some(mx) = &p.maxwell else { return 0.0 };
        let e2 = excitation * excitation;
        magnetic::gaps(p, q.as_slice(), theta)
            .iter()
            .map(|&(g, _)| mx.pole_energy(g, excitation) - e2 * (0.5 * p.mag_k_radial * g * g + p.mag_preload * g))
            .sum()
    }

    /// The rotor-angle mean of [`RimNonlinear::speed_force`] at a state steady on the hub axes
    /// (64 angles per revolution), with the mean of its tangent added into `a` as there (no
    /// Θ column: the mean does not depend on Θ).
    #[allow(clippy::too_many_arguments)]
    pub fn speed_force_mean(
        &self,
        p: &RimParams,
        q: &DVector<f64>,
        v: &DVector<f64>,
        omega: f64,
        excitation: f64,
        mut tangent: Option<(&mut RingArrow<f64>, f64, f64)>,
    ) -> Result<DVector<f64>, String> {
        let m = MEAN_ANGLES;
        let mut r = DVector::zeros(q.len());
        for i in 0..m {
            let th = 2.0 * std::f64::consts::PI * i as f64 / m as f64;
            let t = tangent
                .as_mut()
                .map(|(a, cq, cv)| (&mut **a, *cq / m as f64, *cv / m as f64, false));
            r += self.speed_force(p, q, v, th, omega, excitation, t)? / m as f64;
        }
        Ok(r)
    }

    /// The steady start on the speed model (module doc, "Start-up"): Newton about the linear
    /// start `(q, v, a)` ([`SpeedModel::synchronous_point`] or
    /// [`SpeedModel::accelerating_point`]) on the static residual of the speed model less the
    /// rotor-angle mean of the state force, rotor row included (synchronous: the lead ψ with
    /// T_el = T_hyd + the mean bearing moment; accelerating: ψ pinned, Ω̇ from the rotor row).
    /// Returns the state and the mean tangent (−∂R̄/∂q, −∂R̄/∂q̇) for the periodic response;
    /// the errors carry the reason the start is refused.
    #[allow(clippy::too_many_arguments)]
    pub fn speed_start(
        &self,
        model: &RimModel,
        speed: &SpeedModel,
        d: &Drive,
        q: DVector<f64>,
        v: DVector<f64>,
        mut a: DVector<f64>,
        synchronous: bool,
    ) -> Result<SpeedStart, String> {
        let p = &model.p;
        let slot = dof::TWIST;
        let omega = d.omega_s + v[slot];
        let e = speed.excitation;
        let pins: &[usize] = if synchronous { &[] } else { &[slot] };
        let eps_lim = self.eps_limit();
        let mut q = q;
        let scale = speed.f_c.norm() * omega * omega + speed.f_mag.norm() + d.t_hyd.abs() + 1.0;
        let mut converged = false;
        let residual =
            |q: &DVector<f64>, a: &DVector<f64>, jac: Option<&mut RingArrow<f64>>| -> Result<DVector<f64>, String> {
                let rn = self.speed_force_mean(p, q, &v, omega, e, jac.map(|j| (j, 1.0, 0.0)))?;
                Ok(speed.residual(q, &v, a, 0.0, d, false) - rn)
            };
        for _ in 0..60 {
            if !synchronous {
                // Ω̇ from the rotor row (it is linear in Ω̇ with the coefficient J(u))
                a[slot] = 0.0;
                let r0 = residual(&q, &a, None)?[slot];
                a[slot] = -r0 / speed.inertia(&q);
            }
            let mut jac = speed.effective(&q, &v, &a, d, [0.0, 0.0, 1.0]);
            let mut g = residual(&q, &a, Some(&mut jac))?;
            for &i in pins {
                g[i] = 0.0;
            }
            if g.norm() <= 1e-13 * scale {
                converged = true;
                break;
            }
            let lu =
                BorderedLu::with_pins(&jac, pins).map_err(|e| format!("steady state with the nonlinear laws: {e}"))?;
            let dq = lu.solve(&g);
            // keep the journal inside the map while iterating (halve the step)
            let mut step = 1.0;
            let mut trial = &q - &dq;
            while !self.bearings.is_empty() && hub_eps(self, &trial, omega) > eps_lim && step > 1e-3 {
                step *= 0.5;
                trial = &q - &dq * step;
            }
            let small = dq.norm() * step <= 1e-12 * (q.norm() + 1e-12);
            q = trial;
            if small && step == 1.0 {
                converged = true;
                break;
            }
        }
        let eps = if self.bearings.is_empty() {
            0.0
        } else {
            hub_eps(self, &q, omega)
        };
        if !converged || eps > eps_lim {
            let fu = p.unbalance_mass * p.unbalance_radius * omega * omega;
            if self.bearings.is_empty() {
                return Err(format!(
                    "Maxwell law: no steady state at {omega:.4} rad/s (the Newton iteration did not converge)"
                ));
            }
            return Err(format!(
                "tilting-pad bearings: no synchronous state within the coefficient map (journal eccentricity ratio {eps:.3}, map up to {eps_lim:.3}): the film cannot carry the hub load (unbalance {fu:.4e} N plus the magnetic pull of the displaced rotor) at {omega:.4} rad/s; the bearing geometry (bearing.upper.*, bearing.lower.*) does not fit this machine"
            ));
        }
        // static stability with the film's and the Maxwell law's tangents at that state
        let mats = model.matrices(omega, e).map_err(|e| e.to_string())?;
        let (_, t) = self.averaged(p, &q, omega, e)?;
        let mut lin = mats;
        Self::add_tangent(p, &mut lin.k, &t, 1.0, 0.0);
        let negative = crate::mechanics::rim::static_instability(&lin);
        if negative > 0 {
            return Err(format!(
                "statically unstable at the steady state ({negative} negative stiffness directions): the magnetic pull exceeds the restraint of the bearings (centre stiffness {:.4e} N/m at the reference speed, film stiffness proportional to the speed) and the plates",
                p.bearing_k
            ));
        }
        let mut k_extra = RingArrow::zeros(model.nr);
        let mut c_extra = RingArrow::zeros(model.nr);
        self.speed_force_mean(p, &q, &v, omega, e, Some((&mut k_extra, 1.0, 0.0)))?;
        self.speed_force_mean(p, &q, &v, omega, e, Some((&mut c_extra, 0.0, 1.0)))?;
        Ok(SpeedStart {
            q,
            v,
            a,
            k_extra,
            c_extra,
        })
    }

    /// Rotor-angle average of the state force and its tangent at a state still on the
    /// rotating axes (q̇ = 0).
    fn averaged(
        &self,
        p: &RimParams,
        q: &DVector<f64>,
        omega: f64,
        excitation: f64,
    ) -> Result<(DVector<f64>, Tangent), String> {
        let m = MEAN_ANGLES;
        let v = DVector::zeros(q.len());
        let mut r = DVector::zeros(q.len());
        let mut t = Tangent::default();
        for i in 0..m {
            let th = 2.0 * std::f64::consts::PI * i as f64 / m as f64;
            let (ri, ti) = self.residual(p, q, &v, th, omega, excitation, true)?;
            let ti = ti.expect("asked");
            r += ri / m as f64;
            t.hub_q += ti.hub_q / m as f64;
            t.hub_v += ti.hub_v / m as f64;
            if t.poles.is_empty() {
                t.poles = ti.poles.iter().map(|&(j, _)| (j, 0.0)).collect();
            }
            for (acc, (_, s)) in t.poles.iter_mut().zip(ti.poles) {
                acc.1 += s / m as f64;
            }
        }
        Ok((r, t))
    }

    /// The bearing outputs of the active law (replacing the linear bearing's).
    pub fn patch_outputs(&self, q: &DVector<f64>, v: &DVector<f64>, theta: f64, omega: f64, o: &mut Outputs) {
        if self.bearings.is_empty() {
            return;
        }
        let st = self.bearing_states(q.as_slice(), v.as_slice(), theta, omega);
        o.bearing_fx = st.iter().map(|s| s.force[0]).sum();
        o.bearing_fy = st.iter().map(|s| s.force[1]).sum();
        if let Some(s) = st.first() {
            o.bearing_upper_fx = s.force[0];
            o.bearing_upper_fy = s.force[1];
            o.bearing_upper_eccentricity = s.eps;
            o.bearing_upper_load_angle = s.alpha;
        }
        if let Some(s) = st.get(1) {
            o.bearing_lower_fx = s.force[0];
            o.bearing_lower_fy = s.force[1];
            o.bearing_lower_eccentricity = s.eps;
            o.bearing_lower_load_angle = s.alpha;
        }
    }

    /// Range check after a sub-step: the journal must stay inside the coefficient map.
    pub fn check_range(&self, q: &DVector<f64>, omega: f64) -> Result<(), String> {
        if self.bearings.is_empty() {
            return Ok(());
        }
        let eps = hub_eps(self, q, omega);
        let lim = self.eps_limit();
        if eps > lim {
            return Err(format!(
                "journal eccentricity ratio {eps:.4} beyond the bearing coefficient map ({lim:.4})"
            ));
        }
        Ok(())
    }
}

/// Largest journal eccentricity ratio over the bearings for the hub state q (ε = |h|/c_b of
/// each law, the hub at rest; nothing allocated).
fn hub_eps(nl: &RimNonlinear, q: &DVector<f64>, omega: f64) -> f64 {
    let e = [q[dof::XI], q[dof::ETA]];
    nl.bearings
        .iter()
        .map(|b| b.evaluate_force(e, [0.0, 0.0], omega).1)
        .fold(0.0, f64::max)
}

/// The force laws of the rim's two bearings (`bearing.upper.*`, `bearing.lower.*`, or the
/// machine file's coefficient tables), maps at the speed ω_ref; identical sets are computed once.
pub fn build_bearings(
    values: &crate::params::ParamValues,
    machine: &crate::machine::Machine,
    omega_ref: f64,
) -> Result<Vec<Arc<dyn JournalForce>>, SimError> {
    build_bearings_in(
        values,
        machine,
        omega_ref,
        &mut crate::bearing::map_cache::MapContext::none(),
    )
}

/// [`build_bearings`] with the maps shared in the process or read from `ctx.dir`.
pub fn build_bearings_in(
    values: &crate::params::ParamValues,
    machine: &crate::machine::Machine,
    omega_ref: f64,
    ctx: &mut crate::bearing::map_cache::MapContext,
) -> Result<Vec<Arc<dyn JournalForce>>, SimError> {
    let [u, l] = crate::bearing::spec::bearing_pair(values, &machine.bearing_coefficients, omega_ref, ctx)?;
    Ok(vec![u, l])
}
