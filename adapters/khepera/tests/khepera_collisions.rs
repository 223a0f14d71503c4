//! Random wheel commands never put a robot inside or through a wall.

use proptest::prelude::*;
use tth_khepera::{SimConfig, World};
use tth_maze::parse_maze;

fn fig1() -> tth_maze::Maze {
    let path = format!("{}/../../mazes/fig1.maze", env!("CARGO_MANIFEST_DIR"));
    parse_maze(&std::fs::read_to_string(path).unwrap()).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]
    #[test]
    fn robots_stay_in_free_space(
        cmds in prop::collection::vec((-12.0f64..12.0, -12.0f64..12.0, -12.0f64..12.0, -12.0f64..12.0), 150),
        seed in 0u64..1000,
    ) {
        let m = fig1();
        let mut w = World::new(m.clone(), SimConfig::with_noise(true));
        let (x, y) = m.centre((5, 6));
        // The two robots' seeds as an imitation run draws them: never one made from the other.
        let mut robots = tth_core::rng::seeds(seed, tth_khepera::streams::IMITATION_ROBOTS);
        let a = w.add_robot(x, y, 0.0, robots.next().unwrap());
        let b = w.add_robot(x + 60.0, y, std::f64::consts::PI, robots.next().unwrap());
        let radius = w.config.preset.radius_mm;
        for (l1, r1, l2, r2) in cmds {
            w.set_wheels(a, l1, r1);
            w.set_wheels(b, l2, r2);
            w.step();
            for i in [a, b] {
                let r = &w.robots[i];
                prop_assert!(w.wall_distance(i) >= radius - 1e-3, "robot {} at {} mm from a wall", i, w.wall_distance(i));
                let cell = m.cell_at(r.x, r.y);
                prop_assert!(cell.is_some_and(|c| m.cell(c).is_free()), "robot {} left the free floor", i);
            }
        }
    }
}
