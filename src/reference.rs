//! paper reference data
