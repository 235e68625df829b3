//! Linear per-pole magnetic forces ([PaperB, eqs. 21–28, App. C]; `docs/models.md#rim-magnetic`), rotating frame.
//!
//! The force acts on the pole face, a point at d_f = R_p − R outward from the rim centreline of
//! the pole's node ([`super::pole::attached_point`]). Air gap of pole j ([PaperB, eq. 26] with β_j ≈ φ_j, [PaperB, eq. C.6]):
//!
//! Δr_j = R_s(α_j) − R_p − Δr_rotor,j − (e_s + h)·ê_r,j − u_j,
//!
//! with α_j = θ_j + Θ the pole's stator-frame angle (Θ the rotor angle), h = (ξ, η) the hub
//! from the bearing centre, e_s the static eccentricity (bearing centre from the stator centre)
//! seen on the rotating axes, R_s(α) = R_s + Δs(α) and Δr_rotor,j the stator and rotor shapes
//! ([`super::shapes`], from the machine's `[shapes]`). Radial force (outward) F_r = e²(k_mδ Δr_j + F_pre) (k_mδ < 0);
//! tangential force F_t = −e²(k_mt w_j + c_mt ẇ_j) on the pole-face tangential displacement
//! w_j = v_j + d_f ψ_j (relative to the synchronously rotating field). Generalised forces by
//! virtual work of the face point ([PaperB, eqs. C.2–C.4]): u_j row F_r, v_j row F_t, ψ_j row d_f F_t, hub rows
//! F_r ê_r,j + F_t ê_θ,j. Hence the stiffness at excitation 1 (K − K_m of [PaperB, eq. 29]):
//!
//! K[u_j,u_j] = k_mδ, K[u_j,h] = K[h,u_j]ᵀ = k_mδ ê_r,jᵀ, K[h,h] = k_mδ ê_r ê_rᵀ;
//! K[(v_j,ψ_j),(v_j,ψ_j)] = k_mt a aᵀ, K[h,(v_j,ψ_j)] = k_mt ê_θ,j aᵀ, a = (1, d_f)
//! (the tangential part is not symmetric: the force depends on w_j only but also loads the hub).
//! Electrical torque (generator convention, braking the rotor when positive):
//! T_el = −R_p Σ F_t,j.
//! Paper B applies F_t at the rim node (δα_j, moment arm R); the face point is the physical
//! point of action (moment arm R_p): `docs/models.md#correction-paperb-twist-arm`.

use super::pole::polar_basis;
use super::{dof, RimParams};
use crate::solver::bordered_banded::RingArrow;
use nalgebra::DVector;
use num_complex::Complex64;

/// Angle of pole j on the rotor (rotating frame).
pub fn pole_angle(p: &RimParams, j: usize) -> f64 {
    2.0 * std::f64::consts::PI * j as f64 / p.pole_count as f64
}

/// d_f = R_p − R.
pub fn face_offset(p: &RimParams) -> f64 {
    p.pole_face_radius - p.rim_radius
}

/// Magnetic stiffness and damping at excitation 1 (add e² times them).
pub fn add_stiffness_damping(p: &RimParams, k: &mut RingArrow<f64>, c: &mut RingArrow<f64>) {
    let df = face_offset(p);
    for j in 0..p.pole_count {
        let node = p.pole_node(j);
        let (er, et) = polar_basis(pole_angle(p, j));
        let u = dof::u(node);
        let h = [dof::XI, dof::ETA];
        let km = p.mag_k_radial;
        k.add(u, u, km);
        for a in 0..2 {
            k.add(u, h[a], km * er[a]);
            k.add(h[a], u, km * er[a]);
            for b in 0..2 {
                k.add(h[a], h[b], km * er[a] * er[b]);
            }
        }
        let w = [(dof::v(node), 1.0), (dof::psi(node), df)];
        for (mat, coef) in [(&mut *k, p.mag_k_tangential), (&mut *c, p.mag_c_tangential)] {
            for (i, ai) in w {
                for (jj, aj) in w {
                    mat.add(i, jj, coef * ai * aj);
                }
                for a in 0..2 {
                    mat.add(h[a], i, coef * et[a] * ai);
                }
            }
        }
    }
}

/// Time-independent magnetic load at excitation 1: F_r,j = k_mδ(R_s − R_p − Δr_j + Δs̄) + F_pre
/// with the rotor shape Δr_j of pole j (turning with the rotor, hence constant on the rotating
/// axes) and the mean Δs̄ (order 0) of the stator shape ([`super::shapes`]).
pub fn constant_force(p: &RimParams) -> DVector<f64> {
    let n = 3 + 3 * p.ring_nodes();
    let mut f = DVector::zeros(n);
    let s0 = p.shapes.stator_mean();
    for j in 0..p.pole_count {
        let fr = p.mag_k_radial * (p.air_gap() - p.shapes.rotor(j) + s0) + p.mag_preload;
        let (er, _) = polar_basis(pole_angle(p, j));
        f[dof::u(p.pole_node(j))] += fr;
        f[dof::XI] += fr * er[0];
        f[dof::ETA] += fr * er[1];
    }
    f
}

/// Periodic magnetic loads at excitation 1 as harmonics of the rotor angle Θ:
/// F(Θ) = Re Σ F̂ₛ e^{i s Θ}; returns (s, F̂ₛ). Stator order k ≥ 1 of Δs(α) = Σ a_k cos kα +
/// b_k sin kα gives s = k: k_mδ Δs(θ_j + Θ) = Re(k_mδ (a_k − i b_k) e^{ikθ_j} e^{ikΘ}); the
/// static eccentricity gives s = 1 (−k_mδ (x_s cos α_j + y_s sin α_j)).
pub fn periodic_forces(p: &RimParams) -> Vec<(i32, DVector<Complex64>)> {
    let n = 3 + 3 * p.ring_nodes();
    let mut out: Vec<(i32, DVector<Complex64>)> = Vec::new();
    let mut add = |s: i32, j: usize, amp: Complex64| {
        if amp == Complex64::new(0.0, 0.0) {
            return;
        }
        let idx = match out.iter().position(|(ss, _)| *ss == s) {
            Some(i) => i,
            None => {
                out.push((s, DVector::zeros(n)));
                out.len() - 1
            }
        };
        let (er, _) = polar_basis(pole_angle(p, j));
        let f = &mut out[idx].1;
        f[dof::u(p.pole_node(j))] += amp;
        f[dof::XI] += amp * er[0];
        f[dof::ETA] += amp * er[1];
    };
    let km = p.mag_k_radial;
    let [xs, ys] = p.eccentricity;
    for j in 0..p.pole_count {
        let th = pole_angle(p, j);
        for &(k, a, b) in p.shapes.stator.iter().filter(|t| t.0 > 0) {
            add(
                k as i32,
                j,
                Complex64::new(a, -b) * Complex64::from_polar(km, k as f64 * th),
            );
        }
        // x_s cos(θ+Θ) + y_s sin(θ+Θ) = Re((x_s − i y_s) e^{iθ} e^{iΘ})
        add(1, j, -Complex64::new(xs, -ys) * Complex64::from_polar(km, th));
    }
    out
}

/// Air gap of every pole and its stator-frame angle at rotor angle Θ for the state u.
pub fn gaps(p: &RimParams, u: &[f64], rotor_angle: f64) -> Vec<(f64, f64)> {
    gap_iter(p, u, rotor_angle).collect()
}

/// The first pole (in pole order) whose air gap [`gaps`] has closed (≤ 0): its gap and
/// stator-frame angle; `None` when every gap is open. Allocation-free; `poles` is
/// [`pole_directions`] of `p` (computed once per machine).
pub fn first_closed_gap(p: &RimParams, poles: &[PoleDirection], u: &[f64], rotor_angle: f64) -> Option<(f64, f64)> {
    gap_iter_in(p, poles, u, rotor_angle).find(|(g, _)| *g <= 0.0)
}

/// The angle θ_j of every pole and its radial unit vector ê_r(θ_j) (the rotor-fixed part of
/// [`gaps`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoleDirection {
    pub angle: f64,
    pub er: [f64; 2],
}

/// [`PoleDirection`] of every pole of `p`.
pub fn pole_directions(p: &RimParams) -> Vec<PoleDirection> {
    (0..p.pole_count)
        .map(|j| {
            let th = pole_angle(p, j);
            let (er, _) = polar_basis(th);
            PoleDirection {
                angle: th,
                er: [er[0], er[1]],
            }
        })
        .collect()
}

/// The gaps of [`gaps`], pole by pole.
fn gap_iter<'a>(p: &'a RimParams, u: &'a [f64], rotor_angle: f64) -> impl Iterator<Item = (f64, f64)> + 'a {
    gap_iter_in(p, pole_directions(p), u, rotor_angle)
}

/// The stator eccentricity on the rotating axes at rotor angle Θ, R(−Θ)(x_s, y_s): the `e`
/// of [`pole_gap`].
#[inline]
pub fn rotating_eccentricity(p: &RimParams, rotor_angle: f64) -> (f64, f64) {
    let (c, s) = (rotor_angle.cos(), rotor_angle.sin());
    let [xs, ys] = p.eccentricity;
    (c * xs + s * ys, -s * xs + c * ys)
}

/// The gap of pole j of [`gaps`] and its stator-frame angle, with the poles' directions given
/// (`poles`: [`pole_directions`] of `p`, computed once per machine) and `e` =
/// [`rotating_eccentricity`]: the same values, allocation-free.
#[inline]
pub fn pole_gap(
    p: &RimParams,
    poles: &[PoleDirection],
    j: usize,
    e: (f64, f64),
    u: &[f64],
    rotor_angle: f64,
) -> (f64, f64) {
    gap_of(
        p,
        poles[j],
        j,
        e,
        [u[dof::XI], u[dof::ETA]],
        u[dof::u(p.pole_node(j))],
        rotor_angle,
    )
}

/// The gaps of [`gaps`] with the poles' directions given.
fn gap_iter_in<'a, P: AsRef<[PoleDirection]> + 'a>(
    p: &'a RimParams,
    poles: P,
    u: &'a [f64],
    rotor_angle: f64,
) -> impl Iterator<Item = (f64, f64)> + 'a {
    let (c, s) = (rotor_angle.cos(), rotor_angle.sin());
    let [xs, ys] = p.eccentricity;
    // eccentricity on the rotating axes: R(−Θ)(x_s, y_s)
    let e = (c * xs + s * ys, -s * xs + c * ys);
    (0..p.pole_count).map(move |j| {
        let pole = poles.as_ref()[j];
        gap_of(
            p,
            pole,
            j,
            e,
            [u[dof::XI], u[dof::ETA]],
            u[dof::u(p.pole_node(j))],
            rotor_angle,
        )
    })
}

/// The gap of pole j and its stator-frame angle from the eccentricity `e` on the rotating
/// axes, the hub displacement and the radial displacement of the pole's node.
#[inline]
pub fn gap_of(
    p: &RimParams,
    pole: PoleDirection,
    j: usize,
    e: (f64, f64),
    hub: [f64; 2],
    u_j: f64,
    rotor_angle: f64,
) -> (f64, f64) {
    let PoleDirection { angle: th, er } = pole;
    let alpha = (th + rotor_angle).rem_euclid(2.0 * std::f64::consts::PI);
    let radial = (e.0 + hub[0]) * er[0] + (e.1 + hub[1]) * er[1] + u_j;
    (
        p.stator_bore(alpha) - p.pole_face_radius - p.shapes.rotor(j) - radial,
        alpha,
    )
}

/// [`first_closed_gap`] from the hub displacement and the radial displacement `u_j(j)` of
/// every pole's node (the reduced rim's pole rows: no full displacement vector needed).
pub fn first_closed_gap_of(
    p: &RimParams,
    poles: &[PoleDirection],
    hub: [f64; 2],
    u_j: impl Fn(usize) -> f64,
    rotor_angle: f64,
) -> Option<(f64, f64)> {
    let (c, s) = (rotor_angle.cos(), rotor_angle.sin());
    let [xs, ys] = p.eccentricity;
    let e = (c * xs + s * ys, -s * xs + c * ys);
    (0..p.pole_count)
        .map(|j| gap_of(p, poles[j], j, e, hub, u_j(j), rotor_angle))
        .find(|(g, _)| *g <= 0.0)
}

/// Air gap of every pole at rotor angle Θ with its first and second derivatives in Θ at fixed
/// u: (δ_j, ∂δ_j/∂Θ, ∂²δ_j/∂Θ²). Only the stator shape Δs(θ_j + Θ) and the static eccentricity
/// seen on the rotating axes, R(−Θ)e_s, depend on Θ; δ_j is the gap of [`gaps`].
pub fn gaps_with_slopes(p: &RimParams, u: &[f64], rotor_angle: f64) -> Vec<[f64; 3]> {
    let mut out = Vec::with_capacity(p.pole_count);
    gaps_with_slopes_of(
        p,
        [u[dof::XI], u[dof::ETA]],
        |j| u[dof::u(p.pole_node(j))],
        rotor_angle,
        |_, g| out.push(g),
    );
    out
}

/// [`gaps_with_slopes`] from the hub displacement and the radial displacement `u_j(j)` of every
/// pole's node (the reduced rim's pole rows), each pole's (δ_j, ∂δ_j/∂Θ, ∂²δ_j/∂Θ²) given to
/// `each(j, ·)` in pole order (no allocation).
pub fn gaps_with_slopes_of(
    p: &RimParams,
    hub: [f64; 2],
    u_j: impl Fn(usize) -> f64,
    rotor_angle: f64,
    mut each: impl FnMut(usize, [f64; 3]),
) {
    gaps_with_slopes_along(p, hub, u_j, rotor_angle, |j, _, g| each(j, g));
}

/// [`gaps_with_slopes_of`] with each pole's radial unit vector ê_r(θ_j) given to
/// `each(j, ê_r, ·)` as well (the direction its pull acts along on the hub, computed once).
pub fn gaps_with_slopes_along(
    p: &RimParams,
    hub: [f64; 2],
    u_j: impl Fn(usize) -> f64,
    rotor_angle: f64,
    mut each: impl FnMut(usize, [f64; 2], [f64; 3]),
) {
    let (c, s) = (rotor_angle.cos(), rotor_angle.sin());
    let [xs, ys] = p.eccentricity;
    // R(−Θ)e_s and its derivatives: d/dΘ (a, b) = (b, −a), d²/dΘ² = −(a, b)
    let e = (c * xs + s * ys, -s * xs + c * ys);
    let e1 = (e.1, -e.0);
    for j in 0..p.pole_count {
        let th = pole_angle(p, j);
        let (er, _) = polar_basis(th);
        let alpha = th + rotor_angle;
        let (mut ds, mut ds1, mut ds2) = (0.0, 0.0, 0.0);
        for &(k, a, b) in &p.shapes.stator {
            let kf = k as f64;
            let (sn, cs) = (kf * alpha).sin_cos();
            ds += a * cs + b * sn;
            ds1 += kf * (b * cs - a * sn);
            ds2 -= kf * kf * (a * cs + b * sn);
        }
        let radial = (e.0 + hub[0]) * er[0] + (e.1 + hub[1]) * er[1] + u_j(j);
        let gap = p.stator_radius + ds - p.pole_face_radius - p.shapes.rotor(j) - radial;
        let g1 = ds1 - (e1.0 * er[0] + e1.1 * er[1]);
        let g2 = ds2 + (e.0 * er[0] + e.1 * er[1]);
        each(j, [er[0], er[1]], [gap, g1, g2]);
    }
}

/// Pole-face tangential displacement w_j = v_j + d_f ψ_j.
pub fn face_tangential(p: &RimParams, u: &[f64], j: usize) -> f64 {
    let node = p.pole_node(j);
    u[dof::v(node)] + face_offset(p) * u[dof::psi(node)]
}

/// Electrical torque T_el = R_p Σ e²(k_mt w_j + c_mt ẇ_j) [N m].
pub fn electrical_torque(p: &RimParams, u: &[f64], v: &[f64], excitation: f64) -> f64 {
    let e2 = excitation * excitation;
    (0..p.pole_count)
        .map(|j| e2 * (p.mag_k_tangential * face_tangential(p, u, j) + p.mag_c_tangential * face_tangential(p, v, j)))
        .sum::<f64>()
        * p.pole_face_radius
}

/// Radial pull of a pole at gap δ [m] and excitation e with the active law: the linear
/// e²(k_mδ δ + F_pre), or the Maxwell law ([`super::maxwell`]; NaN once the gap has closed).
pub fn radial_force(p: &RimParams, gap: f64, excitation: f64) -> f64 {
    match &p.maxwell {
        Some(m) => m.pole_force(gap, excitation).map(|x| x.0).unwrap_or(f64::NAN),
        None => excitation * excitation * (p.mag_k_radial * gap + p.mag_preload),
    }
}
