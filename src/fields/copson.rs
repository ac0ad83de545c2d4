//! the half-space part of the field straight from Copson's representation of the traction:
//! no wavenumber integral, exact up to the surface.
//!
//! every half-space stress is a Hankel integral
//! $\int_0^\infty\kappa\,W(\kappa)(c_0 + c_1\kappa\zeta)e^{-\kappa\zeta}J_n(\kappa\rho)\,d\kappa$
//! of a spectrum $W = \int[c(t)\cos\kappa t + s(t)\sin(\kappa t)/\kappa]dt$
//! ([`super::traction`]). Exchanging the integrals, with $w = \zeta - it$ and
//! $$ \int_0^\infty e^{-\kappa w}J_n(\kappa\rho)\,d\kappa = L_n(w) = \frac{\rho^n}{(R + w)^nR},\qquad
//!    R = \sqrt{w^2 + \rho^2}\ \ (\Re R \ge 0), $$
//! the powers $\kappa^m$ become $(-\partial_w)^m = (-i\,d/dt)^m$ along $w = \zeta - it$, and
//! integrating by parts moves them onto the polynomials:
//! $$ T_1 = \int\kappa We^{-\kappa\zeta}J_n = \Im\Big\{[cL_n] - \int c'L_n\,dt\Big\} + \Im\int sL_n\,dt, $$
//! $$ T_2 = \int\kappa^2We^{-\kappa\zeta}J_n = -\Re\Big\{[cL_n' - c'L_n] + \int c''L_n\,dt\Big\} -
//!    \Re\Big\{[sL_n] - \int s'L_n\,dt\Big\}, $$
//! $L_n' = dL_n/dt = iL_n(nR + w)/R^2$, brackets the values at the ends of each piece (none at
//! $t = 0$ of a centred piece: parity). The stress is $c_0T_1 + c_1\zeta T_2$ (at $\zeta = 0$
//! only $T_1$). $L_n$ is smooth in $t$ except near $t = \pm\rho - i\zeta$, an inverse square
//! root branch point $\zeta$ below the real axis (on it at the surface).
//!
//! # the $t$ rule
//! pieces on the same interval share their nodes and kernel values. With $t^* =
//! \mathrm{clamp}(\rho, t_0, t_1)$ and $d = |\rho - i\zeta - t^*|$ the distance of the branch
//! point from the interval:
//! * $d \ge L/k$ ($L = t_1 - t_0$) for $k = 1, 2, 4$ or 8: the fixed rule of $k$ equal panels
//!   (the branch point at least a panel's width away), the polynomials' values at its nodes
//!   computed once per field (the route of most points of a map);
//! * otherwise, on each side of $t^*$: the inner stretch of length $e_0 = \min(L_s,
//!   \max(2d, L/64))$ in $t = t^* \pm v^2$ (which makes the square root analytic at $d = 0$,
//!   the surface), with panels doubling in $v$ from $\sqrt d$; beyond it panels growing by 3 in
//!   $t$ (each at least its own length from the branch point).
//!
//! every panel has [`CopsonRule::gauss_points`] points plus [`CopsonRule::per_degree`] per
//! degree of the polynomials it spans, measured in $\theta = \arccos u$ (where $P_N$ is a cosine
//! of frequency $N + \frac12$, so that panels at the ends of a piece, where the polynomials'
//! features crowd, get their share): a panel spans $(N+1)|\Delta\theta|/\pi$ degrees; a $v$
//! panel counts double (the map doubles degrees). The slow twin is the direct Bessel sum of the same spectrum
//! ([`super::direct`]); the closed forms are Huber's and Cerruti's (`tests/fields_half_space.rs`,
//! `tests/fields_tangential.rs`).

use crate::error::{Error, Result};
use crate::quadrature::gauss_legendre;

use super::traction::Piece;

/// the $t$ quadrature of the half-space part (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CopsonRule {
    /// Gauss points of a panel that spans no polynomial degree (the kernel's share).
    pub gauss_points: usize,
    /// extra points per degree of the polynomials a panel spans.
    pub per_degree: f64,
}

impl Default for CopsonRule {
    /// 16 points plus 0.75 per degree (measured against a 48-point, fine-panel rule:
    /// $10^{-15}$ of the traction scale for the degree-130 functions of a no-slip solution at
    /// $a/H = 20$).
    fn default() -> Self {
        CopsonRule {
            gauss_points: 16,
            per_degree: 0.75,
        }
    }
}

impl CopsonRule {
    /// the finer rule of the convergence checks: 24 points plus 1.5 per degree.
    pub fn refined() -> Self {
        CopsonRule {
            gauss_points: 24,
            per_degree: 1.5,
        }
    }

    fn points(&self, degrees: f64) -> usize {
        self.gauss_points + (self.per_degree * degrees).ceil() as usize
    }
}

/// a small complex number type for the kernel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct C {
    pub re: f64,
    pub im: f64,
}

impl C {
    fn new(re: f64, im: f64) -> Self {
        C { re, im }
    }
    fn add(self, o: C) -> C {
        C::new(self.re + o.re, self.im + o.im)
    }
    fn mul(self, o: C) -> C {
        C::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
    fn scale(self, s: f64) -> C {
        C::new(self.re * s, self.im * s)
    }
    fn inv(self) -> C {
        let d = self.re * self.re + self.im * self.im;
        C::new(self.re / d, -self.im / d)
    }
    /// the principal square root; a zero imaginary part keeps its sign (so that
    /// $\sqrt{-a - i0} = -i\sqrt a$, the limit $\zeta \to 0^+$).
    fn sqrt(self) -> C {
        // |w^2 + rho^2| is of the size of the geometry: no overflow without hypot
        let r = (self.re * self.re + self.im * self.im).sqrt();
        if r == 0.0 {
            return C::new(0.0, 0.0);
        }
        if self.re >= 0.0 {
            let re = (0.5 * (r + self.re)).sqrt();
            C::new(re, self.im / (2.0 * re))
        } else {
            let im = (0.5 * (r - self.re)).sqrt().copysign(self.im);
            C::new(self.im / (2.0 * im), im)
        }
    }
}

/// $L_0 .. L_3$ at $w = \zeta - it$ and $R$ (for the derivative).
#[inline]
fn kernel(rho: f64, zeta: f64, t: f64) -> ([C; 4], C, C) {
    let w = C::new(zeta, -t);
    // w^2 + rho^2 = (zeta^2 - t^2 + rho^2) - 2 i zeta t; -(2 zeta t) keeps -0 at zeta = 0
    let r = C::new((zeta - t) * (zeta + t) + rho * rho, -(2.0 * zeta * t)).sqrt();
    let l0 = r.inv();
    let q = w.add(r).inv().scale(rho);
    let l1 = l0.mul(q);
    let l2 = l1.mul(q);
    let l3 = l2.mul(q);
    ([l0, l1, l2, l3], r, w)
}

/// $dL_n/dt = iL_n(nR + w)/R^2$.
fn kernel_t(l: &[C; 4], r: C, w: C) -> [C; 4] {
    let r2i = r.mul(r).inv();
    let mut out = [C::new(0.0, 0.0); 4];
    for (n, o) in out.iter_mut().enumerate() {
        let f = r.scale(n as f64).add(w).mul(r2i);
        let v = l[n].mul(f);
        *o = C::new(-v.im, v.re);
    }
    out
}

/// a piece with the series the integrals need, all in $u$ with $t$-derivatives: $c'$, $c''$,
/// $s$, $s'$ (and $c$, $c'$, $s$ at the ends).
#[derive(Debug, Clone)]
pub(crate) struct PieceSeries {
    /// $c'$, $c''$, $s$, $s'$.
    series: [Vec<f64>; 4],
    /// $c$, $c'$, $s$ at $t_0$ and at $t_1$.
    ends: [[f64; 3]; 2],
    /// $\sum|c_k|$, the scale below which an edge value counts as zero.
    scale: f64,
}

/// the Legendre coefficients of $f'(u)$ from those of $f$.
fn derivative(a: &[f64]) -> Vec<f64> {
    let n = a.len();
    if n <= 1 {
        return vec![];
    }
    let mut b = vec![0.0; n + 1];
    for k in (0..n - 1).rev() {
        b[k] = (2 * k + 1) as f64 * (a[k + 1] + b[k + 2] / (2 * k + 5) as f64);
    }
    b.truncate(n - 1);
    b
}

/// $\sum_k a_k P_k(\pm1)$.
fn at_end(a: &[f64], plus: bool) -> f64 {
    a.iter()
        .enumerate()
        .map(|(k, &v)| if plus || k % 2 == 0 { v } else { -v })
        .sum()
}

impl PieceSeries {
    fn new(p: &Piece) -> Self {
        let (_, h) = p.map();
        let d = |a: &[f64]| derivative(a).iter().map(|v| v / h).collect::<Vec<f64>>();
        let c1 = d(&p.cos);
        let c2 = d(&c1);
        let s1 = d(&p.sin);
        let ends = [false, true].map(|plus| {
            [
                at_end(&p.cos, plus),
                at_end(&c1, plus),
                at_end(&p.sin, plus),
            ]
        });
        PieceSeries {
            series: [c1, c2, p.sin.clone(), s1],
            ends,
            scale: p.cos.iter().map(|v| v.abs()).sum::<f64>(),
        }
    }

    /// the four series at $u$ given $P_0(u) \dots$ in `p`.
    fn values(&self, p: &[f64]) -> [f64; 4] {
        self.series
            .each_ref()
            .map(|a| a.iter().zip(p).map(|(x, y)| x * y).sum::<f64>())
    }
}

/// the members' four series of a group as piecewise Chebyshev series of degree
/// [`TABLE_DEGREE`], for the graded rule's nodes (a Clenshaw pass of 21 terms per series instead
/// of the Legendre recurrence of the full degree). The panels are equal in $\theta = \arccos u$,
/// where $P_N \approx$ a cosine of frequency $N + \tfrac12$ (so they crowd at $u = \pm1$ like
/// the polynomial's own features), each spanning at most 4 radians of $N\theta$ (a degree-20
/// Chebyshev series then errs by about $J_{21}(2) \approx 10^{-18}$ relative); checked against
/// the Legendre series in the unit test below.
#[derive(Debug, Clone)]
struct SeriesTable {
    /// the $\theta$ range starts at 0 ($u = 1$); panels of width `dtheta`.
    dtheta: f64,
    panels: usize,
    /// per panel: its $u$ range `(lo, hi)`.
    ranges: Vec<(f64, f64)>,
    /// per member, per panel, per series: the Chebyshev coefficients (empty for a zero series).
    coeffs: Vec<Vec<[Vec<f64>; 4]>>,
}

/// degree of the tables' Chebyshev series.
const TABLE_DEGREE: usize = 20;

impl SeriesTable {
    fn new(g: &Group) -> Self {
        // theta in [0, pi/2] for a centred piece (u in [0, 1]), [0, pi] otherwise
        let theta_max = if g.centred {
            0.5 * std::f64::consts::PI
        } else {
            std::f64::consts::PI
        };
        let panels = ((theta_max * (g.terms as f64 + 1.0) / 4.0).ceil() as usize).max(1);
        let dtheta = theta_max / panels as f64;
        let ranges: Vec<(f64, f64)> = (0..panels)
            .map(|k| ((dtheta * (k + 1) as f64).cos(), (dtheta * k as f64).cos()))
            .collect();
        let d = TABLE_DEGREE;
        let nodes: Vec<f64> = (0..=d)
            .map(|j| (std::f64::consts::PI * j as f64 / d as f64).cos())
            .collect();
        let cosines: Vec<f64> = (0..2 * d)
            .map(|m| (std::f64::consts::PI * m as f64 / d as f64).cos())
            .collect();
        let mut p = vec![0.0; g.terms.max(2)];
        let coeffs = g
            .members
            .iter()
            .map(|(_, ps)| {
                ranges
                    .iter()
                    .map(|&(lo, hi)| {
                        let (c, h) = (0.5 * (lo + hi), 0.5 * (hi - lo));
                        let vals: Vec<[f64; 4]> = nodes
                            .iter()
                            .map(|&x| {
                                legendre_into(c + h * x, &mut p);
                                ps.values(&p)
                            })
                            .collect();
                        [0, 1, 2, 3].map(|sidx| {
                            if ps.series[sidx].is_empty() {
                                return vec![];
                            }
                            // DCT-I of the Lobatto values
                            (0..=d)
                                .map(|i| {
                                    let mut acc = 0.0;
                                    for (j, v) in vals.iter().enumerate() {
                                        let half = if j == 0 || j == d { 0.5 } else { 1.0 };
                                        acc += half * v[sidx] * cosines[(i * j) % (2 * d)];
                                    }
                                    let half = if i == 0 || i == d { 0.5 } else { 1.0 };
                                    2.0 * half * acc / d as f64
                                })
                                .collect()
                        })
                    })
                    .collect()
            })
            .collect();
        SeriesTable {
            dtheta,
            panels,
            ranges,
            coeffs,
        }
    }

    /// member `m`'s four series at $u$.
    #[inline]
    fn values(&self, m: usize, u: f64) -> [f64; 4] {
        let theta = u.clamp(-1.0, 1.0).acos();
        let k = ((theta / self.dtheta) as usize).min(self.panels - 1);
        let (lo, hi) = self.ranges[k];
        let x = (2.0 * u - lo - hi) / (hi - lo);
        let cs = &self.coeffs[m][k];
        let mut out = [0.0; 4];
        for (o, c) in out.iter_mut().zip(cs) {
            if c.is_empty() {
                continue;
            }
            let (mut b1, mut b2) = (0.0, 0.0);
            for &a in c[1..].iter().rev() {
                let b0 = a + 2.0 * x * b1 - b2;
                b2 = b1;
                b1 = b0;
            }
            *o = c[0] + x * b1 - b2;
        }
        out
    }
}

/// $P_0(u) \dots P_{n-1}(u)$ into `p`.
fn legendre_into(u: f64, p: &mut [f64]) {
    let n = p.len();
    if n == 0 {
        return;
    }
    p[0] = 1.0;
    if n > 1 {
        p[1] = u;
    }
    for k in 1..n.saturating_sub(1) {
        p[k + 1] = ((2 * k + 1) as f64 * u * p[k] - k as f64 * p[k - 1]) / (k + 1) as f64;
    }
}

/// the Gauss rules of the panel sizes in use.
#[derive(Debug, Clone)]
struct GaussTable {
    sizes: Vec<usize>,
    rules: Vec<(Vec<f64>, Vec<f64>)>,
}

impl GaussTable {
    fn new(rule: &CopsonRule) -> Self {
        let base = rule.gauss_points.max(4);
        let mut sizes = vec![base];
        while *sizes.last().unwrap_or(&base) < 64 {
            let next = (sizes.last().copied().unwrap_or(base) * 5).div_ceil(4);
            sizes.push(next.min(64));
        }
        sizes.dedup();
        let rules = sizes.iter().map(|&n| gauss_legendre(n)).collect();
        GaussTable { sizes, rules }
    }

    /// the smallest rule of at least `n` points and the number of equal sub-panels that keeps
    /// every sub-panel within the largest rule.
    fn pick(&self, n: usize) -> (usize, &(Vec<f64>, Vec<f64>)) {
        let max = *self.sizes.last().unwrap_or(&64);
        let parts = n.div_ceil(max).max(1);
        let per = n.div_ceil(parts);
        let i = self
            .sizes
            .iter()
            .position(|&s| s >= per)
            .unwrap_or(self.sizes.len() - 1);
        (parts, &self.rules[i])
    }
}

/// the pieces on one interval, with the fixed rule of the far points.
#[derive(Debug, Clone)]
pub(crate) struct Group {
    lo: f64,
    hi: f64,
    centred: bool,
    /// the map $t = c + hu$.
    c: f64,
    h: f64,
    /// the largest degree + 1.
    terms: usize,
    /// (spectrum, piece) pairs.
    members: Vec<(usize, PieceSeries)>,
    /// the fixed rules of 1, 2, 4, 8 equal panels (valid for $d \ge L/k$): nodes, and each
    /// member's four series times the weight at each node.
    fixed: Vec<Fixed>,
    /// the series for the graded rule.
    table: Option<SeriesTable>,
}

/// one fixed rule of a group.
#[derive(Debug, Clone)]
struct Fixed {
    panels: usize,
    t: Vec<f64>,
    values: Vec<Vec<[f64; 4]>>,
}

/// the pieces of the spectra `spectra` grouped by interval, for the rule `rule`.
#[derive(Debug, Clone)]
pub(crate) struct CopsonPieces {
    groups: Vec<Group>,
    gauss: GaussTable,
    rule: CopsonRule,
}

impl CopsonPieces {
    pub(crate) fn new(spectra: &[&[Piece]], rule: CopsonRule) -> Self {
        let gauss = GaussTable::new(&rule);
        let mut groups: Vec<Group> = Vec::new();
        for (s, pieces) in spectra.iter().enumerate() {
            for p in pieces.iter() {
                let key = (p.lo, p.hi, p.is_centred());
                let ps = PieceSeries::new(p);
                match groups.iter_mut().find(|g| (g.lo, g.hi, g.centred) == key) {
                    Some(g) => {
                        g.terms = g.terms.max(p.degree() + 1);
                        g.members.push((s, ps));
                    }
                    None => {
                        let (c, h) = p.map();
                        groups.push(Group {
                            lo: p.lo,
                            hi: p.hi,
                            centred: p.is_centred(),
                            c,
                            h,
                            terms: p.degree() + 1,
                            members: vec![(s, ps)],
                            fixed: vec![],
                            table: None,
                        });
                    }
                }
            }
        }
        let mut out = CopsonPieces {
            groups,
            gauss,
            rule,
        };
        for i in 0..out.groups.len() {
            let mut fixed = Vec::new();
            for panels in [1usize, 2, 4, 8] {
                let (mut t, mut w) = (Vec::new(), Vec::new());
                let g = &out.groups[i];
                let len = g.hi - g.lo;
                for k in 0..panels {
                    let a = g.lo + len * k as f64 / panels as f64;
                    let b = g.lo + len * (k + 1) as f64 / panels as f64;
                    out.panel(g, a, b, None, &mut t, &mut w);
                }
                let mut p = vec![0.0; g.terms.max(2)];
                let mut values = vec![Vec::with_capacity(t.len()); g.members.len()];
                for (&ti, &wi) in t.iter().zip(&w) {
                    legendre_into((ti - g.c) / g.h, &mut p);
                    for (m, (_, ps)) in g.members.iter().enumerate() {
                        values[m].push(ps.values(&p).map(|v| v * wi));
                    }
                }
                fixed.push(Fixed { panels, t, values });
            }
            out.groups[i].fixed = fixed;
            out.groups[i].table = Some(SeriesTable::new(&out.groups[i]));
        }
        out
    }

    /// true when some piece ending at the contact edge ($t = 1$) has a non-zero cosine part
    /// there: the traction is singular like $(1-\rho^2)^{-1/2}$ at the edge.
    pub(crate) fn edge_singular(&self) -> bool {
        self.groups.iter().any(|g| {
            (g.hi - 1.0).abs() < 1e-12
                && g.members
                    .iter()
                    .any(|(_, p)| p.ends[1][0].abs() > 1e-12 * p.scale.max(f64::MIN_POSITIVE))
        })
    }

    /// appends a Gauss panel on $[a, b]$ (in $t$, or in $v$ with $t = t^* \pm v^2$ when `sub`
    /// is `Some((t*, sign))`) with the points its polynomial degrees ask for.
    fn panel(
        &self,
        g: &Group,
        a: f64,
        b: f64,
        sub: Option<(f64, f64)>,
        t: &mut Vec<f64>,
        w: &mut Vec<f64>,
    ) {
        // the degrees a panel spans, measured in theta = acos(u) (where P_N is a cosine of
        // frequency N + 1/2: panels at the ends of the piece span more of them than their
        // length suggests); a v panel counts double (t = t* +- v^2 doubles the degree)
        let (ta, tb, factor) = match sub {
            Some((base, sign)) => (base + sign * a * a, base + sign * b * b, 2.0),
            None => (a, b, 1.0),
        };
        let theta = |t: f64| ((t - g.c) / g.h).clamp(-1.0, 1.0).acos();
        let degrees =
            factor * g.terms as f64 * (theta(ta) - theta(tb)).abs() / std::f64::consts::PI;
        let (parts, (gx, gw)) = self.gauss.pick(self.rule.points(degrees));
        for k in 0..parts {
            let pa = a + (b - a) * k as f64 / parts as f64;
            let pb = a + (b - a) * (k + 1) as f64 / parts as f64;
            let (c, h) = (0.5 * (pa + pb), 0.5 * (pb - pa));
            for (x, wx) in gx.iter().zip(gw) {
                let y = c + h * x;
                match sub {
                    Some((base, sign)) => {
                        t.push(base + sign * y * y);
                        w.push(h * wx * 2.0 * y);
                    }
                    None => {
                        t.push(y);
                        w.push(h * wx);
                    }
                }
            }
        }
    }

    /// the graded rule of a near point (module docs).
    fn graded(&self, g: &Group, rho: f64, zeta: f64, t: &mut Vec<f64>, w: &mut Vec<f64>) {
        let (lo, hi) = (g.lo, g.hi);
        let ts = rho.clamp(lo, hi);
        let d = (rho - ts).hypot(zeta);
        // the mirror branch point -rho - i zeta sets the feature size at the surface
        let feature = if d > 0.0 { d } else { (ts + rho).hypot(zeta) };
        let len = hi - lo;
        for (side, sign) in [(ts - lo, -1.0), (hi - ts, 1.0)] {
            if side <= 0.0 {
                continue;
            }
            let e0 = side.min((2.0 * d).max(len / 64.0));
            // inner stretch in v, panels doubling from sqrt(feature)
            let vmax = e0.sqrt();
            let mut v = feature.sqrt().min(vmax);
            let mut prev = 0.0;
            if v <= 0.0 {
                v = vmax;
            }
            while prev < vmax {
                let next = if v >= vmax { vmax } else { v };
                self.panel(g, prev, next, Some((ts, sign)), t, w);
                prev = next;
                v *= 2.0;
            }
            // outer stretch in t, panels growing by 3 from e0
            let mut e = e0;
            while e < side {
                let next = (3.0 * e).min(side);
                let (a, b) = if sign > 0.0 {
                    (ts + e, ts + next)
                } else {
                    (ts - next, ts - e)
                };
                self.panel(g, a, b, None, t, w);
                e = next;
            }
        }
    }
}

/// the integrals $T_m$ of one spectrum: `t[m - 1][n]`.
pub(crate) type Integrals = [[f64; 4]; 2];

/// scratch space of [`integrals`].
#[derive(Debug, Default)]
pub(crate) struct Scratch {
    t: Vec<f64>,
    w: Vec<f64>,
    acc: Vec<[[C; 4]; 4]>,
}

/// the integrals $T_1$, $T_2$ ($T_2$ only when $\zeta > 0$) of the spectra of `pieces`
/// (`out[s]` receives spectrum `s`'s) at the point $(\rho, \zeta)$. Refused: a point on the
/// surface at the edge of a piece whose traction is singular there ($c \ne 0$ at the edge).
pub(crate) fn integrals(
    pieces: &CopsonPieces,
    rho: f64,
    zeta: f64,
    scratch: &mut Scratch,
    out: &mut [Integrals],
) -> Result<()> {
    for o in out.iter_mut() {
        *o = [[0.0; 4]; 2];
    }
    // a point within rounding of the surface and of a piece end is on them (the field is
    // continuous there, and the quadrature's features would be below rounding)
    let zeta = if zeta <= 1e-15 { 0.0 } else { zeta };
    let rho = if zeta == 0.0 {
        pieces
            .groups
            .iter()
            .flat_map(|g| [g.lo, g.hi])
            .find(|&te| (rho - te).abs() <= 1e-13 * te.max(1.0))
            .unwrap_or(rho)
    } else {
        rho
    };
    let want_t2 = zeta > 0.0;
    let zero = C::new(0.0, 0.0);
    // a surface point on a piece end: the ends' cosine parts must add up to zero there (a
    // continuous traction, e.g. the stick-slip boundary), else the traction is singular
    if zeta == 0.0 {
        let mut jump = [0.0f64; 3];
        let mut scale = [0.0f64; 3];
        for g in &pieces.groups {
            for (s, piece) in &g.members {
                for (e, &te) in [g.lo, g.hi].iter().enumerate() {
                    if te == rho && !(e == 0 && g.centred) {
                        let sign = if e == 1 { 1.0 } else { -1.0 };
                        jump[*s] += sign * piece.ends[e][0];
                        scale[*s] = scale[*s].max(piece.scale);
                    }
                }
            }
        }
        if (0..3).any(|s| jump[s].abs() > 1e-12 * scale[s].max(f64::MIN_POSITIVE)) {
            return Err(Error::invalid(
                "point",
                format!("(r/a = {rho}, z/a = 0)"),
                "a point off the edge of the loaded circle, where this traction is singular \
                 (it does not vanish at the edge)",
            ));
        }
    }
    for g in &pieces.groups {
        // boundary terms of each member
        for (s, piece) in &g.members {
            for (e, &te) in [g.lo, g.hi].iter().enumerate() {
                if e == 0 && g.centred {
                    continue;
                }
                let sign = if e == 1 { 1.0 } else { -1.0 };
                let [cv, c1v, sv] = piece.ends[e];
                if zeta == 0.0 && rho == te {
                    // they cancel (checked above); at zeta = 0 only T1 terms exist
                    continue;
                }
                let (l, r, w) = kernel(rho, zeta, te);
                // T1 cos: + Im [c L]; T2 cos: - Re [c L' - c' L]; T2 sin: - Re [s L]
                let lt = if want_t2 {
                    kernel_t(&l, r, w)
                } else {
                    [zero; 4]
                };
                for n in 0..4 {
                    out[*s][0][n] += sign * cv * l[n].im;
                    if want_t2 {
                        out[*s][1][n] -= sign * (cv * lt[n].re - c1v * l[n].re + sv * l[n].re);
                    }
                }
            }
        }
        // interior: int c' L, c'' L, s L, s' L for every member
        scratch.acc.clear();
        scratch.acc.resize(g.members.len(), [[zero; 4]; 4]);
        let ts = rho.clamp(g.lo, g.hi);
        let d = (rho - ts).hypot(zeta);
        let len = g.hi - g.lo;
        if let Some(fx) = g.fixed.iter().find(|f| d * f.panels as f64 >= len) {
            for (j, &t) in fx.t.iter().enumerate() {
                let (l, _, _) = kernel(rho, zeta, t);
                for (m, acc) in scratch.acc.iter_mut().enumerate() {
                    accumulate(acc, &fx.values[m][j], &l);
                }
            }
        } else {
            scratch.t.clear();
            scratch.w.clear();
            pieces.graded(g, rho, zeta, &mut scratch.t, &mut scratch.w);
            let table = g.table.as_ref().expect("built with the group");
            for (&t, &wt) in scratch.t.iter().zip(&scratch.w) {
                let u = (t - g.c) / g.h;
                let (l, _, _) = kernel(rho, zeta, t);
                for (m, acc) in scratch.acc.iter_mut().enumerate() {
                    let f = table.values(m, u).map(|v| v * wt);
                    accumulate(acc, &f, &l);
                }
            }
        }
        // T1 = Im{-int c' L} + Im int s L; T2 = -Re int c'' L + Re int s' L
        for (acc, (s, _)) in scratch.acc.iter().zip(&g.members) {
            for n in 0..4 {
                out[*s][0][n] += -acc[0][n].im + acc[2][n].im;
                if want_t2 {
                    out[*s][1][n] += -acc[1][n].re + acc[3][n].re;
                }
            }
        }
    }
    Ok(())
}

#[inline]
fn accumulate(acc: &mut [[C; 4]; 4], f: &[f64; 4], l: &[C; 4]) {
    for (a, &fv) in acc.iter_mut().zip(f) {
        if fv != 0.0 {
            for n in 0..4 {
                a[n] = a[n].add(l[n].scale(fv));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// the graded rule's Chebyshev tables against the Legendre series they replace, for a
    /// degree-120 series with slowly decaying coefficients: 1e-13 of each series' largest
    /// value ($c''$ reaches $10^{7}$ here; measured below).
    #[test]
    fn series_tables_reproduce_the_legendre_series() {
        let cos: Vec<f64> = (0..121)
            .map(|k| {
                if k % 2 == 0 {
                    1.0 / (1.0 + k as f64)
                } else {
                    0.0
                }
            })
            .collect();
        let sin: Vec<f64> = (0..120)
            .map(|k| {
                if k % 2 == 1 {
                    (0.3 * k as f64).sin() / (1.0 + k as f64)
                } else {
                    0.0
                }
            })
            .collect();
        for piece in [
            Piece::centred(1.0, cos.clone(), sin.clone()),
            Piece::interval(0.4, 1.0, cos.clone(), sin.clone()),
        ] {
            let pieces = CopsonPieces::new(&[&[piece.clone()][..]], CopsonRule::default());
            let g = &pieces.groups[0];
            let table = g.table.as_ref().unwrap();
            let mut p = vec![0.0; g.terms];
            let (mut diff, mut peak) = ([0.0f64; 4], [0.0f64; 4]);
            let u0 = if piece.is_centred() { 0.0 } else { -1.0 };
            for k in 0..=1000 {
                let u = u0 + (1.0 - u0) * k as f64 / 1000.0;
                legendre_into(u, &mut p);
                let want = g.members[0].1.values(&p);
                let got = table.values(0, u);
                for i in 0..4 {
                    diff[i] = diff[i].max((got[i] - want[i]).abs());
                    peak[i] = peak[i].max(want[i].abs());
                }
            }
            for i in 0..4 {
                println!(
                    "series {i}: max diff {:.2e} of peak {:.2e}",
                    diff[i], peak[i]
                );
                assert!(
                    diff[i] < 1e-13 * peak[i],
                    "series {i}: {:.2e} vs {:.2e}",
                    diff[i],
                    peak[i]
                );
            }
        }
    }
}
