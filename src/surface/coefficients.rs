//! the paper's coefficients on grid sequences.
