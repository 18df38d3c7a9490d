//! The guide friction of the plant (MODEL.md section 5.3): `F_c tanh(rho' / 1 mm/s)` on
//! every slider, six times per RK4 stage, with the inline [`crate::model::elementary::tanh`].

/// Slider speed at which the smooth sign reaches `tanh(1)` (m/s).
pub const SPEED_SCALE: f64 = 1e-3;

/// The friction force (N) opposing a slider moving at `speed` (m/s), for Coulomb level
/// `coulomb` (N).
///
/// ```
/// use robot_6pus_upu::model::friction::force;
/// assert_eq!(force(20.0, 0.0), 0.0);
/// assert_eq!(force(20.0, 1.0), 20.0); // saturated
/// assert!((force(20.0, -1e-3) + 20.0 * 1f64.tanh()).abs() < 1e-12);
/// ```
#[inline]
pub fn force(coulomb: f64, speed: f64) -> f64 {
    // 1 / SPEED_SCALE is 1000 exactly: a product instead of a division.
    coulomb * crate::model::elementary::tanh(speed * (1.0 / SPEED_SCALE))
}
