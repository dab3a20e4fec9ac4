//! The dotted keys the study itself looks for among the swept ones.

/// The battery position, whose sweep makes an optimum.
pub const POSITION_KEY: &str = "vehicle.battery.position_m";
/// The speed, whose sweep makes a mean over speeds.
pub const SPEED_KEY: &str = "speed_kmh";
/// The seat-offset mode.
pub const SEAT_OFFSET_KEY: &str = "model.seat_offset";
/// The integration method.
pub const METHOD_KEY: &str = "solver.method";
