//! composite Gauss-Legendre rules over a list of panels.

use super::gauss_legendre;

/// a quadrature rule: $\int f \approx \sum_k w_k f(x_k)$.
#[derive(Debug, Clone, Default)]
pub struct Rule {
    /// nodes.
    pub nodes: Vec<f64>,
    /// weights.
    pub weights: Vec<f64>,
}

impl Rule {
    /// applies the rule to `f`.
    pub fn integrate(&self, mut f: impl FnMut(f64) -> f64) -> f64 {
        self.nodes
            .iter()
            .zip(&self.weights)
            .map(|(&x, &w)| w * f(x))
            .sum()
    }

    /// number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// true when the rule has no nodes.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }
}

/// an `n`-point Gauss-Legendre rule on each panel `[breaks[i], breaks[i + 1]]`.
pub fn composite_rule(breaks: &[f64], n: usize) -> Rule {
    let (x, w) = gauss_legendre(n);
    let mut rule = Rule::default();
    for p in breaks.windows(2) {
        let h = 0.5 * (p[1] - p[0]);
        let c = 0.5 * (p[1] + p[0]);
        for (xi, wi) in x.iter().zip(&w) {
            rule.nodes.push(c + h * xi);
            rule.weights.push(h * wi);
        }
    }
    rule
}
