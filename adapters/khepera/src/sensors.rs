//! The eight infrared sensors: proximity by rays against the walls and the other robots,
//! ambient light by the KSim law with a wall-occlusion ray.

use super::world::World;
use parry2d::math::{Isometry, Point, Real, Vector};
use parry2d::query::{Ray, RayCast};
use parry2d::shape::{Ball, Segment};
use rand::RngExt;

/// Proximity readings below this are noise (KSim replaces them by uniform 0..6): nothing is
/// within range of any ray.
pub const NOISE_FLOOR: f64 = 7.0;

/// A proximity reading on a log scale, 0 to 1, noise below the floor counted as nothing.
/// Reflected IR falls off about exponentially with distance, so on this scale a body's
/// distance is nearly linear in the reading.
pub fn log_proximity(p: f64) -> f64 {
    let p = if p < NOISE_FLOOR { 0.0 } else { p };
    (1.0 + p).ln() / 1024f64.ln()
}

/// One reading of all eight sensors: proximity 0..=1023 and ambient light, integer-valued.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Readings {
    pub proximity: [f64; 8],
    pub ambient: [f64; 8],
}

impl World {
    /// The distance (mm) along a ray from `(x, y)` at world angle `a` to the first wall or
    /// robot other than `own`, or `None` within `max`.
    pub fn ray_distance(&self, own: usize, x: f64, y: f64, a: f64, max: f64) -> Option<f64> {
        self.ray_distance_near(own, x, y, a.cos(), a.sin(), max, None)
    }

    /// As [`World::ray_distance`] along the unit direction `(dx, dy)`; with `near`, only
    /// those wall segments are tried (they must hold every segment within `max` of the
    /// ray's origin).
    #[allow(clippy::too_many_arguments)]
    fn ray_distance_near(
        &self,
        own: usize,
        x: f64,
        y: f64,
        dx: f64,
        dy: f64,
        max: f64,
        near: Option<&[Segment]>,
    ) -> Option<f64> {
        let ray = Ray::new(
            Point::new(x as Real, y as Real),
            Vector::new(dx as Real, dy as Real),
        );
        let mut best = match near {
            None => self
                .walls
                .cast_local_ray(&ray, max as Real, true)
                .map(|t| t as f64),
            Some(segs) => {
                // The ray's bounding box rejects most segments before the exact test.
                let (ex, ey) = (x + dx * max, y + dy * max);
                let (lx, hx) = (x.min(ex) as Real, x.max(ex) as Real);
                let (ly, hy) = (y.min(ey) as Real, y.max(ey) as Real);
                let mut best: Option<f64> = None;
                for s in segs {
                    let (a, b) = (s.a, s.b);
                    if a.x.max(b.x) < lx
                        || a.x.min(b.x) > hx
                        || a.y.max(b.y) < ly
                        || a.y.min(b.y) > hy
                    {
                        continue;
                    }
                    if let Some(t) = s.cast_local_ray(&ray, max as Real, true) {
                        let t = t as f64;
                        if best.is_none_or(|b| t < b) {
                            best = Some(t);
                        }
                    }
                }
                best
            }
        };
        let ball = Ball::new(self.config.preset.radius_mm as Real);
        for (j, r) in self.robots.iter().enumerate() {
            // Never against the robot's own body: its sensors sit inside it.
            if j == own {
                continue;
            }
            // Cheap rejection: the ray's line must pass within a radius of the centre, in
            // front of the sensor and not beyond the nearest hit so far.
            let (cx, cy) = (r.x - x, r.y - y);
            let rad = self.config.preset.radius_mm;
            let along = cx * dx + cy * dy;
            let perp2 = cx * cx + cy * cy - along * along;
            if along < -rad || along > best.unwrap_or(max) + rad || perp2 > rad * rad {
                continue;
            }
            let iso = Isometry::translation(r.x as Real, r.y as Real);
            if let Some(t) = ball.cast_ray(&iso, &ray, max as Real, true) {
                let t = t as f64;
                if best.is_none_or(|b| t < b) {
                    best = Some(t);
                }
            }
        }
        best
    }

    /// Whether a wall stands between `(x, y)` and the lamp at `(lx, ly)`.
    pub fn occluded(&self, x: f64, y: f64, lx: f64, ly: f64) -> bool {
        let (dx, dy) = (lx - x, ly - y);
        let d = (dx * dx + dy * dy).sqrt();
        if d < 1e-6 {
            return false;
        }
        let ray = Ray::new(
            Point::new(x as Real, y as Real),
            Vector::new((dx / d) as Real, (dy / d) as Real),
        );
        self.walls.intersects_local_ray(&ray, (d - 0.25) as Real)
    }

    /// Sensor `k` of robot `i`: world position and axis angle.
    pub fn sensor_pose(&self, i: usize, k: usize) -> (f64, f64, f64) {
        let p = &self.config.preset;
        let r = &self.robots[i];
        let (s, c) = r.theta.sin_cos();
        let [sx, sy] = p.sensor_pos[k];
        (
            r.x + c * sx - s * sy,
            r.y + s * sx + c * sy,
            r.theta + p.sensor_dir_deg[k].to_radians(),
        )
    }

    /// The noise-free proximity value of sensor `k` of robot `i`: the strongest of its rays.
    pub fn proximity_clean(&self, i: usize, k: usize) -> f64 {
        self.proximity_near(i, k, None)
    }

    /// The wall segments within reach of robot `i`'s rays: those of its cell.
    fn near_segments(&self, i: usize) -> Option<&[Segment]> {
        let r = &self.robots[i];
        let (row, col) = self.maze.cell_at(r.x, r.y)?;
        self.cell_segments
            .get(row * self.maze.cols + col)
            .map(|v| v.as_slice())
    }

    fn proximity_near(&self, i: usize, k: usize, near: Option<&[Segment]>) -> f64 {
        let p = &self.config.preset;
        let (x, y, a) = self.sensor_pose(i, k);
        let n = p.rays_per_sensor.max(1);
        let spread = p.ray_spread_deg.to_radians();
        let (sa, ca) = a.sin_cos();
        // The rays fan out symmetrically; rotating the axis by +-spread needs one sin_cos.
        let (ss, cs) = spread.sin_cos();
        // The response falls with distance, so the strongest ray is the nearest hit.
        let mut nearest: Option<f64> = None;
        for j in 0..n {
            let m = j as f64 - (n - 1) as f64 / 2.0;
            let (dx, dy) = if m == 0.0 {
                (ca, sa)
            } else if m.abs() == 1.0 {
                let s = ss * m;
                (ca * cs - sa * s, sa * cs + ca * s)
            } else {
                let (so, co) = (m * spread).sin_cos();
                (ca * co - sa * so, sa * co + ca * so)
            };
            let max = nearest.unwrap_or(p.proximity.range_mm);
            if let Some(d) = self.ray_distance_near(i, x, y, dx, dy, max, near) {
                nearest = Some(nearest.map_or(d, |b: f64| b.min(d)));
            }
        }
        nearest.map_or(0.0, |d| p.proximity.response(d))
    }

    /// The noise-free ambient value of sensor `k` of robot `i` (KSim's law, walls occlude).
    pub fn ambient_clean(&self, i: usize, k: usize) -> f64 {
        let p = &self.config.preset;
        let (x, y, a) = self.sensor_pose(i, k);
        let half = p.light_half_angle_deg.to_radians();
        let mut value = p.light_dark;
        for lamp in &self.lamps {
            let (dx, dy) = (lamp.x - x, lamp.y - y);
            let r2 = dx * dx + dy * dy;
            if r2 >= p.light_range_mm * p.light_range_mm {
                continue;
            }
            let bearing = super::world::wrap(dy.atan2(dx) - a);
            if bearing.abs() > half || self.occluded(x, y, lamp.x, lamp.y) {
                continue;
            }
            let r = r2.sqrt();
            value -= p.light_drop * (1.0 - r / p.light_range_mm) * (1.5 * bearing).cos();
        }
        value.max(p.light_floor)
    }

    /// All sixteen readings of robot `i`, with the sensor noise of the configuration drawn
    /// from the robot's own sensor stream.
    pub fn read(&mut self, i: usize) -> Readings {
        let mut out = Readings::default();
        let near = self.near_segments(i);
        for k in 0..8 {
            out.proximity[k] = self.proximity_near(i, k, near);
            out.ambient[k] = self.ambient_clean(i, k);
        }
        let noise = self.config.sensor_noise;
        let light_noise = self.config.preset.light_noise;
        let rng = &mut self.robots[i].sensor_rng;
        for k in 0..8 {
            let prox = &mut out.proximity[k];
            if noise {
                // KSim: small values are replaced by uniform 0..6, others scaled by +-10 %.
                if *prox < NOISE_FLOOR {
                    *prox = rng.random_range(0..NOISE_FLOOR as i32) as f64;
                } else {
                    *prox *= rng.random_range(0.9..=1.1);
                }
                out.ambient[k] *= rng.random_range(1.0 - light_noise..=1.0 + light_noise);
            }
            *prox = prox.round().clamp(0.0, 1023.0);
            out.ambient[k] = out.ambient[k].round();
        }
        out
    }
}
