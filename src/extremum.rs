//! the maximum of a smooth function on an interval: a uniform grid, then golden-section
//! refinement around the best grid point (to $10^{-8}$ in $x$, so the value is exact to
//! rounding at a smooth maximum).

/// $(x^*, f(x^*))$ maximising `f` on `[lo, hi]` sampled at `points` grid points.
pub fn maximize(f: impl Fn(f64) -> f64, lo: f64, hi: f64, points: usize) -> (f64, f64) {
    maximize_each(|x| [f(x)], lo, hi, points)[0]
}

/// [`maximize`] for each of `K` functions evaluated together (`f` returns all `K` values):
/// one grid pass serves all of them, then each is refined on its own.
pub fn maximize_each<const K: usize>(
    f: impl Fn(f64) -> [f64; K],
    lo: f64,
    hi: f64,
    points: usize,
) -> [(f64, f64); K] {
    let m = points.max(3);
    let h = (hi - lo) / (m - 1) as f64;
    let mut best = [(0usize, f64::NEG_INFINITY); K];
    for k in 0..m {
        let v = f(lo + h * k as f64);
        for (b, &vk) in best.iter_mut().zip(&v) {
            if vk > b.1 {
                *b = (k, vk);
            }
        }
    }
    let mut out = [(0.0, 0.0); K];
    for (c, o) in out.iter_mut().enumerate() {
        *o = refine(|x| f(x)[c], lo, hi, h, m, best[c]);
    }
    out
}

/// golden-section refinement around grid point `best.0` (value `best.1`).
fn refine(
    f: impl Fn(f64) -> f64,
    lo: f64,
    hi: f64,
    h: f64,
    m: usize,
    best: (usize, f64),
) -> (f64, f64) {
    let k = best.0;
    let (mut a, mut b) = (
        lo + h * k.saturating_sub(1) as f64,
        lo + h * (k + 1).min(m - 1) as f64,
    );
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    let mut x1 = b - phi * (b - a);
    let mut x2 = a + phi * (b - a);
    let (mut f1, mut f2) = (f(x1), f(x2));
    // 1e-8 in x puts the value within ~p'' 1e-16 of the maximum
    while b - a > 1e-8 * (1.0 + hi.abs().max(lo.abs())) {
        if f1 < f2 {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + phi * (b - a);
            f2 = f(x2);
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - phi * (b - a);
            f1 = f(x1);
        }
    }
    let x = 0.5 * (a + b);
    let v = f(x);
    if v >= best.1 {
        (x, v)
    } else {
        (lo + h * k as f64, best.1)
    }
}
