//! A sweep's output folder: `plan.json` (which plan and slice the records belong to) and
//! `runs.jsonl` (one finished run a line). A record is appended as one whole line in a single
//! write and synced before the next, so a kill loses at most the runs in progress and at worst
//! leaves a torn last line, which the next reader drops (and says so) and the next writer cuts
//! off before appending. The folder is opened only under the engine's [`DirLock`] (`DIR/tth.lock`,
//! the one lock every command writing a directory takes), which keeps two runs out of it.
//! A plan that grew (every run recorded is still one of its runs: learners or mazes added)
//! takes the folder over, so that only the added runs run.

use crate::record::{RECORD_FORMAT, RunRecord};
use serde::{Deserialize, Serialize};
use std::collections::HashSet;
use std::fs::{self, File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use tth_core::io::DirLock;

/// The runs file inside an output folder.
pub const RUNS: &str = "runs.jsonl";
/// The plan file inside an output folder.
pub const PLAN: &str = "plan.json";

/// What an output folder holds runs of.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct PlanMeta {
    pub format: u32,
    /// The plan's hash (of its sorted run ids).
    pub plan: String,
    pub name: String,
    /// Runs in the whole plan.
    pub runs: usize,
    /// `[i, n]`: the folder holds slice `i` (0-based) of `n`; absent for a whole plan or a
    /// merge.
    pub shard: Option<[usize; 2]>,
}

/// Why an output folder cannot be used.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum StoreError {
    /// The folder holds something else: another plan, another slice, a damaged file.
    #[error("{0}")]
    Mismatch(String),
    /// Reading or writing failed.
    #[error("{0}")]
    Io(String),
}

fn io(path: &Path, e: std::io::Error) -> StoreError {
    StoreError::Io(format!("{}: {e}", path.display()))
}

/// Writes `bytes` to `path` through the engine's atomic write (a synced temporary file
/// renamed over it).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), StoreError> {
    tth_core::io::write_atomic(path, bytes).map_err(|e| StoreError::Io(e.to_string()))
}

/// The records of a runs file and what was wrong with its end, if anything.
#[derive(Debug, Clone, PartialEq)]
pub struct Records {
    pub records: Vec<RunRecord>,
    /// The byte length of the whole lines read (where a writer appends).
    pub good_len: u64,
    /// A note about a torn last line that was dropped.
    pub torn: Option<String>,
}

/// Reads `DIR/runs.jsonl` (none: no records). A last line without its newline or unreadable
/// is a write cut off by a kill: dropped, with a note. Any other bad line is damage.
pub fn read_records(dir: &Path) -> Result<Records, StoreError> {
    let path = dir.join(RUNS);
    let bytes = match fs::read(&path) {
        Ok(b) => b,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Vec::new(),
        Err(e) => return Err(io(&path, e)),
    };
    let mut records = Vec::new();
    let mut offset = 0usize;
    let mut torn = None;
    let mut line_no = 0;
    while offset < bytes.len() {
        line_no += 1;
        let end = bytes[offset..].iter().position(|&b| b == b'\n');
        let line = &bytes[offset..end.map_or(bytes.len(), |e| offset + e)];
        let parsed = serde_json::from_slice::<RunRecord>(line);
        let last = end.is_none_or(|e| offset + e + 1 == bytes.len());
        match (parsed, end) {
            (Ok(r), Some(e)) => {
                if r.versions.record > RECORD_FORMAT {
                    return Err(StoreError::Mismatch(format!(
                        "{}:{line_no}: a record of format {}, newer than this program's {RECORD_FORMAT}",
                        path.display(),
                        r.versions.record
                    )));
                }
                records.push(r);
                offset += e + 1;
            }
            (_, _) if last => {
                torn = Some(format!(
                    "{}:{line_no}: the last line was cut off by an interrupted write; ignored \
                     (its run runs again)",
                    path.display()
                ));
                break;
            }
            (Err(e), _) => {
                return Err(StoreError::Mismatch(format!(
                    "{}:{line_no}:{}: not a run record: {e}",
                    path.display(),
                    e.column()
                )));
            }
            (Ok(_), None) => unreachable!("a line without its newline is the last"),
        }
    }
    Ok(Records {
        records,
        good_len: offset as u64,
        torn,
    })
}

/// Reads `DIR/plan.json`, if there is one.
pub fn read_meta(dir: &Path) -> Result<Option<PlanMeta>, StoreError> {
    let path = dir.join(PLAN);
    match fs::read(&path) {
        Ok(b) => serde_json::from_slice(&b).map(Some).map_err(|e| {
            StoreError::Mismatch(format!("{}: not a sweep's plan file: {e}", path.display()))
        }),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(io(&path, e)),
    }
}

/// An output folder open for appending records.
#[derive(Debug)]
pub struct OutDir {
    pub dir: PathBuf,
    runs: Mutex<File>,
    /// Held while the sweep runs.
    _lock: DirLock,
    /// The ids already recorded when the folder was opened.
    pub done: HashSet<String>,
    /// The note about a torn last line, if one was cut off.
    pub torn: Option<String>,
    /// The earlier plan the folder held, when this plan grew from it.
    pub grown: Option<PlanMeta>,
}

fn write_meta(dir: &Path, meta: &PlanMeta) -> Result<(), StoreError> {
    let text = serde_json::to_vec_pretty(meta).expect("plan meta serialises");
    write_atomic(&dir.join(PLAN), &text)
}

impl OutDir {
    /// Opens the folder `lock` holds (its caller created and locked it) for the runs of
    /// `meta`, whose ids are `ids` (the runs of its slice): a folder of another slice, or
    /// holding a run that is not among `ids`, is refused; a folder of an earlier version of
    /// the plan whose records are all among `ids` is taken over (`grown` says so). The
    /// records already there are read, and a torn last line is cut off.
    pub fn open(
        lock: DirLock,
        meta: &PlanMeta,
        ids: &HashSet<String>,
    ) -> Result<OutDir, StoreError> {
        let owned = lock.dir().to_path_buf();
        let dir = owned.as_path();
        let found = read_records(dir)?;
        let mut grown = None;
        match read_meta(dir)? {
            Some(old) if old.shard != meta.shard => {
                let show = |s: Option<[usize; 2]>| {
                    s.map_or("the whole plan".into(), |[i, n]| format!("shard {i}/{n}"))
                };
                return Err(StoreError::Mismatch(format!(
                    "{} holds {}, not {}: give another --out",
                    dir.display(),
                    show(old.shard),
                    show(meta.shard)
                )));
            }
            Some(old) if old.plan != meta.plan => {
                if let Some(stray) = found.records.iter().find(|r| !ids.contains(&r.id)) {
                    return Err(StoreError::Mismatch(format!(
                        "{} holds runs of another plan (`{}`, hash {}; this one is `{}`, hash \
                         {}; its run {} is not one of this plan's): give another --out",
                        dir.display(),
                        old.name,
                        old.plan,
                        meta.name,
                        meta.plan,
                        stray.id
                    )));
                }
                grown = Some(old);
                write_meta(dir, meta)?;
            }
            Some(_) => {}
            None => write_meta(dir, meta)?,
        }
        let path = dir.join(RUNS);
        let file = OpenOptions::new()
            .create(true)
            .append(true)
            .open(&path)
            .map_err(|e| io(&path, e))?;
        if found.torn.is_some() {
            file.set_len(found.good_len).map_err(|e| io(&path, e))?;
        }
        Ok(OutDir {
            dir: dir.to_path_buf(),
            runs: Mutex::new(file),
            _lock: lock,
            done: found.records.iter().map(|r| r.id.clone()).collect(),
            torn: found.torn,
            grown,
        })
    }

    /// Appends one record as one line, in one write, synced.
    pub fn append(&self, record: &RunRecord) -> Result<(), StoreError> {
        let mut line = serde_json::to_vec(record).expect("a record serialises");
        line.push(b'\n');
        let path = self.dir.join(RUNS);
        let mut file = self.runs.lock().unwrap_or_else(|e| e.into_inner());
        file.write_all(&line).map_err(|e| io(&path, e))?;
        file.sync_data().map_err(|e| io(&path, e))
    }
}

/// Joins the records of shard folders (or any folders of one plan) into `out`: every folder
/// must hold the same plan; a run recorded twice is kept once. `out` may already hold records
/// of the same plan. Returns the number of records written.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<(usize, Vec<String>), StoreError> {
    let mut meta: Option<PlanMeta> = None;
    let mut notes = Vec::new();
    let mut seen = HashSet::new();
    let mut lines = Vec::new();
    let sources = dirs
        .iter()
        .map(PathBuf::as_path)
        .chain(read_meta(out)?.is_some().then_some(out));
    for dir in sources {
        let m = read_meta(dir)?.ok_or_else(|| {
            StoreError::Mismatch(format!(
                "{}: no {PLAN}: not a sweep's output folder",
                dir.display()
            ))
        })?;
        match &meta {
            Some(first) if first.plan != m.plan => {
                return Err(StoreError::Mismatch(format!(
                    "{} holds runs of plan `{}` (hash {}), the others of `{}` (hash {}): \
                     refusing to merge different plans",
                    dir.display(),
                    m.name,
                    m.plan,
                    first.name,
                    first.plan
                )));
            }
            Some(_) => {}
            None => meta = Some(m),
        }
        let found = read_records(dir)?;
        notes.extend(found.torn);
        for r in found.records {
            if seen.insert(r.id.clone()) {
                let mut line = serde_json::to_vec(&r).expect("a record serialises");
                line.push(b'\n');
                lines.push((r.id.clone(), line));
            }
        }
    }
    let Some(mut meta) = meta else {
        return Err(StoreError::Mismatch("nothing to merge".into()));
    };
    meta.shard = None;
    // By id: any set of shards merges to the same bytes.
    lines.sort_by(|a, b| a.0.cmp(&b.0));
    fs::create_dir_all(out).map_err(|e| io(out, e))?;
    let text = serde_json::to_vec_pretty(&meta).expect("plan meta serialises");
    write_atomic(&out.join(PLAN), &text)?;
    let all: Vec<u8> = lines.into_iter().flat_map(|(_, l)| l).collect();
    write_atomic(&out.join(RUNS), &all)?;
    Ok((seen.len(), notes))
}
