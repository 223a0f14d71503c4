//! The paper's figures on the decision-level tasks with the paper's preset (`--preset paper`):
//! Fig. 2 (imitation), Fig. 3 (bootstrapping), Fig. 6 (adaptation), and what the high-level
//! units are needed for.

use super::*;
use tth_rl::phases::{adaptation_phase, bootstrap_phase, imitation_phase};
use tth_rl::record::median_trials;
use tth_rl::rng::stream;
use tth_rl::tabular::TabularQ;
use tth_rl::{Environment, Episode, Learner, QConfig, Rng, Trial};

const FIG3: [f64; 7] = [0.57, 0.62, 0.69, 0.75, 0.83, 0.91, 1.00];
const FIG6: [f64; 8] = [0.52, 0.57, 0.62, 0.69, 0.75, 0.83, 0.91, 1.00];

fn assert_close(measured: &[f64], published: &[f64], what: &str) {
    assert_eq!(measured.len(), published.len(), "{what}: {measured:?}");
    for (t, (m, p)) in measured.iter().zip(published).enumerate() {
        assert!(
            (m - p).abs() <= 0.02,
            "{what}, t={}: {m:.3} vs {p}: {measured:?}",
            t + 1
        );
    }
}

#[test]
fn imitation_reproduces_fig2_in_13_epochs_with_3_units() {
    let config = PhasesConfig::paper();
    let mut env = PathEnv::new(PathTask::fig1());
    let (net, imitation) =
        imitation_phase(&mut env, &PathTask::fig1().demonstration(), &config).unwrap();
    assert!(imitation.train.converged);
    assert_eq!(imitation.train.epochs, 13);
    assert_eq!(net.high_level_units(), 3);
    assert!(
        imitation.rollout.solved(),
        "the imitated net follows the teacher's path"
    );
}

#[test]
fn bootstrapping_reproduces_fig3() {
    // The paper's default replays nothing: no experience, no lessons, no kept successes and no
    // search in the continual learner (Figs. 3 and 6 are reproduced without them).
    let config = PhasesConfig::paper();
    assert!(config.bootstrap.replay.is_off());
    assert!(config.continual.search.is_none() && config.continual.successes_kept <= 1);
    let (outcome, report) = run_paper(&PathTask::fig1(), &PathTask::fig5(), &config, 1).unwrap();
    let boot = &outcome.bootstrap;
    let trials = boot.converged_at.expect("Q-learning converged");
    // The paper: "converges very quickly in less than 15 trials".
    assert!(trials < 15, "{trials} trials");
    assert_eq!(
        boot.log.units().first(),
        Some(&3),
        "3 units after imitation"
    );
    assert_eq!(
        report.bootstrap.high_level_units, 5,
        "exactly 2 units added"
    );
    assert!(boot.rollout.solved());
    assert_close(&boot.rollout.chosen_utilities(), &FIG3, "Fig. 3");
    // Lin's rule leaves the actions not taken alone: move_forward at steps 3 and 6 is negative,
    // as in the paper (-0.43 there).
    assert!(boot.rollout.rows[2].outputs[0] < -0.2 && boot.rollout.rows[5].outputs[0] < -0.2);
}

#[test]
fn continual_learner_reproduces_fig6_over_20_seeds() {
    let mut counts = Vec::new();
    for seed in 1..=20 {
        let (outcome, report) = run_paper(
            &PathTask::fig1(),
            &PathTask::fig5(),
            &PhasesConfig::paper(),
            seed,
        )
        .unwrap();
        let adapt = &outcome.adaptation;
        counts.push(adapt.solved_at);
        assert!(adapt.solved_at.is_some(), "seed {seed} never adapted");
        assert_close(
            &adapt.rollout.chosen_utilities(),
            &FIG6,
            &format!("seed {seed}"),
        );
        assert!(
            report.adaptation.solves_original,
            "seed {seed} forgot Fig. 1"
        );
        assert!(adapt.learner.replays().iter().all(|r| r.converged));
    }
    let median = median_trials(&counts).unwrap();
    assert!(median <= 20.0, "median {median} trials: {counts:?}");
}

/// The baseline without context: one utility per sensation cannot solve Fig. 1, because
/// no_light needs move_forward at step 1, turn_right at step 3 and turn_left at step 6.
#[test]
fn memoryless_tabular_q_fails_fig1() {
    let mut env = PathEnv::new(PathTask::fig1());
    // No memoryless deterministic policy solves it: try all 4^4 of them.
    for code in 0..256usize {
        let policy = |s: usize| (code >> (2 * s)) & 3;
        let mut obs = [0.0; 4];
        env.reset(Episode::default(), &mut obs).unwrap();
        let mut reward = 0.0;
        loop {
            let t = env
                .step(policy(tth_rl::explore::argmax(&obs)), &mut obs)
                .unwrap();
            reward += t.reward;
            if t.terminated {
                break;
            }
        }
        assert_eq!(reward, 0.0, "policy {code:08b} solved Fig. 1");
    }
    // And the learner, even when every trial follows the teacher's successful path (the
    // best experience it could get), learns a greedy policy that fails.
    struct Teacher(std::cell::Cell<usize>, Vec<usize>);
    impl tth_rl::Exploration for Teacher {
        fn choose(&self, _: &[f64], _: &mut Rng) -> usize {
            let k = self.0.get();
            self.0.set((k + 1) % self.1.len());
            self.1[k]
        }
    }
    let teacher = Teacher(
        std::cell::Cell::new(0),
        PathTask::fig1()
            .events
            .iter()
            .map(|e| e.action.index())
            .collect(),
    );
    let mut q = TabularQ::new(4, 0.5, QConfig::default(), teacher, stream(1, 9));
    for trial in 1..=200 {
        let r = q.trial(&mut env, Trial::new(trial)).unwrap();
        assert!(r.solved);
    }
    assert!(!q.greedy(&mut env, Episode::default(), 20).unwrap().rewarded);
    // It fails where the context matters: no_light gets one action for all three steps.
    let no_light = Sensation::NoLight.one_hot();
    assert_eq!(
        tth_rl::explore::argmax(&q.utilities(&no_light)),
        Action::TurnLeft.index(),
        "{:?}",
        q.utilities(&no_light)
    );
}

#[test]
fn the_phases_run_on_any_learner_state() {
    // The generic pieces compose by hand the same way the runner does.
    let config = PhasesConfig::paper();
    let mut fig1 = PathEnv::new(PathTask::fig1());
    let mut fig5 = PathEnv::new(PathTask::fig5());
    let demo = PathTask::fig1().demonstration();
    let (mut net, _) = imitation_phase(&mut fig1, &demo, &config).unwrap();
    net.set_growth(config.utilities_growth.clone()).unwrap();
    let (net, boot) = bootstrap_phase(net, &mut fig1, &demo, &config.bootstrap, 3).unwrap();
    assert!(boot.converged_at.is_some());
    let lesson = boot.lesson(&demo);
    let adapt = adaptation_phase(
        net.clone(),
        &mut fig5,
        &mut [&mut fig1],
        lesson.clone(),
        &config,
        3,
    )
    .unwrap();
    assert_eq!(adapt.solves_earlier, vec![true]);
    // Same seed, same result.
    let again = adaptation_phase(net, &mut fig5, &mut [&mut fig1], lesson, &config, 3).unwrap();
    assert_eq!(adapt.log, again.log);
    assert_eq!(adapt.learner, again.learner);
}

/// Golden: seed 1's whole run with the paper's preset, as `tth paper --env abstract
/// --trial-rule no-progress --preset paper --seed 1` prints it. If a change of the learners
/// moves these on purpose, regenerate with that command and update the numbers (the published
/// figures above must still hold).
#[test]
fn golden_seed_1() {
    let (_, report) = run_paper(
        &PathTask::fig1(),
        &PathTask::fig5(),
        &PhasesConfig::paper(),
        1,
    )
    .unwrap();
    assert_eq!(report.imitation.epochs, 13);
    assert_eq!(report.bootstrap.trials, 14);
    assert_eq!(
        report.bootstrap.units,
        [3, 3, 4, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5]
    );
    assert_eq!(report.adaptation.trials, 9);
    assert_eq!(
        report.adaptation.high_level_units, 5,
        "no new unit, as in the paper"
    );
    assert_eq!(report.adaptation.replays.len(), 1);
    let round = |v: &[f64]| {
        v.iter()
            .map(|x| (x * 100.0).round() / 100.0)
            .collect::<Vec<_>>()
    };
    assert_eq!(
        round(&report.bootstrap.chosen_utilities),
        [0.57, 0.62, 0.69, 0.75, 0.83, 0.91, 1.0]
    );
    assert_eq!(
        round(&report.adaptation.chosen_utilities),
        [0.52, 0.57, 0.62, 0.69, 0.75, 0.83, 0.91, 1.0]
    );
}

/// The fewest units for the paper's tasks (`tth_rl::fewest`, its default search): Fig. 1's
/// exact utilities (Fig. 3) fit with 4 high-level units, one fewer than the paper's network
/// ends bootstrapping with (5); Fig. 1 and Fig. 5 together (Fig. 6, Fig. 5's utilities along
/// the stretch both share) with 4 too, so the paper's adaptation adds none over a network one
/// unit larger than needed. No capped attempt at 3 fitted: 4 is the smallest found, an upper
/// bound on the true minimum.
#[test]
fn the_fewest_units_for_fig1_and_fig5() {
    use tth_rl::fewest::{FewestConfig, fewest_units, sequence_utilities};
    let config = FewestConfig::default();
    let (fig1, fig5) = (
        PathTask::fig1().demonstration(),
        PathTask::fig5().demonstration(),
    );
    let alone = fewest_units(std::slice::from_ref(&fig1), &config);
    assert_eq!((alone.units, alone.fitted), (Some(4), true), "{alone:?}");
    let both = fewest_units(&[fig1.clone(), fig5.clone()], &config);
    assert_eq!((both.units, both.fitted), (Some(4), true), "{both:?}");
    // Fig. 6's utilities are what the pair is fitted to on Fig. 5, and Fig. 1 keeps its own
    // after the corridors part (its stop at light_ahead is worth 1).
    let u = sequence_utilities(&[fig1, fig5], config.gamma);
    let fig5_u: Vec<f64> = u[1].iter().map(|s| s.utility).collect();
    assert_close(&fig5_u, &FIG6, "Fig. 6's targets");
    assert_eq!(u[0][6].utility, 1.0);
    assert!((u[0][5].utility - 0.91f64.powi(2)).abs() < 1e-12);
}
