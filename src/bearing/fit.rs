//! Eccentricity dependence of k^max and k^min: a table with monotone cubic interpolation,
//! or Paper A's exponential fit k(ε) = a e^{bε} + c e^{dε}, both with exact secant
//! integrals ([PaperA, eq. 10]).

use super::secant;
use super::BearingError;

/// Parameters of k(ε) = a e^{bε} + c e^{dε}.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExpFit {
    pub a: f64,
    pub b: f64,
    pub c: f64,
    pub d: f64,
}

/// (e^{bε} − 1)/b, continuous at b = 0.
#[inline]
fn expm1_over(b: f64, eps: f64) -> f64 {
    let x = b * eps;
    if x.abs() < 1e-8 {
        eps * (1.0 + 0.5 * x)
    } else {
        x.exp_m1() / b
    }
}

impl ExpFit {
    #[inline]
    pub fn eval(&self, eps: f64) -> (f64, f64) {
        let (eb, ed) = ((self.b * eps).exp(), (self.d * eps).exp());
        (self.a * eb + self.c * ed, self.a * self.b * eb + self.c * self.d * ed)
    }

    /// ∫₀^ε k.
    #[inline]
    pub fn integral(&self, eps: f64) -> f64 {
        self.a * expm1_over(self.b, eps) + self.c * expm1_over(self.d, eps)
    }

    #[inline]
    pub fn secant(&self, eps: f64) -> (f64, f64) {
        let (k, _) = self.eval(eps);
        let k0 = self.a + self.c;
        let dk0 = self.a * self.b + self.c * self.d;
        secant::from_integral(eps, self.integral(eps), k, k0, dk0)
    }

    /// Least-squares fit to (ε_i, y_i) by variable projection: for given exponents (b, d)
    /// the amplitudes (a, c) are linear; (b, d) are searched on a grid and refined by
    /// Nelder–Mead. Residuals are weighted by 1/(|y_i| + 0.01 max|y|) (the data span orders
    /// of magnitude). Returns the fit and its largest weighted relative error.
    pub fn fit(eps: &[f64], y: &[f64]) -> Result<(ExpFit, f64), BearingError> {
        if eps.len() != y.len() || eps.len() < 4 {
            return Err(BearingError::Fit("need at least 4 points".into()));
        }
        let ymax = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if ymax == 0.0 {
            return Ok((
                ExpFit {
                    a: 0.0,
                    b: 0.0,
                    c: 0.0,
                    d: 0.0,
                },
                0.0,
            ));
        }
        let w: Vec<f64> = y.iter().map(|v| 1.0 / (v.abs() + 0.01 * ymax)).collect();
        let amplitudes = |b: f64, d: f64| -> Option<(f64, f64, f64)> {
            // weighted normal equations of [e^{bε}, e^{dε}] (a, c) ≈ y
            let (mut s11, mut s12, mut s22, mut r1, mut r2) = (0.0, 0.0, 0.0, 0.0, 0.0);
            for i in 0..eps.len() {
                let (u, v) = ((b * eps[i]).exp() * w[i], (d * eps[i]).exp() * w[i]);
                let t = y[i] * w[i];
                s11 += u * u;
                s12 += u * v;
                s22 += v * v;
                r1 += u * t;
                r2 += v * t;
            }
            let det = s11 * s22 - s12 * s12;
            if det.abs() <= 1e-12 * s11 * s22 {
                // (near) equal exponents: one term only
                let a = r1 / s11;
                let cost: f64 = (0..eps.len())
                    .map(|i| ((a * (b * eps[i]).exp() - y[i]) * w[i]).powi(2))
                    .sum();
                return Some((a, 0.0, cost));
            }
            let a = (r1 * s22 - r2 * s12) / det;
            let c = (s11 * r2 - s12 * r1) / det;
            let cost: f64 = (0..eps.len())
                .map(|i| ((a * (b * eps[i]).exp() + c * (d * eps[i]).exp() - y[i]) * w[i]).powi(2))
                .sum();
            Some((a, c, cost))
        };
        let cost = |p: [f64; 2]| amplitudes(p[0], p[1]).map(|r| r.2).unwrap_or(f64::INFINITY);
        let mut best = ([0.0, 1.0], f64::INFINITY);
        let grid: Vec<f64> = (0..=40).map(|i| -10.0 + 0.75 * i as f64).collect();
        for (i, &b) in grid.iter().enumerate() {
            for &d in &grid[i + 1..] {
                let c = cost([b, d]);
                if c < best.1 {
                    best = ([b, d], c);
                }
            }
        }
        let p = nelder_mead(cost, best.0, 0.3, 400);
        let (a, c, _) = amplitudes(p[0], p[1]).ok_or_else(|| BearingError::Fit("degenerate".into()))?;
        let f = ExpFit { a, b: p[0], c, d: p[1] };
        let err = (0..eps.len())
            .map(|i| ((f.eval(eps[i]).0 - y[i]) * w[i]).abs())
            .fold(0.0, f64::max);
        Ok((f, err))
    }
}

fn nelder_mead(f: impl Fn([f64; 2]) -> f64, x0: [f64; 2], step: f64, iters: usize) -> [f64; 2] {
    let mut s = [x0, [x0[0] + step, x0[1]], [x0[0], x0[1] + step]];
    let mut v = [f(s[0]), f(s[1]), f(s[2])];
    for _ in 0..iters {
        let mut idx = [0usize, 1, 2];
        idx.sort_by(|a, b| v[*a].partial_cmp(&v[*b]).unwrap_or(std::cmp::Ordering::Equal));
        let (bi, mi, wi) = (idx[0], idx[1], idx[2]);
        let c = [(s[bi][0] + s[mi][0]) / 2.0, (s[bi][1] + s[mi][1]) / 2.0];
        let pt = |t: f64| [c[0] + t * (s[wi][0] - c[0]), c[1] + t * (s[wi][1] - c[1])];
        let r = pt(-1.0);
        let fr = f(r);
        if fr < v[bi] {
            let e = pt(-2.0);
            let fe = f(e);
            if fe < fr {
                s[wi] = e;
                v[wi] = fe;
            } else {
                s[wi] = r;
                v[wi] = fr;
            }
        } else if fr < v[mi] {
            s[wi] = r;
            v[wi] = fr;
        } else {
            let k = pt(0.5);
            let fk = f(k);
            if fk < v[wi] {
                s[wi] = k;
                v[wi] = fk;
            } else {
                for j in [mi, wi] {
                    s[j] = [(s[j][0] + s[bi][0]) / 2.0, (s[j][1] + s[bi][1]) / 2.0];
                    v[j] = f(s[j]);
                }
            }
        }
        let spread = (v[wi] - v[bi]).abs();
        if spread <= 1e-14 * v[bi].abs().max(1e-300) {
            break;
        }
    }
    let mut bi = 0;
    for j in 1..3 {
        if v[j] < v[bi] {
            bi = j;
        }
    }
    s[bi]
}

/// Table k(ε_i) with monotone piecewise-cubic Hermite interpolation (Fritsch & Carlson
/// 1980: no overshoot between the samples) and its exact running integral. Beyond the last
/// node the last cubic is continued (the caller flags such states as outside the table).
#[derive(Clone, Debug, PartialEq)]
pub struct Pchip {
    x: Vec<f64>,
    y: Vec<f64>,
    m: Vec<f64>,
    /// ∫_{x_0}^{x_i} k.
    cum: Vec<f64>,
}

impl Pchip {
    /// The nodes (ε_i, k_i) the table interpolates (what [`Pchip::new`] was given).
    pub fn nodes(&self) -> (&[f64], &[f64]) {
        (&self.x, &self.y)
    }

    pub fn new(x: &[f64], y: &[f64]) -> Result<Self, BearingError> {
        let n = x.len();
        if n < 2 || y.len() != n {
            return Err(BearingError::Table("need at least two (ε, k) rows".into()));
        }
        if x[0] != 0.0 {
            return Err(BearingError::Table(format!(
                "the table must start at ε = 0 (starts at {})",
                x[0]
            )));
        }
        if x.windows(2).any(|w| !(w[1] > w[0])) || x.iter().chain(y).any(|v| !v.is_finite()) {
            return Err(BearingError::Table(
                "ε must increase strictly and all values be finite".into(),
            ));
        }
        let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let del: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
        let mut m = vec![0.0; n];
        if n == 2 {
            m[0] = del[0];
            m[1] = del[0];
        } else {
            for i in 1..n - 1 {
                if del[i - 1] * del[i] > 0.0 {
                    let (w1, w2) = (2.0 * h[i] + h[i - 1], h[i] + 2.0 * h[i - 1]);
                    m[i] = (w1 + w2) / (w1 / del[i - 1] + w2 / del[i]);
                }
            }
            let end = |h0: f64, h1: f64, d0: f64, d1: f64| {
                let mut e = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
                if e * d0 <= 0.0 {
                    e = 0.0;
                } else if d0 * d1 <= 0.0 && e.abs() > 3.0 * d0.abs() {
                    e = 3.0 * d0;
                }
                e
            };
            m[0] = end(h[0], h[1], del[0], del[1]);
            m[n - 1] = end(h[n - 2], h[n - 3], del[n - 2], del[n - 3]);
        }
        let mut cum = vec![0.0; n];
        for i in 0..n - 1 {
            cum[i + 1] = cum[i] + h[i] * (0.5 * (y[i] + y[i + 1]) + h[i] * (m[i] - m[i + 1]) / 12.0);
        }
        Ok(Pchip {
            x: x.to_vec(),
            y: y.to_vec(),
            m,
            cum,
        })
    }

    pub fn x_max(&self) -> f64 {
        *self.x.last().expect("non-empty")
    }

    /// The nodes, slopes and running integrals (for [`super::table_bank::TableBank`]).
    pub(crate) fn parts(&self) -> (&[f64], &[f64], &[f64], &[f64]) {
        (&self.x, &self.y, &self.m, &self.cum)
    }

    /// Value, derivative and ∫₀^ε at ε.
    #[inline]
    pub fn eval_full(&self, e: f64) -> (f64, f64, f64) {
        let b = HermiteBasis::at(&self.x, e);
        let i = b.i;
        let [v, dv, iv] = b.combine(self.y[i], self.y[i + 1], self.m[i], self.m[i + 1]);
        (v, dv, self.cum[i] + iv)
    }

    #[inline]
    pub fn eval(&self, e: f64) -> (f64, f64) {
        let (v, d, _) = self.eval_full(e);
        (v, d)
    }

    #[inline]
    pub fn secant(&self, e: f64) -> (f64, f64) {
        let (v, _, s) = self.eval_full(e);
        secant::from_integral(e, s, v, self.y[0], self.m[0])
    }
}

/// The cubic Hermite basis of one ε on a node grid x (the segment x_i ≤ ε < x_{i+1}, the last
/// one continued beyond the end), shared by every table on that grid: with t = (ε − x_i)/h,
/// h = x_{i+1} − x_i, the value is Σ b_k (y_i, h m_i, y_{i+1}, h m_{i+1})_k, its derivative
/// Σ d_k (…)_k / h and its integral from x_i h Σ s_k (…)_k (Fritsch & Carlson 1980).
#[derive(Clone, Copy, Debug)]
pub(crate) struct HermiteBasis {
    pub i: usize,
    h: f64,
    b: [f64; 4],
    d: [f64; 4],
    s: [f64; 4],
}

impl HermiteBasis {
    /// The basis at ε = `e` on the nodes `x` (at least two, increasing).
    #[inline]
    pub fn at(x: &[f64], e: f64) -> Self {
        Self::on_segment(x, Self::segment(x, e), e)
    }

    /// The segment of ε = `e`: x_i ≤ ε < x_{i+1}, the last one beyond the end (and for an ε
    /// that compares with nothing, NaN), the first one below the start.
    #[inline]
    pub fn segment(x: &[f64], e: f64) -> usize {
        let n = x.len();
        if e >= x[n - 2] {
            n - 2
        } else {
            // binary search for x[i] <= e < x[i+1]
            match x.binary_search_by(|v| v.partial_cmp(&e).unwrap_or(std::cmp::Ordering::Less)) {
                Ok(i) => i.min(n - 2),
                Err(i) => i.saturating_sub(1).min(n - 2),
            }
        }
    }

    /// The basis at ε = `e` on segment `i` of the nodes `x` ([`HermiteBasis::segment`]).
    #[inline]
    pub fn on_segment(x: &[f64], i: usize, e: f64) -> Self {
        let h = x[i + 1] - x[i];
        let t = (e - x[i]) / h;
        let (t2, t3) = (t * t, t * t * t);
        let t4 = t2 * t2;
        HermiteBasis {
            i,
            h,
            b: [
                2.0 * t3 - 3.0 * t2 + 1.0,
                t3 - 2.0 * t2 + t,
                -2.0 * t3 + 3.0 * t2,
                t3 - t2,
            ],
            d: [
                6.0 * t2 - 6.0 * t,
                3.0 * t2 - 4.0 * t + 1.0,
                -6.0 * t2 + 6.0 * t,
                3.0 * t2 - 2.0 * t,
            ],
            s: [
                0.5 * t4 - t3 + t,
                0.25 * t4 - 2.0 * t3 / 3.0 + 0.5 * t2,
                -0.5 * t4 + t3,
                0.25 * t4 - t3 / 3.0,
            ],
        }
    }

    /// Value, derivative and integral over [x_i, ε] of the cubic through (y0, m0) at x_i and
    /// (y1, m1) at x_{i+1} (m the slopes).
    #[inline]
    pub fn combine(&self, y0: f64, y1: f64, m0: f64, m1: f64) -> [f64; 3] {
        [
            self.value(y0, y1, m0, m1),
            self.slope(y0, y1, m0, m1),
            self.integral(y0, y1, m0, m1),
        ]
    }

    /// The value of [`HermiteBasis::combine`] alone.
    #[inline]
    pub fn value(&self, y0: f64, y1: f64, m0: f64, m1: f64) -> f64 {
        let (b, h) = (&self.b, self.h);
        b[0] * y0 + b[1] * (m0 * h) + b[2] * y1 + b[3] * (m1 * h)
    }

    /// The derivative of [`HermiteBasis::combine`] alone.
    #[inline]
    pub fn slope(&self, y0: f64, y1: f64, m0: f64, m1: f64) -> f64 {
        let (d, h) = (&self.d, self.h);
        (d[0] * y0 + d[1] * (m0 * h) + d[2] * y1 + d[3] * (m1 * h)) / h
    }

    /// The integral over [x_i, ε] of [`HermiteBasis::combine`] alone.
    #[inline]
    pub fn integral(&self, y0: f64, y1: f64, m0: f64, m1: f64) -> f64 {
        let (s, h) = (&self.s, self.h);
        h * (s[0] * y0 + s[1] * (m0 * h) + s[2] * y1 + s[3] * (m1 * h))
    }
}

/// One k^max or k^min curve.
#[derive(Clone, Debug, PartialEq)]
pub enum Curve {
    Table(Pchip),
    Exp(ExpFit),
}

impl Curve {
    #[inline]
    pub fn eval(&self, e: f64) -> (f64, f64) {
        match self {
            Curve::Table(t) => t.eval(e),
            Curve::Exp(f) => f.eval(e),
        }
    }
    #[inline]
    pub fn secant(&self, e: f64) -> (f64, f64) {
        match self {
            Curve::Table(t) => t.secant(e),
            Curve::Exp(f) => f.secant(e),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exp_fit_recovers_exact_parameters_and_secant() {
        let truth = ExpFit {
            a: 2.0e5,
            b: 0.8,
            c: 1.5e3,
            d: 7.5,
        };
        let eps: Vec<f64> = (0..20).map(|i| i as f64 * 0.05).collect();
        let y: Vec<f64> = eps.iter().map(|e| truth.eval(*e).0).collect();
        let (f, err) = ExpFit::fit(&eps, &y).unwrap();
        assert!(err < 1e-6, "fit error {err} ({f:?})");
        for e in [0.1, 0.5, 0.9] {
            let q = secant::by_quadrature(|z| truth.eval(z).0, e, 2000);
            assert!((f.secant(e).0 - q).abs() / q < 1e-6);
            let d = (truth.secant(e + 1e-6).0 - truth.secant(e - 1e-6).0) / 2e-6;
            assert!((truth.secant(e).1 - d).abs() < 1e-5 * d.abs());
        }
    }

    #[test]
    fn pchip_integral_derivative_and_monotonicity() {
        let x: Vec<f64> = (0..12).map(|i| i as f64 * 0.08).collect();
        let y: Vec<f64> = x.iter().map(|e| 1.0 / (1.0 - e * e).powi(2)).collect();
        let p = Pchip::new(&x, &y).unwrap();
        for i in 0..x.len() {
            assert!((p.eval(x[i]).0 - y[i]).abs() < 1e-12 * y[i]);
        }
        let mut prev = 0.0;
        for i in 0..=880 {
            let e = i as f64 * 0.001;
            let (v, d, s) = p.eval_full(e);
            assert!(v >= prev - 1e-12, "not monotone at {e}");
            prev = v;
            if i % 97 == 0 && e > 0.01 {
                let fd = (p.eval(e + 1e-7).0 - p.eval(e - 1e-7).0) / 2e-7;
                assert!((d - fd).abs() < 1e-5 * fd.abs());
                let q = secant::by_quadrature(|z| p.eval(z).0, e, 4000) * e;
                assert!((s - q).abs() < 1e-9 * q, "integral {s} vs {q}");
            }
        }
        assert!(Pchip::new(&[0.1, 0.2], &[1.0, 2.0]).is_err());
        assert!(Pchip::new(&[0.0, 0.0], &[1.0, 2.0]).is_err());
    }
}
