//! Shape deviations in the 4-DOF machine: the harmonic steady state (state-vector method)
//! against the time-domain run of the same case, and the thesis's three cases.

use hydrogenerator::analysis::rigid4dof::unbalance_response;
use hydrogenerator::analysis::shape_response::shape_response;
use hydrogenerator::machine::Machine;
use hydrogenerator::mechanics::rigid4dof::magnetic::RigidMagnetics;
use hydrogenerator::mechanics::rigid4dof::Rigid4DofParams;
use hydrogenerator::params::ParamValues;
use hydrogenerator::sim::{self, Inputs};
use hydrogenerator::solver::harmonic;
use nalgebra::Vector4;

fn machine(sets: &[(&str, f64)]) -> (Machine, ParamValues) {
    let m = Machine::load("krangfors_g2_shapes", None).unwrap();
    let mut v = m.effective_values();
    for s in sim::common_specs() {
        v.0.entry(s.name.to_string()).or_insert(s.default);
    }
    for (k, x) in sets {
        v.set(k, *x);
    }
    (m, v)
}

/// Largest deviation of the time-domain run (started at rest, after `settle` seconds) from
/// the harmonic steady state (shapes, 36 harmonics, plus unbalance) over one revolution,
/// relative to the largest amplitude of x (and of θx for the tilt).
fn time_vs_harmonic(sets: &[(&str, f64)], settle: f64) -> (f64, f64) {
    let (m, v) = machine(sets);
    let p = Rigid4DofParams::from_values(&v).unwrap();
    let mag = RigidMagnetics::from_values(&v, &p, &m.shapes).unwrap();
    let inputs = Inputs::default();
    let omega = p.speed(inputs.f_grid);
    let sr = shape_response(&p, &mag, omega, 1.0, 36, 1024).unwrap();
    let ub = unbalance_response(&p, omega, 1.0).unwrap();
    let mut s = sim::build(&m, &v).unwrap();
    s.initialize(0.0, &inputs).unwrap();
    let dt = 0.01;
    let n_settle = (settle / dt).round() as usize;
    for _ in 0..n_settle {
        s.step(dt, &inputs).unwrap();
    }
    let period = 2.0 * std::f64::consts::PI / omega;
    let n = (period / dt).ceil() as usize;
    let (mut ex, mut et, mut ax, mut at) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for _ in 0..n {
        s.step(dt, &inputs).unwrap();
        let th = omega * s.time();
        let (qs, _) = sr.state_at(th);
        let (qu, _) = harmonic::evaluate(&ub, omega, th);
        let q = qs + Vector4::new(qu[0], qu[1], qu[2], qu[3]);
        let o = s.outputs();
        let got = Vector4::new(o.shaft_x, o.shaft_y, o.shaft_theta_x, o.shaft_theta_y);
        ex = ex.max((got[0] - q[0]).abs().max((got[1] - q[1]).abs()));
        et = et.max((got[2] - q[2]).abs().max((got[3] - q[3]).abs()));
        ax = ax.max(q[0].abs().max(q[1].abs()));
        at = at.max(q[2].abs().max(q[3].abs()));
    }
    (ex / ax, et / at)
}

#[test]
fn linear_model_time_domain_equals_harmonic_steady_state() {
    // Started at rest; the slowest mode decays as exp(−2.5 t): after 15 s the transient is
    // 1e-16 of its start. What remains is the integrator's phase error, O((ωh)²).
    let (rx, rt) = time_vs_harmonic(&[("init.steady_state", 0.0)], 15.0);
    println!("linear model, h = 1 ms: max deviation {rx:.2e} (x, y) and {rt:.2e} (θx, θy) of the amplitude");
    assert!(rx < 2e-4 && rt < 2e-4, "{rx:e} {rt:e}");
    // Steady start: already on the orbit, no settling.
    let (sx, st) = time_vs_harmonic(&[], 0.0);
    println!("linear model, steady start, first revolution: {sx:.2e}, {st:.2e}");
    assert!(sx < 2e-4 && st < 2e-4, "{sx:e} {st:e}");
}

#[test]
fn maxwell_model_time_domain_near_its_harmonic_linearisation() {
    // The harmonic solution takes the shape loads on the centred rotor and the tangent e²K_m
    // for the motion; the time domain keeps the full nonlinear Maxwell load. Their difference
    // is the neglected coupling of the motion with the shapes (the tangent stiffness is
    // modulated by ~3Δ/δ0), first order in the shape size: it must shrink tenfold with
    // shapes ten times smaller, down to the integration error of the linear case.
    let run = |scale: f64| {
        let sets = [
            ("init.steady_state", 1.0),
            ("magnetic.model", 1.0),
            ("magnetic.points_per_pole", 8.0),
            ("magnetic.axial_points", 2.0),
            ("shape.scale", scale),
        ];
        time_vs_harmonic(&sets, 6.0)
    };
    let (rx, rt) = run(1.0);
    let (sx, st) = run(0.1);
    println!("maxwell model: max deviation {rx:.2e} (x, y), {rt:.2e} (θx, θy); shapes ×0.1: {sx:.2e}, {st:.2e}");
    assert!(rx < 5e-2 && rt < 5e-2, "{rx:e} {rt:e}");
    assert!(sx < 0.15 * rx && st < 0.15 * rt, "{sx:e} {st:e}");
}

fn spectra(case: f64, alpha: f64) -> hydrogenerator::analysis::shape_response::ShapeResponse {
    let (m, v) = machine(&[("shape.case", case), ("shaft.alpha", alpha)]);
    let p = Rigid4DofParams::from_values(&v).unwrap();
    let mag = RigidMagnetics::from_values(&v, &p, &m.shapes).unwrap();
    shape_response(&p, &mag, p.speed(50.0), 1.0, 36, 1024).unwrap()
}

#[test]
fn thesis_cases_forces_equal_moments_differ() {
    for alpha in [0.5, 0.32] {
        let two = spectra(0.0, alpha);
        let mean = spectra(1.0, alpha);
        let upper = spectra(2.0, alpha);
        let fscale = two.harmonics[1].force[0].norm();
        for ((a, b), c) in two.harmonics.iter().zip(&mean.harmonics).zip(&upper.harmonics) {
            for i in 0..2 {
                // forces: identical in the three cases ([G2, eqs. 2.38–2.43]: top rows equal)
                assert!((a.force[i] - b.force[i]).norm() < 1e-12 * fscale);
                assert!((a.force[i] - c.force[i]).norm() < 1e-12 * fscale);
                // mean shape: no bending moment
                assert!(b.force[i + 2].norm() < 1e-12 * fscale);
            }
        }
        let m_two = two.harmonics[1].force[2].norm();
        let m_up = upper.harmonics[1].force[2].norm();
        let th = |s: &hydrogenerator::analysis::shape_response::ShapeResponse| {
            s.harmonics.iter().map(|h| h.response[2].norm()).fold(0.0, f64::max)
        };
        let x = mean.harmonics[1].response[0].norm();
        println!(
            "α = {alpha}: 1× moment two shapes {m_two:.4e} N m, upper only {m_up:.4e} N m; max |θx| mean {:.3e}, two {:.3e}, upper {:.3e} rad; |x| 1× mean {x:.4e} two {:.4e} m",
            th(&mean),
            th(&two),
            th(&upper),
            two.harmonics[1].response[0].norm()
        );
        assert!(m_two > 0.0 && m_up > m_two);
        if alpha == 0.5 {
            // symmetric rotor: forces do not tilt it, so the mean shape gives no angular
            // response, and the tilt follows the moments alone: larger for the upper half
            assert!(th(&mean) < 1e-12 * x, "{}", th(&mean));
            assert!(th(&upper) > th(&two));
        } else {
            // α = 0.32: the rotor force tilts the rotor too, through the coupling a₂ of the
            // flexibility; here a₂ < 0 (shaft part −6.4e-10 m/N beats the bearing part
            // +4.6e-10), so a force tilts it against the tilt of a moment l_s·F of the same
            // force on the upper half: the upper-half case tilts less than the mean case.
            let a2 = Rigid4DofParams::from_values(&machine(&[("shaft.alpha", alpha)]).1)
                .unwrap()
                .stiffness_flexibility()[(0, 1)];
            println!("α = {alpha}: flexibility coupling a2 = {a2:.3e} m/N");
            assert!(a2 < 0.0);
            assert!(th(&upper) < th(&mean));
        }
    }
}

/// Linear journal law F = −k e − c ė (as in `tests/bearing_rigid4dof.rs`).
struct LinearJournal(f64, f64);
impl hydrogenerator::bearing::force::JournalForce for LinearJournal {
    fn evaluate(&self, e: [f64; 2], v: [f64; 2], _omega: f64) -> hydrogenerator::bearing::force::BearingState {
        hydrogenerator::bearing::force::BearingState {
            force: [-self.0 * e[0] - self.1 * v[0], -self.0 * e[1] - self.1 * v[1]],
            dfde: nalgebra::Matrix2::identity() * -self.0,
            dfdv: nalgebra::Matrix2::identity() * -self.1,
            eps: 0.0,
            alpha: 0.0,
            k_fixed: nalgebra::Matrix2::identity() * self.0,
            c_fixed: nalgebra::Matrix2::identity() * self.1,
            out_of_range: false,
        }
    }
    fn eps_max(&self) -> f64 {
        f64::INFINITY
    }
}

/// Nearly rigid shaft: the linear model's damper placement is then exact.
const SHAFT_E: f64 = 1e13;

#[test]
fn shape_loads_enter_the_journal_bearing_machine_too() {
    // The 4-DOF machine with journal DOFs and linear journal laws equals the linear machine;
    // with the shape loads (both magnetic models) it must follow the harmonic steady state of
    // the shapes as well. Nearly rigid shaft so the linear model's damper placement is exact
    // (as in tests/bearing_rigid4dof.rs); started at rest, 6 s to settle. Maxwell: the
    // harmonic solution neglects the shape–motion coupling (as in the test above).
    use hydrogenerator::sim::rigid_tp::RigidTiltingPadSim;
    use hydrogenerator::sim::{MachineSim, SolverSettings};
    use std::sync::Arc;
    for model in [0.0, 1.0] {
        let (m, v) = machine(&[
            ("shaft.E", SHAFT_E),
            ("unbalance.mass", 0.0),
            ("init.steady_state", 0.0),
            ("magnetic.model", model),
            ("magnetic.points_per_pole", 4.0),
            ("magnetic.axial_points", 2.0),
        ]);
        let p = Rigid4DofParams::from_values(&v).unwrap();
        let mag = RigidMagnetics::from_values(&v, &p, &m.shapes).unwrap();
        let omega = p.speed(50.0);
        let sr = shape_response(&p, &mag, omega, 1.0, 36, 1024).unwrap();
        let st = SolverSettings::from_values(&v).unwrap();
        let mut s = RigidTiltingPadSim::new(
            p.clone(),
            st,
            10.0,
            Arc::new(LinearJournal(p.k_a, p.c_a)),
            Arc::new(LinearJournal(p.k_b, p.c_b)),
        )
        .with_magnetics(mag);
        let inputs = Inputs::default();
        s.initialize(0.0, &inputs).unwrap();
        for _ in 0..600 {
            s.step(0.01, &inputs).unwrap();
        }
        let (mut err, mut amp) = (0.0f64, 0.0f64);
        let (mut ump_err, mut ump_amp) = (0.0f64, 0.0f64);
        for _ in 0..44 {
            s.step(0.01, &inputs).unwrap();
            let th = omega * s.time();
            let (q, _) = sr.state_at(th);
            let o = s.outputs();
            err = err.max((o.shaft_x - q[0]).abs()).max((o.shaft_y - q[1]).abs());
            amp = amp.max(q[0].abs()).max(q[1].abs());
            // ump output = the active model's pull at the state
            let q4 = Vector4::new(o.shaft_x, o.shaft_y, o.shaft_theta_x, o.shaft_theta_y);
            let f = s_mag_force(&v, &m, &q4, th);
            ump_err = ump_err.max((o.ump_fx - f[0]).abs());
            ump_amp = ump_amp.max(f[0].abs());
        }
        println!("journal machine, magnetic.model {model}: deviation from harmonic shape response {:.2e}, ump output vs model {:.1e}", err / amp, ump_err / ump_amp);
        let tol = if model == 0.0 { 1e-2 } else { 5e-2 };
        assert!(err < tol * amp, "{}", err / amp);
        assert!(ump_err < 1e-9 * ump_amp);
    }
}

fn s_mag_force(v: &ParamValues, m: &Machine, q: &Vector4<f64>, th: f64) -> Vector4<f64> {
    let p = Rigid4DofParams::from_values(v).unwrap();
    RigidMagnetics::from_values(v, &p, &m.shapes)
        .unwrap()
        .force(q, th, 1.0)
        .unwrap()
}

/// Largest θx amplitude of the upper-half case with the stiffness built from the corrected
/// flexibility (`slip = false`) or with the sign [G2, eq. 2.6] prints for the shaft part of
/// a₂, and the largest x amplitude.
fn upper_half_tilt(alpha: f64, case: f64, slip: bool) -> (f64, f64) {
    use hydrogenerator::solver::harmonic::harmonic_response;
    use nalgebra::{DMatrix, DVector, Matrix4};
    let (m, v) = machine(&[("shape.case", case), ("shaft.alpha", alpha), ("unbalance.mass", 0.0)]);
    let p = Rigid4DofParams::from_values(&v).unwrap();
    let mag = RigidMagnetics::from_values(&v, &p, &m.shapes).unwrap();
    let omega = p.speed(50.0);
    let sr = shape_response(&p, &mag, omega, 1.0, 36, 1024).unwrap();
    let mut a = p.stiffness_flexibility();
    if slip {
        let z = 1.0 - p.alpha;
        let shaft = p.shaft_length.powi(2) * z * (1.0 - z) * (1.0 - 2.0 * z) / (3.0 * p.shaft_e * p.shaft_i);
        a[(0, 1)] -= 2.0 * shaft;
        a[(1, 0)] -= 2.0 * shaft;
    }
    let kp = a.try_inverse().unwrap();
    let (k1, k2, k3) = (kp[(0, 0)], kp[(0, 1)], kp[(1, 1)]);
    let k =
        Matrix4::new(k1, 0.0, 0.0, k2, 0.0, k1, -k2, 0.0, 0.0, -k2, k3, 0.0, k2, 0.0, 0.0, k3) - p.magnetic_stiffness();
    let c = p.damping() + p.gyroscopic() * omega;
    let d = |x: &Matrix4<f64>| DMatrix::from_fn(4, 4, |i, j| x[(i, j)]);
    let (mut th, mut xm) = (0.0f64, 0.0f64);
    for h in &sr.harmonics {
        let f = DVector::from_row_slice(&h.force);
        let q = harmonic_response(&d(&p.mass()), &d(&c), &d(&k), h.order as f64 * omega, &f).unwrap();
        th = th.max(q[2].norm());
        xm = xm.max(q[0].norm());
    }
    (th, xm)
}

#[test]
fn thesis_tilt_ratio_follows_the_printed_sign_of_a2() {
    // Thesis Figs. 4.13/4.14: upper-half case, max θx 2.3037e-7 (α = 0.5) and 5.4452e-7
    // (α = 0.32), ratio 2.36: the tilt grows when the rotor moves towards the upper bearing.
    // With the corrected a₂ it shrinks here (the force tilts the rotor against the moment);
    // with the printed sign of the shaft part the force tilts it with the moment and the tilt
    // grows, as in the thesis. The x ratio below points the other way (it matches the
    // corrected a₂), so the comparison is inconclusive about which a₂ the thesis used; both
    // depend on the assumed B0 and the constructed shapes (nothing here is tuned).
    let (t50, _) = upper_half_tilt(0.5, 2.0, false);
    let (t32, _) = upper_half_tilt(0.32, 2.0, false);
    let (s50, _) = upper_half_tilt(0.5, 2.0, true);
    let (s32, _) = upper_half_tilt(0.32, 2.0, true);
    println!(
        "upper-half θx: corrected a2 {t50:.3e} → {t32:.3e} rad (ratio {:.2}); printed a2 {s50:.3e} → {s32:.3e} (ratio {:.2}); thesis 2.3037e-7 → 5.4452e-7 (ratio 2.36)",
        t32 / t50,
        s32 / s50
    );
    assert!(
        (t50 - s50).abs() < 1e-12 * t50,
        "α = 0.5: the shaft part of a2 vanishes"
    );
    assert!(t32 < t50 && s32 > t50);
    // x response, upper half vs two shapes at α = 0.32: thesis Figs. 4.6/4.16 2.3944e-5/2.4252e-5
    let (_, xu) = upper_half_tilt(0.32, 2.0, false);
    let (_, xt) = upper_half_tilt(0.32, 0.0, false);
    let (_, xus) = upper_half_tilt(0.32, 2.0, true);
    let (_, xts) = upper_half_tilt(0.32, 0.0, true);
    println!(
        "x, upper half / two shapes at α = 0.32: corrected {:.4}, printed a2 {:.4}, thesis {:.4}",
        xu / xt,
        xus / xts,
        2.3944e-5 / 2.4252e-5
    );
    let (_, x50) = upper_half_tilt(0.5, 0.0, false);
    let (_, x50s) = upper_half_tilt(0.5, 0.0, true);
    println!(
        "x, two shapes, α = 0.32 / α = 0.5: corrected {:.3}, printed a2 {:.3}, thesis {:.3}",
        xt / x50,
        xts / x50s,
        2.4252e-5 / 3.3049e-5
    );
}
