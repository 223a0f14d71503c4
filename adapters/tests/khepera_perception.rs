//! Perception networks against ground truth on held-out noisy readings.

use tth_adapters::khepera::SimConfig;
use tth_adapters::khepera::light::train_light;

#[test]
fn light_classifier_is_at_least_99_percent_right_on_held_out_readings() {
    let (_, acc) = train_light(1, &SimConfig::with_noise(true));
    println!("light classifier held-out accuracy: {acc}");
    assert!(acc >= 0.99, "accuracy {acc}");
}
