//! The driver: target selection and geometry (5.3), the Fuzzy Pilot and the fuzzy speed and
//! yaw-rate controller (ch. 7), adapting the general fuzzy engine to the vehicle.
pub mod fuzzy_pilot;
pub mod targets;
pub use fuzzy_pilot::{Controls, Feedback, FuzzyPilot};
