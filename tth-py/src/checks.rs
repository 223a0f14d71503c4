//! The limits the bindings hold a network's settings to, the command line's own
//! (`tth_input::Limits::DEFAULT`): at most 1,024 inputs and 1,024 outputs, checked
//! before anything is allocated (so `Tth(inputs=1048576, outputs=1048576)` is refused, not a
//! panic allocating terabytes), and a unit cap of 1,000 high-level units unless the
//! configuration sets a lower one (as `tth fit --max-units`).

use crate::errors;
use pyo3::prelude::*;
use tth_core::{GrowthConfig, Tth, TthConfig};
use tth_input::Limits;

/// The limits of the command line.
const LIMITS: Limits = Limits::DEFAULT;

/// `config` within the limits, with the unit cap applied.
pub fn network_config(mut config: TthConfig) -> PyResult<TthConfig> {
    check_widths(config.inputs, config.outputs)?;
    config.growth = LIMITS.cap_growth(config.growth);
    Ok(config)
}

/// Growth parameters with the unit cap applied.
pub fn growth(growth: GrowthConfig) -> GrowthConfig {
    LIMITS.cap_growth(growth)
}

/// A network read back from bytes, within the same limits, its unit cap applied.
pub fn network(net: &mut Tth) -> PyResult<()> {
    check_widths(net.inputs(), net.outputs())?;
    if net.high_level_units() > LIMITS.max_units {
        return Err(errors::InputError::new_err(format!(
            "the network has {} high-level units, over the limit of {}",
            net.high_level_units(),
            LIMITS.max_units
        )));
    }
    net.set_growth(growth(net.config().growth.clone()))
        .map_err(errors::engine)
}

fn check_widths(inputs: usize, outputs: usize) -> PyResult<()> {
    for (what, n) in [("inputs", inputs), ("outputs", outputs)] {
        if n > LIMITS.max_width {
            return Err(errors::ConfigError::new_err(format!(
                "`{what}` is {n}, over the limit of {} (the command line's --max-width)",
                LIMITS.max_width
            )));
        }
    }
    Ok(())
}
