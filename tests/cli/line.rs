//! The line mode as a script or a teacher uses it: commands piped into the program, the
//! conversation read from its output, the progress file it shares with the full screen
//! read back.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

/// A data folder of its own for one test, removed with it.
struct Data(PathBuf);

impl Data {
    fn new(name: &str) -> Data {
        let dir =
            std::env::temp_dir().join(format!("resonance-line-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Data(dir)
    }

    fn progress(&self) -> serde_json::Value {
        let text = std::fs::read_to_string(self.0.join("resonance").join("progress.json")).unwrap();
        serde_json::from_str(&text).unwrap()
    }
}

impl Drop for Data {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// `resonance ARGS` with `script` piped into it, in the data folder `data`.
fn piped(args: &[&str], script: &str, data: &Path) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_resonance"))
        .args(args)
        .env("XDG_DATA_HOME", data)
        .env("TERM", "xterm-256color")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(script.as_bytes())
        .unwrap();
    child.wait_with_output().unwrap()
}

fn text(out: &Output) -> String {
    String::from_utf8(out.stdout.clone()).unwrap()
}

/// Piped in, the end of the input quits cleanly: status 0, nothing on stderr, each
/// command echoed after its prompt, no escape byte; `--screen-reader` is the same mode.
#[test]
fn a_piped_script_runs_to_the_end_of_its_input_and_exits_0() {
    let data = Data::new("eof");
    for flag in ["--line", "--screen-reader"] {
        let out = piped(&[flag], "next\nset omega sqrt(7)+1\n", &data.0);
        assert_eq!(out.status.code(), Some(0), "{flag}");
        assert!(
            out.stderr.is_empty(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let t = text(&out);
        assert!(t.contains("> next\nLesson 2 of 14: Modelling"), "{t}");
        assert!(
            t.contains("> set omega sqrt(7)+1\nω: 2.646 → 3.646 s⁻¹"),
            "{t}"
        );
        assert!(t.ends_with("> \n"), "{t}");
        assert!(!t.contains('\x1b'), "{t}");
    }
    // `lesson N --line` opens on lesson N.
    let out = piped(&["lesson", "8", "--line"], "", &data.0);
    assert!(text(&out).contains("Lesson 8 of 14: The complementary solution"));
    assert_eq!(out.status.code(), Some(0));
}

/// `resonance practice --line` (and `--screen-reader`) opens Practice itself in lines,
/// as `TERM=dumb` does: the seed's first question, an answer marked, its attempt saved;
/// `--exam` opens on a timed round.
#[test]
fn practice_opens_in_lines_when_asked() {
    let data = Data::new("practice");
    for flag in ["--line", "--screen-reader"] {
        let out = piped(
            &["practice", flag, "--seed", "141"],
            "0 ± 2.6458i\nquit\n",
            &data.0,
        );
        assert_eq!(out.status.code(), Some(0), "{flag}");
        let t = text(&out);
        assert!(t.contains("Question 1 (characteristic roots):"), "{t}");
        assert!(t.contains("> 0 ± 2.6458i\nMark: right."), "{t}");
        assert!(!t.contains('\x1b') && !t.contains("Lesson 1 of"), "{t}");
    }
    let tried = &data.progress()["topics"]["roots"]["attempts"];
    assert_eq!(tried.as_u64(), Some(2), "{}", data.progress());
    let out = piped(
        &["practice", "--line", "--exam", "2", "--minutes", "5"],
        "time\nquit\n",
        &data.0,
    );
    let t = text(&out);
    assert!(t.contains("Question 1 of 2 ("), "{t}");
    assert!(
        t.contains("Time: 5:00 left") || t.contains("Time: 4:59 left"),
        "{t}"
    );
    // The flag is for the screen: with a worksheet it is refused, naming both.
    let out = piped(&["practice", "--line", "--print"], "", &data.0);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("'--line'") && err.contains("'--print'"),
        "{err}"
    );
}

/// The line mode writes the progress file the full screen reads, the same way: a
/// checkpoint's first answer, an exam round and its attempts, and the lesson it left
/// on, which the next start offers to go back to.
#[test]
fn the_progress_file_is_shared_with_the_full_screen() {
    let data = Data::new("progress");
    let out = piped(
        &["--line"],
        "checkpoint\nb\nexam 1 5\nabandon\nyes\nlessons\nlesson 4\nquit\n",
        &data.0,
    );
    assert_eq!(out.status.code(), Some(0));
    let t = text(&out);
    assert!(t.contains("Mark: right"), "{t}");
    assert!(t.contains("Exam round marked: 0/2 marks (0%)"), "{t}");
    let p = data.progress();
    assert_eq!(p["checkpoints"]["resonance"]["right"], true, "{p}");
    assert_eq!(p["exams"][0]["ended"], "abandoned", "{p}");
    assert_eq!(p["exams"][0]["total"], 1, "{p}");
    assert_eq!(p["last_lesson"], 4, "{p}");
    // The round's question counts as tried, as on the Practice screen.
    let tried: u64 = p["topics"]
        .as_object()
        .unwrap()
        .values()
        .map(|r| r["attempts"].as_u64().unwrap_or(0))
        .sum();
    assert_eq!(tried, 1, "{p}");

    let out = piped(&["--line"], "resume\ncheckpoint\n", &data.0);
    let t = text(&out);
    assert!(
        t.contains("last time you were on lesson 4: type resume to go back there"),
        "{t}"
    );
    assert!(t.contains("> resume\nback where you left off"), "{t}");
    assert!(t.contains("Lesson 4 of 14"), "{t}");
}
