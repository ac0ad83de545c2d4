//! the two recurrences every part of the crate evaluates series with, written once:
//! Clenshaw's for Chebyshev series and the three-term recurrence of Legendre polynomials.

/// $\sum_{k} c_k T_k(t)$ by Clenshaw's recurrence $b_k = c_k + 2tb_{k+1} - b_{k+2}$,
/// the sum being $c_0 + tb_1 - b_2$ (0 for no coefficients).
#[inline]
pub fn clenshaw(c: &[f64], t: f64) -> f64 {
    let Some((&c0, rest)) = c.split_first() else {
        return 0.0;
    };
    let (mut b1, mut b2) = (0.0, 0.0);
    for &ck in rest.iter().rev() {
        let b0 = ck + 2.0 * t * b1 - b2;
        b2 = b1;
        b1 = b0;
    }
    c0 + t * b1 - b2
}

/// two series of the same length at once, `(clenshaw(cx, tx), clenshaw(cy, ty))`, interleaved
/// (the kernels of the integral equations need $F$ at $\lambda(\sigma \mp \tau)$ together).
#[inline]
pub fn clenshaw_pair(cx: &[f64], tx: f64, cy: &[f64], ty: f64) -> (f64, f64) {
    debug_assert_eq!(cx.len(), cy.len());
    if cx.is_empty() {
        return (0.0, 0.0);
    }
    let (mut b1x, mut b2x, mut b1y, mut b2y) = (0.0, 0.0, 0.0, 0.0);
    for k in (1..cx.len()).rev() {
        let b0x = cx[k] + 2.0 * tx * b1x - b2x;
        let b0y = cy[k] + 2.0 * ty * b1y - b2y;
        b2x = b1x;
        b1x = b0x;
        b2y = b1y;
        b1y = b0y;
    }
    (cx[0] + tx * b1x - b2x, cy[0] + ty * b1y - b2y)
}

/// `K` series with shared $t$ at once: coefficient `k` of series `j` is `c[k][j]`.
#[inline]
pub fn clenshaw_many<const K: usize>(c: &[[f64; K]], t: f64) -> [f64; K] {
    let Some((c0, rest)) = c.split_first() else {
        return [0.0; K];
    };
    let (mut b1, mut b2) = ([0.0; K], [0.0; K]);
    for ck in rest.iter().rev() {
        for j in 0..K {
            let b0 = ck[j] + 2.0 * t * b1[j] - b2[j];
            b2[j] = b1[j];
            b1[j] = b0;
        }
    }
    let mut out = [0.0; K];
    for j in 0..K {
        out[j] = c0[j] + t * b1[j] - b2[j];
    }
    out
}

/// $P_0(x), \dots, P_{m-1}(x)$ into `p`, and their derivatives into `d` when given, by
/// $kP_k = (2k-1)xP_{k-1} - (k-1)P_{k-2}$ and $P_k' = P_{k-2}' + (2k-1)P_{k-1}$.
pub fn legendre(x: f64, p: &mut [f64], mut d: Option<&mut [f64]>) {
    let m = p.len();
    if let Some(d) = d.as_deref_mut() {
        debug_assert_eq!(d.len(), m);
    }
    for k in 0..m {
        let (v, dv) = match k {
            0 => (1.0, 0.0),
            1 => (x, 1.0),
            _ => {
                let kf = k as f64;
                let v = ((2.0 * kf - 1.0) * x * p[k - 1] - (kf - 1.0) * p[k - 2]) / kf;
                let dv = d
                    .as_deref()
                    .map_or(0.0, |d| d[k - 2] + (2.0 * kf - 1.0) * p[k - 1]);
                (v, dv)
            }
        };
        p[k] = v;
        if let Some(d) = d.as_deref_mut() {
            d[k] = dv;
        }
    }
}

/// $(P_n(x), P_{n-1}(x))$ alone ($P_{-1} = 0$), by the same recurrence without a table.
pub fn legendre_n(n: usize, x: f64) -> (f64, f64) {
    if n == 0 {
        return (1.0, 0.0);
    }
    let (mut p0, mut p1) = (1.0, x);
    for k in 2..=n {
        let kf = k as f64;
        let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
        (p0, p1) = (p1, p2);
    }
    (p1, p0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// the recurrences against closed forms: $T_k(\cos\theta) = \cos k\theta$,
    /// $P_2 = (3x^2-1)/2$, $P_3 = (5x^3 - 3x)/2$ and their derivatives (to rounding).
    #[test]
    fn recurrences_match_closed_forms() {
        for &th in &[0.1, 1.0, 2.5] {
            let t = f64::cos(th);
            let c = [0.3, -1.0, 0.25, 2.0];
            let want: f64 = c
                .iter()
                .enumerate()
                .map(|(k, ck)| ck * (k as f64 * th).cos())
                .sum();
            assert!((clenshaw(&c, t) - want).abs() < 1e-14);
            let (a, b) = clenshaw_pair(&c, t, &c, -t);
            assert!((a - want).abs() < 1e-14 && (b - clenshaw(&c, -t)).abs() < 1e-15);
            let many = clenshaw_many(&[[0.3, 1.0], [-1.0, 0.0], [0.25, 0.0], [2.0, 0.0]], t);
            assert!((many[0] - want).abs() < 1e-14 && (many[1] - 1.0).abs() < 1e-15);
        }
        for &x in &[-0.7, 0.2, 0.95] {
            let (mut p, mut d) = (vec![0.0; 4], vec![0.0; 4]);
            legendre(x, &mut p, Some(&mut d));
            let x2 = x * x;
            assert!((p[2] - (3.0 * x2 - 1.0) / 2.0).abs() < 1e-15);
            assert!((p[3] - (5.0 * x2 * x - 3.0 * x) / 2.0).abs() < 1e-15);
            assert!((d[3] - (15.0 * x2 - 3.0) / 2.0).abs() < 1e-14);
            assert_eq!(legendre_n(3, x), (p[3], p[2]));
        }
        assert_eq!(clenshaw(&[], 0.3), 0.0);
    }
}
