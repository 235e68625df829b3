//! The time stepper (`solver::stepper`) against exact answers: linear oscillators and a
//! first-order ODE with closed-form solutions, a coupled first/second-order system against its
//! matrix exponential (measured orders), the spectral radius at infinity of both families,
//! exact energy conservation at ρ∞ = 1, a nonlinear oscillator, and the stepper's contract:
//! the convergence test's predicted-error clause against exact answers on a known contraction, the
//! sub-step bound refused before any work, Discard with the last good time, the
//! refactorisation policy's counts, bit-exact save/restore.

use hydrogenerator::bytes::{Reader, Writer};
use hydrogenerator::limits;
use hydrogenerator::solver::stepper::{
    self, Coefficients, Dynamics, Point, Refactorisation, Reuse, Scheme, State, Stepper,
};
use nalgebra::{DMatrix, DVector};

/// M a + C v + K q + c₃ q³ = B y + f(t),  ẏ = A y + D q  (n second-order DOFs, m first-order
/// states), dense.
#[derive(Clone)]
struct Linear {
    m2: DMatrix<f64>,
    c2: DMatrix<f64>,
    k2: DMatrix<f64>,
    b: DMatrix<f64>,
    a1: DMatrix<f64>,
    d: DMatrix<f64>,
    cubic: f64,
    force: fn(f64) -> f64,
    lu: Option<nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>>,
    /// Discard any state with |q₀| above this.
    limit: f64,
    drift_of: Option<usize>,
    residuals: usize,
    factorisations: usize,
}

fn zero_force(_: f64) -> f64 {
    0.0
}

impl Linear {
    fn new(m2: DMatrix<f64>, c2: DMatrix<f64>, k2: DMatrix<f64>) -> Self {
        let n = m2.nrows();
        Linear {
            m2,
            c2,
            k2,
            b: DMatrix::zeros(n, 0),
            a1: DMatrix::zeros(0, 0),
            d: DMatrix::zeros(0, n),
            cubic: 0.0,
            force: zero_force,
            lu: None,
            limit: f64::INFINITY,
            drift_of: None,
            residuals: 0,
            factorisations: 0,
        }
    }
    fn first_order(a1: DMatrix<f64>) -> Self {
        let m = a1.nrows();
        Linear {
            m2: DMatrix::zeros(0, 0),
            c2: DMatrix::zeros(0, 0),
            k2: DMatrix::zeros(0, 0),
            b: DMatrix::zeros(0, m),
            d: DMatrix::zeros(m, 0),
            a1,
            ..Linear::new(DMatrix::zeros(0, 0), DMatrix::zeros(0, 0), DMatrix::zeros(0, 0))
        }
    }
    fn n(&self) -> usize {
        self.m2.nrows()
    }
    fn m(&self) -> usize {
        self.a1.nrows()
    }
    /// The first-order form z = (q, v, y), ż = A z (no force, no cubic term).
    fn system_matrix(&self) -> DMatrix<f64> {
        let (n, m) = (self.n(), self.m());
        let minv = self.m2.clone().try_inverse().unwrap();
        let mut a = DMatrix::zeros(2 * n + m, 2 * n + m);
        a.view_mut((0, n), (n, n)).copy_from(&DMatrix::identity(n, n));
        a.view_mut((n, 0), (n, n)).copy_from(&(-&minv * &self.k2));
        a.view_mut((n, n), (n, n)).copy_from(&(-&minv * &self.c2));
        a.view_mut((n, 2 * n), (n, m)).copy_from(&(&minv * &self.b));
        a.view_mut((2 * n, 0), (m, n)).copy_from(&self.d);
        a.view_mut((2 * n, 2 * n), (m, m)).copy_from(&self.a1);
        a
    }
}

impl Dynamics for Linear {
    fn residual(&mut self, p: &Point) -> Result<DVector<f64>, String> {
        self.residuals += 1;
        let (n, m) = (self.n(), self.m());
        let mut r = DVector::zeros(n + m);
        let mut r2 = &self.m2 * &p.a + &self.c2 * &p.v + &self.k2 * &p.q - &self.b * &p.y;
        if n > 0 {
            r2[0] += self.cubic * p.q[0].powi(3) - (self.force)(p.t);
        }
        r.rows_mut(0, n).copy_from(&r2);
        r.rows_mut(n, m).copy_from(&(&p.yd - &self.a1 * &p.y - &self.d * &p.q));
        Ok(r)
    }
    fn factorise(&mut self, p: &Point, c: &Coefficients) -> Result<(), String> {
        self.factorisations += 1;
        let (n, m) = (self.n(), self.m());
        let mut j = DMatrix::zeros(n + m, n + m);
        let mut k = self.k2.clone();
        if n > 0 {
            k[(0, 0)] += 3.0 * self.cubic * p.q[0].powi(2);
        }
        j.view_mut((0, 0), (n, n))
            .copy_from(&(&self.m2 * c.a + &self.c2 * c.v + k * c.q));
        j.view_mut((0, n), (n, m)).copy_from(&(-&self.b * c.y));
        j.view_mut((n, 0), (m, n)).copy_from(&(-&self.d * c.q));
        j.view_mut((n, n), (m, m))
            .copy_from(&(DMatrix::identity(m, m) * c.yd - &self.a1 * c.y));
        self.lu = Some(j.lu());
        Ok(())
    }
    fn solve(&mut self, r: &DVector<f64>) -> Result<DVector<f64>, String> {
        self.lu
            .as_ref()
            .ok_or("no factorisation")?
            .solve(r)
            .ok_or_else(|| "singular tangent".to_string())
    }
    fn admissible(&mut self, s: &State) -> Result<(), String> {
        if !s.x.q.is_empty() && s.x.q[0].abs() > self.limit {
            return Err(format!("q0 = {} beyond {}", s.x.q[0], self.limit));
        }
        Ok(())
    }
    fn drift(&self, _q: &DVector<f64>, v: &DVector<f64>) -> Option<(f64, f64)> {
        self.drift_of.map(|i| (v[i], 1.0))
    }
}

fn m1(x: f64) -> DMatrix<f64> {
    DMatrix::from_element(1, 1, x)
}

/// Run `steps` steps of h from s.
fn run(sys: &mut Linear, rho: f64, policy: Refactorisation, s: &mut State, h: f64, steps: usize) -> Stepper {
    let mut st = Stepper::new(rho, policy);
    for _ in 0..steps {
        st.advance(sys, s, h, h).unwrap();
    }
    st
}

/// Error of the damped oscillator m q'' + c q' + k q = 0, q(0) = 1, q'(0) = 0, at T = 2 s
/// (state norm: q and q'/ω).
fn oscillator_error(zeta: f64, rho: f64, h: f64) -> f64 {
    let (m, k) = (2.0f64, 50.0f64);
    let w = (k / m).sqrt();
    let c = 2.0 * zeta * (k * m).sqrt();
    let mut sys = Linear::new(m1(m), m1(c), m1(k));
    let mut s = State::zeros(1, 0);
    s.x.q[0] = 1.0;
    Stepper::new(rho, Refactorisation::default())
        .consistent_rates(&mut sys, &mut s)
        .unwrap();
    let steps = (2.0 / h).round() as usize;
    run(&mut sys, rho, Refactorisation::default(), &mut s, h, steps);
    let t = s.t;
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let e = (-zeta * w * t).exp();
    let q = e * ((wd * t).cos() + zeta * w / wd * (wd * t).sin());
    let v = -e * w * w / wd * (wd * t).sin();
    ((s.x.q[0] - q).powi(2) + ((s.x.v[0] - v) / w).powi(2)).sqrt()
}

#[test]
fn oscillators_converge_at_second_order() {
    for zeta in [0.0, 0.05] {
        for rho in [1.0, 0.8, 0.5, 0.0] {
            let (e1, e2) = (oscillator_error(zeta, rho, 4e-3), oscillator_error(zeta, rho, 2e-3));
            let order = (e1 / e2).log2();
            eprintln!("oscillator zeta {zeta} rho {rho}: error {e1:.3e} -> {e2:.3e}, order {order:.3}");
            assert!(order > 1.9 && order < 2.1, "zeta {zeta} rho {rho}: order {order}");
        }
    }
}

#[test]
fn energy_is_conserved_exactly_at_rho_one_and_dissipated_below() {
    let m = DMatrix::from_row_slice(2, 2, &[2.0, 0.3, 0.3, 1.0]);
    let k = DMatrix::from_row_slice(2, 2, &[400.0, -100.0, -100.0, 900.0]);
    // a skew (gyroscopic) term does no work
    let c = DMatrix::from_row_slice(2, 2, &[0.0, 7.0, -7.0, 0.0]);
    let energy = |s: &State| 0.5 * s.x.v.dot(&(&m * &s.x.v)) + 0.5 * s.x.q.dot(&(&k * &s.x.q));
    for (rho, conserve) in [(1.0, true), (0.6, false)] {
        let mut sys = Linear::new(m.clone(), c.clone(), k.clone());
        let mut s = State::zeros(2, 0);
        s.x.q = DVector::from_vec(vec![0.1, -0.05]);
        s.x.v = DVector::from_vec(vec![0.0, 1.0]);
        Stepper::new(rho, Refactorisation::default())
            .consistent_rates(&mut sys, &mut s)
            .unwrap();
        let e0 = energy(&s);
        run(&mut sys, rho, Refactorisation::default(), &mut s, 0.01, 5000);
        let drift = (energy(&s) - e0) / e0;
        eprintln!("rho {rho}: relative energy change over 5000 steps {drift:.3e}");
        if conserve {
            assert!(drift.abs() < 1e-12, "rho = 1: energy drift {drift:e}");
        } else {
            assert!(drift < -1e-3, "rho < 1 must dissipate: {drift:e}");
        }
    }
}

/// y' = λ y, y(0) = 1: error at T = 1.
fn decay_error(lambda: f64, rho: f64, h: f64) -> f64 {
    let mut sys = Linear::first_order(m1(lambda));
    let mut s = State::zeros(0, 1);
    s.y[0] = 1.0;
    Stepper::new(rho, Refactorisation::default())
        .consistent_rates(&mut sys, &mut s)
        .unwrap();
    assert_eq!(s.yd[0], lambda);
    let steps = (1.0 / h).round() as usize;
    run(&mut sys, rho, Refactorisation::default(), &mut s, h, steps);
    (s.y[0] - (lambda * s.t).exp()).abs()
}

#[test]
fn first_order_ode_converges_at_second_order() {
    for lambda in [-2.0, 1.5] {
        for rho in [1.0, 0.5, 0.0] {
            let (e1, e2) = (decay_error(lambda, rho, 0.01), decay_error(lambda, rho, 0.005));
            let order = (e1 / e2).log2();
            eprintln!("y' = {lambda} y, rho {rho}: error {e1:.3e} -> {e2:.3e}, order {order:.3}");
            assert!(order > 1.9 && order < 2.1, "lambda {lambda} rho {rho}: order {order}");
        }
    }
}

/// Eigenvalues of the one-step map of (y, h ẏ) for y' = λ y at λh = `lh` (columns from unit
/// starts).
fn first_order_eigenvalues(rho: f64, lh: f64) -> Vec<nalgebra::Complex<f64>> {
    let h = 1.0;
    let mut cols = Vec::new();
    for (y0, yd0) in [(1.0, 0.0), (0.0, 1.0 / h)] {
        let mut sys = Linear::first_order(m1(lh / h));
        let mut s = State::zeros(0, 1);
        s.y[0] = y0;
        s.yd[0] = yd0;
        Stepper::new(rho, Refactorisation::default())
            .advance(&mut sys, &mut s, h, h)
            .unwrap();
        cols.push((s.y[0], s.yd[0] * h));
    }
    let a = nalgebra::Matrix2::new(cols[0].0, cols[1].0, cols[0].1, cols[1].1);
    a.complex_eigenvalues().iter().copied().collect()
}

fn first_order_spectral_radius(rho: f64, lh: f64) -> f64 {
    first_order_eigenvalues(rho, lh)
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max)
}

/// Spectral radius of the one-step map of (q, h v, h² a) for q'' = −ω² q at ωh = `wh`.
fn second_order_spectral_radius(rho: f64, wh: f64) -> f64 {
    let h = 1.0;
    let mut cols = Vec::new();
    for (q0, v0, a0) in [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)] {
        let mut sys = Linear::new(m1(1.0), m1(0.0), m1(wh * wh));
        let mut s = State::zeros(1, 0);
        (s.x.q[0], s.x.v[0], s.x.a[0]) = (q0, v0, a0);
        Stepper::new(rho, Refactorisation::default())
            .advance(&mut sys, &mut s, h, h)
            .unwrap();
        cols.push([s.x.q[0], s.x.v[0] * h, s.x.a[0] * h * h]);
    }
    let a = nalgebra::Matrix3::from_fn(|i, j| cols[j][i]);
    a.complex_eigenvalues().iter().map(|z| z.norm()).fold(0.0, f64::max)
}

#[test]
fn stiff_components_are_damped_to_rho_inf_in_both_families() {
    for rho in [1.0, 0.8, 0.5, 0.2, 0.0] {
        let r1 = first_order_spectral_radius(rho, -1e9);
        let r2 = second_order_spectral_radius(rho, 1e5);
        eprintln!("rho_inf {rho}: spectral radius at infinity first order {r1:.6}, second order {r2:.6}");
        // at infinity the roots meet in a double root −ρ∞ ([JWH00]; the principal pair of
        // [CH93]): its computed value is perturbed by the square root of the round-off and of
        // 1/|λh|, 1/(ωh)²
        assert!((r1 - rho).abs() < 1e-4, "first order: {r1} vs {rho}");
        assert!((r2 - rho).abs() < 1e-3, "second order: {r2} vs {rho}");
        // a resolved component: the principal root is e^{λh} to third order
        let principal = first_order_eigenvalues(rho, -1e-2)
            .iter()
            .map(|z| (z - (-1e-2f64).exp()).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(principal < 1e-6, "rho {rho}: principal root off by {principal:e}");
    }
}

#[test]
fn both_families_evaluate_at_one_intermediate_time() {
    for i in 0..=20 {
        let rho = i as f64 / 20.0;
        let s = Scheme::new(rho);
        assert!(
            ((1.0 - s.second.alpha_f) - s.first.alpha_f).abs() < 1e-15,
            "rho {rho}: {} vs {}",
            1.0 - s.second.alpha_f,
            s.first.alpha_f
        );
    }
}

/// q'' + 0.4 q' + 9 q = 2 y₁,  y₁' = −3 y₁ + 0.5 y₂ + 1.5 q,  y₂' = −0.5 y₂ − q: the error at
/// T = 2 s against exp(A T) z₀.
fn coupled_error(rho: f64, h: f64) -> f64 {
    let mut sys = Linear::new(m1(1.0), m1(0.4), m1(9.0));
    sys.b = DMatrix::from_row_slice(1, 2, &[2.0, 0.0]);
    sys.a1 = DMatrix::from_row_slice(2, 2, &[-3.0, 0.5, 0.0, -0.5]);
    sys.d = DMatrix::from_row_slice(2, 1, &[1.5, -1.0]);
    let z0 = DVector::from_vec(vec![0.2, -1.0, 0.7, 0.3]);
    let exact = (sys.system_matrix() * 2.0).exp() * &z0;
    let mut s = State::zeros(1, 2);
    s.x.q[0] = z0[0];
    s.x.v[0] = z0[1];
    s.y = z0.rows(2, 2).into_owned();
    Stepper::new(rho, Refactorisation::default())
        .consistent_rates(&mut sys, &mut s)
        .unwrap();
    run(
        &mut sys,
        rho,
        Refactorisation::default(),
        &mut s,
        h,
        (2.0 / h).round() as usize,
    );
    let got = DVector::from_vec(vec![s.x.q[0], s.x.v[0], s.y[0], s.y[1]]);
    (got - exact).norm() / z0.norm()
}

#[test]
fn coupled_first_and_second_order_system_matches_its_matrix_exponential() {
    for rho in [1.0, 0.9, 0.5, 0.0] {
        let (e1, e2, e3) = (
            coupled_error(rho, 0.02),
            coupled_error(rho, 0.01),
            coupled_error(rho, 0.005),
        );
        let (o1, o2) = ((e1 / e2).log2(), (e2 / e3).log2());
        eprintln!("coupled, rho {rho}: errors {e1:.3e} {e2:.3e} {e3:.3e}, orders {o1:.3} {o2:.3}");
        assert!(o2 > 1.9 && o2 < 2.1, "rho {rho}: order {o2}");
        assert!(e3 < 1e-3, "rho {rho}: error {e3}");
    }
}

#[test]
fn nonlinear_oscillator_converges_in_few_iterations_and_at_second_order() {
    // q'' + 0.1 q' + 10 q + 1000 q³ = 0 (Duffing): reference by a 16× finer step
    let make = || {
        let mut s = Linear::new(m1(1.0), m1(0.1), m1(10.0));
        s.cubic = 1e3;
        s
    };
    let end = |h: f64| {
        let mut sys = make();
        let mut s = State::zeros(1, 0);
        s.x.q[0] = 0.5;
        let mut st = Stepper::new(0.9, Refactorisation::default());
        st.consistent_rates(&mut sys, &mut s).unwrap();
        let mut most = 0;
        for _ in 0..(0.5 / h).round() as usize {
            st.advance(&mut sys, &mut s, h, h).unwrap();
            most = most.max(st.stats().last_iterations);
        }
        (s.x.q[0], most)
    };
    let (reference, _) = end(1e-3 / 16.0);
    let (q1, it1) = end(1e-3);
    let (q2, _) = end(5e-4);
    let order = ((q1 - reference) / (q2 - reference)).abs().log2();
    eprintln!("Duffing: most Newton iterations per sub-step {it1}, order {order:.3}");
    assert!(it1 <= 6, "{it1} iterations");
    assert!(order > 1.8 && order < 2.2, "order {order}");
}

/// A machine whose tangent is `scale` times the true one: on a linear system each Newton
/// correction is then θ = 1 − 1/scale times the previous one, exactly — the contraction the
/// predicted-error clause of the convergence test models ([`stepper::predicted_converged`]).
struct ScaledTangent {
    sys: Linear,
    scale: f64,
}

impl Dynamics for ScaledTangent {
    fn residual(&mut self, p: &Point) -> Result<DVector<f64>, String> {
        self.sys.residual(p)
    }
    fn factorise(&mut self, p: &Point, c: &Coefficients) -> Result<(), String> {
        // the tangent is linear in the coefficients
        let s = self.scale;
        let c = Coefficients {
            a: c.a * s,
            v: c.v * s,
            q: c.q * s,
            yd: c.yd * s,
            y: c.y * s,
        };
        self.sys.factorise(p, &c)
    }
    fn solve(&mut self, r: &DVector<f64>) -> Result<DVector<f64>, String> {
        self.sys.solve(r)
    }
}

#[test]
fn the_predicted_error_clause_needs_a_contraction_and_stops_within_the_tolerance() {
    // the clause on its own: no previous correction (the first iteration), no contraction
    assert!(!stepper::predicted_converged(0.0, f64::INFINITY));
    assert!(!stepper::predicted_converged(1e-3, 1e-3));
    assert!(!stepper::predicted_converged(2.0, 1.0));
    assert!(
        !stepper::predicted_converged(1.5, 3.0),
        "θ = ½: η‖dx‖ = 1.5 is beyond the tolerance"
    );
    assert!(stepper::predicted_converged(0.9, 3.0) && stepper::predicted_converged(2.0, 1e7));
    // a linear oscillator q'' + 100 q = 0 on a tangent contracting by θ: the accepted
    // acceleration against the exact one of the scheme (the true tangent: exact in one
    // iteration, confirmed by the second), each sub-step from the same state
    for theta in [0.01, 0.1, 0.3] {
        let sys = Linear::new(m1(1.0), m1(0.0), m1(100.0));
        let mut exact = ScaledTangent {
            sys: sys.clone(),
            scale: 1.0,
        };
        let mut slow = ScaledTangent {
            sys,
            scale: 1.0 / (1.0 - theta),
        };
        let mut s = State::zeros(1, 0);
        s.x.q[0] = 1.0;
        let mut se = Stepper::new(0.9, Refactorisation::default());
        se.consistent_rates(&mut exact, &mut s).unwrap();
        let mut ss = Stepper::new(0.9, Refactorisation::default());
        let (mut taken, mut correction_test) = (0, 0);
        let h = 1e-3;
        for _ in 0..300 {
            let a = se.substep(&mut exact, &s, h).unwrap();
            let b = ss.substep(&mut slow, &s, h).unwrap();
            let (a1, tol) = (a.x.a[0], limits::NEWTON_RTOL * a.x.a[0].abs() + limits::NEWTON_ATOL);
            assert!(
                (b.x.a[0] - a1).abs() <= tol,
                "θ = {theta}: error {:.3e} beyond the tolerance {tol:.3e} after {} iterations",
                (b.x.a[0] - a1).abs(),
                ss.stats().last_iterations
            );
            taken += ss.stats().last_iterations;
            // the correction test alone stops at the first k with |dx_k| ≤ tol, the
            // corrections being dx_k = (a₀ − a₁)(1 − θ)θ^(k−1)
            let mut d = (s.x.a[0] - a1).abs() * (1.0 - theta);
            let mut k = 1;
            while d > tol {
                d *= theta;
                k += 1;
            }
            correction_test += k;
            s = a;
        }
        eprintln!("θ = {theta}: {taken} iterations in 300 sub-steps, the correction test alone {correction_test}");
        assert!(
            taken < correction_test,
            "θ = {theta}: {taken} against {correction_test}"
        );
    }
}

#[test]
fn a_step_beyond_the_sub_step_bound_is_refused_before_any_work() {
    let mut sys = Linear::new(m1(1.0), m1(0.0), m1(1.0));
    let mut s = State::zeros(1, 0);
    s.x.q[0] = 1.0;
    let before = s.clone();
    let mut st = Stepper::new(0.9, Refactorisation::default());
    for (h, max_step) in [
        (1e6, 1e-3),
        (1e300, 1e-300),
        (f64::INFINITY, 1e-3),
        (f64::NAN, 1e-3),
        (0.0, 1e-3),
        (-1.0, 1e-3),
        (1.0, 0.0),
        (1.0, f64::NAN),
    ] {
        let e = st.advance(&mut sys, &mut s, h, max_step).unwrap_err();
        assert_eq!(e.time, 0.0);
        assert!(!e.reason.is_empty());
        if h == 1e6 {
            assert!(e.reason.contains("1.0000e9 sub-steps"), "{}", e.reason);
            assert!(e.reason.contains("MAX_SUBSTEPS_PER_STEP"), "{}", e.reason);
        }
    }
    assert_eq!(sys.residuals + sys.factorisations, 0, "work was done");
    assert_eq!(s, before);
    // the bound itself is admitted
    let (n, hs) = stepper::substeps(limits::MAX_SUBSTEPS_PER_STEP as f64 * 1e-3, 1e-3).unwrap();
    assert_eq!(n, limits::MAX_SUBSTEPS_PER_STEP);
    assert!((hs - 1e-3).abs() < 1e-15);
    assert!(stepper::substeps((limits::MAX_SUBSTEPS_PER_STEP + 1) as f64 * 1e-3, 1e-3).is_err());
}

#[test]
fn an_inadmissible_sub_step_is_discarded_with_the_last_good_time() {
    // q'' = −q from q = 0, v = 1: |q| passes 0.5 at t = asin(0.5) = 0.5236 s
    let mut sys = Linear::new(m1(1.0), m1(0.0), m1(1.0));
    sys.limit = 0.5;
    let mut s = State::zeros(1, 0);
    s.x.v[0] = 1.0;
    let mut st = Stepper::new(1.0, Refactorisation::default());
    let e = st.advance(&mut sys, &mut s, 1.0, 0.01).unwrap_err();
    assert!(e.reason.contains("beyond"), "{}", e.reason);
    assert!((e.time - 0.52).abs() < 1e-12, "last good time {}", e.time);
    assert_eq!(s.t, e.time);
    assert!(s.x.q[0] <= 0.5 && (s.x.q[0] - e.time.sin()).abs() < 1e-4);
}

#[test]
fn a_failure_after_an_odd_or_even_number_of_sub_steps_leaves_the_last_completed_one() {
    // `advance` alternates its sub-steps between the caller's state and a spare one: after a
    // failure the caller's state must be the last completed sub-step whichever held it.
    // q'' = −q from q = 0, v = 1 in sub-steps of 0.01 s: |q| = sin t passes 0.49 between
    // t = 0.51 and 0.52 (51 completed sub-steps: odd), 0.5 between 0.52 and 0.53 (52: even).
    for (limit, last_good) in [(0.49, 0.51), (0.5, 0.52)] {
        let mut sys = Linear::new(m1(1.0), m1(0.0), m1(1.0));
        sys.limit = limit;
        let mut s = State::zeros(1, 0);
        s.x.v[0] = 1.0;
        let mut st = Stepper::new(1.0, Refactorisation::default());
        let e = st.advance(&mut sys, &mut s, 1.0, 0.01).unwrap_err();
        assert!(e.reason.contains("beyond"), "{}", e.reason);
        assert!(
            (e.time - last_good).abs() < 1e-12,
            "limit {limit}: last good time {}",
            e.time
        );
        assert_eq!(s.t, e.time);
        // the state of that time, not of the rejected sub-step nor of the one before
        assert!(
            s.x.q[0] <= limit && (s.x.q[0] - e.time.sin()).abs() < 1e-4,
            "limit {limit}: q = {}",
            s.x.q[0]
        );
        assert!(
            (s.x.v[0] - e.time.cos()).abs() < 1e-3,
            "limit {limit}: v = {}",
            s.x.v[0]
        );
    }
}

/// A tangent a factor 20 too small: the iteration diverges.
struct Wrong(Linear);
impl Dynamics for Wrong {
    fn residual(&mut self, p: &Point) -> Result<DVector<f64>, String> {
        self.0.residual(p)
    }
    fn factorise(&mut self, p: &Point, c: &Coefficients) -> Result<(), String> {
        self.0.factorise(p, c)
    }
    fn solve(&mut self, r: &DVector<f64>) -> Result<DVector<f64>, String> {
        Ok(self.0.solve(r)? * 1.95)
    }
}

#[test]
fn a_newton_failure_is_reported_with_the_bound_and_keeps_the_state() {
    let mut sys = Wrong(Linear::new(m1(1.0), m1(0.0), m1(1.0)));
    let mut s = State::zeros(1, 0);
    s.x.q[0] = 1.0;
    let before = s.clone();
    let e = Stepper::new(0.9, Refactorisation::default())
        .advance(&mut sys, &mut s, 0.1, 0.01)
        .unwrap_err();
    assert!(e.reason.contains("did not converge in 30 iterations"), "{}", e.reason);
    assert_eq!((e.time, &s), (0.0, &before));
}

#[test]
fn the_refactorisation_policy_factorises_where_it_says() {
    let sys0 = Linear::new(m1(1.0), m1(0.1), m1(4.0));
    let start = || {
        let mut s = State::zeros(1, 0);
        s.x.q[0] = 1.0;
        s
    };
    // every sub-step: one factorisation per sub-step (a linear system converges at once)
    let (mut sys, mut s) = (sys0.clone(), start());
    let st = run(&mut sys, 0.9, Refactorisation::default(), &mut s, 0.01, 10);
    // 10 steps of one sub-step each, then 5 steps of 4 sub-steps
    let mut st2 = st.clone();
    for _ in 0..5 {
        st2.advance(&mut sys, &mut s, 0.04, 0.01).unwrap();
    }
    assert_eq!(st2.stats().substeps, 30);
    assert_eq!(st2.stats().factorisations, 30);
    assert_eq!(sys.factorisations, 30);
    assert!(st2.stats().iterations <= 60, "{:?}", st2.stats());
    // within a step: one per communication step
    let (mut sys, mut s) = (sys0.clone(), start());
    let mut st = Stepper::new(0.9, Refactorisation::within_step());
    for _ in 0..5 {
        st.advance(&mut sys, &mut s, 0.04, 0.01).unwrap();
    }
    assert_eq!((st.stats().substeps, st.stats().factorisations), (20, 5));
    // ... and again when the drift measure (here the velocity, scale 1) moves by 2 %
    let (mut sys, mut s) = (sys0.clone(), start());
    sys.drift_of = Some(0);
    let mut st = Stepper::new(0.9, Refactorisation::within_step());
    st.advance(&mut sys, &mut s, 0.4, 0.01).unwrap();
    let f = st.stats().factorisations;
    assert!(f > 2 && f < 40, "{f} factorisations over 40 sub-steps");
    assert_eq!(st.policy.reuse, Reuse::WithinStep);
}

#[test]
fn across_steps_keeps_the_tangent_over_communication_steps_until_the_policy_refreshes_it() {
    let sys0 = Linear::new(m1(1.0), m1(0.1), m1(4.0));
    let start = || {
        let mut s = State::zeros(1, 0);
        s.x.q[0] = 1.0;
        s
    };
    // a linear system without drift measure: one factorisation for the whole run
    let (mut sys, mut s) = (sys0.clone(), start());
    let mut st = Stepper::new(0.9, Refactorisation::across_steps());
    for _ in 0..5 {
        st.advance(&mut sys, &mut s, 0.04, 0.01).unwrap();
    }
    assert_eq!((st.stats().substeps, st.stats().factorisations), (20, 1));
    assert_eq!(sys.factorisations, 1);
    // the same trajectory as a fresh tangent at every sub-step (the first iteration is exact)
    let (mut sys2, mut s2) = (sys0.clone(), start());
    let mut st2 = Stepper::new(0.9, Refactorisation::default());
    for _ in 0..5 {
        st2.advance(&mut sys2, &mut s2, 0.04, 0.01).unwrap();
    }
    assert!((s.x.q[0] - s2.x.q[0]).abs() <= 1e-12, "{} vs {}", s.x.q[0], s2.x.q[0]);
    // a new sub-step length refactorises, and so does an invalidation (new matrices)
    st.advance(&mut sys, &mut s, 0.01, 0.005).unwrap();
    assert_eq!(st.stats().factorisations, 2);
    st.invalidate();
    st.advance(&mut sys, &mut s, 0.01, 0.005).unwrap();
    assert_eq!(st.stats().factorisations, 3);
    // with the drift measure (the velocity, scale 1): refreshed when it moves by 2 %, fewer
    // factorisations than the within-step policy's one per communication step
    let (mut sys, mut s) = (sys0.clone(), start());
    sys.drift_of = Some(0);
    let mut st = Stepper::new(0.9, Refactorisation::across_steps());
    for _ in 0..40 {
        st.advance(&mut sys, &mut s, 0.01, 0.01).unwrap();
    }
    let f = st.stats().factorisations;
    assert!(f > 2 && f < 40, "{f} factorisations over 40 communication steps");
    // the convergence-rate test: a stiff cubic makes the kept tangent slow, and the next
    // sub-step starts with a fresh one
    let mut sys = Linear::new(m1(0.1), m1(0.1), m1(10.0));
    sys.cubic = 1e3;
    let mut s = start();
    let mut st = Stepper::new(0.9, Refactorisation::across_steps());
    st.consistent_rates(&mut sys, &mut s).unwrap();
    for _ in 0..20 {
        st.advance(&mut sys, &mut s, 0.01, 0.01)
            .unwrap_or_else(|e| panic!("{e:?}"));
    }
    let f = st.stats().factorisations;
    assert!(
        f > 2 && f <= 40,
        "{f} factorisations over 20 sub-steps of a stiff cubic"
    );
}

/// Run `steps` communication steps of 0.013 with sub-steps of at most 0.005.
fn advance_n(st: &mut Stepper, sys: &mut Linear, s: &mut State, steps: usize) {
    for _ in 0..steps {
        st.advance(sys, s, 0.013, 0.005).unwrap();
    }
}

#[test]
fn save_and_restore_are_bit_exact_when_the_tangent_is_kept_across_steps() {
    let make = || {
        let mut s = Linear::new(m1(1.0), m1(0.1), m1(10.0));
        s.cubic = 20.0;
        s.b = DMatrix::from_row_slice(1, 1, &[0.3]);
        s.a1 = m1(-2.0);
        s.d = m1(1.0);
        s
    };
    let mut sys = make();
    let mut s = State::zeros(1, 1);
    s.x.q[0] = 0.5;
    s.y[0] = 0.1;
    let mut st = Stepper::new(0.8, Refactorisation::across_steps());
    st.consistent_rates(&mut sys, &mut s).unwrap();
    advance_n(&mut st, &mut sys, &mut s, 7);
    let mut w = Writer::default();
    s.save(&mut w);
    st.save(&mut w);
    let (s2, stats2, lin2) = {
        let (mut s2, mut st2, mut sys2) = (s.clone(), st.clone(), sys.clone());
        advance_n(&mut st2, &mut sys2, &mut s2, 9);
        (s2, st2.stats(), st2.linearisation().clone())
    };
    // the kept tangent is not the one of the restore point: a restore that simply
    // refactorised there would differ in the last bits (the iteration is modified Newton)
    let mut sf = s.clone();
    let mut stf = st.clone();
    stf.invalidate();
    let mut sysf = sys.clone();
    advance_n(&mut stf, &mut sysf, &mut sf, 9);
    // (a restore that merely invalidated would factorise anew where the straight run keeps
    // its tangent: another policy state and other counters)
    assert_ne!(stf.stats(), stats2);
    assert_ne!(*stf.linearisation(), lin2);
    // restored into fresh objects: bit for bit the straight run
    let mut r = Reader::new(&w.0);
    let mut s3 = State::load(&mut r, 1, 1).unwrap();
    let mut st3 = Stepper::new(0.8, Refactorisation::across_steps());
    st3.load(&mut r).unwrap();
    r.finish().unwrap();
    let mut sys3 = make();
    advance_n(&mut st3, &mut sys3, &mut s3, 9);
    assert_eq!(s3, s2, "restored run differs");
    assert_eq!(st3.stats(), stats2);
    assert_eq!(*st3.linearisation(), lin2);
    assert!(lin2.valid && lin2.point.is_some());
    // damaged bytes are refused, never a panic
    for cut in 0..w.0.len() {
        let mut r = Reader::new(&w.0[..cut]);
        let ok = State::load(&mut r, 1, 1).is_ok() && st3.load(&mut r).is_ok();
        assert!(!ok, "truncated at {cut} accepted");
    }
}

#[test]
fn save_and_restore_are_bit_exact() {
    let make = || {
        let mut s = Linear::new(m1(1.0), m1(0.1), m1(10.0));
        s.cubic = 1e3;
        s.b = DMatrix::from_row_slice(1, 1, &[0.3]);
        s.a1 = m1(-2.0);
        s.d = m1(1.0);
        s
    };
    let mut sys = make();
    let mut s = State::zeros(1, 1);
    s.x.q[0] = 0.5;
    s.y[0] = 0.1;
    let mut st = Stepper::new(0.8, Refactorisation::within_step());
    st.consistent_rates(&mut sys, &mut s).unwrap();
    for _ in 0..7 {
        st.advance(&mut sys, &mut s, 0.013, 0.005).unwrap();
    }
    let mut w = Writer::default();
    s.save(&mut w);
    st.save(&mut w);
    let straight = {
        let (mut s2, mut st2, mut sys2) = (s.clone(), st.clone(), sys.clone());
        for _ in 0..9 {
            st2.advance(&mut sys2, &mut s2, 0.013, 0.005).unwrap();
        }
        (s2, st2.stats())
    };
    // restore into fresh objects and continue
    let mut r = Reader::new(&w.0);
    let mut s3 = State::load(&mut r, 1, 1).unwrap();
    let mut st3 = Stepper::new(0.8, Refactorisation::within_step());
    st3.load(&mut r).unwrap();
    let mut sys3 = make();
    for _ in 0..9 {
        st3.advance(&mut sys3, &mut s3, 0.013, 0.005).unwrap();
    }
    assert_eq!(s3, straight.0, "restored run differs");
    assert_eq!(st3.stats(), straight.1);
    // damaged bytes are refused, never a panic
    for cut in 0..w.0.len() {
        let mut r = Reader::new(&w.0[..cut]);
        let ok = State::load(&mut r, 1, 1).is_ok() && st3.load(&mut r).is_ok();
        assert!(!ok, "truncated at {cut} accepted");
    }
    let mut nan = Writer::default();
    let mut bad = s.clone();
    bad.x.v[0] = f64::NAN;
    bad.save(&mut nan);
    assert!(State::load(&mut Reader::new(&nan.0), 1, 1).is_err());
}
