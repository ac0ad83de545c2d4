//! discretisations of Fredholm equations of the second kind on $[0, 1]$,
//! $$ u(\sigma) + \int_0^1 k(\sigma, \tau)\, u(\tau)\, d\tau = f(\sigma). $$

pub mod adaptive;
pub(crate) mod chebyshev;
pub mod nystrom;
