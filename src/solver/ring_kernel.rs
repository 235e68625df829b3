//! Products of a constant ring-arrow matrix ([`RingArrow`]) with vectors, laid out for the
//! vector unit: the time step's residual multiplies the same few matrices with new vectors
//! several times per sub-step, so each matrix is repacked once into entry streams over the
//! ring nodes (structure of arrays) and the products run over four nodes at a time.
//!
//! # Layout
//! For block kind B (D: diagonal, U: node i+1 columns, L: node i−1 columns, RH: hub columns)
//! and entry (a, c), the stream holds B_ac of node i at position i, for the padded node count
//! n_p = 4⌈n_r/4⌉ (zero beyond n_r). The L stream of node i is the block `lo[i−1]` (cyclic),
//! so that every stream is aligned with the row node and the ring closes without a branch:
//! the vector x is gathered into its components with one node of wrap-around on each side,
//! x_c[i−1], x_c[i], x_c[i+1] at positions i, i+1, i+2 of [`RingVec`]. The hub rows (HR
//! streams) are sums over the nodes, taken in four fixed partial sums.
//!
//! # Arithmetic
//! y_a(i) = Σ_c [D_ac(i) x_c(i) + U_ac(i) x_c(i+1) + L_ac(i) x_c(i−1) + RH_ac(i) x_hub,c],
//! y_hub = hh x_hub + Σ_i HR(i) x(i): the same sums as [`RingArrow::mul_into`] in another
//! order (round-off differs at the level of one unit in the last place of the terms). Every
//! lane performs the same operations in the same order whether the kernel runs two or four
//! lanes wide (no fused multiply-add, no reassociation), so the result is bit for bit the same
//! on every x86-64 processor: the AVX path is taken when the processor has it, for speed only.

use super::bordered_banded::RingArrow;

/// Nodes per chunk of the kernels.
const LANES: usize = 4;
/// Band streams: D, U, L × 9 entries.
const BAND: usize = 27;
/// Hub streams: RH (node rows, hub columns) and HR (hub rows, node columns) × 9 entries.
const HUB: usize = 18;

fn padded(nr: usize) -> usize {
    nr.div_ceil(LANES) * LANES
}

/// A vector of the ring-arrow structure by components: hub (3), and per DOF c of a node the
/// values of every node with one node of wrap-around on each side.
#[derive(Clone, Debug, Default)]
pub struct RingVec {
    pub hub: [f64; 3],
    /// c[k][i + 1] = x of node i, DOF k; c[k][0] = node n_r − 1; c[k][n_r + 1] = node 0;
    /// zero up to n_p + 2.
    c: [Vec<f64>; 3],
    nr: usize,
}

impl RingVec {
    /// Size for `nr` nodes (allocates only when the size changes).
    pub fn size(&mut self, nr: usize) {
        let len = padded(nr) + 2;
        if self.nr != nr || self.c[0].len() != len {
            self.nr = nr;
            for v in &mut self.c {
                *v = vec![0.0; len];
            }
        }
    }

    /// Gather x (length 3 + 3 n_r, hub first) into components.
    pub fn gather(&mut self, x: &[f64], nr: usize) {
        self.size(nr);
        assert_eq!(x.len(), 3 + 3 * nr, "RingVec::gather: length");
        self.hub.copy_from_slice(&x[..3]);
        let [c0, c1, c2] = &mut self.c;
        let (c0, c1, c2) = (&mut c0[1..=nr], &mut c1[1..=nr], &mut c2[1..=nr]);
        for (i, n) in x[3..].chunks_exact(3).enumerate() {
            c0[i] = n[0];
            c1[i] = n[1];
            c2[i] = n[2];
        }
        for c in &mut self.c {
            c[0] = c[nr];
            c[nr + 1] = c[1];
        }
    }

    /// DOF k of node i.
    #[inline]
    pub fn node(&self, k: usize, i: usize) -> f64 {
        self.c[k][i + 1]
    }

    /// xᵀy with y of the same ring (hub first, then DOF by DOF over the nodes).
    pub fn dot(&self, y: &RingOut) -> f64 {
        let nr = self.nr;
        let mut s = (0..3).fold(0.0, |s, k| s + self.hub[k] * y.hub[k]);
        for (xc, yc) in self.c.iter().zip(&y.c) {
            s = xc[1..=nr].iter().zip(&yc[..nr]).fold(s, |s, (a, b)| s + a * b);
        }
        s
    }
}

/// The result of a product by components: hub (3) and per DOF of a node the values of every
/// node (padded to n_p; beyond n_r zero).
#[derive(Clone, Debug, Default)]
pub struct RingOut {
    pub hub: [f64; 3],
    pub c: [Vec<f64>; 3],
}

impl RingOut {
    fn size(&mut self, np: usize) {
        for v in &mut self.c {
            if v.len() != np {
                *v = vec![0.0; np];
            }
        }
    }

    /// DOF k of node i.
    #[inline]
    pub fn node(&self, k: usize, i: usize) -> f64 {
        self.c[k][i]
    }

    /// Scatter into y (length 3 + 3 n_r, hub first).
    pub fn scatter(&self, y: &mut [f64]) {
        y[..3].copy_from_slice(&self.hub);
        let [c0, c1, c2] = &self.c;
        for (i, n) in y[3..].chunks_exact_mut(3).enumerate() {
            n[0] = c0[i];
            n[1] = c1[i];
            n[2] = c2[i];
        }
    }
}

/// A ring-arrow matrix repacked into entry streams ([module doc](self)), chunk by chunk of
/// four nodes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PackedRing {
    nr: usize,
    np: usize,
    /// Hub block, row-major.
    hh: [[f64; 3]; 3],
    /// Per chunk the band streams (kind · 9 + 3a + c): kinds D, U, L.
    band: Vec<[Lanes; BAND]>,
    /// Per chunk the hub streams (kinds RH, HR); empty when the matrix has no hub–node
    /// coupling.
    hub: Vec<[Lanes; HUB]>,
}

impl PackedRing {
    pub fn new(m: &RingArrow<f64>) -> Self {
        let nr = m.nr;
        let np = padded(nr);
        let mut band = vec![[[0.0; LANES]; BAND]; np / LANES];
        let mut hub = vec![[[0.0; LANES]; HUB]; np / LANES];
        for i in 0..nr {
            let prev = (i + nr - 1) % nr;
            let (b, h) = (&mut band[i / LANES], &mut hub[i / LANES]);
            let l = i % LANES;
            for a in 0..3 {
                for c in 0..3 {
                    let e = 3 * a + c;
                    b[e][l] = m.d[i][(a, c)];
                    b[9 + e][l] = m.up[i][(a, c)];
                    b[18 + e][l] = m.lo[prev][(a, c)];
                    h[e][l] = m.rh[i][(a, c)];
                    h[9 + e][l] = m.hr[i][(a, c)];
                }
            }
        }
        if hub.iter().flatten().flatten().all(|x| *x == 0.0) {
            hub.clear();
        }
        let mut hh = [[0.0; 3]; 3];
        for (a, row) in hh.iter_mut().enumerate() {
            for (c, x) in row.iter_mut().enumerate() {
                *x = m.hh[(a, c)];
            }
        }
        PackedRing { nr, np, hh, band, hub }
    }

    pub fn nr(&self) -> usize {
        self.nr
    }

    /// y = A x by components.
    pub fn mul_vec(&self, x: &RingVec, y: &mut RingOut) {
        assert!(
            x.nr == self.nr && x.c[0].len() == self.np + 2,
            "PackedRing::mul_vec: sizes"
        );
        y.size(self.np);
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx") {
                // SAFETY: the processor supports AVX (checked just above); the function is
                // the portable kernel compiled with AVX enabled, no other requirement.
                unsafe { mul_avx(self, x, y) };
                return;
            }
        }
        mul_body(self, x, y);
    }

    /// y = A x for vectors of the ring-arrow layout (hub first), with `w` as work.
    pub fn mul_into(&self, x: &[f64], y: &mut [f64], w: &mut (RingVec, RingOut)) {
        w.0.gather(x, self.nr);
        self.mul_vec(&w.0, &mut w.1);
        w.1.scatter(y);
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn mul_avx(m: &PackedRing, x: &RingVec, y: &mut RingOut) {
    mul_body(m, x, y)
}

type Lanes = [f64; LANES];

/// x_c(i − 1), x_c(i), x_c(i + 1) of the four nodes from i (positions i … i + 5 of a
/// [`RingVec`] component).
#[inline(always)]
fn neighbours(s: &[f64]) -> [Lanes; 3] {
    let w: &[f64; LANES + 2] = s.try_into().expect("six values");
    [
        [w[0], w[1], w[2], w[3]],
        [w[1], w[2], w[3], w[4]],
        [w[2], w[3], w[4], w[5]],
    ]
}

/// The kernel (written once, compiled for the baseline and for AVX).
#[inline(always)]
fn mul_body(m: &PackedRing, x: &RingVec, y: &mut RingOut) {
    let chunks = m.np / LANES;
    let has_hub = !m.hub.is_empty();
    let mut hub_acc = [[0.0; LANES]; 3];
    let [y0, y1, y2] = &mut y.c;
    let (y0, y1, y2) = (&mut y0[..m.np], &mut y1[..m.np], &mut y2[..m.np]);
    let [xc0, xc1, xc2] = &x.c;
    for j in 0..chunks {
        let at = j * LANES;
        let b = &m.band[j];
        let xs = [
            neighbours(&xc0[at..at + LANES + 2]),
            neighbours(&xc1[at..at + LANES + 2]),
            neighbours(&xc2[at..at + LANES + 2]),
        ];
        let mut acc = [[0.0; LANES]; 3];
        for (c, [xm, x0, xp]) in xs.iter().enumerate() {
            for (a, acc_a) in acc.iter_mut().enumerate() {
                let e = 3 * a + c;
                let (d, u, l) = (&b[e], &b[9 + e], &b[18 + e]);
                for k in 0..LANES {
                    acc_a[k] += d[k] * x0[k] + u[k] * xp[k] + l[k] * xm[k];
                }
            }
        }
        if has_hub {
            let h = &m.hub[j];
            for (c, [_, x0, _]) in xs.iter().enumerate() {
                let xh = x.hub[c];
                for a in 0..3 {
                    let e = 3 * a + c;
                    let (rh, hr) = (&h[e], &h[9 + e]);
                    for k in 0..LANES {
                        acc[a][k] += rh[k] * xh;
                        // padded nodes: HR is zero there and x finite (zero, or node 0)
                        hub_acc[a][k] += hr[k] * x0[k];
                    }
                }
            }
        }
        y0[at..at + LANES].copy_from_slice(&acc[0]);
        y1[at..at + LANES].copy_from_slice(&acc[1]);
        y2[at..at + LANES].copy_from_slice(&acc[2]);
    }
    for a in 0..3 {
        let hh = m.hh[a];
        let own = hh[0] * x.hub[0] + hh[1] * x.hub[1] + hh[2] * x.hub[2];
        let h = hub_acc[a];
        y.hub[a] = own + ((h[0] + h[1]) + (h[2] + h[3]));
    }
}

/// A ring-arrow matrix with few entries, as its nonzero entries (row, column, value) in the
/// order hub block, then per node its hub rows, hub columns, diagonal, upper and lower block.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SparseRing {
    n: usize,
    entries: Vec<(usize, usize, f64)>,
}

impl SparseRing {
    pub fn new(m: &RingArrow<f64>) -> Self {
        let nr = m.nr;
        let mut entries = Vec::new();
        let mut put = |r0: usize, c0: usize, b: &nalgebra::Matrix3<f64>| {
            for a in 0..3 {
                for c in 0..3 {
                    if b[(a, c)] != 0.0 {
                        entries.push((r0 + a, c0 + c, b[(a, c)]));
                    }
                }
            }
        };
        put(0, 0, &m.hh);
        for i in 0..nr {
            let (ri, rj) = (3 + 3 * i, 3 + 3 * ((i + 1) % nr));
            put(0, ri, &m.hr[i]);
            put(ri, 0, &m.rh[i]);
            put(ri, ri, &m.d[i]);
            put(ri, rj, &m.up[i]);
            put(rj, ri, &m.lo[i]);
        }
        SparseRing { n: 3 + 3 * nr, entries }
    }

    /// xᵀA x.
    pub fn quadratic_form(&self, x: &[f64]) -> f64 {
        assert_eq!(x.len(), self.n, "SparseRing::quadratic_form: length");
        self.entries.iter().fold(0.0, |s, &(r, c, v)| {
            // SAFETY: `new` builds every row and column index below n = 3 + 3 n_r, the
            // matrix's dimension, and x has length n (asserted above).
            let (xr, xc) = unsafe { (*x.get_unchecked(r), *x.get_unchecked(c)) };
            s + xr * v * xc
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DVector, Matrix3};

    fn sample(nr: usize, hub: bool) -> RingArrow<f64> {
        let mut m = RingArrow::zeros(nr);
        let f = |i: usize, k: usize| ((i * 7 + k * 13) % 17) as f64 - 8.0;
        m.hh = Matrix3::from_fn(f);
        for i in 0..nr {
            m.d[i] = Matrix3::from_fn(|a, c| f(i, 3 * a + c));
            m.up[i] = Matrix3::from_fn(|a, c| f(i + 1, 3 * a + c + 2));
            m.lo[i] = Matrix3::from_fn(|a, c| f(i + 3, 3 * a + c + 5));
            if hub {
                m.hr[i] = Matrix3::from_fn(|a, c| f(i + 5, 3 * a + c + 1));
                m.rh[i] = Matrix3::from_fn(|a, c| f(i + 2, 3 * a + c + 4));
            }
        }
        m
    }

    #[test]
    fn packed_product_matches_the_blocks() {
        for nr in [3, 4, 5, 7, 8, 52] {
            for hub in [false, true] {
                let m = sample(nr, hub);
                let x = DVector::from_fn(3 + 3 * nr, |i, _| ((i * 31) % 11) as f64 - 5.0);
                let want = m.mul(&x);
                let mut y = vec![0.0; x.len()];
                PackedRing::new(&m).mul_into(x.as_slice(), &mut y, &mut Default::default());
                let dense = m.to_dense() * &x;
                for i in 0..x.len() {
                    // small integers: both orders are exact
                    assert_eq!(y[i], want[i], "nr {nr}, hub {hub}, row {i}");
                    assert_eq!(y[i], dense[i]);
                }
            }
        }
    }

    #[test]
    fn sparse_quadratic_form_matches_the_product() {
        let nr = 6;
        let mut m = sample(nr, true);
        m.up[2] = Matrix3::zeros();
        m.d[4][(0, 1)] = 0.0;
        let x = DVector::from_fn(3 + 3 * nr, |i, _| ((i * 5) % 7) as f64 - 3.0);
        assert_eq!(SparseRing::new(&m).quadratic_form(x.as_slice()), x.dot(&m.mul(&x)));
    }

    #[test]
    fn both_kernels_agree_bit_for_bit() {
        let nr = 13;
        let mut m = sample(nr, true);
        m.d[3][(1, 2)] = std::f64::consts::PI;
        let p = PackedRing::new(&m);
        let x = DVector::from_fn(3 + 3 * nr, |i, _| (i as f64 * 0.37).sin() * 1e3);
        let mut xv = RingVec::default();
        xv.gather(x.as_slice(), nr);
        let (mut a, mut b) = (RingOut::default(), RingOut::default());
        p.mul_vec(&xv, &mut a);
        b.size(p.np);
        mul_body(&p, &xv, &mut b);
        assert_eq!(a.hub, b.hub);
        assert_eq!(a.c, b.c);
        let want = m.mul(&x);
        let mut y = vec![0.0; x.len()];
        a.scatter(&mut y);
        for i in 0..x.len() {
            assert!((y[i] - want[i]).abs() <= 1e-12 * want.amax(), "row {i}");
        }
    }
}
