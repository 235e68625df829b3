//! Curved Timoshenko beam element of the rim (in-plane), with exact static shape functions.
//!
//! # Kinematics and strains
//! A circular arc of centreline radius R; at angle φ the centreline displacement has a radial
//! component u (outward), a tangential component v (in the +φ direction) and the cross-section
//! rotates by ψ (about +z, the rotation direction of the machine). With ′ = d/dφ:
//!
//! - membrane strain   ε = (v′ + u)/R
//! - shear strain      γ = (u′ − v)/R + ψ
//! - curvature change  κ = ψ′/R
//!
//! (linear theory of a curved Timoshenko beam: extension, shear, bending; e.g. Rao,
//! *Vibration of Continuous Systems*, 2nd ed., §12 (curved beams and rings); the same
//! strains as Wu & Chiang [WC03] used in [Lic, ch. 3.2.2]). A rigid translation
//! (u, v) = (a cos φ, −a sin φ) and a rigid rotation (u, v, ψ) = (0, Rβ, β) give ε = γ = κ = 0.
//! The centreline rotation is χ = (v − u′)/R = ψ − γ.
//! Strain energy U = ½∫(EA ε² + k_s G A γ² + EI κ²) R dφ; kinetic energy
//! T = ½∫ρ(A(u̇² + v̇²) + I ψ̇²) R dφ (rotary inertia included).
//!
//! # Element from the force method (exact for end loads)
//! Node 1 at φ = 0, node 2 at φ = β, DOFs (u, v, ψ) in each node's own polar basis, so every
//! element of a uniform ring has the same matrices. With node 1 clamped and end loads
//! P = (P_r, P_t, M) at angle φₑ, the section resultants at t < φₑ are (equilibrium of the free
//! part; they satisfy Q′ = N, N′ = −Q, M′ = RQ, the Euler equations of U)
//!
//! N = P_r sin(φₑ−t) + P_t cos(φₑ−t), Q = P_r cos(φₑ−t) − P_t sin(φₑ−t),
//! M = M_e − R[P_r sin(φₑ−t) − P_t(1 − cos(φₑ−t))],   i.e. (N, Q, M)ᵀ = B(t; φₑ) P.
//!
//! The tip flexibility is F = ∫₀^β Bᵀ D⁻¹ B R dt (Castigliano), D = diag(EA, k_s GA, EI), and
//! K₂₂ = F⁻¹. The rigid motion defined by node 1, seen at angle φ in φ's basis, is G(φ) q₁ with
//!
//! G(φ) = [cos φ, sin φ, −R sin φ; −sin φ, cos φ, R(1 − cos φ); 0, 0, 1],
//!
//! so the deformation is Δ = q₂ − G(β) q₁ and K_e = Tᵀ K₂₂ T, T = [−G(β), I]: symmetric, with
//! the three rigid-body modes exactly in its null space. The same static solution gives the
//! displacement field inside the element (exact static shape functions, the idea of Wu & Chiang's
//! "implicit shape functions"):
//!
//! w(φ) = G(φ) q₁ + W(φ) K₂₂ T q,   W(φ) = ∫₀^φ B(t; φ)ᵀ D⁻¹ B(t; β) R dt,
//!
//! which is used for the consistent mass, the Coriolis and hub-coupling integrals, the
//! centrifugal load and the geometric stiffness. Being the exact static solution, the element
//! reproduces the static response to nodal loads exactly; the consistent mass converges fast
//! (measured in the tests and in `docs/validation/paper-b.md`).
//!
//! # Geometric (hoop-tension) stiffness
//! With an axial prestress N₀ the Green membrane strain adds ½χ²; its work gives
//! K_g = N₀ ∫ cᵀc R dφ with χ = c q, c = N_ψ − B_Q K₂₂ T /(k_s GA).

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

pub type Mat6 = SMatrix<f64, 6, 6>;
pub type Mat3x6 = SMatrix<f64, 3, 6>;
pub type Mat2x6 = SMatrix<f64, 2, 6>;
pub type Vec6 = SVector<f64, 6>;

/// Section and material data of the rim.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Section {
    /// Centreline radius R [m].
    pub radius: f64,
    /// E [Pa].
    pub e: f64,
    /// Shear modulus G [Pa].
    pub g: f64,
    /// Density ρ [kg/m³].
    pub rho: f64,
    /// Area A [m²].
    pub area: f64,
    /// Second moment of area about the axial (z) axis, I [m⁴].
    pub inertia: f64,
    /// Shear coefficient k_s.
    pub shear_coefficient: f64,
}

impl Section {
    /// Rectangular section of radial depth `depth` and axial height `height`.
    pub fn rectangular(radius: f64, depth: f64, height: f64, e: f64, poisson: f64, rho: f64, k_s: f64) -> Self {
        Section {
            radius,
            e,
            g: e / (2.0 * (1.0 + poisson)),
            rho,
            area: depth * height,
            inertia: height * depth.powi(3) / 12.0,
            shear_coefficient: k_s,
        }
    }
    fn d_inv(&self) -> Vector3<f64> {
        Vector3::new(
            1.0 / (self.e * self.area),
            1.0 / (self.shear_coefficient * self.g * self.area),
            1.0 / (self.e * self.inertia),
        )
    }
}

pub use crate::solver::quadrature::gauss_legendre;

/// Quadrature points (t, weight) on [a, b].
fn quad(a: f64, b: f64, gl: &[(f64, f64)]) -> impl Iterator<Item = (f64, f64)> + '_ {
    let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
    gl.iter().map(move |&(x, w)| (m + h * x, h * w))
}

/// B(t; φₑ): section resultants (N, Q, M) at t from unit end loads (P_r, P_t, M) at φₑ.
pub fn resultants(r: f64, t: f64, phi_e: f64) -> Matrix3<f64> {
    let (s, c) = (phi_e - t).sin_cos();
    Matrix3::new(s, c, 0.0, c, -s, 0.0, -r * s, r * (1.0 - c), 1.0)
}

/// Rigid transfer G(φ): displacement at φ (in φ's polar basis) of the rigid motion defined
/// by the DOFs of the node at angle 0.
pub fn rigid_transfer(r: f64, phi: f64) -> Matrix3<f64> {
    let (s, c) = phi.sin_cos();
    Matrix3::new(c, s, -r * s, -s, c, r * (1.0 - c), 0.0, 0.0, 1.0)
}

/// Element matrices of one curved Timoshenko element of angle β (local DOFs
/// (u₁, v₁, ψ₁, u₂, v₂, ψ₂)); all "per unit" where noted.
#[derive(Clone, Debug, PartialEq)]
pub struct CurvedBeam {
    pub section: Section,
    /// Element angle β [rad].
    pub beta: f64,
    /// Elastic stiffness K_e.
    pub k: Mat6,
    /// Membrane, shear and bending parts of K_e (K_e = k_n + k_q + k_m).
    pub k_n: Mat6,
    pub k_q: Mat6,
    pub k_m: Mat6,
    /// Translational consistent mass ρA∫(N_uᵀN_u + N_vᵀN_v) R dφ.
    pub m_trans: Mat6,
    /// Rotary-inertia mass ρI∫N_ψᵀN_ψ R dφ.
    pub m_rot: Mat6,
    /// Gyroscopic (skew) integral ρA∫(N_vᵀN_u − N_uᵀN_v) R dφ; the Coriolis term is 2ω times it.
    pub gyro: Mat6,
    /// Hub coupling ρA∫[cos φ N_u − sin φ N_v; sin φ N_u + cos φ N_v] R dφ: the element's
    /// translational momentum in node 1's (radial, tangential) basis per unit nodal velocity.
    pub hub: Mat2x6,
    /// First moment ρA R ∫N_uᵀ R dφ (centrifugal load per unit ω²).
    pub cent: Vec6,
    /// Geometric stiffness per unit axial force N₀: ∫cᵀc R dφ, χ = c q.
    pub k_geo: Mat6,
}

impl CurvedBeam {
    pub fn new(section: Section, beta: f64) -> Self {
        let r = section.radius;
        let dinv = section.d_inv();
        let gl = gauss_legendre(12);
        let flex = |phi_e: f64, upto: f64, part: Option<usize>| -> Matrix3<f64> {
            // ∫₀^upto B(t; upto)ᵀ D⁻¹ B(t; φₑ) R dt, optionally one resultant only.
            let mut f = Matrix3::zeros();
            for (t, w) in quad(0.0, upto, &gl) {
                let b1 = resultants(r, t, upto);
                let b2 = resultants(r, t, phi_e);
                for i in 0..3 {
                    if part.is_some_and(|p| p != i) {
                        continue;
                    }
                    f += b1.row(i).transpose() * b2.row(i) * (dinv[i] * r * w);
                }
            }
            f
        };
        let f = flex(beta, beta, None);
        let k22 = f
            .try_inverse()
            .expect("flexibility of a beam with positive rigidities is SPD");
        let mut t = Mat3x6::zeros();
        t.fixed_view_mut::<3, 3>(0, 0).copy_from(&(-rigid_transfer(r, beta)));
        t.fixed_view_mut::<3, 3>(0, 3).copy_from(&Matrix3::identity());
        let kt = k22 * t; // end loads P per unit nodal DOF
        let part = |i: usize| -> Mat6 {
            let fi = flex(beta, beta, Some(i));
            kt.transpose() * fi * kt
        };
        let (k_n, k_q, k_m) = (part(0), part(1), part(2));
        let k = t.transpose() * k22 * t;
        let (rho_a, rho_i) = (section.rho * section.area, section.rho * section.inertia);
        let kgas = section.shear_coefficient * section.g * section.area;
        let mut m_trans = Mat6::zeros();
        let mut m_rot = Mat6::zeros();
        let mut gyro = Mat6::zeros();
        let mut hub = Mat2x6::zeros();
        let mut cent = Vec6::zeros();
        let mut k_geo = Mat6::zeros();
        let gl2 = gauss_legendre(16);
        for (phi, w) in quad(0.0, beta, &gl2) {
            let n = shape_at(r, beta, phi, &kt, &gl, dinv);
            let (nu, nv, npsi) = (n.row(0), n.row(1), n.row(2));
            let dw = w * r;
            m_trans += (nu.transpose() * nu + nv.transpose() * nv) * (rho_a * dw);
            m_rot += npsi.transpose() * npsi * (rho_i * dw);
            gyro += (nv.transpose() * nu - nu.transpose() * nv) * (rho_a * dw);
            let (s, c) = phi.sin_cos();
            let hr = nu * c - nv * s;
            let ht = nu * s + nv * c;
            for j in 0..6 {
                hub[(0, j)] += rho_a * dw * hr[j];
                hub[(1, j)] += rho_a * dw * ht[j];
            }
            cent += nu.transpose() * (rho_a * r * dw);
            let bq = resultants(r, phi, beta).row(1) * kt;
            let chi = npsi - bq / kgas;
            k_geo += chi.transpose() * chi * dw;
        }
        CurvedBeam {
            section,
            beta,
            k,
            k_n,
            k_q,
            k_m,
            m_trans,
            m_rot,
            gyro,
            hub,
            cent,
            k_geo,
        }
    }

    /// Paper B's K_extra ([PaperB, eq. 7]; `docs/models.md#rim-k-extra`) for this element: with δθ = δα + γ δr per node
    /// (γ = element angle), K_e + K_extra = SᵀK_eS, S = I + γ e_v e_uᵀ per node.
    pub fn k_extra(&self) -> Mat6 {
        let mut s = Mat6::identity();
        s[(1, 0)] = self.beta;
        s[(4, 3)] = self.beta;
        s.transpose() * self.k * s - self.k
    }
}

/// Shape-function matrix N(φ) (3×6) at φ ∈ [0, β].
fn shape_at(r: f64, beta: f64, phi: f64, kt: &Mat3x6, gl: &[(f64, f64)], dinv: Vector3<f64>) -> Mat3x6 {
    let mut w = Matrix3::zeros();
    for (t, wt) in quad(0.0, phi, gl) {
        let b1 = resultants(r, t, phi);
        let b2 = resultants(r, t, beta);
        for i in 0..3 {
            w += b1.row(i).transpose() * b2.row(i) * (dinv[i] * r * wt);
        }
    }
    let mut n = w * kt;
    let g = rigid_transfer(r, phi);
    for i in 0..3 {
        for j in 0..3 {
            n[(i, j)] += g[(i, j)];
        }
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rim_section() -> Section {
        Section::rectangular(4.04, 0.58, 1.6, 210e9, 0.3, 7900.0, 5.0 / 6.0)
    }

    #[test]
    fn gauss_legendre_integrates_polynomials_exactly() {
        let gl = gauss_legendre(6);
        let s: f64 = gl.iter().map(|(x, w)| w * x.powi(10)).sum();
        assert!((s - 2.0 / 11.0).abs() < 1e-14);
        let sw: f64 = gl.iter().map(|(_, w)| w).sum();
        assert!((sw - 2.0).abs() < 1e-14);
    }

    fn rigid_modes(r: f64, beta: f64) -> [Vec6; 3] {
        // translation in x, translation in y, rotation about the centre, in polar DOFs
        let pol = |phi: f64, ax: f64, ay: f64, rot: f64| {
            let (s, c) = phi.sin_cos();
            [ax * c + ay * s, -ax * s + ay * c + r * rot, rot]
        };
        let mk = |ax, ay, rot| {
            let a = pol(0.0, ax, ay, rot);
            let b = pol(beta, ax, ay, rot);
            Vec6::from_column_slice(&[a[0], a[1], a[2], b[0], b[1], b[2]])
        };
        [mk(1.0, 0.0, 0.0), mk(0.0, 1.0, 0.0), mk(0.0, 0.0, 1.0)]
    }

    #[test]
    fn rigid_body_modes_store_no_energy_and_matrices_are_symmetric() {
        let s = rim_section();
        let beta = 2.0 * std::f64::consts::PI / 52.0;
        let e = CurvedBeam::new(s, beta);
        let kn = e.k.norm();
        for q in rigid_modes(s.radius, beta) {
            assert!((e.k * q).norm() < 1e-9 * kn * q.norm(), "{}", (e.k * q).norm() / kn);
            assert!((e.k_geo * q).norm() < 1e-9 * e.k_geo.norm() * q.norm() || q[2] != 0.0);
        }
        for m in [&e.k, &e.m_trans, &e.m_rot, &e.k_geo] {
            assert!((m - m.transpose()).norm() < 1e-10 * m.norm());
        }
        assert!((e.gyro + e.gyro.transpose()).norm() < 1e-12 * e.gyro.norm());
        assert!((e.k - (e.k_n + e.k_q + e.k_m)).norm() < 1e-9 * kn);
        // translational mass of a rigid translation = element mass; its momentum direction
        let q = rigid_modes(s.radius, beta)[0];
        let m_el = s.rho * s.area * s.radius * beta;
        assert!(((q.transpose() * e.m_trans * q)[0] - m_el).abs() < 1e-10 * m_el);
        // hub coupling of a unit x translation (node-1 basis = x, y): momentum (m_el, 0)
        let h = e.hub * q;
        assert!((h[0] - m_el).abs() < 1e-10 * m_el && h[1].abs() < 1e-10 * m_el);
        // rigid rotation: centreline rotation χ = β, so ∫χ² R dφ = R β (per unit rotation)
        let q = rigid_modes(s.radius, beta)[2];
        let g = (q.transpose() * e.k_geo * q)[0];
        assert!((g - s.radius * beta).abs() < 1e-9 * s.radius * beta, "{g}");
    }

    #[test]
    fn paper_k_extra_breaks_rigid_translation() {
        // K + K_extra = SᵀKS is congruent to K: still three zero eigenvalues, but their vectors
        // are S⁻¹(rigid motion), and a true rigid translation now stores energy, while a rigid
        // rotation (u = 0) does not.
        let s = rim_section();
        let beta = 2.0 * std::f64::consts::PI / 52.0;
        let e = CurvedBeam::new(s, beta);
        let kx = e.k + e.k_extra();
        let [tx, _, rot] = rigid_modes(s.radius, beta);
        assert!((kx * tx).norm() > 1e-3 * e.k.norm() * tx.norm());
        assert!((kx * rot).norm() < 1e-9 * e.k.norm() * rot.norm());
    }

    #[test]
    fn short_element_tends_to_straight_timoshenko_beam() {
        // A very flat arc (R large) of chord L: transverse tip stiffness of the clamped
        // Timoshenko cantilever 1/(L³/3EI + L/(k GA)).
        let l = 0.5;
        let s = Section::rectangular(1e4, 0.2, 0.3, 2e11, 0.3, 7800.0, 5.0 / 6.0);
        let e = CurvedBeam::new(s, l / s.radius);
        let k22 = e.k.fixed_view::<3, 3>(3, 3).into_owned();
        let f = k22.try_inverse().unwrap();
        let ei = s.e * s.inertia;
        let kga = s.shear_coefficient * s.g * s.area;
        let expect = l.powi(3) / (3.0 * ei) + l / kga;
        assert!(
            (f[(0, 0)] - expect).abs() / expect < 1e-4,
            "{} vs {}",
            f[(0, 0)],
            expect
        );
        // axial: L/EA
        assert!((f[(1, 1)] - l / (s.e * s.area)).abs() / (l / (s.e * s.area)) < 1e-3);
    }

    #[test]
    fn shape_functions_interpolate_nodes() {
        let s = rim_section();
        let beta = 0.2;
        let e = CurvedBeam::new(s, beta);
        let kt = {
            let f = e.k.fixed_view::<3, 3>(3, 3).into_owned();
            let mut t = Mat3x6::zeros();
            t.fixed_view_mut::<3, 3>(0, 0)
                .copy_from(&(-rigid_transfer(s.radius, beta)));
            t.fixed_view_mut::<3, 3>(0, 3).copy_from(&Matrix3::identity());
            f * t
        };
        let gl = gauss_legendre(12);
        let n0 = shape_at(s.radius, beta, 0.0, &kt, &gl, s.d_inv());
        let n1 = shape_at(s.radius, beta, beta, &kt, &gl, s.d_inv());
        let mut i0 = Mat3x6::zeros();
        let mut i1 = Mat3x6::zeros();
        for i in 0..3 {
            i0[(i, i)] = 1.0;
            i1[(i, i + 3)] = 1.0;
        }
        assert!((n0 - i0).norm() < 1e-12, "{n0}");
        assert!((n1 - i1).norm() < 1e-9, "{n1}");
    }
}
