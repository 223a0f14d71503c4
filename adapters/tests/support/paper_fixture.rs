//! A `tth paper` run saved after each of its phases, made in a moment, for the tests of the
//! paper checkpoint loader (the fuzz corpus, and the inconsistent checkpoints of the binary's
//! tests).
#![allow(dead_code)]

use tth_adapters::khepera::imitation::Event;
use tth_adapters::khepera::light::LightClassifier;
use tth_adapters::khepera::paper::{Apprenticeship, MazeText, PaperRun, Trails};
use tth_adapters::khepera::senses::{Senses, SensesReport, TURN_INPUTS, TurnDetector};
use tth_adapters::path::PathTask;
use tth_adapters::path::env::PathEnv;
use tth_adapters::perception::elman::Elman;
use tth_adapters::perception::mlp::Mlp;
use tth_rl::{PhasedRun, PhasesConfig};

/// The run after each of its phases: the perception
/// networks untrained (the loader checks their shapes, not their skill), the recorded events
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
    let trail = vec![(40.0, 40.0), (120.0, 40.0), (120.5, 160.25)];
    let apprenticeship = Apprenticeship {
        senses: Senses {
            light: LightClassifier {
                net: Mlp::new(&[8, 6, 4], 1),
            },
            distance: Mlp::new(&[8, 5, 1], 2),
            turns: TurnDetector {
                nets: vec![Elman::new(TURN_INPUTS, 4, 4, 3)],
            },
        },
        senses_report: SensesReport {
            light_accuracy: 0.98,
            distance_mean_error_mm: 1.5,
            distance_max_error_mm: 6.0,
            turn_recall: 1.0,
            false_detections: 0,
            departures: 6,
        },
        truth: events.clone(),
        events,
        reached_goal: true,
        teacher_trail: trail.clone(),
        learner_trail: trail.clone(),
        follow_error_mm: (2.0, 9.5),
    };
    let config = PhasesConfig::default();
    let mut state = PaperRun {
        maze: MazeText::new("mazes/fig1.maze", include_str!("../../../mazes/fig1.maze")),
        changed: MazeText::new("mazes/fig5.maze", include_str!("../../../mazes/fig5.maze")),
        run: PhasedRun::new(apprenticeship.demonstration(), config, 1),
        apprenticeship,
        trails: Trails::default(),
    };
    let (mut original, mut changed) = (PathEnv::new(fig1), PathEnv::new(PathTask::fig5()));
    let mut saved = Vec::new();
    while state
        .run
        .advance(&mut original, &mut changed)
        .unwrap()
        .is_some()
    {
        state.trails.after_imitation = trail.clone();
        saved.push(state.clone());
    }
    saved
}
