//! `docs/cluster.md` runs as written: its Slurm array script once per array task (the
//! `#SBATCH --array` range and `SHARDS` must agree), then its merge job; its GNU parallel
//! script with the parallel line run once per shard; both give the records of one unsharded
//! sweep (apart from wall times) and a report.

mod common;

use common::{sweep_records as records, tth};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use tth_sweep::record::RunRecord;

/// The doc's shell blocks, by the name on their `# file:` line.
fn scripts() -> BTreeMap<String, String> {
    let doc =
        std::fs::read_to_string(format!("{}/docs/cluster.md", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let mut out = BTreeMap::new();
    for block in doc.split("```sh\n").skip(1) {
        let body = block.split("```").next().unwrap();
        let name = body
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("# file: "))
            .expect("every block names its file");
        out.insert(name.to_string(), body.to_string());
    }
    out
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tth-cluster-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn plan() -> String {
    format!("{}/tests/data/sweep/small.toml", env!("CARGO_MANIFEST_DIR"))
}

/// Runs `script` with bash in `dir`, `tth` on the path, and `env` set.
fn bash(script: &str, dir: &Path, env: &[(&str, String)]) {
    let bin = Path::new(env!("CARGO_BIN_EXE_tth")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let out = Command::new("bash")
        .arg("-c")
        .arg(script)
        .current_dir(dir)
        .env("PATH", path)
        .envs(env.iter().map(|(k, v)| (*k, v.as_str())))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{script}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// One unsharded sweep of the plan, into a folder of `name`'s.
fn reference(name: &str) -> BTreeMap<String, RunRecord> {
    let dir = scratch(&format!("{name}-reference"));
    let out = tth(&[
        "sweep",
        &plan(),
        "--out",
        dir.to_str().unwrap(),
        "--threads",
        "2",
    ]);
    assert!(out.status.success());
    records(&dir)
}

/// Equal records, naming the first that differs (the records are long).
fn same(got: &BTreeMap<String, RunRecord>, want: &BTreeMap<String, RunRecord>) {
    assert_eq!(got.len(), want.len());
    for (id, r) in want {
        assert!(got.get(id) == Some(r), "run {id} differs or is missing");
    }
}

#[test]
fn the_slurm_array_and_its_merge_job_as_written() {
    let scripts = scripts();
    let array = &scripts["sweep-array.sbatch"];
    let range = array
        .lines()
        .find_map(|l| l.strip_prefix("#SBATCH --array="))
        .expect("an array range");
    let (first, last) = range.split_once('-').unwrap();
    let (first, last): (usize, usize) = (first.parse().unwrap(), last.parse().unwrap());
    let shards: usize = array
        .lines()
        .find_map(|l| l.strip_prefix("SHARDS="))
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(
        (first, last + 1),
        (0, shards),
        "the array covers every shard"
    );
    let dir = scratch("slurm");
    let env = |task: usize| {
        vec![
            ("SLURM_ARRAY_TASK_ID", task.to_string()),
            ("SLURM_CPUS_PER_TASK", "1".to_string()),
            ("PLAN", plan()),
            ("OUT", dir.join("runs").display().to_string()),
        ]
    };
    for task in first..=last {
        bash(array, &dir, &env(task));
    }
    bash(&scripts["sweep-merge.sbatch"], &dir, &env(0));
    same(&records(&dir.join("runs/all")), &reference("slurm"));
    assert!(dir.join("runs/report/report.md").exists());
    assert!(scripts["submit.sh"].contains("--dependency=afterok:"));
}

#[test]
fn the_gnu_parallel_script_as_written() {
    let script = &scripts()["one-machine.sh"];
    // The parallel line as a loop: the same command for each shard number.
    let looped: String = script
        .lines()
        .map(|l| match l.split_once(" | parallel -j \"$SHARDS\" ") {
            Some((seq, command)) => format!(
                "for shard in $({}); do {}; done",
                seq,
                command.replace("{}", "$shard")
            ),
            None => l.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n");
    assert!(looped.contains("for shard in $(seq 0"), "{looped}");
    let dir = scratch("parallel");
    let env = vec![
        ("SHARDS", "4".to_string()),
        ("PLAN", plan()),
        ("OUT", dir.join("runs").display().to_string()),
    ];
    bash(&looped, &dir, &env);
    same(&records(&dir.join("runs/all")), &reference("parallel"));
    assert!(dir.join("runs/report/report.md").exists());
}
