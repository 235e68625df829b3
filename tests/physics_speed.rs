//! The flexible-rim machine with speed and angle as states (`docs/models.md#rim-speed`): operating point,
//! electromechanical oscillation against the closed form, energy and angular momentum
//! balances, run-up from standstill, load rejection, synchronisation after a grid-frequency
//! step, and equivalence with the constant-speed model. Lines starting with `VALIDATION|` are
//! quoted in `docs/validation/paper-b.md`.

use hydrogenerator::machine::Machine;
use hydrogenerator::mechanics::electromech::{SyncTorque, TorqueLaw};
use hydrogenerator::mechanics::rim::speed::SLOT;
use hydrogenerator::mechanics::rim::{dof, spec, RimParams};
use hydrogenerator::params::ParamValues;
use hydrogenerator::sim::rim::RimSim;
use hydrogenerator::sim::{Inputs, MachineSim, Outputs, SolverSettings};
use std::f64::consts::PI;

fn prototype(set: &[(&str, f64)]) -> ParamValues {
    let mut v = Machine::load("prototype", None).unwrap().effective_values();
    for s in hydrogenerator::sim::common_specs() {
        v.0.entry(s.name.to_string()).or_insert(s.default);
    }
    for (k, x) in set {
        v.set(k, *x);
    }
    v
}

fn sim(set: &[(&str, f64)]) -> RimSim {
    let v = prototype(set);
    RimSim::new(
        RimParams::from_values(&v).unwrap(),
        SolverSettings::from_values(&v).unwrap(),
    )
    .unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b) / b
}

/// Per-pole damper coefficient [N s/m] that gives the rigid rotor the damping ratio ζ on the
/// small-signal synchronising stiffness: D = n c R_p² = 2ζ√(K_s J). Used to make runs settle;
/// the tests compare with the closed form of whatever value is set.
fn damper_for(zeta: f64) -> f64 {
    let s = sim(&[]);
    let law = s.speed_model().machine_law();
    let p = &s.model.p;
    2.0 * zeta * (law.k_s * s.speed_model().polar_inertia()).sqrt() / (p.pole_count as f64 * p.pole_face_radius.powi(2))
}

const T0: f64 = 2.0e6;

#[test]
fn operating_point_is_a_static_equilibrium_for_both_torque_laws() {
    for (law, code) in [(TorqueLaw::Linear, 0.0), (TorqueLaw::Sinusoidal, 1.0)] {
        let mut s = sim(&[(spec::TORQUE_LAW.name, code)]);
        let inputs = Inputs {
            t_hyd: T0,
            ..Default::default()
        };
        assert!(s.initialize(0.0, &inputs).unwrap().is_empty());
        let o0 = s.outputs();
        let m = s.speed_model().machine_law();
        assert_eq!(m.law, law);
        // uniform machine: every pole face leads the field by the same δ with T(δ) = T_hyd
        let delta = m.lead_for_torque(T0).unwrap();
        let pp = m.pole_pairs;
        println!(
            "VALIDATION|operating point|{law:?}|T_el {:.10e} N m (T_hyd {T0:e})|load angle {:.6e} rad (closed form p·δ {:.6e})|speed {:.12} rad/s (grid {:.12})",
            o0.t_el,
            o0.load_angle,
            pp * delta,
            o0.speed,
            s.model.p.speed(50.0)
        );
        assert!(rel(o0.t_el, T0).abs() < 1e-12);
        assert!(
            rel(o0.load_angle, pp * delta).abs() < 1e-9,
            "{} vs {}",
            o0.load_angle,
            pp * delta
        );
        assert_eq!(o0.speed, s.model.p.speed(50.0));
        assert!((o0.p_el - T0 * o0.speed).abs() < 1e-9 * o0.p_el);
        // at equilibrium: the consistent acceleration vanishes (rotor and rim)
        let a = &s.state().a;
        let j = s.speed_model().polar_inertia();
        assert!(a[SLOT].abs() < 1e-12 * T0 / j, "{:e}", a[SLOT]);
        assert!(a.amax() < 1e-9, "{:e}", a.amax());
        // and it stays there
        for _ in 0..20 {
            s.step(0.01, &inputs).unwrap();
        }
        let o = s.outputs();
        assert!(rel(o.t_el, T0).abs() < 1e-9, "{}", o.t_el);
        assert!(rel(o.speed, o0.speed).abs() < 1e-13);
        assert!((o.pole_dr - o0.pole_dr).abs() < 1e-9 * o0.pole_dr);
        assert!((o.angle - o0.speed * 0.2).abs() < 1e-9);
    }
    // the two laws: same slope at zero load angle, the sinusoidal one leads more under load
    let [lin, sin] = [0.0, 1.0].map(|c| {
        let mut s = sim(&[(spec::TORQUE_LAW.name, c)]);
        s.initialize(
            0.0,
            &Inputs {
                t_hyd: 5e7,
                ..Default::default()
            },
        )
        .unwrap();
        s.outputs().load_angle
    });
    let m = sim(&[]).speed_model().machine_law();
    let x = m.pole_pairs * 5e7 / m.k_s;
    assert!(
        rel(lin, x).abs() < 1e-9 && rel(sin, x.asin()).abs() < 1e-9,
        "{lin} {sin}"
    );
    // beyond the pull-out torque there is no operating point: a warning, not a crash
    let mut s = sim(&[(spec::TORQUE_LAW.name, 1.0)]);
    let m = s.speed_model().machine_law();
    let notes = s
        .initialize(
            0.0,
            &Inputs {
                t_hyd: 1.01 * m.pull_out(),
                ..Default::default()
            },
        )
        .unwrap();
    assert!(
        notes.iter().any(|n| n.warning && n.text.contains("pull-out")),
        "{notes:?}"
    );
}

/// Load angle history after a T_hyd step from `t0` to `t1` (steps of `h` s).
fn step_response(set: &[(&str, f64)], t0: f64, t1: f64, h: f64, n: usize) -> (RimSim, Vec<Outputs>) {
    let mut s = sim(set);
    s.initialize(
        0.0,
        &Inputs {
            t_hyd: t0,
            ..Default::default()
        },
    )
    .unwrap();
    let inputs = Inputs {
        t_hyd: t1,
        ..Default::default()
    };
    let out = (0..n)
        .map(|_| {
            s.step(h, &inputs).unwrap();
            s.outputs()
        })
        .collect();
    (s, out)
}

/// Damped frequency [Hz] and damping ratio from the zero crossings and successive extrema of
/// y(t) (sampled every h).
fn frequency_and_damping(y: &[f64], h: f64) -> (f64, f64) {
    let mut crossings = Vec::new();
    for k in 1..y.len() {
        if y[k - 1] != 0.0 && (y[k - 1] < 0.0) != (y[k] < 0.0) {
            crossings.push((k - 1) as f64 * h + h * y[k - 1] / (y[k - 1] - y[k]));
        }
    }
    let half = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    let fd = 1.0 / (2.0 * half);
    // extrema between crossings: |y| ratio per half period = exp(−π ζ/√(1−ζ²))
    let idx = |t: f64| ((t / h).round() as usize).min(y.len() - 1);
    let peaks: Vec<f64> = crossings
        .windows(2)
        .map(|w| y[idx(w[0])..=idx(w[1])].iter().fold(0.0f64, |m, v| m.max(v.abs())))
        .collect();
    let lr = (peaks[0] / peaks[peaks.len() - 1]).ln() / (peaks.len() - 1) as f64;
    let zeta = lr / (PI * PI + lr * lr).sqrt();
    (fd, zeta)
}

#[test]
fn small_signal_oscillation_against_the_closed_form() {
    // After a 1 % T_hyd step the rotor swings on the synchronising stiffness:
    // ω_n = √(K/J), ζ = D/(2√(K J)), ω_d = ω_n√(1 − ζ²), K = K_s (linear law) or
    // K_s cos(pδ₀) (sinusoidal, at the operating point), J the rotor's polar inertia.
    let c = damper_for(0.05);
    for code in [0.0, 1.0] {
        let set = [
            (spec::MAG_C_TANGENTIAL.name, c),
            (spec::TORQUE_LAW.name, code),
            ("solver.max_step", 5e-4),
        ];
        let t1 = 1.01 * T0;
        let (s, out) = step_response(&set, T0, t1, 5e-4, 3000);
        let sm = s.speed_model();
        let m = sm.machine_law();
        let j = sm.polar_inertia();
        let pp = m.pole_pairs;
        let final_delta = m.lead_for_torque(t1).unwrap();
        let k = m.stiffness(final_delta);
        let wn = (k / j).sqrt();
        let zeta = m.damping / (2.0 * (k * j).sqrt());
        let fd = wn * (1.0 - zeta * zeta).sqrt() / (2.0 * PI);
        let y: Vec<f64> = out.iter().map(|o| o.load_angle - pp * final_delta).collect();
        let (f, z) = frequency_and_damping(&y, 5e-4);
        println!(
            "VALIDATION|electromechanical mode|law {code}|closed form f_d {fd:.5} Hz, zeta {zeta:.5}|simulated {f:.5} Hz ({:+.3} %), zeta {z:.5} ({:+.2} %)",
            100.0 * rel(f, fd),
            100.0 * rel(z, zeta)
        );
        // the rim is not rigid: the plates and the rim's own twist flexibility lower the
        // frequency slightly (Paper B's mode 2 sits within 1 % of the rigid closed form)
        assert!(rel(f, fd).abs() < 0.01, "{f} vs {fd}");
        assert!(rel(z, zeta).abs() < 0.03, "{z} vs {zeta}");
    }
}

#[test]
fn energy_balance_over_a_load_step() {
    // +10 % T_hyd step from the operating point, damper and structural damping on:
    // E(t) − E(0) = ∫(T_hyd − T_el)Ω dt + ∫P_def dt − ∫P_diss dt to integration accuracy.
    let c = damper_for(0.05);
    let mut worst = Vec::new();
    for (rho, h) in [(1.0, 1e-3), (1.0, 5e-4), (0.9, 1e-3)] {
        let set = [
            (spec::MAG_C_TANGENTIAL.name, c),
            ("solver.rho_inf", rho),
            ("solver.max_step", h),
        ];
        let mut s = sim(&set);
        s.initialize(
            0.0,
            &Inputs {
                t_hyd: T0,
                ..Default::default()
            },
        )
        .unwrap();
        let (k0, v0) = s.energy();
        let inputs = Inputs {
            t_hyd: 1.1 * T0,
            ..Default::default()
        };
        let (mut res, mut exchanged) = (0.0f64, 0.0f64);
        for _ in 0..100 {
            s.step(0.01, &inputs).unwrap();
            let (k, v) = s.energy();
            let l = s.ledger();
            res = res.max((k + v - k0 - v0 - l.net()).abs());
            exchanged = exchanged.max((l.hydraulic - l.electrical).abs());
        }
        let l = s.ledger();
        println!(
            "VALIDATION|energy balance|rho_inf {rho}, h {h:e} s, 1 s after +10 % T_hyd|max |dE - net work| {res:.3e} J|/ max |int (T_hyd - T_el) Omega| {:.3e}|/ int T_hyd Omega {:.3e}|dissipated {:.4e} J, deformation work {:.3e} J, int T_hyd Omega {:.4e} J",
            res / exchanged,
            res / l.hydraulic,
            l.dissipated,
            l.deformation,
            l.hydraulic
        );
        assert!(l.dissipated > 0.0);
        worst.push(res / exchanged);
    }
    // second order: halving the step divides the residual by ~4; ρ∞ = 0.9 adds the
    // numerical dissipation of the unresolved modes
    assert!(worst[0] < 1e-6 && worst[1] < 0.35 * worst[0], "{worst:?}");
    assert!(worst[2] < 1e-2, "{worst:?}");
}

#[test]
fn run_up_from_standstill_with_the_breaker_open() {
    // Constant T_hyd from rest, breaker open: the rotor accelerates at T/J; the rim expands
    // with Ω² and its growing inertia slows it by O(u/R); angular momentum H = ∫T dt exactly.
    let t_hyd = 1e7;
    let mut s = sim(&[("init.speed", 0.0)]);
    let inputs = Inputs {
        t_hyd,
        breaker: false,
        ..Default::default()
    };
    s.initialize(0.0, &inputs).unwrap();
    let j = s.speed_model().polar_inertia();
    assert_eq!(s.outputs().speed, 0.0);
    // (J(u) exceeds J₀ by 2 f_cᵀu: the magnetic pull has expanded the rim at standstill)
    assert!(
        rel(s.state().a[SLOT], t_hyd / j).abs() < 1e-4,
        "{}",
        rel(s.state().a[SLOT], t_hyd / j)
    );
    let mut worst_h = 0.0f64;
    let mut worst_w = 0.0f64;
    for k in 1..=100 {
        s.step(0.1, &inputs).unwrap();
        let t = 0.1 * k as f64;
        let o = s.outputs();
        worst_h = worst_h.max(rel(s.angular_momentum(), t_hyd * t).abs());
        worst_w = worst_w.max(rel(o.speed, t_hyd * t / j).abs());
        assert_eq!(o.t_el, 0.0);
    }
    let o = s.outputs();
    let omega_end = o.speed;
    let grid = s.model.p.speed(50.0);
    // the rim follows its quasi-static centrifugal state: the constant-speed static solution
    let mats = s.model.matrices(omega_end, 1.0).unwrap();
    let expect = s.model.mean_radial(&mats.u_static);
    let got = s.model.mean_radial(&s.state().q);
    println!(
        "VALIDATION|run-up|T_hyd {t_hyd:e} N m, breaker open, 0 -> {omega_end:.4} rad/s ({:.2} x synchronous) in 10 s|max |H - T t|/(T t) {worst_h:.2e}|max |Omega - T t/J|/Omega {worst_w:.2e}|rim expansion {:.5} mm vs static at that speed {:.5} mm",
        omega_end / grid,
        got * 1e3,
        expect * 1e3
    );
    assert!(omega_end > 1.2 * grid, "overspeed reached");
    assert!(worst_h < 1e-9, "{worst_h:e}");
    assert!(worst_w < 1e-3, "{worst_w:e}");
    assert!(rel(got, expect).abs() < 1e-3, "{got} vs {expect}");
}

#[test]
fn load_rejection_overspeeds_at_t_hyd_over_j() {
    let mut s = sim(&[]);
    let closed = Inputs {
        t_hyd: T0,
        ..Default::default()
    };
    s.initialize(0.0, &closed).unwrap();
    for _ in 0..5 {
        s.step(0.01, &closed).unwrap();
    }
    let open = Inputs {
        breaker: false,
        ..closed
    };
    let j = s.speed_model().polar_inertia();
    let (mut ts, mut ws) = (Vec::new(), Vec::new());
    for k in 0..50 {
        s.step(0.01, &open).unwrap();
        let o = s.outputs();
        assert_eq!(o.t_el, 0.0);
        assert_eq!(o.p_el, 0.0);
        if k >= 20 {
            ts.push(s.time());
            ws.push(o.speed);
        }
    }
    // least-squares slope of Ω(t)
    let n = ts.len() as f64;
    let (mt, mw) = (ts.iter().sum::<f64>() / n, ws.iter().sum::<f64>() / n);
    let slope = ts.iter().zip(&ws).map(|(t, w)| (t - mt) * (w - mw)).sum::<f64>()
        / ts.iter().map(|t| (t - mt).powi(2)).sum::<f64>();
    println!(
        "VALIDATION|load rejection|T_hyd {T0:e} N m, breaker opens at 0.05 s|dOmega/dt {slope:.6e} rad/s2|T_hyd/J {:.6e}|difference {:+.2e}",
        T0 / j,
        rel(slope, T0 / j)
    );
    assert!(rel(slope, T0 / j).abs() < 1e-3);
    assert!(s.outputs().speed > s.model.p.speed(50.0));
}

#[test]
fn synchronisation_is_kept_after_a_small_grid_frequency_step() {
    let c = damper_for(0.1);
    for code in [0.0, 1.0] {
        let mut s = sim(&[(spec::MAG_C_TANGENTIAL.name, c), (spec::TORQUE_LAW.name, code)]);
        let before = Inputs {
            t_hyd: T0,
            ..Default::default()
        };
        s.initialize(0.0, &before).unwrap();
        let delta0 = s.outputs().load_angle;
        let after = Inputs { f_grid: 50.1, ..before };
        let mut swing = 0.0f64;
        // 5 s: the swing decays by exp(−ζω_n t) = e^{−20}
        for _ in 0..500 {
            s.step(0.01, &after).unwrap();
            swing = swing.max((s.outputs().load_angle - delta0).abs());
        }
        let o = s.outputs();
        let grid = s.model.p.speed(50.1);
        println!(
            "VALIDATION|grid frequency step|law {code}, 50 -> 50.1 Hz, damper zeta 0.1|after 5 s: speed - grid {:.2e} rad/s|load angle {:.6e} (before {delta0:.6e})|largest swing {swing:.3e} rad|T_el {:.6e}",
            o.speed - grid,
            o.load_angle,
            o.t_el
        );
        assert!((o.speed - grid).abs() < 1e-9 * grid);
        assert!((o.load_angle - delta0).abs() < 1e-5 * delta0);
        assert!(
            swing > 10.0 * (o.load_angle - delta0).abs() && swing < 0.5,
            "pulled into step, no pole slip"
        );
        assert!(rel(o.t_el, T0).abs() < 1e-6);
    }
}

#[test]
fn the_closed_form_of_the_machine_law() {
    // the torque law of the machine is n times the pole's: K_s = n e² k_mt R_p²
    let s = sim(&[(spec::MAG_C_TANGENTIAL.name, 1e3)]);
    let p = &s.model.p;
    let m: SyncTorque = s.speed_model().machine_law();
    let n = p.pole_count as f64;
    assert!(rel(m.k_s, n * p.mag_k_tangential * p.pole_face_radius.powi(2)).abs() < 1e-15);
    assert!(rel(m.damping, n * 1e3 * p.pole_face_radius.powi(2)).abs() < 1e-15);
    assert_eq!(m.pole_pairs, 26.0);
    // J₀ = J_R + rim + poles (true pole positions)
    let sec = p.section();
    let j = p.hub_j
        + sec.rho * sec.area * 2.0 * PI * p.rim_radius.powi(3)
        + sec.rho * sec.inertia * 2.0 * PI * p.rim_radius
        + n * (p.pole_mass * (p.rim_radius + p.pole_offset).powi(2) + p.pole_j);
    assert!(
        rel(s.speed_model().polar_inertia(), j).abs() < 1e-9,
        "{} vs {j}",
        s.speed_model().polar_inertia()
    );
}

/// The constant-speed model as a linear structured system (its own time integration).
struct ConstantSpeed {
    mats: hydrogenerator::mechanics::rim::RimMatrices,
    lu: hydrogenerator::solver::bordered_banded::BorderedLu<f64>,
}

impl hydrogenerator::solver::genalpha::StructuredSystem for ConstantSpeed {
    fn mul_m(&self, x: &nalgebra::DVector<f64>) -> nalgebra::DVector<f64> {
        self.mats.m.mul(x)
    }
    fn mul_c(&self, x: &nalgebra::DVector<f64>) -> nalgebra::DVector<f64> {
        self.mats.c.mul(x)
    }
    fn mul_k(&self, x: &nalgebra::DVector<f64>) -> nalgebra::DVector<f64> {
        self.mats.k.mul(x)
    }
    fn solve_effective(&self, r: &nalgebra::DVector<f64>) -> nalgebra::DVector<f64> {
        self.lu.solve(r)
    }
}

#[test]
fn linearised_about_synchronous_speed_it_is_the_constant_speed_model() {
    // A free vibration about the synchronous steady state (T_hyd = 0, f_grid constant),
    // integrated by the constant-speed model (hub twist φ_R relative to the field frame) and by
    // the speed-state model (lead ψ = φ_R, rim relative to the hub), from the same initial
    // state. With Θ = ω_s t + ψ the Euler, Coriolis and centrifugal terms at Ω = ω_s + ψ̇
    // reduce to the constant-speed matrices: the trajectories agree to second order in the
    // amplitude, up to what the constant-speed model linearises away: the rotor's inertia
    // there is that of the undeformed rotor, J₀, while the speed model has J(u_s) =
    // J₀ + 2f_cᵀu_s + … of the rim expanded by the centrifugal and magnetic loads, 2.2e-4 more
    // (printed), which shifts the electromechanical swing by half of it in frequency.
    use hydrogenerator::solver::bordered_banded::{BorderedLu, RingArrow};
    use hydrogenerator::solver::genalpha::{GenAlpha, Kinematics};
    use nalgebra::DVector;
    let h = 2e-4;
    // amplitudes 10x smaller or larger give the same relative difference (measured: 6.9e-4,
    // 4.9e-4): it is not the amplitude but the expanded rim's inertia below
    let sc = 1.0;
    let set = [
        ("solver.rho_inf", 1.0),
        ("solver.max_step", h),
        (spec::MAG_C_TANGENTIAL.name, damper_for(0.05)),
    ];
    let mut s = sim(&set);
    let inputs = Inputs::default();
    s.initialize(0.0, &inputs).unwrap();
    let p = s.model.p.clone();
    let mats = s.matrices(&inputs).unwrap();
    // initial state in the constant-speed coordinates: steady state plus a perturbation
    let n = s.model.ndof();
    let mut q = mats.u_static.clone();
    let mut v = DVector::zeros(n);
    for i in 0..s.model.nr {
        q[dof::u(i)] += sc * 2e-6 * (3.0 * i as f64).cos();
        v[dof::v(i)] += sc * 1e-4 * (2.0 * i as f64).sin();
    }
    q[dof::XI] += sc * 1e-6;
    q[dof::TWIST] += sc * 1e-6;
    v[dof::TWIST] += sc * 1e-4;
    let amplitude = (&q - &mats.u_static).norm();
    // the same state in the speed model's coordinates
    let psi = q[dof::TWIST];
    let (sn, cs) = psi.sin_cos();
    let mut qn = q.clone();
    let mut vn = v.clone();
    qn[dof::XI] = cs * q[dof::XI] + sn * q[dof::ETA];
    qn[dof::ETA] = -sn * q[dof::XI] + cs * q[dof::ETA];
    vn[dof::XI] = cs * v[dof::XI] + sn * v[dof::ETA] + v[dof::TWIST] * qn[dof::ETA];
    vn[dof::ETA] = -sn * v[dof::XI] + cs * v[dof::ETA] - v[dof::TWIST] * qn[dof::XI];
    for i in 0..s.model.nr {
        qn[dof::v(i)] -= p.rim_radius * psi;
        qn[dof::psi(i)] -= psi;
        vn[dof::v(i)] -= p.rim_radius * v[dof::TWIST];
        vn[dof::psi(i)] -= v[dof::TWIST];
    }
    s.set_state(qn, vn).unwrap();
    // the constant-speed run
    let ga = GenAlpha::new(1.0);
    let eff = RingArrow::combination(&[
        (1.0 - ga.alpha_m, &mats.m),
        ((1.0 - ga.alpha_f) * ga.gamma * h, &mats.c),
        ((1.0 - ga.alpha_f) * ga.beta * h * h, &mats.k),
    ]);
    let sys = ConstantSpeed {
        lu: BorderedLu::new(&eff).unwrap(),
        mats: mats.clone(),
    };
    let a = BorderedLu::new(&mats.m)
        .unwrap()
        .solve(&(&mats.f_const - mats.c.mul(&v) - mats.k.mul(&q)));
    let mut old = Kinematics { q, v, a };
    let mut worst = 0.0f64;
    for _ in 0..50 {
        for _ in 0..10 {
            old = ga.step_structured(&sys, h, &mats.f_const, &old).unwrap();
        }
        s.step(10.0 * h, &inputs).unwrap();
        let new = s.to_field_frame(&s.state().q);
        worst = worst.max((&new - &old.q).norm() / amplitude);
    }
    let sm = s.speed_model();
    let us = &mats.u_static;
    let dj = (2.0 * sm.f_c.dot(us) + us.dot(&sm.m_cent.mul(us))) / sm.polar_inertia();
    println!("VALIDATION|constant-speed equivalence|free vibration about 50 Hz, 0.1 s|max |q(speed model) - q(constant speed)| / |perturbation| {worst:.2e}|J(u_s)/J_0 - 1 = {dj:.2e}");
    assert!(dj > 0.0 && dj < 5e-4);
    assert!(worst < 1e-3, "{worst:e}");
}

// ---------------------------------------------------------------------------------------
// The rigid 4-DOF machine (Krangfors G2) with the same speed state and torque law.

fn krangfors(set: &[(&str, f64)]) -> hydrogenerator::sim::rigid::RigidSim {
    let mut v = Machine::load("krangfors_g2", None).unwrap().effective_values();
    for s in hydrogenerator::sim::common_specs() {
        v.0.entry(s.name.to_string()).or_insert(s.default);
    }
    for (k, x) in set {
        v.set(k, *x);
    }
    let p = hydrogenerator::mechanics::rigid4dof::Rigid4DofParams::from_values(&v).unwrap();
    hydrogenerator::sim::rigid::RigidSim::new(p, SolverSettings::from_values(&v).unwrap())
}

#[test]
fn rigid_machine_run_up_is_exactly_t_over_j_and_load_rejection() {
    // no unbalance: the rotor equation is J_p Ω̇ = T_hyd, integrated exactly by the Newmark
    // update (constant acceleration)
    let mut s = krangfors(&[("unbalance.mass", 0.0), ("init.speed", 0.0)]);
    let open = Inputs {
        t_hyd: 1e6,
        breaker: false,
        ..Default::default()
    };
    s.initialize(0.0, &open).unwrap();
    let j = s.p.polar_inertia();
    let mut worst = 0.0f64;
    for k in 1..=200 {
        s.step(0.05, &open).unwrap();
        worst = worst.max((s.outputs().speed - 1e6 * 0.05 * k as f64 / j).abs() / s.outputs().speed);
    }
    println!(
        "VALIDATION|rigid run-up|Krangfors G2, T_hyd 1 MN m, breaker open, 10 s: max |Omega - T t/J_p|/Omega {worst:.1e}|final {:.4} rad/s ({:.2} x synchronous)",
        s.outputs().speed,
        s.outputs().speed / s.p.speed(50.0)
    );
    assert!(worst < 1e-12, "{worst:e}");
    assert!(s.outputs().speed > 1.2 * s.p.speed(50.0));
    // load rejection from the operating point (with the unbalance of [G2]): Ω̇ = T/J
    let mut s = krangfors(&[]);
    let closed = Inputs {
        t_hyd: 4e6,
        ..Default::default()
    };
    s.initialize(0.0, &closed).unwrap();
    let o = s.outputs();
    let law = s.p.sync_torque(1.0);
    assert!((o.t_el - 4e6).abs() < 1e-6 * 4e6, "{}", o.t_el);
    assert!((o.load_angle - law.pole_pairs * 4e6 / law.k_s).abs() < 1e-12);
    s.step(0.1, &closed).unwrap();
    assert!(
        (s.outputs().t_el - 4e6).abs() < 1e-4 * 4e6,
        "stays at the operating point"
    );
    let open = Inputs {
        breaker: false,
        ..closed
    };
    // (the slope after the jump: at the jump itself generalized-α with ρ∞ < 1 leaves an O(h)
    // offset of the velocity)
    s.step(0.1, &open).unwrap();
    let w0 = s.outputs().speed;
    s.step(0.4, &open).unwrap();
    let slope = (s.outputs().speed - w0) / 0.4;
    println!(
        "VALIDATION|rigid load rejection|Krangfors G2, T_hyd 4 MN m|dOmega/dt {slope:.8e}|T/J {:.8e}",
        4e6 / j
    );
    assert!((slope - 4e6 / j).abs() < 1e-6 * 4e6 / j);
    assert_eq!(s.outputs().t_el, 0.0);
}

#[test]
fn rigid_machine_swing_and_energy_balance() {
    // 1 % T_hyd step: the swing at √(K_s/J)/2π with ζ = D/(2√(K_s J)) (the preset's damper:
    // ζ = 0.10), and the energy balance with the unbalance of [G2] (rotor mass at 0.44 mm):
    // E(t) − E(0) = ∫(T_hyd − T_el)Ω dt − ∫q̇ᵀCq̇ dt.
    let h = 5e-4;
    let mut s = krangfors(&[("solver.max_step", h), ("solver.rho_inf", 1.0)]);
    let t0 = 4e6;
    s.initialize(
        0.0,
        &Inputs {
            t_hyd: t0,
            ..Default::default()
        },
    )
    .unwrap();
    let inputs = Inputs {
        t_hyd: 1.01 * t0,
        ..Default::default()
    };
    let law = s.p.sync_torque(1.0);
    let j = s.p.polar_inertia();
    let c = s.p.damping();
    let (k0, v0) = s.energy();
    let power = |s: &hydrogenerator::sim::rigid::RigidSim| {
        let o = s.outputs();
        let v = nalgebra::Vector4::from_iterator(s.state().v.iter().take(4).copied());
        (inputs.t_hyd - o.t_el) * o.speed - v.dot(&(c * v))
    };
    let (mut work, mut p0) = (0.0, power(&s));
    let (mut res, mut exchanged) = (0.0f64, 0.0f64);
    let mut y = Vec::new();
    for _ in 0..4000 {
        s.step(h, &inputs).unwrap();
        let p1 = power(&s);
        work += 0.5 * h * (p0 + p1);
        p0 = p1;
        let (k, v) = s.energy();
        res = res.max((k + v - k0 - v0 - work).abs());
        exchanged = exchanged.max(work.abs());
        y.push(s.outputs().load_angle - law.pole_pairs * 1.01 * t0 / law.k_s);
    }
    let (f, z) = frequency_and_damping(&y, h);
    let wn = (law.k_s / j).sqrt();
    let zeta = law.damping / (2.0 * (law.k_s * j).sqrt());
    let fd = wn * (1.0 - zeta * zeta).sqrt() / (2.0 * PI);
    println!(
        "VALIDATION|rigid swing|Krangfors G2, +1 % T_hyd|closed form {fd:.5} Hz, zeta {zeta:.5}|simulated {f:.5} Hz ({:+.3} %), zeta {z:.5}|energy residual {res:.3e} J / max |net work| {exchanged:.3e} J = {:.2e}",
        100.0 * rel(f, fd),
        res / exchanged
    );
    assert!(
        rel(f, fd).abs() < 1e-3 && rel(z, zeta).abs() < 5e-3,
        "{f} {fd} {z} {zeta}"
    );
    assert!(res < 1e-6 * exchanged, "{res} {exchanged}");
}
