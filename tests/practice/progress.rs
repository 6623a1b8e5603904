//! The progress store: round trip, atomic replace, corrupt files kept aside, and two
//! tutors writing at once without losing records.

use resonance::model::Params;
use resonance::practice::records::progress::{CheckpointAnswer, ProgressData, write_atomic};
use resonance::practice::{ProgressStore, Records, Topic, TopicRecord};
use std::fs;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU32, Ordering};

/// A fresh, empty directory for one test.
fn temp_dir(name: &str) -> PathBuf {
    static N: AtomicU32 = AtomicU32::new(0);
    let dir = std::env::temp_dir().join(format!(
        "resonance-progress-{name}-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::SeqCst)
    ));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

fn records(topic: Topic, attempts: u32, right: u32, hints: u32) -> Records {
    let mut r = Records::default();
    *r.entry(topic) = TopicRecord {
        attempts,
        right_first_time: right,
        hints_used: hints,
        ..Default::default()
    };
    r
}

fn open(path: &Path) -> ProgressStore {
    let (store, warnings) = ProgressStore::open(path).unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    store
}

fn on_disk(path: &Path) -> ProgressData {
    serde_json::from_str(&fs::read_to_string(path).unwrap()).unwrap()
}

fn leftovers(dir: &Path) -> Vec<String> {
    fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".tmp"))
        .collect()
}

#[test]
fn progress_survives_a_restart() {
    let dir = temp_dir("roundtrip");
    // The folder does not exist yet: the first save makes it.
    let path = dir.join("resonance").join("progress.json");
    let mut store = open(&path);
    assert!(store.records().is_empty());
    assert_eq!(store.resume(), None);
    store.add(&records(Topic::Roots, 3, 2, 1));
    store.add(&records(Topic::Phase, 1, 0, 3));
    let setup = Params {
        damping: 5400.0,
        omega: 3.0,
        ..Params::airplane_w()
    };
    store.set_last_lesson(6, &setup);
    assert!(store.is_dirty());
    assert!(store.save().unwrap().is_empty());
    assert!(!store.is_dirty());

    let again = open(&path);
    assert_eq!(
        again.records().get(Topic::Roots),
        records(Topic::Roots, 3, 2, 1).get(Topic::Roots)
    );
    assert_eq!(again.records().get(Topic::Phase).hints_used, 3);
    let resume = again.resume().unwrap();
    assert_eq!(resume.lesson, 6);
    assert_eq!(resume.params, Some(setup));
    // The file is readable JSON keyed by topic id.
    let text = fs::read_to_string(&path).unwrap();
    assert!(
        text.contains("\"roots\"") && text.contains("\"right_first_time\": 2"),
        "{text}"
    );
}

#[test]
fn a_save_replaces_the_file_in_one_step() {
    let dir = temp_dir("atomic");
    let path = dir.join("progress.json");
    let mut store = open(&path);
    store.add(&records(Topic::Amplitude, 1, 1, 0));
    store.save().unwrap();
    let before = fs::read_to_string(&path).unwrap();
    // A reader that opened the old file keeps reading the whole old file: the new one is
    // written beside it and renamed over it, never written into it.
    let mut old_handle = fs::File::open(&path).unwrap();
    #[cfg(unix)]
    let old_inode = {
        use std::os::unix::fs::MetadataExt;
        fs::metadata(&path).unwrap().ino()
    };
    store.add(&records(Topic::Amplitude, 5, 5, 0));
    store.save().unwrap();
    let mut seen = String::new();
    std::io::Read::read_to_string(&mut old_handle, &mut seen).unwrap();
    assert_eq!(seen, before);
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        assert_ne!(fs::metadata(&path).unwrap().ino(), old_inode);
    }
    assert_eq!(on_disk(&path).topics["amplitude"].attempts, 6);
    assert!(leftovers(&dir).is_empty(), "{:?}", leftovers(&dir));
}

#[test]
fn a_failed_write_leaves_the_old_file_and_no_temporary() {
    let dir = temp_dir("failed");
    let path = dir.join("progress.json");
    fs::write(&path, "{\"version\":1}").unwrap();
    // Renaming a file over a non-empty directory fails after the temporary is written.
    let blocker = dir.join("blocked");
    fs::create_dir_all(blocker.join("inside")).unwrap();
    assert!(write_atomic(&blocker, b"new").is_err());
    assert!(blocker.join("inside").is_dir());
    assert!(leftovers(&dir).is_empty(), "{:?}", leftovers(&dir));
    assert_eq!(fs::read_to_string(&path).unwrap(), "{\"version\":1}");
}

#[test]
fn a_corrupt_file_is_kept_aside_with_a_warning() {
    let dir = temp_dir("corrupt");
    let path = dir.join("progress.json");
    let garbage = "{\"topics\": {\"roots\": {\"attempts\": 3, \"right_fi";
    fs::write(&path, garbage).unwrap();
    let (mut store, warnings) = ProgressStore::open(&path).unwrap();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    let w = &warnings[0];
    assert!(
        w.starts_with("progress.json could not be read, so it was kept as progress.json.corrupt-"),
        "{w}"
    );
    assert!(w.contains(&dir.display().to_string()), "{w}");
    let kept: Vec<PathBuf> = fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.to_string_lossy().contains("progress.json.corrupt-"))
        .collect();
    assert_eq!(kept.len(), 1);
    assert_eq!(
        fs::read_to_string(&kept[0]).unwrap(),
        garbage,
        "kept byte for byte"
    );
    let kept_name = kept[0].file_name().unwrap().to_string_lossy().into_owned();
    assert!(w.contains(&kept_name), "{w}");
    // Saving afterwards writes a good file and leaves the kept one alone.
    store.add(&records(Topic::Roots, 1, 1, 0));
    store.save().unwrap();
    assert_eq!(on_disk(&path).topics["roots"].attempts, 1);
    assert_eq!(fs::read_to_string(&kept[0]).unwrap(), garbage);

    // A second bad file in the same second does not overwrite the first one kept.
    fs::write(&path, [0xff, 0xfe, 0x00]).unwrap();
    let (_, warnings) = ProgressStore::open(&path).unwrap();
    assert!(warnings[0].contains("not UTF-8"), "{warnings:?}");
    let kept_now = fs::read_dir(&dir)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .file_name()
                .to_string_lossy()
                .contains(".corrupt-")
        })
        .count();
    assert_eq!(kept_now, 2);
    assert_eq!(fs::read_to_string(&kept[0]).unwrap(), garbage);
}

#[test]
fn a_file_with_impossible_values_counts_as_corrupt() {
    let dir = temp_dir("values");
    let path = dir.join("progress.json");
    fs::write(&path, "{\"topics\": {\"roots\": {\"attempts\": -1}}}").unwrap();
    let (store, warnings) = ProgressStore::open(&path).unwrap();
    assert_eq!(warnings.len(), 1);
    assert!(store.records().is_empty());
    assert!(!path.exists(), "moved aside, not left to be overwritten");
}

#[test]
fn a_file_corrupted_while_open_is_kept_aside_at_save() {
    let dir = temp_dir("corrupt-later");
    let path = dir.join("progress.json");
    let mut store = open(&path);
    store.add(&records(Topic::Phase, 2, 1, 0));
    store.save().unwrap();
    fs::write(&path, "not json").unwrap();
    store.add(&records(Topic::Phase, 1, 1, 0));
    let warnings = store.save().unwrap();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert_eq!(
        on_disk(&path).topics["phase"].attempts,
        3,
        "nothing this tutor knew is lost"
    );
}

#[test]
fn an_unreadable_path_is_an_error_naming_it() {
    let dir = temp_dir("unreadable");
    let path = dir.join("progress.json");
    fs::create_dir_all(&path).unwrap();
    let err = ProgressStore::open(&path).unwrap_err();
    assert!(
        err.to_string().contains(&path.display().to_string()),
        "{err}"
    );
    assert!(path.is_dir(), "left as it was");
}

#[test]
fn two_tutors_open_at_once_lose_nothing() {
    let dir = temp_dir("two");
    let path = dir.join("progress.json");
    let mut a = open(&path);
    let mut b = open(&path);
    a.add(&records(Topic::Roots, 3, 2, 1));
    b.add(&records(Topic::Roots, 2, 1, 0));
    b.add(&records(Topic::Phase, 1, 0, 2));
    a.set_last_lesson(3, &Params::airplane_w());
    a.save().unwrap();
    b.save().unwrap();
    a.add(&records(Topic::Roots, 1, 1, 0));
    a.save().unwrap();
    let disk = on_disk(&path);
    assert_eq!(
        disk.topics["roots"],
        TopicRecord {
            attempts: 6,
            right_first_time: 4,
            hints_used: 1,
            ..Default::default()
        }
    );
    assert_eq!(disk.topics["phase"].hints_used, 2);
    // b never moved the lesson, so a's stays.
    assert_eq!(disk.last_lesson, Some(3));
    // Each store now sees everything.
    assert_eq!(a.records().get(Topic::Roots).attempts, 6);
    b.set_last_lesson(8, &Params::airplane_w());
    b.save().unwrap();
    assert_eq!(on_disk(&path).last_lesson, Some(8));
    assert_eq!(on_disk(&path).topics["roots"].attempts, 6);
}

#[test]
fn many_writers_at_the_same_moment_lose_nothing() {
    let dir = temp_dir("many");
    let path = dir.join("progress.json");
    let threads: Vec<_> = (0..6)
        .map(|_| {
            let path = path.clone();
            std::thread::spawn(move || {
                let (mut store, _) = ProgressStore::open(&path).unwrap();
                for _ in 0..15 {
                    store.add(&records(Topic::Constants, 1, 0, 1));
                    store.save().unwrap();
                }
            })
        })
        .collect();
    for t in threads {
        t.join().unwrap();
    }
    let disk = on_disk(&path);
    assert_eq!(disk.topics["constants"].attempts, 90);
    assert_eq!(disk.topics["constants"].hints_used, 90);
    assert!(leftovers(&dir).is_empty());
}

#[test]
fn what_this_version_does_not_know_is_written_back_as_it_was() {
    let dir = temp_dir("future");
    let path = dir.join("progress.json");
    fs::write(
        &path,
        r#"{"version": 1, "extra": {"theme": "dark", "list": [1, 2]},
            "topics": {"bandwidth": {"attempts": 4, "right_first_time": 1, "hints_used": 0},
                       "roots": {"attempts": 1, "right_first_time": 0, "hints_used": 0, "streak": 3}},
            "last_setup": null}"#,
    )
    .unwrap();
    let mut store = open(&path);
    store.add(&records(Topic::Roots, 1, 1, 0));
    store.save().unwrap();
    let doc: serde_json::Value = serde_json::from_str(&fs::read_to_string(&path).unwrap()).unwrap();
    // Unknown fields at the top, unknown topics, and unknown fields inside a known topic's
    // record, all as they were; the known ones updated.
    assert_eq!(
        doc["extra"],
        serde_json::json!({"theme": "dark", "list": [1, 2]})
    );
    assert_eq!(doc["topics"]["bandwidth"]["attempts"], 4);
    assert_eq!(doc["topics"]["roots"]["streak"], 3);
    assert_eq!(doc["topics"]["roots"]["attempts"], 2);
    assert_eq!(doc["topics"]["roots"]["right_first_time"], 1);
}

#[test]
fn a_file_from_a_newer_version_is_never_overwritten() {
    let dir = temp_dir("newer");
    let path = dir.join("progress.json");
    let text = "{\"version\": 2, \"topics\": {\"bandwidth\": {\"attempts\": 4, \"right_first_time\": 1, \"hints_used\": 0}}, \"extra\": true}";
    fs::write(&path, text).unwrap();
    let (mut store, warnings) = ProgressStore::open(&path).unwrap();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(
        warnings[0].contains("newer") && warnings[0].contains("format 2"),
        "{warnings:?}"
    );
    // Its records still count in this session.
    assert_eq!(store.data().topics["bandwidth"].attempts, 4);
    store.add(&records(Topic::Roots, 1, 1, 0));
    assert!(store.save().unwrap().is_empty(), "said once, at open");
    drop(store);
    assert_eq!(fs::read_to_string(&path).unwrap(), text);
}

#[test]
fn a_saved_setup_that_breaks_the_rules_is_not_offered() {
    let dir = temp_dir("badsetup");
    let path = dir.join("progress.json");
    fs::write(
        &path,
        "{\"last_lesson\": 4, \"last_setup\": {\"mass\": -1, \"stiffness\": 1, \"damping\": 1, \"force\": 1, \"omega\": 1, \"x0\": 0, \"v0\": 0}}",
    )
    .unwrap();
    let resume = open(&path).resume().unwrap();
    assert_eq!(resume.lesson, 4);
    assert_eq!(resume.params, None);
}

#[test]
fn no_save_keeps_progress_in_memory() {
    let (mut store, warnings) = ProgressStore::open_default(true);
    assert!(warnings.is_empty());
    assert_eq!(store.path(), None);
    store.add(&records(Topic::Roots, 1, 1, 0));
    assert!(store.save().unwrap().is_empty());
    assert_eq!(store.records().get(Topic::Roots).attempts, 1);
}

#[cfg(unix)]
#[test]
fn a_symlinked_file_stays_a_link_and_a_private_file_stays_private() {
    use std::os::unix::fs::PermissionsExt;
    let dir = temp_dir("symlink");
    fs::create_dir_all(dir.join("real")).unwrap();
    let target = dir.join("real").join("mine.json");
    fs::write(&target, "{\"version\": 1}").unwrap();
    fs::set_permissions(&target, fs::Permissions::from_mode(0o600)).unwrap();
    let link = dir.join("progress.json");
    std::os::unix::fs::symlink("real/mine.json", &link).unwrap();

    let mut store = open(&link);
    store.add(&records(Topic::Roots, 2, 1, 0));
    store.save().unwrap();
    assert!(
        fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink(),
        "the link was replaced by a file"
    );
    assert_eq!(
        on_disk(&target).topics["roots"].attempts,
        2,
        "the target was updated"
    );
    let mode = fs::metadata(&target).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o600, "permissions were {mode:o}");
    assert!(leftovers(&dir.join("real")).is_empty());
}

#[cfg(unix)]
#[test]
fn a_fifo_in_place_of_the_file_is_refused_without_blocking() {
    let dir = temp_dir("fifo");
    let path = dir.join("progress.json");
    let c = std::ffi::CString::new(path.to_str().unwrap()).unwrap();
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o644) }, 0);
    let (tx, rx) = std::sync::mpsc::channel();
    let p = path.clone();
    std::thread::spawn(move || {
        let _ = tx.send(
            ProgressStore::open(&p)
                .map(|_| ())
                .map_err(|e| e.to_string()),
        );
    });
    let err = rx
        .recv_timeout(std::time::Duration::from_secs(10))
        .expect("opening a FIFO as the progress file blocked")
        .unwrap_err();
    assert!(
        err.contains("FIFO") && err.contains("progress.json"),
        "{err}"
    );
}

#[test]
fn temporary_files_of_dead_processes_are_removed_and_live_ones_kept() {
    let dir = temp_dir("stale");
    let path = dir.join("progress.json");
    // No process has a number this large (Linux allows at most 2^22).
    let dead = dir.join(".progress.json.tmp-999999999-0");
    fs::write(&dead, "half a save").unwrap();
    // Process 1 is always there: its save may be under way.
    let init = dir.join(".progress.json.tmp-1-0");
    fs::write(&init, "a live save").unwrap();
    let mut store = open(&path);
    store.add(&records(Topic::Roots, 1, 1, 0));
    store.save().unwrap();
    assert!(
        !dead.exists(),
        "the dead process's temporary file is still there"
    );
    assert!(init.exists(), "a live process's temporary file was removed");
}

#[test]
fn a_held_lock_never_blocks_a_save_and_the_save_still_happens() {
    let dir = temp_dir("held");
    let path = dir.join("progress.json");
    let mut store = open(&path);
    // Another tutor holds the lock.
    let lock = fs::OpenOptions::new()
        .create(true)
        .truncate(false)
        .write(true)
        .open(dir.join("progress.json.lock"))
        .unwrap();
    lock.lock().unwrap();
    store.add(&records(Topic::Roots, 3, 1, 0));
    // Returns at once (waiting would end in a timeout error after 10 s).
    assert!(store.save().unwrap().is_empty());
    store.add(&records(Topic::Roots, 1, 1, 0));
    assert!(store.save().unwrap().is_empty());
    assert!(!path.exists(), "written while the lock was held");
    drop(lock);
    // The store saves everything before it goes.
    drop(store);
    assert_eq!(on_disk(&path).topics["roots"].attempts, 4);
}

#[test]
fn the_same_failure_is_one_warning_naming_the_file_and_the_reason() {
    let dir = temp_dir("failing");
    let path = dir.join("resonance").join("progress.json");
    let mut store = open(&path);
    // Then a file appears where the data folder should be: every save fails the same way.
    fs::write(dir.join("resonance"), "not a folder").unwrap();
    store.add(&records(Topic::Roots, 1, 1, 0));
    let first = store.save().unwrap_err().to_string();
    assert!(first.contains(&path.display().to_string()), "{first}");
    for _ in 0..5 {
        store.add(&records(Topic::Roots, 1, 1, 0));
        assert!(
            store.save().unwrap().is_empty(),
            "the same failure reported again"
        );
    }
}

// ---- The review schedule and exam rounds in the file ----

use chrono::TimeZone;
use resonance::practice::records::progress::ExamEntry;
use resonance::practice::records::schedule::Grade;

fn day(d: u32) -> chrono::DateTime<chrono::Utc> {
    chrono::Utc
        .with_ymd_and_hms(2026, 3, d, 9, 0, 0)
        .single()
        .unwrap()
}

/// A file written before scheduling existed (version 1, counts only) is read, its topics
/// given a standing from their counts, and written back with its records intact.
#[test]
fn an_old_file_is_read_and_upgraded_never_refused() {
    let dir = temp_dir("upgrade");
    let path = dir.join("progress.json");
    let old = r#"{
  "version": 1,
  "topics": {
    "phase": { "attempts": 4, "right_first_time": 1, "hints_used": 2 },
    "roots": { "attempts": 5, "right_first_time": 5, "hints_used": 0 }
  },
  "last_lesson": 3,
  "last_setup": null
}"#;
    fs::write(&path, old).unwrap();
    let mut store = open(&path);
    let now = chrono::Utc::now();
    let standings = store.standings(now);
    let get = |t: Topic| *standings.iter().find(|s| s.topic == t).unwrap();
    let (phase, roots) = (get(Topic::Phase), get(Topic::Roots));
    assert!(phase.tried && roots.tried);
    assert!(phase.is_due(now) && roots.is_due(now), "due at once");
    assert!(phase.mastery < roots.mastery, "{phase:?} {roots:?}");
    assert_eq!((phase.attempts, phase.right_first_time), (4, 1));
    // One more attempt and a save: the counts stay, a schedule is added.
    store.review(Topic::Phase, Grade::Wrong, now);
    store.save().unwrap();
    let data = on_disk(&path);
    assert_eq!(data.topics["phase"].attempts, 4);
    assert_eq!(data.topics["roots"].right_first_time, 5);
    assert!(data.schedule.contains_key("phase"));
    assert_eq!(data.last_lesson, Some(3));
    assert!(
        open(&path)
            .standings(now)
            .iter()
            .any(|s| s.topic == Topic::Phase && s.tried)
    );
}

#[test]
fn the_schedule_and_exam_rounds_survive_a_restart_and_two_tutors_merge() {
    let dir = temp_dir("schedule");
    let path = dir.join("progress.json");
    let mut a = open(&path);
    let mut b = open(&path);
    a.review(Topic::Phase, Grade::Wrong, day(1));
    a.add_exam(ExamEntry {
        at: day(1),
        right: 3,
        total: 5,
        seconds: 600,
        ended: "finished".into(),
        marks: 0,
        out_of: 0,
    });
    b.review(Topic::Roots, Grade::RightFirstTime, day(2));
    b.review(Topic::Phase, Grade::RightFirstTime, day(2));
    b.add_exam(ExamEntry {
        at: day(2),
        right: 5,
        total: 5,
        seconds: 300,
        ended: "time_up".into(),
        marks: 0,
        out_of: 0,
    });
    a.save().unwrap();
    b.save().unwrap();
    let merged = open(&path);
    let memories = merged.memories();
    assert!(memories.contains_key(&Topic::Roots), "b's review kept");
    // Both reviewed phase; the later review (b's) stands.
    assert_eq!(memories[&Topic::Phase].last_review, day(2));
    let exams: Vec<u32> = merged.exams().iter().map(|e| e.right).collect();
    assert_eq!(exams, [3, 5], "both rounds, oldest first");
    // A later save by a (which knew nothing of b) loses none of b's work.
    a.review(Topic::Amplitude, Grade::Close, day(3));
    a.save().unwrap();
    let again = open(&path);
    assert_eq!(again.exams().len(), 2);
    assert_eq!(again.memories().len(), 3);
}

fn checkpoint_answer(secs: i64, misconception: Option<&str>) -> CheckpointAnswer {
    CheckpointAnswer {
        at: chrono::DateTime::from_timestamp(1_800_000_000 + secs, 0).unwrap(),
        right: misconception.is_none(),
        misconception: misconception.map(str::to_string),
    }
}

#[test]
fn a_checkpoints_first_answer_is_kept_across_two_tutors_and_unknown_fields() {
    let dir = temp_dir("checkpoints");
    let path = dir.join("progress.json");
    // A file from a newer tutor: an unknown field inside a checkpoint answer survives.
    fs::write(
        &path,
        r#"{"version": 1, "checkpoints": {"01-resonance":
            {"at": "2027-01-15T08:00:00Z", "right": true, "confidence": 4}}}"#,
    )
    .unwrap();
    let mut a = open(&path);
    let mut b = open(&path);
    // The same checkpoint answered again: not kept, the first stays.
    assert!(!a.record_checkpoint("01-resonance", checkpoint_answer(0, Some("power_in_phase"))));
    assert!(a.record_checkpoint(
        "02-modelling",
        checkpoint_answer(10, Some("not_divided_by_m"))
    ));
    // Another tutor answered lesson 2 later, and lesson 9 too.
    assert!(b.record_checkpoint("02-modelling", checkpoint_answer(20, None)));
    assert!(b.record_checkpoint(
        "09-steady-state",
        checkpoint_answer(30, Some("steady_at_natural"))
    ));
    b.save().unwrap();
    a.save().unwrap();
    let disk = on_disk(&path);
    assert_eq!(disk.checkpoints.len(), 3, "{:?}", disk.checkpoints);
    // a's answer to lesson 2 was first, so it is the one kept.
    assert_eq!(
        disk.checkpoints["02-modelling"].misconception.as_deref(),
        Some("not_divided_by_m")
    );
    assert!(disk.checkpoints["01-resonance"].right);
    let doc: serde_json::Value = serde_json::from_str(&fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(doc["checkpoints"]["01-resonance"]["confidence"], 4);
    let reopened = open(&path);
    assert_eq!(
        reopened.misconceptions_met(),
        vec![
            ("not_divided_by_m".to_string(), 1),
            ("steady_at_natural".to_string(), 1)
        ]
    );
}

#[test]
fn misconceptions_met_count_checkpoints_and_practice_marks_across_two_tutors() {
    let dir = temp_dir("misconceptions");
    let path = dir.join("progress.json");
    let mut a = open(&path);
    let mut b = open(&path);
    assert_eq!(a.record_misconception("natural_for_resonant"), 1);
    assert!(a.record_checkpoint(
        "resonant-frequency",
        checkpoint_answer(0, Some("natural_for_resonant"))
    ));
    assert_eq!(a.times_met("natural_for_resonant"), 2, "both kinds count");
    assert_eq!(b.record_misconception("natural_for_resonant"), 1);
    assert_eq!(b.record_misconception("sign"), 1);
    a.save().unwrap();
    b.save().unwrap();
    // Counters add up: a's two and b's one, not the last saver's.
    let merged = open(&path);
    assert_eq!(
        merged.misconceptions_met(),
        vec![
            ("natural_for_resonant".to_string(), 3),
            ("sign".to_string(), 1)
        ]
    );
    assert_eq!(on_disk(&path).misconceptions["natural_for_resonant"], 2);
    // A second save by a adds nothing twice.
    a.save().unwrap();
    assert_eq!(open(&path).times_met("natural_for_resonant"), 3);
}
