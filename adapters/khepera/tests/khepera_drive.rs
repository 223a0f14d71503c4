//! The teacher's behaviours on the shipped mazes land on the grid's decision points.

use tth_khepera::run::{driver_for, run_action};
use tth_khepera::{SimConfig, World};
use tth_maze::{parse_maze, plan};

fn maze(name: &str) -> tth_maze::Maze {
    let path = format!("{}/../../mazes/{name}.maze", env!("CARGO_MANIFEST_DIR"));
    parse_maze(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn behaviours_reach_every_planned_decision_point() {
    for name in ["fig1", "fig5", "fig1-start", "fig1-walls", "fig1-goal"] {
        for seed in 0..10 {
            let m = maze(name);
            let events = plan(&m).unwrap();
            let mut w = World::new(m.clone(), SimConfig::with_noise(true));
            let (x, y) = m.centre(m.start);
            let i = w.add_robot(x, y, m.heading.angle(), seed);
            let mut d = driver_for(&w);
            for pair in events.windows(2) {
                let out = run_action(&mut w, i, &mut d, pair[0].action, 2000);
                let r = &w.robots[i];
                let cell = m.cell_at(r.x, r.y).unwrap();
                let (cx, cy) = m.centre(cell);
                let err = ((r.x - cx).powi(2) + (r.y - cy).powi(2)).sqrt();
                assert!(!out.timed_out, "{name} seed {seed}: timed out");
                assert_eq!(
                    cell, pair[1].pos,
                    "{name} seed {seed}: {:?} ended in the wrong cell",
                    pair[0]
                );
                assert!(err < 20.0, "{name} seed {seed}: {err} mm from the centre");
                assert!(!out.collided, "{name} seed {seed}: collided");
            }
        }
    }
}
