//! Mindlin and Deresiewicz (1953): two identical homogeneous spheres (shear modulus $\mu$,
//! Poisson ratio $\nu$) under a tangential load that cycles between $\pm Q^*$ at constant normal
//! load, in the units of [`crate::fretting`]: loads over $fP_z$, the relative displacement
//! $2\Delta$ of the two bodies over $fP_z/(\mu a)$, energies over $f^2P_z^2/(\mu a)$.
//!
//! with $K = 3(2-\nu)/8$ and $q = P_x/(fP_z)$ the loading curve is Cattaneo-Mindlin's
//! $s_l(q) = K[1 - (1-q)^{2/3}]$, unloading from $q^*$ follows
//! $s_u(q) = s_l(q^*) - 2s_l(\tfrac{q^*-q}{2})$, reloading $s_r(q) = -s_u(-q)$, and the loop
//! encloses (Johnson, *Contact Mechanics*, eq. 7.59, with the sign of the last term as the
//! loading curve gives it, `docs/fretting.md`)
//! $$ W = \frac{9(2-\nu)}{5}\Big[1 - (1-q^*)^{5/3} - \frac{5q^*}{6}\big(1 + (1-q^*)^{2/3}\big)\Big]
//!    = \frac{9(2-\nu)}{5}\sum_{k\ge3} c_k\,q^{*k},\qquad
//!    c_k = (-1)^{k+1}\Big[\binom{5/3}{k} - \frac56\binom{2/3}{k-1}\Big], $$
//! $c_3 = 5/162$: $W \approx \frac{(2-\nu)}{18}q^{*3}$ for small amplitudes, and
//! $W \to \frac{3(2-\nu)}{10}$ at gross sliding. The series is summed below $q^* = 1/2$, where
//! the bracket loses digits to cancellation (its terms are $O(q^*)$, their sum $O(q^{*3})$).

/// $K = 3(2-\nu)/8$: $s_l \to K$ at gross sliding.
fn scale(nu: f64) -> f64 {
    3.0 * (2.0 - nu) / 8.0
}

/// the loading curve $s_l(q) = K[1 - (1-q)^{2/3}]$, $q \in [0, 1]$ (odd in $q$ beyond).
pub fn loading(nu: f64, q: f64) -> f64 {
    let m = q.abs().min(1.0);
    // 1 - (1-m)^{2/3} without cancellation at small m
    let v = -((2.0 / 3.0) * (-m).ln_1p()).exp_m1();
    scale(nu) * v * q.signum()
}

/// the unloading branch from $q^*$ at load $q \in [-q^*, q^*]$.
pub fn unloading(nu: f64, amplitude: f64, q: f64) -> f64 {
    loading(nu, amplitude) - 2.0 * loading(nu, 0.5 * (amplitude - q))
}

/// the reloading branch from $-q^*$ at load $q \in [-q^*, q^*]$.
pub fn reloading(nu: f64, amplitude: f64, q: f64) -> f64 {
    -unloading(nu, amplitude, -q)
}

/// the energy dissipated per cycle between $\pm q^*$, $q^* \in [0, 1]$.
pub fn energy_per_cycle(nu: f64, amplitude: f64) -> f64 {
    let q = amplitude.clamp(0.0, 1.0);
    let bracket = if q < 0.5 {
        // sum_{k >= 3} c_k q^k with the binomial coefficients by their recurrences
        let (mut b53, mut b23) = (1.0, 1.0); // C(5/3, k), C(2/3, k - 1) at k = 1
        b53 *= 5.0 / 3.0;
        let mut sum = 0.0;
        let mut power = q;
        for k in 2..400 {
            let kf = k as f64;
            b53 *= (5.0 / 3.0 - kf + 1.0) / kf;
            b23 *= (2.0 / 3.0 - kf + 2.0) / (kf - 1.0);
            power *= q;
            if k < 3 {
                // c_2 = 0 exactly: the quadratic terms cancel
                continue;
            }
            let sign = if k % 2 == 0 { -1.0 } else { 1.0 };
            let term = sign * (b53 - 5.0 / 6.0 * b23) * power;
            sum += term;
            if k > 3 && term.abs() <= 1e-18 * sum.abs() {
                break;
            }
        }
        sum
    } else {
        let x = 1.0 - q;
        1.0 - x.powf(5.0 / 3.0) - 5.0 * q / 6.0 * (1.0 + x.powf(2.0 / 3.0))
    };
    9.0 * (2.0 - nu) / 5.0 * bracket
}

/// the tangent stiffness at reversal (and at the start of loading), $1/K'(0) = 4/(2-\nu)$:
/// Mindlin's no-slip stiffness $dP_x/d(2\Delta) = 4\mu a/(2-\nu)$ over $\mu a$.
pub fn reversal_stiffness(nu: f64) -> f64 {
    4.0 / (2.0 - nu)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// the series and the bracket agree to the bracket's own rounding (its terms are $O(q)$, its
    /// value $O(q^3)$: about $10^{-16}/q^2$), the series starts with $5q^3/162$, and the
    /// gross-sliding value is $3(2-\nu)/10$.
    #[test]
    fn series_bracket_and_limits() {
        let nu = 0.3;
        let bracket = |q: f64| {
            let x: f64 = 1.0 - q;
            9.0 * (2.0 - nu) / 5.0
                * (1.0 - x.powf(5.0 / 3.0) - 5.0 * q / 6.0 * (1.0 + x.powf(2.0 / 3.0)))
        };
        for q in [0.3, 0.45, 0.4999] {
            let d = (energy_per_cycle(nu, q) - bracket(q)).abs() / bracket(q);
            assert!(d < 1e-13 / (q * q), "q {q}: series vs bracket rel {d:.1e}");
        }
        let q = 1e-3;
        let lead = 9.0 * (2.0 - nu) / 5.0 * 5.0 / 162.0 * q * q * q;
        assert!((energy_per_cycle(nu, q) / lead - 1.0).abs() < 2e-3);
        assert!((energy_per_cycle(nu, 1.0) - 0.3 * (2.0 - nu)).abs() < 1e-15);
        // 1 - (1-q)^{2/3} = 2q/3 + q^2/9 + ..., without cancellation
        let q = 1e-9;
        assert!((loading(nu, q) / (scale(nu) * (2.0 * q / 3.0 + q * q / 9.0)) - 1.0).abs() < 1e-14);
        assert!((unloading(nu, 0.6, 0.6) - loading(nu, 0.6)).abs() < 1e-16);
        assert!((unloading(nu, 0.6, -0.6) + loading(nu, 0.6)).abs() < 1e-15);
    }
}
