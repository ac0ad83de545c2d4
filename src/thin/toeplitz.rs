//! block-Toeplitz operators on uniform panels, applied by FFT, and the block-circulant
//! preconditioner built from the same symbol.
//!
//! $P$ panels of width $h$ carry `ins` input and `outs` output channels (nodes) each; the
//! operator is $y_{I,a} = \sum_J\sum_b B_{I-J}(a, b)\,x_{J,b}$. The sequence $B_d$,
//! $|d| < P$, is laid out cyclically in a buffer of length $L \ge 2P$ (a 2-3-5 smooth number),
//! so that real FFTs of the channels, one `outs` x `ins` product per frequency and inverse
//! FFTs give the product exactly (circulant embedding).
//!
//! # the mirror symmetry
//! every operator here is a convolution with a kernel of parity $p$ between node sets that
//! are symmetric about the panel centre: with $a' = $ `outs` $-1-a$, $b' = $ `ins` $-1-b$,
//! $B_{-d}(a, b) = p\,B_d(a', b')$, so the symbol $\hat B(\theta) = \sum_d B_de^{-i\theta d}$
//! obeys $\hat B_{ab} = p\,\overline{\hat B_{a'b'}}$: only the rows $a < \lceil$`outs`$/2\rceil$
//! are stored (half the memory and half the traffic of a product). The vectors are the
//! even or odd extensions ($x_{b'}(P-1-J) = s\,x_b(J)$) of half-range vectors on the
//! positive panels, whose spectra obey
//! $\hat x_{b'}(\theta) = s\,e^{-i\theta(P-1)}\overline{\hat x_b(\theta)}$: only half the
//! channels are transformed forward, and the output, of parity $ps$, needs only half the
//! inverse transforms. The reflection maps the zero padding $[P, L)$ onto itself, so the
//! same holds for the periodic (circulant) operator.
//!
//! the preconditioner ([`Circulant`]) inverts the embedding circulant itself, frequency by
//! frequency (LU of each block; the inverse has the same symmetry): the exact inverse of
//! the operator extended periodically with period $L$, applied to the zero-padded vector
//! and restricted to the $P$ panels.

use std::sync::{Arc, Mutex};

use num_complex::Complex64;
use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};

use crate::error::{Error, Result};

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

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

/// the stored (leading) half of `n` mirrored channels, $\lceil n/2\rceil$.
fn half(n: usize) -> usize {
    n.div_ceil(2)
}

/// reusable buffers of the products (allocating and zeroing them per product cost a seventh
/// of a normal solve at a/H = 1e4).
#[derive(Default)]
struct Pool {
    real: Vec<Vec<f64>>,
    complex: Vec<Vec<Complex64>>,
}

/// the FFT plans of one length, with the buffers their products reuse.
#[derive(Clone)]
pub struct Plans {
    len: usize,
    forward: Arc<dyn RealToComplex<f64>>,
    inverse: Arc<dyn ComplexToReal<f64>>,
    pool: Arc<Mutex<Pool>>,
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
            pool: Arc::new(Mutex::new(Pool::default())),
        }
    }

    /// the transform length $L$.
    pub fn len(&self) -> usize {
        self.len
    }

    /// true for the empty length (never: lengths are at least 2).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    fn spectrum_len(&self) -> usize {
        self.len / 2 + 1
    }

    fn pool(&self) -> std::sync::MutexGuard<'_, Pool> {
        self.pool.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn take_real(&self, n: usize) -> Vec<f64> {
        let mut v = self.pool().real.pop().unwrap_or_default();
        v.clear();
        v.resize(n, 0.0);
        v
    }

    fn take_complex(&self, n: usize) -> Vec<Complex64> {
        let mut v = self.pool().complex.pop().unwrap_or_default();
        v.clear();
        v.resize(n, ZERO);
        v
    }

    fn give_real(&self, v: Vec<f64>) {
        let mut p = self.pool();
        if p.real.len() < 8 {
            p.real.push(v);
        }
    }

    fn give_complex(&self, v: Vec<Complex64>) {
        let mut p = self.pool();
        if p.complex.len() < 16 {
            p.complex.push(v);
        }
    }

    /// forward transform of `input` (length `len`, overwritten) into `out`.
    fn forward(&self, input: &mut [f64], out: &mut [Complex64], scratch: &mut [Complex64]) {
        // lengths match by construction; realfft only fails on mismatched lengths
        let _ = self.forward.process_with_scratch(input, out, scratch);
    }

    /// inverse transform (unnormalised) of `spec` (overwritten) into `out`.
    fn inverse(&self, spec: &mut [Complex64], out: &mut [f64], scratch: &mut [Complex64]) {
        // the imaginary parts of the first and last bins must vanish for a real signal
        spec[0].im = 0.0;
        let n = spec.len() - 1;
        if self.len % 2 == 0 {
            spec[n].im = 0.0;
        }
        let _ = self.inverse.process_with_scratch(spec, out, scratch);
    }

    fn scratch_len(&self) -> usize {
        self.forward
            .get_scratch_len()
            .max(self.inverse.get_scratch_len())
    }

    /// the spectra of the even (`parity` $= 1$) or odd ($-1$) extension of the half-range
    /// vector `half` ($P/2$ positive panels, `channels` values each, panel-major) to $P$
    /// panels, zero-padded to $L$: only the leading half of the channels is transformed.
    pub fn spectra(&self, half: &[f64], panels: usize, channels: usize, parity: f64) -> Spectra {
        let (len, nf, hp) = (self.len, self.spectrum_len(), panels / 2);
        debug_assert_eq!(half.len(), hp * channels);
        let hc = self.half_channels(channels);
        let mut data = self.take_complex(nf * hc);
        let mut buf = self.take_real(len);
        let mut scratch = self.take_complex(self.scratch_len());
        for c in 0..hc {
            buf.iter_mut().for_each(|v| *v = 0.0);
            let mirror = channels - 1 - c;
            for k in 0..hp {
                buf[hp + k] = half[k * channels + c];
                buf[hp - 1 - k] = parity * half[k * channels + mirror];
            }
            self.forward(&mut buf, &mut data[c * nf..(c + 1) * nf], &mut scratch);
        }
        self.give_real(buf);
        self.give_complex(scratch);
        Spectra {
            channels,
            parity,
            data,
        }
    }

    fn half_channels(&self, channels: usize) -> usize {
        half(channels)
    }

    /// an empty accumulator for the spectra of an output of `channels` channels and parity
    /// `parity`.
    pub fn accumulator(&self, channels: usize, parity: f64) -> Spectra {
        Spectra {
            channels,
            parity,
            data: self.take_complex(self.spectrum_len() * half(channels)),
        }
    }

    /// the positive half (panel-major) of the vector of spectra `y` on $P$ panels.
    pub fn synthesise(&self, mut y: Spectra, panels: usize) -> Vec<f64> {
        let (len, nf, hp, ch) = (self.len, self.spectrum_len(), panels / 2, y.channels);
        let mut out = vec![0.0; hp * ch];
        let mut buf = self.take_real(len);
        let mut scratch = self.take_complex(self.scratch_len());
        let scale = 1.0 / len as f64;
        for a in 0..half(ch) {
            self.inverse(&mut y.data[a * nf..(a + 1) * nf], &mut buf, &mut scratch);
            let mirror = ch - 1 - a;
            for k in 0..hp {
                out[k * ch + a] = buf[hp + k] * scale;
                if mirror != a {
                    out[k * ch + mirror] = y.parity * buf[hp - 1 - k] * scale;
                }
            }
        }
        self.give_real(buf);
        self.give_complex(scratch);
        self.give_complex(std::mem::take(&mut y.data));
        out
    }

    /// returns the buffer of spectra no longer needed.
    pub fn recycle(&self, mut s: Spectra) {
        self.give_complex(std::mem::take(&mut s.data));
    }
}

/// the spectra of the leading half of the channels of a mirror-symmetric vector (see the
/// module documentation), channel-major.
#[derive(Debug)]
pub struct Spectra {
    channels: usize,
    parity: f64,
    data: Vec<Complex64>,
}

/// a block-Toeplitz operator applied by FFT.
#[derive(Debug, Clone)]
pub struct BlockToeplitz {
    panels: usize,
    outs: usize,
    ins: usize,
    /// the kernel's parity $p$: $B_{-d}(a, b) = p\,B_d(a', b')$.
    parity: f64,
    plans: Plans,
    /// $e^{-i\theta_j(P-1)}$ per frequency.
    phase: Arc<Vec<Complex64>>,
    /// per frequency, the leading $\lceil$`outs`$/2\rceil$ rows of the `outs` x `ins` block,
    /// row-major.
    symbol: Vec<Complex64>,
}

impl BlockToeplitz {
    /// bytes of the symbol of an operator with these sizes (for budgets before allocating).
    pub fn symbol_bytes(panels: usize, outs: usize, ins: usize) -> usize {
        (smooth_length(2 * panels) / 2 + 1) * half(outs) * ins * std::mem::size_of::<Complex64>()
    }

    /// the operator of blocks $B_d(a, b)$ given for $d \ge 0$ by `entry(d, a, b)`, extended to
    /// $d < 0$ by the mirror symmetry with parity `parity` (which the caller's operator must
    /// have).
    pub fn new(
        panels: usize,
        outs: usize,
        ins: usize,
        parity: f64,
        plans: &Plans,
        entry: impl Fn(usize, usize, usize) -> f64,
    ) -> Self {
        let len = plans.len;
        assert!(len >= 2 * panels, "FFT length below twice the panels");
        let nf = plans.spectrum_len();
        let ho = half(outs);
        let mut symbol = vec![ZERO; nf * ho * ins];
        let mut buf = vec![0.0; len];
        let mut spec = vec![ZERO; nf];
        let mut scratch = vec![ZERO; plans.scratch_len()];
        for a in 0..ho {
            for b in 0..ins {
                buf.iter_mut().for_each(|v| *v = 0.0);
                let (ma, mb) = (outs - 1 - a, ins - 1 - b);
                for d in 0..panels {
                    buf[d] = entry(d, a, b);
                    if d > 0 {
                        buf[len - d] = parity * entry(d, ma, mb);
                    }
                }
                plans.forward(&mut buf, &mut spec, &mut scratch);
                for (j, s) in spec.iter().enumerate() {
                    symbol[(j * ho + a) * ins + b] = *s;
                }
            }
        }
        BlockToeplitz {
            panels,
            outs,
            ins,
            parity,
            plans: plans.clone(),
            phase: Arc::new(phases(panels, len)),
            symbol,
        }
    }

    /// the convolution $B_d(a, b) = \delta\,[d = 0, a = b] + r_a c_b k(dh + o^r_a - o^c_b)$ of a
    /// kernel $k$ of parity `parity` ($k(-x) = \pm k(x)$) with row and column node offsets
    /// and scales symmetric about the panel centre (as Gauss nodes and weights are): $k$ is
    /// evaluated for $d \ge 0$ only.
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
        let (r, c) = (row_offsets.len(), col_offsets.len());
        let v = kernel_blocks(panels, h, row_offsets, col_offsets, smooth, kernel);
        Self::new(panels, r, c, parity, plans, |d, a, b| {
            let id = if d == 0 && a == b { diagonal } else { 0.0 };
            id + row_scale[a] * col_scale[b] * v[(d * r + a) * c + b]
        })
    }

    /// panels, output and input channels.
    pub fn shape(&self) -> (usize, usize, usize) {
        (self.panels, self.outs, self.ins)
    }

    /// the kernel's parity.
    pub fn parity(&self) -> f64 {
        self.parity
    }

    /// the FFT plans.
    pub fn plans(&self) -> &Plans {
        &self.plans
    }

    /// `y` += this operator applied to `x` (spectra of the same plans; `y` of parity $p s$).
    pub fn multiply_add(&self, x: &Spectra, y: &mut Spectra) {
        debug_assert!(x.channels == self.ins && y.channels == self.outs);
        debug_assert!((y.parity - self.parity * x.parity).abs() < 0.5);
        let (nf, ins, ho) = (self.plans.spectrum_len(), self.ins, half(self.outs));
        let hi = half(ins);
        let mut xj = [ZERO; 64];
        let mut heap = Vec::new();
        let xj: &mut [Complex64] = if ins <= 64 {
            &mut xj[..ins]
        } else {
            heap.resize(ins, ZERO);
            &mut heap
        };
        for j in 0..nf {
            let w = x.parity * self.phase[j];
            for (b, v) in xj.iter_mut().enumerate().take(hi) {
                *v = x.data[b * nf + j];
            }
            for b in hi..ins {
                xj[b] = w * xj[ins - 1 - b].conj();
            }
            let blk = &self.symbol[j * ho * ins..(j + 1) * ho * ins];
            for a in 0..ho {
                let row = &blk[a * ins..(a + 1) * ins];
                let (mut re, mut im) = (0.0, 0.0);
                for (r, v) in row.iter().zip(xj.iter()) {
                    re += r.re * v.re - r.im * v.im;
                    im += r.re * v.im + r.im * v.re;
                }
                y.data[a * nf + j] += Complex64::new(re, im);
            }
        }
    }

    /// the operator applied to the half-range vector `x` of parity `parity` (the positive
    /// half of the even or odd extension), restricted to the positive panels.
    pub fn apply_half(&self, x: &[f64], parity: f64) -> Vec<f64> {
        let xs = self.plans.spectra(x, self.panels, self.ins, parity);
        let mut ys = self.plans.accumulator(self.outs, self.parity * parity);
        self.multiply_add(&xs, &mut ys);
        self.plans.recycle(xs);
        self.plans.synthesise(ys, self.panels)
    }

    /// the block-circulant preconditioner of this (square) operator.
    pub fn circulant(&self) -> Result<Circulant> {
        Circulant::new(self.clone())
    }

    /// [`Self::circulant`], inverting the symbol in place (no second copy in memory).
    pub fn into_circulant(self) -> Result<Circulant> {
        Circulant::new(self)
    }

    /// the full `outs` x `ins` block of frequency `j` (the stored rows and their mirrors).
    fn full_block(&self, j: usize, out: &mut [Complex64]) {
        let (outs, ins, ho) = (self.outs, self.ins, half(self.outs));
        let blk = &self.symbol[j * ho * ins..(j + 1) * ho * ins];
        for a in 0..outs {
            for b in 0..ins {
                out[a * ins + b] = if a < ho {
                    blk[a * ins + b]
                } else {
                    self.parity * blk[(outs - 1 - a) * ins + (ins - 1 - b)].conj()
                };
            }
        }
    }
}

/// $e^{-2\pi ij(P-1)/L}$, $j \le L/2$.
fn phases(panels: usize, len: usize) -> Vec<Complex64> {
    (0..=len / 2)
        .map(|j| {
            // reduce the phase before the trigonometry (j (P-1) mod L exactly in integers)
            let k = (j * (panels.max(1) - 1)) % len;
            let t = -2.0 * std::f64::consts::PI * k as f64 / len as f64;
            Complex64::new(t.cos(), t.sin())
        })
        .collect()
}

/// the kernel blocks $k(dh + o^r_a - o^c_b)$, $0 \le d < P$, `d`-major then row-major; far
/// blocks by Chebyshev expansion in the offset (see [`BlockToeplitz::convolution`]).
pub(crate) fn kernel_blocks(
    panels: usize,
    h: f64,
    row_offsets: &[f64],
    col_offsets: &[f64],
    smooth: Option<(f64, f64)>,
    kernel: impl Fn(f64) -> f64,
) -> Vec<f64> {
    let rc = row_offsets.len() * col_offsets.len();
    let mut v = vec![0.0; panels * rc];
    let blocks = Blocks::new(h, row_offsets, col_offsets, smooth);
    for d in 0..panels {
        blocks.block(d as f64 * h, &kernel, &mut v[d * rc..(d + 1) * rc]);
    }
    v
}

/// the largest number of Chebyshev terms of a far block.
const MAX_TERMS: usize = 24;

/// blocks $k(c + o^r_a - o^c_b)$ of one kernel at any centre $c$, with the offsets'
/// Chebyshev tables: where $k$ is analytic in discs of radius $|x|\sin\varphi$ about every
/// $|x| \ge x_s$ and $|c| - 2h \ge x_s$, from a Chebyshev expansion of $u \mapsto k(c + u)$ on
/// $[-2h, 2h]$ (offsets $|o^r_a - o^c_b| \le 2h$), otherwise entry by entry.
pub(crate) struct Blocks<'a> {
    h: f64,
    rows: &'a [f64],
    cols: &'a [f64],
    smooth: Option<(f64, f64)>,
    /// $T_j(u/2h)$ at the offsets of a block, $j <$ [`MAX_TERMS`].
    cheb: Vec<f64>,
    /// the DCT matrices $\cos(j\theta_i)$, $\theta_i = \pi(i + \frac12)/k$, for each size $k$.
    dct: Vec<Vec<f64>>,
}

impl<'a> Blocks<'a> {
    /// the tables of blocks of width `h` between `rows` and `cols` offsets.
    pub(crate) fn new(
        h: f64,
        rows: &'a [f64],
        cols: &'a [f64],
        smooth: Option<(f64, f64)>,
    ) -> Self {
        let (r, c) = (rows.len(), cols.len());
        let mut cheb = vec![0.0; MAX_TERMS * r * c];
        for a in 0..r {
            for b in 0..c {
                let t = (rows[a] - cols[b]) / (2.0 * h);
                let (mut t0, mut t1) = (1.0, t);
                for j in 0..MAX_TERMS {
                    cheb[j * r * c + a * c + b] = t0;
                    let t2 = 2.0 * t * t1 - t0;
                    t0 = t1;
                    t1 = t2;
                }
            }
        }
        let dct = (0..=MAX_TERMS)
            .map(|k| {
                (0..k * k)
                    .map(|ji| {
                        let (j, i) = (ji / k.max(1), ji % k.max(1));
                        (j as f64 * std::f64::consts::PI * (i as f64 + 0.5) / k as f64).cos()
                    })
                    .collect()
            })
            .collect();
        Blocks {
            h,
            rows,
            cols,
            smooth,
            cheb,
            dct,
        }
    }

    /// the block at centre `centre` into `block` (row-major).
    pub(crate) fn block(&self, centre: f64, kernel: &impl Fn(f64) -> f64, block: &mut [f64]) {
        let (h, r, c) = (self.h, self.rows.len(), self.cols.len());
        let terms = self.smooth.and_then(|(xs, sin_phi)| {
            if centre.abs() - 2.0 * h < xs {
                return None;
            }
            let a = (centre.abs() * sin_phi) / (2.0 * h);
            let rho = a + (a * a - 1.0).max(0.0).sqrt();
            (rho > 6.0).then(|| ((37.0 / rho.ln()).ceil() as usize + 2).min(MAX_TERMS))
        });
        match terms {
            Some(k) => {
                // Chebyshev coefficients from the values at the k Chebyshev (first-kind)
                // points of [-2h, 2h]
                let table = &self.dct[k];
                let mut samples = [0.0; MAX_TERMS];
                for (i, sv) in samples.iter_mut().take(k).enumerate() {
                    *sv = kernel(centre + 2.0 * h * table[k + i]);
                }
                block.iter_mut().for_each(|x| *x = 0.0);
                for j in 0..k {
                    let row = &table[j * k..(j + 1) * k];
                    let sum: f64 = row.iter().zip(&samples[..k]).map(|(a, b)| a * b).sum();
                    let cj = sum * if j == 0 { 1.0 } else { 2.0 } / k as f64;
                    let tj = &self.cheb[j * r * c..(j + 1) * r * c];
                    for (x, t) in block.iter_mut().zip(tj) {
                        *x += cj * t;
                    }
                }
            }
            None => {
                for a in 0..r {
                    for b in 0..c {
                        block[a * c + b] = kernel(centre + self.rows[a] - self.cols[b]);
                    }
                }
            }
        }
    }
}

/// the inverse of the circulant embedding of a square [`BlockToeplitz`]: each frequency's
/// block inverted explicitly (LU with partial pivoting, then the columns of the identity; the
/// inverse keeps the mirror symmetry, so only its leading rows are kept), so that applying it
/// costs one block product per frequency, as the operator does.
#[derive(Debug, Clone)]
pub struct Circulant {
    op: BlockToeplitz,
}

impl Circulant {
    fn new(mut op: BlockToeplitz) -> Result<Self> {
        let n = op.outs;
        if op.ins != n {
            return Err(Error::invalid(
                "preconditioner",
                format!("{} x {} blocks", op.outs, op.ins),
                "square blocks",
            ));
        }
        let nf = op.plans.spectrum_len();
        let hn = half(n);
        let mut blk = vec![ZERO; n * n];
        let mut piv = vec![0usize; n];
        let mut col = vec![ZERO; n];
        for j in 0..nf {
            op.full_block(j, &mut blk);
            if !factor(&mut blk, &mut piv, n) {
                return Err(Error::not_converged(
                    "block-circulant preconditioner",
                    format!("the symbol is singular at frequency {j} of {nf}"),
                ));
            }
            let inv = &mut op.symbol[j * hn * n..(j + 1) * hn * n];
            for b in 0..n {
                col.iter_mut()
                    .enumerate()
                    .for_each(|(i, c)| *c = Complex64::new(if i == b { 1.0 } else { 0.0 }, 0.0));
                solve(&blk, &piv, n, &mut col);
                for a in 0..hn {
                    inv[a * n + b] = col[a];
                }
            }
        }
        Ok(Circulant { op })
    }

    /// $C^{-1}x$ for the half-range vector `x` of parity `parity` (zero-padded to the
    /// period), restricted to the positive panels.
    pub fn apply_half(&self, x: &[f64], parity: f64) -> Vec<f64> {
        self.op.apply_half(x, parity)
    }

    /// the inverse as an operator (for products sharing spectra).
    pub fn operator(&self) -> &BlockToeplitz {
        &self.op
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

    /// a mirror-symmetric block sequence of parity `p`: $e(d, a, b)$ for all $d$.
    fn entry(p: f64, d: i64, a: usize, b: usize, n: usize) -> f64 {
        // k(x) of parity p at x = d + o_a - o_b, symmetric offsets o_a = (a - (n-1)/2)/n
        let o = |i: usize| (i as f64 - 0.5 * (n as f64 - 1.0)) / n as f64;
        let x = d as f64 + 0.9 * (o(a) - o(b));
        let even = 1.0 / (1.0 + x * x);
        let k = if p > 0.0 { even } else { x * even };
        (if d == 0 && a == b { 4.0 } else { 0.0 }) + k
    }

    /// the FFT product against the dense sum for even and odd kernels and inputs, square and
    /// rectangular blocks (odd and even channel counts); the circulant inverse of the whole
    /// period against the circulant product.
    #[test]
    fn fft_product_is_the_dense_block_toeplitz_product() {
        let p = 8; // panels (even)
        for (outs, ins) in [(3usize, 3usize), (4, 4), (6, 3), (5, 4)] {
            for kp in [1.0, -1.0] {
                for sx in [1.0, -1.0] {
                    let plans = Plans::new(smooth_length(2 * p));
                    let e = |d: i64, a: usize, b: usize| {
                        // rows and columns on their own symmetric offsets
                        let oa = (a as f64 - 0.5 * (outs as f64 - 1.0)) / outs as f64;
                        let ob = (b as f64 - 0.5 * (ins as f64 - 1.0)) / ins as f64;
                        let x = d as f64 + 0.9 * (oa - ob);
                        let even = 1.0 / (1.0 + x * x);
                        let k = if kp > 0.0 { even } else { x * even };
                        // a diagonal shift only where the parity allows it (B_0(a, a) = p B_0(a', a'))
                        (if d == 0 && a == b && outs == ins && kp > 0.0 {
                            4.0
                        } else {
                            0.0
                        }) + k
                    };
                    let op =
                        BlockToeplitz::new(p, outs, ins, kp, &plans, |d, a, b| e(d as i64, a, b));
                    let hp = p / 2;
                    let xh: Vec<f64> = (0..hp * ins)
                        .map(|k| ((k * 37 % 11) as f64 - 5.0) / 3.0)
                        .collect();
                    // the full extension: x_{b'}(P-1-J) = s x_b(J)
                    let mut xf = vec![0.0; p * ins];
                    for k in 0..hp {
                        for b in 0..ins {
                            xf[(hp + k) * ins + b] = xh[k * ins + b];
                            xf[(hp - 1 - k) * ins + (ins - 1 - b)] = sx * xh[k * ins + b];
                        }
                    }
                    let y = op.apply_half(&xh, sx);
                    let mut worst = 0.0f64;
                    for i in hp..p {
                        for a in 0..outs {
                            let mut s = 0.0;
                            for j in 0..p {
                                for b in 0..ins {
                                    s += e(i as i64 - j as i64, a, b) * xf[j * ins + b];
                                }
                            }
                            worst = worst.max((s - y[(i - hp) * outs + a]).abs());
                        }
                    }
                    assert!(
                        worst < 1e-13,
                        "{outs}x{ins} parity {kp} input {sx}: FFT vs dense {worst:.1e}"
                    );
                }
            }
        }
    }

    /// $C^{-1}(Cx) = x$ on the whole period for a mirror-symmetric vector.
    #[test]
    fn circulant_inverse_inverts_the_periodic_operator() {
        let (p, n) = (6, 4);
        let plans = Plans::new(smooth_length(2 * p));
        let len = plans.len();
        let op = BlockToeplitz::new(p, n, n, 1.0, &plans, |d, a, b| {
            entry(1.0, d as i64, a, b, n)
        });
        let c = op.circulant().unwrap();
        // the periodic operator on the full period: treat the period as L panels
        let period = BlockToeplitz {
            panels: len,
            phase: Arc::new(phases(len, len)),
            ..op.clone()
        };
        let inverse = BlockToeplitz {
            panels: len,
            phase: Arc::new(phases(len, len)),
            ..c.op.clone()
        };
        let hp = len / 2;
        let x: Vec<f64> = (0..hp * n).map(|k| ((k * 13 % 7) as f64) - 3.0).collect();
        // C x on the period, then C^{-1}: spectra of length L sequences
        let apply = |o: &BlockToeplitz, v: &[f64]| {
            let xs = plans.spectra(v, len, n, 1.0);
            let mut ys = plans.accumulator(n, 1.0);
            o.multiply_add(&xs, &mut ys);
            // the periodic product: L panels in a length-L transform wrap around exactly
            plans.synthesise(ys, len)
        };
        let back = apply(&inverse, &apply(&period, &x));
        let err = back
            .iter()
            .zip(&x)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(err < 1e-12, "circulant inverse {err:.1e}");
    }
}
