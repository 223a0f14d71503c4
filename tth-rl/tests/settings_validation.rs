//! The one validation of every learner setting (`PhasesConfig::validate`, issue 22), which
//! `tth paper`, plans and the Python package share: every float finite and in range, every
//! count bounded, the network's size as a product, its widths against the task's.

use tth_rl::phases::PhasesConfig;

/// The field the validation names for `config`, or `None` if it passes.
fn refused(config: &PhasesConfig) -> Option<String> {
    config.validate_for(4, 4).err().map(|e| e.to_string())
}

#[test]
fn the_presets_pass() {
    assert_eq!(refused(&PhasesConfig::paper()), None);
    assert_eq!(refused(&PhasesConfig::robust()), None);
}

#[test]
fn every_setting_the_plan_check_skipped_is_refused() {
    type Edit = fn(&mut PhasesConfig);
    let cases: [(&str, Edit); 12] = [
        ("bootstrap.exploration", |c| {
            c.bootstrap.exploration = tth_rl::ExplorationConfig::EpsilonGreedy { epsilon: f64::NAN }
        }),
        ("bootstrap.tolerance", |c| c.bootstrap.tolerance = f64::NAN),
        ("bootstrap.tolerance", |c| c.bootstrap.tolerance = 0.0),
        ("bootstrap.max_trials", |c| {
            c.bootstrap.max_trials = usize::MAX
        }),
        ("bootstrap.replay", |c| c.bootstrap.replay.passes = 1 << 40),
        ("continual", |c| {
            c.continual.stm_learning_rate = Some(f64::NAN)
        }),
        ("continual", |c| {
            c.continual.search = Some(tth_rl::continual::SearchConfig {
                capacity: 0,
                ..Default::default()
            })
        }),
        ("utilities_growth", |c| c.utilities_growth.sigma = f64::NAN),
        ("imitation", |c| {
            c.imitation.trainer.tolerance = f64::INFINITY
        }),
        ("imitation", |c| c.imitation.restarts = 1000),
        ("adaptation_max_trials", |c| {
            c.adaptation_max_trials = usize::MAX
        }),
        ("network", |c| c.network.learning_rate = f64::NAN),
    ];
    for (field, edit) in cases {
        let mut config = PhasesConfig::paper();
        edit(&mut config);
        let e = refused(&config).unwrap_or_else(|| panic!("{field}: accepted"));
        assert!(e.contains(&format!("`{field}`")), "{field}: {e}");
    }
}

#[test]
fn the_network_is_checked_as_a_product_and_against_the_task() {
    let mut config = PhasesConfig::paper();
    // Each width within the engine's limit, the product 8.8 TB of weights.
    config.network.inputs = 1 << 20;
    config.network.outputs = 1 << 20;
    let e = config.validate().unwrap_err().to_string();
    assert!(e.contains("1099511627776 weights"), "{e}");
    let e = refused(&config).unwrap();
    assert!(
        e.contains("the network has 1048576 inputs, the task 4"),
        "{e}"
    );
    let mut config = PhasesConfig::paper();
    config.network.outputs = 3;
    let e = refused(&config).unwrap();
    assert!(e.contains("the network has 3 outputs, the task 4"), "{e}");
}
