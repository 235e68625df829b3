//! Modes of the flexible-rim machine at an operating point, with a classification.
//!
//! State space ẏ = A y, y = (u, u̇), A = [0 I; −M⁻¹K −M⁻¹C] ([PaperB, eq. 30]) of the rotating-frame
//! matrices of [`crate::mechanics::rim`] — constant in time, so no "frozen-time" caveat (the
//! paper's periodic matrices, its §4.1, do not arise). Eigenvalues and eigenvectors by faer's
//! dense nonsymmetric eigendecomposition (nalgebra 0.35 gives no eigenvectors for
//! nonsymmetric matrices). Conventions as [`super::modes`]: natural frequency |λ|/2π, damped
//! frequency Im λ/2π, ζ = −Re λ/|λ|; real eigenvalues are reported as overdamped.
//!
//! # Classification
//! From the displacement part of the eigenvector:
//! - wave number n: the Fourier harmonic of the *absolute* rim motion (rim + hub translation,
//!   on every ring node) with the largest share; n = 1 is a translation, n = 0 a twist or
//!   breathing;
//! - n = 0: `hub_twist` (hub turning with the rim, |Rφ_R| ≥ ½ of the mean tangential motion) or
//!   `rim_twist` (the rim turning on its plates), or `ring_extensional` (breathing) when the
//!   radial part dominates;
//! - n = 1: `hub_translation` when the hub's amplitude exceeds the rim's own n = 1 motion,
//!   otherwise `rim_translation` (the rim moving on its plates);
//! - n ≥ 2: `ring_bending`, `ring_extensional` or `ring_shear` by the largest of the membrane,
//!   shear and bending strain energies of the rim;
//! - `rigid_body` for |λ| ≈ 0.
//!
//! Direction: the harmonic e^{±inθ} with the larger amplitude travels backward (+) or
//! forward (−) on the rotor for Im λ > 0; `standing` when both are within 20 % (and always
//! without rotation, where the pairs are degenerate and any combination is a mode). The
//! fixed-frame (stator) frequency of a travelling wave is |ω_r ± nΩ| (+ for forward on the
//! rotor); `direction` is the sense of travel seen from the stator (the Campbell-diagram
//! convention), `direction_rotor` the sense on the rotor.

use crate::mechanics::rim::pole::polar_basis;
use crate::mechanics::rim::{dof, RimMatrices, RimModel};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use serde::Serialize;

#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModesError {
    #[error("mass matrix is not positive definite")]
    Mass,
    #[error("eigendecomposition failed: {0}")]
    Eigen(String),
}

/// One mode of the flexible-rim machine.
#[derive(Clone, Debug, Serialize)]
pub struct RimMode {
    /// Damped frequency Im λ/2π in the rotating frame [Hz] (0 for real eigenvalues).
    pub frequency_hz: f64,
    pub natural_frequency_hz: f64,
    pub damping_ratio: f64,
    pub eigenvalue_re: f64,
    pub eigenvalue_im: f64,
    pub overdamped: bool,
    pub unstable: bool,
    /// rigid_body, hub_translation, rim_translation, hub_twist, rim_twist, ring_bending,
    /// ring_extensional, ring_shear.
    pub kind: String,
    pub wave_number: usize,
    /// forward, backward or standing, seen from the stator.
    pub direction: String,
    /// forward, backward or standing on the rotor.
    pub direction_rotor: String,
    /// Frequency seen from the stator [Hz].
    pub fixed_frame_frequency_hz: f64,
    /// Membrane share of the rim strain energy.
    pub membrane_fraction: f64,
    /// Share of the hub (translation and twist) in the mode's kinetic energy.
    pub hub_fraction: f64,
    #[serde(skip)]
    pub shape: DVector<Complex64>,
}

/// Dense state matrix A = [0 I; −M⁻¹K −M⁻¹C].
pub fn state_matrix(m: &DMatrix<f64>, c: &DMatrix<f64>, k: &DMatrix<f64>) -> Result<DMatrix<f64>, ModesError> {
    let n = m.nrows();
    let ch = m.clone().cholesky().ok_or(ModesError::Mass)?;
    let mk = ch.solve(k);
    let mc = ch.solve(c);
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
        for j in 0..n {
            a[(n + i, j)] = -mk[(i, j)];
            a[(n + i, n + j)] = -mc[(i, j)];
        }
    }
    Ok(a)
}

/// Eigenvalues and eigenvectors (columns) of a real matrix by faer.
pub fn eigen(a: &DMatrix<f64>) -> Result<(Vec<Complex64>, DMatrix<Complex64>), ModesError> {
    let n = a.nrows();
    let fa = faer::Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)]);
    let evd = fa.eigen().map_err(|e| ModesError::Eigen(format!("{e:?}")))?;
    let s = evd.S().column_vector();
    let u = evd.U();
    let vals = (0..n).map(|i| Complex64::new(s[i].re, s[i].im)).collect();
    let vecs = DMatrix::from_fn(n, n, |i, j| {
        let z = u[(i, j)];
        Complex64::new(z.re, z.im)
    });
    Ok((vals, vecs))
}

/// Modes at the operating point `mats`, sorted by natural frequency.
pub fn modes(model: &RimModel, mats: &RimMatrices) -> Result<Vec<RimMode>, ModesError> {
    let a = state_matrix(&mats.m.to_dense(), &mats.c.to_dense(), &mats.k.to_dense())?;
    let (vals, vecs) = eigen(&a)?;
    let n = model.ndof();
    let scale = vals.iter().map(|z| z.norm()).fold(0.0, f64::max).max(1e-300);
    let parts = model.rim_stiffness_parts().map(|k| k.to_dense());
    let md = mats.m.to_dense();
    let mut out = Vec::new();
    for (idx, lam) in vals.iter().enumerate() {
        let tiny = 1e-9 * scale;
        if lam.im < -tiny {
            continue;
        }
        let overdamped = lam.im.abs() <= tiny;
        let lam = if overdamped { Complex64::new(lam.re, 0.0) } else { *lam };
        let mut shape = DVector::from_fn(n, |i, _| vecs[(i, idx)]);
        let nm = shape.norm();
        if nm > 0.0 {
            shape /= Complex64::new(nm, 0.0);
        }
        let mag = lam.norm();
        let mut mode = RimMode {
            frequency_hz: lam.im.max(0.0) / (2.0 * std::f64::consts::PI),
            natural_frequency_hz: mag / (2.0 * std::f64::consts::PI),
            damping_ratio: if mag > 0.0 { -lam.re / mag } else { 0.0 },
            eigenvalue_re: lam.re,
            eigenvalue_im: lam.im,
            overdamped,
            unstable: lam.re > 1e-9 * scale,
            kind: String::new(),
            wave_number: 0,
            direction: String::new(),
            direction_rotor: String::new(),
            fixed_frame_frequency_hz: 0.0,
            membrane_fraction: 0.0,
            hub_fraction: 0.0,
            shape,
        };
        classify(model, mats.omega, &parts, &md, &mut mode);
        out.push(mode);
    }
    out.sort_by(|a, b| a.natural_frequency_hz.total_cmp(&b.natural_frequency_hz));
    Ok(out)
}

/// Re(xᴴ K x) = aᵀK a + bᵀK b for x = a + i b and a real K (no complex copy of K).
fn quad(x: &DVector<Complex64>, k: &DMatrix<f64>) -> f64 {
    let a = x.map(|z| z.re);
    let b = x.map(|z| z.im);
    a.dot(&(k * &a)) + b.dot(&(k * &b))
}

/// Fill the classification fields of `mode`.
pub fn classify(model: &RimModel, omega: f64, parts: &[DMatrix<f64>; 3], m: &DMatrix<f64>, mode: &mut RimMode) {
    let x = &mode.shape;
    let nr = model.nr;
    let r = model.p.rim_radius;
    let h = [x[dof::XI], x[dof::ETA]];
    let mut ua = Vec::with_capacity(nr);
    let mut va = Vec::with_capacity(nr);
    let mut ur = Vec::with_capacity(nr);
    let mut vr = Vec::with_capacity(nr);
    for i in 0..nr {
        let (er, et) = polar_basis(2.0 * std::f64::consts::PI * i as f64 / nr as f64);
        let hr = h[0] * er[0] + h[1] * er[1];
        let ht = h[0] * et[0] + h[1] * et[1];
        ur.push(x[dof::u(i)]);
        vr.push(x[dof::v(i)]);
        ua.push(x[dof::u(i)] + hr);
        va.push(x[dof::v(i)] + ht);
    }
    // e^{−2πi k/N} for k = 0…N−1: the harmonic n at node i is the entry (n·i) mod N
    let twiddle: Vec<Complex64> = (0..nr)
        .map(|k| Complex64::from_polar(1.0, -2.0 * std::f64::consts::PI * k as f64 / nr as f64))
        .collect();
    let coef = |f: &[Complex64], n: i64| -> Complex64 {
        let nn = n.rem_euclid(nr as i64) as usize;
        f.iter()
            .enumerate()
            .map(|(i, z)| z * twiddle[(nn * i) % nr])
            .sum::<Complex64>()
            / nr as f64
    };
    let nmax = nr / 2;
    let mut best = (0usize, -1.0f64);
    for n in 0..=nmax {
        let e = if n == 0 {
            coef(&ua, 0).norm_sqr() + coef(&va, 0).norm_sqr()
        } else {
            let ni = n as i64;
            coef(&ua, ni).norm_sqr() + coef(&ua, -ni).norm_sqr() + coef(&va, ni).norm_sqr() + coef(&va, -ni).norm_sqr()
        };
        if e > best.1 {
            best = (n, e);
        }
    }
    let n = best.0;
    mode.wave_number = n;
    let en = [quad(x, &parts[0]), quad(x, &parts[1]), quad(x, &parts[2])];
    let etot = en.iter().sum::<f64>().max(1e-300);
    mode.membrane_fraction = en[0] / etot;
    // hub share of the kinetic energy (diagonal hub part of M against the total)
    let mut xh = DVector::zeros(x.len());
    for i in 0..3 {
        xh[i] = x[i];
    }
    let t_all = quad(x, m).max(1e-300);
    mode.hub_fraction = (quad(&xh, m) / t_all).clamp(0.0, 1.0);
    let wr = mode.frequency_hz;
    let fo = omega / (2.0 * std::f64::consts::PI);
    // direction on the rotor from the ± harmonics of the radial (n ≥ 1) motion
    let (dir_rot, sgn) = if n == 0 || omega == 0.0 || mode.overdamped {
        ("standing", 0.0)
    } else {
        let (src_u, src_v) = if n == 1 { (&ua, &va) } else { (&ur, &vr) };
        let ni = n as i64;
        let a = coef(src_u, ni).norm_sqr() + coef(src_v, ni).norm_sqr();
        let b = coef(src_u, -ni).norm_sqr() + coef(src_v, -ni).norm_sqr();
        if (a.sqrt() - b.sqrt()).abs() < 0.2 * a.sqrt().max(b.sqrt()) {
            ("standing", 0.0)
        } else if b > a {
            ("forward", 1.0)
        } else {
            ("backward", -1.0)
        }
    };
    mode.direction_rotor = dir_rot.into();
    let ff = wr + sgn * n as f64 * fo;
    mode.fixed_frame_frequency_hz = if sgn == 0.0 { wr } else { ff.abs() };
    mode.direction = match dir_rot {
        "forward" => "forward".into(),
        "backward" => (if ff >= 0.0 { "backward" } else { "forward" }).into(),
        _ => "standing".into(),
    };
    mode.kind = if mode.natural_frequency_hz < 1e-6 * (1.0 + fo) {
        "rigid_body".into()
    } else if n == 0 {
        let mu = coef(&ua, 0).norm();
        let mv = coef(&va, 0).norm();
        if mv >= mu {
            if (x[dof::TWIST] * r).norm() >= 0.5 * mv {
                "hub_twist".into()
            } else {
                "rim_twist".into()
            }
        } else {
            "ring_extensional".into()
        }
    } else if n == 1 {
        let hub = (h[0].norm_sqr() + h[1].norm_sqr()).sqrt();
        let rim =
            (coef(&ur, 1).norm_sqr() + coef(&ur, -1).norm_sqr() + coef(&vr, 1).norm_sqr() + coef(&vr, -1).norm_sqr())
                .sqrt()
                * 2.0f64.sqrt();
        if hub >= rim {
            "hub_translation".into()
        } else {
            "rim_translation".into()
        }
    } else if en[0] >= en[1] && en[0] >= en[2] {
        "ring_extensional".into()
    } else if en[1] > en[2] {
        "ring_shear".into()
    } else {
        "ring_bending".into()
    };
}

/// Frequencies [Hz] of the free ring alone (no hub, poles, plates, rotation): the rim block
/// of K and M, a symmetric-definite problem (Cholesky M = LLᵀ, eigenvalues of L⁻¹KL⁻ᵀ).
pub fn free_ring_frequencies(model: &RimModel) -> Vec<f64> {
    let n = 3 * model.nr;
    let kd = model.k_rim.to_dense();
    let k = kd.view((3, 3), (n, n)).into_owned();
    // rim mass from the rim elements only (m_trans also holds the poles and hub couplings)
    let mut mr = DMatrix::zeros(n, n);
    let b = &model.beam;
    for i in 0..model.nr {
        let j = (i + 1) % model.nr;
        let d = [3 * i, 3 * i + 1, 3 * i + 2, 3 * j, 3 * j + 1, 3 * j + 2];
        for a in 0..6 {
            for c in 0..6 {
                mr[(d[a], d[c])] += b.m_trans[(a, c)] + b.m_rot[(a, c)];
            }
        }
    }
    let l = mr.cholesky().expect("rim mass is positive definite").l();
    let li = l.clone().try_inverse().expect("triangular factor invertible");
    let a: DMatrix<f64> = &li * &k * li.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let mut w: Vec<f64> = a
        .symmetric_eigenvalues()
        .iter()
        .map(|&l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    w.sort_by(f64::total_cmp);
    w
}

/// Largest real part of the eigenvalues (> 0: unstable), ignoring the neutral rigid twist of a
/// rotor without torsional restraint (its eigenvalue is zero up to the O(u_s/R) residual of
/// the second-order terms). `None` when the eigendecomposition fails.
pub fn max_growth_rate(model: &RimModel, mats: &RimMatrices) -> Option<f64> {
    let ms = modes(model, mats).ok()?;
    let neutral = 0.05 * mats.omega + 1e-6;
    let scale = ms.iter().map(|m| m.natural_frequency_hz).fold(0.0, f64::max) * 2.0 * std::f64::consts::PI;
    Some(
        ms.iter()
            .filter(|m| !(mats.twist_free && m.natural_frequency_hz * 2.0 * std::f64::consts::PI < neutral))
            .map(|m| m.eigenvalue_re)
            .fold(f64::NEG_INFINITY, f64::max)
            - 1e-9 * scale,
    )
}
