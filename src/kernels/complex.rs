//! the layered-body response functions at complex $\beta$, for the rotated-contour route to
//! the cosine transform at large $x$ ([`crate::transform::far`]).
//!
//! the closed forms of [`crate::kernels`] hold for complex $\beta$ as written (they are
//! rational in $\beta$ and $E = e^{-\beta}$): only decaying exponentials appear while
//! $\Re\beta \ge 0$. For $|\beta| < 1$ the denominator uses the same cancellation-free form as
//! the real evaluator, $D = E^2\{4(\sinh\beta-\beta)(\sinh\beta+\beta) + (1-E^2)[(1-l)+(1-m)]
//! + (1-l)(1-m)E^2 + 4(1-m)\beta^2\}$, with $\sinh\beta - \beta$ and $1 - E^2$ by their series.
//!
//! [`AnalyticKernel`] is what the fast thin-layer solvers need of a kernel: its values on the
//! real axis and in the right half-plane. A weighted sum of kernels (the compliance of two
//! different bodies) is again one ([`KernelSum`]).

use num_complex::Complex64;

use super::{LayeredBody, PairCompliance};

/// a response function $K(\beta)$, real on the real axis, analytic and decaying like
/// $e^{-2\beta}$ polynomially in the right half-plane away from its poles.
pub trait AnalyticKernel: Sync {
    /// $K(\beta)$ for real $\beta \ge 0$.
    fn value(&self, beta: f64) -> f64;
    /// $K(\beta)$ for complex $\beta$, $\Re\beta \ge 0$.
    fn complex(&self, beta: Complex64) -> Complex64;
}

pub use super::Response;

/// one response function of a [`LayeredBody`] as an [`AnalyticKernel`].
#[derive(Debug, Clone, Copy)]
pub struct BodyKernel {
    body: LayeredBody,
    which: Response,
    l: f64,
    m: f64,
    one_minus_l: f64,
    one_minus_m: f64,
    g: f64,
}

impl BodyKernel {
    /// the response `which` of `body`.
    pub fn new(body: &LayeredBody, which: Response) -> Self {
        let mat = body.materials();
        let (l, m) = body.constants();
        let k1 = mat.kappa1();
        let (gam, k0) = if mat.is_rigid_substrate() {
            (0.0, 0.0)
        } else {
            (mat.mu_ratio, mat.kappa0())
        };
        BodyKernel {
            body: *body,
            which,
            l,
            m,
            one_minus_l: (1.0 + k1) / (1.0 + gam * k0),
            one_minus_m: (1.0 + k1) / (gam + k1),
            g: (gam - 1.0) / (gam + 1.0),
        }
    }

    /// $1 - e^{-2\beta}$ without cancellation for small $|\beta|$.
    fn one_minus_e2(beta: Complex64) -> Complex64 {
        if beta.norm() < 0.5 {
            // -expm1(-2 beta) = sum_{k>=1} -(-2 beta)^k / k!
            let z = -2.0 * beta;
            let (mut term, mut sum) = (z, z);
            for k in 2..30 {
                term = term * z / k as f64;
                sum += term;
                if term.norm() < 1e-18 * sum.norm() {
                    break;
                }
            }
            -sum
        } else {
            1.0 - (-2.0 * beta).exp()
        }
    }

    /// $\sinh\beta - \beta$ by its series for $|\beta| < 1$.
    fn sinh_minus_identity(beta: Complex64) -> Complex64 {
        if beta.norm() < 1.0 {
            let b2 = beta * beta;
            let mut term = beta * b2 / 6.0;
            let mut sum = term;
            for k in 3..40 {
                term = term * b2 / ((2 * k - 2) * (2 * k - 1)) as f64;
                sum += term;
                if term.norm() < 1e-18 * sum.norm() {
                    break;
                }
            }
            sum
        } else {
            beta.sinh() - beta
        }
    }

    /// $D(\beta)$ at complex $\beta$.
    fn denominator(&self, beta: Complex64) -> Complex64 {
        let e2 = (-2.0 * beta).exp();
        if beta.norm() < 1.0 {
            let s = Self::sinh_minus_identity(beta);
            let sh = s + beta;
            let ome2 = Self::one_minus_e2(beta);
            e2 * (4.0 * s * (sh + beta)
                + ome2 * (self.one_minus_l + self.one_minus_m)
                + self.one_minus_l * self.one_minus_m * e2
                + 4.0 * self.one_minus_m * beta * beta)
        } else {
            (1.0 - self.l * e2) * (1.0 - self.m * e2) - 4.0 * self.m * beta * beta * e2
        }
    }
}

impl AnalyticKernel for BodyKernel {
    fn value(&self, beta: f64) -> f64 {
        match self.which {
            Response::Normal => self.body.normal(beta),
            Response::Longitudinal => self.body.tangential_longitudinal(beta),
            Response::Transverse => self.body.tangential_transverse(beta),
        }
    }

    fn complex(&self, beta: Complex64) -> Complex64 {
        let e2 = (-2.0 * beta).exp();
        if e2.norm() == 0.0 {
            return Complex64::new(0.0, 0.0);
        }
        if self.which == Response::Transverse {
            return 2.0 * self.g * e2 / (1.0 - self.g * e2);
        }
        let ome2 = Self::one_minus_e2(beta);
        let a_l = ome2 + self.one_minus_l * e2;
        let a_m = ome2 + self.one_minus_m * e2;
        let symmetric = self.l * a_m + self.m * a_l;
        let poly = match self.which {
            Response::Normal => 4.0 * self.m * beta * (1.0 + beta),
            _ => -4.0 * self.m * beta * (1.0 - beta),
        };
        e2 * (symmetric + poly) / self.denominator(beta)
    }
}

/// one response function of a pair ([`PairCompliance`]) as an [`AnalyticKernel`]:
/// $\sum_i w_i K^{(i)}(\beta t_i)$ with the terms' weights $w_i$ and thickness ratios $t_i$,
/// the same sum as [`PairCompliance::response`] on the real axis.
#[derive(Debug, Clone)]
pub struct PairKernel {
    pair: PairCompliance,
    which: Response,
    terms: Vec<(f64, f64, BodyKernel)>,
}

impl PairKernel {
    /// the response `which` of `pair`.
    pub fn new(pair: &PairCompliance, which: Response) -> Self {
        let terms = pair
            .terms()
            .iter()
            .map(|t| {
                let w = match which {
                    Response::Transverse => t.transverse_weight,
                    _ => t.normal_weight,
                };
                (w, t.thickness_ratio, BodyKernel::new(&t.layer, which))
            })
            .collect();
        PairKernel {
            pair: pair.clone(),
            which,
            terms,
        }
    }
}

impl AnalyticKernel for PairKernel {
    fn value(&self, beta: f64) -> f64 {
        self.pair.response(self.which, beta)
    }

    fn complex(&self, beta: Complex64) -> Complex64 {
        self.terms
            .iter()
            .map(|(w, t, k)| *w * k.complex(beta * *t))
            .sum()
    }
}

/// $\sum_k c_k K_k(\beta)$: a linear combination of kernels (the compliance of a pair of
/// different bodies, or the tangential combinations $(1-\nu)K_L \pm K_T$).
pub struct KernelSum<'a> {
    /// the terms $(c_k, K_k)$.
    pub terms: Vec<(f64, &'a dyn AnalyticKernel)>,
}

impl AnalyticKernel for KernelSum<'_> {
    fn value(&self, beta: f64) -> f64 {
        self.terms.iter().map(|(c, k)| c * k.value(beta)).sum()
    }

    fn complex(&self, beta: Complex64) -> Complex64 {
        self.terms.iter().map(|(c, k)| *c * k.complex(beta)).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::materials::CoatedHalfSpace;

    /// on the real axis the complex evaluator is the real one (both branches of the
    /// denominator, stiff and soft layers, rigid base), to a few ulps of the scale.
    #[test]
    fn complex_evaluator_agrees_on_the_real_axis() {
        let cases = [
            CoatedHalfSpace::new(1e3, 0.3, 0.3).unwrap(),
            CoatedHalfSpace::new(1e-3, 0.45, 0.2).unwrap(),
            CoatedHalfSpace::rigid_substrate(0.3).unwrap(),
            CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap(),
        ];
        let mut worst = 0.0f64;
        for m in cases {
            let body = LayeredBody::new(&m);
            for which in [
                Response::Normal,
                Response::Longitudinal,
                Response::Transverse,
            ] {
                let k = BodyKernel::new(&body, which);
                let scale = (0..40)
                    .map(|i| k.value(0.1 * i as f64).abs())
                    .fold(1.0, f64::max);
                let mut b = 1e-4;
                while b < 30.0 {
                    let d = (k.complex(Complex64::new(b, 0.0)) - k.value(b)).norm() / scale;
                    worst = worst.max(d);
                    b *= 1.05;
                }
            }
        }
        println!("complex vs real evaluator: max difference {worst:.2e} of the scale");
        assert!(worst < 1e-13, "max difference {worst:.2e}");
    }

    /// analyticity: the complex evaluator satisfies the Cauchy-Riemann relation
    /// $\partial_y K = i\,\partial_x K$ by central differences at points off the axis.
    #[test]
    fn complex_evaluator_is_analytic() {
        let body = LayeredBody::new(&CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap());
        let k = BodyKernel::new(&body, Response::Normal);
        let h = 1e-5;
        for &(x, y) in &[(0.3, 0.1), (0.9, 0.2), (2.0, 0.7), (5.0, 1.0)] {
            let z = Complex64::new(x, y);
            let dx = (k.complex(z + h) - k.complex(z - h)) / (2.0 * h);
            let dy = (k.complex(z + Complex64::new(0.0, h))
                - k.complex(z - Complex64::new(0.0, h)))
                / (2.0 * h);
            let d = (dy - Complex64::new(0.0, 1.0) * dx).norm();
            assert!(d < 1e-8 * (1.0 + dx.norm()), "at {z}: {d:.2e}");
        }
    }
}
