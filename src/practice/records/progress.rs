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
//!   loaded (or last saved) to what is there now;
//! - what this version does not know is kept: the file's JSON is read as a whole, the
//!   parts that reading it as [`ProgressData`] drops are set aside ([`Unknown`]), and a
//!   save writes them back beside the known fields — at any depth, inside topic records
//!   too. What is known is written as this version holds it (so a map entry it removed
//!   stays removed). A file of a newer format than [`FORMAT_VERSION`] is never written:
//!   the session's progress stays in memory, with one warning;
//! - a symlinked file is followed: its target is replaced atomically (the link stays a
//!   link), and a file's permissions are kept;
//! - only a regular file is read (a FIFO or device is refused, never opened for a read
//!   that could block), of at most [`MAX_FILE`] bytes;
//! - temporary files left by a process that died mid-save are removed at the next save;
//! - a lock held by another tutor is waited for in the background, never by the caller:
//!   [`ProgressStore::save`] then returns at once, and the save completes on its own
//!   thread (dropping the store waits for it, and saves what is still unsaved);
//! - a failure like the last one is not reported again: a full disk is one warning
//!   naming the file and the reason, not one per answer.

use super::record::{Records, TopicRecord};
use super::schedule::{self, Grade, Memory, Standing};
use crate::model::Params;
use crate::practice::question::Topic;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::BTreeMap;
use std::ffi::OsString;
use std::fmt;
use std::fs::{self, File, OpenOptions};
use std::io::{self, Read as _, Write};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

/// Version written into new files.
pub const FORMAT_VERSION: u32 = 1;
/// How long a save waits for another tutor holding the lock (in the background).
pub const LOCK_WAIT: Duration = Duration::from_secs(10);
/// Largest progress file read, in bytes.
pub const MAX_FILE: u64 = 16 << 20;
/// A temporary file this old is left over whoever wrote it (a live save takes
/// milliseconds), even if its process number has been taken by another process since.
pub const STALE_TEMP: Duration = Duration::from_secs(3600);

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
    /// The first answer to each lesson's checkpoint, by lesson id; later answers are not
    /// kept.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub checkpoints: BTreeMap<String, CheckpointAnswer>,
    /// How many questions Practice (and exam rounds) marked with each misconception, by
    /// its id; the checkpoints' are counted from `checkpoints`.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub misconceptions: BTreeMap<String, u32>,
}

/// A misconception met this many times (in checkpoints and Practice's marks together)
/// brings its topic back for review: once may be a slip, twice is a habit.
pub const REPEATED: u32 = 2;

/// A checkpoint's first answer: right, or the misconception the wrong choice revealed.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct CheckpointAnswer {
    pub at: chrono::DateTime<chrono::Utc>,
    pub right: bool,
    /// The misconception's id (see `lessons/README.md`), for a wrong choice.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub misconception: Option<String>,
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
    /// Marks gained and available (a single question is worth 2); 0 in rounds marked
    /// before rounds were scored in marks.
    #[serde(default)]
    pub marks: u32,
    #[serde(default)]
    pub out_of: u32,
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
    /// The whole JSON document last read or written: what a save writes the known fields
    /// over when the file cannot be read back at save time.
    raw: Value,
    /// The format of a file newer than this version, which is never written.
    newer: Option<u32>,
    /// A save running in the background (waiting for another tutor's lock).
    pending: Option<Pending>,
    /// A save was asked for and has not been done yet (it waits for the pending one).
    wanted: bool,
    /// The last failure reported, so that the same one is not reported again.
    last_failure: Option<String>,
}

/// A save on its own thread: what the store held when it started, and where its
/// outcome lands.
#[derive(Debug, Clone)]
struct Pending {
    snapshot: ProgressData,
    outcome: Arc<Mutex<Option<Result<Saved, ProgressError>>>>,
}

/// What a finished save wrote.
#[derive(Debug, Clone)]
struct Saved {
    merged: ProgressData,
    raw: Value,
    warnings: Vec<String>,
    newer: Option<u32>,
}

enum Read {
    Missing,
    /// The known fields, and the whole document.
    Parsed(Box<ProgressData>, Value),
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
            raw: Value::Object(serde_json::Map::new()),
            newer: None,
            pending: None,
            wanted: false,
            last_failure: None,
        }
    }

    /// Loads `path` (a missing file is an empty record). An unparseable file is moved aside
    /// and reported in the warnings. An error means the file exists but cannot be read
    /// (permissions, a directory in the way); nothing was changed on disk.
    pub fn open(path: impl Into<PathBuf>) -> Result<(ProgressStore, Vec<String>), ProgressError> {
        let path = path.into();
        let mut warnings = Vec::new();
        let mut store = ProgressStore::in_memory();
        match read(&path)? {
            Read::Missing => {}
            Read::Parsed(mut d, raw) => {
                store.newer = newer(&d);
                d.upgrade(chrono::Utc::now());
                store.data = *d;
                store.raw = raw;
            }
            Read::MovedAside(w) => warnings.push(w),
        }
        if let Some(v) = store.newer {
            warnings.push(newer_warning(&path, v));
        }
        store.base = store.data.clone();
        store.path = Some(path);
        Ok((store, warnings))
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

    /// Brings `topic` back for review at once: a misconception met outside Practice (in a
    /// lesson checkpoint) counts as a wrong attempt at `at`, due at `at`.
    pub fn bring_back(&mut self, topic: Topic, at: chrono::DateTime<chrono::Utc>) {
        self.review(topic, Grade::Wrong, at);
        if let Some(m) = self.data.schedule.get_mut(topic.id()) {
            m.due = at;
        }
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

    /// Keeps a checkpoint's answer if it is the first for `lesson`; returns whether it was.
    pub fn record_checkpoint(&mut self, lesson: &str, answer: CheckpointAnswer) -> bool {
        if self.data.checkpoints.contains_key(lesson) {
            return false;
        }
        self.data.checkpoints.insert(lesson.to_string(), answer);
        true
    }

    /// The checkpoints' first answers, by lesson.
    pub fn checkpoints(&self) -> &BTreeMap<String, CheckpointAnswer> {
        &self.data.checkpoints
    }

    /// Counts a question Practice marked with misconception `id`; returns how many times
    /// it has now been met, checkpoints included.
    pub fn record_misconception(&mut self, id: &str) -> u32 {
        let n = self.data.misconceptions.entry(id.to_string()).or_default();
        *n = n.saturating_add(1);
        self.times_met(id)
    }

    /// How many times misconception `id` was met: checkpoints' first answers that revealed
    /// it, and questions Practice marked with it.
    pub fn times_met(&self, id: &str) -> u32 {
        let checkpoints = self
            .data
            .checkpoints
            .values()
            .filter(|a| a.misconception.as_deref() == Some(id))
            .count();
        let practice = self.data.misconceptions.get(id).copied().unwrap_or(0);
        u32::try_from(checkpoints)
            .unwrap_or(u32::MAX)
            .saturating_add(practice)
    }

    /// Makes `topic` due for review at `at` without grading an attempt (one already
    /// graded brought it here).
    pub fn due_now(&mut self, topic: Topic, at: chrono::DateTime<chrono::Utc>) {
        match self.data.schedule.get_mut(topic.id()) {
            Some(m) => m.due = m.due.min(at),
            None => self.bring_back(topic, at),
        }
    }

    /// Each misconception met, in the checkpoints' first answers and in Practice's marks,
    /// with how many times, most often first.
    pub fn misconceptions_met(&self) -> Vec<(String, u32)> {
        let mut counts: BTreeMap<&str, u32> = BTreeMap::new();
        for a in self.data.checkpoints.values() {
            if let Some(m) = &a.misconception {
                *counts.entry(m.as_str()).or_default() += 1;
            }
        }
        for (m, n) in &self.data.misconceptions {
            let c = counts.entry(m.as_str()).or_default();
            *c = c.saturating_add(*n);
        }
        counts.retain(|_, n| *n > 0);
        let mut out: Vec<(String, u32)> = counts
            .into_iter()
            .map(|(m, n)| (m.to_string(), n))
            .collect();
        out.sort_by(|a, b| b.1.cmp(&a.1).then_with(|| a.0.cmp(&b.0)));
        out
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
    ///
    /// Never waits for another tutor: when the lock is held, the save goes on in the
    /// background and this returns at once; its outcome (and anything changed
    /// meanwhile) is taken up by the next call, or by dropping the store. A failure just
    /// like the last one reported is not reported again.
    pub fn save(&mut self) -> Result<Vec<String>, ProgressError> {
        let Some(path) = self.path.clone() else {
            return Ok(Vec::new());
        };
        self.wanted = true;
        let mut warnings = match self.collect(false) {
            Some(Ok(w)) => w,
            Some(Err(e)) => return self.report(e),
            // Still running: this save's changes go in when it is done.
            None if self.pending.is_some() => return Ok(Vec::new()),
            None => Vec::new(),
        };
        if self.newer.is_some() {
            // Said once, when the file was found; it is never written.
            self.wanted = false;
            return Ok(warnings);
        }
        let target = resolve(&path);
        let fail = |action: &'static str| {
            let path = path.clone();
            move |source: io::Error| ProgressError {
                path,
                action,
                source,
            }
        };
        if let Some(dir) = target.parent().filter(|d| !d.as_os_str().is_empty())
            && let Err(e) = fs::create_dir_all(dir).map_err(fail("create the folder of"))
        {
            return self.report(e);
        }
        let lock = match try_lock(&target) {
            Ok(Some(lock)) => lock,
            Ok(None) => {
                self.in_background(path, target);
                return Ok(warnings);
            }
            Err(e) => return self.report(fail("lock")(e)),
        };
        let outcome = save_locked(&path, &target, &self.base, &self.data, &self.raw);
        drop(lock);
        match outcome {
            Ok(saved) => {
                warnings.extend(self.apply(saved, None));
                Ok(warnings)
            }
            Err(e) => self.report(e),
        }
    }

    /// Waits for a save running in the background, then saves what is still unsaved,
    /// waiting for the lock (up to [`LOCK_WAIT`]) if another tutor holds it. For the end
    /// of a session; dropping the store does the same.
    pub fn flush(&mut self) -> Result<Vec<String>, ProgressError> {
        let mut warnings = match self.collect(true) {
            Some(Ok(w)) => w,
            Some(Err(e)) => {
                self.wanted = false;
                return Err(e);
            }
            None => Vec::new(),
        };
        if !self.wanted {
            return Ok(warnings);
        }
        let Some(path) = self.path.clone() else {
            return Ok(warnings);
        };
        self.wanted = false;
        if self.newer.is_some() {
            return Ok(warnings);
        }
        let target = resolve(&path);
        let lock = lock(&target).map_err(|source| ProgressError {
            path: path.clone(),
            action: "lock",
            source,
        })?;
        let saved = save_locked(&path, &target, &self.base, &self.data, &self.raw)?;
        drop(lock);
        warnings.extend(self.apply(saved, None));
        Ok(warnings)
    }

    /// Takes up a finished background save (waiting for it if `wait`): Some(outcome)
    /// when one finished, None when none ran or it is still running.
    fn collect(&mut self, wait: bool) -> Option<Result<Vec<String>, ProgressError>> {
        let pending = self.pending.as_ref()?;
        let start = Instant::now();
        let outcome = loop {
            if let Ok(mut slot) = pending.outcome.lock()
                && let Some(outcome) = slot.take()
            {
                break outcome;
            }
            // The thread gives up on the lock after LOCK_WAIT; this only guards
            // against a thread that died.
            if !wait || start.elapsed() > LOCK_WAIT * 2 {
                if wait {
                    self.pending = None;
                }
                return None;
            }
            std::thread::sleep(Duration::from_millis(5));
        };
        let pending = self.pending.take()?;
        Some(match outcome {
            Ok(saved) => Ok(self.apply(saved, Some(&pending.snapshot))),
            Err(e) => Err(e),
        })
    }

    /// Makes a finished save the new base. `snapshot` is what the store held when a
    /// background save started: changes made since are kept on top.
    fn apply(&mut self, saved: Saved, snapshot: Option<&ProgressData>) -> Vec<String> {
        self.data = match snapshot {
            Some(snap) => merge(&saved.merged, snap, &self.data),
            None => saved.merged.clone(),
        };
        if snapshot.is_none() || self.data == saved.merged {
            self.wanted = false;
        }
        self.base = saved.merged;
        self.raw = saved.raw;
        self.last_failure = None;
        let mut warnings = saved.warnings;
        if let (None, Some(v)) = (self.newer, saved.newer) {
            // Another tutor, newer than this one, wrote the file meanwhile.
            warnings.push(newer_warning(
                self.path.as_deref().unwrap_or(Path::new("")),
                v,
            ));
        }
        self.newer = self.newer.or(saved.newer);
        warnings
    }

    /// Starts the save on its own thread, which waits for the lock.
    fn in_background(&mut self, path: PathBuf, target: PathBuf) {
        let outcome = Arc::new(Mutex::new(None));
        let slot = Arc::clone(&outcome);
        let (base, data, raw) = (self.base.clone(), self.data.clone(), self.raw.clone());
        let work = move || {
            let result = lock(&target)
                .map_err(|source| ProgressError {
                    path: path.clone(),
                    action: "lock",
                    source,
                })
                .and_then(|lock| {
                    let saved = save_locked(&path, &target, &base, &data, &raw);
                    drop(lock);
                    saved
                });
            if let Ok(mut slot) = slot.lock() {
                *slot = Some(result);
            }
        };
        // Without a thread to be had, the save stays wanted and is tried again next time.
        if std::thread::Builder::new()
            .name("progress-save".into())
            .spawn(work)
            .is_ok()
        {
            self.pending = Some(Pending {
                snapshot: self.data.clone(),
                outcome,
            });
        }
    }

    /// A failure, unless it is the one reported last time.
    fn report(&mut self, e: ProgressError) -> Result<Vec<String>, ProgressError> {
        let text = e.to_string();
        if self.last_failure.as_deref() == Some(text.as_str()) {
            return Ok(Vec::new());
        }
        self.last_failure = Some(text);
        Err(e)
    }
}

impl Drop for ProgressStore {
    /// A save that was asked for is done before the store goes: a background one is
    /// waited for, and changes made after it are saved.
    fn drop(&mut self) {
        if self.wanted || self.pending.is_some() {
            let _ = self.flush();
        }
    }
}

/// The format of `d` when it is newer than this version's.
fn newer(d: &ProgressData) -> Option<u32> {
    (d.version > FORMAT_VERSION).then_some(d.version)
}

fn newer_warning(path: &Path, version: u32) -> String {
    format!(
        "{} was written by a newer resonance (format {version}; this one writes {FORMAT_VERSION}): \
         it is left as it is, and this session's progress is kept in memory only",
        path.display()
    )
}

/// Under the lock: reads the file again, merges, writes the known fields over the whole
/// document (keeping what this version does not know), and replaces the file.
fn save_locked(
    path: &Path,
    target: &Path,
    base: &ProgressData,
    data: &ProgressData,
    raw: &Value,
) -> Result<Saved, ProgressError> {
    let fail = |action: &'static str| {
        move |source: io::Error| ProgressError {
            path: path.to_path_buf(),
            action,
            source,
        }
    };
    remove_stale_temps(target);
    let mut warnings = Vec::new();
    let (on_disk, mut doc) = match read(target).map_err(|e| ProgressError {
        path: path.to_path_buf(),
        ..e
    })? {
        Read::Missing => (
            ProgressData::default(),
            Value::Object(serde_json::Map::new()),
        ),
        Read::Parsed(d, raw) => (*d, raw),
        Read::MovedAside(w) => {
            warnings.push(w);
            // What this store last knew of the file stands in for it.
            (base.clone(), raw.clone())
        }
    };
    if let Some(v) = newer(&on_disk) {
        // A newer tutor wrote it since: leave it, keep this session in memory.
        return Ok(Saved {
            merged: data.clone(),
            raw: doc,
            warnings,
            newer: Some(v),
        });
    }
    let merged = merge(&on_disk, base, data);
    let encode =
        |d: &ProgressData| serde_json::to_value(d).map_err(|e| fail("encode")(io::Error::other(e)));
    let unknown = Unknown::of(&doc, &encode(&on_disk)?);
    doc = encode(&merged)?;
    unknown.add_to(&mut doc);
    let mut text =
        serde_json::to_string_pretty(&doc).map_err(|e| fail("encode")(io::Error::other(e)))?;
    text.push('\n');
    write_atomic(target, text.as_bytes()).map_err(fail("write"))?;
    Ok(Saved {
        merged,
        raw: doc,
        warnings,
        newer: None,
    })
}

/// The parts of a progress document that this version does not read: fields
/// [`ProgressData`] has no place for, at any depth.
#[derive(Debug, Default)]
struct Unknown(BTreeMap<String, Part>);

#[derive(Debug)]
enum Part {
    /// A field this version has no name for, with its whole value.
    Whole(Value),
    /// A known field holding an object, with what is unknown inside it.
    Inside(Unknown),
}

impl Unknown {
    /// What `raw` holds beyond `known` (the same document read as [`ProgressData`] and
    /// written again).
    fn of(raw: &Value, known: &Value) -> Unknown {
        let mut out = Unknown::default();
        let (Value::Object(raw), Value::Object(known)) = (raw, known) else {
            return out;
        };
        for (key, value) in raw {
            match known.get(key) {
                None => {
                    out.0.insert(key.clone(), Part::Whole(value.clone()));
                }
                Some(k) => {
                    let inside = Unknown::of(value, k);
                    if !inside.0.is_empty() {
                        out.0.insert(key.clone(), Part::Inside(inside));
                    }
                }
            }
        }
        out
    }

    /// Puts these parts back into `doc`: an unknown field where `doc` has none, and what
    /// was unknown inside a known object into that object if it is still there.
    fn add_to(self, doc: &mut Value) {
        let Value::Object(map) = doc else { return };
        for (key, part) in self.0 {
            match part {
                Part::Whole(value) => {
                    map.entry(key).or_insert(value);
                }
                Part::Inside(inside) => {
                    if let Some(v) = map.get_mut(&key) {
                        inside.add_to(v);
                    }
                }
            }
        }
    }
}

/// The file a path names, symlinks followed (relative ones from the link's folder), so
/// that a save replaces the target and the link stays. A dangling link names the file it
/// would create.
fn resolve(path: &Path) -> PathBuf {
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        match fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => match fs::read_link(&p) {
                Ok(t) if t.is_absolute() => p = t,
                Ok(t) => {
                    p = p.parent().map_or_else(|| t.clone(), |d| d.join(&t));
                }
                Err(_) => break,
            },
            _ => break,
        }
    }
    p
}

/// Removes `.progress.json.tmp-<pid>-<n>` files beside `target` whose process is gone
/// (or that are older than [`STALE_TEMP`]); another live tutor's are left alone.
fn remove_stale_temps(target: &Path) {
    let (Some(dir), Some(name)) = (target.parent(), target.file_name()) else {
        return;
    };
    let dir = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    let prefix = format!(".{}.tmp-", name.to_string_lossy());
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let file = entry.file_name();
        let Some(rest) = file.to_str().and_then(|f| f.strip_prefix(&prefix)) else {
            continue;
        };
        let pid = rest.split('-').next().and_then(|p| p.parse::<u32>().ok());
        let old = entry
            .metadata()
            .and_then(|m| m.modified())
            .ok()
            .and_then(|t| t.elapsed().ok())
            .is_some_and(|age| age > STALE_TEMP);
        let dead = pid.is_some_and(|p| p != std::process::id() && !alive(p));
        if old || dead {
            let _ = fs::remove_file(entry.path());
        }
    }
}

/// Whether a process with this number exists.
fn alive(pid: u32) -> bool {
    #[cfg(unix)]
    {
        let Ok(pid) = libc::pid_t::try_from(pid) else {
            return false;
        };
        // SAFETY: signal 0 only checks that the process exists; nothing is sent.
        let rc = unsafe { libc::kill(pid, 0) };
        rc == 0 || io::Error::last_os_error().raw_os_error() == Some(libc::EPERM)
    }
    #[cfg(not(unix))]
    {
        let _ = pid;
        true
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
            marks: now.marks.saturating_sub(before.marks),
            marks_out_of: now.marks_out_of.saturating_sub(before.marks_out_of),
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
    // A checkpoint's first answer: ours if we gave one and the file's is later or absent.
    for (lesson, a) in &ours.checkpoints {
        if !base.checkpoints.contains_key(lesson)
            && out.checkpoints.get(lesson).is_none_or(|t| t.at > a.at)
        {
            out.checkpoints.insert(lesson.clone(), a.clone());
        }
    }
    // Counters: what we added to the file's.
    for (id, n) in &ours.misconceptions {
        let delta = n.saturating_sub(base.misconceptions.get(id).copied().unwrap_or(0));
        if delta > 0 {
            let c = out.misconceptions.entry(id.clone()).or_default();
            *c = c.saturating_add(delta);
        }
    }
    let extra = out.exams.len().saturating_sub(MAX_EXAMS);
    out.exams.drain(..extra);
    if ours.last_lesson != base.last_lesson || ours.last_setup != base.last_setup {
        out.last_lesson = ours.last_lesson;
        out.last_setup = ours.last_setup;
    }
    out
}

/// The bytes of `path` if it is a regular file of at most [`MAX_FILE`] bytes; None if
/// there is no file. A FIFO or a device is refused without opening it for a blocking
/// read.
fn read_regular(path: &Path) -> io::Result<Option<Vec<u8>>> {
    let refuse = |kind: &str| {
        io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("it is {kind}, not a regular file"),
        )
    };
    let meta = match fs::metadata(path) {
        Ok(m) => m,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(e),
    };
    let kind = |m: &fs::Metadata| -> Option<&'static str> {
        let t = m.file_type();
        if t.is_file() {
            return None;
        }
        if t.is_dir() {
            return Some("a folder");
        }
        #[cfg(unix)]
        {
            use std::os::unix::fs::FileTypeExt;
            if t.is_fifo() {
                return Some("a FIFO (named pipe)");
            }
            if t.is_char_device() || t.is_block_device() {
                return Some("a device");
            }
        }
        Some("not a file")
    };
    if let Some(k) = kind(&meta) {
        return Err(refuse(k));
    }
    let mut options = OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NONBLOCK);
    }
    let file = options.open(path)?;
    if let Some(k) = kind(&file.metadata()?) {
        return Err(refuse(k));
    }
    let mut bytes = Vec::new();
    file.take(MAX_FILE + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > MAX_FILE {
        return Err(io::Error::new(
            io::ErrorKind::InvalidData,
            format!("it is larger than {} MiB", MAX_FILE >> 20),
        ));
    }
    Ok(Some(bytes))
}

fn read(path: &Path) -> Result<Read, ProgressError> {
    let bytes = match read_regular(path) {
        Ok(Some(b)) => b,
        Ok(None) => return Ok(Read::Missing),
        Err(source) => {
            return Err(ProgressError {
                path: path.to_path_buf(),
                action: "read",
                source,
            });
        }
    };
    let problem = match parse(&bytes) {
        Ok((d, doc)) => return Ok(Read::Parsed(Box::new(d), doc)),
        Err(problem) => problem,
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

/// A progress file's bytes read: the known fields and the whole document, or what is
/// wrong with them.
fn parse(bytes: &[u8]) -> Result<(ProgressData, Value), String> {
    let text = std::str::from_utf8(bytes).map_err(|e| format!("it is not UTF-8 text ({e})"))?;
    let doc = serde_json::from_str::<Value>(text)
        .map_err(|e| format!("it is not a progress file ({e})"))?;
    if !doc.is_object() {
        return Err("it is not a progress file (not a JSON object)".to_string());
    }
    let d =
        ProgressData::deserialize(&doc).map_err(|e| format!("it is not a progress file ({e})"))?;
    Ok((d, doc))
}

/// Reads a progress file and changes nothing: no lock is taken, nothing is written, and
/// a file that cannot be read stays as it is (a teacher's report reads students' files
/// this way). The store is in memory, never saved. An error says what is wrong with the
/// file: missing, not a regular file, not a progress file, or written by a newer
/// resonance (whose format this one may misread).
pub fn read_only(path: &Path) -> Result<ProgressStore, String> {
    let bytes = match read_regular(path) {
        Ok(Some(b)) => b,
        Ok(None) => return Err("there is no such file".to_string()),
        Err(e) => return Err(format!("cannot read it: {e}")),
    };
    let (d, raw) = parse(&bytes)?;
    if let Some(v) = newer(&d) {
        return Err(format!(
            "it was written by a newer resonance (format {v}; this one reads {FORMAT_VERSION})"
        ));
    }
    let mut store = ProgressStore::in_memory();
    store.base = d.clone();
    store.data = d;
    store.raw = raw;
    Ok(store)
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

fn open_lock(path: &Path) -> io::Result<File> {
    let mut name = path.as_os_str().to_os_string();
    name.push(".lock");
    OpenOptions::new()
        .create(true)
        .truncate(false)
        .write(true)
        .open(PathBuf::from(name))
}

/// The lock if it is free now; None if another tutor holds it.
fn try_lock(path: &Path) -> io::Result<Option<File>> {
    let file = open_lock(path)?;
    match file.try_lock() {
        Ok(()) => Ok(Some(file)),
        Err(fs::TryLockError::WouldBlock) => Ok(None),
        Err(fs::TryLockError::Error(e)) => Err(e),
    }
}

/// An exclusive advisory lock on `path.lock`, held until the file is dropped; waits up
/// to [`LOCK_WAIT`] for another tutor holding it.
fn lock(path: &Path) -> io::Result<File> {
    let file = open_lock(path)?;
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
    // The file keeps its permissions (a 0600 file stays private).
    let kept = match fs::metadata(path) {
        Ok(m) => file.set_permissions(m.permissions()),
        Err(_) => Ok(()),
    };
    let written = kept
        .and_then(|()| file.write_all(bytes))
        .and_then(|()| file.sync_all());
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
    fn unknown_parts_go_back_and_removed_known_entries_stay_removed() {
        let raw = serde_json::json!({
            "version": 1,
            "theme": "dark",
            "topics": {
                "roots": {"attempts": 1, "right_first_time": 0, "hints_used": 0, "streak": 3},
                "gone": {"attempts": 2, "right_first_time": 0, "hints_used": 0, "streak": 1}
            }
        });
        let Ok(read) = ProgressData::deserialize(&raw) else {
            panic!("the document reads")
        };
        let Ok(known) = serde_json::to_value(&read) else {
            panic!("encodes")
        };
        let unknown = Unknown::of(&raw, &known);
        // This version then drops the "gone" topic and changes "roots".
        let mut now = read.clone();
        now.topics.remove("gone");
        if let Some(r) = now.topics.get_mut("roots") {
            r.attempts = 5;
        }
        let Ok(mut doc) = serde_json::to_value(&now) else {
            panic!("encodes")
        };
        unknown.add_to(&mut doc);
        assert_eq!(doc["theme"], "dark");
        assert_eq!(doc["topics"]["roots"]["streak"], 3);
        assert_eq!(doc["topics"]["roots"]["attempts"], 5);
        assert!(doc["topics"].get("gone").is_none(), "{doc}");
    }

    #[test]
    fn merge_adds_deltas_and_keeps_newer_lesson() {
        let rec = |a, r, h| TopicRecord {
            attempts: a,
            right_first_time: r,
            hints_used: h,
            ..Default::default()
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
