//! `tth sweep` through the binary: three shards merged give the records of one unsharded run
//! (apart from wall times); a sweep killed mid-run and resumed gives them too, and a torn last
//! line is dropped with a note; a running sweep's folder is locked; rerunning skips what is
//! recorded; a plan that grew runs only its added runs; `--limit` runs the plan's first runs;
//! merge refuses folders of different plans; a bad plan ends with exit code 2 and
//! its file, line and column; the report's figures are the records'.

mod common;

use common::{sweep_records as records, tth};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};
use tth_sweep::record::RunRecord;
use tth_sweep::stats::quantile;
use tth_sweep::store::read_records;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tth-cli-sweep-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn plan(name: &str) -> String {
    format!(
        "{}/tests/data/sweep/{name}.toml",
        env!("CARGO_MANIFEST_DIR")
    )
}

fn ok(out: &std::process::Output) -> String {
    common::succeeded(out);
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn sweep(plan: &str, out: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "sweep",
        plan,
        "--out",
        out.to_str().unwrap(),
        "--threads",
        "2",
    ];
    args.extend_from_slice(extra);
    tth(&args)
}

#[test]
fn three_shards_merged_equal_one_unsharded_sweep_and_the_report_counts_the_records() {
    let small = plan("small");
    let whole = scratch("whole");
    let text = ok(&sweep(&small, &whole, &[]));
    assert!(
        text.contains("72 runs done now, 0 recorded before"),
        "{text}"
    );
    let reference = records(&whole);
    assert_eq!(reference.len(), 72);
    // The same command again runs nothing.
    let again = ok(&sweep(&small, &whole, &[]));
    assert!(
        again.contains("0 runs done now, 72 recorded before"),
        "{again}"
    );

    let shards: Vec<PathBuf> = (0..3).map(|i| scratch(&format!("shard{i}"))).collect();
    let mut sizes = Vec::new();
    for (i, dir) in shards.iter().enumerate() {
        ok(&sweep(&small, dir, &["--shard", &format!("{i}/3")]));
        sizes.push(records(dir).len());
    }
    assert_eq!(sizes, [24, 24, 24], "disjoint slices of equal size");
    let merged = scratch("merged");
    let mut args = vec!["sweep", "merge"];
    args.extend(shards.iter().map(|d| d.to_str().unwrap()));
    args.extend(["--out", merged.to_str().unwrap()]);
    assert!(ok(&tth(&args)).contains("72 runs from 3 folders"));
    assert!(
        records(&merged) == reference,
        "the merged shards differ from the sweep"
    );
    // A merge is deterministic: the lines in the order of merging the unsharded folder.
    let remerged = scratch("remerged");
    ok(&tth(&[
        "sweep",
        "merge",
        whole.to_str().unwrap(),
        "--out",
        remerged.to_str().unwrap(),
    ]));
    let ids = |dir: &Path| -> Vec<String> {
        read_records(dir)
            .unwrap()
            .records
            .into_iter()
            .map(|r| r.id)
            .collect()
    };
    assert_eq!(ids(&merged), ids(&remerged));

    // A shard folder refuses another slice, and the report is the records' arithmetic.
    let wrong = sweep(&small, &shards[0], &["--shard", "1/3"]);
    assert_eq!(wrong.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&wrong.stderr).contains("holds shard 0/3, not shard 1/3"));
    let report = ok(&tth(&["sweep", "report", merged.to_str().unwrap()]));
    let mut classes_seen = std::collections::BTreeSet::new();
    for learner in ["continual-paper", "q", "scratch", "tabular"] {
        // Pairs and the lifelong sequence of five tasks, solvable and aliased: never pooled.
        for (tasks, class) in [2, 5]
            .into_iter()
            .flat_map(|t| ["solvable", "aliased"].map(|c| (t, c)))
        {
            let mine: Vec<&RunRecord> = reference
                .values()
                .filter(|r| {
                    r.entry.learner.name == learner
                        && r.entry.tasks.len() == tasks
                        && r.solvability() == class
                })
                .collect();
            let n = mine.len();
            if n == 0 {
                continue;
            }
            classes_seen.insert(class);
            let k = mine.iter().filter(|r| r.success()).count();
            let learned = mine.iter().filter(|r| r.learned_all()).count();
            let all_row = format!("| {learner} | {tasks} | {class} | all | {n} | {k}/{n} = ");
            assert!(report.contains(&all_row), "{all_row} in\n{report}");
            let kept = format!("| {k}/{learned} = ");
            let row = report.lines().find(|l| l.starts_with(&all_row)).unwrap();
            assert!(learned == 0 || row.contains(&kept), "{kept} in {row}");
            // Old tasks kept: of those solved when learned, those still solved at the end.
            let at = |r: &RunRecord, j: usize, i: usize| r.solved.get(j).is_some_and(|row| row[i]);
            let (mut solved, mut still) = (0, 0);
            for r in &mine {
                for i in 0..tasks - 1 {
                    solved += usize::from(at(r, i, i));
                    still += usize::from(at(r, i, i) && at(r, tasks - 1, i));
                }
            }
            let kept = format!("| {learner} | {tasks} | {class} | {n} | {still}/{solved} = ");
            assert!(solved == 0 || report.contains(&kept), "{kept} in\n{report}");
        }
    }
    // Units against the fewest by stage: the report's medians are the records'.
    let pairs: Vec<&RunRecord> = reference
        .values()
        .filter(|r| {
            r.entry.learner.name == "continual-paper"
                && r.entry.tasks.len() == 2
                && r.solvability() == "solvable"
                && r.units_excess().is_some()
        })
        .collect();
    let median = |v: Vec<f64>| quantile(&v, 0.5).unwrap();
    let units = |r: &RunRecord, i: usize| r.stages[i].units as f64;
    let first = median(
        pairs
            .iter()
            .map(|r| units(r, 0) - r.fewest_units.as_ref().unwrap()[0].unwrap() as f64)
            .collect(),
    );
    let added = median(pairs.iter().map(|r| units(r, 1) - units(r, 0)).collect());
    let end = median(
        pairs
            .iter()
            .map(|r| r.units_excess().unwrap() as f64)
            .collect(),
    );
    let row = format!("| continual | 2 | solvable | {} | {first:+} [", pairs.len());
    let line = report.lines().find(|l| l.starts_with(&row));
    let line = line.unwrap_or_else(|| panic!("{row} in\n{report}"));
    let cells: Vec<&str> = line.split(" | ").collect();
    assert!(cells[5].starts_with(&format!("{added:+} [")), "{line}");
    assert!(cells[6].starts_with(&format!("{end:+} [")), "{line}");
    // Every record carries its verdict, and the plan holds both classes.
    assert!(reference.values().all(|r| r.aliasing.is_some()));
    assert_eq!(classes_seen.len(), 2, "{classes_seen:?}");
    // The paper's two mazes: the continual learner adapts and keeps Fig. 1 in every seed.
    assert!(
        report.contains("| continual | 2 | solvable | file | 3 | 3/3 = 100 % (44-100 %)"),
        "{report}"
    );
    for file in [
        "report.md",
        "report.json",
        "success-by-events-2-tasks-solvable.svg",
        "success-by-events-2-tasks-aliased.svg",
        "success-by-events-5-tasks-solvable.svg",
        "trials-by-learner.svg",
    ] {
        assert!(merged.join(file).exists(), "{file}");
    }
    assert!(
        merged
            .join("transfer-continual-5-tasks-solvable.svg")
            .exists()
    );
}

#[test]
fn a_killed_sweep_resumed_gives_the_same_records() {
    let slow = plan("slow");
    let reference = scratch("slow-whole");
    ok(&sweep(&slow, &reference, &[]));
    let reference = records(&reference);
    assert_eq!(reference.len(), 80);

    let dir = scratch("slow-killed");
    let mut child = Command::new(env!("CARGO_BIN_EXE_tth"))
        .args([
            "sweep",
            &slow,
            "--out",
            dir.to_str().unwrap(),
            "--threads",
            "1",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let runs = dir.join("runs.jsonl");
    let started = Instant::now();
    while std::fs::read(&runs).map_or(0, |b| b.iter().filter(|&&c| c == b'\n').count()) < 3 {
        assert!(started.elapsed() < Duration::from_secs(60), "no records");
        std::thread::sleep(Duration::from_millis(5));
    }
    // While it runs, a second sweep into the same folder is refused.
    let second = sweep(&slow, &dir, &[]);
    assert_eq!(second.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&second.stderr).contains("another run (process"));
    child.kill().unwrap();
    child.wait().unwrap();
    let partial = records(&dir);
    assert!(
        partial.len() >= 3 && partial.len() < 80,
        "{} recorded",
        partial.len()
    );
    for (id, r) in &partial {
        assert!(
            r == &reference[id],
            "run {id}, written before the kill, differs"
        );
    }
    // A write cut off by a kill: half a line at the end.
    let whole_line = std::fs::read_to_string(&runs).unwrap();
    let first = whole_line.lines().next().unwrap();
    let mut file = std::fs::OpenOptions::new()
        .append(true)
        .open(&runs)
        .unwrap();
    std::io::Write::write_all(&mut file, &first.as_bytes()[..first.len() / 2]).unwrap();
    drop(file);

    let out = sweep(&slow, &dir, &[]);
    let text = ok(&out);
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("cut off by an interrupted write"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        text.contains(&format!("{} recorded before", partial.len())),
        "{text}"
    );
    assert!(records(&dir) == reference, "the resumed sweep differs");
}

#[test]
fn limit_runs_the_plans_first_runs_and_merge_refuses_other_plans() {
    let small = plan("small");
    let limited = scratch("limited");
    ok(&sweep(&small, &limited, &["--limit", "5"]));
    let got = records(&limited);
    assert_eq!(got.len(), 5);
    // The first five in plan order: the first sequence's first seed and every learner, then
    // the next seed's first learner.
    let mut learners: Vec<String> = got.values().map(|r| r.entry.learner.name.clone()).collect();
    learners.sort_unstable();
    assert_eq!(
        learners,
        [
            "continual-paper",
            "continual-paper",
            "q",
            "scratch",
            "tabular"
        ]
    );
    let other = scratch("other");
    ok(&sweep(&plan("slow"), &other, &["--limit", "1"]));
    let out = tth(&[
        "sweep",
        "merge",
        limited.to_str().unwrap(),
        other.to_str().unwrap(),
        "--out",
        scratch("mixed").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("refusing to merge different plans"));
    // And a sweep into a folder of another plan is refused too.
    let out = sweep(&small, &other, &[]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("holds runs of another plan"));
}

/// A plan of generated mazes with these learners, written into `dir`.
fn plan_with(dir: &Path, file: &str, learners: &[&str]) -> String {
    let mut text = String::from(
        "name = \"grow\"\nseeds = 2\n[[generated]]\nkinds = [\"corners\"]\nevents = [4]\n\
         seeds = 1\nchanges = [\"goal\"]\n",
    );
    for l in learners {
        text.push_str(&format!("[[learners]]\nname = \"{l}\"\n"));
    }
    std::fs::create_dir_all(dir).unwrap();
    let path = dir.join(file);
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn a_plan_that_grew_runs_only_its_added_runs_and_one_that_lost_runs_is_refused() {
    let plans = scratch("grow-plans");
    let first = plan_with(&plans, "first.toml", &["continual"]);
    let grown = plan_with(&plans, "grown.toml", &["continual", "q"]);
    let dir = scratch("grow");
    ok(&sweep(&first, &dir, &[]));
    let before = records(&dir);
    assert_eq!(before.len(), 2);
    let out = sweep(&grown, &dir, &[]);
    assert!(ok(&out).contains("2 runs done now, 2 recorded before, of 4"));
    assert!(String::from_utf8_lossy(&out.stderr).contains("the plan grew from `grow`"));
    let after = records(&dir);
    for (id, r) in &before {
        assert!(after[id] == *r, "run {id} changed");
    }
    // The same records as the grown plan swept from the start, but for the plan each names
    // (the runs recorded before were the first plan's).
    let fresh = scratch("grow-fresh");
    ok(&sweep(&grown, &fresh, &[]));
    let fresh = records(&fresh);
    for (id, r) in &after {
        let plan = &fresh[id].plan;
        assert_eq!(before.contains_key(id), r.plan != *plan, "run {id}");
        let same_plan = RunRecord {
            plan: plan.clone(),
            ..r.clone()
        };
        assert!(same_plan == fresh[id], "run {id} differs");
    }
    assert_eq!(fresh.len(), after.len());
    // A plan without the continual learner's recorded runs is another plan.
    let lost = plan_with(&plans, "lost.toml", &["q"]);
    let out = sweep(&lost, &dir, &[]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("is not one of this plan's"));
}

#[test]
fn bad_plans_end_with_exit_2_and_their_place() {
    let dir = scratch("bad");
    std::fs::create_dir_all(&dir).unwrap();
    let maze = format!("{}/mazes/fig1.maze", env!("CARGO_MANIFEST_DIR"));
    // Line 1 `seeds`, the case's lines from line 2, the maze file's table last.
    let files = format!("[[files]]\ntasks = [\"{maze}\"]\n");
    let cases = [
        ("learners = 3\n", 2, 12, "invalid type"),
        (
            "[[learners]]\nname = \"sarsa\"\n",
            3,
            8,
            "unknown learner `sarsa`",
        ),
        (
            "[[learners]]\nname = \"q-replay\"\nreplay = { trials = 0 }\n",
            4,
            10,
            "replay: q-replay needs trials or lesson_passes",
        ),
        (
            "[[learners]]\nname = \"q\"\nreplay = { trials = 8 }\n",
            4,
            10,
            "replay: only q-replay replays",
        ),
        (
            "[[learners]]\nname = \"windowed\"\nwindow = 4\n",
            4,
            10,
            "window: must be from 1 to 3, not 4",
        ),
        (
            "[[learners]]\nname = \"q\"\nwindow = 2\n",
            4,
            10,
            "window: only the windowed learner has a window",
        ),
        (
            "[[learners]]\nname = \"q\"\nmax_trials = 0\n",
            4,
            14,
            "max_trials: must be at least 1",
        ),
        (
            "[[learners]]\nname = \"q\"\nphases = { network = { learning_rate = -1 } }\n",
            4,
            10,
            "learning_rate",
        ),
        (
            "[[generated]]\nkinds = [\"spiral\"]\nevents = [4]\nseeds = 1\n[[learners]]\nname = \"q\"\n",
            3,
            10,
            "unknown maze kind `spiral`",
        ),
        (
            "[[generated]]\nevents = [3]\nseeds = 1\n[[learners]]\nname = \"q\"\n",
            3,
            10,
            "events must be a list of numbers from 4 to 24",
        ),
        (
            "[[learners]]\nname = \"q\"\ncolour = 1\n",
            4,
            1,
            "unknown field `colour`",
        ),
    ];
    // The plan `text` written to `name` and swept: its exit code and message.
    let refused = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let out = tth(&[
            "sweep",
            path.to_str().unwrap(),
            "--out",
            dir.join("o").to_str().unwrap(),
        ]);
        assert!(!dir.join("o").exists(), "nothing written for a bad plan");
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stderr).into_owned(),
            path,
        )
    };
    for (i, (tail, line, col, what)) in cases.iter().enumerate() {
        let (code, err, path) = refused(
            &format!("bad{i}.toml"),
            &format!("seeds = 2\n{tail}{files}"),
        );
        assert_eq!(code, Some(2), "{tail}: {err}");
        let place = format!("{}:{line}:{col}: ", path.display());
        assert!(err.contains(&place) && err.contains(what), "{tail}: {err}");
        assert_eq!(err.lines().count(), 1, "one message: {err}");
    }
    // A maze file's own mistake is placed in the maze file.
    let bad_maze = dir.join("bad.maze");
    std::fs::write(&bad_maze, "name = x\nwidth 3\n---\n###\n").unwrap();
    let learner = "[[learners]]\nname = \"q\"\n";
    let (code, err, _) = refused(
        "maze.toml",
        &format!("seeds = 1\n[[files]]\neach = [\"bad.maze\"]\n{learner}"),
    );
    assert_eq!(code, Some(2));
    assert!(
        err.contains(&format!("{}:2:1: ", bad_maze.display())),
        "{err}"
    );
    // A glob that matches nothing, and a shard that does not exist.
    let (code, err, _) = refused(
        "glob.toml",
        &format!("seeds = 1\n[[files]]\neach = [\"none*.maze\"]\n{learner}"),
    );
    assert_eq!(code, Some(2));
    assert!(err.contains(":3:9: no file matches `none*.maze`"), "{err}");
    let out = tth(&["sweep", &plan("small"), "--out", "x", "--shard", "3/3"]);
    assert_eq!(out.status.code(), Some(2));
}
