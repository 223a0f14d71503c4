//! The simulated world: walls as one parry2d polyline, lamps, robots with differential-drive
//! kinematics, motor noise and collisions. Sensors are in `sensors.rs`.

use super::preset::{MotorNoise, Preset};
use super::streams::{ROBOT_MOTOR, ROBOT_SENSOR};
use parry2d::math::{Point, Real};
use parry2d::query::PointQuery;
use parry2d::shape::Polyline;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use std::collections::HashMap;
use tth_core::rng::stream;
use tth_maze::{Cell, Heading, Maze};

/// Timing and noise switches.
#[derive(Debug, Clone, PartialEq)]
pub struct SimConfig {
    pub preset: Preset,
    /// Seconds per control step (the controller reads sensors and sets wheels once a step).
    pub control_dt: f64,
    /// Physics substeps per control step.
    pub substeps: usize,
    pub motor_noise: bool,
    pub sensor_noise: bool,
}

impl Default for SimConfig {
    fn default() -> Self {
        SimConfig {
            preset: Preset::ksim(),
            control_dt: 0.1,
            substeps: 10,
            motor_noise: true,
            sensor_noise: true,
        }
    }
}

impl SimConfig {
    /// The default configuration with all noise on or off.
    pub fn with_noise(noise: bool) -> Self {
        SimConfig {
            motor_noise: noise,
            sensor_noise: noise,
            ..SimConfig::default()
        }
    }
}

/// One robot: its true pose, wheel commands, odometry and its own random streams.
#[derive(Debug, Clone)]
pub struct Robot {
    pub x: f64,
    pub y: f64,
    pub theta: f64,
    /// Wheel speed commands, units (1 unit = `unit_mm_s`).
    pub left: f64,
    pub right: f64,
    /// A wall or robot pushed this robot back during the last control step.
    pub bumped: bool,
    /// Odometry from the wheel encoders: distance travelled (mm) and heading turned (rad).
    pub odo_dist: f64,
    pub odo_theta: f64,
    /// Dead reckoning from the same encoders: where the robot believes it is, in mm from
    /// where it was put down, x along its heading then and y to the left of it.
    pub odo_x: f64,
    pub odo_y: f64,
    /// The true pose once per control step, when `record` is on.
    pub trail: Vec<(f64, f64)>,
    pub record: bool,
    pub(crate) motor_rng: ChaCha8Rng,
    pub(crate) sensor_rng: ChaCha8Rng,
    factors: (f64, f64),
    /// How far the robot can still move before it could touch a wall (from the last wall
    /// query, less the motion since), so that most substeps need no wall query at all.
    clear: f64,
}

/// A lamp: a point on the face of an `L` cell toward a free cell beside it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lamp {
    pub x: f64,
    pub y: f64,
}

/// Walls, lamps and robots.
#[derive(Debug, Clone)]
pub struct World {
    pub maze: Maze,
    pub config: SimConfig,
    pub walls: Polyline,
    pub lamps: Vec<Lamp>,
    pub robots: Vec<Robot>,
    pub time: f64,
    /// For each grid cell, the wall segments a robot centred in it can reach with its rays
    /// (found once with the polyline's BVH, from the preset given at construction), so a
    /// reading needs neither a tree query nor an allocation.
    pub(crate) cell_segments: Vec<Vec<parry2d::shape::Segment>>,
}

/// The wall segments between wall cells and free cells, collinear runs merged, as a polyline
/// with explicit indices (the segments do not form one chain).
pub fn wall_polyline(maze: &Maze) -> Polyline {
    // Grid corners are (row line, column line); each boundary edge is a unit step on them.
    let mut edges: Vec<((usize, usize), (usize, usize))> = Vec::new();
    for r in 0..maze.rows {
        for c in 0..maze.cols {
            if maze.cell((r, c)).is_free() {
                continue;
            }
            for h in Heading::ALL {
                if !maze.open((r, c), h) {
                    continue;
                }
                edges.push(match h {
                    Heading::North => ((r, c), (r, c + 1)),
                    Heading::South => ((r + 1, c), (r + 1, c + 1)),
                    Heading::West => ((r, c), (r + 1, c)),
                    Heading::East => ((r, c + 1), (r + 1, c + 1)),
                });
            }
        }
    }
    edges.sort();
    edges.dedup();
    // Merge horizontal then vertical runs of unit edges into long segments.
    let mut merged: Vec<((usize, usize), (usize, usize))> = Vec::new();
    let (mut hor, mut ver): (Vec<_>, Vec<_>) = edges.into_iter().partition(|(a, b)| a.0 == b.0);
    hor.sort();
    ver.sort_by_key(|(a, _)| (a.1, a.0));
    for run in [hor, ver] {
        for e in run {
            match merged.last_mut() {
                Some(last) if last.1 == e.0 && (last.0.0 == e.1.0 || last.0.1 == e.1.1) => {
                    last.1 = e.1
                }
                _ => merged.push(e),
            }
        }
    }
    let mut index: HashMap<(usize, usize), u32> = HashMap::new();
    let mut vertices: Vec<Point<Real>> = Vec::new();
    let mut indices = Vec::with_capacity(merged.len());
    let h = maze.rows as f64 * maze.cell_mm;
    let mut vid = |p: (usize, usize)| {
        *index.entry(p).or_insert_with(|| {
            vertices.push(Point::new(
                (p.1 as f64 * maze.cell_mm) as Real,
                (h - p.0 as f64 * maze.cell_mm) as Real,
            ));
            (vertices.len() - 1) as u32
        })
    };
    for (a, b) in merged {
        let (ia, ib) = (vid(a), vid(b));
        indices.push([ia, ib]);
    }
    Polyline::new(vertices, Some(indices))
}

/// The lamps of `maze`: one on each face of an `L` cell that borders free floor, set half a
/// millimetre into the free cell so a ray toward it is not stopped by its own wall.
pub fn lamps(maze: &Maze) -> Vec<Lamp> {
    let mut out = Vec::new();
    for r in 0..maze.rows {
        for c in 0..maze.cols {
            if maze.cell((r, c)) != Cell::Lamp {
                continue;
            }
            let (x, y) = maze.centre((r, c));
            for h in Heading::ALL {
                if maze.open((r, c), h) {
                    let d = maze.cell_mm / 2.0 + 0.5;
                    let a = h.angle();
                    out.push(Lamp {
                        x: x + d * a.cos(),
                        y: y + d * a.sin(),
                    });
                }
            }
        }
    }
    out
}

impl World {
    /// A world with the walls and lamps of `maze` and no robots yet.
    pub fn new(maze: Maze, config: SimConfig) -> World {
        let walls = wall_polyline(&maze);
        let reach = config.preset.radius_mm + config.preset.proximity.range_mm + 2.0;
        let mut cell_segments = Vec::with_capacity(maze.rows * maze.cols);
        for r in 0..maze.rows {
            for c in 0..maze.cols {
                let (x, y) = maze.centre((r, c));
                let half = (maze.cell_mm / 2.0 + reach) as Real;
                let aabb = parry2d::bounding_volume::Aabb::from_half_extents(
                    Point::new(x as Real, y as Real),
                    parry2d::math::Vector::new(half, half),
                );
                cell_segments.push(
                    walls
                        .bvh()
                        .intersect_aabb(&aabb)
                        .map(|id| walls.segment(id))
                        .collect(),
                );
            }
        }
        World {
            walls,
            lamps: lamps(&maze),
            maze,
            config,
            robots: Vec::new(),
            time: 0.0,
            cell_segments,
        }
    }

    /// Adds a robot at `(x, y)` facing `theta`; its motor and sensor noise are the streams
    /// [`ROBOT_MOTOR`] and [`ROBOT_SENSOR`] of `seed` (two robots of one world need two seeds).
    /// Returns its index.
    pub fn add_robot(&mut self, x: f64, y: f64, theta: f64, seed: u64) -> usize {
        self.robots.push(Robot {
            x,
            y,
            theta,
            left: 0.0,
            right: 0.0,
            bumped: false,
            odo_dist: 0.0,
            odo_theta: 0.0,
            odo_x: 0.0,
            odo_y: 0.0,
            trail: vec![(x, y)],
            record: false,
            motor_rng: stream(seed, ROBOT_MOTOR),
            sensor_rng: stream(seed, ROBOT_SENSOR),
            factors: (1.0, 1.0),
            clear: 0.0,
        });
        self.robots.len() - 1
    }

    /// Sets robot `i`'s wheel commands (units), clamped to the preset's limit.
    pub fn set_wheels(&mut self, i: usize, left: f64, right: f64) {
        let m = self.config.preset.max_units;
        let clamp = |v: f64| if v.is_finite() { v.clamp(-m, m) } else { 0.0 };
        let r = &mut self.robots[i];
        r.left = clamp(left);
        r.right = clamp(right);
    }

    /// One control step: motor noise drawn once per robot, then the physics substeps.
    pub fn step(&mut self) {
        let p = &self.config.preset;
        for r in &mut self.robots {
            r.bumped = false;
            r.factors = if !self.config.motor_noise {
                (1.0, 1.0)
            } else {
                match p.motor_noise {
                    MotorNoise::TranslationRotation {
                        translation,
                        rotation,
                    } => (
                        r.motor_rng
                            .random_range(1.0 - translation..=1.0 + translation),
                        r.motor_rng.random_range(1.0 - rotation..=1.0 + rotation),
                    ),
                    MotorNoise::PerWheel { share } => (
                        r.motor_rng.random_range(1.0 - share..=1.0 + share),
                        r.motor_rng.random_range(1.0 - share..=1.0 + share),
                    ),
                }
            };
            // Odometry sees the commands, not the slip.
            let dt = self.config.control_dt;
            let (v, w) = wheel_motion(p, r.left, r.right);
            r.odo_dist += v * dt;
            let mid = r.odo_theta + 0.5 * w * dt;
            r.odo_x += v * dt * mid.cos();
            r.odo_y += v * dt * mid.sin();
            r.odo_theta += w * dt;
        }
        let dt = self.config.control_dt / self.config.substeps.max(1) as f64;
        for _ in 0..self.config.substeps.max(1) {
            self.substep(dt);
        }
        self.time += self.config.control_dt;
        for r in &mut self.robots {
            if r.record {
                r.trail.push((r.x, r.y));
            }
        }
    }

    fn substep(&mut self, dt: f64) {
        let p = &self.config.preset;
        for r in &mut self.robots {
            let (l, rr) = match p.motor_noise {
                MotorNoise::PerWheel { .. } => (r.left * r.factors.0, r.right * r.factors.1),
                _ => (r.left, r.right),
            };
            let (mut v, mut w) = wheel_motion(p, l, rr);
            if let MotorNoise::TranslationRotation { .. } = p.motor_noise {
                v *= r.factors.0;
                w *= r.factors.1;
            }
            // Exact integration of a circular arc at constant v and w.
            let (x0, y0) = (r.x, r.y);
            let th = r.theta;
            if w.abs() < 1e-9 {
                r.x += v * dt * th.cos();
                r.y += v * dt * th.sin();
            } else {
                let th2 = th + w * dt;
                r.x += v / w * (th2.sin() - th.sin());
                r.y -= v / w * (th2.cos() - th.cos());
                r.theta = wrap(th2);
            }
            r.clear -= ((r.x - x0).powi(2) + (r.y - y0).powi(2)).sqrt();
        }
        self.resolve_collisions();
    }

    /// Pushes robots out of walls and out of each other along the contact normal; the
    /// tangential part of the motion stays, so robots slide along walls.
    fn resolve_collisions(&mut self) {
        let radius = self.config.preset.radius_mm;
        let n = self.robots.len();
        for i in 0..n {
            for j in i + 1..n {
                let (a, b) = (&self.robots[i], &self.robots[j]);
                let (dx, dy) = (b.x - a.x, b.y - a.y);
                let d = (dx * dx + dy * dy).sqrt();
                if d < 2.0 * radius && d > 1e-9 {
                    let push = (2.0 * radius - d) / 2.0;
                    let (ux, uy) = (dx / d, dy / d);
                    let a = &mut self.robots[i];
                    a.x -= ux * push;
                    a.y -= uy * push;
                    a.bumped = true;
                    a.clear -= push;
                    let b = &mut self.robots[j];
                    b.x += ux * push;
                    b.y += uy * push;
                    b.bumped = true;
                    b.clear -= push;
                }
            }
        }
        for r in &mut self.robots {
            if r.clear > 0.0 {
                continue;
            }
            // A few passes settle corners, where two walls push at once.
            for _ in 0..4 {
                let pt = Point::new(r.x as Real, r.y as Real);
                let proj = self.walls.project_local_point(&pt, false);
                let (dx, dy) = (r.x - proj.point.x as f64, r.y - proj.point.y as f64);
                let d = (dx * dx + dy * dy).sqrt();
                if d >= radius || d < 1e-9 {
                    // Half a millimetre of margin for f32 rounding in the query.
                    r.clear = d - radius - 0.5;
                    break;
                }
                // A hair beyond the radius so f32 rounding never leaves the body inside.
                let k = (radius + 1e-3) / d;
                r.x = proj.point.x as f64 + dx * k;
                r.y = proj.point.y as f64 + dy * k;
                r.bumped = true;
            }
        }
    }

    /// The distance from robot `i`'s centre to the nearest wall, mm.
    pub fn wall_distance(&self, i: usize) -> f64 {
        let r = &self.robots[i];
        let pt = Point::new(r.x as Real, r.y as Real);
        self.walls.distance_to_local_point(&pt, false) as f64
    }
}

/// Translation (mm/s) and rotation (rad/s) of a differential drive with wheel commands in
/// units: v = (vR + vL) / 2, w = (vR - vL) / b.
pub fn wheel_motion(p: &Preset, left: f64, right: f64) -> (f64, f64) {
    let (vl, vr) = (left * p.unit_mm_s, right * p.unit_mm_s);
    ((vr + vl) / 2.0, (vr - vl) / p.wheel_base_mm)
}

/// An angle in (-pi, pi].
pub fn wrap(a: f64) -> f64 {
    use std::f64::consts::PI;
    // Headings change little per substep: one correction is the common case, cheaper than
    // the remainder.
    if a > PI && a <= 3.0 * PI {
        return a - 2.0 * PI;
    }
    if a <= -PI && a > -3.0 * PI {
        return a + 2.0 * PI;
    }
    if a.abs() <= PI {
        return a;
    }
    let mut a = a % (2.0 * PI);
    if a > PI {
        a -= 2.0 * PI
    } else if a <= -PI {
        a += 2.0 * PI
    }
    a
}
