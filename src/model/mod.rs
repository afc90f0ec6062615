//! The trajectory model of Funk's paper, as pure functions of SI values.
//!
//! [`vehicle`] is the generalized vehicle dynamics model (eqs. 1 to 8);
//! [`ejection`] the occupant ejection model (eqs. 9 to 21). Neither reads
//! files nor knows about cases, units or evidence.

pub mod ejection;
pub mod path;
pub mod vehicle;

pub use ejection::{Ejection, OccupantParams, eject};
pub use path::PlanPath;
pub use vehicle::VehicleDynamics;
