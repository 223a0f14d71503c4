//! One control step of the simulator (100 ms simulated as ten 10 ms physics substeps) with two
//! robots in the Fig. 1 maze, each reading all sixteen sensor values (8 proximity, 8 ambient).

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use tth_khepera::{SimConfig, World};
use tth_maze::parse_maze;

const FIG1: &str = include_str!("../mazes/fig1.maze");

fn control_step(c: &mut Criterion) {
    let maze = parse_maze(FIG1).expect("the shipped maze parses");
    let mut world = World::new(maze.clone(), SimConfig::with_noise(true));
    let (x, y) = maze.centre((5, 7));
    let a = world.add_robot(x, y, 0.0, 1);
    let b = world.add_robot(x - 80.0, y, 0.0, 2);
    let mut k = 0u64;
    c.bench_function("control step, 2 robots, 16 readings each", |bench| {
        bench.iter(|| {
            // Both robots shuttle 32 cm up and down their corridor, 8 cm apart: sensors see
            // walls and each other, nobody touches a wall (contacts are the rare case).
            k += 1;
            let s = if (k / 200).is_multiple_of(2) {
                2.0
            } else {
                -2.0
            };
            world.set_wheels(a, s, s);
            world.set_wheels(b, s, s);
            let ra = world.read(a);
            let rb = world.read(b);
            world.step();
            black_box((ra, rb))
        })
    });
}

criterion_group!(benches, control_step);
criterion_main!(benches);
