//! The line mode's commands: each with a long and a short form, read from one typed
//! line; the help that lists them; and, for a line that is no command, the nearest one.

use crate::model::{Param, SETUPS};

/// A command as typed, before it meets the state (which decides what it means there:
/// `next` is the next lesson, or in practice the next question).
#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    Help,
    Next,
    Back,
    /// `lesson N`, or `lesson` alone (in practice: the lesson behind the question).
    Lesson(Option<String>),
    Contents,
    Read,
    /// A parameter and the value as typed (read as the value box reads it).
    Set(Param, String),
    Step {
        param: Param,
        up: bool,
        coarse: bool,
    },
    /// An index into [`SETUPS`].
    Setup(usize),
    Reset,
    Figures,
    /// A figure's name or its number in the lesson.
    Figure(String),
    /// The next, smaller step of Euler's method (the screen's `e`).
    Euler,
    /// `euler t 3`: Euler's points checked at this time, as typed (the screen's `E`
    /// goes through a few).
    EulerCheck(String),
    Checkpoint,
    Undo,
    /// An answer to the checkpoint or the practice question, as typed.
    Answer(String),
    Practice,
    /// `exam`, `exam 3`, `exam 3 10`: questions and minutes as typed.
    Exam(Option<String>, Option<String>),
    Review,
    Record,
    Hint,
    /// `solution`, or on a marked round `solution N`.
    Solution(Option<String>),
    /// `part c`: in a question in parts, part (c) is the one answered next.
    Part(String),
    Weakest,
    Time,
    Abandon,
    Yes,
    No,
    Lessons,
    Resume,
    Quit,
}

/// Where a command works, for the help.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Place {
    Lessons,
    Practice,
    Both,
}

/// One line of the help: the long form with its arguments, the short form, what it does.
pub struct Entry {
    pub long: &'static str,
    pub args: &'static str,
    pub short: &'static str,
    pub what: &'static str,
    pub place: Place,
}

const fn entry(
    long: &'static str,
    args: &'static str,
    short: &'static str,
    what: &'static str,
    place: Place,
) -> Entry {
    Entry {
        long,
        args,
        short,
        what,
        place,
    }
}

/// Every command, in the order the help lists them.
pub const COMMANDS: &[Entry] = &[
    entry("help", "", "?", "this list", Place::Both),
    entry("next", "", "n", "the next lesson", Place::Lessons),
    entry("back", "", "p", "the previous lesson", Place::Lessons),
    entry("lesson", " N", "l", "lesson N", Place::Lessons),
    entry("contents", "", "t", "the list of lessons", Place::Lessons),
    entry("read", "", "rd", "the whole lesson again", Place::Lessons),
    entry(
        "set",
        " P V",
        "P V",
        "give parameter P the value V, read as the value box reads it: set b 5400, \
         set omega sqrt(7), or b 5400. P is m, k, b, F0, omega, x0 or v0",
        Place::Lessons,
    ),
    entry(
        "step",
        " P +",
        "P +",
        "one step of P up (+) or down (-); ++ and -- step ten times as far: step b +",
        Place::Lessons,
    ),
    entry(
        "setup",
        " NAME",
        "s",
        "a ready-made wing: airplane, critical, overdamped, undamped, no peak, or 1 to 5",
        Place::Lessons,
    ),
    entry(
        "reset",
        "",
        "r",
        "back to the setup's values",
        Place::Lessons,
    ),
    entry(
        "figures",
        "",
        "f",
        "the lesson's figures, by name",
        Place::Lessons,
    ),
    entry(
        "figure",
        " NAME",
        "f",
        "one figure's plot drawn as text, then its words: figure amplitude",
        Place::Lessons,
    ),
    entry(
        "euler",
        "",
        "eu",
        "the next, smaller step h of Euler's method, round to the largest again (the \
         phase plane and the first-order system lesson follow it); euler t 3 checks \
         Euler's points at t = 3 s",
        Place::Lessons,
    ),
    entry(
        "checkpoint",
        "",
        "c",
        "the lesson's question: predict, then see what happens",
        Place::Lessons,
    ),
    entry(
        "answer",
        " X",
        "a",
        "answer the checkpoint (a letter or a number) or the practice question; a bare \
         answer does too",
        Place::Both,
    ),
    entry(
        "undo",
        "",
        "u",
        "after a checkpoint's answer: put back the values it changed",
        Place::Lessons,
    ),
    entry(
        "practice",
        "",
        "x",
        "exam questions on fresh numbers, answers saved",
        Place::Both,
    ),
    entry(
        "exam",
        " Q M",
        "e",
        "a timed exam round of Q questions in M minutes: exam 3 10",
        Place::Both,
    ),
    entry(
        "review",
        "",
        "rv",
        "questions on the topics due for review",
        Place::Both,
    ),
    entry(
        "record",
        "",
        "rc",
        "your record, topic by topic",
        Place::Both,
    ),
    entry(
        "hint",
        "",
        "h",
        "the next hint (in a question in parts: for the part announced last)",
        Place::Practice,
    ),
    entry(
        "part",
        " X",
        "pt",
        "in a question in parts: answer part X next (part c); (c) before an answer \
         answers part c at once: (c) 0.25 cos(2t)",
        Place::Practice,
    ),
    entry(
        "solution",
        "",
        "so",
        "the worked solution (of the part announced last, in a question in parts; on a \
         marked round: solution N for question N)",
        Place::Practice,
    ),
    entry(
        "next",
        "",
        "n",
        "the next question (on a marked round: back to practice)",
        Place::Practice,
    ),
    entry(
        "back",
        "",
        "p",
        "the previous question of an exam round",
        Place::Practice,
    ),
    entry(
        "weakest",
        "",
        "wk",
        "a question on your weakest topic",
        Place::Practice,
    ),
    entry(
        "time",
        "",
        "tm",
        "the time left in an exam round",
        Place::Practice,
    ),
    entry(
        "abandon",
        "",
        "ab",
        "give up the exam round: it is marked as it stands",
        Place::Practice,
    ),
    entry(
        "lesson",
        "",
        "l",
        "the lesson behind this question, with its wing",
        Place::Practice,
    ),
    entry("lessons", "", "ls", "back to the lessons", Place::Practice),
    entry(
        "resume",
        "",
        "rs",
        "the lesson and setup you were on last time",
        Place::Lessons,
    ),
    entry(
        "quit",
        "",
        "q",
        "save and quit (the end of the input quits too)",
        Place::Both,
    ),
];

/// The help for `place`, one command a line: "next (n): the next lesson".
pub fn help(in_practice: bool) -> Vec<String> {
    let here = if in_practice {
        Place::Practice
    } else {
        Place::Lessons
    };
    let mut lines = Vec::new();
    if in_practice {
        lines.push(
            "Type an answer at the prompt, or one of these commands (short form in brackets):"
                .to_string(),
        );
    } else {
        lines.push("Commands (short form in brackets):".to_string());
    }
    for e in COMMANDS
        .iter()
        .filter(|e| e.place == here || e.place == Place::Both)
    {
        let short = if e.short.contains(' ') {
            e.short.to_string()
        } else {
            format!("{}{}", e.short, e.args)
        };
        lines.push(format!("{}{} ({short}): {}", e.long, e.args, e.what));
    }
    lines
}

/// What a typed line is.
#[derive(Debug, Clone, PartialEq)]
pub enum Parsed {
    Nothing,
    Command(Command),
    /// A command's name with what follows it wrong: the message says what it takes.
    Wrong(String),
    /// No command: the message names the nearest, when one is near (`near`).
    Unknown {
        message: String,
        near: bool,
    },
}

/// The parameter a word names: its symbol (`b`, `F0`, `ω`), its name (`damping`), or
/// `w` and `omega` for ω.
pub fn param_named(word: &str) -> Option<Param> {
    let w = word.to_lowercase();
    Param::ALL.into_iter().find(|p| {
        w == p.symbol().to_lowercase()
            || w == p.name()
            || (*p == Param::Omega && w == "w")
            || w == p.flag().trim_start_matches('-')
    })
}

/// The setup `text` names: its number (1 to 5) or the start of a word of its name, the
/// words in order ("critical", "no peak", "undamped").
pub fn setup_named(text: &str) -> Result<usize, String> {
    let t = text.trim().to_lowercase();
    let names = || {
        SETUPS
            .iter()
            .enumerate()
            .map(|(i, s)| format!("{} {}", i + 1, s.name))
            .collect::<Vec<_>>()
            .join("; ")
    };
    if t.is_empty() {
        return Err(format!("setup needs a name or a number: {}", names()));
    }
    if let Ok(n) = t.parse::<usize>() {
        return match n {
            n if (1..=SETUPS.len()).contains(&n) => Ok(n - 1),
            _ => Err(format!(
                "the setups are numbered 1 to {}: {}",
                SETUPS.len(),
                names()
            )),
        };
    }
    let asked: Vec<&str> = t.split_whitespace().collect();
    let fits = |name: &str| {
        let words: Vec<String> = name
            .to_lowercase()
            .split(|c: char| !c.is_alphanumeric())
            .filter(|w| !w.is_empty())
            .map(str::to_string)
            .collect();
        (0..words.len()).any(|start| {
            asked.len() <= words.len() - start
                && asked
                    .iter()
                    .zip(&words[start..])
                    .all(|(a, w)| w.starts_with(a))
        })
    };
    let found: Vec<usize> = (0..SETUPS.len())
        .filter(|&i| fits(SETUPS[i].name))
        .collect();
    match found[..] {
        [i] => Ok(i),
        [] => Err(format!("no setup is called \"{text}\": {}", names())),
        _ => Err(format!(
            "\"{text}\" could be {}: say which",
            found
                .iter()
                .map(|&i| SETUPS[i].name.to_lowercase())
                .collect::<Vec<_>>()
                .join(" or ")
        )),
    }
}

/// A step as typed: `+` `-` (a fine step), `++` `--` (a coarse one), `up` `down`.
fn step_of(text: &str) -> Option<(bool, bool)> {
    match text.trim() {
        "+" | "up" => Some((true, false)),
        "-" | "−" | "down" => Some((false, false)),
        "++" => Some((true, true)),
        "--" | "−−" => Some((false, true)),
        _ => None,
    }
}

/// An answer that names its part first, as on a paper or in a `--mark` file: `(c) …`,
/// `c) …` or `c: …`, the letter in lower case: the letter and the answer after it (empty
/// when the letter stands alone, `(c)`). None when the line does not start so.
pub fn labelled(line: &str) -> Option<(char, &str)> {
    let t = line.trim();
    let mut cs = t.char_indices();
    let (open, first) = match cs.next()? {
        (_, '(') => (true, cs.next()?.1),
        (_, c) => (false, c),
    };
    if !first.is_ascii_lowercase() {
        return None;
    }
    let (at, close) = cs.next()?;
    let rest = &t[at + close.len_utf8()..];
    match (open, close) {
        (true, ')') | (false, ')') | (false, ':') => Some((first, rest.trim())),
        _ => None,
    }
}

/// Reads one typed line.
pub fn parse(line: &str) -> Parsed {
    let line = line.trim();
    if line.is_empty() {
        return Parsed::Nothing;
    }
    let (word, rest) = match line.split_once(char::is_whitespace) {
        Some((w, r)) => (w, r.trim()),
        None => (line, ""),
    };
    let rest_or_none = || (!rest.is_empty()).then(|| rest.to_string());
    let alone = |c: Command| {
        if rest.is_empty() {
            Parsed::Command(c)
        } else {
            Parsed::Wrong(format!("{} takes nothing after it", word.to_lowercase()))
        }
    };
    let lower = word.to_lowercase();
    let command = match lower.as_str() {
        "help" | "?" => alone(Command::Help),
        "next" | "n" => alone(Command::Next),
        "back" | "p" | "previous" => alone(Command::Back),
        "lesson" | "l" => Parsed::Command(Command::Lesson(rest_or_none())),
        "contents" | "t" => alone(Command::Contents),
        "read" | "rd" => alone(Command::Read),
        "set" => set(rest),
        "step" => {
            let (p, how) = rest.split_once(char::is_whitespace).unwrap_or((rest, ""));
            step(p, how)
        }
        "setup" | "s" => match setup_named(rest) {
            Ok(i) => Parsed::Command(Command::Setup(i)),
            Err(e) => Parsed::Wrong(e),
        },
        "reset" | "r" => alone(Command::Reset),
        "figures" => alone(Command::Figures),
        "figure" | "f" => match rest_or_none() {
            Some(name) => Parsed::Command(Command::Figure(name)),
            None => Parsed::Command(Command::Figures),
        },
        "euler" | "eu" => euler(rest),
        "checkpoint" | "c" => alone(Command::Checkpoint),
        "undo" | "u" => alone(Command::Undo),
        // `a` in lower case only: an answer may start with the constant A
        // (A cos(3t) + B sin(3t)).
        "answer" | "a" if word != "A" => match rest_or_none() {
            Some(a) => Parsed::Command(Command::Answer(a)),
            None => Parsed::Wrong("answer needs the answer after it: answer b, answer 0.33".into()),
        },
        "practice" | "x" => alone(Command::Practice),
        "exam" | "e" => {
            let mut words = rest.split_whitespace().map(str::to_string);
            let (q, m) = (words.next(), words.next());
            if words.next().is_some() {
                Parsed::Wrong("exam takes at most two numbers: exam 3 10".into())
            } else {
                Parsed::Command(Command::Exam(q, m))
            }
        }
        "review" | "rv" => alone(Command::Review),
        "record" | "rc" => alone(Command::Record),
        "hint" | "h" => alone(Command::Hint),
        "solution" | "so" => Parsed::Command(Command::Solution(rest_or_none())),
        "part" | "pt" => match rest_or_none() {
            Some(label) => Parsed::Command(Command::Part(label)),
            None => Parsed::Wrong("part needs the part's letter: part b".into()),
        },
        "weakest" | "wk" => alone(Command::Weakest),
        "time" | "tm" => alone(Command::Time),
        "abandon" | "ab" => alone(Command::Abandon),
        "yes" | "y" => alone(Command::Yes),
        "no" => alone(Command::No),
        "lessons" | "ls" => alone(Command::Lessons),
        "resume" | "rs" => alone(Command::Resume),
        "quit" | "q" | "exit" => alone(Command::Quit),
        _ => Parsed::Nothing,
    };
    if command != Parsed::Nothing {
        return command;
    }
    // A parameter first: `b 5400`, `b = 5400`, `b=5400`, `b +`, `b+`.
    if let Some((p, v)) = line.split_once('=')
        && param_named(p.trim()).is_some()
    {
        return set(&format!("{} {}", p.trim(), v.trim()));
    }
    if let Some(param) = param_named(word) {
        if rest.is_empty() {
            return Parsed::Wrong(format!(
                "{word} what? set {word} 5400 gives it a value, step {word} + steps it"
            ));
        }
        return match step_of(rest) {
            Some(_) => step(word, rest),
            None => Parsed::Command(Command::Set(param, rest.to_string())),
        };
    }
    for sign in ["++", "--", "+", "-"] {
        if let Some(p) = line.strip_suffix(sign)
            && param_named(p.trim()).is_some()
        {
            return step(p.trim(), sign);
        }
    }
    let (message, near) = unknown(word);
    Parsed::Unknown { message, near }
}

fn set(rest: &str) -> Parsed {
    let (p, value) = rest.split_once(char::is_whitespace).unwrap_or((rest, ""));
    let value = value.trim().trim_start_matches('=').trim();
    match param_named(p) {
        Some(_) if value.is_empty() => Parsed::Wrong(format!(
            "set needs a value after the parameter: set {p} 5400"
        )),
        Some(param) => Parsed::Command(Command::Set(param, value.to_string())),
        None => Parsed::Wrong(not_a_param("set", p)),
    }
}

/// `euler` alone, or `euler t 3` (`euler t = 3`) for the check time.
fn euler(rest: &str) -> Parsed {
    if rest.is_empty() {
        return Parsed::Command(Command::Euler);
    }
    let (what, value) = rest.split_once(char::is_whitespace).unwrap_or((rest, ""));
    let (what, value) = match what.split_once('=') {
        Some((w, v)) => (w, format!("{v} {value}")),
        None => (what, value.to_string()),
    };
    let value = value.trim().trim_start_matches('=').trim();
    match what.to_lowercase().as_str() {
        "t" if value.is_empty() => Parsed::Wrong(
            "euler t needs the time to check Euler's points at, in seconds: euler t 3".into(),
        ),
        "t" => Parsed::Command(Command::EulerCheck(value.to_string())),
        _ => Parsed::Wrong(format!(
            "euler takes nothing, or t and a time: euler t 3 (not \"{}\")",
            crate::text::sanitize(rest)
        )),
    }
}

fn step(p: &str, how: &str) -> Parsed {
    let Some(param) = param_named(p) else {
        return Parsed::Wrong(not_a_param("step", p));
    };
    match step_of(how) {
        Some((up, coarse)) => Parsed::Command(Command::Step { param, up, coarse }),
        None => Parsed::Wrong(format!(
            "step {p} takes + or - (++ or -- for ten times as far)"
        )),
    }
}

fn not_a_param(command: &str, p: &str) -> String {
    if p.is_empty() {
        format!("{command} needs a parameter: m, k, b, F0, omega, x0 or v0")
    } else {
        format!("{command}: \"{p}\" is no parameter; they are m, k, b, F0, omega, x0 and v0")
    }
}

/// Edits (insertions, deletions, substitutions) between two words.
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let here = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb))
                .min(row[j] + 1)
                .min(here + 1);
            prev = here;
        }
    }
    row[b.len()]
}

/// The most of an unknown word the message repeats, in characters.
const SHOWN: usize = 12;

/// "No command "nxet": the nearest is next (n); help lists them all.", and whether that
/// command is near (a typo of it) rather than merely the least far.
fn unknown(word: &str) -> (String, bool) {
    let w = word.to_lowercase();
    // Short enough that the message stays one line of 80 columns.
    let shown: String = if word.chars().count() > SHOWN {
        let head: String = word.chars().take(SHOWN - 1).collect();
        format!("{head}…")
    } else {
        word.to_string()
    };
    let shown = crate::text::sanitize(&shown);
    let nearest = COMMANDS
        .iter()
        .map(|e| (distance(&w, e.long).min(distance(&w, e.short)), e))
        .min_by_key(|(d, _)| *d);
    match nearest {
        Some((d, e)) => {
            let near = d <= (w.chars().count() / 2).max(2);
            (
                format!(
                    "No command \"{shown}\": the nearest is {} ({}); help lists them all.",
                    e.long, e.short
                ),
                near,
            )
        }
        None => (
            format!("No command \"{shown}\"; help lists the commands."),
            false,
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_and_short_forms_read_the_same() {
        for (long, short) in [
            ("next", "n"),
            ("back", "p"),
            ("contents", "t"),
            ("reset", "r"),
            ("checkpoint", "c"),
            ("practice", "x"),
            ("quit", "q"),
        ] {
            assert_eq!(parse(long), parse(short), "{long}");
        }
        assert_eq!(
            parse("set b 5400"),
            Parsed::Command(Command::Set(Param::Damping, "5400".into()))
        );
        assert_eq!(parse("b 5400"), parse("set b 5400"));
        assert_eq!(parse("b=5400"), parse("set b 5400"));
        assert_eq!(
            parse("set omega sqrt(7)"),
            Parsed::Command(Command::Set(Param::Omega, "sqrt(7)".into()))
        );
        assert_eq!(
            parse("step b +"),
            Parsed::Command(Command::Step {
                param: Param::Damping,
                up: true,
                coarse: false
            })
        );
        assert_eq!(parse("b+"), parse("step b +"));
        assert_eq!(parse("b --"), parse("step b --"));
        assert_eq!(parse("exam 3 10"), parse("e 3 10"));
        assert_eq!(parse("setup critical"), Parsed::Command(Command::Setup(1)));
        assert_eq!(parse("s no peak"), Parsed::Command(Command::Setup(4)));
        assert_eq!(parse("setup undamped"), Parsed::Command(Command::Setup(3)));
        assert_eq!(parse("setup 1"), Parsed::Command(Command::Setup(0)));
    }

    #[test]
    fn unknown_input_names_the_nearest_command_in_one_line() {
        let message = |line: &str| match parse(line) {
            Parsed::Unknown { message, near } => (message, near),
            other => panic!("{line}: {other:?}"),
        };
        let (m, near) = message("nxet");
        assert!(m.contains("the nearest is next (n)") && near, "{m}");
        let (m, _) = message("chekpoint");
        assert!(m.contains("checkpoint (c)"), "{m}");
        let (m, near) = message("zzzzzzzz");
        assert!(m.contains("the nearest is") && !near, "{m}");
        assert!(!m.contains('\n'));
        // However long the word, the message fits one line of 80 columns.
        let mut words = vec!["x".repeat(500), "supercalifragilisticexpialidocious".into()];
        words.extend(
            COMMANDS
                .iter()
                .map(|e| format!("{}qqqqqqqqqqqqqqqq", e.long)),
        );
        for word in &words {
            let (m, _) = message(word);
            assert!(crate::text::width(&m) <= 80, "{m}");
        }
    }

    #[test]
    fn an_answer_may_name_its_part_first_as_on_a_paper() {
        assert_eq!(labelled("(c) 0.25 cos(2t)"), Some(('c', "0.25 cos(2t)")));
        assert_eq!(labelled("b) 3600"), Some(('b', "3600")));
        assert_eq!(labelled("d: x = 2"), Some(('d', "x = 2")));
        assert_eq!(labelled("(a)"), Some(('a', "")));
        // An answer that only starts with a bracket or a letter is no label.
        assert_eq!(labelled("(-4 ± sqrt(16-144))/4"), None);
        assert_eq!(labelled("e^(-t)(A cos 3t)"), None);
        assert_eq!(labelled("A: 0.35"), None);
        assert_eq!(labelled("c1: 0.5"), None);
        assert_eq!(labelled("under"), None);
        assert_eq!(parse("part c"), Parsed::Command(Command::Part("c".into())));
        assert_eq!(parse("pt c"), parse("part c"));
        // The constant A starts an answer; `a` is the short form of answer.
        assert!(!matches!(
            parse("A cos(3t) + B sin(3t)"),
            Parsed::Command(Command::Answer(_))
        ));
        assert_eq!(
            parse("a 0.5"),
            Parsed::Command(Command::Answer("0.5".into()))
        );
        assert!(matches!(parse("part"), Parsed::Wrong(_)));
    }

    #[test]
    fn every_command_has_two_forms_and_the_help_lists_each() {
        for e in COMMANDS {
            assert_ne!(e.long, e.short);
            let line = format!("{}{}", e.long, e.args.replace('N', "2"));
            assert!(
                !matches!(parse(&line), Parsed::Unknown { .. }),
                "{line}: {:?}",
                parse(&line)
            );
        }
        let lessons = help(false).join("\n");
        let practice = help(true).join("\n");
        assert!(lessons.contains("next (n): the next lesson"), "{lessons}");
        assert!(practice.contains("hint (h): the next hint"), "{practice}");
        assert!(!lessons.contains("hint (h)"));
    }
}
