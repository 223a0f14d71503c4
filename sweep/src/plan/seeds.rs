//! Seeds as a plan writes them: a count `n` (seeds 1 to n) or a list of seeds.

use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::{Deserialize, Serialize};

/// The most seeds a count (or a list) may ask for (a typo of a few zeros would otherwise expand to
/// billions of runs).
pub const MAX_SEEDS: u64 = 100_000;

/// A list of seeds, read from `n` or `[a, b, ...]`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Seeds(pub Vec<u64>);

struct SeedsVisitor;

impl<'de> Visitor<'de> for SeedsVisitor {
    type Value = Seeds;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(
            f,
            "a number of seeds (1 to {MAX_SEEDS}) or a list of seeds (non-negative integers)"
        )
    }

    fn visit_i64<E: de::Error>(self, n: i64) -> Result<Seeds, E> {
        if !(1..=MAX_SEEDS as i64).contains(&n) {
            return Err(E::custom(format!(
                "a number of seeds must be from 1 to {MAX_SEEDS}, not {n}"
            )));
        }
        Ok(Seeds((1..=n as u64).collect()))
    }

    fn visit_u64<E: de::Error>(self, n: u64) -> Result<Seeds, E> {
        self.visit_i64(i64::try_from(n).unwrap_or(i64::MAX))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Seeds, A::Error> {
        let mut seeds = Vec::new();
        // A set beside the list: the duplicate check stays linear in the seeds.
        let mut seen = std::collections::HashSet::new();
        while let Some(s) = seq.next_element::<u64>()? {
            if !seen.insert(s) {
                return Err(de::Error::custom(format!("seed {s} is listed twice")));
            }
            if seeds.len() as u64 == MAX_SEEDS {
                return Err(de::Error::custom(format!(
                    "a list of seeds has at most {MAX_SEEDS} seeds"
                )));
            }
            seeds.push(s);
        }
        if seeds.is_empty() {
            return Err(de::Error::custom("the list of seeds is empty"));
        }
        Ok(Seeds(seeds))
    }
}

impl<'de> Deserialize<'de> for Seeds {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Seeds, D::Error> {
        d.deserialize_any(SeedsVisitor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Deserialize)]
    struct Holder {
        seeds: Seeds,
    }

    #[test]
    fn a_count_or_a_list() {
        let h: Holder = toml::from_str("seeds = 3").unwrap();
        assert_eq!(h.seeds.0, vec![1, 2, 3]);
        let h: Holder = toml::from_str("seeds = [7, 2]").unwrap();
        assert_eq!(h.seeds.0, vec![7, 2]);
        for bad in ["seeds = 0", "seeds = [1, 1]", "seeds = []", "seeds = \"x\""] {
            assert!(toml::from_str::<Holder>(bad).is_err(), "{bad}");
        }
    }
}
