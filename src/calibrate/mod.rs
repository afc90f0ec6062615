//! Calibration: the sliding friction and launch radius that reproduce
//! measured trajectories (the paper's "Model parameter optimization",
//! eqs. 22 to 25 and Table 2).
//!
//! A calibration file lists, for each ejected occupant of a test (or of a
//! crash on video), where and how fast the vehicle was at ejection, the
//! occupant's launch height, time in the air, throw and slide. From these,
//! [`calibrate`] computes per occupant the equivalent maximum height
//! (eq. 22), the launch velocity (eqs. 23, 24), the landing velocity
//! (eqs. 14, 15), the sliding friction (eq. 25) and the launch radius whose
//! tangential speed ω r reproduces the launch velocity relative to the
//! vehicle (eqs. 11, 12), then summarises friction and radius over the
//! occupants not excluded, as the paper did for Table 1.
//!
//! The file follows the case-file rules ([`crate::case`]): every value with
//! its unit, unknown keys rejected, every mistake reported with its field
//! path, line and column. It is told apart from a case by its top-level
//! `calibration:` list in place of `occupants:` ([`is_calibration`]).
//!
//! Values wrong on their own (a non-positive time in air, a launch height
//! below zero, a zero throw) are field errors of [`parse`]. Combinations the
//! equations cannot satisfy (a declared launch direction the launch height
//! and time in air contradict, a slide eq. 25 has no positive root for, a
//! velocity no positive radius fits) are per-occupant [`Diagnostic`]s: that
//! occupant's affected values are left empty, never NaN, and the others are
//! still computed.
//!
//! Everything here is pure: text in, values and strings out; no I/O.

pub mod compare;
pub mod fit;
pub mod input;

pub use compare::*;
pub use fit::*;
pub use input::*;
pub use crate::occupant::inverse::*;

#[cfg(test)]
mod tests {
    use super::*;

    const G: f64 = PAPER_GRAVITY;

    #[test]
    fn eq_22_and_its_inverse_agree() {
        let (h, t) = (14.0 * FOOT, 1.62);
        let z = launch_height_for(h, t, G);
        assert!((equivalent_max_height(z, t, G) - h).abs() < 1e-12);
        // The flight's v_z squared is eq. 24's.
        let vz = launch_vertical_velocity_from_flight(z, t, G);
        let eq24 = launch_vertical_velocity(h, z, Launch::Up, G).unwrap();
        assert!((vz - eq24).abs() < 1e-9);
        // The trajectory lands after t.
        assert!((z + vz * t - G * t * t / 2.0).abs() < 1e-9);
    }

    #[test]
    fn eq_25_roots() {
        let (vx, vz, d) = (60.0 * FOOT, 30.0 * FOOT, 40.0 * FOOT);
        let mu = slide_friction(vx, vz, d, G).unwrap();
        // The printed form of eq. 25 gives the same root.
        let printed = (vx * vz + G * d - (G * d * (2.0 * vx * vz + G * d)).sqrt()) / (vz * vz);
        assert!((mu - printed).abs() < 1e-12);
        assert!(vx - mu * vz > 0.0);
        // Zero slide: the double root v_x/v_z.
        assert!((slide_friction(vx, vz, 0.0, G).unwrap() - 2.0).abs() < 1e-12);
        // Against the motion: no real root, or no positive one.
        assert!(matches!(
            slide_friction(vx, vz, -FOOT, G),
            Err(FrictionError::NoRealRoot { .. })
        ));
        assert_eq!(
            slide_friction(vx, vz, -200.0 * FOOT, G),
            Err(FrictionError::NotPositive)
        );
        // Backwards throw with a backwards slide is the mirror image.
        assert_eq!(slide_friction(-vx, vz, -d, G), Ok(mu));
        assert_eq!(
            slide_friction(0.0, vz, d, G),
            Err(FrictionError::NoHorizontalSpeed)
        );
    }

    #[test]
    fn radius_fit_is_exact_along_the_tangent() {
        let (omega, r, alpha): (f64, f64, f64) = (8.0, 1.2, 0.7);
        let (rvx, vz) = (omega * r * alpha.sin(), omega * r * alpha.cos());
        assert!((fit_launch_radius(rvx, vz, omega, alpha) - r).abs() < 1e-12);
        assert!((implied_release_angle(rvx, vz) - alpha).abs() < 1e-12);
        assert!(velocity_misfit(rvx, vz, alpha) < 1e-12);
        assert_eq!(reduce_angle(-1e-20), 0.0);
    }
}
