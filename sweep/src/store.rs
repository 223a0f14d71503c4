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
    /// The hashes of the earlier versions of the plan the folder grew from: records made
    /// under them are the folder's too (each record names the plan it was made under).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub earlier: Vec<String>,
}

impl PlanMeta {
    /// Whether a record made under plan `hash` belongs in this folder.
    pub fn owns(&self, hash: &str) -> bool {
        self.plan == hash || self.earlier.iter().any(|h| h == hash)
    }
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

/// The records of a runs file and what was wrong with it, if anything.
#[derive(Debug, Clone, PartialEq)]
pub struct Records {
    pub records: Vec<RunRecord>,
    /// The byte length of the whole lines read (where a writer appends).
    pub good_len: u64,
    /// A note about a torn last line that was dropped.
    pub torn: Option<String>,
    /// A note for each whole line that is not a readable record: skipped, named by line and
    /// column, so that one damaged line costs that line and not the folder (its run runs
    /// again on the next sweep).
    pub skipped: Vec<String>,
}

impl Records {
    /// Every note: the skipped lines, then the torn end.
    pub fn notes(&self) -> impl Iterator<Item = &String> {
        self.skipped.iter().chain(&self.torn)
    }
}

/// The largest `plan.json` read: a few hundred bytes are written.
const MAX_META_BYTES: u64 = 1 << 20;

/// The bytes of `DIR/NAME`, none if it is not there; only a regular file is read (a FIFO or
/// a device put in its place is refused by name), within `limit` bytes.
fn read_in(path: &Path, limit: u64) -> Result<Option<Vec<u8>>, StoreError> {
    match fs::symlink_metadata(path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(io(path, e)),
        Ok(_) => {}
    }
    tth_input::file::read_file(path, limit)
        .map(Some)
        .map_err(|e| StoreError::Mismatch(e.to_string()))
}

/// Reads `DIR/runs.jsonl` (none: no records). A last line without its newline or unreadable
/// is a write cut off by a kill: dropped, with a note. Any other unreadable line is skipped
/// with a note naming it; a record of a newer format than this program's is refused.
pub fn read_records(dir: &Path) -> Result<Records, StoreError> {
    let path = dir.join(RUNS);
    let bytes = read_in(&path, u64::MAX)?.unwrap_or_default();
    parse_records(&path, &bytes)
}

/// The records of the bytes of a runs file at `path` (named in the notes), as
/// [`read_records`] reads them.
pub fn parse_records(path: &Path, bytes: &[u8]) -> Result<Records, StoreError> {
    let mut records = Vec::new();
    let mut offset = 0usize;
    let mut torn = None;
    let mut skipped = Vec::new();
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
            (Err(e), Some(end)) => {
                skipped.push(format!(
                    "{}:{line_no}:{}: not a run record: {}; line skipped (its run runs again)",
                    path.display(),
                    e.column(),
                    tth_input::text::escape_controls(&e.to_string())
                ));
                offset += end + 1;
            }
            (_, None) => unreachable!("a line without its newline is the last"),
        }
    }
    Ok(Records {
        records,
        good_len: offset as u64,
        torn,
        skipped,
    })
}

/// The first record of `found` that does not belong to the folder of `meta`, as a message
/// naming it: made under another plan, or not what its id says (its entry hashes to another
/// id). `ids`, if given, are the runs the folder is opened for: a record among none of them
/// is refused too.
pub fn check_records(
    dir: &Path,
    meta: &PlanMeta,
    found: &Records,
    ids: Option<&HashSet<String>>,
) -> Result<(), StoreError> {
    let path = dir.join(RUNS);
    for r in &found.records {
        let why = if !meta.owns(&r.plan) {
            format!(
                "was made under plan hash {}, and the folder's {PLAN} is of plan `{}` (hash {})",
                r.plan, meta.name, meta.plan
            )
        } else if r.entry.id() != r.id {
            format!(
                "does not match its own entry (which is run {})",
                r.entry.id()
            )
        } else if ids.is_some_and(|ids| !ids.contains(&r.id)) {
            format!(
                "is not one of the runs of plan `{}` (hash {})",
                meta.name, meta.plan
            )
        } else {
            continue;
        };
        return Err(StoreError::Mismatch(format!(
            "{}: run {} {why}: the folder holds records of another plan (give another --out, \
             or restore its {PLAN})",
            path.display(),
            r.id
        )));
    }
    Ok(())
}

/// Reads `DIR/plan.json`, if there is one.
pub fn read_meta(dir: &Path) -> Result<Option<PlanMeta>, StoreError> {
    let path = dir.join(PLAN);
    match read_in(&path, MAX_META_BYTES)? {
        Some(b) => parse_meta(&path, &b).map(Some),
        None => Ok(None),
    }
}

/// The plan file of a folder from its bytes (`path` names it in messages).
pub fn parse_meta(path: &Path, bytes: &[u8]) -> Result<PlanMeta, StoreError> {
    serde_json::from_slice(bytes).map_err(|e| {
        StoreError::Mismatch(format!(
            "{}:{}:{}: not a sweep's plan file: {}",
            path.display(),
            e.line(),
            e.column(),
            tth_input::text::escape_controls(&e.to_string())
        ))
    })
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
    /// The notes about damaged lines skipped.
    pub skipped: Vec<String>,
    /// The earlier plan the folder held, when this plan grew from it.
    pub grown: Option<PlanMeta>,
}

fn write_meta(dir: &Path, meta: &PlanMeta) -> Result<(), StoreError> {
    let text = serde_json::to_vec_pretty(meta).map_err(|e| StoreError::Io(e.to_string()))?;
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
                check_records(dir, &old, &found, None)?;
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
                let mut earlier = old.earlier.clone();
                earlier.push(old.plan.clone());
                let grown_meta = PlanMeta {
                    earlier,
                    ..meta.clone()
                };
                grown = Some(old);
                write_meta(dir, &grown_meta)?;
            }
            Some(old) => check_records(dir, &old, &found, Some(ids))?,
            None => {
                check_records(dir, meta, &found, Some(ids))?;
                write_meta(dir, meta)?;
            }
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
            skipped: found.skipped,
            grown,
        })
    }

    /// Appends one record as one line, in one write, synced. A record that would not read
    /// back is never written: its run's error is recorded instead ([`RunRecord::to_line`]).
    pub fn append(&self, record: &RunRecord) -> Result<(), StoreError> {
        let line = record.to_line().map_err(StoreError::Mismatch)?;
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
        let found = read_records(dir)?;
        check_records(dir, &m, &found, None)?;
        match &mut meta {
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
            Some(first) => {
                for h in m.earlier {
                    if !first.earlier.contains(&h) {
                        first.earlier.push(h);
                    }
                }
            }
            None => meta = Some(m),
        }
        notes.extend(found.notes().cloned());
        for r in found.records {
            if seen.insert(r.id.clone()) {
                let line = r.to_line().map_err(StoreError::Mismatch)?;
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
