//! A `tth paper` run saved after each of its phases, made in a moment, for the tests of the
//! paper checkpoint loader (the fuzz corpus, and the inconsistent checkpoints of the binary's
//! tests).
#![allow(dead_code)]

use tth_khepera::env::EnvConfig;
use tth_khepera::follower::Event;
use tth_khepera::paper::{Apprenticeship, MazeText, PaperRun, Trails};
use tth_khepera::senses::SavedSenses;
use tth_path::PathTask;
use tth_path::env::PathEnv;
use tth_rl::{PhasedRun, PhasesConfig};

/// The run after each of its phases: the perception networks the shipped ones (the loader
/// checks their shapes, not their skill), the recorded events
/// the Fig. 1 task's, and the phases run on the decision-level tasks instead of the simulator
/// (the saved run has the same parts either way).
pub fn paper_runs() -> Vec<PaperRun> {
    let fig1 = PathTask::fig1();
    let events: Vec<Event> = fig1
        .events
        .iter()
        .map(|e| Event {
            sensation: e.sensation,
            action: e.action,
        })
        .collect();
    let saved =
        SavedSenses::from_json(include_str!("../../data/perception/ksim-seed1.json")).unwrap();
    let trail = vec![(40.0, 40.0), (120.0, 40.0), (120.5, 160.25)];
    let apprenticeship = Apprenticeship {
        senses: saved.senses,
        senses_report: saved.report,
        truth: events.clone(),
        events,
        reached_goal: true,
        teacher_trail: trail.clone(),
        learner_trail: trail.clone(),
        follow_error_mm: (2.0, 9.5),
    };
    let config = PhasesConfig::default();
    let mut state = PaperRun {
        maze: MazeText::new("mazes/fig1.maze", include_str!("../../mazes/fig1.maze")),
        changed: MazeText::new("mazes/fig5.maze", include_str!("../../mazes/fig5.maze")),
        run: PhasedRun::new(apprenticeship.demonstration(), config, 1),
        apprenticeship,
        trails: Trails::default(),
        env: EnvConfig::default(),
    };
    let (mut original, mut changed) = (PathEnv::new(fig1), PathEnv::new(PathTask::fig5()));
    let mut runs = Vec::new();
    while state
        .run
        .advance(&mut original, &mut changed)
        .unwrap()
        .is_some()
    {
        state.trails.after_imitation = trail.clone();
        runs.push(state.clone());
    }
    runs
}
