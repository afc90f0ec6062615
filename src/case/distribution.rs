//! How a model parameter is distributed for the uncertainty analysis
//! ([`crate::uncertainty`]): its [`Shape`], and the quantile function and
//! CDF that draws and tests use.
//!
//! A parameter's corners, the paper's bracketing ends, stay its bracket's
//! `low` and `high`: for `[low, high]` and `{uniform: [low, high]}` the
//! ends of the range, for `{triangular: [low, mode, high]}` the ends of its
//! support, and for `{normal: [mean, sd]}` its 2.5 % and 97.5 % quantiles,
//! mean ∓ 1.959964 sd (the normal has no ends; these bracket 95 % of it).

use libm::erfc;
use statrs::function::erf::erfc_inv;

use super::Bracket;

/// The z of the normal's 97.5 % quantile, Φ⁻¹(0.975): its corners are mean ± z·sd.
pub const NORMAL_CORNER_Z: f64 = 1.959_963_984_540_054;
/// How many standard deviations of a normal parameter must lie inside its
/// plausible range: it is truncated there, and beyond 5 sd lies at most
/// 5.7e-7 of its mass, so the truncation changes nothing a report shows.
pub const NORMAL_INSIDE_SD: f64 = 5.0;

/// The distribution of a parameter over (or about) its bracket.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// Uniform over [low, high]; a single value is that value.
    Uniform,
    /// Normal with this mean and standard deviation, truncated to
    /// [lower, upper] (the parameter's plausible range).
    Normal {
        mean: f64,
        sd: f64,
        lower: f64,
        upper: f64,
    },
    /// Triangular over [low, high] with this mode.
    Triangular { mode: f64 },
}

/// The standard normal CDF Φ(z), through libm's `erfc` (musl's, accurate
/// to an ulp or two; statrs's is off by up to 1e-11 near z = 1).
pub fn normal_cdf(z: f64) -> f64 {
    0.5 * erfc(-z / std::f64::consts::SQRT_2)
}

/// The standard normal quantile Φ⁻¹(p), for p in (0, 1).
pub fn normal_quantile(p: f64) -> f64 {
    -std::f64::consts::SQRT_2 * erfc_inv(2.0 * p)
}

impl Bracket {
    /// The parameter's value at probability `u` ∈ (0, 1): the quantile
    /// function of its distribution, so that a uniform `u` gives a draw.
    pub fn quantile(&self, u: f64) -> f64 {
        let (low, high) = (self.low, self.high);
        match self.shape {
            Shape::Uniform => low + u * (high - low),
            Shape::Normal {
                mean,
                sd,
                lower,
                upper,
            } => {
                let (a, b) = (
                    normal_cdf((lower - mean) / sd),
                    normal_cdf((upper - mean) / sd),
                );
                // Inside the truncation by construction; the clamp only
                // guards the last ulp of the quantile's arithmetic.
                (mean + sd * normal_quantile(a + u * (b - a))).clamp(lower, upper)
            }
            Shape::Triangular { mode } => {
                let split = (mode - low) / (high - low);
                if u < split {
                    low + (u * (high - low) * (mode - low)).sqrt()
                } else {
                    high - ((1.0 - u) * (high - low) * (high - mode)).sqrt()
                }
            }
        }
    }

    /// The probability that the parameter is at most `x` (the CDF).
    pub fn cdf(&self, x: f64) -> f64 {
        let (low, high) = (self.low, self.high);
        match self.shape {
            Shape::Uniform if low == high => f64::from(x >= low),
            Shape::Uniform => ((x - low) / (high - low)).clamp(0.0, 1.0),
            Shape::Normal {
                mean,
                sd,
                lower,
                upper,
            } => {
                let at = |v: f64| normal_cdf((v - mean) / sd);
                ((at(x.clamp(lower, upper)) - at(lower)) / (at(upper) - at(lower))).clamp(0.0, 1.0)
            }
            Shape::Triangular { mode } => {
                if x <= low {
                    0.0
                } else if x <= mode {
                    (x - low).powi(2) / ((high - low) * (mode - low))
                } else if x < high {
                    1.0 - (high - x).powi(2) / ((high - low) * (high - mode))
                } else {
                    1.0
                }
            }
        }
    }

    /// The middle of the corners, (low + high)/2: where the tornado chart
    /// holds the other parameters.
    pub fn middle(&self) -> f64 {
        0.5 * (self.low + self.high)
    }

    /// The distribution as the case file writes it, for reports: `uniform`,
    /// `normal`, `triangular`, or `fixed` for a single value.
    pub fn shape_name(&self) -> &'static str {
        match self.shape {
            Shape::Uniform if !self.is_range() => "fixed",
            Shape::Uniform => "uniform",
            Shape::Normal { .. } => "normal",
            Shape::Triangular { .. } => "triangular",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bracket(low: f64, high: f64, shape: Shape) -> Bracket {
        Bracket { low, high, shape }
    }

    #[test]
    fn quantiles_invert_the_cdf() {
        let shapes = [
            bracket(0.3, 0.5, Shape::Uniform),
            bracket(0.2, 0.8, Shape::Triangular { mode: 0.35 }),
            bracket(
                0.4 - NORMAL_CORNER_Z * 0.05,
                0.4 + NORMAL_CORNER_Z * 0.05,
                Shape::Normal {
                    mean: 0.4,
                    sd: 0.05,
                    lower: 0.01,
                    upper: 5.0,
                },
            ),
        ];
        for b in shapes {
            for i in 1..100 {
                let u = f64::from(i) / 100.0;
                let x = b.quantile(u);
                assert!((b.cdf(x) - u).abs() < 1e-12, "{b:?} at {u}");
            }
        }
    }

    #[test]
    fn normal_quantiles_match_tabulated_values() {
        // Φ⁻¹(0.975) = 1.959963984540054 (Abramowitz & Stegun, table 26.5).
        assert!((normal_quantile(0.975) - NORMAL_CORNER_Z).abs() < 1e-14);
        assert!((normal_cdf(1.0) - 0.841_344_746_068_542_9).abs() < 1e-15);
        assert_eq!(normal_quantile(0.5), 0.0);
    }

    #[test]
    fn triangular_hand_values() {
        // Over [0, 1] with mode 0.5 the median is the mode, and F(0.25) = 1/8.
        let b = bracket(0.0, 1.0, Shape::Triangular { mode: 0.5 });
        assert!((b.quantile(0.5) - 0.5).abs() < 1e-15);
        assert!((b.cdf(0.25) - 0.125).abs() < 1e-15);
    }
}
