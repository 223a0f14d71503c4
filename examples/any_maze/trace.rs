//! One pair traced trial for trial on the grid and in the simulator (`--trace
//! KIND,EVENTS,SEED,CHANGE`): both runs start from the same demonstration when perception is
//! right and draw from the same seeded streams, so they make the same decisions until one
//! world answers otherwise. Prints the phases' trials side by side, the first decision where
//! the two differ, and how far the simulated robot's odometry strayed from the grid's exact
//! one on the trials both took alike.

use tth_khepera::env::KheperaEnv;
use tth_khepera::paper::{KheperaSetup, follow_teacher};
use tth_khepera::run::grid_timing;
use tth_khepera::senses::{Senses, SensesReport};
use tth_maze::GridEnv;
use tth_maze::family::{Change, Kind, generate_family};
use tth_maze::rule::TrialRule;
use tth_rl::env::{EnvError, Environment, Episode, Odometry, Outcome, Space};
use tth_rl::{PhasedRun, Preset};

/// One reset or step as the learner saw it.
#[derive(Debug, Clone)]
struct Seen {
    action: Option<usize>,
    observation: Vec<f64>,
    ending: Option<&'static str>,
    pose: Option<Odometry>,
}

/// Every trial (reset to end) an environment ran, tagged with the phase that ran it.
struct Recorder<E> {
    inner: E,
    phase: &'static str,
    trials: Vec<(&'static str, Vec<Seen>)>,
}

impl<E: Environment> Recorder<E> {
    fn new(inner: E) -> Self {
        Recorder {
            inner,
            phase: "",
            trials: Vec::new(),
        }
    }

    fn seen(&self, action: Option<usize>, obs: &[f64]) -> Seen {
        Seen {
            action,
            observation: obs.to_vec(),
            ending: self.inner.ending(),
            pose: self.inner.odometry(),
        }
    }
}

impl<E: Environment> Environment for Recorder<E> {
    fn observation_space(&self) -> Space {
        self.inner.observation_space()
    }
    fn action_space(&self) -> Space {
        self.inner.action_space()
    }
    fn start_states(&self) -> usize {
        self.inner.start_states()
    }
    fn reset(&mut self, episode: Episode, observation: &mut [f64]) -> Result<(), EnvError> {
        self.inner.reset(episode, observation)?;
        let first = self.seen(None, observation);
        self.trials.push((self.phase, vec![first]));
        Ok(())
    }
    fn step(&mut self, action: usize, observation: &mut [f64]) -> Result<Outcome, EnvError> {
        let outcome = self.inner.step(action, observation)?;
        let seen = self.seen(Some(action), observation);
        if let Some((_, t)) = self.trials.last_mut() {
            t.push(seen);
        }
        Ok(outcome)
    }
    fn ending(&self) -> Option<&'static str> {
        self.inner.ending()
    }
    fn odometry(&self) -> Option<Odometry> {
        self.inner.odometry()
    }
}

type Pair<E> = (Recorder<E>, Recorder<E>);

/// Runs the phases, tagging each environment's trials with the phase that ran them.
fn run_phases<E: Environment>(run: &mut PhasedRun, envs: &mut Pair<E>) -> Option<String> {
    while let Some(phase) = run.next_phase() {
        envs.0.phase = phase.name();
        envs.1.phase = phase.name();
        if let Err(e) = run.advance(&mut envs.0, &mut envs.1) {
            return Some(format!("{}: {e}", phase.name()));
        }
    }
    None
}

fn summary(t: &[Seen]) -> String {
    let last = t.last().expect("a trial has its reset");
    format!("{:>3} {}", t.len() - 1, last.ending.unwrap_or("-"))
}

/// The pose error of a simulated trial against the grid's same trial (in cells), at its
/// decisions while both took the same actions.
fn pose_error(grid: &[Seen], sim: &[Seen], cell_mm: f64) -> f64 {
    let mut worst: f64 = 0.0;
    for (g, s) in grid.iter().zip(sim) {
        if g.action != s.action {
            break;
        }
        if let (Some(g), Some(s)) = (g.pose, s.pose) {
            worst = worst.max((g.x - s.x / cell_mm).hypot(g.y - s.y / cell_mm));
        }
    }
    worst
}

/// The largest distance of a trial's odometry heading from the nearest quarter turn, in
/// degrees (at a decision the robot faces along a corridor, and every corridor is at a
/// quarter turn from the start's).
fn heading_drift(trial: &[Seen]) -> f64 {
    let quarter = std::f64::consts::FRAC_PI_2;
    trial
        .iter()
        .filter_map(|s| s.pose)
        .map(|p| {
            (p.heading - (p.heading / quarter).round() * quarter)
                .abs()
                .to_degrees()
        })
        .fold(0.0, f64::max)
}

/// The first decision at which two trials differ, described.
fn first_difference(grid: &[Seen], sim: &[Seen], cell_mm: f64) -> Option<String> {
    let at = (0..grid.len().max(sim.len())).find(|&k| match (grid.get(k), sim.get(k)) {
        (Some(g), Some(s)) => {
            g.action != s.action || g.observation != s.observation || g.ending != s.ending
        }
        _ => true,
    })?;
    let show = |s: Option<&Seen>, scale: f64| match s {
        None => "(trial over)".to_string(),
        Some(s) => format!(
            "action {:?} -> obs {:?} ending {:?} pose {}",
            s.action,
            s.observation,
            s.ending,
            s.pose.map_or("-".into(), |p| format!(
                "({:.2}, {:.2}, {:.0} deg)",
                p.x / scale,
                p.y / scale,
                p.heading.to_degrees()
            ))
        ),
    };
    let before = at.saturating_sub(1);
    Some(format!(
        "step {at}, after step {before}:\n    grid {}\n    sim  {}\n  then:\n    grid {}\n    sim  {}",
        show(grid.get(before), 1.0),
        show(sim.get(before), cell_mm),
        show(grid.get(at), 1.0),
        show(sim.get(at), cell_mm)
    ))
}

/// Each maze's trials on the grid and in the simulator, side by side, and the first
/// difference.
fn print_comparison<E: Environment>(g: &Pair<E>, s: &Pair<KheperaEnv>, cell_mm: f64) {
    for (name, grid, sim) in [
        ("original", &g.0.trials, &s.0.trials),
        ("changed", &g.1.trials, &s.1.trials),
    ] {
        println!("{name} maze: grid {} trials, sim {}", grid.len(), sim.len());
        let mut differed = false;
        for (i, (gt, st)) in grid.iter().zip(sim.iter()).enumerate() {
            let mark = if gt.1.len() == st.1.len()
                && gt.1.iter().zip(&st.1).all(|(a, b)| a.action == b.action)
            {
                " "
            } else {
                "*"
            };
            println!(
                "  {i:>3} {:<10} grid {} | sim {} {mark} odometry off by {:.2} cells, heading {:.0} deg off a quarter turn",
                gt.0,
                summary(&gt.1),
                summary(&st.1),
                pose_error(&gt.1, &st.1, cell_mm),
                heading_drift(&st.1)
            );
            if !differed && let Some(d) = first_difference(&gt.1, &st.1, cell_mm) {
                println!("      first difference, {d}");
                differed = true;
            }
        }
    }
}

/// Traces one pair and prints the comparison.
pub fn trace(
    spec: &str,
    senses: &(Senses, SensesReport),
    setup: &KheperaSetup,
    preset: Preset,
) -> Result<(), String> {
    let parts: Vec<&str> = spec.split(',').collect();
    let [kind, events, seed, change] = parts[..] else {
        return Err(format!(
            "--trace wants KIND,EVENTS,SEED,CHANGE, not `{spec}`"
        ));
    };
    let kind = Kind::from_name(kind).ok_or(format!("no kind `{kind}`"))?;
    let events: usize = events.parse().map_err(|_| format!("events `{events}`"))?;
    let seed: u64 = seed.parse().map_err(|_| format!("seed `{seed}`"))?;
    let change = Change::ALL
        .into_iter()
        .find(|c| c.name() == change)
        .ok_or(format!("no change `{change}`"))?;
    let fam = generate_family(kind, events, seed).map_err(|e| e.to_string())?;
    let (original, changed) = (&fam.original, fam.get(Some(change)));
    let cell_mm = original.cell_mm;
    let timing = |m: &tth_maze::Maze| grid_timing(&setup.sim, m.cell_mm);
    let grid = |m: &tth_maze::Maze| GridEnv::new(m.clone(), TrialRule::Paper, timing(m));
    let mut g = (Recorder::new(grid(original)), Recorder::new(grid(changed)));
    let demo = tth_path::PathTask::from_maze(original)
        .ok_or("the original maze is not solvable")?
        .demonstration();
    let mut grid_run = PhasedRun::new(demo, preset.config(), seed);
    let grid_error = run_phases(&mut grid_run, &mut g);
    let a = follow_teacher(original, setup, senses.0.clone(), senses.1, seed)
        .map_err(|e| e.to_string())?;
    let paper = crate::runs::paper_run(original, changed, &a, setup, seed, preset);
    let worlds = paper.worlds(setup).map_err(|e| e.to_string())?;
    let mut s: Pair<KheperaEnv> = (
        Recorder::new(worlds.original),
        Recorder::new(worlds.changed),
    );
    let mut sim_run = paper.run;
    let sim_error = run_phases(&mut sim_run, &mut s);
    println!(
        "{} {} events seed {seed}, {} moved: grid {}, sim {}",
        kind.name(),
        events,
        change.name(),
        grid_error.as_deref().unwrap_or("ran"),
        sim_error.as_deref().unwrap_or("ran")
    );
    print_comparison(&g, &s, cell_mm);
    Ok(())
}
