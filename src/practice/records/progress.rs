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
//! - nothing is written where it should not be, as on a shared machine `less`, `vim` and
//!   `tmux` take care: a link is followed only when it and the file it names belong to
//!   the user running the tutor and that file is a regular file (its target is then
//!   replaced atomically and the link stays a link); a link to nothing is never created
//!   through; a folder or file of another user is never written; no folder is made
//!   except the data folder and the file's own folder in it. Otherwise the store says
//!   why, naming the path, and keeps the session in memory. A read-only file is read
//!   and never written (said once). Files are made 0600 in a 0700 folder, and a file
//!   replaced keeps its permissions;
//! - only a regular file is read (a FIFO or device is refused, never opened for a read
//!   that could block), of at most [`MAX_FILE`] bytes;
//! - temporary files left by a process that died mid-save are removed at the next save;
//! - a lock held by another tutor is waited for in the background, never by the caller,
//!   for as long as it is held: [`ProgressStore::save`] then returns at once, and the save
//!   completes on its own thread. At the end of a session ([`ProgressStore::finish`], or
//!   dropping the store) the lock is waited for [`EXIT_WAIT`] at most; then the session
//!   goes to a recovery file beside the progress file, merged in at the next start;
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
/// How long the end of a session waits for another tutor's lock before it keeps the
/// session in a recovery file instead (see [`ProgressStore::finish`]).
pub const EXIT_WAIT: Duration = Duration::from_secs(3);
/// How often a save waiting for the lock tries it again.
const LOCK_POLL: Duration = Duration::from_millis(25);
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
    /// The data folder (`$XDG_DATA_HOME`) that the file's own folder is made in: a save
    /// may make both. None: only the file's own folder may be made.
    data_dir: Option<PathBuf>,
    /// What the file held when last read or written by this store.
    base: ProgressData,
    /// `base` with this store's changes.
    data: ProgressData,
    /// The whole JSON document last read or written: what a save writes the known fields
    /// over when the file cannot be read back at save time.
    raw: Value,
    /// The format of a file newer than this version, which is never written.
    newer: Option<u32>,
    /// Why this store never writes its file, said once when it was opened: a link it may
    /// not follow, a folder or file of another user, a read-only file, or no file at all.
    refused: Option<Refused>,
    /// A save running in the background (waiting for another tutor's lock).
    pending: Option<Pending>,
    /// A save was asked for and has not been done yet (it waits for the pending one).
    wanted: bool,
    /// The last failure reported, so that the same one is not reported again.
    last_failure: Option<String>,
}

/// A save on its own thread: what the store held when it started, where its outcome
/// lands, and what it shares with the store while it waits for the lock.
#[derive(Debug, Clone)]
struct Pending {
    snapshot: ProgressData,
    outcome: Arc<Mutex<Option<Result<Saved, ProgressError>>>>,
    control: Arc<Mutex<Control>>,
}

/// Between a background save and its store: the store gave up on it (the session ended
/// while the lock stayed held), or it took the lock and is writing.
#[derive(Debug, Default)]
struct Control {
    cancelled: bool,
    started: bool,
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

/// How a session's progress ended up ([`ProgressStore::finish`]).
#[derive(Debug, Clone, PartialEq)]
pub enum End {
    /// On disk, or nothing was left to save, or the store is in memory by choice.
    Saved,
    /// Another tutor held the lock past the wait: the session is in this recovery file
    /// beside the progress file, and is merged into it at the next start.
    Recovered(PathBuf),
    /// Not saved, and why.
    NotSaved(String),
}

impl ProgressStore {
    /// A store that is never written (`--no-save`).
    pub fn in_memory() -> ProgressStore {
        ProgressStore {
            path: None,
            data_dir: None,
            base: ProgressData::default(),
            data: ProgressData::default(),
            raw: Value::Object(serde_json::Map::new()),
            newer: None,
            refused: None,
            pending: None,
            wanted: false,
            last_failure: None,
        }
    }

    /// A store that cannot save, for this reason (said as the warning, and again when
    /// the session ends unsaved).
    fn refusing(path: Option<PathBuf>, refused: Refused) -> (ProgressStore, Vec<String>) {
        let mut store = ProgressStore::in_memory();
        store.path = path;
        let said = refused.said.clone();
        store.refused = Some(refused);
        (store, vec![said])
    }

    /// Loads `path` (a missing file is an empty record). An unparseable file is moved aside
    /// and reported in the warnings. An error means the file exists but cannot be read
    /// (permissions, a directory in the way); nothing was changed on disk.
    ///
    /// A file this store may not write (see [`inspect`]) is not read either: the store
    /// keeps the session in memory, and the warning names the path and why. A read-only
    /// file is read and never written. Sessions kept in recovery files beside the file
    /// (see [`ProgressStore::finish`]) are merged into it, when no other tutor is saving.
    pub fn open(path: impl Into<PathBuf>) -> Result<(ProgressStore, Vec<String>), ProgressError> {
        ProgressStore::open_in(path.into(), None)
    }

    fn open_in(
        path: PathBuf,
        data_dir: Option<PathBuf>,
    ) -> Result<(ProgressStore, Vec<String>), ProgressError> {
        let mut warnings = Vec::new();
        let mut read_only = false;
        let folder_ok = match check_folder(&path, data_dir.as_deref(), false) {
            Err(Folder::Refused(why)) => {
                return Ok(ProgressStore::refusing(Some(path), Refused::kept(why)));
            }
            Err(Folder::Io(_)) => false,
            Ok(()) => true,
        };
        if folder_ok {
            match inspect(&path) {
                Err(Refusal::Refused(why)) => {
                    return Ok(ProgressStore::refusing(Some(path), Refused::kept(why)));
                }
                Err(Refusal::ReadOnly) => read_only = true,
                Ok(_) => {}
            }
        }
        let mut store = ProgressStore::in_memory();
        store.data_dir = data_dir;
        match read(&path, !read_only)? {
            Read::Missing => {}
            Read::Parsed(mut d, raw) => {
                store.newer = newer(&d);
                d.upgrade(chrono::Utc::now());
                store.data = *d;
                store.raw = raw;
            }
            Read::MovedAside(w) => warnings.push(w),
        }
        if read_only {
            let refused = Refused {
                said: read_only_warning(&path),
                why: format!("{} is read-only, so it was left as it is", path.display()),
            };
            warnings.push(refused.said.clone());
            store.refused = Some(refused);
        } else if let Some(v) = store.newer {
            warnings.push(newer_warning(&path, v));
        }
        store.base = store.data.clone();
        store.path = Some(path);
        if store.refused.is_none() && store.newer.is_none() {
            warnings.extend(store.take_in_recoveries());
        }
        Ok((store, warnings))
    }

    /// The store the tutor uses: in memory with `no_save`, otherwise the default path.
    /// Never fails: any problem becomes a warning and the session goes on in memory.
    pub fn open_default(no_save: bool) -> (ProgressStore, Vec<String>) {
        if no_save {
            return (ProgressStore::in_memory(), Vec::new());
        }
        let Some(path) = default_path() else {
            let why = "no data directory was found (set XDG_DATA_HOME)";
            return ProgressStore::refusing(
                None,
                Refused {
                    said: format!("{why}: progress is kept for this session only"),
                    why: why.to_string(),
                },
            );
        };
        let data_dir = path.parent().and_then(Path::parent).map(Path::to_path_buf);
        match ProgressStore::open_in(path, data_dir) {
            Ok(opened) => opened,
            Err(e) => ProgressStore::refusing(
                None,
                Refused {
                    said: format!("{e}; progress is kept for this session only"),
                    why: e.to_string(),
                },
            ),
        }
    }

    /// Why this session's progress is not all on disk, if it is not: what the store said
    /// when it was opened (a link it may not follow, a read-only file, a newer file), or
    /// the last save's failure. None while saves succeed, or wait for another tutor.
    pub fn problem(&self) -> Option<String> {
        if let Some(refused) = &self.refused {
            return Some(refused.said.clone());
        }
        if let (Some(path), Some(v)) = (&self.path, self.newer) {
            return Some(newer_warning(path, v));
        }
        self.last_failure.clone()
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
    /// memory, or when the store refused the file on opening, it does nothing.
    ///
    /// Never waits for another tutor: when the lock is held, the save goes on in the
    /// background, waiting for as long as the lock is held, and this returns at once; its
    /// outcome (and anything changed meanwhile) is taken up by the next call, or by
    /// [`ProgressStore::finish`]. A failure just like the last one reported is not
    /// reported again.
    pub fn save(&mut self) -> Result<Vec<String>, ProgressError> {
        let Some(path) = self.path.clone() else {
            return Ok(Vec::new());
        };
        if self.refused.is_some() {
            // Said once, when the file was opened; it is never written.
            return Ok(Vec::new());
        }
        self.wanted = true;
        let mut warnings = match self.collect(None) {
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
        let place = match place(&path, self.data_dir.as_deref()) {
            Ok(p) => p,
            Err(e) => return self.report(e),
        };
        let lock = match try_lock(&path) {
            Ok(Some(lock)) => lock,
            Ok(None) => {
                self.in_background(path);
                return Ok(warnings);
            }
            Err(source) => {
                return self.report(ProgressError {
                    path,
                    action: "lock",
                    source,
                });
            }
        };
        let outcome = save_locked(&path, &place, &self.base, &self.data, &self.raw);
        drop(lock);
        match outcome {
            Ok(saved) => {
                warnings.extend(self.apply(saved, None));
                Ok(warnings)
            }
            Err(e) => self.report(e),
        }
    }

    /// Ends the session's saving: a save waiting in the background for another tutor's
    /// lock is given until `wait` has passed, and what is still unsaved is saved, waiting
    /// for the lock until then too. `waiting` is called (once, with the lock file) when
    /// that wait begins, so that the caller can say why it pauses. If the lock is still
    /// held after `wait`, the session is written to a recovery file beside the progress
    /// file, which the next start merges in: nothing is lost to a lock.
    pub fn finish(&mut self, wait: Duration, mut waiting: impl FnMut(&Path)) -> End {
        let deadline = Instant::now() + wait;
        let mut told = false;
        let mut tell = |path: &Path| {
            if !told {
                told = true;
                waiting(&lock_path(path));
            }
        };
        let mut failure = None;
        if let (Some(pending), Some(path)) = (&self.pending, &self.path) {
            if !pending.done() {
                tell(path);
            }
            if let Some(Err(e)) = self.collect(Some(deadline)) {
                failure = Some(e.to_string());
            }
        }
        self.wanted = false;
        if !self.is_dirty() {
            return failure.map_or(End::Saved, End::NotSaved);
        }
        if let Some(refused) = &self.refused {
            return End::NotSaved(refused.why.clone());
        }
        let Some(path) = self.path.clone() else {
            // In memory by choice (--no-save).
            return End::Saved;
        };
        if let Some(v) = self.newer {
            return End::NotSaved(format!(
                "{} was written by a newer resonance (format {v}), so it was left as it is",
                path.display()
            ));
        }
        let place = match place(&path, self.data_dir.as_deref()) {
            Ok(p) => p,
            Err(e) => return End::NotSaved(e.to_string()),
        };
        let lock = loop {
            match try_lock(&path) {
                Ok(Some(lock)) => break lock,
                Ok(None) if Instant::now() < deadline => {
                    tell(&path);
                    std::thread::sleep(LOCK_POLL);
                }
                Ok(None) => return self.recover(&path),
                Err(source) => {
                    let e = ProgressError {
                        path,
                        action: "lock",
                        source,
                    };
                    return End::NotSaved(e.to_string());
                }
            }
        };
        let outcome = save_locked(&path, &place, &self.base, &self.data, &self.raw);
        drop(lock);
        match outcome {
            Ok(saved) => {
                self.apply(saved, None);
                End::Saved
            }
            Err(e) => End::NotSaved(e.to_string()),
        }
    }

    /// The session written to a recovery file beside `path`, which stayed locked.
    fn recover(&mut self, path: &Path) -> End {
        match write_recovery(path, &self.base, &self.data) {
            Ok(file) => {
                // Kept there: this store has nothing left to save.
                self.base = self.data.clone();
                End::Recovered(file)
            }
            Err(e) => End::NotSaved(format!(
                "{} stayed locked by another resonance, and the session could not be kept \
                 beside it either: {e}",
                path.display()
            )),
        }
    }

    /// Takes up a finished background save: Some(outcome) when one finished, None when
    /// none ran or it is still running. With `until`, waits for it until then; one still
    /// waiting for the lock at that moment is given up on (its changes stay unsaved in
    /// this store), and one already writing is waited for.
    fn collect(&mut self, until: Option<Instant>) -> Option<Result<Vec<String>, ProgressError>> {
        let pending = self.pending.as_ref()?;
        let mut until = until;
        let mut writing = false;
        let outcome = loop {
            if let Ok(mut slot) = pending.outcome.lock()
                && let Some(outcome) = slot.take()
            {
                break outcome;
            }
            match until {
                None => return None,
                Some(t) if Instant::now() >= t => {
                    if writing {
                        // A thread that died while writing: nothing more will come.
                        self.pending = None;
                        return None;
                    }
                    writing = pending.control.lock().is_ok_and(|mut c| {
                        if !c.started {
                            c.cancelled = true;
                        }
                        c.started
                    });
                    if !writing {
                        self.pending = None;
                        return None;
                    }
                    // It holds the lock: its write takes moments.
                    until = Some(Instant::now() + Duration::from_secs(10));
                }
                Some(_) => {}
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

    /// Starts the save on its own thread, which waits for the lock for as long as another
    /// tutor holds it (or until [`ProgressStore::finish`] gives up on it).
    fn in_background(&mut self, path: PathBuf) {
        let outcome = Arc::new(Mutex::new(None));
        let control = Arc::new(Mutex::new(Control::default()));
        let (slot, shared) = (Arc::clone(&outcome), Arc::clone(&control));
        let (base, data, raw) = (self.base.clone(), self.data.clone(), self.raw.clone());
        let data_dir = self.data_dir.clone();
        let work = move || {
            let result = loop {
                if shared.lock().map_or(true, |c| c.cancelled) {
                    return;
                }
                match try_lock(&path) {
                    Ok(Some(lock)) => {
                        let go = shared.lock().is_ok_and(|mut c| {
                            c.started = !c.cancelled;
                            c.started
                        });
                        if !go {
                            return;
                        }
                        // Checked again: the file may have changed while the lock was held.
                        let saved = place(&path, data_dir.as_deref())
                            .and_then(|place| save_locked(&path, &place, &base, &data, &raw));
                        drop(lock);
                        break saved;
                    }
                    Ok(None) => std::thread::sleep(LOCK_POLL),
                    Err(source) => {
                        break Err(ProgressError {
                            path: path.clone(),
                            action: "lock",
                            source,
                        });
                    }
                }
            };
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
                control,
            });
        }
    }

    /// Sessions kept in recovery files beside the file, merged in now if no other tutor
    /// holds the lock (else whoever saves next takes them in).
    fn take_in_recoveries(&mut self) -> Vec<String> {
        let Some(path) = self.path.clone() else {
            return Vec::new();
        };
        if recoveries(&path).is_empty() {
            return Vec::new();
        }
        let Ok(place) = place(&path, self.data_dir.as_deref()) else {
            return Vec::new();
        };
        let Ok(Some(lock)) = try_lock(&path) else {
            return Vec::new();
        };
        let outcome = save_locked(&path, &place, &self.base, &self.data, &self.raw);
        drop(lock);
        match outcome {
            Ok(saved) => self.apply(saved, None),
            Err(e) => self
                .report(e)
                .err()
                .map(|e| e.to_string())
                .into_iter()
                .collect(),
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

impl Pending {
    /// Whether its outcome is in.
    fn done(&self) -> bool {
        self.outcome.lock().is_ok_and(|o| o.is_some())
    }
}

impl Drop for ProgressStore {
    /// A save that was asked for is done before the store goes: a background one is
    /// waited for (up to [`EXIT_WAIT`]), changes made after it are saved, and a lock
    /// still held then leaves them in a recovery file.
    fn drop(&mut self) {
        if self.wanted || self.pending.is_some() {
            let _ = self.finish(EXIT_WAIT, |_| {});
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

fn read_only_warning(path: &Path) -> String {
    format!(
        "{} is read-only: it is left as it is, and this session's progress is kept in memory only",
        path.display()
    )
}

/// Why a store never writes its file: as said when it was opened, and the reason alone
/// (for the end of the session, when "kept in memory" is past).
#[derive(Debug, Clone)]
struct Refused {
    said: String,
    why: String,
}

impl Refused {
    /// A refusal, and what the store does instead.
    fn kept(why: String) -> Refused {
        Refused {
            said: format!("{why}: progress is kept in memory for this session"),
            why,
        }
    }
}

/// Under the lock: reads the file again, takes in the sessions kept in recovery files,
/// merges, writes the known fields over the whole document (keeping what this version
/// does not know), and replaces the file; then the recovery files taken in are removed.
fn save_locked(
    path: &Path,
    place: &Place,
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
    let target = place.file.as_path();
    remove_stale_temps(target);
    let mut warnings = Vec::new();
    let (on_disk, mut doc) = match read(target, true).map_err(|e| ProgressError {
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
    let encode =
        |d: &ProgressData| serde_json::to_value(d).map_err(|e| fail("encode")(io::Error::other(e)));
    let unknown = Unknown::of(&doc, &encode(&on_disk)?);
    let (with_recovered, taken) = take_recoveries(path, on_disk, &mut warnings);
    let merged = merge(&with_recovered, base, data);
    doc = encode(&merged)?;
    unknown.add_to(&mut doc);
    let mut text =
        serde_json::to_string_pretty(&doc).map_err(|e| fail("encode")(io::Error::other(e)))?;
    text.push('\n');
    write_replacing(target, text.as_bytes(), place.mode).map_err(fail("write"))?;
    for file in &taken {
        let _ = fs::remove_file(file);
    }
    if !taken.is_empty() {
        sync_parent(path);
    }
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

/// What a save may replace: checked at every save, since links and files can change while
/// the tutor runs.
#[derive(Debug, Clone)]
struct Place {
    /// The regular file a save replaces: the path itself, or the file its links name; the
    /// path itself when there is no file yet.
    file: PathBuf,
    /// The permission bits of the file replaced, which the new one keeps; None for a new
    /// file (made 0600).
    mode: Option<u32>,
}

/// Why a progress file is not written.
#[derive(Debug, Clone, PartialEq)]
enum Refusal {
    /// The file's own permissions say so: it is read, never written.
    ReadOnly,
    /// A link that may not be followed, or a file of another user; why, naming the path.
    Refused(String),
}

/// The folder of a progress file could not be used.
enum Folder {
    /// Another user's, or a link that may not be followed; why, naming it.
    Refused(String),
    /// It could not be read or made.
    Io(io::Error),
}

/// The folder `path` is in (`.` for a bare file name).
fn folder_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// The user id of the owner of `m` when that is another user than the one running the
/// tutor (its effective id, as the kernel judges access); None when it is ours.
fn others(m: &fs::Metadata) -> Option<u32> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        // SAFETY: geteuid has no preconditions and cannot fail.
        let me = unsafe { libc::geteuid() };
        (m.uid() != me).then_some(m.uid())
    }
    #[cfg(not(unix))]
    {
        let _ = m;
        None
    }
}

/// The permission bits of a file, and whether they let its owner write it.
fn mode_of(m: &fs::Metadata) -> (u32, bool) {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = m.permissions().mode() & 0o7777;
        (mode, mode & 0o200 != 0)
    }
    #[cfg(not(unix))]
    {
        (0o600, !m.permissions().readonly())
    }
}

/// Whether a save may write `path`, and what it then replaces. As `less`, `vim` and
/// `tmux` treat files on a shared machine, a link is followed only when every link on
/// the way and the file it ends at belong to the user running the tutor, and that file is
/// a regular file; a link to nothing is never created through; a file of another user is
/// never written; a read-only file is never overwritten.
fn inspect(path: &Path) -> Result<Place, Refusal> {
    let shown = |p: &Path| p.display().to_string();
    let mut at = path.to_path_buf();
    for _ in 0..40 {
        let linked = at != path;
        let meta = match fs::symlink_metadata(&at) {
            Ok(m) => m,
            Err(e) if e.kind() == io::ErrorKind::NotFound && !linked => {
                return Ok(Place {
                    file: at,
                    mode: None,
                });
            }
            Err(e) if e.kind() == io::ErrorKind::NotFound => {
                return Err(Refusal::Refused(format!(
                    "{} is a link to {}, which does not exist (nothing is created through a link)",
                    shown(path),
                    shown(&at)
                )));
            }
            // The read or the write says what is wrong with the path itself.
            Err(_) if !linked => {
                return Ok(Place {
                    file: at,
                    mode: None,
                });
            }
            Err(e) => {
                return Err(Refusal::Refused(format!(
                    "{} is a link to {}, which cannot be reached ({e})",
                    shown(path),
                    shown(&at)
                )));
            }
        };
        let kind = meta.file_type();
        if kind.is_symlink() {
            if let Some(uid) = others(&meta) {
                return Err(Refusal::Refused(if linked {
                    format!(
                        "{} leads through {}, a link of another user (uid {uid})",
                        shown(path),
                        shown(&at)
                    )
                } else {
                    format!("{} is a link of another user (uid {uid})", shown(path))
                }));
            }
            let to = fs::read_link(&at).map_err(|e| {
                Refusal::Refused(format!(
                    "{} is a link that cannot be read ({e})",
                    shown(&at)
                ))
            })?;
            at = if to.is_absolute() {
                to
            } else {
                folder_of(&at).join(to)
            };
            continue;
        }
        if !kind.is_file() {
            if linked {
                return Err(Refusal::Refused(format!(
                    "{} is a link to {}, which is not a regular file",
                    shown(path),
                    shown(&at)
                )));
            }
            // A folder or a FIFO in its place: the read names it.
            return Ok(Place {
                file: at,
                mode: None,
            });
        }
        if let Some(uid) = others(&meta) {
            return Err(Refusal::Refused(if linked {
                format!(
                    "{} is a link to {}, which belongs to another user (uid {uid})",
                    shown(path),
                    shown(&at)
                )
            } else {
                format!("{} belongs to another user (uid {uid})", shown(path))
            }));
        }
        let (mode, writable) = mode_of(&meta);
        if !writable {
            return Err(Refusal::ReadOnly);
        }
        return Ok(Place {
            file: at,
            mode: Some(mode),
        });
    }
    Err(Refusal::Refused(format!(
        "{} is a chain of more than 40 links, or a loop",
        shown(path)
    )))
}

/// Makes a folder private to its user (0700), one level: its parent must exist.
fn make_folder(folder: &Path, recursive: bool) -> io::Result<()> {
    let mut builder = fs::DirBuilder::new();
    builder.recursive(recursive);
    #[cfg(unix)]
    {
        use std::os::unix::fs::DirBuilderExt;
        builder.mode(0o700);
    }
    builder.create(folder)
}

/// Checks the folder the progress file `path` is in (and the data folder that is in,
/// when known): each must be the running user's, a folder of theirs or their link to one.
/// With `make`, a missing one is made, private (0700): the data folder with its parents,
/// as the XDG specification asks, and the file's folder inside it — never a folder
/// anywhere else, and never through a link.
fn check_folder(path: &Path, data_dir: Option<&Path>, make: bool) -> Result<(), Folder> {
    let shown = |p: &Path| p.display().to_string();
    let refused = |what: &str, dir: &Path, why: String| {
        Folder::Refused(format!("{} is in {what}{}, {why}", shown(path), shown(dir)))
    };
    let mine = |dir: &Path, what: &str| -> Result<bool, Folder> {
        let link = match fs::symlink_metadata(dir) {
            Ok(m) => m,
            Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(false),
            Err(e) => return Err(Folder::Io(e)),
        };
        if link.file_type().is_symlink()
            && let Some(uid) = others(&link)
        {
            return Err(refused(
                what,
                dir,
                format!("a link of another user (uid {uid})"),
            ));
        }
        match fs::metadata(dir) {
            Ok(m) if m.is_dir() => match others(&m) {
                Some(uid) => Err(refused(
                    what,
                    dir,
                    format!("a folder of another user (uid {uid})"),
                )),
                None => Ok(true),
            },
            Ok(_) => Err(Folder::Io(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!("{} is not a folder", shown(dir)),
            ))),
            Err(e) if e.kind() == io::ErrorKind::NotFound => Err(refused(
                what,
                dir,
                "a link to a folder that does not exist (nothing is created through a link)"
                    .to_string(),
            )),
            Err(e) => Err(Folder::Io(e)),
        }
    };
    if let Some(data) = data_dir
        && !mine(data, "the data folder ")?
        && make
    {
        make_folder(data, true).map_err(Folder::Io)?;
    }
    let folder = folder_of(path);
    if !mine(&folder, "")? && make {
        make_folder(&folder, false).map_err(Folder::Io)?;
    }
    Ok(())
}

/// What a save of `path` may replace, its folder made first if it is missing; a
/// refusal is an error naming the path and why.
fn place(path: &Path, data_dir: Option<&Path>) -> Result<Place, ProgressError> {
    let error = |action, source| ProgressError {
        path: path.to_path_buf(),
        action,
        source,
    };
    match check_folder(path, data_dir, true) {
        Ok(()) => {}
        Err(Folder::Refused(why)) => {
            return Err(error(
                "write",
                io::Error::new(io::ErrorKind::PermissionDenied, why),
            ));
        }
        Err(Folder::Io(e)) => return Err(error("create the folder of", e)),
    }
    inspect(path).map_err(|r| {
        let why = match r {
            Refusal::ReadOnly => "it is read-only, so it is left as it is".to_string(),
            Refusal::Refused(why) => why,
        };
        error(
            "write",
            io::Error::new(io::ErrorKind::PermissionDenied, why),
        )
    })
}

/// A session that could not be saved (the lock stayed held), kept beside the progress
/// file until a tutor merges it in.
#[derive(Debug, Serialize, Deserialize)]
struct Recovery {
    /// What the session's store last knew of the file.
    base: ProgressData,
    /// `base` with the session's changes.
    data: ProgressData,
}

/// The start of a recovery file's name for the progress file `path`.
fn recovery_prefix(path: &Path) -> String {
    let name = path
        .file_name()
        .map_or_else(|| "progress.json".into(), |n| n.to_string_lossy());
    format!("{name}.recovery-")
}

/// The recovery files beside `path`, oldest first: regular files of this user only.
fn recoveries(path: &Path) -> Vec<PathBuf> {
    let prefix = recovery_prefix(path);
    let Ok(entries) = fs::read_dir(folder_of(path)) else {
        return Vec::new();
    };
    let mut out: Vec<PathBuf> = entries
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().starts_with(&prefix))
        .filter(|e| {
            fs::symlink_metadata(e.path())
                .is_ok_and(|m| m.file_type().is_file() && others(&m).is_none())
        })
        .map(|e| e.path())
        .collect();
    out.sort();
    out
}

/// `disk` with every readable recovery file beside `path` merged in, and those files;
/// one that cannot be read is left where it is, with a warning.
fn take_recoveries(
    path: &Path,
    disk: ProgressData,
    warnings: &mut Vec<String>,
) -> (ProgressData, Vec<PathBuf>) {
    let mut out = disk;
    let mut taken = Vec::new();
    for file in recoveries(path) {
        let kept = read_regular(&file)
            .ok()
            .flatten()
            .and_then(|bytes| serde_json::from_slice::<Recovery>(&bytes).ok());
        match kept {
            Some(r) => {
                out = merge(&out, &r.base, &r.data);
                // Short: it shares the panel's few rows with the offer to resume.
                warnings.push("the session kept aside is merged in".to_string());
                taken.push(file);
            }
            None => warnings.push(format!(
                "{} is not a recovery file this resonance can read: it is left as it is",
                file.display()
            )),
        }
    }
    (out, taken)
}

/// Writes a session to a new recovery file beside `path` (private, atomically).
fn write_recovery(path: &Path, base: &ProgressData, data: &ProgressData) -> io::Result<PathBuf> {
    let kept = Recovery {
        base: base.clone(),
        data: data.clone(),
    };
    let mut text = serde_json::to_string_pretty(&kept).map_err(io::Error::other)?;
    text.push('\n');
    let stamp = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    let folder = folder_of(path);
    let stem = format!("{}{stamp}-{}", recovery_prefix(path), std::process::id());
    let mut file = folder.join(&stem);
    let mut n = 1;
    while fs::symlink_metadata(&file).is_ok() {
        n += 1;
        file = folder.join(format!("{stem}-{n}"));
    }
    write_replacing(&file, text.as_bytes(), None)?;
    Ok(file)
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

/// Reads the progress file at `path`; one that cannot be parsed is moved aside if
/// `may_move` (a read-only file is not: it is an error naming the problem).
fn read(path: &Path, may_move: bool) -> Result<Read, ProgressError> {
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
    if !may_move {
        return Err(ProgressError {
            path: path.to_path_buf(),
            action: "read",
            source: io::Error::new(io::ErrorKind::InvalidData, problem),
        });
    }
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

/// The lock file of the progress file `path`: beside it (beside the link, when it is
/// one), in the folder the tutor checked.
fn lock_path(path: &Path) -> PathBuf {
    let mut name = path.as_os_str().to_os_string();
    name.push(".lock");
    PathBuf::from(name)
}

/// Opens (or makes, 0600) the lock file, never through a link.
fn open_lock(path: &Path) -> io::Result<File> {
    let lock = lock_path(path);
    let mut options = OpenOptions::new();
    options.create(true).truncate(false).write(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.mode(0o600).custom_flags(libc::O_NOFOLLOW);
    }
    options.open(&lock).map_err(|e| {
        #[cfg(unix)]
        if e.raw_os_error() == Some(libc::ELOOP) {
            return io::Error::new(
                io::ErrorKind::PermissionDenied,
                format!(
                    "{} is a link, and no lock is taken through one",
                    lock.display()
                ),
            );
        }
        e
    })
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

/// Writes `bytes` to `path` atomically: a temporary file beside it, fsync, rename, fsync
/// of the directory. A file already there keeps its permissions (a 0600 file stays
/// private); a new one is made 0600.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let mode = fs::metadata(path)
        .ok()
        .filter(fs::Metadata::is_file)
        .map(|m| mode_of(&m).0);
    write_replacing(path, bytes, mode)
}

/// [`write_atomic`] with the permissions given: `mode` (those of the file replaced), or
/// 0600 for a new file. The temporary file is made new (never opened through a link or
/// over another file) and private from its first byte.
fn write_replacing(path: &Path, bytes: &[u8], mode: Option<u32>) -> io::Result<()> {
    let dir = folder_of(path);
    let file_name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "progress.json".to_string());
    let mut attempt = 0u32;
    let (tmp, mut file) = loop {
        let tmp = dir.join(format!(".{file_name}.tmp-{}-{attempt}", std::process::id()));
        let mut options = OpenOptions::new();
        options.write(true).create_new(true);
        #[cfg(unix)]
        {
            use std::os::unix::fs::OpenOptionsExt;
            options.mode(0o600).custom_flags(libc::O_NOFOLLOW);
        }
        match options.open(&tmp) {
            Ok(f) => break (tmp, f),
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists && attempt < 1000 => attempt += 1,
            Err(e) => return Err(e),
        }
    };
    let kept = match mode {
        #[cfg(unix)]
        Some(mode) => {
            use std::os::unix::fs::PermissionsExt;
            file.set_permissions(fs::Permissions::from_mode(mode))
        }
        _ => Ok(()),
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
