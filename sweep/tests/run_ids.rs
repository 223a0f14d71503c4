//! A run's id is the hash of its entry's text as the code that made the id printed it. The
//! learner settings gained `retry_statistics` (imitation's and the continual learner's) after
//! ids were first made; a setting that leaves them off prints them `null`, and the id leaves
//! that out, so such a run keeps the id it had before the field existed. The entry here is a
//! `tabular` pair under the paper's rule as the sweep printed it before the field (the text
//! of today's record with its two `,"retry_statistics":null` taken out); its id then was the
//! FNV-1a of that text, 02579889cb1d8996 (today's text with the fields hashes to
//! e3bfc49528dd97d2, the id the sweep gave it between the field's arrival and this change).
//! The continual learner's settings then gained `keep_followed` and `cut_detours` (on by
//! default), which the text prints, so such old entries have new ids after all. Bootstrapping
//! gained `retry_statistics` too, left out of the id the same way when off.

use tth_core::StatisticsMode;
use tth_core::envelope::fnv1a64;
use tth_sweep::plan::RunEntry;

const BEFORE: &str = include_str!("data/entry_before_retry_statistics.json");

#[test]
fn a_setting_left_off_is_left_out_of_the_id() {
    let text = BEFORE.trim_end();
    let entry: RunEntry = serde_json::from_str(text).unwrap();
    assert_eq!(entry.learner.phases.imitation.retry_statistics, None);
    assert_eq!(entry.learner.phases.continual.retry_statistics, None);
    assert_eq!(entry.learner.phases.bootstrap.retry_statistics, None);
    // Today's text spells the fields, `null`: the id is the hash of it without them.
    let now = serde_json::to_string(&entry).unwrap();
    assert_eq!(now.matches(",\"retry_statistics\":null").count(), 3);
    let without = now.replace(",\"retry_statistics\":null", "");
    assert_eq!(entry.id(), format!("{:016x}", fnv1a64(without.as_bytes())));
    assert_eq!(
        format!("{:016x}", fnv1a64(text.as_bytes())),
        "02579889cb1d8996"
    );
    // The continual learner's settings have since gained `keep_followed` (off) and
    // `cut_detours` (on by default, a change of behaviour), both printed: the entry read
    // from before them is another run now and has another id than 02579889cb1d8996.
    assert!(now.contains("\"keep_followed\":false") && now.contains("\"cut_detours\":true"));
    assert_ne!(entry.id(), "02579889cb1d8996");
}

#[test]
fn a_setting_that_uses_them_has_an_id_of_its_own() {
    let entry: RunEntry = serde_json::from_str(BEFORE.trim_end()).unwrap();
    let mut imitation = entry.clone();
    imitation.learner.phases.imitation.retry_statistics = Some(StatisticsMode::OnChange);
    let mut continual = entry.clone();
    continual.learner.phases.continual.retry_statistics = Some(StatisticsMode::OnChange);
    let mut bootstrap = entry.clone();
    bootstrap.learner.phases.bootstrap.retry_statistics = Some(StatisticsMode::OnChange);
    let ids = [entry.id(), imitation.id(), continual.id(), bootstrap.id()];
    for (i, a) in ids.iter().enumerate() {
        for b in &ids[i + 1..] {
            assert_ne!(a, b);
        }
    }
    // A setting on is hashed as printed.
    let text = serde_json::to_string(&imitation).unwrap();
    assert_eq!(
        imitation.id(),
        format!(
            "{:016x}",
            fnv1a64(text.replace(",\"retry_statistics\":null", "").as_bytes())
        )
    );
}

#[test]
fn a_name_that_spells_the_field_is_hashed_as_it_is() {
    let mut entry: RunEntry = serde_json::from_str(BEFORE.trim_end()).unwrap();
    entry.learner.name = ",\"retry_statistics\":null".into();
    let text = serde_json::to_string(&entry).unwrap();
    // The name's quotes are escaped in the text, so only the two settings are left out.
    let expected = text.replace(",\"retry_statistics\":null", "");
    assert!(expected.contains("\"name\":\",\\\"retry_statistics\\\":null\""));
    assert_eq!(entry.id(), format!("{:016x}", fnv1a64(expected.as_bytes())));
}
