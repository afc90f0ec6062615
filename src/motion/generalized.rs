//! The paper's generalized vehicle dynamics model: constant deceleration and
//! a prescribed roll-rate function (eqs. 1 to 8), the first [`Motion`].
//!
//! All values are SI (m, s, rad). The model starts at roll initiation (t = 0,
//! x = 0, θ = 0) and ends at rest (t = t_roll, x = d_roll, θ = θ_roll).

use super::Motion;

/// Vehicle kinematics for one drag factor: the state of eqs. 1 to 7.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Generalized {
    /// Drag factor f_d (dimensionless); the deceleration is f_d·g.
    pub drag_factor: f64,
    /// Gravity g, m/s².
    pub gravity: f64,
    /// Roll distance d_roll, m.
    pub roll_distance: f64,
    /// Total roll angle θ_roll, rad.
    pub total_roll: f64,
    /// Speed at roll initiation v_init, m/s (eq. 1).
    pub initial_speed: f64,
    /// Duration of the roll t_roll, s (eq. 2).
    pub roll_duration: f64,
    /// Peak roll rate ω_max, rad/s (eq. 7).
    pub peak_roll_rate: f64,
}

impl Generalized {
    /// Builds the model from the reconstruction inputs. Inputs must be
    /// positive and finite (the case validation guarantees it).
    pub fn new(roll_distance: f64, total_roll: f64, drag_factor: f64, gravity: f64) -> Self {
        let deceleration = drag_factor * gravity;
        let initial_speed = initial_speed(deceleration, roll_distance);
        let roll_duration = roll_duration(initial_speed, deceleration);
        Generalized {
            drag_factor,
            gravity,
            roll_distance,
            total_roll,
            initial_speed,
            roll_duration,
            peak_roll_rate: peak_roll_rate(total_roll, roll_duration),
        }
    }

    /// Constant deceleration f_d·g, m/s².
    pub fn deceleration(&self) -> f64 {
        self.drag_factor * self.gravity
    }

    /// Eq. 3: CG speed v_cg = v_init − f_d g t.
    pub fn speed(&self, t: f64) -> f64 {
        self.initial_speed - self.deceleration() * t
    }

    /// Eq. 4: CG position x_cg = v_init t − f_d g t²/2.
    pub fn position(&self, t: f64) -> f64 {
        self.initial_speed * t - self.deceleration() * t * t / 2.0
    }

    /// Eq. 5: roll rate ω(t) = 4 ω_max (√(t/t_roll) − t/t_roll).
    pub fn roll_rate(&self, t: f64) -> f64 {
        let u = t / self.roll_duration;
        4.0 * self.peak_roll_rate * (u.sqrt() - u)
    }

    /// Eq. 6: roll angle θ(t) = 4 ω_max (2 t^{3/2} / (3 √t_roll) − t² / (2 t_roll)).
    pub fn roll_angle(&self, t: f64) -> f64 {
        let u = t / self.roll_duration;
        4.0 * self.peak_roll_rate * self.roll_duration * (2.0 * u * u.sqrt() / 3.0 - u * u / 2.0)
    }
}

/// Eq. 1, with the g the paper leaves implicit: v_init = √(2 f_d g d_roll).
pub fn initial_speed(deceleration: f64, roll_distance: f64) -> f64 {
    (2.0 * deceleration * roll_distance).sqrt()
}

/// Eq. 2: t_roll = v_init / (f_d g).
pub fn roll_duration(initial_speed: f64, deceleration: f64) -> f64 {
    initial_speed / deceleration
}

/// Eq. 7: ω_max = 3 θ_roll / (2 t_roll), which makes eq. 6 reach θ_roll at t_roll.
pub fn peak_roll_rate(total_roll: f64, roll_duration: f64) -> f64 {
    3.0 * total_roll / (2.0 * roll_duration)
}

/// Eq. 8: centripetal acceleration a_cent = ω² r needed to hold an occupant at radius r.
pub fn centripetal_acceleration(roll_rate: f64, radius: f64) -> f64 {
    roll_rate * roll_rate * radius
}

impl Motion for Generalized {
    fn duration(&self) -> f64 {
        self.roll_duration
    }
    fn position(&self, t: f64) -> f64 {
        Generalized::position(self, t)
    }
    fn speed(&self, t: f64) -> f64 {
        Generalized::speed(self, t)
    }
    fn roll_angle(&self, t: f64) -> f64 {
        Generalized::roll_angle(self, t)
    }
    fn roll_rate(&self, t: f64) -> f64 {
        Generalized::roll_rate(self, t)
    }
    fn peak_roll_rate(&self) -> f64 {
        self.peak_roll_rate
    }
    fn roll_distance(&self) -> f64 {
        self.roll_distance
    }
    fn total_roll(&self) -> f64 {
        self.total_roll
    }
    fn initial_speed(&self) -> f64 {
        self.initial_speed
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::{FOOT, PAPER_GRAVITY};
    use std::f64::consts::TAU;

    fn paper(drag: f64) -> Generalized {
        Generalized::new(106.0 * FOOT, 4.0 * TAU, drag, PAPER_GRAVITY)
    }

    #[test]
    fn ends_at_rest_after_the_roll_distance_and_all_rolls() {
        for drag in [0.3, 0.5] {
            let v = paper(drag);
            let t = v.roll_duration;
            assert!(v.speed(t).abs() < 1e-12);
            assert!((v.position(t) - v.roll_distance).abs() < 1e-12);
            assert!((v.roll_angle(t) - v.total_roll).abs() < 1e-12);
            assert!(v.roll_rate(t).abs() < 1e-12);
        }
    }

    #[test]
    fn peak_roll_rate_is_reached_at_a_quarter_of_the_roll() {
        // dω/dt = 0 where 1/(2√u) = 1, i.e. u = 1/4, and ω(1/4) = 4 ω_max (1/2 − 1/4) = ω_max.
        let v = paper(0.4);
        let t = v.roll_duration / 4.0;
        assert!((v.roll_rate(t) - v.peak_roll_rate).abs() < 1e-12);
    }

    #[test]
    fn initial_speed_matches_hand_calculation() {
        // f_d = 0.3: v_init = √(2 · 0.3 · 32.2 · 106) ft/s = 45.26 ft/s = 30.86 mph.
        let v = paper(0.3);
        let ftps = v.initial_speed / FOOT;
        assert!((ftps - (2.0f64 * 0.3 * 32.2 * 106.0).sqrt()).abs() < 1e-9);
    }

    #[test]
    fn roll_angle_integrates_roll_rate() {
        let v = paper(0.5);
        let n = 20_000;
        let dt = v.roll_duration / n as f64;
        let integral: f64 = (0..n)
            .map(|i| v.roll_rate((i as f64 + 0.5) * dt) * dt)
            .sum();
        assert!((integral - v.total_roll).abs() < 1e-4, "{integral}");
    }
}
