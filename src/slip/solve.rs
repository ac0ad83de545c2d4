//! the Nystrom solution of the micro-slip equations in the paper's variables ($X_1$, $\Psi_1$
//! with $\Delta/a = 1$, $\Phi_0 = G$ of the normal solution; only ratios are reported).

use std::f64::consts::PI;

use faer::Mat;

use crate::error::{Error, Result};
use crate::fredholm::adaptive::refine;
use crate::fredholm::nystrom::{half_range_rule, solve_system};
use crate::accuracy::Accuracy;
use crate::kernels::PairCompliance;
use crate::materials::check_non_negative;
use crate::normal::{solve_normal_with, NormalSolution};
use crate::quadrature::composite_rule;
use crate::tangential::solve::volterra_matrix;
use crate::tangential::TangentialKernels;
use crate::transform::TransformCache;

/// which of the paper's two approximations (serde: `"stiff"` or `"a"`, `"soft"` or `"b"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Approximation {
    /// A: no slip exact in the stick circle ($X_1$, $\Psi_1$, $f$, $\delta$).
    #[serde(alias = "a", alias = "A", alias = "Stiff")]
    Stiff,
    /// B: friction law exact in the annulus ($\Psi_1 = \delta = 0$).
    #[serde(alias = "b", alias = "B", alias = "Soft")]
    Soft,
}

impl Approximation {
    /// parses `stiff` / `soft` (also `A` / `B`).
    pub fn parse(field: &str, text: &str) -> Result<Self> {
        match text.trim().to_ascii_lowercase().as_str() {
            "stiff" | "a" => Ok(Approximation::Stiff),
            "soft" | "b" => Ok(Approximation::Soft),
            _ => Err(Error::invalid(field, format!("'{text}'"), "soft or stiff")),
        }
    }

    /// `stiff` or `soft`.
    pub fn name(&self) -> &'static str {
        match self {
            Approximation::Stiff => "stiff",
            Approximation::Soft => "soft",
        }
    }
}

/// the slip solvers' default first stick-circle resolution.
pub(crate) const N_START: usize = 12;
/// the slip solvers' default resolution limit.
pub(crate) const N_MAX: usize = 512;

/// the rounding floor of the slip solvers: that of the tangential ones, amplified by $a/c$
/// (the centre stress is a difference of terms of size $(a/c)^2$ whose rounding partly
/// cancels: its error against Cattaneo-Mindlin is 5e-12 at $c/a = 0.05$, where $a/c$ gives
/// 9e-13 and $(a/c)^2$ 2e-11; `tests/error_estimates.rs` checks small stick ratios).
pub fn rounding_floor(a_over_h: f64, stick_ratio: f64) -> f64 {
    crate::tangential::rounding_floor(a_over_h) / stick_ratio.min(1.0)
}

/// the first stick-circle resolution: about $3\lambda\gamma$ nodes resolve the kernels over
/// the stick circle.
pub(crate) fn start_resolution(n_start: usize, a_over_h: f64, stick_ratio: f64) -> usize {
    n_start.max((3.0 * a_over_h * stick_ratio).ceil() as usize)
}

impl SlipSolution {
    /// from the outputs `[px_over_f_pz, delta_mu1_a_over_px, center, delta_over_f]` of a level.
    pub(crate) fn from_outputs(
        o: [f64; 4],
        stick_ratio: f64,
        approximation: Approximation,
        error_estimate: f64,
        nodes: usize,
    ) -> Self {
        SlipSolution {
            stick_ratio,
            approximation,
            px_over_f_pz: o[0],
            delta_mu1_a_over_px: o[1],
            center_symmetric_shear: o[2],
            delta_over_f: o[3],
            error_estimate,
            nodes,
        }
    }
}

/// the outputs `[px_over_f_pz, delta_mu1_a_over_px, center, delta_over_f]` of one level from
/// its raw quantities ($P_x$, $P_z$, $f$, the centre shear $\tau_0$, $\delta$, all in the units
/// of the integral equations), refused when one is not finite.
pub(crate) fn level_outputs(
    what: &str,
    px: f64,
    pz: f64,
    f: f64,
    tau0: f64,
    delta: f64,
) -> Result<[f64; 4]> {
    let o = [px / (f * pz), 1.0 / px, tau0 * PI / px, delta / f];
    if o.iter().all(|v| v.is_finite()) {
        Ok(o)
    } else {
        Err(Error::not_converged(what, "a non-finite output"))
    }
}

/// the largest change of the outputs $(P_x/fP_z, \Delta\mu_1a/P_x, $ centre shear,
/// $\delta/f)$ between two levels, relative except for $\delta/f$ (stiff approximation only),
/// which vanishes for a homogeneous pair and is judged against the scale 1.
pub(crate) fn output_change(a: [f64; 4], b: [f64; 4], approximation: Approximation) -> f64 {
    let rel = |x: f64, y: f64| (x - y).abs() / y.abs().max(1e-300);
    let d = rel(a[0], b[0]).max(rel(a[1], b[1])).max(rel(a[2], b[2]));
    if approximation == Approximation::Stiff {
        d.max((a[3] - b[3]).abs())
    } else {
        d
    }
}

/// one micro-slip solution, in the paper's Table 4-6 normalisation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlipSolution {
    /// $c/a$.
    pub stick_ratio: f64,
    /// the approximation.
    pub approximation: Approximation,
    /// $P_x/(fP_z)$.
    pub px_over_f_pz: f64,
    /// $\Delta\mu_1 a/P_x$, $\Delta$ the displacement of one body.
    pub delta_mu1_a_over_px: f64,
    /// $\tfrac12[\tau_{zr}^{(1)} - \tau_{z\theta}^{(1)}]$ at $r = 0$ over $P_x/(\pi a^2)$.
    pub center_symmetric_shear: f64,
    /// $\delta/f$ (0 for the soft approximation).
    pub delta_over_f: f64,
    /// error of the outputs: their largest change against the next finer resolution (the
    /// returned solution is the coarser one), at least the rounding floor.
    pub error_estimate: f64,
    /// stick-circle nodes of the returned solution.
    pub nodes: usize,
}

/// a pair at one $a/H$: the normal solution and the tangential kernels, computed once and
/// shared by every stick ratio.
#[derive(Debug, Clone)]
pub struct SlipProblem {
    nu: f64,
    a_over_h: f64,
    normal: NormalSolution,
    kernels: Option<TangentialKernels>,
    options: Accuracy,
}

pub(crate) struct Raw {
    /// the outputs of [`level_outputs`].
    pub(crate) outputs: [f64; 4],
    /// $X_1$ at the stick-circle nodes and $f$ (for the shear profile).
    pub(crate) x1: Vec<f64>,
    pub(crate) f: f64,
    /// $\Psi_1$ at the stick-circle nodes (zero for the soft approximation).
    pub(crate) psi1: Vec<f64>,
}

impl SlipProblem {
    /// prepares the problem of `pair` (solves the normal contact), with fresh transforms;
    /// [`crate::Solver::slip`] reuses a solver's.
    pub fn new(pair: impl Into<PairCompliance>, a_over_h: f64, options: &Accuracy) -> Result<Self> {
        Self::new_with(&TransformCache::new(), &pair.into(), a_over_h, options)
    }

    /// [`Self::new`] with the transforms of `cache`.
    pub(crate) fn new_with(
        cache: &TransformCache,
        pair: &PairCompliance,
        a_over_h: f64,
        options: &Accuracy,
    ) -> Result<Self> {
        check_non_negative("a_over_h", a_over_h)?;
        let normal = solve_normal_with(
            cache,
            pair,
            a_over_h,
            &Accuracy {
                // two orders below the slip target (so the normal solution's error does not
                // reach the slip outputs' estimate), but above the normal rounding floor
                tolerance: (1e-2 * options.tolerance)
                    .min(1e-10)
                    .max(2.0 * crate::normal::rounding_floor(a_over_h)),
                beta_rule: options.beta_rule,
                ..Accuracy::default()
            },
        )?;
        let kernels = TangentialKernels::for_pair(cache, pair, a_over_h, options.beta_rule);
        Ok(SlipProblem {
            nu: pair.nu(),
            a_over_h,
            normal,
            kernels,
            options: *options,
        })
    }

    /// the normal solution the slip problem is built on.
    pub fn normal(&self) -> &NormalSolution {
        &self.normal
    }

    /// the tangential kernels (`None` for a pair without coating).
    pub(crate) fn kernels(&self) -> Option<&TangentialKernels> {
        self.kernels.as_ref()
    }

    /// the accuracy the problem was prepared with.
    pub fn accuracy(&self) -> &Accuracy {
        &self.options
    }

    /// solves for the stick ratio $\gamma = c/a \in (0, 1)$.
    pub fn solve(&self, stick_ratio: f64, approximation: Approximation) -> Result<SlipSolution> {
        self.solve_to(stick_ratio, approximation, self.options.tolerance)
    }

    /// [`Self::solve`] to the target `tolerance` instead of the problem's own (a sweep that
    /// needs some stick ratios tighter or, near the rounding floor, looser than others).
    pub fn solve_to(
        &self,
        stick_ratio: f64,
        approximation: Approximation,
        tolerance: f64,
    ) -> Result<SlipSolution> {
        crate::trace::bump(|c| c.slip += 1);
        if !(stick_ratio.is_finite() && stick_ratio > 0.0 && stick_ratio < 1.0) {
            return Err(Error::invalid(
                "stick_ratio",
                stick_ratio,
                "a number strictly between 0 and 1",
            ));
        }
        let acc = refine(
            "micro-slip solution",
            start_resolution(self.options.start_or(N_START), self.a_over_h, stick_ratio),
            self.options.max_or(N_MAX),
            tolerance,
            rounding_floor(self.a_over_h, stick_ratio),
            |n| self.level(stick_ratio, approximation, n, 2 * n),
            |a: &mut Raw, b: &mut Raw| Ok(output_change(a.outputs, b.outputs, approximation)),
        )?;
        Ok(SlipSolution::from_outputs(
            acc.level.outputs,
            stick_ratio,
            approximation,
            acc.estimate,
            acc.n,
        ))
    }

    pub(crate) fn level(
        &self,
        gamma: f64,
        approx: Approximation,
        n: usize,
        m: usize,
    ) -> Result<Raw> {
        let nu = self.nu;
        let eps = nu / (2.0 - nu);
        let lam = self.a_over_h;
        let (hs, hw) = half_range_rule(n);
        let s: Vec<f64> = hs.iter().map(|x| gamma * x).collect();
        let w: Vec<f64> = hw.iter().map(|x| gamma * x).collect();
        // the annulus on panels doubling in width from r = c: the integrands of the centre
        // stress behave like 1/t^2 on the scale c
        let mut breaks = vec![gamma];
        while breaks.last().copied().unwrap_or(1.0) * 2.0 < 1.0 {
            let b = breaks.last().copied().unwrap_or(1.0) * 2.0;
            breaks.push(b);
        }
        if breaks.len() > 1 && 1.0 - breaks.last().copied().unwrap_or(0.0) < 0.5 * gamma {
            breaks.pop();
        }
        breaks.push(1.0);
        let rule = composite_rule(&breaks, (m / 2).max(8));
        let (t, wt) = (rule.nodes, rule.weights);
        let m = t.len();
        let phi = |x: f64| self.normal.copson(x);
        let phi_t: Vec<f64> = t.iter().map(|&x| phi(x)).collect();
        let phi_g = phi(gamma);
        // rows: the stick nodes and gamma; columns: stick nodes then annulus nodes
        let rows: Vec<f64> = s.iter().copied().chain(std::iter::once(gamma)).collect();
        let cols: Vec<f64> = s.iter().copied().chain(t.iter().copied()).collect();
        let (nr, nc) = (rows.len(), cols.len());
        let mut kxx = Mat::<f64>::zeros(nr, nc);
        let mut kxy = Mat::<f64>::zeros(nr, nc);
        let mut kyx = Mat::<f64>::zeros(nr, nc);
        let mut kyy = Mat::<f64>::zeros(nr, nc);
        // the soft approximation needs the X-X kernel only: that is where it saves time
        let need_all = approx == Approximation::Stiff;
        if let Some(k) = &self.kernels {
            let two_pi = 2.0 / PI;
            for i in 0..nr {
                let p = lam * rows[i];
                for j in 0..nc {
                    let q = lam * cols[j];
                    if need_all {
                        let [xx, xy, yx, yy] = k.operator(p, q);
                        kxx[(i, j)] = two_pi * xx;
                        kxy[(i, j)] = two_pi * xy;
                        kyx[(i, j)] = two_pi * yx;
                        kyy[(i, j)] = two_pi * yy;
                    } else {
                        kxx[(i, j)] = two_pi * k.operator_xx(p, q);
                    }
                }
            }
        }
        // weighted blocks; annulus parts as coefficients of f and delta
        let inner = |k: &Mat<f64>, i: usize, j: usize| lam * k[(i, j)] * w[j];
        let outer = |k: &Mat<f64>, i: usize, shape: &dyn Fn(usize) -> f64| -> f64 {
            (0..m).map(|l| lam * k[(i, n + l)] * wt[l] * shape(l)).sum()
        };
        let f_shape = |l: usize| -2.0 * phi_t[l];
        let d_shape = |l: usize| t[l] * t[l] * phi_t[l];
        let c0 = -4.0 * (2.0 / PI).sqrt();
        let v = volterra_matrix(&hs, &hw);
        let stiff = approx == Approximation::Stiff;
        let size = if stiff { 2 * n + 2 } else { n + 1 };
        let (fcol, dcol) = if stiff {
            (2 * n, 2 * n + 1)
        } else {
            (n, usize::MAX)
        };
        let mut a = Mat::<f64>::zeros(size, size);
        let mut rhs = Mat::<f64>::zeros(size, 1);
        // the X equation, rows 0..n, and its Nystrom row at gamma
        let x_row = |i: usize, into: &mut dyn FnMut(usize, f64)| {
            for j in 0..n {
                into(j, inner(&kxx, i, j));
                if stiff {
                    into(n + j, inner(&kxy, i, j));
                }
            }
            into(fcol, outer(&kxx, i, &f_shape));
            if stiff {
                into(dcol, outer(&kxy, i, &d_shape));
            }
        };
        for i in 0..n {
            a[(i, i)] += 2.0 - nu;
            x_row(i, &mut |j, v| a[(i, j)] += v);
            rhs[(i, 0)] = c0;
        }
        // X1(gamma) = (c0 - row . z)/(2 - nu) = r_x . z + c_x
        let mut r_x = vec![0.0; size];
        x_row(n, &mut |j, v| r_x[j] -= v / (2.0 - nu));
        let c_x = c0 / (2.0 - nu);
        if stiff {
            let y_row = |i: usize, into: &mut dyn FnMut(usize, f64)| {
                for j in 0..n {
                    into(j, inner(&kyx, i, j));
                    into(n + j, inner(&kyy, i, j));
                }
                into(fcol, outer(&kyx, i, &f_shape));
                into(dcol, outer(&kyy, i, &d_shape));
            };
            for i in 0..n {
                let r = n + i;
                a[(r, r)] += 4.0 * (1.0 - nu) / (2.0 - nu);
                a[(r, i)] -= nu;
                for j in 0..n {
                    a[(r, j)] += nu * v[(i, j)];
                }
                y_row(i, &mut |j, v| a[(r, j)] += v);
            }
            // Psi1(gamma) = k [nu X1(gamma) - (nu/gamma) int_0^gamma X1 - row_Y(gamma) . z]
            let kk = (2.0 - nu) / (4.0 * (1.0 - nu));
            let mut r_p = vec![0.0; size];
            for j in 0..size {
                r_p[j] = kk * nu * r_x[j];
            }
            for j in 0..n {
                r_p[j] -= kk * nu * w[j] / gamma;
            }
            y_row(n, &mut |j, v| r_p[j] -= kk * v);
            let c_p = kk * nu * c_x;
            // (42a) X1(gamma) + 2 f Phi0(gamma) = 0; (42b) Psi1(gamma) - delta gamma^2 Phi0(gamma) = 0
            for j in 0..size {
                a[(2 * n, j)] = r_x[j];
                a[(2 * n + 1, j)] = r_p[j];
            }
            a[(2 * n, fcol)] += 2.0 * phi_g;
            a[(2 * n + 1, dcol)] -= gamma * gamma * phi_g;
            rhs[(2 * n, 0)] = -c_x;
            rhs[(2 * n + 1, 0)] = -c_p;
            let z = solve_system("micro-slip (stiff) system", &a, &rhs)?;
            let psi_g: f64 = (0..size).map(|j| r_p[j] * z[(j, 0)]).sum::<f64>() + c_p;
            let x1: Vec<f64> = (0..n).map(|i| z[(i, 0)]).collect();
            let psi1: Vec<f64> = (0..n).map(|i| z[(n + i, 0)]).collect();
            self.outputs(
                gamma,
                &hs,
                &hw,
                &x1,
                &psi1,
                psi_g,
                z[(fcol, 0)],
                z[(dcol, 0)],
                &t,
                &wt,
                &phi_t,
                phi_g,
                eps,
            )
        } else {
            for j in 0..size {
                a[(n, j)] = r_x[j];
            }
            a[(n, fcol)] += 2.0 * phi_g;
            rhs[(n, 0)] = -c_x;
            let z = solve_system("micro-slip (soft) system", &a, &rhs)?;
            let x1: Vec<f64> = (0..n).map(|i| z[(i, 0)]).collect();
            let zero = vec![0.0; n];
            self.outputs(
                gamma,
                &hs,
                &hw,
                &x1,
                &zero,
                0.0,
                z[(fcol, 0)],
                0.0,
                &t,
                &wt,
                &phi_t,
                phi_g,
                eps,
            )
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn outputs(
        &self,
        gamma: f64,
        hs: &[f64],
        hw: &[f64],
        x1: &[f64],
        psi1: &[f64],
        psi_g: f64,
        f: f64,
        delta: f64,
        t: &[f64],
        wt: &[f64],
        phi_t: &[f64],
        phi_g: f64,
        eps: f64,
    ) -> Result<Raw> {
        let w: Vec<f64> = hw.iter().map(|x| gamma * x).collect();
        let int_x1: f64 = x1.iter().zip(&w).map(|(x, w)| x * w).sum();
        let int_phi_annulus: f64 = phi_t.iter().zip(wt).map(|(p, w)| p * w).sum();
        let px = -(2.0 * PI).sqrt() * (int_x1 - 2.0 * f * int_phi_annulus);
        let pz = 4.0 * (PI / 2.0).sqrt() * self.normal.copson_integral();
        // centre stress (39c) at rho = 0, integrated by parts:
        // -(1/sqrt(2 pi)) [ int_0^g X1'/tau - 2f (int_g^1 Phi/tau^2 - Phi(g)/g)
        //   + eps (2 int_0^g Psi1/tau^2 + Psi1(g)/g) + eps delta (2 int_g^1 Phi - g Phi(g)) ]
        let x_shape = crate::tangential::shape::EvenLegendre::through(hs, hw, x1);
        let i_x: f64 = hs
            .iter()
            .zip(&w)
            .map(|(&u, &wi)| wi * (x_shape.eval(u).1 / gamma) / (gamma * u))
            .sum();
        let i_phi = -phi_g / gamma
            + t.iter()
                .zip(wt)
                .zip(phi_t)
                .map(|((t, w), p)| w * p / (t * t))
                .sum::<f64>();
        let i_psi = 2.0
            * hs.iter()
                .zip(&w)
                .zip(psi1)
                .map(|((&u, &wi), p)| wi * p / (gamma * u).powi(2))
                .sum::<f64>()
            + psi_g / gamma;
        let i_phi3 = -gamma * phi_g + 2.0 * int_phi_annulus;
        let tau0 =
            -(i_x - 2.0 * f * i_phi + eps * i_psi + eps * delta * i_phi3) / (2.0 * PI).sqrt();
        Ok(Raw {
            outputs: level_outputs("micro-slip solution", px, pz, f, tau0, delta)?,
            x1: x1.to_vec(),
            f,
            psi1: psi1.to_vec(),
        })
    }
}

/// the answer of load control: a stick ratio, or gross sliding when $P_x \ge fP_z$.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LoadState {
    /// partial slip with this solution.
    PartialSlip(SlipSolution),
    /// $P_x \ge f P_z$: the whole contact slides; no stick circle exists.
    GrossSliding,
}

/// the resolvable stick ratios of load control.
pub const STICK_RANGE: (f64, f64) = (1e-3, 1.0 - 1e-3);

impl SlipProblem {
    /// load control: the stick ratio $c/a$ at which the tangential load is
    /// `px_over_f_pz` $= P_x/(fP_z)$ (Brent's method, crate `roots`, on a bracket inside
    /// [`STICK_RANGE`] found from $c/a = 1/2$ outwards; $P_x/(fP_z)$ falls monotonically from 1
    /// to 0 as $c/a$ grows). A failed solve is reported with its own message.
    pub fn stick_ratio_for_load(
        &self,
        px_over_f_pz: f64,
        approximation: Approximation,
    ) -> Result<LoadState> {
        if !px_over_f_pz.is_finite() || px_over_f_pz <= 0.0 {
            return Err(Error::invalid(
                "px_over_f_pz",
                px_over_f_pz,
                "a positive number (>= 1 means gross sliding)",
            ));
        }
        if px_over_f_pz >= 1.0 {
            return Ok(LoadState::GrossSliding);
        }
        // P_x/(fP_z) - target at c/a; a failed solve is kept to be reported as it is
        let failure = std::cell::RefCell::new(None);
        let g = |c: f64| -> f64 {
            match self.solve(c, approximation) {
                Ok(s) => s.px_over_f_pz - px_over_f_pz,
                Err(e) => {
                    failure.borrow_mut().get_or_insert(e);
                    f64::NAN
                }
            }
        };
        let failed = |c: f64| -> Error {
            let cause = failure
                .borrow_mut()
                .take()
                .map_or_else(|| "a non-finite load".to_string(), |e| e.to_string());
            Error::not_converged(
                "load control",
                format!("the micro-slip solve at c/a = {c} failed ({cause})"),
            )
        };
        // the bracket from the middle outwards: the load falls monotonically from 1 at
        // c/a = 0 to 0 at c/a = 1, so the root lies above 1/2 when g(1/2) > 0, and below it
        // otherwise, where c/a is halved until the load exceeds the target (only as far down as
        // needed: small stick circles are where rounding grows, like (a/c) times the floor)
        let (lo_end, hi_end) = STICK_RANGE;
        let g_mid = g(0.5);
        if g_mid.is_nan() {
            return Err(failed(0.5));
        }
        let (lo, hi) = if g_mid > 0.0 {
            let g_hi = g(hi_end);
            if g_hi.is_nan() {
                return Err(failed(hi_end));
            }
            if g_hi > 0.0 {
                return Err(Error::not_converged(
                    "load control",
                    format!(
                        "P_x/(f P_z) = {px_over_f_pz} is below the load {:.6e} at which the stick \
                         circle reaches c/a = {hi_end}: the contact is in full stick to that \
                         accuracy (use the no-slip solution)",
                        g_hi + px_over_f_pz
                    ),
                ));
            }
            (0.5, hi_end)
        } else {
            let mut c: f64 = 0.5;
            loop {
                let next = (0.5 * c).max(lo_end);
                let v = g(next);
                if v.is_nan() {
                    return Err(failed(next));
                }
                if v >= 0.0 {
                    break (next, c);
                }
                if next <= lo_end {
                    return Err(Error::not_converged(
                        "load control",
                        format!(
                            "P_x/(f P_z) = {px_over_f_pz} is above the load {:.8} of the smallest \
                             resolvable stick circle c/a = {lo_end}: the contact is within \
                             {:.1e} of gross sliding (report it as sliding, or lower the load)",
                            v + px_over_f_pz,
                            1.0 - px_over_f_pz
                        ),
                    ));
                }
                c = next;
            }
        };
        let mut conv = roots::SimpleConvergency {
            eps: 1e-12,
            max_iter: 100,
        };
        let c = roots::find_root_brent(lo, hi, &g, &mut conv);
        if let Some(e) = failure.borrow_mut().take() {
            return Err(Error::not_converged(
                "load control",
                format!("a micro-slip solve inside the bracket [{lo}, {hi}] failed ({e})"),
            ));
        }
        let c = c.map_err(|e| {
            Error::not_converged(
                "load control",
                format!("Brent's method on c/a in [{lo}, {hi}] stopped: {e:?}"),
            )
        })?;
        Ok(LoadState::PartialSlip(self.solve(c, approximation)?))
    }
}

impl SlipProblem {
    /// the surface shear $\tau_{zx}$ along the surface in the soft approximation (where
    /// $\tau_{zy} = 0$ and $\tau_{zx}$ is axisymmetric), over $fP_z/(\pi a^2)$, at the radii `rho`:
    /// in the stick circle (44a),
    /// $\tau_{zx}/\mu_1 = -\frac{1}{\sqrt{2\pi}}\big[\int_\rho^\gamma\frac{X_1'}{\sqrt{\tau^2-\rho^2}} -
    /// 2f\int_\gamma^1\frac{\Phi_0'}{\sqrt{\tau^2-\rho^2}}\big]$, and in the annulus $f\tau_{zz}$
    /// (44b), i.e. minus the pressure in these units. Zero outside the contact.
    pub fn soft_shear_profile(&self, stick_ratio: f64, rho: &[f64]) -> Result<Vec<f64>> {
        let sol = self.solve(stick_ratio, Approximation::Soft)?;
        let n = sol.nodes;
        let raw = self.level(stick_ratio, Approximation::Soft, n, 2 * n)?;
        let gamma = stick_ratio;
        let (hs, hw) = half_range_rule(n);
        let shape = crate::tangential::shape::EvenLegendre::through(&hs, &hw, &raw.x1);
        let pz = 4.0 * (PI / 2.0).sqrt() * self.normal.copson_integral();
        let units = PI / (raw.f * pz);
        let dphi = |t: f64| self.normal.dg.eval(t);
        let q = 40 + n;
        Ok(rho
            .iter()
            .map(|&r| {
                if !(0.0..1.0).contains(&r) {
                    return 0.0;
                }
                if r >= gamma {
                    return -self.normal.pressure(r);
                }
                // tau = sqrt(r^2 + v^2) removes the inverse square roots
                let v_c = (gamma * gamma - r * r).sqrt();
                let (v, w) = crate::quadrature::gauss_legendre_on(q, 0.0, v_c);
                let inner: f64 = v
                    .iter()
                    .zip(&w)
                    .map(|(&v, &w)| {
                        let t = (r * r + v * v).sqrt();
                        w * (shape.eval(t / gamma).1 / gamma) / t
                    })
                    .sum();
                let (v, w) = crate::quadrature::gauss_legendre_on(q, v_c, (1.0 - r * r).sqrt());
                let outer: f64 = v
                    .iter()
                    .zip(&w)
                    .map(|(&v, &w)| {
                        let t = (r * r + v * v).sqrt();
                        w * dphi(t) / t
                    })
                    .sum();
                -(inner - 2.0 * raw.f * outer) / (2.0 * PI).sqrt() * units
            })
            .collect())
    }
}
