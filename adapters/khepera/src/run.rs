//! Running behaviours on one robot to the next decision point.

use super::behaviour::{Driver, Tuning};
use super::sensors::Readings;
use super::world::{SimConfig, World};
use tth_maze::Timing;
use tth_maze::vocab::Action;

/// How one behaviour ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    /// Control steps it took.
    pub steps: usize,
    /// The robot touched a wall or a robot on the way.
    pub collided: bool,
    /// It did not reach a decision point within the step limit.
    pub timed_out: bool,
    /// The readings at the end (at the decision point).
    pub readings: Readings,
}

/// A driver tuned for `world`.
pub fn driver_for(world: &World) -> Driver {
    Driver::new(Tuning::new(&world.config.preset, world.maze.cell_mm))
}

/// Carries out `action` with robot `i` alone (the other robots stand still) until the next
/// decision point or `max_steps` control steps.
pub fn run_action(
    world: &mut World,
    i: usize,
    driver: &mut Driver,
    action: Action,
    max_steps: usize,
) -> Outcome {
    driver.start(action, &world.robots[i]);
    let mut collided = false;
    let mut steps = 0;
    let mut readings = world.read(i);
    while !driver.done() && steps < max_steps {
        let (l, r) = driver.tick(
            &world.robots[i],
            &readings,
            &world.config.preset,
            world.config.control_dt,
        );
        if driver.done() {
            break;
        }
        world.set_wheels(i, l, r);
        world.step();
        collided |= world.robots[i].bumped;
        steps += 1;
        readings = world.read(i);
    }
    world.set_wheels(i, 0.0, 0.0);
    Outcome {
        steps,
        collided,
        timed_out: !driver.done(),
        readings,
    }
}

/// The nominal control steps of the behaviours in `sim` on cells of `cell_mm`: a cell at the
/// driver's cruising speed, a quarter turn at its turning speed (from the preset's wheel base
/// and speed unit). The grid environment times its moves with them.
pub fn grid_timing(sim: &SimConfig, cell_mm: f64) -> Timing {
    let p = &sim.preset;
    let t = Tuning::new(p, cell_mm);
    let mm_per_step = |units: f64| units * p.unit_mm_s * sim.control_dt;
    Timing {
        steps_per_cell: cell_mm / mm_per_step(t.cruise),
        steps_per_turn: std::f64::consts::FRAC_PI_2 * p.wheel_base_mm / 2.0 / mm_per_step(t.turn),
    }
}
