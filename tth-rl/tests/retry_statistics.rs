//! Growth statistics escalated on the learner's own evidence: an imitation attempt that ends
//! without converging is followed by restarts with on-change statistics
//! (`ImitationConfig::retry_statistics`), so that a conflict met once per sequence, which
//! every-step statistics dilute until the growth test never sees it, grows its units.

use tth_core::{StatisticsMode, StepSize, TthConfig};
use tth_rl::imitation::{
    AttemptEnd, DemoStep, Demonstration, ImitationConfig, imitate_with_control,
};

fn one_hot(i: usize) -> Vec<f64> {
    (0..4).map(|j| f64::from(u8::from(i == j))).collect()
}

/// Thirteen events over three sensations, each sensation met several times with different
/// actions: what decides is the history, which only high-level units can see.
fn demonstration() -> Demonstration {
    let events = [
        (1, 3),
        (2, 0),
        (0, 3),
        (1, 2),
        (1, 1),
        (0, 1),
        (2, 2),
        (1, 0),
        (2, 1),
        (1, 3),
        (0, 1),
        (1, 1),
        (0, 1),
    ];
    Demonstration {
        steps: events
            .iter()
            .map(|&(s, a)| DemoStep {
                observation: one_hot(s),
                action: a,
            })
            .collect(),
    }
}

#[test]
fn an_imitation_that_does_not_converge_restarts_with_on_change_statistics() {
    // The robust preset's network with the paper's every-step statistics.
    let fresh = TthConfig {
        step_size: StepSize::Normalised,
        ..TthConfig::default()
    }
    .build()
    .unwrap();
    assert_eq!(fresh.config().growth.statistics, StatisticsMode::EveryStep);
    let demo = [demonstration()];
    let plain = ImitationConfig::default();
    let (_, report, attempts) = imitate_with_control(&fresh, &demo, &plain).unwrap();
    // Every-step statistics: no attempt of four converges.
    assert_eq!(attempts.len(), 4);
    assert!(attempts.iter().all(|a| a.end == AttemptEnd::NotConverged));
    assert!(!report.unwrap().converged);

    let retry = ImitationConfig {
        retry_statistics: Some(StatisticsMode::OnChange),
        ..plain
    };
    let (net, report, escalated) = imitate_with_control(&fresh, &demo, &retry).unwrap();
    // The first attempt is the network's own (the same as without the option) ...
    assert_eq!(escalated[0], attempts[0]);
    // ... and the restart, with on-change statistics, converges by growing units.
    assert_eq!(escalated.len(), 2, "{escalated:?}");
    assert_eq!(escalated[1].end, AttemptEnd::Converged);
    let report = report.unwrap();
    assert!(report.converged);
    assert!(net.high_level_units() > 0);
    // The restarts' statistics end with imitation: the network learns on as configured.
    assert_eq!(net.config().growth, fresh.config().growth);
}

#[test]
fn a_demonstration_learned_at_once_never_meets_the_retry_statistics() {
    // Four events, four sensations: no conflict, no restart, the same network either way.
    let demo = [Demonstration {
        steps: (0..4)
            .map(|i| DemoStep {
                observation: one_hot(i),
                action: (i + 1) % 4,
            })
            .collect(),
    }];
    let fresh = TthConfig::default().build().unwrap();
    let plain = ImitationConfig::default();
    let retry = ImitationConfig {
        retry_statistics: Some(StatisticsMode::OnChange),
        ..plain.clone()
    };
    let (a, _, attempts) = imitate_with_control(&fresh, &demo, &plain).unwrap();
    let (b, _, same) = imitate_with_control(&fresh, &demo, &retry).unwrap();
    assert_eq!(attempts.len(), 1);
    assert_eq!(attempts, same);
    assert!(a == b, "the same network with and without the option");
}
