//! The robot's dead reckoning at its decision points, corrected by the maze's right angles.
//!
//! The wheel encoders see the commands, not the slip, so their heading drifts: a random walk
//! over every control step, which the wall following corrects in the true heading and
//! nothing corrects in the encoders'. Over a trial of the paper's rule (up to 100 decisions,
//! wrong corridors driven to their ends) it reaches 10 to 20 degrees, and a corridor driven
//! at that error puts the estimate a cell or two to the side: two visits of one decision
//! point no longer look like one place, and two decision points a cell apart can look like
//! one, which is what the continual learner's search keys its memory by ([`tth_rl::search`]).
//! But every behaviour drives one straight corridor (a corner is a decision point), and the
//! corridors of a maze meet at right angles. So a behaviour that drove at least half a cell
//! is laid along the axis (a quarter turn from the start heading) nearest to the direction
//! the encoders give it, and the difference between the two is the encoders' drift, taken
//! off every later reading. The robot's heading at a decision point is likewise the quarter
//! turn nearest to the encoders' heading with the drift taken off (not the encoders' heading
//! there itself: the body may stand a few degrees off the corridor when it stops, and that
//! is no drift).

use std::f64::consts::FRAC_PI_2;
use tth_rl::env::Odometry;

/// The encoders' raw dead reckoning: x and y (mm) and heading (rad), from the start.
pub type Raw = (f64, f64, f64);

/// Dead reckoning at decision points, laid along the maze's axes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CorridorOdometry {
    x: f64,
    y: f64,
    /// Quarter turns (counter-clockwise) from the start heading.
    quarters: i32,
    /// The encoders' heading drift measured on the last corridor driven, to take off.
    correction: f64,
    /// The encoders' reading at the last decision point.
    raw: Raw,
    /// A move at least this long (mm) drove a corridor.
    corridor_mm: f64,
}

impl CorridorOdometry {
    /// At the start, where the encoders read `raw`, in a maze of `cell_mm` cells.
    pub fn start(raw: Raw, cell_mm: f64) -> Self {
        CorridorOdometry {
            raw,
            corridor_mm: cell_mm / 2.0,
            ..CorridorOdometry::default()
        }
    }

    /// At the next decision point, where the encoders read `raw`.
    pub fn decided(&mut self, raw: Raw) {
        let (dx, dy) = (raw.0 - self.raw.0, raw.1 - self.raw.1);
        let length = dx.hypot(dy);
        if length >= self.corridor_mm {
            // A corridor: along the nearest axis, and the encoders' drift is the difference.
            let along = dy.atan2(dx) + self.correction;
            let axis = (along / FRAC_PI_2).round() * FRAC_PI_2;
            self.correction += axis - along;
            self.x += length * axis.cos();
            self.y += length * axis.sin();
        } else {
            // Turned where it stood (or barely moved): the drift known so far taken off.
            let (s, c) = self.correction.sin_cos();
            self.x += dx * c - dy * s;
            self.y += dx * s + dy * c;
        }
        self.quarters = ((raw.2 + self.correction) / FRAC_PI_2).round() as i32;
        self.raw = raw;
    }

    /// The pose, two poses nearer than `resolution` being one place.
    pub fn pose(&self, resolution: f64) -> Odometry {
        Odometry {
            x: self.x,
            y: self.y,
            heading: f64::from(self.quarters) * FRAC_PI_2,
            resolution,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(p: Odometry, x: f64, y: f64, quarters: i32) {
        assert!(
            (p.x - x).abs() < 1e-6 && (p.y - y).abs() < 1e-6,
            "({}, {}) is not ({x}, {y})",
            p.x,
            p.y
        );
        assert_eq!(p.heading, f64::from(quarters) * FRAC_PI_2);
    }

    #[test]
    fn corridors_are_laid_along_the_axes_and_the_drift_they_show_is_taken_off() {
        let mut o = CorridorOdometry::start((0.0, 0.0, 0.0), 150.0);
        // Two cells ahead, the encoders' heading drifted 10 degrees to the left on the way.
        let drift = 10f64.to_radians();
        o.decided((300.0 * drift.cos(), 300.0 * drift.sin(), drift));
        close(o.pose(75.0), 300.0, 0.0, 0);
        // A left turn and three cells: the encoders turn 90 degrees from their drifted
        // heading; the estimate goes straight up the new corridor.
        let (x, y) = (300.0 * drift.cos(), 300.0 * drift.sin());
        let h = drift + FRAC_PI_2;
        o.decided((x + 450.0 * h.cos(), y + 450.0 * h.sin(), h));
        close(o.pose(75.0), 300.0, 450.0, 1);
        // A turn where it stands, the body stopped 5 degrees off the corridor: one quarter
        // more, and no drift read into it.
        let (x, y) = (x + 450.0 * h.cos(), y + 450.0 * h.sin());
        o.decided((x, y, h + FRAC_PI_2 + 5f64.to_radians()));
        close(o.pose(75.0), 300.0, 450.0, 2);
    }
}
