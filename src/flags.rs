//! Values of flags that clap checks as it parses them (a bad one is exit code 2 with clap's
//! message naming the flag), so that no command checks its numbers by hand.

/// A finite number above zero (a tolerance).
pub fn positive(text: &str) -> Result<f64, String> {
    number(text).and_then(|v| {
        if v > 0.0 {
            Ok(v)
        } else {
            Err(format!("must be a positive number, got {v}"))
        }
    })
}

/// A finite number of at least zero (a pruning tolerance).
pub fn non_negative(text: &str) -> Result<f64, String> {
    number(text).and_then(|v| {
        if v >= 0.0 {
            Ok(v)
        } else {
            Err(format!("must be a non-negative number, got {v}"))
        }
    })
}

fn number(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(v) => Err(format!("must be a finite number, got {v}")),
        Err(e) => Err(format!("not a number: {e}")),
    }
}
