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
pub const LANES: usize = 4;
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
        self.mul_vec_on(x, y, Kernel::detect());
    }

    /// [`PackedRing::mul_vec`] on the kernel `k`.
    fn mul_vec_on(&self, x: &RingVec, y: &mut RingOut, k: Kernel) {
        y.size(self.np);
        let hub = mul_fused_on([(self, x)], &mut OutSink(&mut y.c), k);
        y.hub = hub[0];
    }

    /// y = A x for vectors of the ring-arrow layout (hub first), with `w` as work.
    pub fn mul_into(&self, x: &[f64], y: &mut [f64], w: &mut (RingVec, RingOut)) {
        w.0.gather(x, self.nr);
        self.mul_vec(&w.0, &mut w.1);
        w.1.scatter(y);
    }
}

/// One value of each of the four nodes of a chunk.
pub type Lanes = [f64; LANES];

/// The products of one chunk of four nodes from [`mul_fused`]: per product, per DOF of a
/// node, the four nodes' values.
pub type ChunkProducts<const K: usize> = [[Lanes; 3]; K];

/// Where [`mul_fused`] hands the node rows of its products, chunk by chunk.
pub trait ChunkSink<const K: usize> {
    /// The node rows of the chunk of four nodes from node `i0`: `lanes` of the four nodes are
    /// real, the rest padding. Implementations should be `#[inline(always)]`, so that they are
    /// compiled into the kernel (with its instruction set).
    fn chunk(&mut self, i0: usize, lanes: usize, products: &ChunkProducts<K>);
}

/// A closure as a [`ChunkSink`].
pub struct SinkFn<F>(pub F);

impl<const K: usize, F: FnMut(usize, usize, &ChunkProducts<K>)> ChunkSink<K> for SinkFn<F> {
    #[inline(always)]
    fn chunk(&mut self, i0: usize, lanes: usize, products: &ChunkProducts<K>) {
        (self.0)(i0, lanes, products)
    }
}

/// The node rows of one product into the components of a [`RingOut`].
struct OutSink<'a>(&'a mut [Vec<f64>; 3]);

impl ChunkSink<1> for OutSink<'_> {
    #[inline(always)]
    fn chunk(&mut self, i0: usize, _lanes: usize, y: &ChunkProducts<1>) {
        for (dst, src) in self.0.iter_mut().zip(&y[0]) {
            dst[i0..i0 + LANES].copy_from_slice(src);
        }
    }
}

/// Which kernel runs the products: every lane performs the same operations in the same
/// order on both, so that they agree bit for bit ([module doc](self)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kernel {
    /// The portable kernel (four lanes in scalar or whatever vector code the baseline gives).
    Portable,
    /// The AVX kernel (x86-64 processors that have AVX).
    #[cfg(target_arch = "x86_64")]
    Avx,
}

impl Kernel {
    /// The fastest kernel this processor runs.
    fn detect() -> Self {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx") {
                return Kernel::Avx;
            }
        }
        Kernel::Portable
    }
}

/// K products y_k = A_k x_k in one pass over the ring ([module doc](self)): per chunk of four
/// nodes the node rows of every product are handed to `node` ([`ChunkSink::chunk`]), and
/// the hub rows of every product are returned. Each product's arithmetic is that of
/// [`PackedRing::mul_vec`]: the results are those of K separate products bit for bit, with
/// each chunk of the matrices and vectors read once, while it is in the cache.
pub fn mul_fused<const K: usize>(prods: [(&PackedRing, &RingVec); K], node: &mut impl ChunkSink<K>) -> [[f64; 3]; K] {
    mul_fused_on(prods, node, Kernel::detect())
}

/// [`mul_fused`] on the kernel `k`.
fn mul_fused_on<const K: usize>(
    prods: [(&PackedRing, &RingVec); K],
    node: &mut impl ChunkSink<K>,
    k: Kernel,
) -> [[f64; 3]; K] {
    const { assert!(K >= 1 && K <= 8, "mul_fused: one to eight products") };
    for (m, x) in &prods {
        assert!(
            x.nr == m.nr && x.c[0].len() == m.np + 2 && m.nr == prods[0].0.nr,
            "mul_fused: sizes"
        );
    }
    match k {
        Kernel::Portable => fused_portable(prods, node),
        #[cfg(target_arch = "x86_64")]
        // SAFETY: `Kernel::Avx` is only chosen when the processor supports AVX
        // (`Kernel::detect`), the one requirement of the AVX kernel.
        Kernel::Avx => unsafe { avx::fused(prods, node) },
    }
}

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

/// One chunk of one product, the portable kernel: the node rows into `acc`, the hub rows'
/// partial sums into `hub_acc`.
#[inline(always)]
fn chunk_product(m: &PackedRing, x: &RingVec, j: usize, acc: &mut [Lanes; 3], hub_acc: &mut [Lanes; 3]) {
    let at = j * LANES;
    let b = &m.band[j];
    let [xc0, xc1, xc2] = &x.c;
    let xs = [
        neighbours(&xc0[at..at + LANES + 2]),
        neighbours(&xc1[at..at + LANES + 2]),
        neighbours(&xc2[at..at + LANES + 2]),
    ];
    *acc = [[0.0; LANES]; 3];
    for (c, [xm, x0, xp]) in xs.iter().enumerate() {
        for (a, acc_a) in acc.iter_mut().enumerate() {
            let e = 3 * a + c;
            let (d, u, l) = (&b[e], &b[9 + e], &b[18 + e]);
            for k in 0..LANES {
                acc_a[k] += d[k] * x0[k] + u[k] * xp[k] + l[k] * xm[k];
            }
        }
    }
    if !m.hub.is_empty() {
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
}

/// The hub rows of a product from its partial sums.
#[inline(always)]
fn hub_rows(m: &PackedRing, x: &RingVec, hub_acc: &[Lanes; 3]) -> [f64; 3] {
    std::array::from_fn(|a| {
        let hh = m.hh[a];
        let own = hh[0] * x.hub[0] + hh[1] * x.hub[1] + hh[2] * x.hub[2];
        let h = hub_acc[a];
        own + ((h[0] + h[1]) + (h[2] + h[3]))
    })
}

/// The products one after the other with constant indices 0 … K − 1 (a loop over them would
/// leave the lanes unvectorised): `$body` with `$p` the product's index.
macro_rules! each_product {
    ($k:expr, $p:ident, $body:block) => {
        each_product!(@ $k, $p, $body, 0 1 2 3 4 5 6 7)
    };
    (@ $k:expr, $p:ident, $body:block, $($i:literal)*) => {$(
        if $i < $k {
            let $p = $i;
            $body
        }
    )*};
}

/// The portable fused kernel.
fn fused_portable<const K: usize>(prods: [(&PackedRing, &RingVec); K], node: &mut impl ChunkSink<K>) -> [[f64; 3]; K] {
    let (nr, np) = (prods[0].0.nr, prods[0].0.np);
    let mut hub_acc = [[[0.0; LANES]; 3]; K];
    let mut out = [[[0.0; LANES]; 3]; K];
    for j in 0..np / LANES {
        each_product!(K, p, {
            chunk_product(prods[p].0, prods[p].1, j, &mut out[p], &mut hub_acc[p]);
        });
        let at = j * LANES;
        node.chunk(at, (nr - at).min(LANES), &out);
    }
    std::array::from_fn(|p| hub_rows(prods[p].0, prods[p].1, &hub_acc[p]))
}

/// The AVX kernel: [`chunk_product`]'s operations on four lanes at once, in its order.
#[cfg(target_arch = "x86_64")]
mod avx {
    use super::{hub_rows, ChunkSink, Lanes, PackedRing, RingVec, LANES};
    use std::arch::x86_64::{__m256d, _mm256_add_pd, _mm256_loadu_pd, _mm256_mul_pd, _mm256_set1_pd};
    use std::arch::x86_64::{_mm256_setzero_pd, _mm256_storeu_pd};

    #[inline]
    #[target_feature(enable = "avx")]
    fn load(s: &Lanes) -> __m256d {
        // SAFETY: `s` is four initialised f64 values; the load has no alignment requirement.
        unsafe { _mm256_loadu_pd(s.as_ptr()) }
    }

    #[inline]
    #[target_feature(enable = "avx")]
    fn store(d: &mut Lanes, v: __m256d) {
        // SAFETY: `d` is four f64 values the function may write; no alignment requirement.
        unsafe { _mm256_storeu_pd(d.as_mut_ptr(), v) }
    }

    /// Four values of `s` from `at`.
    #[inline]
    #[target_feature(enable = "avx")]
    fn load_at(s: &[f64], at: usize) -> __m256d {
        load(s[at..at + LANES].try_into().expect("four values"))
    }

    /// One chunk `$j` of one product `$m` `$x`: the node rows (the value), the hub rows'
    /// partial sums added to `$hub_acc` (a macro, not a function: inlined into the kernel
    /// with its instruction set, which `#[inline(always)]` cannot ask for).
    macro_rules! chunk_product {
        ($m:expr, $x:expr, $j:expr, $hub_acc:expr) => {{
            let (m, x, j, hub_acc): (&PackedRing, &RingVec, usize, &mut [__m256d; 3]) = ($m, $x, $j, $hub_acc);
            let at = j * LANES;
            debug_assert!(j < m.band.len() && (m.hub.is_empty() || j < m.hub.len()));
            // SAFETY: j < n_p/4 = band.len() (the kernel's loop; `PackedRing::new` makes one
            // band entry per chunk)
            let b = unsafe { m.band.get_unchecked(j) };
            // x_c(i − 1), x_c(i), x_c(i + 1) of the four nodes
            let xs: [[__m256d; 3]; 3] = [0, 1, 2].map(|c| {
                // SAFETY: every component of x has n_p + 2 values (`RingVec::size`, sizes
                // asserted by `mul_fused_on`) and at + 6 = 4j + 6 ≤ n_p + 2 for j < n_p/4
                let s = unsafe { x.c[c].get_unchecked(at..at + LANES + 2) };
                [load_at(s, 0), load_at(s, 1), load_at(s, 2)]
            });
            let mut acc = [_mm256_setzero_pd(); 3];
            for (c, [xm, x0, xp]) in xs.iter().enumerate() {
                for (a, acc_a) in acc.iter_mut().enumerate() {
                    let e = 3 * a + c;
                    let du = _mm256_add_pd(_mm256_mul_pd(load(&b[e]), *x0), _mm256_mul_pd(load(&b[9 + e]), *xp));
                    *acc_a = _mm256_add_pd(*acc_a, _mm256_add_pd(du, _mm256_mul_pd(load(&b[18 + e]), *xm)));
                }
            }
            if !m.hub.is_empty() {
                // SAFETY: a non-empty hub has one entry per chunk, like the band
                // (`PackedRing::new`)
                let h = unsafe { m.hub.get_unchecked(j) };
                for (c, [_, x0, _]) in xs.iter().enumerate() {
                    let xh = _mm256_set1_pd(x.hub[c]);
                    for a in 0..3 {
                        let e = 3 * a + c;
                        acc[a] = _mm256_add_pd(acc[a], _mm256_mul_pd(load(&h[e]), xh));
                        // padded nodes: HR is zero there and x finite (zero, or node 0)
                        hub_acc[a] = _mm256_add_pd(hub_acc[a], _mm256_mul_pd(load(&h[9 + e]), *x0));
                    }
                }
            }
            acc
        }};
    }

    /// The fused kernel.
    #[target_feature(enable = "avx")]
    pub(super) fn fused<const K: usize>(
        prods: [(&PackedRing, &RingVec); K],
        node: &mut impl ChunkSink<K>,
    ) -> [[f64; 3]; K] {
        let (nr, np) = (prods[0].0.nr, prods[0].0.np);
        let mut hub_acc = [[_mm256_setzero_pd(); 3]; K];
        let mut out = [[[0.0; LANES]; 3]; K];
        for j in 0..np / LANES {
            each_product!(K, p, {
                let acc = chunk_product!(prods[p].0, prods[p].1, j, &mut hub_acc[p]);
                for a in 0..3 {
                    store(&mut out[p][a], acc[a]);
                }
            });
            let at = j * LANES;
            node.chunk(at, (nr - at).min(LANES), &out);
        }
        std::array::from_fn(|p| {
            let mut h = [[0.0; LANES]; 3];
            for a in 0..3 {
                store(&mut h[a], hub_acc[p][a]);
            }
            hub_rows(prods[p].0, prods[p].1, &h)
        })
    }
}

/// The node part of a vector of the ring-arrow layout (length 3 + 3 n_r, hub first) by
/// chunks of four nodes, per DOF of a node (the layout of [`ChunkProducts`]; zero beyond
/// n_r).
pub fn chunked_nodes(x: &[f64], nr: usize) -> Vec<[Lanes; 3]> {
    assert_eq!(x.len(), 3 + 3 * nr, "chunked_nodes: length");
    let mut out = vec![[[0.0; LANES]; 3]; padded(nr) / LANES];
    for (i, n) in x[3..].chunks_exact(3).enumerate() {
        for c in 0..3 {
            out[i / LANES][c][i % LANES] = n[c];
        }
    }
    out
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
    fn fused_products_are_the_separate_ones_bit_for_bit() {
        for (nr, hub) in [(13, true), (8, false), (5, true)] {
            let (m1, mut m2) = (sample(nr, hub), sample(nr, !hub));
            m2.d[1][(0, 2)] = std::f64::consts::E;
            let (p1, p2) = (PackedRing::new(&m1), PackedRing::new(&m2));
            let x = |s: f64| DVector::from_fn(3 + 3 * nr, |i, _| (i as f64 * s).sin() * 1e3);
            let (mut xa, mut xb) = (RingVec::default(), RingVec::default());
            xa.gather(x(0.37).as_slice(), nr);
            xb.gather(x(0.91).as_slice(), nr);
            let prods = [(&p1, &xa), (&p2, &xa), (&p1, &xb)];
            let want: Vec<RingOut> = prods
                .iter()
                .map(|(m, x)| {
                    let mut y = RingOut::default();
                    m.mul_vec(x, &mut y);
                    y
                })
                .collect();
            for kernel in [Kernel::Portable, Kernel::detect()] {
                let mut seen = vec![0; nr];
                let sink = &mut SinkFn(|i0, lanes, y: &ChunkProducts<3>| {
                    for k in 0..lanes {
                        seen[i0 + k] += 1;
                        for (p, w) in want.iter().enumerate() {
                            for c in 0..3 {
                                assert_eq!(y[p][c][k].to_bits(), w.node(c, i0 + k).to_bits(), "nr {nr}");
                            }
                        }
                    }
                });
                let hub = mul_fused_on(prods, sink, kernel);
                assert!(seen.iter().all(|s| *s == 1), "every node once");
                for (p, w) in want.iter().enumerate() {
                    assert_eq!(hub[p].map(f64::to_bits), w.hub.map(f64::to_bits));
                }
            }
        }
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
        p.mul_vec_on(&xv, &mut b, Kernel::Portable);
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
