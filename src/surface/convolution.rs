//! discrete convolution without periodic images (DC-FFT, Liu, Wang & Liu 2000): the
//! $n_x \times n_y$ field is zero-padded to $m_x \times m_y$, $m \ge 2n - 1$ (the next
//! $2^a3^b$, so that the transforms stay fast for any $n$), and convolved circularly with the
//! influence coefficients laid out by lag ($0..n-1$ at the start, $-(n-1)..-1$ at the end, zeros
//! between), so every product is the aperiodic sum $u_m = \sum_n K_{m-n}\,p_n$ exactly (to
//! rounding).
//!
//! the 2-D real transform is a real-to-complex transform of each row (along $y$, crate
//! `realfft`) followed by complex transforms along $x$ (crate `rustfft`), computed on the
//! transposed spectrum so that each column is contiguous; rows that are zero padding are
//! skipped on the way in, and only the first $n_x$ rows are transformed back. The plans live in
//! an owned [`FftPlanner`], shared by all operators built from it.

use std::sync::Arc;

use realfft::num_complex::Complex;
use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use rustfft::Fft;

/// owned FFT plans (a planner in rustfft's manner): each length is planned once.
pub struct FftPlanner {
    real: RealFftPlanner<f64>,
    complex: rustfft::FftPlanner<f64>,
}

impl Default for FftPlanner {
    fn default() -> Self {
        Self::new()
    }
}

impl std::fmt::Debug for FftPlanner {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("FftPlanner")
    }
}

impl FftPlanner {
    /// an empty planner.
    pub fn new() -> Self {
        FftPlanner {
            real: RealFftPlanner::new(),
            complex: rustfft::FftPlanner::new(),
        }
    }
}

/// the padded transforms of one grid size, with their work buffers.
pub struct Convolver {
    nx: usize,
    ny: usize,
    mx: usize,
    my: usize,
    /// $m_y/2 + 1$ complex entries per row.
    half: usize,
    r2c: Arc<dyn RealToComplex<f64>>,
    c2r: Arc<dyn ComplexToReal<f64>>,
    forward: Arc<dyn Fft<f64>>,
    inverse: Arc<dyn Fft<f64>>,
    row: Vec<f64>,
    row_spectrum: Vec<Complex<f64>>,
    scratch: Vec<Complex<f64>>,
}

impl std::fmt::Debug for Convolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Convolver({} x {})", self.nx, self.ny)
    }
}

impl Convolver {
    /// plans the padded transforms ($m = $ [`padded_length`]$(n)$ along each side).
    pub fn new(planner: &mut FftPlanner, nx: usize, ny: usize) -> Self {
        let (mx, my) = (padded_length(nx), padded_length(ny));
        let r2c = planner.real.plan_fft_forward(my);
        let c2r = planner.real.plan_fft_inverse(my);
        let forward = planner.complex.plan_fft_forward(mx);
        let inverse = planner.complex.plan_fft_inverse(mx);
        let scratch_len = r2c
            .get_scratch_len()
            .max(c2r.get_scratch_len())
            .max(forward.get_inplace_scratch_len())
            .max(inverse.get_inplace_scratch_len());
        Convolver {
            nx,
            ny,
            mx,
            my,
            half: my / 2 + 1,
            r2c,
            c2r,
            forward,
            inverse,
            row: vec![0.0; my],
            row_spectrum: vec![Complex::new(0.0, 0.0); my / 2 + 1],
            scratch: vec![Complex::new(0.0, 0.0); scratch_len],
        }
    }

    /// $(n_x, n_y)$.
    pub fn shape(&self) -> (usize, usize) {
        (self.nx, self.ny)
    }

    /// length of a spectrum, $(m_y/2 + 1)\,m_x$.
    pub fn spectrum_len(&self) -> usize {
        self.half * self.mx
    }

    /// the transposed spectrum of the first `rows` rows of a row-major array with $m_y$
    /// columns per row and `rows` $\le m_x$ (`width` entries of each row given, the rest zero).
    fn transform(&mut self, data: &[f64], rows: usize, width: usize, out: &mut [Complex<f64>]) {
        out.iter_mut().for_each(|c| *c = Complex::new(0.0, 0.0));
        for i in 0..rows {
            self.row[..width].copy_from_slice(&data[i * width..(i + 1) * width]);
            self.row[width..].iter_mut().for_each(|v| *v = 0.0);
            // lengths are fixed by construction: the transform cannot fail
            let _ = self.r2c.process_with_scratch(
                &mut self.row,
                &mut self.row_spectrum,
                &mut self.scratch,
            );
            for (j, c) in self.row_spectrum.iter().enumerate() {
                out[j * self.mx + i] = *c;
            }
        }
        self.forward.process_with_scratch(out, &mut self.scratch);
    }

    /// the spectrum of an $n_x \times n_y$ field (zero-padded).
    pub fn forward(&mut self, field: &[f64], out: &mut [Complex<f64>]) {
        let (nx, ny) = (self.nx, self.ny);
        self.transform(field, nx, ny, out);
    }

    /// the padded sizes $(m_x, m_y)$.
    pub fn padded_shape(&self) -> (usize, usize) {
        (self.mx, self.my)
    }

    /// the spectrum of a full padded $m_x \times m_y$ array (influence coefficients by lag).
    pub fn forward_padded(&mut self, padded: &[f64]) -> Vec<Complex<f64>> {
        let mut out = vec![Complex::new(0.0, 0.0); self.spectrum_len()];
        let (mx, my) = (self.mx, self.my);
        self.transform(padded, mx, my, &mut out);
        out
    }

    /// the first $n_x \times n_y$ values of the inverse transform of `spectrum` (destroyed),
    /// divided by $m_x m_y$.
    pub fn inverse(&mut self, spectrum: &mut [Complex<f64>], field: &mut [f64]) {
        self.inverse
            .process_with_scratch(spectrum, &mut self.scratch);
        let scale = 1.0 / (self.mx * self.my) as f64;
        for i in 0..self.nx {
            for (j, c) in self.row_spectrum.iter_mut().enumerate() {
                *c = spectrum[j * self.mx + i];
            }
            // the data are real: the first entry of a row spectrum is real up to rounding, and
            // so is the last for an even length (the Nyquist term; for an odd length the last
            // entry is an ordinary frequency with an imaginary part)
            self.row_spectrum[0].im = 0.0;
            if self.my % 2 == 0 {
                self.row_spectrum[self.half - 1].im = 0.0;
            }
            let _ = self.c2r.process_with_scratch(
                &mut self.row_spectrum,
                &mut self.row,
                &mut self.scratch,
            );
            for j in 0..self.ny {
                field[i * self.ny + j] = self.row[j] * scale;
            }
        }
    }
}

/// the smallest $2^a3^b \ge 2n - 1$: the padded length of a side of $n$ cells.
pub fn padded_length(n: usize) -> usize {
    let need = (2 * n).saturating_sub(1).max(2);
    let mut best = usize::MAX;
    let mut p2 = 1usize;
    while p2 < 2 * need {
        let mut m = p2;
        while m < need {
            m *= 3;
        }
        best = best.min(m);
        p2 *= 2;
    }
    best
}

/// lays out coefficients by lag: `coefficient(li, lj)` for lags $|l_i| < n_x$, $|l_j| < n_y$
/// into the padded $m_x \times m_y$ array (zeros between the positive and negative lags).
pub fn padded_by_lag(
    nx: usize,
    ny: usize,
    mut coefficient: impl FnMut(i64, i64) -> f64,
) -> Vec<f64> {
    let (mx, my) = (padded_length(nx), padded_length(ny));
    let lag = |i: usize, n: usize, m: usize| -> Option<i64> {
        if i < n {
            Some(i as i64)
        } else if i + n > m {
            Some(i as i64 - m as i64)
        } else {
            None
        }
    };
    let mut out = vec![0.0; mx * my];
    for i in 0..mx {
        let Some(li) = lag(i, nx, mx) else { continue };
        for j in 0..my {
            let Some(lj) = lag(j, ny, my) else { continue };
            out[i * my + j] = coefficient(li, lj);
        }
    }
    out
}
