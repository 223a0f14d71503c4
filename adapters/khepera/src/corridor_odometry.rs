//! The robot's dead reckoning at its decision points, its heading re-aligned at each one.
//!
//! The wheel encoders see the commands, not the slip, so their heading drifts: a random walk
//! over every control step, which the wall following corrects in the true heading and
//! nothing corrects in the encoders'. Over a trial of the paper's rule (up to 100 decisions,
//! wrong corridors driven to their ends) it reaches 10 to 20 degrees, and a corridor driven
//! at that error puts the estimate a cell or two to the side: two visits of one decision
//! point no longer look like one place, and two decision points a cell apart can look like
//! one, which is what the continual learner's search keys its memory by ([`tth_rl::search`]).
//! But a decision point is always met in a corridor, facing along it, and the corridors of a
//! maze meet at right angles: at each decision point the robot can take its heading to be
//! the nearest quarter turn from the one it started with. Each behaviour's displacement is
//! then laid along the heading so re-aligned, and only the drift within one behaviour is
//! left.

use std::f64::consts::FRAC_PI_2;
use tth_rl::env::Odometry;

/// The encoders' raw dead reckoning: x and y (mm) and heading (rad), from the start.
pub type Raw = (f64, f64, f64);

/// Dead reckoning at decision points with the heading re-aligned to a quarter turn.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CorridorOdometry {
    x: f64,
    y: f64,
    /// Quarter turns (counter-clockwise) from the start heading.
    quarters: i32,
    /// The encoders' reading at the last decision point.
    raw: Raw,
}

impl CorridorOdometry {
    /// At the start, where the encoders read `raw`.
    pub fn start(raw: Raw) -> Self {
        CorridorOdometry {
            raw,
            ..CorridorOdometry::default()
        }
    }

    /// At the next decision point, where the encoders read `raw`: the displacement since the
    /// last one, turned by the heading correction found there, and the heading re-aligned.
    pub fn decided(&mut self, raw: Raw) {
        let correction = f64::from(self.quarters) * FRAC_PI_2 - self.raw.2;
        let (dx, dy) = (raw.0 - self.raw.0, raw.1 - self.raw.1);
        let (s, c) = correction.sin_cos();
        self.x += dx * c - dy * s;
        self.y += dx * s + dy * c;
        self.quarters = ((raw.2 + correction) / FRAC_PI_2).round() as i32;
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

    #[test]
    fn a_drifted_heading_is_re_aligned_and_the_next_move_laid_along_it() {
        let mut o = CorridorOdometry::start((0.0, 0.0, 0.0));
        // Two cells ahead, the encoders' heading drifted 10 degrees to the left.
        let drift = 10f64.to_radians();
        o.decided((300.0, 20.0, drift));
        let p = o.pose(75.0);
        assert_eq!((p.x, p.y, p.heading), (300.0, 20.0, 0.0));
        // A left turn and three cells: the encoders turn 90 degrees from their drifted
        // heading and integrate along it; the estimate goes straight up the new corridor.
        let h = drift + FRAC_PI_2;
        o.decided((300.0 + 450.0 * h.cos(), 20.0 + 450.0 * h.sin(), h));
        let p = o.pose(75.0);
        assert!((p.x - 300.0).abs() < 1e-9 && (p.y - 470.0).abs() < 1e-9);
        assert_eq!(p.heading, FRAC_PI_2);
        // Turning round (two right turns) is two quarters back.
        o.decided((0.0, 0.0, h - 2.0 * FRAC_PI_2));
        assert_eq!(o.pose(75.0).heading, -FRAC_PI_2);
    }
}
