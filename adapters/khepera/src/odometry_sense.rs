//! The senses a robot may gain in mid-life ([`AddedSense`]), read from its own odometry. The
//! corridor driven since the last decision is the wheel encoders' distance over the move
//! (dead reckoning: the robot knows what its wheels turned, not where it is), in cells rounded
//! to the nearest: the grid counts whole cells between decision points, and a threshold half a
//! cell from any corridor's length leaves the encoders' slip over a few cells far inside it.

use tth_maze::AddedSense;
use tth_maze::sense::{LONG_CORRIDOR_CELLS, write_columns};

/// Cells driven for `travelled_mm` of odometry in a maze of `cell_mm` cells, the nearest whole
/// number.
pub fn corridor_cells(travelled_mm: f64, cell_mm: f64) -> usize {
    (travelled_mm.max(0.0) / cell_mm).round() as usize
}

/// Writes `senses`' columns, in order, for a move of `travelled_mm` into `out`.
pub fn write_senses(senses: &[AddedSense], travelled_mm: f64, cell_mm: f64, out: &mut [f64]) {
    let cells = corridor_cells(travelled_mm, cell_mm);
    write_columns(senses, cells, LONG_CORRIDOR_CELLS, out);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_corridor_is_long_from_two_and_a_half_cells_of_odometry() {
        let read = |mm: f64| {
            let mut out = [9.0];
            write_senses(&[AddedSense::CorridorLength], mm, 150.0, &mut out);
            out[0]
        };
        assert_eq!(corridor_cells(0.0, 150.0), 0);
        assert_eq!(corridor_cells(-3.0, 150.0), 0);
        assert_eq!(corridor_cells(290.0, 150.0), 2);
        assert_eq!((read(370.0), read(380.0), read(1000.0)), (0.0, 1.0, 1.0));
    }
}
