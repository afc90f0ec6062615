//! The ground's elevation along the path: z_g(x), linear between the
//! case's points and constant beyond the first and last (flat at z = 0 when
//! the case gives none), and what a flight and a slide do on it.
//!
//! The paper assumes "the rollover event occurred on a flat surface"; its
//! conclusion names the extension this module serves. Pure geometry in SI
//! (m): the occupant model ([`crate::occupant`]) uses it for the launch
//! height and vertical velocity, the landing and the slide.

use crate::math;

/// The ground profile: points (x, z), x strictly increasing.
#[derive(Debug, Clone, PartialEq)]
pub struct Terrain {
    xs: Vec<f64>,
    zs: Vec<f64>,
}

/// Where a slide along the ground ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlideEnd {
    /// Horizontal rest position, m.
    pub rest_x: f64,
    /// How many pieces of the ground (segments, or an extension beyond an
    /// end point) the slide touched.
    pub pieces: usize,
    /// True when the occupant gained speed on some piece (a slope steeper
    /// than friction in the direction of travel).
    pub sped_up: bool,
    /// True when it came to rest beyond the first or last terrain point.
    pub beyond: bool,
}

impl Terrain {
    /// Flat ground at z = 0, the paper's.
    pub fn flat() -> Terrain {
        Terrain {
            xs: Vec::new(),
            zs: Vec::new(),
        }
    }

    /// A terrain through `points`, or `None` unless there is at least one,
    /// every value is finite and x increases strictly.
    pub fn new(points: &[(f64, f64)]) -> Option<Terrain> {
        let finite = points.iter().all(|(x, z)| x.is_finite() && z.is_finite());
        let increasing = points.windows(2).all(|w| w[1].0 > w[0].0);
        (!points.is_empty() && finite && increasing).then(|| Terrain {
            xs: points.iter().map(|p| p.0).collect(),
            zs: points.iter().map(|p| p.1).collect(),
        })
    }

    /// True when the ground has one height everywhere (no points, or all at
    /// the same z): the paper's flat ground, shifted.
    pub fn is_flat(&self) -> bool {
        self.zs.windows(2).all(|w| w[0] == w[1])
    }

    /// The points (x, z), m.
    pub fn points(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.xs.iter().copied().zip(self.zs.iter().copied())
    }

    /// The x of every point, m.
    pub fn vertices(&self) -> &[f64] {
        &self.xs
    }

    /// The piece holding x: 0 before the first point, k in (x_{k−1}, x_k]
    /// … n from the last point on; at a vertex, the piece ahead (towards +x).
    fn piece_ahead(&self, x: f64) -> usize {
        self.xs.partition_point(|&v| v <= x)
    }

    /// The line of piece k: (a point on it, its slope).
    fn line(&self, k: usize) -> (f64, f64, f64) {
        let n = self.xs.len();
        if n == 0 {
            return (0.0, 0.0, 0.0);
        }
        if k == 0 {
            return (self.xs[0], self.zs[0], 0.0);
        }
        if k >= n {
            return (self.xs[n - 1], self.zs[n - 1], 0.0);
        }
        let slope = (self.zs[k] - self.zs[k - 1]) / (self.xs[k] - self.xs[k - 1]);
        (self.xs[k - 1], self.zs[k - 1], slope)
    }

    /// The x interval of piece k (infinite for the extensions).
    fn span(&self, k: usize) -> (f64, f64) {
        let n = self.xs.len();
        if n == 0 {
            return (f64::NEG_INFINITY, f64::INFINITY);
        }
        let lo = if k == 0 {
            f64::NEG_INFINITY
        } else {
            self.xs[k - 1]
        };
        let hi = if k >= n { f64::INFINITY } else { self.xs[k] };
        (lo, hi)
    }

    /// Ground elevation z_g(x), m.
    pub fn height(&self, x: f64) -> f64 {
        let (x0, z0, slope) = self.line(self.piece_ahead(x));
        if slope == 0.0 {
            z0
        } else {
            z0 + slope * (x - x0)
        }
    }

    /// The ground under x in the frame of an ejection's heights: 0 for a
    /// flat terrain (whose ejections are the paper's, heights above the
    /// ground), z_g(x) otherwise (heights are elevations).
    pub fn flight_ground(&self, x: f64) -> f64 {
        if self.is_flat() { 0.0 } else { self.height(x) }
    }

    /// Ground slope z_g'(x) of the piece ahead (towards +x) at x.
    pub fn slope_ahead(&self, x: f64) -> f64 {
        self.line(self.piece_ahead(x)).2
    }

    /// The slope under a point the occupant moves over with horizontal
    /// velocity `vx`: at a vertex, that of the piece it moves onto.
    pub fn slope_towards(&self, x: f64, vx: f64) -> f64 {
        if vx < 0.0 && self.xs.binary_search_by(|v| v.total_cmp(&x)).is_ok() {
            let k = self.piece_ahead(x);
            return self.line(k.saturating_sub(1)).2;
        }
        self.slope_ahead(x)
    }

    /// The first τ > 0 at which the flight x = x0 + vx τ, z = z0 + vz τ −
    /// g τ²/2 meets the ground, for a launch above it (z0 > z_g(x0)): the
    /// smallest positive root over every piece of the quadratic
    /// −g τ²/2 + (vz − s vx) τ + (z0 − line(x0)) = 0 whose x lies on that
    /// piece (a touch counts).
    pub fn landing_time(&self, x0: f64, z0: f64, vx: f64, vz: f64, gravity: f64) -> f64 {
        let mut best = f64::INFINITY;
        for k in 0..=self.xs.len() {
            let (xa, za, slope) = self.line(k);
            let (lo, hi) = self.span(k);
            let a = -0.5 * gravity;
            let b = vz - slope * vx;
            let c = z0 - (za + slope * (x0 - xa));
            let disc = b * b - 4.0 * a * c;
            if disc < 0.0 {
                continue;
            }
            // Stable roots of a quadratic: q = −(b + sign(b)√disc)/2.
            let sign = if b >= 0.0 { 1.0 } else { -1.0 };
            let q = -0.5 * (b + sign * disc.sqrt());
            for tau in [q / a, if q == 0.0 { f64::NAN } else { c / q }] {
                if tau > 0.0 && tau < best {
                    let x = x0 + vx * tau;
                    // A landing on a vertex may round to just outside both
                    // pieces that meet there: allow a nanometre per metre.
                    let slack = 1e-9 * x.abs().max(1.0);
                    if x >= lo - slack && x <= hi + slack {
                        best = tau;
                    }
                }
            }
        }
        best
    }

    /// Slides from `x0` in the direction `sign` (±1) at `speed` (m/s) with
    /// friction `mu` under gravity `g`, piece by piece: on a piece of slope
    /// angle β in the direction of travel (positive uphill) the deceleration
    /// along the ground is g (μ cos β + sin β); the kinetic energy per unit
    /// mass E = v²/2 falls by that times the distance along the ground, the
    /// speed carries over where the slope changes, and the occupant stops
    /// where E is used up.
    pub fn slide(&self, x0: f64, sign: f64, speed: f64, mu: f64, gravity: f64) -> SlideEnd {
        let mut energy = 0.5 * speed * speed;
        let mut x = x0;
        let mut pieces = 0;
        let mut sped_up = false;
        let n = self.xs.len();
        // The piece the slide starts on, in the direction of travel.
        let mut k = if sign < 0.0 && self.xs.binary_search_by(|v| v.total_cmp(&x0)).is_ok() {
            self.piece_ahead(x0).saturating_sub(1)
        } else {
            self.piece_ahead(x0)
        };
        loop {
            pieces += 1;
            let (_, _, slope) = self.line(k);
            let beta = math::atan(sign * slope);
            let (lo, hi) = self.span(k);
            let end = if sign > 0.0 { hi } else { lo };
            let horizontal = (end - x).abs();
            let decel = gravity * (mu * math::cos(beta) + math::sin(beta));
            if energy <= 0.0 {
                break;
            }
            if decel > 0.0 {
                let along = energy / decel;
                let reach = along * math::cos(beta);
                if reach <= horizontal {
                    x += sign * reach;
                    break;
                }
            } else {
                sped_up = true;
            }
            if !horizontal.is_finite() {
                // An extension is flat and μ > 0: it always stops there.
                break;
            }
            energy -= decel * horizontal / math::cos(beta);
            x = end;
            if sign > 0.0 {
                k += 1;
            } else if k == 0 {
                break;
            } else {
                k -= 1;
            }
            if k > n {
                break;
            }
        }
        let beyond = n > 0 && (x < self.xs[0] || x > self.xs[n - 1]);
        SlideEnd {
            rest_x: x,
            pieces,
            sped_up,
            beyond,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: f64 = 9.81;

    fn embankment() -> Terrain {
        Terrain::new(&[(0.0, 0.0), (20.0, -5.0), (60.0, -5.0)]).unwrap()
    }

    #[test]
    fn height_and_slope_are_linear_between_points_and_constant_beyond() {
        let t = embankment();
        assert_eq!(t.height(-10.0), 0.0);
        assert_eq!(t.height(10.0), -2.5);
        assert_eq!(t.height(100.0), -5.0);
        assert_eq!(t.slope_ahead(0.0), -0.25);
        assert_eq!(t.slope_ahead(20.0), 0.0, "the piece ahead at a vertex");
        assert_eq!(
            t.slope_towards(20.0, -1.0),
            -0.25,
            "the piece behind when moving back"
        );
        assert_eq!(t.slope_ahead(-1.0), 0.0);
        assert!(Terrain::new(&[(0.0, 0.0), (0.0, 1.0)]).is_none());
        assert!(Terrain::new(&[]).is_none());
        assert!(Terrain::new(&[(0.0, 3.0), (5.0, 3.0)]).unwrap().is_flat());
        assert!(!t.is_flat());
    }

    #[test]
    fn a_flight_lands_where_the_parabola_meets_the_ground() {
        // Flat ground: τ = (vz + √(vz² + 2 g z0)) / g.
        let flat = Terrain::flat();
        let (z0, vz) = (1.2, 3.0);
        let tau = flat.landing_time(0.0, z0, 5.0, vz, G);
        assert!((tau - (vz + (vz * vz + 2.0 * G * z0).sqrt()) / G).abs() < 1e-12);
        // Down the embankment it flies longer; the landing is on the ground.
        let t = embankment();
        let down = t.landing_time(0.0, z0, 5.0, vz, G);
        assert!(down > tau);
        let x = 5.0 * down;
        let z = z0 + vz * down - 0.5 * G * down * down;
        assert!((z - t.height(x)).abs() < 1e-9, "{z} vs {}", t.height(x));
    }

    #[test]
    fn a_slide_crosses_pieces_and_speeds_up_down_a_steep_slope() {
        // 10 m/s on flat ground with μ = 0.5: v²/(2 μ g) = 10.19 m.
        let flat = Terrain::flat();
        let end = flat.slide(0.0, 1.0, 10.0, 0.5, G);
        assert!((end.rest_x - 100.0 / (2.0 * 0.5 * G)).abs() < 1e-12);
        // Down a 1:1 slope (45 deg, steeper than μ = 0.5) it gains speed,
        // then stops on the flat: E at the foot = 50 + g (1 − 0.5) · 5 m.
        let steep = Terrain::new(&[(0.0, 5.0), (5.0, 0.0)]).unwrap();
        let end = steep.slide(0.0, 1.0, 10.0, 0.5, G);
        assert!(end.sped_up && end.beyond && end.pieces == 2);
        let energy = 50.0 - G * (0.5 * 0.5f64.sqrt() - 0.5f64.sqrt()) * 5.0 * 2f64.sqrt();
        let expected = 5.0 + energy / (0.5 * G);
        assert!(
            (end.rest_x - expected).abs() < 1e-9,
            "{} vs {expected}",
            end.rest_x
        );
    }
}
