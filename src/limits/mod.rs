//! closed-form limits that the layered solutions are tested against, and that a scene uses when
//! the pair is homogeneous.

pub mod cattaneo_mindlin;
pub mod hertz;
pub mod mindlin_deresiewicz;
pub mod thin_layer;
