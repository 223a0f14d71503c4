use std::collections::BTreeMap;
use tth_adapters::khepera::SimConfig;
use tth_adapters::khepera::imitation::{ImitationConfig, Sensing, run_imitation};
use tth_adapters::khepera::senses::SavedSenses;
use tth_adapters::khepera::training::match_detections;
use tth_adapters::maze::family::{Change, Kind, generate_family as family};
fn main() {
    let path = std::env::args().nth(1).unwrap();
    let verbose = std::env::args().nth(2).is_some();
    let saved = SavedSenses::from_json(&std::fs::read_to_string(path).unwrap()).unwrap();
    let sim = SimConfig::with_noise(true);
    let t0 = std::time::Instant::now();
    let mut table: BTreeMap<String, (usize, usize)> = BTreeMap::new();
    let (mut ok, mut n) = (0, 0);
    let mut kinds = BTreeMap::new();
    let mut causes = (0usize, 0usize, 0usize, 0usize, 0usize);
    for kind in Kind::ALL {
        for events in 4..=16 {
            for seed in 1..=5u64 {
                let Ok(f) = family(kind, events, seed) else {
                    println!("no family {kind} {events} {seed}");
                    continue;
                };
                for change in [
                    None,
                    Some(Change::Goal),
                    Some(Change::Wall),
                    Some(Change::Start),
                ] {
                    let m = f.get(change);
                    let run = run_imitation(
                        m,
                        &sim,
                        &ImitationConfig::default(),
                        Sensing::Trained(&saved.senses),
                        seed,
                        false,
                    )
                    .unwrap();
                    n += 1;
                    let good = run.perfect();
                    ok += good as usize;
                    let e = table.entry(format!("{kind} {events:2}")).or_default();
                    e.0 += good as usize;
                    e.1 += 1;
                    let e = kinds.entry(kind.to_string()).or_insert((0, 0));
                    e.0 += good as usize;
                    e.1 += 1;
                    let (h, fl) = match_detections(&run.departures, &run.detections);
                    let miss = run.departures.len() - h;
                    if miss > 0 && verbose {
                        for d in &run.departures {
                            if let Some(v) = d.visible {
                                let near: Vec<_> = run
                                    .detections
                                    .iter()
                                    .filter(|(s, _)| *s + 5 >= v && *s <= v + 40)
                                    .collect();
                                if !near.iter().any(|(_, a)| *a == d.action) {
                                    println!(
                                        "MISS {} {:?} at {} (visible {}): near {:?}",
                                        m.name, d.action, d.step, v, near
                                    );
                                }
                            }
                        }
                    }
                    let lights = run
                        .events
                        .iter()
                        .zip(&run.truth)
                        .filter(|(a, b)| a.action == b.action && a.sensation != b.sensation)
                        .count();
                    causes.0 += miss;
                    causes.1 += fl;
                    causes.2 += lights;
                    causes.3 += run.departures.len();
                    if !good && miss == 0 && fl == 0 && lights == 0 {
                        causes.4 += 1;
                        if verbose {
                            println!("OTHER {}", m.name);
                        }
                    }
                    if !good {
                        let first = run
                            .events
                            .iter()
                            .zip(&run.truth)
                            .position(|(a, b)| a != b)
                            .unwrap_or(run.events.len().min(run.truth.len()));
                        if verbose {
                            println!(
                                "FAIL {}: {} of {} events, first diff at {first}: got {:?} want {:?}; goal {} steps {}",
                                m.name,
                                run.events.len(),
                                run.truth.len(),
                                run.events.get(first),
                                run.truth.get(first),
                                run.reached_goal,
                                run.steps
                            );
                        }
                        std::fs::write(format!("/tmp/scratch/fail-{}.maze", m.name), m.to_text())
                            .unwrap();
                    }
                }
            }
        }
    }
    for (k, (a, b)) in &kinds {
        println!("{k}: {a}/{b}");
    }
    println!(
        "missed departures {} of {}, false detections {}, wrong lights {}, other failed runs {}",
        causes.0, causes.3, causes.1, causes.2, causes.4
    );
    println!(
        "total {ok}/{n} = {:.1} % ({:?})",
        100.0 * ok as f64 / n as f64,
        t0.elapsed()
    );
}
