//! clap value parsers: each names the allowed range, which clap prints with the option and
//! the value (`invalid value 'inf' for '--mu-ratio <MU_RATIO>': expected a finite number >= 0`).

fn number(text: &str) -> Option<f64> {
    text.trim().parse::<f64>().ok()
}

/// a finite number $\ge 0$.
pub fn non_negative(text: &str) -> Result<f64, String> {
    match number(text) {
        Some(v) if v.is_finite() && v >= 0.0 => Ok(v),
        _ => Err("expected a finite number >= 0".into()),
    }
}

/// a layer-over-substrate modulus ratio in $[0,$ [`crate::materials::MU_RATIO_MAX`]$]$.
pub fn mu_ratio(text: &str) -> Result<f64, String> {
    match number(text) {
        Some(v) => crate::materials::check_mu_ratio("--mu-ratio", v).map_err(|e| match e {
            crate::Error::InvalidInput { expected, .. } => format!("expected {expected}"),
            other => other.to_string(),
        }),
        None => Err(format!(
            "expected a number in [0, {:e}]",
            crate::materials::MU_RATIO_MAX
        )),
    }
}

/// a finite number $> 0$.
pub fn positive(text: &str) -> Result<f64, String> {
    match number(text) {
        Some(v) if v.is_finite() && v > 0.0 => Ok(v),
        _ => Err("expected a finite number > 0".into()),
    }
}

/// a Poisson ratio.
pub fn poisson(text: &str) -> Result<f64, String> {
    match number(text) {
        Some(v) if v.is_finite() && v > -1.0 && v < 0.5 => Ok(v),
        _ => Err(format!("expected {}", crate::materials::NU_RANGE)),
    }
}

/// the valid range of `--tolerance`.
pub const TOLERANCE: (f64, f64) = (1e-13, 1e-2);

/// a target accuracy in [`TOLERANCE`].
pub fn tolerance(text: &str) -> Result<f64, String> {
    let (lo, hi) = TOLERANCE;
    match number(text) {
        Some(v) if (lo..=hi).contains(&v) => Ok(v),
        _ => Err(format!("expected a number in [{lo:e}, {hi:e}]")),
    }
}

/// a number strictly between 0 and 1.
pub fn unit_open(text: &str) -> Result<f64, String> {
    match number(text) {
        Some(v) if v > 0.0 && v < 1.0 => Ok(v),
        _ => Err("expected a number strictly between 0 and 1".into()),
    }
}

/// a load ratio $P_x/(fP_z)$ strictly between 0 and 1.
pub fn load_ratio(text: &str) -> Result<f64, String> {
    match number(text) {
        Some(v) if v > 0.0 && v < 1.0 => Ok(v),
        _ => Err("expected P_x/(f P_z) strictly between 0 and 1 (0: no tangential load, 1: gross sliding)".into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parsers_accept_their_range_and_name_it_otherwise() {
        assert_eq!(non_negative(" 2 "), Ok(2.0));
        for bad in ["-1", "inf", "NaN", "x", ""] {
            assert!(non_negative(bad).unwrap_err().contains(">= 0"), "{bad}");
        }
        assert!(poisson("0.5").unwrap_err().contains("(-1, 0.5)"));
        assert_eq!(poisson("-0.99"), Ok(-0.99));
        assert!(tolerance("1e-14").is_err() && tolerance("1e-2").is_ok());
        assert!(unit_open("1").is_err() && unit_open("0.5").is_ok());
        for bad in ["0", "1", "-0.2", "1.5", "nan", "inf"] {
            assert!(
                load_ratio(bad)
                    .unwrap_err()
                    .contains("strictly between 0 and 1"),
                "{bad}"
            );
        }
        assert_eq!(load_ratio("0.25"), Ok(0.25));
        assert!(positive("0").is_err() && positive("1e-300").is_ok());
    }
}
