//! Environment: what the sea and air do at a time and place.
//!
//! Directions follow the project conventions: the current is given as the direction it flows
//! *toward*; wind and waves as the direction they come *from*; all clockwise from north.
//! Inside `shipdyn` the current is a velocity vector in the earth frame (north, east), the wind
//! a speed with its from-direction (the 10 m, one-minute mean; see [`wind_speed_at_10m`] and
//! [`one_minute_from_hourly`] for other references), the sea state a significant wave height
//! with its from-direction.
//!
//! An environment is a *field*: [`Environment::at`] may vary with time and position. [`Calm`]
//! and [`Uniform`] are the simple cases; [`Gridded`] interpolates a regular grid of snapshots
//! (bilinear in space, linear in time).

use crate::error::{Error, Result};

/// Conditions at one point and time.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Conditions {
    /// Current velocity toward north \[m/s\].
    pub current_north: f64,
    /// Current velocity toward east \[m/s\].
    pub current_east: f64,
    /// True wind speed at 10 m, one-minute mean \[m/s\].
    pub wind_speed: f64,
    /// Direction the wind comes from \[rad, clockwise from north\].
    pub wind_from: f64,
    /// Significant wave height H_1/3 \[m\].
    pub wave_height: f64,
    /// Direction the waves come from \[rad, clockwise from north\].
    pub wave_from: f64,
    /// Spatial gradient of the current \[\[∂c_N/∂x, ∂c_N/∂y\], \[∂c_E/∂x, ∂c_E/∂y\]\] \[1/s\]
    /// (zero for a uniform current; filled by the integrator from
    /// [`Environment::current_gradient`]).
    pub current_gradient: [[f64; 2]; 2],
}

impl Conditions {
    /// Conditions from boundary units: current \[kn\] toward \[deg\], wind \[kn\] from \[deg\], waves
    /// H_1/3 \[m\] from \[deg\].
    pub fn from_user_units(
        current_kn: f64,
        current_to_deg: f64,
        wind_kn: f64,
        wind_from_deg: f64,
        wave_hs_m: f64,
        wave_from_deg: f64,
    ) -> Result<Conditions> {
        for (name, v) in [
            ("current_kn", current_kn),
            ("current_to_deg", current_to_deg),
            ("wind_kn", wind_kn),
            ("wind_from_deg", wind_from_deg),
            ("wave_hs_m", wave_hs_m),
            ("wave_from_deg", wave_from_deg),
        ] {
            if !v.is_finite() {
                return Err(Error::invalid(name, v, "expected a finite number"));
            }
        }
        for (name, v) in [
            ("current_kn", current_kn),
            ("wind_kn", wind_kn),
            ("wave_hs_m", wave_hs_m),
        ] {
            if v < 0.0 {
                return Err(Error::invalid(
                    name,
                    v,
                    "expected a value >= 0 (give the direction separately)",
                ));
            }
        }
        let c = crate::units::kn_to_mps(current_kn);
        let to = current_to_deg.to_radians();
        Ok(Conditions {
            current_north: c * to.cos(),
            current_east: c * to.sin(),
            wind_speed: crate::units::kn_to_mps(wind_kn),
            wind_from: wind_from_deg.to_radians(),
            wave_height: wave_hs_m,
            wave_from: wave_from_deg.to_radians(),
            current_gradient: [[0.0; 2]; 2],
        })
    }

    /// True when there is no current, wind or waves.
    pub fn is_calm(&self) -> bool {
        self.current_north == 0.0
            && self.current_east == 0.0
            && self.wind_speed == 0.0
            && self.wave_height == 0.0
    }
}

/// Wind speed at the 10 m reference height from a speed `u_h` \[m/s\] measured at height `h`
/// \[m\] (seed 000 eq. 32, one-seventh power law): U_10 = u_h (10/h)^(1/7).
pub fn wind_speed_at_10m(u_h: f64, h: f64) -> f64 {
    u_h * (10.0 / h).powf(1.0 / 7.0)
}

/// One-minute mean wind speed from an hourly mean (seed 000 §2.4.2: gust factor 1.15).
pub fn one_minute_from_hourly(u_hourly: f64) -> f64 {
    1.15 * u_hourly
}

/// A field of conditions that may vary in space and time.
pub trait Environment {
    /// Conditions at time `t` \[s\] and position (`x` north, `y` east) \[m\].
    fn at(&self, t: f64, x: f64, y: f64) -> Conditions;

    /// Spatial gradient of the current at (t, x, y): \[\[∂c_N/∂x, ∂c_N/∂y\], \[∂c_E/∂x, ∂c_E/∂y\]\]
    /// \[1/s\], or `None` where the current is uniform (the default; no extra term is then
    /// evaluated in the equations of motion).
    fn current_gradient(&self, _t: f64, _x: f64, _y: f64) -> Option<[[f64; 2]; 2]> {
        None
    }
}

/// Still water, no wind, no waves.
#[derive(Debug, Clone, Copy, Default)]
pub struct Calm;

impl Environment for Calm {
    #[inline]
    fn at(&self, _t: f64, _x: f64, _y: f64) -> Conditions {
        Conditions::default()
    }
}

/// The same conditions everywhere and always.
#[derive(Debug, Clone, Copy, Default)]
pub struct Uniform(pub Conditions);

impl Uniform {
    /// A uniform current of `speed` \[m/s\] flowing toward `toward` \[rad, clockwise from north\].
    pub fn current(speed: f64, toward: f64) -> Self {
        Uniform(Conditions {
            current_north: speed * toward.cos(),
            current_east: speed * toward.sin(),
            ..Default::default()
        })
    }
}

impl Environment for Uniform {
    #[inline]
    fn at(&self, _t: f64, _x: f64, _y: f64) -> Conditions {
        self.0
    }
}

/// One axis of a regular grid: `count` nodes at `start`, `start + step`, … \[m\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridAxis {
    /// First node \[m\].
    pub start: f64,
    /// Node spacing \[m\] (> 0).
    pub step: f64,
    /// Number of nodes (≥ 2).
    pub count: usize,
}

impl GridAxis {
    /// `count` nodes from `start` every `step`.
    pub const fn new(start: f64, step: f64, count: usize) -> Self {
        GridAxis { start, step, count }
    }
}

/// Conditions on a regular grid (x north, y east, in the local metric frame) at one or more
/// times; bilinear interpolation in space, linear in time, clamped at the edges.
///
/// Directions are interpolated through their unit vectors (so 350° and 10° average to 0°).
#[derive(Debug, Clone)]
pub struct Gridded {
    x0: f64,
    dx: f64,
    nx: usize,
    y0: f64,
    dy: f64,
    ny: usize,
    times: Vec<f64>,
    /// Node values, index `(k * nx + i) * ny + j` for time k, x-node i, y-node j.
    nodes: Vec<Conditions>,
}

impl Gridded {
    /// Builds a grid over the axes `x` (north) and `y` (east); `nodes` has
    /// `times.len() * x.count * y.count` entries ordered time, x, y.
    pub fn new(
        x: GridAxis,
        y: GridAxis,
        times: Vec<f64>,
        nodes: Vec<Conditions>,
    ) -> Result<Gridded> {
        let GridAxis {
            start: x0,
            step: dx,
            count: nx,
        } = x;
        let GridAxis {
            start: y0,
            step: dy,
            count: ny,
        } = y;
        if !(dx > 0.0 && dy > 0.0 && dx.is_finite() && dy.is_finite()) || nx < 2 || ny < 2 {
            return Err(Error::invalid(
                "grid",
                format!("{nx}x{ny}, dx {dx}, dy {dy}"),
                "need >= 2x2 nodes and spacing > 0",
            ));
        }
        if times.is_empty()
            || times
                .windows(2)
                .any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
        {
            return Err(Error::invalid(
                "grid times",
                format!("{times:?}"),
                "need >= 1 strictly increasing time",
            ));
        }
        if nodes.len() != times.len() * nx * ny {
            return Err(Error::invalid(
                "grid nodes",
                nodes.len(),
                &format!("expected {} = times x nx x ny", times.len() * nx * ny),
            ));
        }
        Ok(Gridded {
            x0,
            dx,
            nx,
            y0,
            dy,
            ny,
            times,
            nodes,
        })
    }

    fn cell(&self, v: f64, v0: f64, d: f64, n: usize) -> (usize, f64) {
        let s = ((v - v0) / d).clamp(0.0, (n - 1) as f64);
        let i = (s.floor() as usize).min(n - 2);
        (i, s - i as f64)
    }

    fn spatial(&self, k: usize, x: f64, y: f64) -> [f64; 8] {
        let (i, fx) = self.cell(x, self.x0, self.dx, self.nx);
        let (j, fy) = self.cell(y, self.y0, self.dy, self.ny);
        let idx = |ii: usize, jj: usize| (k * self.nx + ii) * self.ny + jj;
        let w = [
            ((1.0 - fx) * (1.0 - fy), idx(i, j)),
            (fx * (1.0 - fy), idx(i + 1, j)),
            ((1.0 - fx) * fy, idx(i, j + 1)),
            (fx * fy, idx(i + 1, j + 1)),
        ];
        let mut acc = [0.0; 8];
        for (wt, n) in w {
            let c = &self.nodes[n];
            acc[0] += wt * c.current_north;
            acc[1] += wt * c.current_east;
            acc[2] += wt * c.wind_speed * c.wind_from.cos();
            acc[3] += wt * c.wind_speed * c.wind_from.sin();
            acc[4] += wt * c.wave_height;
            acc[5] += wt * c.wave_from.cos();
            acc[6] += wt * c.wave_from.sin();
            acc[7] += wt * c.wind_speed;
        }
        acc
    }
}

impl Environment for Gridded {
    fn at(&self, t: f64, x: f64, y: f64) -> Conditions {
        let (k, ft) = if self.times.len() == 1 || t <= self.times[0] {
            (0, 0.0)
        } else if t >= self.times[self.times.len() - 1] {
            (self.times.len() - 1, 0.0)
        } else {
            let k = self.times.partition_point(|&tk| tk <= t) - 1;
            (k, (t - self.times[k]) / (self.times[k + 1] - self.times[k]))
        };
        let mut a = self.spatial(k, x, y);
        if ft > 0.0 {
            let b = self.spatial(k + 1, x, y);
            for (ai, bi) in a.iter_mut().zip(b) {
                *ai += ft * (bi - *ai);
            }
        }
        Conditions {
            current_north: a[0],
            current_east: a[1],
            // Speed interpolated as a magnitude, direction through the vector.
            wind_speed: a[7],
            wind_from: a[3].atan2(a[2]),
            wave_height: a[4],
            wave_from: a[6].atan2(a[5]),
            current_gradient: [[0.0; 2]; 2],
        }
    }

    fn current_gradient(&self, t: f64, x: f64, y: f64) -> Option<[[f64; 2]; 2]> {
        let hx = 0.5 * self.dx;
        let hy = 0.5 * self.dy;
        let (xp, xm, yp, ym) = (
            self.at(t, x + hx, y),
            self.at(t, x - hx, y),
            self.at(t, x, y + hy),
            self.at(t, x, y - hy),
        );
        Some([
            [
                (xp.current_north - xm.current_north) / (2.0 * hx),
                (yp.current_north - ym.current_north) / (2.0 * hy),
            ],
            [
                (xp.current_east - xm.current_east) / (2.0 * hx),
                (yp.current_east - ym.current_east) / (2.0 * hy),
            ],
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn user_units_and_directions() {
        let c = Conditions::from_user_units(3.0, 180.0, 20.0, 225.0, 1.0, 225.0).unwrap();
        assert!((c.current_north + 3.0 * crate::units::MPS_PER_KNOT).abs() < 1e-12);
        assert!(c.current_east.abs() < 1e-12);
        assert!((c.wind_speed - 20.0 * crate::units::MPS_PER_KNOT).abs() < 1e-12);
        assert!(Conditions::from_user_units(-1.0, 0.0, 0.0, 0.0, 0.0, 0.0).is_err());
        assert!(Conditions::from_user_units(0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0).is_err());
    }

    #[test]
    fn wind_height_and_gust() {
        // (10/40)^(1/7) = 0.8203
        assert!((wind_speed_at_10m(10.0, 40.0) - 8.2034).abs() < 1e-3);
        assert!((wind_speed_at_10m(10.0, 10.0) - 10.0).abs() < 1e-12);
        assert!((one_minute_from_hourly(10.0) - 11.5).abs() < 1e-12);
    }

    #[test]
    fn gridded_interpolates_bilinearly_and_in_time() {
        // Current east = 0.001 * x at t=0 and twice that at t=100; wind from 350 and 10 deg.
        let mut nodes = Vec::new();
        for k in 0..2 {
            for i in 0..3 {
                for _j in 0..2 {
                    let x = i as f64 * 100.0;
                    nodes.push(Conditions {
                        current_east: 0.001 * x * (k + 1) as f64,
                        wind_speed: 5.0,
                        wind_from: if i == 0 {
                            350f64.to_radians()
                        } else {
                            10f64.to_radians()
                        },
                        ..Default::default()
                    });
                }
            }
        }
        let g = Gridded::new(
            GridAxis::new(0.0, 100.0, 3),
            GridAxis::new(0.0, 50.0, 2),
            vec![0.0, 100.0],
            nodes,
        )
        .unwrap();
        let c = g.at(0.0, 150.0, 20.0);
        assert!((c.current_east - 0.15).abs() < 1e-12);
        let c = g.at(50.0, 150.0, 20.0);
        assert!((c.current_east - 0.225).abs() < 1e-12);
        let c = g.at(0.0, 50.0, 0.0);
        assert!(c.wind_from.abs() < 1e-9, "{}", c.wind_from.to_degrees());
        let grad = g.current_gradient(0.0, 150.0, 20.0).unwrap();
        assert!((grad[1][0] - 0.001).abs() < 1e-12 && grad[0][0].abs() < 1e-15);
        assert!(Gridded::new(
            GridAxis::new(0.0, 1.0, 1),
            GridAxis::new(0.0, 1.0, 2),
            vec![0.0],
            vec![]
        )
        .is_err());
    }
}
