//! block-Toeplitz operators on uniform panels, applied by FFT, and the block-circulant
//! preconditioner built from the same symbol.
//!
//! $P$ panels of width $h$ carry `ins` input and `outs` output channels (nodes) each; the
//! operator is $y_{I,a} = \sum_J\sum_b B_{I-J}(a, b)\,x_{J,b}$. The sequence $B_d$,
//! $|d| < P$, is laid out cyclically in a buffer of length $L \ge 2P$ (a 2-3-5 smooth number),
//! so that one real FFT per channel, a `outs` x `ins` product per frequency and one inverse FFT
//! per output channel give the product exactly (circulant embedding). The block symbol
//! $\hat B(\theta_j) = \sum_d B_d e^{-i\theta_j d}$ ($\theta_j = 2\pi j/L$) is kept, $(L/2+1)
//! \cdot$ `outs` $\cdot$ `ins` complex numbers.
//!
//! the preconditioner ([`Circulant`]) inverts the embedding circulant itself, frequency by
//! frequency (LU of each block): the exact inverse of the operator extended periodically
//! with period $L$, applied to the zero-padded vector and restricted to the $P$ panels.

use std::sync::Arc;

use num_complex::Complex64;
use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};

use crate::error::{Error, Result};

/// the smallest even 2-3-5 smooth number $\ge n$ (even lengths take realfft's fast path).
pub fn smooth_length(n: usize) -> usize {
    let mut m = n.max(2);
    m += m % 2;
    loop {
        let mut k = m;
        for p in [2, 3, 5] {
            while k % p == 0 {
                k /= p;
            }
        }
        if k == 1 {
            return m;
        }
        m += 2;
    }
}

/// true when `n` has no prime factor above 5.
fn is_smooth(mut n: usize) -> bool {
    for p in [2, 3, 5] {
        while n > 0 && n % p == 0 {
            n /= p;
        }
    }
    n == 1
}

/// the smallest 2-3-5 smooth number $\ge n$.
pub fn smooth_count(n: usize) -> usize {
    (n.max(1)..).find(|&k| is_smooth(k)).unwrap_or(n)
}

/// the FFT plans of one length.
#[derive(Clone)]
pub struct Plans {
    len: usize,
    forward: Arc<dyn RealToComplex<f64>>,
    inverse: Arc<dyn ComplexToReal<f64>>,
}

impl std::fmt::Debug for Plans {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Plans({})", self.len)
    }
}

impl Plans {
    /// plans for real transforms of length `len`.
    pub fn new(len: usize) -> Self {
        let mut planner = RealFftPlanner::<f64>::new();
        Plans {
            len,
            forward: planner.plan_fft_forward(len),
            inverse: planner.plan_fft_inverse(len),
        }
    }

    fn spectrum_len(&self) -> usize {
        self.len / 2 + 1
    }

    /// forward transform of `input` (length `len`, overwritten) into `out`.
    fn forward(&self, input: &mut [f64], out: &mut [Complex64]) {
        // lengths match by construction; realfft only fails on mismatched lengths
        let _ = self.forward.process(input, out);
    }

    /// inverse transform (unnormalised) of `spec` (overwritten) into `out`.
    fn inverse(&self, spec: &mut [Complex64], out: &mut [f64]) {
        // the imaginary parts of the first and last bins must vanish for a real signal
        spec[0].im = 0.0;
        let n = spec.len() - 1;
        if self.len % 2 == 0 {
            spec[n].im = 0.0;
        }
        let _ = self.inverse.process(spec, out);
    }
}

/// a block-Toeplitz operator applied by FFT.
#[derive(Debug, Clone)]
pub struct BlockToeplitz {
    panels: usize,
    outs: usize,
    ins: usize,
    plans: Plans,
    /// per frequency, an `outs` x `ins` block, row-major.
    symbol: Vec<Complex64>,
}

impl BlockToeplitz {
    /// bytes of the symbol of an operator with these sizes (for budgets before allocating).
    pub fn symbol_bytes(panels: usize, outs: usize, ins: usize) -> usize {
        (smooth_length(2 * panels) / 2 + 1) * outs * ins * std::mem::size_of::<Complex64>()
    }

    /// the operator with blocks `entry(d, a, b)` $= B_d(a, b)$, $|d| < P$.
    pub fn new(
        panels: usize,
        outs: usize,
        ins: usize,
        plans: &Plans,
        entry: impl Fn(i64, usize, usize) -> f64,
    ) -> Self {
        let len = plans.len;
        assert!(len >= 2 * panels, "FFT length below twice the panels");
        let nf = plans.spectrum_len();
        let mut symbol = vec![Complex64::new(0.0, 0.0); nf * outs * ins];
        let mut buf = vec![0.0; len];
        let mut spec = vec![Complex64::new(0.0, 0.0); nf];
        for a in 0..outs {
            for b in 0..ins {
                buf.iter_mut().for_each(|v| *v = 0.0);
                for d in 0..panels {
                    buf[d] = entry(d as i64, a, b);
                    if d > 0 {
                        buf[len - d] = entry(-(d as i64), a, b);
                    }
                }
                plans.forward(&mut buf, &mut spec);
                for (j, s) in spec.iter().enumerate() {
                    symbol[(j * outs + a) * ins + b] = *s;
                }
            }
        }
        BlockToeplitz {
            panels,
            outs,
            ins,
            plans: plans.clone(),
            symbol,
        }
    }

    /// the convolution $B_d(a, b) = \delta\,[d = 0, a = b] + r_a c_b k(dh + o^r_a - o^c_b)$ of a
    /// kernel $k$ of parity `parity` ($k(-x) = \pm k(x)$) with row and column node offsets
    /// symmetric about the panel centre (as Gauss nodes are): $k$ is evaluated for $d \ge 0$
    /// only, the blocks $d < 0$ follow by parity and the mirror $a \to$ `rows` $- 1 - a$.
    ///
    /// `smooth`: where $k$ is analytic in a disc of radius $|x|\sin\varphi$ about every
    /// $x \ge x_s$ (`smooth = Some((x_s, sin_phi))`; the sector of the rotated contour), a block
    /// $d$ with $dh - 2h \ge x_s$ is not evaluated entry by entry: $u \mapsto k(dh + u)$ on
    /// $[-2h, 2h]$ is expanded in Chebyshev polynomials, with as many terms as the Bernstein
    /// ellipse of the disc needs for $10^{-16}$ (about 6 to 20), from its values at as many
    /// points, and summed at the $u = o^r_a - o^c_b$ of the block by one precomputed table.
    #[allow(clippy::too_many_arguments)]
    pub fn convolution(
        panels: usize,
        plans: &Plans,
        h: f64,
        (row_offsets, row_scale): (&[f64], &[f64]),
        (col_offsets, col_scale): (&[f64], &[f64]),
        parity: f64,
        diagonal: f64,
        smooth: Option<(f64, f64)>,
        kernel: impl Fn(f64) -> f64,
    ) -> Self {
        const MAX_TERMS: usize = 24;
        let (r, c) = (row_offsets.len(), col_offsets.len());
        // T_j(u / (2h)) at every u of a block, j < MAX_TERMS
        let mut cheb = vec![0.0; MAX_TERMS * r * c];
        for a in 0..r {
            for b in 0..c {
                let t = (row_offsets[a] - col_offsets[b]) / (2.0 * h);
                let (mut t0, mut t1) = (1.0, t);
                for j in 0..MAX_TERMS {
                    cheb[j * r * c + a * c + b] = t0;
                    let t2 = 2.0 * t * t1 - t0;
                    t0 = t1;
                    t1 = t2;
                }
            }
        }
        let mut v = vec![0.0; panels * r * c];
        let mut coeffs = [0.0; MAX_TERMS];
        let mut samples = [0.0; MAX_TERMS];
        // the DCT matrices cos(j theta_i), theta_i = pi (i + 1/2)/k, for each size k
        let dct: Vec<Vec<f64>> = (0..=MAX_TERMS)
            .map(|k| {
                (0..k * k)
                    .map(|ji| {
                        let (j, i) = (ji / k.max(1), ji % k.max(1));
                        (j as f64 * std::f64::consts::PI * (i as f64 + 0.5) / k as f64).cos()
                    })
                    .collect()
            })
            .collect();
        for d in 0..panels {
            let centre = d as f64 * h;
            let block = &mut v[d * r * c..(d + 1) * r * c];
            let terms = smooth.and_then(|(xs, sin_phi)| {
                if centre - 2.0 * h < xs {
                    return None;
                }
                let a = (centre * sin_phi) / (2.0 * h);
                let rho = a + (a * a - 1.0).max(0.0).sqrt();
                (rho > 6.0).then(|| ((37.0 / rho.ln()).ceil() as usize + 2).min(MAX_TERMS))
            });
            match terms {
                Some(k) => {
                    // Chebyshev coefficients from the values at the k Chebyshev (first-kind)
                    // points of [-2h, 2h]
                    let table = &dct[k];
                    for (i, sv) in samples.iter_mut().take(k).enumerate() {
                        *sv = kernel(centre + 2.0 * h * table[k + i]);
                    }
                    for (j, cj) in coeffs.iter_mut().take(k).enumerate() {
                        let row = &table[j * k..(j + 1) * k];
                        let sum: f64 = row.iter().zip(&samples[..k]).map(|(a, b)| a * b).sum();
                        *cj = sum * if j == 0 { 1.0 } else { 2.0 } / k as f64;
                    }
                    block.iter_mut().for_each(|x| *x = 0.0);
                    for (j, cj) in coeffs.iter().take(k).enumerate() {
                        let tj = &cheb[j * r * c..(j + 1) * r * c];
                        for (x, t) in block.iter_mut().zip(tj) {
                            *x += cj * t;
                        }
                    }
                }
                None => {
                    for a in 0..r {
                        for b in 0..c {
                            block[a * c + b] = kernel(centre + row_offsets[a] - col_offsets[b]);
                        }
                    }
                }
            }
        }
        Self::new(panels, r, c, plans, |d, a, b| {
            let scale = row_scale[a] * col_scale[b];
            if d >= 0 {
                let id = if d == 0 && a == b { diagonal } else { 0.0 };
                id + scale * v[(d as usize * r + a) * c + b]
            } else {
                let (ma, mb) = (r - 1 - a, c - 1 - b);
                parity * scale * v[((-d) as usize * r + ma) * c + mb]
            }
        })
    }

    /// the $2 \times 2$ block operator of four operators of equal shape and length, with the
    /// channels of block row (column) $g$ at $g\cdot$`outs` (`ins`) within each panel.
    pub fn stack2(blocks: [[&BlockToeplitz; 2]; 2]) -> Result<Self> {
        let b00 = blocks[0][0];
        let (p, r, c, len) = (b00.panels, b00.outs, b00.ins, b00.plans.len);
        for row in &blocks {
            for b in row {
                if (b.panels, b.outs, b.ins, b.plans.len) != (p, r, c, len) {
                    return Err(Error::invalid(
                        "stacked operators",
                        "different shapes",
                        "four operators of one shape",
                    ));
                }
            }
        }
        let nf = b00.plans.spectrum_len();
        let (outs, ins) = (2 * r, 2 * c);
        let mut symbol = vec![Complex64::new(0.0, 0.0); nf * outs * ins];
        for j in 0..nf {
            for (gr, row) in blocks.iter().enumerate() {
                for (gc, b) in row.iter().enumerate() {
                    for a in 0..r {
                        for bb in 0..c {
                            symbol[(j * outs + gr * r + a) * ins + gc * c + bb] =
                                b.symbol[(j * r + a) * c + bb];
                        }
                    }
                }
            }
        }
        Ok(BlockToeplitz {
            panels: p,
            outs,
            ins,
            plans: b00.plans.clone(),
            symbol,
        })
    }

    /// panels, output and input channels.
    pub fn shape(&self) -> (usize, usize, usize) {
        (self.panels, self.outs, self.ins)
    }

    /// the spectra of the input channels of `x` (panel-major, `ins` values per panel).
    fn spectra(&self, x: &[f64], channels: usize) -> Vec<Complex64> {
        let (len, nf) = (self.plans.len, self.plans.spectrum_len());
        let mut out = vec![Complex64::new(0.0, 0.0); nf * channels];
        let mut buf = vec![0.0; len];
        for b in 0..channels {
            buf.iter_mut().for_each(|v| *v = 0.0);
            for i in 0..self.panels {
                buf[i] = x[i * channels + b];
            }
            self.plans.forward(&mut buf, &mut out[b * nf..(b + 1) * nf]);
        }
        out
    }

    /// back from per-frequency products `y` (channel-major spectra) into `out`
    /// (panel-major), adding.
    fn synthesise(&self, y: &mut [Complex64], channels: usize, out: &mut [f64]) {
        let (len, nf) = (self.plans.len, self.plans.spectrum_len());
        let mut buf = vec![0.0; len];
        let scale = 1.0 / len as f64;
        for a in 0..channels {
            self.plans.inverse(&mut y[a * nf..(a + 1) * nf], &mut buf);
            for i in 0..self.panels {
                out[i * channels + a] += buf[i] * scale;
            }
        }
    }

    /// $y \mathrel{+}= Bx$ (`x`: $P \cdot$ `ins`, `y`: $P \cdot$ `outs`, panel-major).
    pub fn apply_add(&self, x: &[f64], y: &mut [f64]) {
        self.product_add(&self.symbol, x, y);
    }

    /// $y \mathrel{+}=$ the operator of the per-frequency blocks `symbol` applied to `x`.
    fn product_add(&self, symbol: &[Complex64], x: &[f64], y: &mut [f64]) {
        let (nf, outs, ins) = (self.plans.spectrum_len(), self.outs, self.ins);
        let xs = self.spectra(x, ins);
        let mut ys = vec![Complex64::new(0.0, 0.0); nf * outs];
        let mut xj = vec![Complex64::new(0.0, 0.0); ins];
        for j in 0..nf {
            for (b, v) in xj.iter_mut().enumerate() {
                *v = xs[b * nf + j];
            }
            let blk = &symbol[j * outs * ins..(j + 1) * outs * ins];
            for a in 0..outs {
                let row = &blk[a * ins..(a + 1) * ins];
                let (mut re, mut im) = (0.0, 0.0);
                for (r, v) in row.iter().zip(&xj) {
                    re += r.re * v.re - r.im * v.im;
                    im += r.re * v.im + r.im * v.re;
                }
                ys[a * nf + j] = Complex64::new(re, im);
            }
        }
        self.synthesise(&mut ys, outs, y);
    }

    /// the block-circulant preconditioner of this (square) operator.
    pub fn circulant(&self) -> Result<Circulant> {
        Circulant::new(self.clone())
    }

    /// [`Self::circulant`], inverting the symbol in place (no second copy in memory).
    pub fn into_circulant(self) -> Result<Circulant> {
        Circulant::new(self)
    }
}

/// the inverse of the circulant embedding of a square [`BlockToeplitz`]: each frequency's
/// block inverted explicitly (LU with partial pivoting, then the columns of the identity), so
/// that applying it costs one block product per frequency, as the operator does.
#[derive(Debug, Clone)]
pub struct Circulant {
    panels: usize,
    n: usize,
    plans: Plans,
    inverse: Vec<Complex64>,
}

impl Circulant {
    fn new(op: BlockToeplitz) -> Result<Self> {
        let n = op.outs;
        if op.ins != n {
            return Err(Error::invalid(
                "preconditioner",
                format!("{} x {} blocks", op.outs, op.ins),
                "square blocks",
            ));
        }
        let nf = op.plans.spectrum_len();
        let mut inverse = op.symbol;
        let mut blk = vec![Complex64::new(0.0, 0.0); n * n];
        let mut piv = vec![0usize; n];
        let mut col = vec![Complex64::new(0.0, 0.0); n];
        for j in 0..nf {
            blk.copy_from_slice(&inverse[j * n * n..(j + 1) * n * n]);
            if !factor(&mut blk, &mut piv, n) {
                return Err(Error::not_converged(
                    "block-circulant preconditioner",
                    format!("the symbol is singular at frequency {j} of {nf}"),
                ));
            }
            let inv = &mut inverse[j * n * n..(j + 1) * n * n];
            for b in 0..n {
                col.iter_mut().enumerate().for_each(|(i, c)| {
                    *c = Complex64::new(if i == b { 1.0 } else { 0.0 }, 0.0)
                });
                solve(&blk, &piv, n, &mut col);
                for a in 0..n {
                    inv[a * n + b] = col[a];
                }
            }
        }
        Ok(Circulant {
            panels: op.panels,
            n,
            plans: op.plans.clone(),
            inverse,
        })
    }

    /// $C^{-1}x$ restricted to the panels (`x` zero-padded to the period).
    pub fn apply(&self, x: &[f64]) -> Vec<f64> {
        let helper = BlockToeplitz {
            panels: self.panels,
            outs: self.n,
            ins: self.n,
            plans: self.plans.clone(),
            symbol: Vec::new(),
        };
        let mut out = vec![0.0; self.panels * self.n];
        helper.product_add(&self.inverse, x, &mut out);
        out
    }
}

/// in-place LU with partial pivoting of an `n` x `n` row-major block; false if singular.
fn factor(a: &mut [Complex64], piv: &mut [usize], n: usize) -> bool {
    let scale = a.iter().fold(0.0f64, |m, v| m.max(v.norm_sqr()));
    for k in 0..n {
        let (mut p, mut best) = (k, 0.0);
        for i in k..n {
            let v = a[i * n + k].norm_sqr();
            if v > best {
                best = v;
                p = i;
            }
        }
        if best.is_nan() || best <= 1e-28 * scale {
            return false;
        }
        piv[k] = p;
        if p != k {
            for c in 0..n {
                a.swap(k * n + c, p * n + c);
            }
        }
        let inv = 1.0 / a[k * n + k];
        // the diagonal is kept inverted: the solves multiply
        a[k * n + k] = inv;
        for i in k + 1..n {
            let f = a[i * n + k] * inv;
            a[i * n + k] = f;
            for c in k + 1..n {
                let v = a[k * n + c];
                a[i * n + c] -= f * v;
            }
        }
    }
    true
}

/// solves with a factor of [`factor`].
fn solve(a: &[Complex64], piv: &[usize], n: usize, x: &mut [Complex64]) {
    for (k, &p) in piv.iter().enumerate().take(n) {
        x.swap(k, p);
    }
    for i in 0..n {
        let mut s = x[i];
        for c in 0..i {
            s -= a[i * n + c] * x[c];
        }
        x[i] = s;
    }
    for i in (0..n).rev() {
        let mut s = x[i];
        for c in i + 1..n {
            s -= a[i * n + c] * x[c];
        }
        x[i] = s * a[i * n + i];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// the FFT product against the dense sum, and the circulant inverse against the
    /// circulant product, on a random-looking block sequence.
    #[test]
    fn fft_product_is_the_dense_block_toeplitz_product() {
        let (p, n) = (7, 3);
        let entry = |d: i64, a: usize, b: usize| {
            let x = d as f64 + 0.3 * a as f64 - 0.2 * b as f64;
            (if d == 0 && a == b { 4.0 } else { 0.0 }) + 1.0 / (1.0 + x * x)
        };
        let plans = Plans::new(smooth_length(2 * p));
        let op = BlockToeplitz::new(p, n, n, &plans, entry);
        let x: Vec<f64> = (0..p * n).map(|k| ((k * 37 % 11) as f64 - 5.0) / 3.0).collect();
        let mut y = vec![0.0; p * n];
        op.apply_add(&x, &mut y);
        let mut worst = 0.0f64;
        for i in 0..p {
            for a in 0..n {
                let mut s = 0.0;
                for j in 0..p {
                    for b in 0..n {
                        s += entry(i as i64 - j as i64, a, b) * x[j * n + b];
                    }
                }
                worst = worst.max((s - y[i * n + a]).abs());
            }
        }
        assert!(worst < 1e-13, "FFT vs dense {worst:.1e}");
        // C^{-1} of the full period applied to C x (x on the whole period) gives x back
        let c = op.circulant().unwrap();
        let full = BlockToeplitz {
            panels: plans.len,
            outs: n,
            ins: n,
            plans: plans.clone(),
            symbol: op.symbol.clone(),
        };
        let circ = Circulant {
            panels: plans.len,
            ..c.clone()
        };
        let xs: Vec<f64> = (0..plans.len * n).map(|k| ((k * 13 % 7) as f64) - 3.0).collect();
        // the circulant product: spectra of the whole period
        let spec = full.spectra(&xs, n);
        let nf = plans.spectrum_len();
        let mut ys = vec![Complex64::new(0.0, 0.0); nf * n];
        for j in 0..nf {
            for a in 0..n {
                for b in 0..n {
                    ys[a * nf + j] += op.symbol[(j * n + a) * n + b] * spec[b * nf + j];
                }
            }
        }
        let mut cx = vec![0.0; plans.len * n];
        full.synthesise(&mut ys, n, &mut cx);
        let back = circ.apply(&cx);
        let err = back.iter().zip(&xs).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(err < 1e-12, "circulant inverse {err:.1e}");
    }
}
