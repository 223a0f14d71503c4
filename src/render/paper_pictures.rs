//! The pictures of a simulated paper run: each phase's maze with the robots' trajectories,
//! each phase's network diagram, and the learning curves of reward and units against trials.

use super::charts::{Chart, Series};
use super::network_svg::network_svg;
use tth_core::Tth;
use tth_khepera::paper::PaperRun;
use tth_khepera::svg::{Track, maze_svg};
use tth_maze::Maze;
use tth_maze::{Action, Sensation};

const TEACHER: &str = "#1f5fbf";
const LEARNER: &str = "#d62728";

const MAZE_IMITATION: &str = "maze-1-imitation.svg";
const NETWORK_IMITATION: &str = "network-1-imitation.svg";
const MAZE_BOOTSTRAP: &str = "maze-2-bootstrap.svg";
const NETWORK_BOOTSTRAP: &str = "network-2-bootstrap.svg";
const MAZE_ADAPTATION: &str = "maze-3-adaptation.svg";
const MAZE_ORIGINAL_CHECK: &str = "maze-3-original-check.svg";
const MAZE_DETOUR: &str = "maze-3-adaptation-detour.svg";
const NETWORK_ADAPTATION: &str = "network-3-adaptation.svg";
const LEARNING_CURVES: &str = "learning-curves.svg";

/// The pictures' file names (a command refuses inputs that one of them would overwrite).
pub const NAMES: [&str; 9] = [
    MAZE_IMITATION,
    NETWORK_IMITATION,
    MAZE_BOOTSTRAP,
    NETWORK_BOOTSTRAP,
    MAZE_ADAPTATION,
    MAZE_ORIGINAL_CHECK,
    MAZE_DETOUR,
    NETWORK_ADAPTATION,
    LEARNING_CURVES,
];

/// Every picture of the run as (file name, SVG text); phases not yet run are left out.
pub fn paper_pictures(state: &PaperRun, original: &Maze, changed: &Maze) -> Vec<(String, String)> {
    let a = &state.apprenticeship;
    let following = [
        Track {
            label: "teacher",
            colour: TEACHER,
            points: &a.teacher_trail,
        },
        Track {
            label: "learner following",
            colour: LEARNER,
            points: &a.learner_trail,
        },
    ];
    let mut pictures = vec![(MAZE_IMITATION.to_string(), maze_svg(original, &following))];
    let run = &state.run;
    let t = &state.trails;
    if let Some((net, _)) = &run.imitation {
        pictures.push((NETWORK_IMITATION.into(), diagram(net)));
    }
    if let Some((net, _)) = &run.bootstrap {
        let label = "learner alone, greedy";
        pictures.push(learner_in(
            MAZE_BOOTSTRAP,
            original,
            label,
            &t.after_bootstrap,
        ));
        pictures.push((NETWORK_BOOTSTRAP.into(), diagram(net)));
    }
    if let Some(adaptation) = &run.adaptation {
        let ltm = "learner, long-term memory";
        pictures.push(learner_in(
            MAZE_ADAPTATION,
            changed,
            ltm,
            &t.after_adaptation,
        ));
        let back = "learner back in the original maze";
        pictures.push(learner_in(
            MAZE_ORIGINAL_CHECK,
            original,
            back,
            &t.original_check,
        ));
        if !t.adaptation_detour.is_empty() {
            let label = format!(
                "a rewarded adaptation trial with a detour ({} decisions)",
                t.detour_decisions
            );
            pictures.push(learner_in(
                MAZE_DETOUR,
                changed,
                &label,
                &t.adaptation_detour,
            ));
        }
        pictures.push((NETWORK_ADAPTATION.into(), diagram(adaptation.learner.ltm())));
    }
    if let Some(chart) = learning_curves(state) {
        pictures.push((LEARNING_CURVES.into(), chart.to_svg()));
    }
    pictures
}

/// The picture `name`: the learner's one trajectory through `maze`.
fn learner_in(name: &str, maze: &Maze, label: &str, points: &[(f64, f64)]) -> (String, String) {
    let track = Track {
        label,
        colour: LEARNER,
        points,
    };
    (name.to_string(), maze_svg(maze, &[track]))
}

/// The network in the paper's style, with the paper's unit names.
fn diagram(net: &Tth) -> String {
    let inputs: Vec<String> = Sensation::ALL
        .iter()
        .map(|s| s.name().to_string())
        .collect();
    let outputs: Vec<String> = Action::ALL.iter().map(|a| a.name().to_string()).collect();
    network_svg(&net.export(), &inputs, &outputs)
}

/// Reward and high-level units after every trial, bootstrapping then adaptation on one axis.
fn learning_curves(state: &PaperRun) -> Option<Chart> {
    let (_, boot) = state.run.bootstrap.as_ref()?;
    let mut reward = Vec::new();
    let mut units = Vec::new();
    let mut trial = 0.0;
    let logs = std::iter::once(&boot.log).chain(state.run.adaptation.as_ref().map(|a| &a.log));
    for log in logs {
        for (r, u) in log.rewards().into_iter().zip(log.units()) {
            trial += 1.0;
            reward.push((trial, r));
            units.push((trial, u as f64));
        }
    }
    let switch = boot.log.len() as f64 + 0.5;
    Some(Chart {
        title: format!(
            "Learning curves (trials 1-{} bootstrapping, then the changed maze)",
            switch.floor()
        ),
        x_label: "trial".into(),
        y_label: "reward / high-level units".into(),
        series: vec![
            Series {
                label: "reward".into(),
                colour: "#2ca02c",
                points: reward,
            },
            Series {
                label: "high-level units".into(),
                colour: LEARNER,
                points: units,
            },
        ],
    })
}
