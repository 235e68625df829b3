//! Assembly of the flexible-rim equation of motion in the rotating frame:
//!
//! M ü + C u̇ + K u = F(Θ),
//!
//! M = M_t + M_rot; C = C_B + 2Ω G + β_s(K_rim + K_plates) + e²C_m;
//! K = K_rim + K_plates + K_B − Ω² M_t + e² K_m + K_geo;
//! F = Ω² F_c + e² F_m + F_unb + Re Σ F̂ₛ e^{isΘ}
//!
//! This is the constant-speed model (modes, Campbell, FRF, and the linearisation that the
//! variable-speed model of [`super::speed`] reduces to); the turbine torque and the speed
//! state live there.
//!
//! ([PaperB, eq. 29] with every term re-derived; see the module root for the inertia formula). Bearings,
//! isotropic in the fixed frame, give on the rotating axes −k h − c(ḣ + Ω S h): C_B = c I and
//! K_B = k I + cΩ S (the skew part is the rotating-frame image of stationary damping).
//!
//! # Second-order (geometric) terms, `rim.geometric_stiffening`
//! Linearising about the steady spinning state u_s (solved first, without these terms):
//! - rim hoop tension: K_g = Σₑ N₀ₑ ∫cᵀc R dφ (centreline rotation χ, see `curved_beam`),
//!   N₀ₑ = EA[(u₁ + u₂)/(2R) + (v₂ − v₁)/(Rβ)] the membrane force of element e in u_s;
//! - centrifugal pendulum of each offset pole: the pole centre's second-order radial position
//!   −½d_p ψ² under the centrifugal force m_p Ω² (R + d_p) gives K[ψ,ψ] += m_p Ω²(R + d_p) d_p;
//! - central magnetic pull: the radial force F_j acts towards the stator centre on the pole
//!   face, a central force of potential −F_j|p_f|; its second-order part gives
//!   K += F_j d_f e_ψe_ψᵀ − (F_j/R_p) c cᵀ with c = ê_θ,j on the hub, e_v + d_f e_ψ on the node.
//!
//! - static plate forces T_k = k_δ u_k (inward on the rim, taken as acting towards the hub
//!   centre): K[v_k, v_k] += T_k/R. (The plate link's own transverse geometric stiffness
//!   T_k/L_plate is neglected: L_plate is not given, and T_k/L ≪ k_t.)
//!
//! For a rigid rotation of the spinning rotor these terms cancel the softening −Ω²M_t exactly
//! (the magnetic and plate terms cancel their share of the hoop tension): tested below.

use super::curved_beam::CurvedBeam;
use super::pole::{attached_point, hub_point, polar_basis, PointKinematics};
use super::{dof, loads, magnetic, plates, RimParams};
use crate::solver::bordered_banded::{BorderedLu, RingArrow, SingularError};
use nalgebra::DVector;
use num_complex::Complex64;

/// Why a flexible-rim operating point cannot be set up.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RimError {
    #[error("static equilibrium is singular: {0}")]
    Singular(#[from] SingularError),
}

/// Speed-independent matrices of one machine.
#[derive(Clone, Debug)]
pub struct RimModel {
    pub p: RimParams,
    pub beam: CurvedBeam,
    pub nr: usize,
    /// Translational mass M_t = Σ m LᵀL.
    pub m_trans: RingArrow<f64>,
    /// Rotational inertias (rim ρI, poles J_p, hub J_R).
    pub m_rot: RingArrow<f64>,
    /// Gyroscopic matrix G = Σ m LᵀSL (Coriolis 2ΩG), skew.
    pub gyro: RingArrow<f64>,
    /// First moment F_c = Σ m Lᵀp₀ (centrifugal load Ω²F_c).
    pub f_cent: DVector<f64>,
    /// Rim elasticity (with Paper B's K_extra, [PaperB, eq. 7], when `rim.paper_k_extra`).
    pub k_rim: RingArrow<f64>,
    pub k_plates: RingArrow<f64>,
    /// Magnetic stiffness and damping at excitation 1.
    pub k_mag: RingArrow<f64>,
    pub c_mag: RingArrow<f64>,
    /// Mass of each pole (the unbalance may sit on one).
    pub pole_masses: Vec<f64>,
}

/// Matrices and loads at one operating point (Ω, e).
#[derive(Clone, Debug)]
pub struct RimMatrices {
    pub omega: f64,
    pub excitation: f64,
    pub m: RingArrow<f64>,
    pub c: RingArrow<f64>,
    pub k: RingArrow<f64>,
    /// Time-independent load on the rotating axes.
    pub f_const: DVector<f64>,
    /// Periodic loads (s, F̂ₛ): F = Re Σ F̂ₛ e^{isΘ}.
    pub harmonics: Vec<(i32, DVector<Complex64>)>,
    /// Steady state under f_const (the state the second-order terms linearise about).
    pub u_static: DVector<f64>,
    /// Whether the hub twist has no restoring stiffness (static problem pinned).
    pub twist_free: bool,
}

fn add_point_mass(
    m: f64,
    kin: &PointKinematics,
    mt: &mut RingArrow<f64>,
    g: &mut RingArrow<f64>,
    fc: &mut DVector<f64>,
) {
    for (a, va) in &kin.terms {
        fc[*a] += m * va.dot(&kin.p0);
        for (b, vb) in &kin.terms {
            mt.add(*a, *b, m * va.dot(vb));
            // S vb = (−vb_y, vb_x)
            g.add(*a, *b, m * (va[1] * vb[0] - va[0] * vb[1]));
        }
    }
}

impl RimModel {
    pub fn new(p: RimParams) -> Self {
        let nr = p.ring_nodes();
        let beta = 2.0 * std::f64::consts::PI / nr as f64;
        let sec = p.section();
        let beam = CurvedBeam::new(sec, beta);
        let ndof = 3 + 3 * nr;
        let mut m_trans = RingArrow::zeros(nr);
        let mut m_rot = RingArrow::zeros(nr);
        let mut gyro = RingArrow::zeros(nr);
        let mut f_cent = DVector::zeros(ndof);
        let mut k_rim = RingArrow::zeros(nr);
        let k_el = if p.paper_k_extra {
            beam.k + beam.k_extra()
        } else {
            beam.k
        };
        let r = p.rim_radius;
        let rho_a = sec.rho * sec.area;
        for i in 0..nr {
            let a = beta * i as f64;
            m_trans.add_element(i, &beam.m_trans);
            m_rot.add_element(i, &beam.m_rot);
            gyro.add_element(i, &beam.gyro);
            k_rim.add_element(i, &k_el);
            let j = (i + 1) % nr;
            let dofs = [dof::u(i), dof::v(i), dof::psi(i), dof::u(j), dof::v(j), dof::psi(j)];
            let (ca, sa) = (a.cos(), a.sin());
            for b in 0..6 {
                fc_add(&mut f_cent, dofs[b], beam.cent[b]);
                let hx = ca * beam.hub[(0, b)] - sa * beam.hub[(1, b)];
                let hy = sa * beam.hub[(0, b)] + ca * beam.hub[(1, b)];
                m_trans.add(dof::XI, dofs[b], hx);
                m_trans.add(dofs[b], dof::XI, hx);
                m_trans.add(dof::ETA, dofs[b], hy);
                m_trans.add(dofs[b], dof::ETA, hy);
                // G(hub, rim) = S H, G(rim, hub) = −(S H)ᵀ; S H = (−hy, hx)
                gyro.add(dof::XI, dofs[b], -hy);
                gyro.add(dof::ETA, dofs[b], hx);
                gyro.add(dofs[b], dof::XI, hy);
                gyro.add(dofs[b], dof::ETA, -hx);
            }
            let me = rho_a * r * beta;
            m_trans.add(dof::XI, dof::XI, me);
            m_trans.add(dof::ETA, dof::ETA, me);
            gyro.add(dof::XI, dof::ETA, -me);
            gyro.add(dof::ETA, dof::XI, me);
            f_cent[dof::XI] += rho_a * r * r * ((a + beta).sin() - a.sin());
            f_cent[dof::ETA] += rho_a * r * r * (a.cos() - (a + beta).cos());
        }
        // hub
        add_point_mass(p.hub_mass, &hub_point(), &mut m_trans, &mut gyro, &mut f_cent);
        m_rot.add(dof::TWIST, dof::TWIST, p.hub_j);
        // poles
        let mut pole_masses = vec![p.pole_mass; p.pole_count];
        if p.unbalance_on_pole {
            pole_masses[loads::unbalance_pole(&p)] += p.unbalance_mass;
        }
        for (j, &mj) in pole_masses.iter().enumerate() {
            let node = p.pole_node(j);
            let kin = attached_point(node, magnetic::pole_angle(&p, j), r, p.pole_offset);
            add_point_mass(mj, &kin, &mut m_trans, &mut gyro, &mut f_cent);
            m_rot.add(dof::psi(node), dof::psi(node), p.pole_j);
        }
        let mut k_plates = RingArrow::zeros(nr);
        for j in p.plate_poles() {
            plates::add_plate(
                &mut k_plates,
                p.pole_node(j),
                r,
                p.plates_k_radial,
                p.plates_k_tangential,
            );
        }
        let mut k_mag = RingArrow::zeros(nr);
        let mut c_mag = RingArrow::zeros(nr);
        magnetic::add_stiffness_damping(&p, &mut k_mag, &mut c_mag);
        RimModel {
            p,
            beam,
            nr,
            m_trans,
            m_rot,
            gyro,
            f_cent,
            k_rim,
            k_plates,
            k_mag,
            c_mag,
            pole_masses,
        }
    }

    pub fn ndof(&self) -> usize {
        3 + 3 * self.nr
    }

    /// Total mass matrix.
    pub fn mass(&self) -> RingArrow<f64> {
        RingArrow::combination(&[(1.0, &self.m_trans), (1.0, &self.m_rot)])
    }

    /// Membrane, shear and bending parts of the rim stiffness (without K_extra).
    pub fn rim_stiffness_parts(&self) -> [RingArrow<f64>; 3] {
        let b = &self.beam;
        [&b.k_n, &b.k_q, &b.k_m].map(|ke| {
            let mut k = RingArrow::zeros(self.nr);
            for i in 0..self.nr {
                k.add_element(i, ke);
            }
            k
        })
    }

    /// Stiffness and load of the first-order problem (no second-order terms).
    fn first_order(&self, omega: f64, excitation: f64) -> (RingArrow<f64>, DVector<f64>) {
        let p = &self.p;
        let e2 = excitation * excitation;
        let mut k = RingArrow::combination(&[
            (1.0, &self.k_rim),
            (1.0, &self.k_plates),
            (-omega * omega, &self.m_trans),
            (e2, &self.k_mag),
        ]);
        k.add(dof::XI, dof::XI, p.bearing_k);
        k.add(dof::ETA, dof::ETA, p.bearing_k);
        k.add(dof::XI, dof::ETA, -p.bearing_c * omega);
        k.add(dof::ETA, dof::XI, p.bearing_c * omega);
        let f = &self.f_cent * (omega * omega) + magnetic::constant_force(p) * e2 + loads::constant_loads(p, omega);
        (k, f)
    }

    /// The second-order (geometric) stiffness at speed Ω and excitation e, linearised about
    /// the first-order steady state (zero when `rim.geometric_stiffening` is off).
    pub fn geometric_stiffness(&self, omega: f64, excitation: f64) -> Result<RingArrow<f64>, RimError> {
        if !self.p.geometric_stiffening {
            return Ok(RingArrow::zeros(self.nr));
        }
        let (k, f_const) = self.first_order(omega, excitation);
        let pins = self.twist_pins(excitation);
        let u_static = BorderedLu::with_pins(&k, pins)?.solve(&f_const);
        Ok(self.second_order(&u_static, omega, excitation))
    }

    /// The hub twist is pinned in a static problem when nothing restrains it.
    fn twist_pins(&self, excitation: f64) -> &'static [usize] {
        if excitation * excitation * self.p.mag_k_tangential == 0.0 {
            &[dof::TWIST]
        } else {
            &[]
        }
    }

    /// Matrices and loads at speed Ω and excitation e.
    pub fn matrices(&self, omega: f64, excitation: f64) -> Result<RimMatrices, RimError> {
        let p = &self.p;
        let e2 = excitation * excitation;
        let (mut k, f_const) = self.first_order(omega, excitation);
        let pins = self.twist_pins(excitation);
        let twist_free = !pins.is_empty();
        k.axpy(1.0, &self.geometric_stiffness(omega, excitation)?);
        let u_static = BorderedLu::with_pins(&k, pins)?.solve(&f_const);
        let mut c = RingArrow::combination(&[
            (2.0 * omega, &self.gyro),
            (p.structural_damping, &self.k_rim),
            (p.structural_damping, &self.k_plates),
            (e2, &self.c_mag),
        ]);
        c.add(dof::XI, dof::XI, p.bearing_c);
        c.add(dof::ETA, dof::ETA, p.bearing_c);
        let harmonics = magnetic::periodic_forces(p)
            .into_iter()
            .map(|(s, f)| (s, f * Complex64::new(e2, 0.0)))
            .collect();
        Ok(RimMatrices {
            omega,
            excitation,
            m: self.mass(),
            c,
            k,
            f_const,
            harmonics,
            u_static,
            twist_free,
        })
    }

    /// Circumferential mean (1/2π)∫u dφ of the radial displacement, from the shape functions.
    pub fn mean_radial(&self, u: &DVector<f64>) -> f64 {
        let s = &self.beam.section;
        let w = self.beam.cent / (s.rho * s.area * s.radius * s.radius);
        let sum: f64 = (0..self.nr)
            .map(|i| {
                let j = (i + 1) % self.nr;
                let q = [
                    u[dof::u(i)],
                    u[dof::v(i)],
                    u[dof::psi(i)],
                    u[dof::u(j)],
                    u[dof::v(j)],
                    u[dof::psi(j)],
                ];
                (0..6).map(|b| w[b] * q[b]).sum::<f64>()
            })
            .sum();
        sum / (2.0 * std::f64::consts::PI)
    }

    /// Membrane force N₀ₑ of every element in the state u at speed Ω: the element mean of
    /// N(φ) computed from the element's end forces f = K_e q_e − Ω²(F_c,e + M_t,e q_e) (its own
    /// centrifugal load and inertia as distributed loads) plus the particular part of its own
    /// uniform centrifugal load, averaged over the two ends. With the
    /// exact static shape functions the consistent loads are the exact fixed-end forces, so
    /// the end forces are exact; the nodal chord strain would overestimate N₀ where point
    /// loads (the poles) scallop the rim between nodes.
    pub fn membrane_forces(&self, u: &DVector<f64>, omega: f64) -> Vec<f64> {
        let b = &self.beam;
        (0..self.nr)
            .map(|i| {
                let j = (i + 1) % self.nr;
                let q = crate::mechanics::rim::curved_beam::Vec6::from_column_slice(&[
                    u[dof::u(i)],
                    u[dof::v(i)],
                    u[dof::psi(i)],
                    u[dof::u(j)],
                    u[dof::v(j)],
                    u[dof::psi(j)],
                ]);
                let f = b.k * q - (b.cent + b.m_trans * q) * (omega * omega);
                // mean over the element of N(φ) = P_r sin(β−φ) + P_t cos(β−φ) from the node-2
                // end load, and of N(φ) = P_r,1 sin φ − P_t,1 cos φ from node 1
                // (+ q R (1 − cos(β−φ)) from the rim's own centrifugal load q = ρAΩ²R)
                let (ca, cb) = ((1.0 - b.beta.cos()) / b.beta, b.beta.sin() / b.beta);
                let q = b.section.rho * b.section.area * omega * omega * b.section.radius;
                0.5 * ((ca * f[3] + cb * f[4]) + (ca * f[0] - cb * f[1])) + q * b.section.radius * (1.0 - cb)
            })
            .collect()
    }

    /// Second-order stiffness about the steady state u_s (see the module doc).
    pub fn second_order(&self, u_s: &DVector<f64>, omega: f64, excitation: f64) -> RingArrow<f64> {
        let p = &self.p;
        let mut k = RingArrow::zeros(self.nr);
        for (i, n0) in self.membrane_forces(u_s, omega).into_iter().enumerate() {
            k.add_element(i, &(self.beam.k_geo * n0));
        }
        // static plate forces, taken as acting towards the hub centre on the rim node
        for j in p.plate_poles() {
            let node = p.pole_node(j);
            let t = p.plates_k_radial * u_s[dof::u(node)];
            k.add(dof::v(node), dof::v(node), t / p.rim_radius);
        }
        let e2 = excitation * excitation;
        let df = magnetic::face_offset(p);
        for (j, &mj) in self.pole_masses.iter().enumerate() {
            let node = p.pole_node(j);
            let psi = dof::psi(node);
            k.add(
                psi,
                psi,
                mj * omega * omega * (p.rim_radius + p.pole_offset) * p.pole_offset,
            );
            // static radial magnetic force on pole j (the part constant on the rotating axes)
            let (er, et) = polar_basis(magnetic::pole_angle(p, j));
            let radial = u_s[dof::u(node)] + u_s[dof::XI] * er[0] + u_s[dof::ETA] * er[1];
            let gap = p.air_gap() - p.shapes.rotor(j) + p.shapes.stator_mean() - radial;
            let fj = e2 * (p.mag_k_radial * gap + p.mag_preload);
            if fj != 0.0 {
                k.add(psi, psi, fj * df);
                let c = [(dof::XI, et[0]), (dof::ETA, et[1]), (dof::v(node), 1.0), (psi, df)];
                for (a, ca) in c {
                    for (b, cb) in c {
                        k.add(a, b, -fj / p.pole_face_radius * ca * cb);
                    }
                }
            }
        }
        k
    }
}

fn fc_add(f: &mut DVector<f64>, i: usize, v: f64) {
    f[i] += v;
}

impl RimMatrices {
    /// Steady periodic response to harmonic s: (K − (sΩ)²M + isΩC) Û = F̂.
    pub fn harmonic_response(&self, s: i32, f: &DVector<Complex64>) -> Result<DVector<Complex64>, SingularError> {
        let w = s as f64 * self.omega;
        let kc = self.k.map(|x| Complex64::new(x, 0.0));
        let mut a = kc;
        a.axpy(Complex64::new(-w * w, 0.0), &self.m.map(|x| Complex64::new(x, 0.0)));
        a.axpy(Complex64::new(0.0, w), &self.c.map(|x| Complex64::new(x, 0.0)));
        Ok(BorderedLu::new(&a)?.solve(f))
    }

    /// Total load at rotor angle Θ.
    pub fn force(&self, rotor_angle: f64) -> DVector<f64> {
        let mut f = self.f_const.clone();
        for (s, fh) in &self.harmonics {
            let e = Complex64::from_polar(1.0, *s as f64 * rotor_angle);
            for i in 0..f.len() {
                f[i] += (fh[i] * e).re;
            }
        }
        f
    }
}

#[cfg(test)]
mod tests {
    use super::super::spec;
    use super::*;
    use crate::params::ParamValues;

    fn model(set: &[(&str, f64)]) -> RimModel {
        let mut v: ParamValues = RimParams::defaults();
        v.set(spec::POLE_COUNT.name, 52.0);
        v.set(spec::STATOR_RADIUS.name, 4.636);
        for (k, x) in set {
            v.set(k, *x);
        }
        RimModel::new(RimParams::from_values(&v).unwrap())
    }

    fn energy(k: &RingArrow<f64>, u: &DVector<f64>) -> f64 {
        0.5 * u.dot(&k.mul(u))
    }

    /// Rigid translation (a, 0) of hub + rim + poles, and rigid rotation β: hub-centred DOFs.
    fn rigid(m: &RimModel) -> (DVector<f64>, DVector<f64>) {
        let n = m.ndof();
        let mut t = DVector::zeros(n);
        t[dof::XI] = 1e-3;
        let mut r = DVector::zeros(n);
        let beta = 1e-4;
        r[dof::TWIST] = beta;
        for i in 0..m.nr {
            r[dof::v(i)] = m.p.rim_radius * beta;
            r[dof::psi(i)] = beta;
        }
        (t, r)
    }

    #[test]
    fn rigid_motions_store_no_structural_energy() {
        for e in [1.0, 2.0] {
            let m = model(&[(spec::RIM_ELEMENTS_PER_POLE.name, e)]);
            let (t, r) = rigid(&m);
            let ks = RingArrow::combination(&[(1.0, &m.k_rim), (1.0, &m.k_plates)]);
            let scale = m.k_rim.max_abs() * 1e-6;
            for u in [&t, &r] {
                assert!(energy(&ks, u).abs() < 1e-9 * scale, "{}", energy(&ks, u));
                assert!(ks.mul(u).norm() < 1e-7 * m.k_rim.max_abs() * u.norm());
            }
        }
    }

    #[test]
    fn mass_spd_gyro_skew_stiffness_symmetric() {
        let m = model(&[(spec::RIM_ELEMENTS_PER_POLE.name, 2.0)]);
        let md = m.mass().to_dense();
        assert!((&md - md.transpose()).norm() < 1e-9 * md.norm());
        assert!(md.clone().cholesky().is_some(), "M not positive definite");
        let g = m.gyro.to_dense();
        assert!((&g + g.transpose()).norm() < 1e-9 * g.norm());
        let mats = m.matrices(0.0, 0.0).unwrap();
        let k = mats.k.to_dense();
        assert!((&k - k.transpose()).norm() < 1e-9 * k.norm());
        // total translational mass seen by a rigid translation
        let (t, _) = rigid(&m);
        let mt = t.dot(&m.m_trans.mul(&t)) / (t.norm_squared());
        assert!(
            (mt - m.p.total_mass()).abs() < 1e-9 * mt,
            "{mt} vs {}",
            m.p.total_mass()
        );
    }

    #[test]
    fn rigid_rotation_of_spinning_magnetised_rotor_is_free_with_geometric_terms() {
        // k_mt = 0 so that nothing restrains the rotation; plates stiff. With the second-order
        // terms the twist of the whole rotor stores no energy at any speed; without them the
        // linear kinematics give the spurious −Ω²Σm r².
        let m = model(&[(spec::MAG_K_TANGENTIAL.name, 0.0)]);
        let omega = m.p.speed(50.0);
        let (_, r) = rigid(&m);
        let k = m.matrices(omega, 1.0).unwrap().k;
        let jr: f64 = r.dot(&m.m_trans.mul(&r));
        let e_geo = energy(&k, &r);
        // exact to the order of the linearisation: the second-order terms are evaluated on the
        // undeformed radius, the prestress on the expanded one (u_s/R = 1.3e-4 here)
        let mats = m.matrices(omega, 1.0).unwrap();
        let us_r = m.mean_radial(&mats.u_static) / m.p.rim_radius;
        assert!(
            e_geo.abs() < 2.0 * us_r * 0.5 * omega * omega * jr,
            "{e_geo} vs {}",
            0.5 * omega * omega * jr
        );
        let m0 = model(&[(spec::MAG_K_TANGENTIAL.name, 0.0), (spec::RIM_GEOMETRIC.name, 0.0)]);
        let k0 = m0.matrices(omega, 1.0).unwrap().k;
        let e0 = energy(&k0, &r);
        assert!(
            (e0 + 0.5 * omega * omega * jr).abs() < 1e-3 * 0.5 * omega * omega * jr,
            "{e0}"
        );
    }

    #[test]
    fn uniform_rotation_gives_hoop_stress_expansion() {
        // Free-floating rim on soft plates: u = q R²/(EA) with q the radial load per unit
        // length of rim self-weight, poles and magnetic force at the nominal gap (plus the
        // negative magnetic stiffness: q = q₀ + n|k_mδ|u/(2πR)), here solved for u.
        // (4 elements per pole: the circumferential mean from the shape functions misses the
        // particular solution of the rim's own distributed load inside an element, 0.4 % at 1
        // element per pole, 3e-5 at 4; the nodal values themselves are exact.)
        let m = model(&[
            (spec::PLATES_K_RADIAL.name, 0.0),
            (spec::PLATES_K_TANGENTIAL.name, 1e3),
            (spec::RIM_ELEMENTS_PER_POLE.name, 4.0),
        ]);
        let p = &m.p;
        let omega = p.speed(50.0);
        let s = p.section();
        let two_pi_r = 2.0 * std::f64::consts::PI * p.rim_radius;
        let n = p.pole_count as f64;
        for exc in [0.0, 1.0] {
            let mats = m.matrices(omega, exc).unwrap();
            // circumferential mean of u (point loads at the poles scallop the rim between them)
            let mean_u = m.mean_radial(&mats.u_static);
            let q0 = s.rho * s.area * omega * omega * p.rim_radius
                + n * p.pole_mass * omega * omega * (p.rim_radius + p.pole_offset) / two_pi_r
                + exc * exc * n * (p.mag_k_radial * p.air_gap() + p.mag_preload) / two_pi_r;
            // radial stiffness per unit length EA/R², softened by the magnetic k and by Ω²m
            let kr = s.e * s.area / p.rim_radius.powi(2) + exc * exc * n * p.mag_k_radial / two_pi_r
                - omega * omega * (s.rho * s.area + n * p.pole_mass / two_pi_r);
            let expect = q0 / kr;
            assert!(
                (mean_u - expect).abs() < 2e-4 * expect,
                "exc {exc}: {mean_u} vs {expect}"
            );
        }
    }
}
