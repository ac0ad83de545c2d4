//! an owned, typed cache of kernel transforms, in the manner of RustFFT's planner: whoever
//! solves many cases of one pair (a table, a figure sweep, a thread of a design sweep) owns
//! one and passes it along; nothing is shared behind the caller's back.
//!
//! $F$ depends on the pair and the response function only, not on $a/H$, which just sets the
//! range $2a/H$ that is needed: a table of one pair builds the transform once (for its largest
//! $a/H$, or again when a row needs a wider range) and every other row reuses it.

use std::collections::HashMap;
use std::sync::{Arc, Mutex};

use super::{far::WideTransform, BetaRule, CosineTransform};
use crate::kernels::PairCompliance;

pub use crate::kernels::Response;

/// what a transform is of: the response, the pair (bit for bit) and the $\beta$ rule.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
struct Key {
    response: Response,
    pair: Vec<u64>,
    rule: (usize, u64),
}

/// the transforms built so far, one per (response, pair, $\beta$ rule), each covering the
/// widest range asked for. Thread-safe: a cache can be shared by reference between threads.
#[derive(Debug, Default)]
pub struct TransformCache {
    entries: Mutex<HashMap<Key, Arc<CosineTransform>>>,
    wide: Mutex<HashMap<Key, Arc<WideTransform>>>,
}

impl TransformCache {
    /// an empty cache.
    pub fn new() -> Self {
        Self::default()
    }

    /// the transform of `response` of `pair` covering $[0, x_{\max}]$, built for
    /// [`build_range`]`(x_max)` when none in the cache does; `None` when the kernel vanishes
    /// (no coated body) or $x_{\max} = 0$.
    pub fn transform(
        &self,
        pair: &PairCompliance,
        response: Response,
        rule: BetaRule,
        x_max: f64,
    ) -> Option<Arc<CosineTransform>> {
        if pair.is_homogeneous() || x_max.is_nan() || x_max <= 0.0 {
            return None;
        }
        let key = Key {
            response,
            pair: pair.key(),
            rule: (rule.gauss_points, rule.panel_phase.to_bits()),
        };
        if let Some(t) = self.lock().get(&key).filter(|t| t.x_max() >= x_max) {
            return Some(t.clone());
        }
        let p = pair.clone();
        let t = Arc::new(CosineTransform::with_rule(
            move |beta| p.response(response, beta),
            build_range(x_max),
            rule,
        ));
        self.lock().insert(key, t.clone());
        Some(t)
    }

    /// the wide-range transform ([`WideTransform`]: table to $X_0$, rotated contour beyond)
    /// of `response` of `pair` covering $[0, x_{\max}]$, for the fast thin-coating solvers;
    /// built for [`build_range`]`(x_max)` when none covers it. Fails when the contour check
    /// fails (see [`WideTransform::new`]).
    pub fn wide(
        &self,
        pair: &PairCompliance,
        response: Response,
        rule: BetaRule,
        x_max: f64,
    ) -> crate::Result<Arc<WideTransform>> {
        let key = Key {
            response,
            pair: pair.key(),
            rule: (rule.gauss_points, rule.panel_phase.to_bits()),
        };
        let lock = || self.wide.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(t) = lock().get(&key).filter(|t| t.x_max() >= x_max) {
            return Ok(t.clone());
        }
        let kernel = crate::kernels::complex::PairKernel::new(pair, response);
        let t = Arc::new(WideTransform::with_rule(&kernel, build_range(x_max), rule)?);
        lock().insert(key, t.clone());
        Ok(t)
    }

    /// how many transforms are held.
    pub fn len(&self) -> usize {
        self.lock().len()
    }

    /// true when empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, HashMap<Key, Arc<CosineTransform>>> {
        // a panic while holding the lock leaves a map that is still consistent (entries are
        // inserted whole), so a poisoned lock is taken over
        self.entries.lock().unwrap_or_else(|e| e.into_inner())
    }
}

/// the range a transform is built for when $[0, x_{\max}]$ is asked: $x_{\max}$ rounded up
/// to a multiple of $q = 2^{\lfloor\log_2 x_{\max}\rfloor - 2}$, so a sweep of growing
/// $a/H$ rebuilds $O(\log)$ times (each rebuild grows the range by an eighth at least)
/// instead of at every row, while a single solve pays for at most a quarter more
/// (10 stays 10, 11 becomes 12). Sweeps that know their largest $a/H$ solve it first.
pub fn build_range(x_max: f64) -> f64 {
    if x_max.is_nan() || x_max <= 0.0 {
        return x_max;
    }
    let q = x_max.log2().floor().exp2() / 4.0;
    (x_max / q).ceil() * q
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::materials::CoatedHalfSpace;

    #[test]
    fn build_ranges_cover_the_request_with_bounded_overshoot() {
        assert_eq!(build_range(0.4), 0.4375);
        assert_eq!(build_range(10.0), 10.0);
        assert_eq!(build_range(11.0), 12.0);
        assert_eq!(build_range(40.0), 40.0);
        let mut x = 0.01;
        while x < 1e3 {
            let b = build_range(x);
            assert!(b >= x && b <= 1.25 * x, "{x} -> {b}");
            x *= 1.1;
        }
    }

    /// one entry per (response, pair, rule); a wider request replaces it; the homogeneous
    /// pair has no transform.
    #[test]
    fn entries_are_keyed_by_what_they_are_of() {
        let cache = TransformCache::new();
        let a = PairCompliance::identical(&CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap());
        let b = PairCompliance::identical(&CoatedHalfSpace::new(0.5, 0.3, 0.28).unwrap());
        let rule = BetaRule::default();
        let t1 = cache.transform(&a, Response::Normal, rule, 4.0).unwrap();
        let t2 = cache.transform(&a, Response::Normal, rule, 3.0).unwrap();
        assert!(Arc::ptr_eq(&t1, &t2));
        cache.transform(&a, Response::Longitudinal, rule, 3.0);
        cache.transform(&b, Response::Normal, rule, 3.0);
        cache.transform(&a, Response::Normal, BetaRule::refined(), 3.0);
        assert_eq!(cache.len(), 4);
        let wide = cache.transform(&a, Response::Normal, rule, 9.0).unwrap();
        assert!(wide.x_max() >= 9.0 && !Arc::ptr_eq(&t1, &wide));
        assert_eq!(cache.len(), 4);
        let h = PairCompliance::identical(&CoatedHalfSpace::homogeneous(0.3).unwrap());
        assert!(cache.transform(&h, Response::Normal, rule, 3.0).is_none());
    }
}
