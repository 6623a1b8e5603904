//! The progress store: topic records and where the student left off, kept in
//! `$XDG_DATA_HOME/resonance/progress.json` (or the platform's data directory).
//!
//! Never lost:
//! - every write is atomic: a temporary file in the same directory, fsync, rename over the
//!   old file, fsync of the directory — a crash leaves the old file or the new one;
//! - a file that cannot be parsed is moved aside to `progress.json.corrupt-<unix time>`
//!   and a warning is returned; it is never overwritten;
//! - two tutors open at once keep each other's records: saving takes an advisory lock
//!   (`progress.json.lock`), re-reads the file and adds this store's changes since it was
//!   loaded (or last saved) to what is there now.

use super::question::Topic;
use super::schedule::{self, Grade, Memory, Standing};
use super::session::{Records, TopicRecord};
use crate::model::Params;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::ffi::OsString;
use std::fmt;
use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

/// Version written into new files.
pub const FORMAT_VERSION: u32 = 1;
/// How long a save waits for another tutor holding the lock.
pub const LOCK_WAIT: Duration = Duration::from_secs(10);

/// The parameters of the last setup, as stored (checked against the rules on load).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SavedParams {
    pub mass: f64,
    pub stiffness: f64,
    pub damping: f64,
    pub force: f64,
    pub omega: f64,
    pub x0: f64,
    pub v0: f64,
}

impl From<&Params> for SavedParams {
    fn from(p: &Params) -> Self {
        SavedParams {
            mass: p.mass,
            stiffness: p.stiffness,
            damping: p.damping,
            force: p.force,
            omega: p.omega,
            x0: p.x0,
            v0: p.v0,
        }
    }
}

impl SavedParams {
    pub fn to_params(self) -> Option<Params> {
        Params::new(
            self.mass,
            self.stiffness,
            self.damping,
            self.force,
            self.omega,
            self.x0,
            self.v0,
        )
        .ok()
    }
}

/// What the file holds. Topics are keyed by id, so records of topics this version does
/// not know (written by a newer tutor) are kept.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ProgressData {
    #[serde(default)]
    pub version: u32,
    #[serde(default)]
    pub topics: BTreeMap<String, TopicRecord>,
    #[serde(default)]
    pub last_lesson: Option<u32>,
    #[serde(default)]
    pub last_setup: Option<SavedParams>,
    /// Each topic's memory for spaced review, by topic id (absent in files written before
    /// scheduling: such topics are due at once, see [`schedule::standings`]).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub schedule: BTreeMap<String, Memory>,
    /// Exam rounds marked, oldest first (at most [`MAX_EXAMS`]).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub exams: Vec<ExamEntry>,
}

impl ProgressData {
    /// Brings a file written before scheduling up to date: each topic with attempts and no
    /// schedule gets one replayed from its counts (see [`schedule::upgraded`]), due now.
    pub fn upgrade(&mut self, now: chrono::DateTime<chrono::Utc>) {
        for (id, r) in &self.topics {
            if !self.schedule.contains_key(id)
                && let Some(mut m) = schedule::upgraded(*r, now)
            {
                m.due = now;
                self.schedule.insert(id.clone(), m);
            }
        }
    }
}

/// Most exam rounds the file keeps.
pub const MAX_EXAMS: usize = 100;

/// One marked exam round.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ExamEntry {
    /// When it was marked.
    pub at: chrono::DateTime<chrono::Utc>,
    pub right: u32,
    pub total: u32,
    /// Seconds from the start to the marking.
    pub seconds: u64,
    /// `finished`, `time_up` or `abandoned`.
    #[serde(default)]
    pub ended: String,
}

/// Where the student left off.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resume {
    /// The lesson number (from 1).
    pub lesson: u32,
    /// The setup, if one was saved and still passes the parameter rules.
    pub params: Option<Params>,
}

/// A progress file that could not be read or written, naming the file.
#[derive(Debug)]
pub struct ProgressError {
    pub path: PathBuf,
    /// What was being done: "read", "write", "lock", …
    pub action: &'static str,
    pub source: io::Error,
}

impl fmt::Display for ProgressError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "cannot {} progress file {}: {}",
            self.action,
            self.path.display(),
            self.source
        )
    }
}

impl std::error::Error for ProgressError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.source)
    }
}

/// The progress file for this user: `$XDG_DATA_HOME/resonance/progress.json` when
/// XDG_DATA_HOME is set to an absolute path, otherwise under the platform's data directory
/// (`~/.local/share` on Linux, `~/Library/Application Support` on macOS, `%APPDATA%` on
/// Windows). None when neither can be found.
pub fn default_path() -> Option<PathBuf> {
    path_from(std::env::var_os("XDG_DATA_HOME"), dirs::data_dir())
}

/// [`default_path`] from its two inputs. A relative XDG_DATA_HOME is ignored, as the XDG
/// specification asks.
pub fn path_from(xdg_data_home: Option<OsString>, platform: Option<PathBuf>) -> Option<PathBuf> {
    let base = xdg_data_home
        .map(PathBuf::from)
        .filter(|p| p.is_absolute())
        .or(platform)?;
    Some(base.join("resonance").join("progress.json"))
}

/// The student's progress, in memory, and the file it is saved to (if any).
#[derive(Debug, Clone)]
pub struct ProgressStore {
    path: Option<PathBuf>,
    /// What the file held when last read or written by this store.
    base: ProgressData,
    /// `base` with this store's changes.
    data: ProgressData,
}

enum Read {
    Missing,
    Parsed(ProgressData),
    /// Unparseable and moved aside; the warning says where.
    MovedAside(String),
}

impl ProgressStore {
    /// A store that is never written (`--no-save`).
    pub fn in_memory() -> ProgressStore {
        ProgressStore {
            path: None,
            base: ProgressData::default(),
            data: ProgressData::default(),
        }
    }

    /// Loads `path` (a missing file is an empty record). An unparseable file is moved aside
    /// and reported in the warnings. An error means the file exists but cannot be read
    /// (permissions, a directory in the way); nothing was changed on disk.
    pub fn open(path: impl Into<PathBuf>) -> Result<(ProgressStore, Vec<String>), ProgressError> {
        let path = path.into();
        let mut warnings = Vec::new();
        let data = match read(&path)? {
            Read::Missing => ProgressData::default(),
            Read::Parsed(mut d) => {
                d.upgrade(chrono::Utc::now());
                d
            }
            Read::MovedAside(w) => {
                warnings.push(w);
                ProgressData::default()
            }
        };
        Ok((
            ProgressStore {
                path: Some(path),
                base: data.clone(),
                data,
            },
            warnings,
        ))
    }

    /// The store the tutor uses: in memory with `no_save`, otherwise the default path.
    /// Never fails: any problem becomes a warning and the session goes on in memory.
    pub fn open_default(no_save: bool) -> (ProgressStore, Vec<String>) {
        if no_save {
            return (ProgressStore::in_memory(), Vec::new());
        }
        let Some(path) = default_path() else {
            return (
                ProgressStore::in_memory(),
                vec![
                    "no data directory found (set XDG_DATA_HOME): progress is kept for this session only"
                        .to_string(),
                ],
            );
        };
        match ProgressStore::open(path) {
            Ok(opened) => opened,
            Err(e) => (
                ProgressStore::in_memory(),
                vec![format!("{e}; progress is kept for this session only")],
            ),
        }
    }

    /// The file saved to, or None in memory.
    pub fn path(&self) -> Option<&Path> {
        self.path.as_deref()
    }

    pub fn data(&self) -> &ProgressData {
        &self.data
    }

    /// The saved records (with this store's changes) of every topic this version knows.
    pub fn records(&self) -> Records {
        let mut out = Records::default();
        for (id, r) in &self.data.topics {
            if let Some(t) = Topic::from_id(id) {
                out.entry(t).add(r);
            }
        }
        out
    }

    /// Adds a session's (or exam's) new records. Call [`ProgressStore::save`] to keep them.
    pub fn add(&mut self, records: &Records) {
        for (topic, r) in records.all() {
            if !r.is_empty() {
                self.data
                    .topics
                    .entry(topic.id().to_string())
                    .or_default()
                    .add(&r);
            }
        }
    }

    /// Schedules `topic`'s next review after an attempt graded `grade` at `at`.
    pub fn review(&mut self, topic: Topic, grade: Grade, at: chrono::DateTime<chrono::Utc>) {
        let id = topic.id().to_string();
        let before = self.data.schedule.get(&id).copied();
        let after = schedule::review(before.as_ref(), grade, at);
        self.data.schedule.insert(id, after);
    }

    /// Each known topic's memory.
    pub fn memories(&self) -> BTreeMap<Topic, Memory> {
        self.data
            .schedule
            .iter()
            .filter_map(|(id, m)| Topic::from_id(id).map(|t| (t, *m)))
            .collect()
    }

    /// Every topic's standing (attempts, mastery, next due) at `now`.
    pub fn standings(&self, now: chrono::DateTime<chrono::Utc>) -> Vec<Standing> {
        schedule::standings(&self.records(), &self.memories(), now)
    }

    /// Keeps a marked exam round.
    pub fn add_exam(&mut self, entry: ExamEntry) {
        self.data.exams.push(entry);
        let extra = self.data.exams.len().saturating_sub(MAX_EXAMS);
        self.data.exams.drain(..extra);
    }

    /// The exam rounds kept, oldest first.
    pub fn exams(&self) -> &[ExamEntry] {
        &self.data.exams
    }

    /// Remembers the lesson (from 1) and setup the student is on.
    pub fn set_last_lesson(&mut self, lesson: u32, params: &Params) {
        self.data.last_lesson = Some(lesson);
        self.data.last_setup = Some(params.into());
    }

    /// Where to offer to resume, if anywhere.
    pub fn resume(&self) -> Option<Resume> {
        self.data.last_lesson.map(|lesson| Resume {
            lesson,
            params: self.data.last_setup.and_then(SavedParams::to_params),
        })
    }

    /// Whether there are changes not yet saved.
    pub fn is_dirty(&self) -> bool {
        self.data != self.base
    }

    /// Writes the progress: under the lock, re-reads the file, adds this store's changes
    /// since it was loaded to what another tutor may have saved meanwhile, and replaces
    /// the file atomically. Returns warnings (a file found corrupt and moved aside). In
    /// memory it does nothing.
    pub fn save(&mut self) -> Result<Vec<String>, ProgressError> {
        let Some(path) = self.path.clone() else {
            return Ok(Vec::new());
        };
        let fail = |action: &'static str| {
            let path = path.clone();
            move |source: io::Error| ProgressError {
                path,
                action,
                source,
            }
        };
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            fs::create_dir_all(dir).map_err(fail("create the folder of"))?;
        }
        let _lock = lock(&path).map_err(fail("lock"))?;
        let mut warnings = Vec::new();
        let on_disk = match read(&path)? {
            Read::Missing => ProgressData::default(),
            Read::Parsed(d) => d,
            Read::MovedAside(w) => {
                warnings.push(w);
                // What this store last knew of the file stands in for it.
                self.base.clone()
            }
        };
        let merged = merge(&on_disk, &self.base, &self.data);
        let mut text = serde_json::to_string_pretty(&merged)
            .map_err(|e| fail("encode")(io::Error::other(e)))?;
        text.push('\n');
        write_atomic(&path, text.as_bytes()).map_err(fail("write"))?;
        self.base = merged.clone();
        self.data = merged;
        Ok(warnings)
    }
}

/// `disk` plus what `ours` added to `base`: counters add their increase; the last lesson
/// and setup are ours if we changed them, else the file's.
fn merge(disk: &ProgressData, base: &ProgressData, ours: &ProgressData) -> ProgressData {
    let mut out = disk.clone();
    out.version = FORMAT_VERSION.max(disk.version);
    for (id, now) in &ours.topics {
        let before = base.topics.get(id).copied().unwrap_or_default();
        let delta = TopicRecord {
            attempts: now.attempts.saturating_sub(before.attempts),
            right_first_time: now.right_first_time.saturating_sub(before.right_first_time),
            hints_used: now.hints_used.saturating_sub(before.hints_used),
        };
        if !delta.is_empty() {
            out.topics.entry(id.clone()).or_default().add(&delta);
        }
    }
    // A topic's memory is the state after its latest review: ours where we reviewed it,
    // unless the other tutor reviewed it later.
    for (id, m) in &ours.schedule {
        let theirs = out.schedule.get(id);
        if base.schedule.get(id) != Some(m) && theirs.is_none_or(|t| t.last_review <= m.last_review)
        {
            out.schedule.insert(id.clone(), *m);
        }
    }
    for e in &ours.exams {
        if !base.exams.contains(e) && !out.exams.contains(e) {
            out.exams.push(e.clone());
        }
    }
    out.exams.sort_by_key(|e| e.at);
    let extra = out.exams.len().saturating_sub(MAX_EXAMS);
    out.exams.drain(..extra);
    if ours.last_lesson != base.last_lesson || ours.last_setup != base.last_setup {
        out.last_lesson = ours.last_lesson;
        out.last_setup = ours.last_setup;
    }
    out
}

fn read(path: &Path) -> Result<Read, ProgressError> {
    let bytes = match fs::read(path) {
        Ok(b) => b,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(Read::Missing),
        Err(source) => {
            return Err(ProgressError {
                path: path.to_path_buf(),
                action: "read",
                source,
            });
        }
    };
    let problem = match std::str::from_utf8(&bytes) {
        Err(e) => format!("it is not UTF-8 text ({e})"),
        Ok(text) => match serde_json::from_str::<ProgressData>(text) {
            Ok(d) => return Ok(Read::Parsed(d)),
            Err(e) => format!("it is not a progress file ({e})"),
        },
    };
    let aside = move_aside(path).map_err(|source| ProgressError {
        path: path.to_path_buf(),
        action: "move aside the unreadable",
        source,
    })?;
    // What happened and what was done come first: on a small screen the end is cut.
    let name = |p: &Path| {
        p.file_name().map_or_else(
            || p.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        )
    };
    Ok(Read::MovedAside(format!(
        "{} could not be read, so it was kept as {} and progress starts afresh ({problem}; \
         both are in {})",
        name(path),
        name(&aside),
        path.parent()
            .map_or_else(String::new, |d| d.display().to_string())
    )))
}

/// Renames `path` to `path.corrupt-<unix time>` (with `-2`, `-3`, … if that is taken).
fn move_aside(path: &Path) -> io::Result<PathBuf> {
    let stamp = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    let mut name = path.as_os_str().to_os_string();
    name.push(format!(".corrupt-{stamp}"));
    let first = PathBuf::from(&name);
    let mut target = first.clone();
    let mut n = 1;
    while target.exists() {
        n += 1;
        let mut next = name.clone();
        next.push(format!("-{n}"));
        target = PathBuf::from(next);
    }
    fs::rename(path, &target)?;
    sync_parent(path);
    Ok(target)
}

/// An exclusive advisory lock on `path.lock`, held until the file is dropped.
fn lock(path: &Path) -> io::Result<File> {
    let mut name = path.as_os_str().to_os_string();
    name.push(".lock");
    let file = OpenOptions::new()
        .create(true)
        .truncate(false)
        .write(true)
        .open(PathBuf::from(name))?;
    let start = Instant::now();
    loop {
        match file.try_lock() {
            Ok(()) => return Ok(file),
            Err(fs::TryLockError::WouldBlock) if start.elapsed() < LOCK_WAIT => {
                std::thread::sleep(Duration::from_millis(10));
            }
            Err(fs::TryLockError::WouldBlock) => {
                return Err(io::Error::new(
                    io::ErrorKind::TimedOut,
                    format!(
                        "another resonance has held the lock for over {} s",
                        LOCK_WAIT.as_secs()
                    ),
                ));
            }
            Err(fs::TryLockError::Error(e)) => return Err(e),
        }
    }
}

/// Writes `bytes` to `path` atomically: a temporary file beside it, fsync, rename, fsync
/// of the directory.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let file_name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "progress.json".to_string());
    let mut attempt = 0u32;
    let (tmp, mut file) = loop {
        let tmp = dir.join(format!(".{file_name}.tmp-{}-{attempt}", std::process::id()));
        match OpenOptions::new().write(true).create_new(true).open(&tmp) {
            Ok(f) => break (tmp, f),
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists && attempt < 1000 => attempt += 1,
            Err(e) => return Err(e),
        }
    };
    let written = file.write_all(bytes).and_then(|()| file.sync_all());
    drop(file);
    if let Err(e) = written.and_then(|()| fs::rename(&tmp, path)) {
        let _ = fs::remove_file(&tmp);
        return Err(e);
    }
    sync_parent(path);
    Ok(())
}

/// Makes a rename in `path`'s directory durable (where the platform allows it).
fn sync_parent(path: &Path) {
    #[cfg(unix)]
    {
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        if let Ok(d) = File::open(dir) {
            let _ = d.sync_all();
        }
    }
    #[cfg(not(unix))]
    let _ = path;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn xdg_wins_when_absolute() {
        let p = path_from(Some("/x/data".into()), Some("/home/u/.local/share".into()));
        assert_eq!(p, Some(PathBuf::from("/x/data/resonance/progress.json")));
        let p = path_from(Some("relative".into()), Some("/home/u/.local/share".into()));
        assert_eq!(
            p,
            Some(PathBuf::from(
                "/home/u/.local/share/resonance/progress.json"
            ))
        );
        assert_eq!(path_from(None, None), None);
    }

    #[test]
    fn merge_adds_deltas_and_keeps_newer_lesson() {
        let rec = |a, r, h| TopicRecord {
            attempts: a,
            right_first_time: r,
            hints_used: h,
        };
        let mut base = ProgressData::default();
        base.topics.insert("roots".into(), rec(2, 1, 0));
        let mut ours = base.clone();
        ours.topics.insert("roots".into(), rec(5, 2, 1));
        let mut disk = base.clone();
        disk.topics.insert("roots".into(), rec(4, 4, 0));
        disk.topics.insert("future_topic".into(), rec(1, 1, 1));
        disk.last_lesson = Some(7);
        let m = merge(&disk, &base, &ours);
        assert_eq!(m.topics["roots"], rec(7, 5, 1));
        assert_eq!(m.topics["future_topic"], rec(1, 1, 1));
        assert_eq!(m.last_lesson, Some(7));
    }
}
