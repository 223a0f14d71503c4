use tth_adapters::khepera::SimConfig;
use tth_adapters::khepera::imitation::{ImitationConfig, Sensing, run_imitation};
use tth_adapters::maze::parse_maze;
#[test]
fn dump() {
    let path = format!("{}/../mazes/fig1.maze", env!("CARGO_MANIFEST_DIR"));
    let m = parse_maze(&std::fs::read_to_string(path).unwrap()).unwrap();
    let run = run_imitation(&m, &SimConfig::with_noise(true), &ImitationConfig::default(), Sensing::Oracle { distance: None }, 3, true).unwrap();
    let all: Vec<_> = run.turn_sequences.iter().flatten().collect();
    println!("{:?}", run.departures);
    for d in &run.departures[..3] {
        let v = d.visible.unwrap();
        for s in v.saturating_sub(3)..v + 16 {
            let (f, l) = all[s];
            println!("{s} {l} {:?}", f.iter().map(|x| (x * 1000.0).round() as i64).collect::<Vec<_>>());
        }
    }
}
#[test]
fn poses() {
    let path = format!("{}/../mazes/fig1.maze", env!("CARGO_MANIFEST_DIR"));
    let m = parse_maze(&std::fs::read_to_string(path).unwrap()).unwrap();
    let run = run_imitation(&m, &SimConfig::with_noise(true), &ImitationConfig::default(), Sensing::Oracle { distance: None }, 3, true).unwrap();
    for s in (140..300).step_by(6) {
        let t = run.teacher_trail[s]; let l = run.learner_trail[s];
        println!("{s} T {:?} {:?}  L {:?} {:?}", (t.0 as i64, t.1 as i64), m.cell_at(t.0, t.1), (l.0 as i64, l.1 as i64), m.cell_at(l.0,l.1));
    }
}
#[test]
fn elman_fit() {
    use tth_adapters::perception::{Elman, TrainConfig};
    let sim = SimConfig::with_noise(true);
    let (_, seqs) = tth_adapters::khepera::senses::collect_follow_data(1, &sim, &ImitationConfig::default());
    let n: usize = seqs.iter().map(|s| s.len()).sum();
    let mut counts = [0usize; 4];
    for s in &seqs { for (_, c) in s { counts[*c] += 1; } }
    println!("{} seqs, {n} steps, classes {:?}", seqs.len(), counts);
    for (lr, ep) in [(0.02, 40), (0.005, 80), (0.05, 40)] {
        let mut e = Elman::new(tth_adapters::khepera::senses::TURN_INPUTS, 12, 4, 5);
        e.train(&seqs, &[1.0, 4.0, 4.0, 4.0], TrainConfig { epochs: ep, lr, seed: 3 });
        let mut conf = [[0usize; 4]; 4];
        for s in &seqs {
            let xs: Vec<Vec<f64>> = s.iter().map(|(x, _)| x.clone()).collect();
            for (p, (_, c)) in e.classify_sequence(&xs).iter().zip(s) { conf[*c][*p] += 1; }
        }
        println!("lr {lr} ep {ep}: {:?}", conf);
    }
}
#[test]
fn fig1_trained() {
    let sim = SimConfig::with_noise(true);
    let (senses, _) = tth_adapters::khepera::senses::train_senses(1, &sim);
    let path = format!("{}/../mazes/fig1.maze", env!("CARGO_MANIFEST_DIR"));
    let m = parse_maze(&std::fs::read_to_string(path).unwrap()).unwrap();
    let run = run_imitation(&m, &sim, &ImitationConfig::default(), Sensing::Trained(&senses), 2, true).unwrap();
    let mut t = 0;
    for s in &run.turn_sequences {
        let xs: Vec<Vec<f64>> = s.iter().map(|(x, _)| x.clone()).collect();
        let mut st = senses.turns.start();
        for (x, (_, c)) in xs.iter().zip(s) {
            let p = senses.turns.step(&mut st, x);
            if (780..900).contains(&t) {
                println!("{t} lab {c} p {:?} x {:?}", p.iter().map(|v| (v * 100.0).round() as i64).collect::<Vec<_>>(), x.iter().map(|v| (v * 100.0).round() as i64).collect::<Vec<_>>());
            }
            t += 1;
        }
    }
    let tt = run.teacher_trail[150]; let ll = run.learner_trail[150];
    println!("T {:?} L {:?}", tt, ll);
}
