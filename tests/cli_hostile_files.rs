//! Hostile files through the release binary (issue 11): checkpoints with a valid checksum but
//! inconsistent content, a configuration that overflowed, files far over the limits, and the
//! details of messages. Every one is refused with exit code 2 and one placed message.

mod common;

use common::{reframed, refused, scratch, tth, tth_within};
use std::path::Path;
use std::process::Output;
use std::time::Duration;
use tth_core::Checkpoint;

const FIG2: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/data/fig2.json");

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// bincode's variable-length integer for values of 2^32 and up.
fn varint_u64(v: u64) -> Vec<u8> {
    let mut b = vec![0xfd];
    b.extend_from_slice(&v.to_le_bytes());
    b
}

#[test]
fn checkpoints_with_inconsistent_content_are_damaged_not_trusted() {
    let dir = scratch("hostile-checkpoint");
    let good = dir.join("good.ckpt");
    let out = tth(&["fit", "--data", FIG2, "--epochs", "5", "--save", s(&good)]);
    assert!(out.status.success(), "{}", stderr(&out));
    let bytes = std::fs::read(&good).unwrap();
    let net = Checkpoint::decode(&bytes).unwrap().network;
    let (rows, cols) = (net.node_count(), net.input_width());
    let payload = &bytes[20..bytes.len() - 8];
    // The weight matrix: rows, columns, the value count, then the values.
    let mut pattern = vec![rows as u8, cols as u8, (rows * cols) as u8];
    pattern.extend_from_slice(&net.weights().get(0, 0).to_le_bytes());
    let at = payload
        .windows(pattern.len())
        .position(|w| w == pattern.as_slice())
        .expect("the weight matrix in the payload");
    let values_end = at + 3 + 8 * rows * cols;
    let with_matrix = |head: Vec<u8>, values: &[u8]| {
        let mut p = payload[..at].to_vec();
        p.extend(head);
        p.extend_from_slice(values);
        p.extend_from_slice(&payload[values_end..]);
        reframed(&bytes, &p)
    };
    let huge = [varint_u64(1 << 32), varint_u64(1 << 32), vec![0]].concat();
    let wide = [vec![0], varint_u64(1 << 62), vec![0]].concat();
    let mut nan = payload[at..values_end].to_vec();
    nan[3..11].copy_from_slice(&f64::NAN.to_le_bytes());
    for (name, content, part) in [
        (
            "huge.ckpt",
            with_matrix(huge, &[]),
            "damaged: matrix of 4294967296x4294967296",
        ),
        (
            "wide.ckpt",
            with_matrix(wide, &[]),
            "damaged: matrix of 0x4611686018427387904",
        ),
        (
            "nan.ckpt",
            with_matrix(Vec::new(), &nan),
            "damaged: the weights hold a non-finite value",
        ),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, &content).unwrap();
        let out = tth_within(
            &["predict", "--model", s(&path), "--data", FIG2],
            Duration::from_secs(20),
        );
        refused(&out, &format!("{}: ", s(&path)), part);
    }
}

#[test]
fn an_overflowing_initial_weight_range_is_a_placed_error() {
    let dir = scratch("hostile-toml");
    let config = dir.join("wide.toml");
    std::fs::write(
        &config,
        "initial_weights = { uniform = { range = 1e308, seed = 1 } }\n",
    )
    .unwrap();
    let out = tth(&["fit", "--data", FIG2, "--config", s(&config)]);
    refused(
        &out,
        &format!("{}:1:41: ", s(&config)),
        "`initial_weights.range` must be a number from 0 to 1000",
    );
}

#[test]
fn files_over_the_limits_are_refused_before_anything_is_sized_from_them() {
    let dir = scratch("hostile-size");
    // 30,000 inputs and outputs in 180 KB: a network of them would take gigabytes.
    let zeros = vec!["0"; 30_000].join(",");
    let wide = dir.join("wide.json");
    std::fs::write(
        &wide,
        format!("{{\"inputs\": 30000, \"outputs\": 30000,\n \"sequences\": [[{{\"input\": [{zeros}], \"target\": [{zeros}]}}]]}}"),
    )
    .unwrap();
    let out = tth_within(
        &["fit", "--data", s(&wide), "--epochs", "1"],
        Duration::from_secs(20),
    );
    refused(
        &out,
        &format!("{}:1:2: ", s(&wide)),
        "`inputs` is 30000, over the limit of 1024 (raise it with --max-width)",
    );
    // The limit can be raised; the file is then too large for a limit of 0 MiB.
    let out = tth(&[
        "fit",
        "--data",
        s(&wide),
        "--max-width",
        "30000",
        "--max-file-mib",
        "0",
    ]);
    refused(
        &out,
        &format!("{}: ", s(&wide)),
        "over the limit of 0 (raise it with --max-file-mib)",
    );
}

#[test]
fn messages_place_bad_text_in_characters_and_escape_what_they_quote() {
    let dir = scratch("hostile-messages");
    let write = |name: &str, content: &[u8]| {
        let path = dir.join(name);
        std::fs::write(&path, content).unwrap();
        path
    };
    let fit = |path: &Path| tth(&["fit", "--data", s(path), "--epochs", "1"]);
    // Invalid UTF-8: placed at the bad byte.
    let bad = write("latin1.json", b"{\"inputs\": 4,\n \"caf\xe9\": 1}");
    refused(&fit(&bad), &format!("{}:2:6: ", s(&bad)), "not UTF-8 text");
    // A byte-order mark is accepted, in JSON as in mazes and TOML.
    let text = std::fs::read(FIG2).unwrap();
    let bom = write("bom.json", &[b"\xEF\xBB\xBF".as_slice(), &text].concat());
    let out = fit(&bom);
    assert!(out.status.success(), "{}", stderr(&out));
    // The end of the file has a real column.
    let eof = write("eof.json", b"{\"inputs\": 1,\n");
    refused(
        &fit(&eof),
        &format!("{}:2:1: ", s(&eof)),
        "EOF while parsing",
    );
    // An empty list says so plainly, at its key.
    let empty = write(
        "empty.json",
        b"{\"inputs\": 1, \"outputs\": 1, \"sequences\": []}",
    );
    refused(
        &fit(&empty),
        &format!("{}:1:29: ", s(&empty)),
        "`sequences` is empty: there is nothing to learn",
    );
    // Mazes: columns in characters, a BOM accepted, control characters escaped.
    let accents = write(
        "accents.maze",
        "name = é\nheading = ïp\n---\n#####\n#S.G#\n#####\n".as_bytes(),
    );
    let out = tth(&["sim", "--maze", s(&accents)]);
    refused(
        &out,
        &format!("{}:2:11: ", s(&accents)),
        "heading must be north, east, south or west",
    );
    let control = write(
        "control.maze",
        b"\xEF\xBB\xBFname = x\nco\x1b[2Jlour = red\n---\n",
    );
    let out = tth(&["sim", "--maze", s(&control)]);
    refused(
        &out,
        &format!("{}:2:1: ", s(&control)),
        "unknown header key `co\\u{1b}[2Jlour`",
    );
    assert!(!out.stderr.contains(&0x1b), "{}", stderr(&out));
}

#[test]
fn a_task_file_s_invalid_event_is_placed() {
    let dir = scratch("hostile-task");
    let task = dir.join("early.json");
    std::fs::write(
        &task,
        "{\"name\": \"early\", \"events\": [\n  {\"sensation\": \"no_light\", \"action\": \"move_forward\"},\n  {\"sensation\": \"light_left\", \"action\": \"stop\"},\n  {\"sensation\": \"no_light\", \"action\": \"stop\"}]}\n",
    )
    .unwrap();
    let out = tth(&["paper", "--env", "abstract", "--maze", s(&task)]);
    refused(
        &out,
        &format!("{}:3:3: ", s(&task)),
        "event 2: stop before the last event would end the path",
    );
}

#[path = "support/paper_fixture.rs"]
mod paper_fixture;

#[test]
fn a_paper_checkpoint_whose_parts_disagree_is_damaged() {
    use tth_khepera::paper::PaperRun;
    let dir = scratch("hostile-paper-parts");
    let complete = paper_fixture::paper_runs().pop().unwrap();
    let resume = |name: &str, run: &PaperRun| {
        let run_dir = dir.join(name);
        std::fs::create_dir_all(&run_dir).unwrap();
        let path = run_dir.join("checkpoint-3-adaptation.bin");
        std::fs::write(&path, run.to_bytes().unwrap()).unwrap();
        (tth(&["paper", "--resume", s(&run_dir)]), path)
    };
    // As saved, the run is whole: resuming it writes its report.
    let (out, _) = resume("whole", &complete);
    assert!(out.status.success(), "{}", stderr(&out));
    type Change = fn(&mut PaperRun);
    let changes: [(&str, Change, &str); 10] = [
        (
            "learner-config",
            |r| {
                r.run
                    .adaptation
                    .as_mut()
                    .unwrap()
                    .learner
                    .config
                    .ltm_probability = 0.75
            },
            "the continual learner's configuration is not the run's",
        ),
        (
            "bad-config",
            |r| r.run.config.continual.min_probability = 0.9,
            "its configuration: invalid parameter `continual`: min_probability",
        ),
        (
            "demo",
            |r| r.run.demo.steps[0].action = 3,
            "the demonstration is not the events the learner recorded",
        ),
        (
            "phase-order",
            |r| r.run.imitation = None,
            "a phase is saved without the phase before it",
        ),
        (
            "imitation-units",
            |r| r.run.imitation.as_mut().unwrap().1.train.high_level_units += 1,
            "imitation's report does not fit its network",
        ),
        (
            "trial-steps",
            |r| r.run.bootstrap.as_mut().unwrap().1.log.trials[0].step_count = 10_000,
            "bootstrapping's trial record 1 is inconsistent",
        ),
        (
            "trial-units",
            |r| {
                let log = &mut r.run.adaptation.as_mut().unwrap().log;
                log.trials.last_mut().unwrap().high_level_units += 5;
            },
            "adaptation's units after each trial do not lead to its network's",
        ),
        (
            "solved-at",
            |r| {
                let a = r.run.adaptation.as_mut().unwrap();
                a.solved_at = Some(a.log.len() + 5);
            },
            "adaptation was solved at a trial that earned no reward",
        ),
        (
            "rollout",
            |r| r.run.adaptation.as_mut().unwrap().rollout.rows[0].action = 9,
            "adaptation's greedy path does not fit its network",
        ),
        (
            "trail",
            |r| r.trails.after_adaptation = vec![(f64::NAN, 0.0)],
            "a phase's trail has a non-finite point",
        ),
    ];
    for (name, change, what) in changes {
        let mut run = complete.clone();
        change(&mut run);
        let (out, path) = resume(name, &run);
        refused(&out, &format!("{}: damaged: ", s(&path)), what);
        assert!(!path.with_file_name("report.json").exists(), "{name}");
    }
}
