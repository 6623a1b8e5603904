//! The progress store: round trip, atomic replace, corrupt files kept aside, and two
//! tutors writing at once without losing records.

use resonance::model::Params;
use resonance::practice::records::progress::{CheckpointAnswer, End, ProgressData, write_atomic};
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

/// The lock of the progress file in `dir`, held as another tutor holds it while saving.
fn hold_lock(dir: &Path) -> fs::File {
    let lock = fs::OpenOptions::new()
        .create(true)
        .truncate(false)
        .write(true)
        .open(dir.join("progress.json.lock"))
        .unwrap();
    lock.lock().unwrap();
    lock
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

// ---- Links, owners and permissions on a shared machine ----

#[cfg(unix)]
fn mode(path: &Path) -> u32 {
    use std::os::unix::fs::PermissionsExt;
    fs::symlink_metadata(path).unwrap().permissions().mode() & 0o777
}

#[cfg(unix)]
fn set_mode(path: &Path, mode: u32) {
    use std::os::unix::fs::PermissionsExt;
    fs::set_permissions(path, fs::Permissions::from_mode(mode)).unwrap();
}

/// Everything in `dir`, with its folders' contents, by path relative to it.
fn tree(dir: &Path) -> Vec<String> {
    let mut out = Vec::new();
    let mut todo = vec![dir.to_path_buf()];
    while let Some(d) = todo.pop() {
        for e in fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            out.push(p.strip_prefix(dir).unwrap().display().to_string());
            if fs::symlink_metadata(&p).unwrap().is_dir() {
                todo.push(p);
            }
        }
    }
    out.sort();
    out
}

/// A store refused by `open`: it warns once, naming the path and what it saw, keeps the
/// session in memory, writes nothing on save or at its end, and says so at its end.
fn assert_refused(path: &Path, saw: &str) {
    let dir = path.parent().unwrap().parent().unwrap();
    let before = tree(dir);
    let (mut store, warnings) = ProgressStore::open(path).unwrap();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    let w = &warnings[0];
    assert!(
        w.contains(&path.display().to_string()) && w.contains(saw),
        "the warning should name {} and say {saw:?}: {w}",
        path.display()
    );
    assert!(w.contains("kept in memory"), "{w}");
    assert!(store.records().is_empty(), "another's file was read");
    store.add(&records(Topic::Roots, 2, 1, 0));
    assert_eq!(
        store.records().get(Topic::Roots).attempts,
        2,
        "kept in memory"
    );
    assert!(store.save().unwrap().is_empty(), "said once, when opened");
    assert_eq!(store.problem().as_deref(), Some(w.as_str()));
    let End::NotSaved(why) = store.finish(std::time::Duration::ZERO, |_| {}) else {
        panic!("a refused store ended saved")
    };
    assert!(
        why.contains(&path.display().to_string()) && why.contains(saw),
        "{why}"
    );
    drop(store);
    assert_eq!(tree(dir), before, "something was written");
}

#[cfg(unix)]
#[test]
fn a_link_to_nothing_is_never_created_through_and_no_folder_is_made_outside() {
    let dir = temp_dir("dangling");
    fs::create_dir_all(dir.join("data")).unwrap();
    let path = dir.join("data").join("progress.json");
    // As in a shared XDG_DATA_HOME: a link to a file (and folders) that do not exist yet.
    let target = dir
        .join("home")
        .join("newdir")
        .join("deep")
        .join(".profile");
    std::os::unix::fs::symlink(&target, &path).unwrap();
    assert_refused(&path, "does not exist");
    assert!(
        !dir.join("home").exists(),
        "a folder was made through the link"
    );
    // A link to a link to nothing: the same.
    fs::remove_file(&path).unwrap();
    std::os::unix::fs::symlink("second", &path).unwrap();
    std::os::unix::fs::symlink(&target, dir.join("data").join("second")).unwrap();
    assert_refused(&path, &target.display().to_string());

    // No folder is made above the file's own: its parent must be there.
    let deep = dir.join("not").join("there").join("progress.json");
    let (mut store, _) = ProgressStore::open(&deep).unwrap();
    store.add(&records(Topic::Roots, 1, 1, 0));
    let e = store.save().unwrap_err().to_string();
    assert!(e.contains(&deep.display().to_string()), "{e}");
    assert_eq!(
        store.finish(std::time::Duration::ZERO, |_| {}),
        End::NotSaved(e)
    );
    assert!(!dir.join("not").exists(), "a folder was made outside");
}

#[cfg(unix)]
#[test]
fn a_link_to_a_folder_or_a_fifo_is_refused() {
    let dir = temp_dir("link-kinds");
    fs::create_dir_all(dir.join("data")).unwrap();
    fs::create_dir_all(dir.join("somewhere")).unwrap();
    let path = dir.join("data").join("progress.json");
    std::os::unix::fs::symlink(dir.join("somewhere"), &path).unwrap();
    assert_refused(&path, "not a regular file");
    fs::remove_file(&path).unwrap();
    let fifo = dir.join("pipe");
    let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    std::os::unix::fs::symlink(&fifo, &path).unwrap();
    assert_refused(&path, "not a regular file");
}

/// A user id that is not the one running the tests.
#[cfg(unix)]
const SOMEONE_ELSE: u32 = 4242;

/// Whether this process may give files to another user (it runs as root); when it may
/// not, the test says so and checks only what it can.
#[cfg(unix)]
fn can_chown(test: &str, instead: &str) -> bool {
    let root = unsafe { libc::geteuid() } == 0;
    if !root {
        eprintln!("{test}: not root, so no file of another user can be made: {instead}");
    }
    root
}

#[cfg(unix)]
#[test]
fn a_link_or_a_file_of_another_user_is_never_written() {
    use std::os::unix::fs::{chown, lchown};
    let dir = temp_dir("owners");
    fs::create_dir_all(dir.join("data")).unwrap();
    let path = dir.join("data").join("progress.json");
    let target = dir.join("theirs.json");
    let theirs = "{\"version\": 1, \"topics\": {\"phase\": {\"attempts\": 9, \"right_first_time\": 9, \"hints_used\": 0}}}";
    fs::write(&target, theirs).unwrap();
    std::os::unix::fs::symlink(&target, &path).unwrap();
    if !can_chown(
        "a_link_or_a_file_of_another_user_is_never_written",
        "only a link to a file of root's is checked",
    ) {
        // What an unprivileged run can check: a link to a file of root's.
        fs::remove_file(&path).unwrap();
        std::os::unix::fs::symlink("/etc/hostname", &path).unwrap();
        assert_refused(&path, "belongs to another user (uid 0)");
        return;
    }
    // The link is ours, the file it names another user's.
    chown(&target, Some(SOMEONE_ELSE), Some(SOMEONE_ELSE)).unwrap();
    assert_refused(&path, "belongs to another user (uid 4242)");
    // The link is another user's, the file ours.
    chown(&target, Some(0), Some(0)).unwrap();
    lchown(&path, Some(SOMEONE_ELSE), Some(SOMEONE_ELSE)).unwrap();
    assert_refused(&path, "a link of another user (uid 4242)");
    // Not a link: a file of another user in the folder.
    fs::remove_file(&path).unwrap();
    fs::write(&path, theirs).unwrap();
    chown(&path, Some(SOMEONE_ELSE), None).unwrap();
    assert_refused(&path, "belongs to another user (uid 4242)");
    assert_eq!(fs::read_to_string(&target).unwrap(), theirs);
    assert_eq!(fs::read_to_string(&path).unwrap(), theirs);
}

#[cfg(unix)]
#[test]
fn a_folder_of_another_user_is_never_written_in() {
    use std::os::unix::fs::chown;
    if !can_chown("a_folder_of_another_user_is_never_written_in", "skipped") {
        return;
    }
    // As with `sudo` keeping HOME: the folder belongs to the user, the tutor runs as root.
    let dir = temp_dir("their-folder");
    let folder = dir.join("data");
    fs::create_dir_all(&folder).unwrap();
    chown(&folder, Some(SOMEONE_ELSE), Some(SOMEONE_ELSE)).unwrap();
    let path = folder.join("progress.json");
    assert_refused(&path, "a folder of another user (uid 4242)");
    assert!(!folder.join("progress.json.lock").exists());
    // Their link to a folder: the same.
    let link = dir.join("linked");
    std::os::unix::fs::symlink(&folder, &link).unwrap();
    assert_refused(
        &link.join("progress.json"),
        "a folder of another user (uid 4242)",
    );
}

#[cfg(unix)]
#[test]
fn a_read_only_file_is_read_and_never_overwritten() {
    let dir = temp_dir("read-only");
    let path = dir.join("progress.json");
    let text = "{\"version\": 1, \"topics\": {\"roots\": {\"attempts\": 3, \"right_first_time\": 2, \"hints_used\": 0}}}";
    fs::write(&path, text).unwrap();
    set_mode(&path, 0o444);
    let (mut store, warnings) = ProgressStore::open(&path).unwrap();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(
        warnings[0].contains(&path.display().to_string()) && warnings[0].contains("read-only"),
        "{warnings:?}"
    );
    // Its records count in this session, which stays in memory.
    assert_eq!(store.records().get(Topic::Roots).attempts, 3);
    store.add(&records(Topic::Roots, 1, 1, 0));
    store.set_last_lesson(4, &Params::airplane_w());
    for _ in 0..3 {
        assert!(store.save().unwrap().is_empty(), "said once, when opened");
    }
    assert_eq!(store.records().get(Topic::Roots).attempts, 4);
    assert_eq!(
        store.finish(std::time::Duration::ZERO, |_| {}),
        End::NotSaved(format!(
            "{} is read-only, so it was left as it is",
            path.display()
        ))
    );
    drop(store);
    assert_eq!(fs::read_to_string(&path).unwrap(), text);
    assert_eq!(mode(&path), 0o444);
    assert_eq!(
        tree(&dir),
        ["progress.json"],
        "a lock or a temporary was left"
    );
    // Made read-only while the tutor runs: refused at the save, the file left as it is.
    set_mode(&path, 0o644);
    let mut store = open(&path);
    set_mode(&path, 0o444);
    store.add(&records(Topic::Roots, 1, 1, 0));
    let e = store.save().unwrap_err().to_string();
    assert!(e.contains("read-only"), "{e}");
    drop(store);
    assert_eq!(fs::read_to_string(&path).unwrap(), text);
}

#[cfg(unix)]
#[test]
fn new_files_are_private_and_a_replaced_file_keeps_its_mode() {
    let dir = temp_dir("modes");
    let path = dir.join("resonance").join("progress.json");
    let mut store = open(&path);
    store.add(&records(Topic::Roots, 1, 1, 0));
    store.save().unwrap();
    assert_eq!(mode(&dir.join("resonance")), 0o700, "the folder made");
    assert_eq!(mode(&path), 0o600, "the file made");
    assert_eq!(
        mode(&dir.join("resonance").join("progress.json.lock")),
        0o600
    );
    // A file the student opened to their group stays so.
    set_mode(&path, 0o640);
    store.add(&records(Topic::Roots, 1, 1, 0));
    store.save().unwrap();
    assert_eq!(mode(&path), 0o640);
    // A private file found corrupt is moved aside, and its replacement is private too.
    set_mode(&path, 0o600);
    fs::write(&path, "{ not json").unwrap();
    store.add(&records(Topic::Roots, 1, 1, 0));
    assert_eq!(
        store.save().unwrap().len(),
        1,
        "the file kept aside is named"
    );
    assert_eq!(mode(&path), 0o600);
    assert_eq!(on_disk(&path).topics["roots"].attempts, 3);
}

#[cfg(unix)]
#[test]
fn a_followed_link_keeps_its_lock_beside_the_link() {
    let dir = temp_dir("link-lock");
    fs::create_dir_all(dir.join("data")).unwrap();
    fs::create_dir_all(dir.join("elsewhere")).unwrap();
    let target = dir.join("elsewhere").join("mine.json");
    fs::write(&target, "{\"version\": 1}").unwrap();
    let path = dir.join("data").join("progress.json");
    std::os::unix::fs::symlink(&target, &path).unwrap();
    let mut store = open(&path);
    store.add(&records(Topic::Roots, 2, 1, 0));
    store.save().unwrap();
    assert_eq!(on_disk(&target).topics["roots"].attempts, 2);
    assert_eq!(
        tree(&dir.join("elsewhere")),
        ["mine.json"],
        "left beside the target"
    );
    assert!(dir.join("data").join("progress.json.lock").exists());
}

// ---- A lock held when the session ends ----

#[test]
fn a_lock_held_at_the_end_keeps_the_session_in_a_recovery_file_merged_at_the_next_start() {
    let dir = temp_dir("recovery");
    let path = dir.join("progress.json");
    let mut first = open(&path);
    first.add(&records(Topic::Roots, 1, 1, 0));
    first.save().unwrap();
    // Another tutor holds the lock from now on.
    let lock = hold_lock(&dir);
    let mut store = open(&path);
    store.add(&records(Topic::Roots, 3, 2, 1));
    store.add_exam(ExamEntry {
        at: day(3),
        right: 2,
        total: 5,
        seconds: 300,
        ended: "abandoned".to_string(),
        marks: 0,
        out_of: 0,
    });
    store.save().unwrap();
    store.add(&records(Topic::Phase, 1, 0, 0));
    store.save().unwrap();
    let mut waited_for = Vec::new();
    let end = store.finish(std::time::Duration::from_millis(300), |lock| {
        waited_for.push(lock.to_path_buf())
    });
    assert_eq!(waited_for, [dir.join("progress.json.lock")], "said once");
    let End::Recovered(kept) = end else {
        panic!("{end:?}")
    };
    assert_eq!(
        kept.parent(),
        Some(dir.as_path()),
        "beside the progress file"
    );
    assert!(
        kept.file_name()
            .unwrap()
            .to_string_lossy()
            .starts_with("progress.json.recovery-"),
        "{kept:?}"
    );
    #[cfg(unix)]
    assert_eq!(mode(&kept), 0o600);
    drop(store);
    assert_eq!(
        on_disk(&path).topics["roots"].attempts,
        1,
        "written under the lock"
    );
    assert!(kept.exists(), "the store wrote the session twice");
    // Opened while the lock is still held: the recovery waits for whoever saves next.
    let mut waiting = open(&path);
    assert!(kept.exists());
    drop(lock);
    // The first tutor saves next, and takes the session in.
    first.add(&records(Topic::Period, 1, 1, 0));
    let warnings = first.save().unwrap();
    assert!(
        warnings
            .iter()
            .any(|w| w.contains("the session kept aside is merged in")),
        "{warnings:?}"
    );
    let disk = on_disk(&path);
    assert_eq!(disk.topics["roots"].attempts, 4);
    assert_eq!(disk.topics["phase"].attempts, 1);
    assert_eq!(disk.topics["period"].attempts, 1);
    assert_eq!(disk.exams.len(), 1);
    assert!(
        !kept.exists(),
        "the recovery file was left to be merged again"
    );
    // The tutor opened meanwhile adds its own without counting the session twice.
    waiting.add(&records(Topic::Roots, 1, 0, 0));
    waiting.save().unwrap();
    assert_eq!(on_disk(&path).topics["roots"].attempts, 5);
}

#[test]
fn a_recovery_file_is_merged_when_the_next_tutor_starts() {
    let dir = temp_dir("recovery-start");
    let path = dir.join("progress.json");
    let lock = hold_lock(&dir);
    let mut store = open(&path);
    store.add(&records(Topic::Roots, 2, 1, 0));
    store.set_last_lesson(7, &Params::airplane_w());
    store.save().unwrap();
    // The session ends with the lock still held: kept aside.
    let end = store.finish(std::time::Duration::from_millis(100), |_| {});
    assert!(matches!(end, End::Recovered(_)), "{end:?}");
    drop(store);
    drop(lock);
    let (next, warnings) = ProgressStore::open(&path).unwrap();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert_eq!(next.records().get(Topic::Roots).attempts, 2);
    assert_eq!(next.resume().map(|r| r.lesson), Some(7));
    assert_eq!(
        on_disk(&path).topics["roots"].attempts,
        2,
        "and now on disk"
    );
    assert!(!next.is_dirty());
    assert!(
        fs::read_dir(&dir).unwrap().all(|e| !e
            .unwrap()
            .file_name()
            .to_string_lossy()
            .contains("recovery")),
        "{:?}",
        tree(&dir)
    );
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
        .recv_timeout(std::time::Duration::from_secs(30))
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
    let lock = hold_lock(&dir);
    store.add(&records(Topic::Roots, 3, 1, 0));
    // Returns at once: the save waits in the background for as long as the lock is held.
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
