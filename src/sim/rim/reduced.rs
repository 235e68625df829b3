//! The reduced rim in time (`rim.reduction = modal`, `docs/models.md#rim-reduction`).
//!
//! The one stepper advances the reduced coordinates z = (ξ, η, ψ, z_ring) of
//! [`RimBasis`] (q = T z) and the electrical states y unchanged, on the Galerkin projection of
//! the full machine's residual:
//!
//! R_red(z, ż, z̈, y, ẏ) = (Tᵀ R_mech(Tz, Tż, Tz̈, y), R_el(Tz, Tż, y, ẏ)),
//!
//! its tangent the projection of the full tangent, J_red = Tᵀ J T on the mechanical block,
//! Tᵀ B and C T on the electrical border (a dense LU of 3 + r_V + 3 + 1 unknowns, factorised in
//! buffers kept by the simulation and kept across steps by the stepper's policy like the full
//! model's; a solve is the product with the leading block of its inverse, formed from the LU at
//! the factorisation).
//!
//! # The state
//! The simulation's state is the reduced one: `RimSim::int.state` holds (t, Θ, z, ż, z̈, y, ẏ)
//! from the first step (or consistent start) on, and the serialized state holds z (state format
//! of `fmu::generator`). Nothing is projected or written back per step. The physical state
//! T z is reconstructed only where the full model's quantities are asked for: the outputs at a
//! communication point, the energy, the analyses ([`RimSim::physical_state`]). Inside a
//! sub-step only what the laws need is formed, from rows of T projected once
//! ([`RimBasis::faces`], [`RimBasis::radial`], [`RimBasis::loads`]): the pole faces of the
//! torque law, the pole gaps of the air-gap check, the pole forces' generalised loads; the
//! energy ledger's powers are the projected quadratic forms ([`ReducedOps::powers`]).
//!
//! # The laws
//! The residual and tangent are the projected operators ([`ReducedOps`]) plus the state
//! forces: the tilting-pad film acts on the hub coordinates, which are physical coordinates of
//! z, and enters as it does in the full model; the Maxwell pole law's remainder is evaluated
//! pole by pole at the gaps of the pole rows and loads the poles through Tᵀc_j
//! ([`RimBasis::pulls`]). `with_galerkin_residual` evaluates instead Tᵀ R(Tz) of the full
//! residual at the reconstructed physical point and the tangent TᵀJT (the reference the
//! operators are checked against): either way the reduced model keeps the full one's equations
//! restricted to span T, energy and all.

use super::*;
use crate::mechanics::rim::reduction::{add_mul, dot, Dense, OpsWork, ReducedOps, RimBasis};
use nalgebra::DMatrix;
use std::borrow::Cow;
use std::sync::Arc;

/// Relative size below which a pivot of the reduced tangent is taken as zero.
const PIVOT_TOLERANCE: f64 = 1e-14;

/// The reduction of a [`RimSim`]: its basis, its projected operators and the buffers of a
/// step (none of them part of the state but `active`).
#[derive(Clone, Debug)]
pub(crate) struct Reduction {
    pub basis: Arc<RimBasis>,
    /// `RimSim::int.state` holds the reduced coordinates (false before the first consistent
    /// start, while a physical state is being set up).
    pub active: bool,
    /// The speed model's operators on T, for the speed model of [`ReducedOps::of`].
    ops: Option<Arc<ReducedOps>>,
    /// Evaluate the residual as Tᵀ R(Tz) always (the reference of the projected operators).
    galerkin: bool,
    work: OpsWork,
    /// The physical point of a residual or tangent of the Galerkin path or of the electrical
    /// border, the full residual, a column of T.
    point: Point,
    full_r: DVector<f64>,
    col: DVector<f64>,
    proj: DVector<f64>,
    /// The pole nodes' radial displacements of the gap check.
    pole_u: Vec<f64>,
    /// A lower bound of every pole's gap at the undeformed, centred rotor (bore less the
    /// largest stator and rotor shape deviations less the face radius), and per reduced
    /// coordinate the largest |radial row| over the poles: the gap check's cheap bound.
    static_gap: f64,
    radial_bound: Vec<f64>,
    /// |e_s|, the stator's eccentricity.
    stator_offset: f64,
    /// The mechanical block of the tangent (k × k).
    jm: DMatrix<f64>,
    /// The factorised bordered tangent (column-major, `dim` × `dim`, 0: none), its pivots,
    /// the right-hand side of a solve.
    lu: Vec<f64>,
    /// The factorisation row by row (its transpose), for the solves of the inverse.
    lu_rows: Vec<f64>,
    /// The leading n × n block of the inverse of the factorised tangent (n the unknowns of the
    /// stepper, the border's extra unknowns beyond: their right-hand sides are zero): a solve
    /// is one product with it.
    inv: Dense,
    piv: Vec<usize>,
    dim: usize,
    rhs: Vec<f64>,
    /// The rows of T of the outputs read off the ring (k each, zero on the hub columns): the
    /// mean radial displacement (1/n_r) Σ_i u_i, the n = 2 sums Σ_i u_i cos 2θ_i and
    /// Σ_i u_i sin 2θ_i (θ_i = −2πi/n_r), the probe pole node's u and v.
    out_rows: [Vec<f64>; 5],
    /// [`RimBasis::radial`] over [`RimBasis::faces`] (2n_p × k): every pole's radial
    /// displacement and face of the outputs by one product.
    pole_rows: Dense,
    /// The hub block of the tilting-pad film's tangent.
    hub_tangent: Option<RingArrow<f64>>,
    /// The tilting-pad films' generalised force of a residual (kept: no allocation in a step).
    film: DVector<f64>,
}

impl Reduction {
    pub fn new(basis: RimBasis, p: &RimParams, m: usize) -> Self {
        let (n, k) = (basis.n, basis.dim());
        let np = basis.faces.nrows();
        let stator: f64 = p.shapes.stator.iter().map(|&(_, a, b)| a.hypot(b)).sum();
        let rotor = (0..np).map(|j| p.shapes.rotor(j)).fold(0.0, f64::max);
        let radial_bound = (0..k).map(|i| basis.radial.column(i).amax()).collect();
        let nr = (n - 3) / 3;
        let row_of = |w: &dyn Fn(usize) -> Option<f64>, dofs: &dyn Fn(usize) -> usize| {
            let mut f = vec![0.0; n];
            for i in 0..nr {
                if let Some(x) = w(i) {
                    f[dofs(i)] += x;
                }
            }
            let mut out = vec![0.0; k];
            basis.restrict(&f, &mut out);
            out
        };
        let angle = |i: usize| -2.0 * 2.0 * std::f64::consts::PI * i as f64 / nr as f64;
        let probe = p.pole_node(p.probe_pole);
        let out_rows = [
            row_of(&|_| Some(1.0 / nr as f64), &dof::u),
            row_of(&|i| Some(angle(i).cos()), &dof::u),
            row_of(&|i| Some(angle(i).sin()), &dof::u),
            row_of(&|i| (i == probe).then_some(1.0), &dof::u),
            row_of(&|i| (i == probe).then_some(1.0), &dof::v),
        ];
        let mut pole_rows = DMatrix::zeros(2 * np, k);
        pole_rows.rows_mut(0, np).copy_from(&basis.radial);
        pole_rows.rows_mut(np, np).copy_from(&basis.faces);
        Reduction {
            out_rows,
            pole_rows: Dense::new(&pole_rows),
            static_gap: p.stator_radius - stator - p.pole_face_radius - rotor,
            radial_bound,
            stator_offset: p.eccentricity[0].hypot(p.eccentricity[1]),
            active: false,
            ops: None,
            galerkin: false,
            work: OpsWork::default(),
            point: Point::zeros(n, m),
            full_r: DVector::zeros(n + m),
            col: DVector::zeros(n),
            proj: DVector::zeros(k),
            pole_u: vec![0.0; np],
            jm: DMatrix::zeros(k, k),
            lu: Vec::new(),
            lu_rows: Vec::new(),
            inv: Dense::default(),
            piv: Vec::new(),
            dim: 0,
            rhs: Vec::new(),
            hub_tangent: None,
            film: DVector::zeros(0),
            basis: Arc::new(basis),
        }
    }

    /// The reduced state of the physical state `s` (z = Pq, exact on span T).
    fn project(&self, s: &State) -> State {
        let b = &self.basis;
        let mut z = State::zeros(b.dim(), s.y.len());
        z.t = s.t;
        z.theta = s.theta;
        b.project(s.x.q.as_slice(), z.x.q.as_mut_slice());
        b.project(s.x.v.as_slice(), z.x.v.as_mut_slice());
        b.project(s.x.a.as_slice(), z.x.a.as_mut_slice());
        z.y.copy_from(&s.y);
        z.yd.copy_from(&s.yd);
        z
    }

    /// The physical state T z of the reduced state `z`.
    fn expand(&self, z: &State) -> State {
        let b = &self.basis;
        let mut s = State::zeros(b.n, z.y.len());
        s.t = z.t;
        s.theta = z.theta;
        b.expand(z.x.q.as_slice(), s.x.q.as_mut_slice());
        b.expand(z.x.v.as_slice(), s.x.v.as_mut_slice());
        b.expand(z.x.a.as_slice(), s.x.a.as_mut_slice());
        s.y.copy_from(&z.y);
        s.yd.copy_from(&z.yd);
        s
    }

    /// The physical point of the reduced point `p` into `self.point`.
    fn expand_point(&mut self, p: &Point) {
        let b = &self.basis;
        let f = &mut self.point;
        f.t = p.t;
        f.theta = p.theta;
        f.omega_ref = p.omega_ref;
        f.u = p.u;
        b.expand(p.q.as_slice(), f.q.as_mut_slice());
        b.expand(p.v.as_slice(), f.v.as_mut_slice());
        b.expand(p.a.as_slice(), f.a.as_mut_slice());
        f.y.copy_from(&p.y);
        f.yd.copy_from(&p.yd);
    }

    /// The operators of the speed model `speed` (projected again when its excitation or
    /// reference speed changed).
    fn refresh_ops(&mut self, speed: &SpeedModel) {
        let of = (speed.excitation, speed.omega_ref);
        if self.ops.as_ref().is_none_or(|o| o.of != of) {
            self.ops = Some(Arc::new(ReducedOps::new(speed, &self.basis)));
        }
    }

    /// w̄ at the reduced displacement z.
    fn mean_face(&self, z: &DVector<f64>) -> f64 {
        self.basis.face_mean.dot(z)
    }
}

/// In-place LU factorisation with partial pivoting of the column-major n × n matrix `a`, the
/// row interchanges into `piv`; `Err((row, pivot))` when a pivot is not above `tol`.
fn lu_in_place(a: &mut [f64], n: usize, piv: &mut [usize], tol: f64) -> Result<(), (usize, f64)> {
    for c in 0..n {
        let (mut p, mut big) = (c, a[c + c * n].abs());
        for i in c + 1..n {
            let x = a[i + c * n].abs();
            if x > big {
                (p, big) = (i, x);
            }
        }
        piv[c] = p;
        if big.partial_cmp(&tol) != Some(std::cmp::Ordering::Greater) {
            return Err((c, a[p + c * n]));
        }
        if p != c {
            for j in 0..n {
                a.swap(c + j * n, p + j * n);
            }
        }
        let d = a[c + c * n];
        for i in c + 1..n {
            a[i + c * n] /= d;
        }
        let (left, right) = a.split_at_mut((c + 1) * n);
        let lcol = &left[c * n + c + 1..c * n + n];
        for j in 0..n - c - 1 {
            let col = &mut right[j * n..(j + 1) * n];
            let f = col[c];
            if f != 0.0 {
                for (x, &l) in col[c + 1..].iter_mut().zip(lcol) {
                    *x -= l * f;
                }
            }
        }
    }
    Ok(())
}

/// Solve with the factorisation of [`lu_in_place`] given row by row (`rows`: its transpose,
/// row i of L\U contiguous): `b` becomes A⁻¹b, by one [`dot`] per row and triangle.
fn lu_solve(rows: &[f64], n: usize, piv: &[usize], b: &mut [f64]) {
    for c in 0..n {
        b.swap(c, piv[c]);
    }
    for i in 1..n {
        let (done, rest) = b.split_at_mut(i);
        rest[0] -= dot(&rows[i * n..i * n + i], done);
    }
    for i in (0..n).rev() {
        let (head, tail) = b.split_at_mut(i + 1);
        let s = dot(&rows[i * n + i + 1..(i + 1) * n], tail);
        head[i] = (head[i] - s) / rows[i * n + i];
    }
}

/// The transpose of the column-major n × n `a` into `out`.
fn transpose_into(a: &[f64], n: usize, out: &mut Vec<f64>) {
    out.resize(n * n, 0.0);
    for j in 0..n {
        for i in 0..n {
            out[i * n + j] = a[i + j * n];
        }
    }
}

/// The reduced equations of a [`RimSim`] for the stepper.
struct Reduced<'a> {
    sim: &'a mut RimSim,
    red: &'a mut Reduction,
}

/// Whether the projected operators give the residual and tangent: built, not asked for the
/// Galerkin reference.
fn by_operators(red: &Reduction) -> bool {
    red.ops.is_some() && !red.galerkin
}

/// The tilting-pad films' generalised force at the reduced point (hub rows and rotor slot,
/// physical coordinates of z: [`RimNonlinear::speed_force_into`] without the Maxwell part), its
/// tangent into `tangent` (a ring-arrow matrix whose hub block is the one used), the force
/// into `out` (resized to z's length once); false without bearings (`out` untouched).
fn film_force(
    sim: &RimSim,
    p: &Point,
    d: &Drive,
    tangent: Option<(&mut RingArrow<f64>, f64, f64, bool)>,
    out: &mut DVector<f64>,
) -> Result<bool, String> {
    match sim.active_nonlinear().filter(|nl| !nl.bearings.is_empty()) {
        None => Ok(false),
        Some(nl) => nl
            .speed_force_into(
                &sim.model.p,
                &p.q,
                &p.v,
                p.theta,
                d.omega_s + p.v[SLOT],
                sim.field_of(d),
                tangent,
                false,
                out,
            )
            .map(|()| true),
    }
}

/// The Maxwell remainder of [`RimNonlinear::speed_force`] on the reduced coordinates, pole by
/// pole through the pole rows: the gaps δ_j from the hub and [`RimBasis::radial`], the
/// remainder r_j = F_j(δ_j) − e²(k_m δ_j + F_pre) on Tᵀc_j ([`RimBasis::pulls`]) and its torque
/// −r_j ∂δ_j/∂Θ on the slot. Subtracted from `out` (the residual is R_speed − R) when given;
/// with `tangent = Some(c_q)` its tangent −c_q ∂R/∂z (the slot's Θ column included) added into
/// `red.jm`. Nothing without the Maxwell law.
fn maxwell_force(
    sim: &RimSim,
    red: &mut Reduction,
    z: &[f64],
    theta: f64,
    excitation: f64,
    mut out: Option<&mut [f64]>,
    tangent: Option<f64>,
) -> Result<(), String> {
    let p = &sim.model.p;
    let Some(mx) = &p.maxwell else {
        return Ok(());
    };
    let e2 = excitation * excitation;
    let Reduction { basis, pole_u, jm, .. } = red;
    let k = basis.dim();
    pole_u.fill(0.0);
    add_mul(&basis.radial, z, pole_u);
    let pulls = basis.pulls.as_slice();
    let u = &*pole_u;
    let mut err = None;
    magnetic::gaps_with_slopes_of(
        p,
        [z[dof::XI], z[dof::ETA]],
        |j| u[j],
        theta,
        |j, [gap, g1, g2]| {
            if err.is_some() {
                return;
            }
            let (f, df) = match mx.pole_force(gap, excitation) {
                Ok(x) => x,
                Err(_) => {
                    let alpha = (magnetic::pole_angle(p, j) + theta).rem_euclid(2.0 * std::f64::consts::PI);
                    err = Some(format!(
                        "rotor-stator contact: air gap {gap:.4e} m at pole {} (stator angle {alpha:.4} rad)",
                        j + 1
                    ));
                    return;
                }
            };
            let rj = f - e2 * (p.mag_k_radial * gap + p.mag_preload);
            let sj = df - e2 * p.mag_k_radial;
            let c = &pulls[j * k..(j + 1) * k];
            if let Some(o) = out.as_deref_mut() {
                for (oi, ci) in o.iter_mut().zip(c) {
                    *oi -= rj * ci;
                }
                o[SLOT] += rj * g1;
            }
            if let Some(cq) = tangent {
                // ∂δ_j/∂z = −Tᵀc_j: c_q s_j (Tᵀc_j)(Tᵀc_j)ᵀ, the slot row and Θ column −c_q s_j δ′_j Tᵀc_j
                let js = jm.as_mut_slice();
                for (col, &cc) in c.iter().enumerate() {
                    let f = cq * sj * cc;
                    for (x, &cr) in js[col * k..(col + 1) * k].iter_mut().zip(c) {
                        *x += f * cr;
                    }
                }
                for (i, &ci) in c.iter().enumerate() {
                    jm[(SLOT, i)] += -cq * sj * g1 * ci;
                    jm[(i, SLOT)] += -cq * sj * g1 * ci;
                }
                jm[(SLOT, SLOT)] += cq * (sj * g1 * g1 + rj * g2);
            }
        },
    );
    err.map_or(Ok(()), Err)
}

/// The powers of the ledger and the pull state (s, V₁) at the reduced state `s`.
fn reduced_powers(sim: &RimSim, red: &mut Reduction, s: &State) -> (Powers, (f64, f64)) {
    red.refresh_ops(&sim.speed);
    let Reduction { ops, work, basis, .. } = red;
    let ops = ops.as_deref().expect("refreshed");
    let z = &s.x;
    let u = sim.path.at_time(s.t);
    // the forces' drive (the coupling's values without the Jacobian only a tangent needs)
    let (d, c) = sim.drive_from_with(basis.face_mean.dot(&z.q), z.q[SLOT], z.v[SLOT], &s.y, &u, true);
    let mut pw = ops.powers(&sim.speed, z.q.as_slice(), z.v.as_slice(), &d, work);
    if let Some(nl) = sim.active_nonlinear() {
        // the film acts on the hub, whose coordinates z shares with the physical state
        pw.dissipated -= nl.film_power(&sim.model.p, &z.q, &z.v, s.theta, d.omega_s + z.v[SLOT]);
    }
    let pull = match &c {
        Some(c) => (c.pull, ops.pull_potential(z.q.as_slice(), s.theta, work)),
        None => (sim.speed.excitation * sim.speed.excitation, 0.0),
    };
    (pw, pull)
}

/// [`Dynamics::admissible`] of the reduced state `s`: the air gap of every pole from the hub
/// coordinates and the pole rows of T, the journal inside the bearing maps.
fn reduced_admissible(sim: &RimSim, red: &mut Reduction, s: &State) -> Result<(), String> {
    let z = &s.x.q;
    let p = &sim.model.p;
    // every gap is at least the static bound less |e_s| + |h| + max_j |u_j| (the rows' bound):
    // the pole rows are formed only when that bound does not keep the gaps open
    let ring = z
        .as_slice()
        .iter()
        .zip(&red.radial_bound)
        .fold(0.0, |acc, (x, b)| acc + x.abs() * b);
    let bound = red.static_gap - red.stator_offset - z[dof::XI].hypot(z[dof::ETA]) - ring;
    let closed = if bound > 1e-6 * p.air_gap() {
        None
    } else {
        red.pole_u.fill(0.0);
        add_mul(&red.basis.radial, z.as_slice(), &mut red.pole_u);
        let u = &red.pole_u;
        magnetic::first_closed_gap_of(p, &sim.work.poles, [z[dof::XI], z[dof::ETA]], |j| u[j], s.theta)
    };
    if let Some((g, a)) = closed {
        return Err(format!(
            "rotor-stator contact: air gap {g:.4e} m at stator angle {a:.4} rad; the linear model is not valid"
        ));
    }
    match sim.active_nonlinear() {
        Some(nl) => nl.check_range(z, Dynamics::reference_speed(sim) + s.x.v[SLOT]),
        None => Ok(()),
    }
}

/// The outputs of the flexible rim (`rim_outputs` of the physical state T z, to round-off)
/// read off the reduced state `s` directly: the hub's and the rotor's outputs from their
/// coordinates (physical in z), each pole's gap and face through its rows of T, the ring's
/// expansion, ovality and probe through the output rows ([`Reduction`]) — the ring is never
/// reconstructed.
fn reduced_outputs(sim: &RimSim, red: &Reduction, s: &State) -> Outputs {
    let (model, speed, poles) = (&sim.model, &sim.speed, &sim.work.poles[..]);
    let p = &model.p;
    let (z, zd, angle) = (s.x.q.as_slice(), s.x.v.as_slice(), s.theta);
    let u = sim.path.at_time(s.t);
    let w_mean = red.mean_face(&s.x.q);
    // the forces' drive (the coupling's values without the Jacobian only a tangent needs)
    let (d, c) = sim.drive_from_with(w_mean, z[SLOT], zd[SLOT], &s.y, &u, true);
    let field = sim.field_of(&d);
    let omega = d.omega_s + zd[SLOT];
    let (cs, sn) = (angle.cos(), angle.sin());
    let rot = |a: f64, b: f64| (cs * a - sn * b, sn * a + cs * b);
    let (xb, yb) = rot(z[dof::XI], z[dof::ETA]);
    // stator-frame hub velocity R(Θ)(ḣ + Ω S h)
    let (vx, vy) = rot(zd[dof::XI] - omega * z[dof::ETA], zd[dof::ETA] + omega * z[dof::XI]);
    // the tangential force of pole j from its face w_j (and rate) as the speed model's law
    let rp = speed.face_radius;
    let np = p.pole_count;
    let law = speed.has_tangential(&d).then_some(d.electrical);
    let psi = wrap_lead(z[SLOT], speed.pole_law.pole_pairs);
    // every pole's radial displacement u_j and face w_j (and the faces' rates ẇ_j with Paper
    // B's law) by one product with the pole rows (an output's allocation, not a step's)
    let (mut rows, mut rates) = (vec![0.0; 2 * np], Vec::new());
    if matches!(law, Some(None)) {
        rates.resize(2 * np, 0.0);
        red.pole_rows.mul2(z, zd, &mut rows, &mut rates);
    } else {
        red.pole_rows.mul(z, &mut rows, false);
    }
    let (u_pole, faces) = rows.split_at(np);
    let tangential = |j: usize| -> f64 {
        match law {
            None => 0.0,
            Some(Some(e)) => -(e.torque / np as f64 + e.stiffness / rp * (faces[j] - e.w_mean)) / rp,
            Some(None) => {
                -speed
                    .pole_law
                    .torque(psi + faces[j] / rp, zd[SLOT] + rates[np + j] / rp)
                    / rp
            }
        }
    };
    let (mut fx, mut fy, mut sum_t) = (0.0, 0.0, 0.0);
    let (mut gmin, mut amin) = (f64::INFINITY, 0.0);
    let e = magnetic::rotating_eccentricity(p, angle);
    for (j, (pole, &u_j)) in poles.iter().zip(u_pole).enumerate() {
        let (gap, at) = magnetic::gap_of(p, *pole, j, e, [z[dof::XI], z[dof::ETA]], u_j, angle);
        let er = pole.er;
        let et = [-er[1], er[0]];
        let fr = magnetic::radial_force(p, gap, field);
        let ft = tangential(j);
        fx += fr * er[0] + ft * et[0];
        fy += fr * er[1] + ft * et[1];
        sum_t += ft;
        if gap < gmin {
            (gmin, amin) = (gap, at);
        }
    }
    let (ux, uy) = rot(fx, fy);
    let [expansion, ov_re, ov_im, probe_u, probe_v] = red.out_rows.each_ref().map(|r| dot(r, z));
    let nr = (red.basis.n - 3) / 3;
    let lead = wrap_lead(z[SLOT], np as f64 / 2.0);
    let t_el = -p.pole_face_radius * sum_t;
    let pp = speed.pole_law.pole_pairs;
    let mut o = Outputs {
        shaft_x: xb + p.eccentricity[0],
        shaft_y: yb + p.eccentricity[1],
        speed: omega,
        angle,
        load_angle: pp * (wrap_lead(z[SLOT], pp) + w_mean / rp),
        bearing_fx: -p.bearing_k * xb - p.bearing_c * vx,
        bearing_fy: -p.bearing_k * yb - p.bearing_c * vy,
        ump_fx: ux,
        ump_fy: uy,
        airgap_min: gmin,
        airgap_min_angle: amin,
        rim_expansion: expansion,
        rim_ovality: 2.0 * ov_re.hypot(ov_im) / nr as f64,
        pole_dr: probe_u,
        // relative to the stator field: hub-relative v plus the hub's lead R ψ (one pole pitch)
        pole_dalpha: probe_v + p.rim_radius * lead,
        t_el,
        p_el: t_el * omega,
        ..Outputs::default()
    };
    if let Some(nl) = sim.active_nonlinear() {
        // the films act on the hub, whose coordinates z shares with the physical state
        nl.patch_outputs(&s.x.q, &s.x.v, angle, omega, &mut o);
    }
    if let (Some(el), Some(c)) = (&sim.elec, &c) {
        o.set_electrical(&el.machine.outputs(&[s.y[0], s.y[1], s.y[2]], c));
    }
    o
}

impl Reduced<'_> {
    /// The mechanical block of the reduced tangent into `red.jm` from the projected operators
    /// ([`ReducedOps::effective_into`], the film's hub block added), and the electrical border.
    fn tangent_by_operators(
        &mut self,
        p: &Point,
        c: &Coefficients,
    ) -> Result<Option<super::electrical::Border>, String> {
        let sim = &*self.sim;
        let red = &mut *self.red;
        let (d, cp) = sim.drive_from(red.mean_face(&p.q), p.q[SLOT], p.v[SLOT], &p.y, &PathAt::decode(&p.u));
        let ops = red.ops.as_deref().expect("operators");
        ops.effective_into(
            &sim.speed,
            p.q.as_slice(),
            p.v.as_slice(),
            p.a.as_slice(),
            &d,
            [c.a, c.v, c.q],
            &mut red.jm,
            &mut red.work,
        );
        if sim.active_nonlinear().is_some_and(|nl| !nl.bearings.is_empty()) {
            // the film's tangent lives on the hub rows and columns (ξ, η, ψ), shared with z
            let ra = red.hub_tangent.get_or_insert_with(|| RingArrow::zeros(3));
            ra.hh.fill(0.0);
            film_force(sim, p, &d, Some((ra, c.q, c.v, true)), &mut red.film)?;
            for i in 0..3 {
                for j in 0..3 {
                    red.jm[(i, j)] += ra.hh[(i, j)];
                }
            }
        }
        maxwell_force(sim, red, p.q.as_slice(), p.theta, sim.field_of(&d), None, Some(c.q))?;
        Ok(cp.map(|cp| {
            red.expand_point(p);
            sim.border(&red.point, c, &cp)
        }))
    }

    /// The reduced tangent TᵀJT of the full tangent (every law's, the state forces included)
    /// into `red.jm`, and the projected electrical border.
    fn tangent_by_projection(
        &mut self,
        p: &Point,
        c: &Coefficients,
    ) -> Result<Option<super::electrical::Border>, String> {
        self.red.expand_point(p);
        let red = &mut *self.red;
        let at = &red.point;
        let sim = &*self.sim;
        let (d, cp) = sim.drive_with(&at.q, &at.v, &at.y, &PathAt::decode(&at.u));
        let mut eff = sim.speed.effective(&at.q, &at.v, &at.a, &d, [c.a, c.v, c.q]);
        sim.state_force(&at.q, &at.v, at.theta, &d, Some((&mut eff, c.q, c.v, true)))?;
        let basis = &red.basis;
        let k = basis.dim();
        let border = cp.as_ref().map(|cp| sim.border(at, c, cp));
        // W = E T column by column (E is ring-arrow), then TᵀW
        let mut w = DMatrix::zeros(basis.n, k);
        for col in 0..k {
            basis.column_into(col, red.col.as_mut_slice());
            eff.mul_into(red.col.as_slice(), w.column_mut(col).as_mut_slice());
        }
        red.jm.copy_from(&basis.restrict_matrix(&w));
        Ok(border)
    }

    /// The bordered reduced tangent [J_m TᵀB; CT D] as a dense matrix (of `red.jm` and the
    /// physical border), into `red.lu`; its size.
    fn assemble(&mut self, border: Option<&super::electrical::Border>) -> usize {
        let red = &mut *self.red;
        let k = red.basis.dim();
        let extra = border.map_or(0, |b| b.0.len());
        let nn = k + extra;
        red.lu.resize(nn * nn, 0.0);
        red.piv.resize(nn, 0);
        red.rhs.resize(nn, 0.0);
        for j in 0..k {
            red.lu[j * nn..j * nn + k].copy_from_slice(&red.jm.as_slice()[j * k..(j + 1) * k]);
        }
        if let Some((b, rows, dm)) = border {
            for (e, bc) in b.iter().enumerate() {
                red.basis.restrict(bc.as_slice(), red.proj.as_mut_slice());
                red.lu[(k + e) * nn..(k + e) * nn + k].copy_from_slice(red.proj.as_slice());
            }
            for (e, row) in rows.iter().enumerate() {
                red.basis.restrict(row.as_slice(), red.proj.as_mut_slice());
                for j in 0..k {
                    red.lu[k + e + j * nn] = red.proj[j];
                }
            }
            for i in 0..extra {
                for j in 0..extra {
                    red.lu[k + i + (k + j) * nn] = dm[(i, j)];
                }
            }
        }
        nn
    }

    /// The bordered reduced tangent at `p` as a matrix (by the operators or by projection).
    #[cfg(test)]
    fn tangent_matrix(&mut self, p: &Point, c: &Coefficients, operators: bool) -> DMatrix<f64> {
        let border = if operators {
            self.tangent_by_operators(p, c)
        } else {
            self.tangent_by_projection(p, c)
        }
        .unwrap();
        let nn = self.assemble(border.as_ref());
        DMatrix::from_column_slice(nn, nn, &self.red.lu[..nn * nn])
    }
}

impl Dynamics for Reduced<'_> {
    fn rotor_slot(&self) -> Option<usize> {
        Some(SLOT)
    }

    fn reference_speed(&self) -> f64 {
        Dynamics::reference_speed(self.sim)
    }

    /// The full rim's inputs at t: the reduced equations read them from the point as the
    /// full ones do, so that a kept tangent is a function of its point alone.
    fn inputs_at(&self, t: f64) -> PointInputs {
        Dynamics::inputs_at(self.sim, t)
    }

    fn residual(&mut self, p: &Point) -> Result<DVector<f64>, String> {
        let mut out = DVector::zeros(p.q.len() + p.y.len());
        self.residual_into(p, &mut out)?;
        Ok(out)
    }

    /// By the projected operators ([`ReducedOps::residual_into`], less the film's force on the
    /// hub) and the electrical rows at the drive of (w̄, ψ, slip); with the Maxwell law
    /// Tᵀ R(Tz) of the full residual.
    fn residual_into(&mut self, p: &Point, out: &mut DVector<f64>) -> Result<(), String> {
        let k = self.red.basis.dim();
        let sim = &*self.sim;
        if by_operators(self.red) {
            let red = &mut *self.red;
            // the forces' drive (the coupling's values without the Jacobian only a tangent needs)
            let u = PathAt::decode(&p.u);
            let (d, c) = sim.drive_from_with(red.mean_face(&p.q), p.q[SLOT], p.v[SLOT], &p.y, &u, true);
            let ops = red.ops.as_deref().expect("operators");
            ops.residual_into(
                &sim.speed,
                p.q.as_slice(),
                p.v.as_slice(),
                p.a.as_slice(),
                p.theta,
                &d,
                out.as_mut_slice(),
                &mut red.work,
            );
            if film_force(sim, p, &d, None, &mut red.film)? {
                for i in 0..k {
                    out[i] -= red.film[i];
                }
            }
            maxwell_force(
                sim,
                red,
                p.q.as_slice(),
                p.theta,
                sim.field_of(&d),
                Some(&mut out.as_mut_slice()[..k]),
                None,
            )?;
            if let Some(c) = &c {
                RimSim::electrical_rows(out, k, &p.yd, c);
            }
            return Ok(());
        }
        self.red.expand_point(p);
        let red = &mut *self.red;
        self.sim.residual_into(&red.point, &mut red.full_r)?;
        let n = red.basis.n;
        red.basis
            .restrict(&red.full_r.as_slice()[..n], &mut out.as_mut_slice()[..k]);
        out.as_mut_slice()[k..].copy_from_slice(&red.full_r.as_slice()[n..]);
        Ok(())
    }

    /// J_red = Tᵀ J T (and the projected electrical border), factorised in place.
    fn factorise(&mut self, p: &Point, c: &Coefficients) -> Result<(), String> {
        self.red.dim = 0;
        let border = if by_operators(self.red) {
            self.tangent_by_operators(p, c)?
        } else {
            self.tangent_by_projection(p, c)?
        };
        let nn = self.assemble(border.as_ref());
        let red = &mut *self.red;
        let scale = red.lu.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(f64::MIN_POSITIVE);
        lu_in_place(&mut red.lu, nn, &mut red.piv, PIVOT_TOLERANCE * scale)
            .map_err(|(i, u)| format!("reduced effective matrix: singular (pivot {u:e} at row {i})"))?;
        transpose_into(&red.lu, nn, &mut red.lu_rows);
        // the inverse's leading block column by column: the tangent is kept across many
        // solves (usually across communication steps), a product with it is cheaper than the
        // two triangular solves
        let n = p.q.len() + p.y.len();
        red.inv.resize(n, n);
        for j in 0..n {
            let b = &mut red.rhs[..nn];
            b.fill(0.0);
            b[j] = 1.0;
            lu_solve(&red.lu_rows, nn, &red.piv, b);
            red.inv.column_mut(j).copy_from_slice(&b[..n]);
        }
        red.dim = nn;
        Ok(())
    }

    fn solve(&mut self, r: &DVector<f64>) -> Result<DVector<f64>, String> {
        let mut x = r.clone();
        self.solve_in_place(&mut x)?;
        Ok(x)
    }

    fn solve_in_place(&mut self, r: &mut DVector<f64>) -> Result<(), String> {
        let red = &mut *self.red;
        let nn = red.dim;
        if nn == 0 {
            return Err("no factorised tangent".into());
        }
        let n = r.len();
        if red.inv.shape() != (n, n) {
            return Err("reduced tangent: right-hand side of another size".into());
        }
        red.inv.mul(r.as_slice(), &mut red.rhs[..n], false);
        r.as_mut_slice().copy_from_slice(&red.rhs[..n]);
        Ok(())
    }

    fn admissible(&mut self, s: &State) -> Result<(), String> {
        reduced_admissible(self.sim, self.red, s)
    }

    /// The drift measure is the speed, a physical coordinate of both models.
    fn drift(&self, q: &DVector<f64>, v: &DVector<f64>) -> Option<(f64, f64)> {
        self.sim.drift(q, v)
    }

    /// The energy ledger on the reduced state ([`ReducedOps::powers`]).
    fn accepted(&mut self, h: f64, _from: &State, to: &State) {
        let (p1, pull1) = reduced_powers(self.sim, self.red, to);
        self.sim.account(h, p1, pull1);
    }
}

impl RimSim {
    /// Reduce the rim to `modes` fixed-interface modes with static correction ([`RimBasis`],
    /// at the speed model of the parameters); `None`: the full model.
    pub fn with_reduction(mut self, modes: Option<usize>) -> Result<Self, SimError> {
        self.reduction = match modes {
            None => None,
            Some(r) => {
                let basis = RimBasis::new(&self.speed, &self.model.p, r).map_err(|e| {
                    SimError::Param(crate::params::ParamError::Inconsistent(format!(
                        "rim.reduction = modal: {e}"
                    )))
                })?;
                Some(Box::new(Reduction::new(basis, &self.model.p, self.m())))
            }
        };
        Ok(self)
    }

    /// Evaluate the reduced residual as the projection Tᵀ R(Tz) of the full one at every
    /// iteration instead of by the projected operators (the reference they are checked
    /// against; slower).
    pub fn with_galerkin_residual(mut self) -> Self {
        if let Some(r) = self.reduction.as_mut() {
            r.galerkin = true;
        }
        self
    }

    /// The reduction basis, when the rim is reduced.
    pub fn reduction_basis(&self) -> Option<&RimBasis> {
        self.reduction.as_ref().map(|r| &*r.basis)
    }

    /// Whether the integrated state holds the reduced coordinates.
    #[cfg(test)]
    pub(super) fn state_is_reduced(&self) -> bool {
        self.reduction.as_ref().is_some_and(|r| r.active)
    }

    /// The number of second-order coordinates of the integrated state: the reduced DOFs of a
    /// reduced rim, the physical ones otherwise.
    pub(super) fn state_dofs(&self) -> usize {
        self.reduction.as_ref().map_or(self.model.ndof(), |r| r.basis.dim())
    }

    /// The physical state (hub-frame q = T z of a reduced rim, reconstructed; the state itself
    /// otherwise).
    pub fn physical_state(&self) -> Cow<'_, State> {
        match &self.reduction {
            Some(r) if r.active => Cow::Owned(r.expand(&self.int.state)),
            _ => Cow::Borrowed(&self.int.state),
        }
    }

    /// Write the integration (the reduced rim's in its reduced coordinates, a physical state
    /// not yet projected projected here).
    pub(super) fn save_integration(&self, w: &mut crate::bytes::Writer) {
        match &self.reduction {
            Some(r) if !r.active => {
                r.project(&self.int.state).save(w);
                self.int.stepper.save(w);
            }
            _ => self.int.save(w),
        }
    }

    /// The outputs of a reduced rim's state from its reduced coordinates ([`reduced_outputs`];
    /// `None`: the state is physical).
    pub(super) fn reduced_outputs_now(&self) -> Option<Outputs> {
        let r = self.reduction.as_ref().filter(|r| r.active)?;
        Some(reduced_outputs(self, r, &self.int.state))
    }

    /// The physical displacements and rates (T z, T ż) of a reduced rim's state (`None`: the
    /// state is physical).
    pub(super) fn physical_qv(&self) -> Option<(DVector<f64>, DVector<f64>)> {
        let r = self.reduction.as_ref().filter(|r| r.active)?;
        let (b, z) = (&r.basis, &self.int.state.x);
        let (mut q, mut v) = (DVector::zeros(b.n), DVector::zeros(b.n));
        b.expand(z.q.as_slice(), q.as_mut_slice());
        b.expand(z.v.as_slice(), v.as_mut_slice());
        Some((q, v))
    }

    /// A physical state becomes the integrated one (the reduced rim leaves its coordinates
    /// until the next consistent start or step projects it).
    pub(super) fn set_physical_state(&mut self, s: State) {
        if let Some(r) = self.reduction.as_mut() {
            r.active = false;
        }
        self.int.state = s;
    }

    /// The reduced rim enters its coordinates: the physical state set up by the start (or
    /// given by [`RimSim::set_state`], an analysis) is projected, z = Pq (exact on span T),
    /// once.
    fn enter_reduced(&mut self) {
        if let Some(r) = self.reduction.as_mut() {
            if !r.active {
                self.int.state = r.project(&self.int.state);
                r.active = true;
            }
        }
    }

    /// w̄ of the integrated state (either coordinates).
    pub(super) fn mean_face_now(&self) -> f64 {
        let q = &self.int.state.x.q;
        match &self.reduction {
            Some(r) if r.active => r.mean_face(q),
            _ => self.speed.mean_face(q),
        }
    }

    /// The ledger's powers and pull state at the integrated state (either coordinates).
    pub(super) fn powers_now(&mut self) -> (Powers, Option<(f64, f64)>) {
        match self.reduction.take() {
            Some(mut red) if red.active => {
                let st = std::mem::take(&mut self.int.state);
                let (pw, pull) = reduced_powers(self, &mut red, &st);
                self.int.state = st;
                self.reduction = Some(red);
                (pw, Some(pull))
            }
            red => {
                self.reduction = red;
                let st = std::mem::take(&mut self.int.state);
                let (d, c) = self.drive_forces_at(&st.x.q, &st.x.v, &st.y, st.t);
                let pw = self.powers_at(&st.x.q, &st.x.v, st.theta, &d);
                let pull = self.pull_state_of(c.as_ref(), &st.x.q, st.theta);
                self.int.state = st;
                (pw, Some(pull))
            }
        }
    }

    /// [`Dynamics::admissible`] of the integrated state (either coordinates).
    pub(super) fn admissible_state(&mut self) -> Result<(), String> {
        match self.reduction.take() {
            Some(mut red) if red.active => {
                let st = std::mem::take(&mut self.int.state);
                let r = reduced_admissible(self, &mut red, &st);
                self.int.state = st;
                self.reduction = Some(red);
                r
            }
            red => {
                self.reduction = red;
                self.admissible_now()
            }
        }
    }

    /// Run `f` on the reduced equations with the integrated (reduced) state.
    pub(super) fn with_reduced<T>(
        &mut self,
        f: impl FnOnce(&mut Stepper, &mut dyn Dynamics, &mut State) -> T,
    ) -> Option<T> {
        self.enter_reduced();
        let mut red = self.reduction.take()?;
        red.refresh_ops(&self.speed);
        let mut int = std::mem::take(&mut self.int);
        let out = f(
            &mut int.stepper,
            &mut Reduced {
                sim: self,
                red: &mut red,
            },
            &mut int.state,
        );
        self.int = int;
        self.reduction = Some(red);
        Some(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tangent from the projected operators is TᵀJT of the full tangent (to round-off),
    /// with the salient-pole drive (prototype), Paper B's torque law (paper_b) and the
    /// tilting-pad film on the hub (prototype_tilting_pad).
    fn tangents_agree(preset: &str) {
        tangents_agree_with(preset, &[]);
    }

    fn tangents_agree_with(preset: &str, extra: &[(&str, f64)]) {
        let m = crate::machine::Machine::load(preset, None).unwrap();
        let mut v = m.resolved_values();
        for (k, x) in extra {
            v.set(k, *x);
        }
        for (k, x) in [
            ("rim.reduction", 1.0),
            ("unbalance.mass", 300.0),
            ("unbalance.radius", 4.0),
            // (on tilting pads an eccentric stator's pull of 1 mm is more than the full model's
            // start converges under: the films carry the rotor off-centre)
            (
                "stator.eccentricity_x",
                if preset == "prototype_tilting_pad" { 0.0 } else { 1e-3 },
            ),
        ] {
            v.set(k, x);
        }
        let mut s = build_rim(&m, &v, SolverSettings::from_values(&v).unwrap()).unwrap();
        let inputs = Inputs {
            t_hyd: 5e6,
            ..Inputs::DEFAULT
        };
        s.initialize(0.0, &inputs).unwrap();
        for _ in 0..20 {
            s.step(1e-3, &inputs).unwrap();
        }
        assert!(s.state_is_reduced());
        let mut red = s.reduction.take().unwrap();
        let z = s.int.state.clone();
        let p = Point::of_state(&s, &z, z.theta);
        let c = crate::solver::stepper::Scheme::default().coefficients(1e-3);
        let mut r = Reduced {
            sim: &mut s,
            red: &mut red,
        };
        let a = r.tangent_matrix(&p, &c, true);
        let b = r.tangent_matrix(&p, &c, false);
        let err = (&a - &b).amax() / b.amax();
        assert!(
            err < 1e-12,
            "{preset}: operators' tangent off by {err:e} of its largest entry"
        );
        // and entry by entry where the entries matter
        for i in 0..a.nrows() {
            for j in 0..a.ncols() {
                assert!(
                    (a[(i, j)] - b[(i, j)]).abs() <= 1e-9 * b[(i, j)].abs() + 1e-12 * b.amax(),
                    "{preset}: entry ({i}, {j}) {:e} against {:e}",
                    a[(i, j)],
                    b[(i, j)]
                );
            }
        }
        // the residual by the operators is Tᵀ R(Tz), at the point with its acceleration removed
        // (on the trajectory the residual is round-off of the terms that cancel in it)
        let mut p = p;
        p.a.fill(0.0);
        p.yd.fill(0.0);
        let fast = r.residual(&p).unwrap();
        r.red.galerkin = true;
        let reference = r.residual(&p).unwrap();
        let scale = reference.amax();
        let err = (&fast - &reference).amax() / scale;
        assert!(
            err < 1e-10,
            "{preset}: operators' residual off by {err:e} of its largest entry"
        );
    }

    #[test]
    fn operators_tangent_is_the_projected_tangent_salient_pole() {
        tangents_agree("prototype");
    }

    #[test]
    fn operators_tangent_is_the_projected_tangent_paper_b() {
        tangents_agree("paper_b");
    }

    /// The Maxwell pole law through the pole rows.
    #[test]
    fn operators_tangent_is_the_projected_tangent_maxwell() {
        tangents_agree_with("prototype", &[("magnetic.model", 1.0)]);
    }

    #[test]
    fn operators_tangent_is_the_projected_tangent_tilting_pad() {
        tangents_agree("prototype_tilting_pad");
    }

    /// The outputs read off the reduced coordinates are those of the reconstructed physical
    /// state T z (`rim_outputs`) to round-off, every one of them: with the salient-pole drive
    /// and an eccentric stator (prototype), Paper B's torque law (paper_b), the Maxwell
    /// pole law and the tilting-pad films (prototype_tilting_pad).
    #[test]
    fn reduced_outputs_are_the_outputs_of_the_physical_state() {
        use crate::sim::outputs::OUTPUTS;
        for (preset, extra) in [
            ("prototype", &[("stator.eccentricity_x", 1e-3)][..]),
            ("paper_b", &[("stator.eccentricity_x", 1e-3)][..]),
            ("prototype", &[("magnetic.model", 1.0)][..]),
            ("prototype_tilting_pad", &[][..]),
        ] {
            let m = crate::machine::Machine::load(preset, None).unwrap();
            let mut v = m.resolved_values();
            for (k, x) in extra.iter().chain(&[
                ("rim.reduction", 1.0),
                ("unbalance.mass", 300.0),
                ("unbalance.radius", 4.0),
            ]) {
                v.set(k, *x);
            }
            let mut s = build_rim(&m, &v, SolverSettings::from_values(&v).unwrap()).unwrap();
            let inputs = Inputs {
                t_hyd: 5e6,
                ..Inputs::DEFAULT
            };
            s.initialize(0.0, &inputs).unwrap();
            let mut checked = 0;
            for step in 0..30 {
                s.step(1e-3, &inputs).unwrap();
                if step % 10 != 9 {
                    continue;
                }
                let fast = s.reduced_outputs_now().expect("reduced state");
                let (q, qd) = s.physical_qv().unwrap();
                let st = &s.int.state;
                let full = s.outputs_at_state(&q, &qd, &st.y, st.theta, st.t);
                for o in OUTPUTS {
                    let (a, b) = ((o.get)(&fast), (o.get)(&full));
                    // lengths to 1e-15 m, the rest relative to their value
                    assert!(
                        (a - b).abs() <= 1e-9 * b.abs() + 1e-15,
                        "{preset}: {} {a:e} against {b:e}",
                        o.name
                    );
                    checked += 1;
                }
                assert_eq!(fast.airgap_min_angle, full.airgap_min_angle, "{preset}: the same pole");
            }
            assert!(checked > 0);
        }
    }

    /// The in-place LU solves a dense system to round-off.
    #[test]
    fn the_dense_lu_solves() {
        let n = 7;
        let a = DMatrix::from_fn(n, n, |i, j| {
            ((i * 7 + j * 3) % 11) as f64 - 5.0 + if i == j { 20.0 } else { 0.0 }
        });
        let x = DVector::from_fn(n, |i, _| i as f64 - 2.5);
        let mut b = (&a * &x).as_slice().to_vec();
        let (mut lu, mut piv) = (a.as_slice().to_vec(), vec![0; n]);
        lu_in_place(&mut lu, n, &mut piv, 1e-14).unwrap();
        let mut rows = Vec::new();
        transpose_into(&lu, n, &mut rows);
        lu_solve(&rows, n, &piv, &mut b);
        let err = b.iter().zip(x.iter()).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(err < 1e-12, "{err:e}");
    }
}
