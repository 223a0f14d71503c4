//! The limits `tth sweep` takes: the file limits, as every command; not `--max-units`,
//! which it refuses with the reason and exit code 2 whatever its value (a run's unit cap is
//! part of the run and its id, so a plan sets it in its learners' growth tables, and the
//! records count what it refused).

mod common;

use common::{scratch, tth};

const PLAN: &str = "name = \"limits\"\nseeds = [1]\n\
     [[generated]]\nkinds = [\"corners\"]\nevents = [6]\nseeds = [24]\nchanges = [\"start\"]\n\
     [[learners]]\nname = \"continual\"\n";

fn plan(name: &str, extra: &str) -> (String, String) {
    let dir = scratch(name);
    let plan = dir.join("limits.toml");
    std::fs::write(&plan, format!("{PLAN}{extra}")).unwrap();
    (
        plan.display().to_string(),
        dir.join("out").display().to_string(),
    )
}

#[test]
fn max_units_is_refused_with_the_reason_and_nothing_runs() {
    let (plan, out) = plan("sweep-max-units", "");
    for value in ["5", "1000", "0", "lots"] {
        let run = tth(&["sweep", &plan, "--out", &out, "--max-units", value]);
        assert_eq!(run.status.code(), Some(2), "--max-units {value}");
        let err = String::from_utf8_lossy(&run.stderr);
        assert!(
            err.contains("tth sweep takes no --max-units: a run's unit cap is part of the run"),
            "{err}"
        );
        assert!(err.contains("max_units = N"), "{err}");
        assert!(!std::path::Path::new(&out).join("runs.jsonl").exists());
    }
    let help = tth(&["sweep", "--help"]);
    let text = String::from_utf8_lossy(&help.stdout);
    assert!(
        text.contains("--max-file-mib") && !text.contains("--max-units"),
        "{text}"
    );
}

#[test]
fn the_file_limits_still_apply() {
    let (plan, out) = plan("sweep-file-limits", "");
    let run = tth(&["sweep", &plan, "--out", &out, "--max-file-mib", "0"]);
    assert_eq!(run.status.code(), Some(2));
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(
        err.contains("over the limit of 0 (raise it with --max-file-mib)"),
        "{err}"
    );
    let run = tth(&["sweep", &plan, "--out", &out, "--max-file-mib", "-1"]);
    assert_eq!(run.status.code(), Some(2));
}

#[test]
fn a_plan_sets_its_own_cap_and_the_records_count_what_it_refused() {
    // The cap where the refusal says to put it; the step rule named too, since a
    // `phases.network` table starts from the engine's defaults.
    let (plan, out) = plan(
        "sweep-plan-cap",
        "[learners.phases.network]\nstep_size = \"stable\"\n\
         [learners.phases.network.growth]\nmax_units = 1\n\
         [learners.phases.utilities_growth]\nmax_units = 1\n",
    );
    let run = tth(&["sweep", &plan, "--out", &out, "--threads", "1"]);
    common::succeeded(&run);
    let text = std::fs::read_to_string(std::path::Path::new(&out).join("runs.jsonl")).unwrap();
    let record: serde_json::Value = serde_json::from_str(text.lines().next().unwrap()).unwrap();
    let stages = record["stages"].as_array().unwrap();
    assert!(
        stages.iter().all(|s| s["units"].as_u64() <= Some(1)),
        "{stages:?}"
    );
    assert!(
        stages.last().unwrap()["refused_growth"].as_u64() > Some(0),
        "{stages:?}"
    );
}
