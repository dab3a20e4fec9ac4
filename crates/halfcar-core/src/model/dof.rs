//! Index of each coordinate in [`Coordinates`](super::Coordinates) (and in the first half of
//! [`State`](super::State)), spec §1, and the names the output files give them.

/// Rear in-wheel motor `y_MR`, m.
pub const REAR_MOTOR: usize = 0;
/// Front in-wheel motor `y_MF`, m.
pub const FRONT_MOTOR: usize = 1;
/// Rear unsprung mass `y_UR`, m.
pub const REAR_UNSPRUNG: usize = 2;
/// Front unsprung mass `y_UF`, m.
pub const FRONT_UNSPRUNG: usize = 3;
/// Driver and seat `y_S`, m.
pub const SEAT: usize = 4;
/// Body CG `y_B`, m.
pub const BODY: usize = 5;
/// Body pitch `θ` (positive raises the rear), rad.
pub const PITCH: usize = 6;
/// Offset of the velocities in [`super::State`].
pub const VELOCITY: usize = 7;
/// Column names of the coordinates, in order.
pub const NAMES: [&str; 7] = [
    "y_rear_motor_m",
    "y_front_motor_m",
    "y_rear_unsprung_m",
    "y_front_unsprung_m",
    "y_seat_m",
    "y_body_m",
    "theta_rad",
];
/// Column names of the velocities, in order.
pub const VELOCITY_NAMES: [&str; 7] = [
    "v_rear_motor_m_s",
    "v_front_motor_m_s",
    "v_rear_unsprung_m_s",
    "v_front_unsprung_m_s",
    "v_seat_m_s",
    "v_body_m_s",
    "pitch_rate_rad_s",
];
/// Column names of the accelerations, in order.
pub const ACCELERATION_NAMES: [&str; 7] = [
    "a_rear_motor_m_s2",
    "a_front_motor_m_s2",
    "a_rear_unsprung_m_s2",
    "a_front_unsprung_m_s2",
    "a_seat_m_s2",
    "a_body_m_s2",
    "pitch_acc_rad_s2",
];
