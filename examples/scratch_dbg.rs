use tth_adapters::khepera::imitation::{ImitationConfig, Sensing, run_imitation};
use tth_adapters::khepera::senses::SavedSenses;
use tth_adapters::khepera::{SimConfig, World};
use tth_adapters::maze::parse_maze;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let saved = SavedSenses::from_json(&std::fs::read_to_string(&a[1]).unwrap()).unwrap();
    let m = parse_maze(&std::fs::read_to_string(&a[2]).unwrap()).unwrap();
    let seed: u64 = a.get(3).map(|s| s.parse().unwrap()).unwrap_or(1);
    let sim = SimConfig::with_noise(true);
    let run = run_imitation(
        &m,
        &sim,
        &ImitationConfig::default(),
        Sensing::Trained(&saved.senses),
        seed,
        false,
    )
    .unwrap();
    println!(
        "events {:?}\ntruth {:?}\ndepartures {:?}\ndetections {:?}\nsteps {} goal {}",
        run.events, run.truth, run.departures, run.detections, run.steps, run.reached_goal
    );
    for (i, (t, l)) in run
        .teacher_trail
        .iter()
        .zip(&run.learner_trail)
        .enumerate()
        .step_by(25)
        .take(40)
    {
        println!(
            "{i}: teacher ({:.0},{:.0}) learner ({:.0},{:.0}) cell t {:?} l {:?}",
            t.0,
            t.1,
            l.0,
            l.1,
            m.cell_at(t.0, t.1),
            m.cell_at(l.0, l.1)
        );
    }
    let w = World::new(m.clone(), sim);
    let _ = w;
}
