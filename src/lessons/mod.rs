//! Lessons are data: TOML files (see `lessons/README.md`) checked when loaded, then filled
//! with live values from an [`Analysis`].
//!
//! Direction: `claim`, `fields` ← `checkpoint`

pub mod checkpoint;
pub mod claim;
pub mod fields;

use crate::model::{Analysis, Curves};
use crate::text::sanitize;
pub use fields::{Cond, Field, Figure};
use serde::Deserialize;
use std::fmt;
use std::path::Path;

/// A lesson file that cannot be used, with the file and line at fault.
#[derive(Debug, Clone, PartialEq)]
pub struct LessonError {
    pub file: String,
    pub line: Option<usize>,
    pub message: String,
}

/// Errors quote file names and file text: both are shown with control characters made
/// visible, so a file cannot drive the terminal through its error either.
impl fmt::Display for LessonError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (file, message) = (sanitize(&self.file), sanitize(&self.message));
        match self.line {
            Some(line) => write!(f, "{file}:{line}: {message}"),
            None => write!(f, "{file}: {message}"),
        }
    }
}

/// Largest lesson file read, in bytes.
pub const MAX_FILE: u64 = 4 << 20;
/// Largest total of the lesson files in one folder, in bytes.
pub const MAX_FOLDER: u64 = 16 << 20;
/// Most lesson files in one folder.
pub const MAX_FILES: usize = 1000;
/// Longest word in a lesson's text, in characters: wider than any screen, and a longer
/// one is a mistake (or an attack on the line breaker), refused with its line.
pub const MAX_WORD: usize = 200;

impl std::error::Error for LessonError {}

/// One piece of a template: literal text or a live value.
#[derive(Debug, Clone, PartialEq)]
enum Part {
    Text(String),
    Field(Field),
}

/// Text with `{placeholders}`, checked when loaded.
#[derive(Debug, Clone, PartialEq)]
pub struct Template {
    parts: Vec<Part>,
}

impl Template {
    /// Fills the placeholders with live values.
    pub fn render(&self, a: &Analysis, curves: &Curves) -> String {
        let mut out = String::new();
        for part in &self.parts {
            match part {
                Part::Text(s) => out.push_str(s),
                Part::Field(f) => out.push_str(&f.value(a, curves)),
            }
        }
        out
    }

    /// The live values it writes, in order (a value written twice is named twice).
    pub fn fields(&self) -> impl Iterator<Item = Field> + '_ {
        self.parts.iter().filter_map(|part| match part {
            Part::Field(f) => Some(*f),
            Part::Text(_) => None,
        })
    }
}

/// Text that may be worded for the regime: one template, or several, each with the
/// conditions under which it is said (`[{ when = "peak", text = "…" }, …]` in a file).
/// The texts whose conditions hold are said, one after another.
#[derive(Debug, Clone, PartialEq)]
pub struct Text {
    /// Each case's conditions (None: `when = "otherwise"`, said only when no case before
    /// it was) and its words.
    cases: Vec<(Option<Vec<Condition>>, Template)>,
}

impl Text {
    /// The words for this wing, with live values.
    pub fn render(&self, a: &Analysis, curves: &Curves) -> String {
        let mut said: Vec<String> = Vec::new();
        for (when, t) in &self.cases {
            let holds = match when {
                Some(when) => when.iter().all(|c| c.holds(a, curves)),
                None => said.is_empty(),
            };
            if holds {
                let words = t.render(a, curves);
                if !words.trim().is_empty() {
                    said.push(words);
                }
            }
        }
        said.join(" ")
    }

    /// Every template, whatever the wing (for checks of a file's wording).
    pub fn templates(&self) -> impl Iterator<Item = &Template> {
        self.cases.iter().map(|(_, t)| t)
    }

    /// The live values its cases write, in order, whatever the wing.
    pub fn fields(&self) -> impl Iterator<Item = Field> + '_ {
        self.templates().flat_map(Template::fields)
    }
}

/// A text as a file gives it: a string, or cases with conditions.
#[derive(Deserialize)]
#[serde(untagged)]
enum RawText {
    Plain(String),
    Cases(Vec<RawCase>),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCase {
    #[serde(default)]
    when: Option<String>,
    text: String,
}

/// Checks a [`Text`]: each case's conditions and placeholders. Errors carry a line: the
/// case's own where its words can be found in the file, else the key's.
fn text(
    source: &str,
    lines: &Lines,
    raw: &toml::Spanned<RawText>,
) -> Result<Text, (usize, String)> {
    let span = raw.span();
    match raw.get_ref() {
        RawText::Plain(s) => Ok(Text {
            cases: vec![(
                Some(Vec::new()),
                template_at(source, lines, s, span, false)?,
            )],
        }),
        RawText::Cases(cases) => {
            if cases.is_empty() {
                return Err((
                    lines.of(span.start),
                    "a text needs at least one case".to_string(),
                ));
            }
            let whole = source.get(span.clone()).unwrap_or("");
            let mut out = Vec::new();
            for case in cases {
                // The case's place in the file: where its first line of words is.
                let first = case
                    .text
                    .lines()
                    .find(|l| !l.trim().is_empty())
                    .unwrap_or("");
                let at = whole.find(first).map_or(span.start, |i| span.start + i);
                let line = lines.of(at);
                let when = match case.when.as_deref().map(str::trim) {
                    None => Some(Vec::new()),
                    Some("otherwise") => None,
                    Some(w) => Some(
                        w.split(" and ")
                            .map(parse_condition)
                            .collect::<Result<Vec<_>, _>>()
                            .map_err(|m| (line, m))?,
                    ),
                };
                let t = template_at(source, lines, &case.text, at..at + first.len(), true)?;
                out.push((when, t));
            }
            Ok(Text { cases: out })
        }
    }
}

/// A block's text as its paragraphs: a blank line separates them, single newlines are
/// folded into spaces.
fn split_paragraphs(text: &str) -> impl Iterator<Item = String> + '_ {
    text.split("\n\n")
        .map(|p| p.split_whitespace().collect::<Vec<_>>().join(" "))
        .filter(|p| !p.is_empty())
}

/// The first `n` words of `text` (its whitespace folded), with … when there are more:
/// enough to recognise a paragraph by.
pub fn first_words(text: &str, n: usize) -> String {
    let words: Vec<&str> = text.split_whitespace().collect();
    let mut out = words.iter().take(n).copied().collect::<Vec<_>>().join(" ");
    if words.len() > n {
        out.push('…');
    }
    out
}

/// What a change of the parameters changed in a lesson, as the student reads it: each
/// live value whose printed form changed, and the paragraphs that came or went.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Changes {
    /// Each value that reads differently: the placeholder, before, after.
    pub values: Vec<(Field, String, String)>,
    /// Paragraphs shown now that were not before, filled in with the new values (those
    /// of one `[[paragraphs]]` entry together).
    pub shown: Vec<Vec<String>>,
    /// The first words of each paragraph no longer shown (with the old values).
    pub hidden: Vec<String>,
}

/// Words a gone paragraph is recognised by, in [`Changes::hidden`].
pub const OPENING_WORDS: usize = 8;

/// A parameter set and its curves, before or after a change.
pub type Wing<'a> = (&'a Analysis, &'a Curves);

/// A paragraph condition, possibly negated with `not `.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Condition {
    pub negated: bool,
    pub cond: Cond,
}

impl Condition {
    pub fn holds(&self, a: &Analysis, curves: &Curves) -> bool {
        self.cond.holds(a, curves) != self.negated
    }

    /// What a wing has when the condition holds, in words.
    pub fn words(&self) -> &'static str {
        self.cond.words(self.negated)
    }
}

/// Conditions in words, as a list: "some damping (b > 0), a spring (k > 0) and a drive".
pub fn in_words(conds: &[Condition]) -> String {
    let words: Vec<&str> = conds.iter().map(Condition::words).collect();
    match words.split_last() {
        None => String::new(),
        Some((last, [])) => (*last).to_string(),
        Some((last, rest)) => format!("{} and {last}", rest.join(", ")),
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Block {
    /// Shown only when every one of these holds (`when = "damped and not no_spring"`).
    pub when: Vec<Condition>,
    pub text: Template,
}

/// One stage of the derivation.
#[derive(Debug, Clone, PartialEq)]
pub struct Lesson {
    /// The file it came from, for messages.
    pub file: String,
    /// The stable name other parts link to (a practice topic opens its lesson by id):
    /// `id = "…"` in the file, or else the file's name without its number and `.toml`.
    pub id: String,
    pub title: String,
    pub blocks: Vec<Block>,
    pub figures: Vec<Figure>,
    pub try_this: Option<Text>,
    /// The prediction asked before the tutor changes the wing (`[checkpoint]`).
    pub checkpoint: Option<checkpoint::Checkpoint>,
}

impl Lesson {
    /// The paragraphs that hold for these parameters, filled in. A blank line inside a
    /// block's text separates paragraphs; single newlines are folded into spaces.
    pub fn paragraphs(&self, a: &Analysis, curves: &Curves) -> Vec<String> {
        let mut out = Vec::new();
        for block in &self.blocks {
            if !block.when.iter().all(|c| c.holds(a, curves)) {
                continue;
            }
            out.extend(split_paragraphs(&block.text.render(a, curves)));
        }
        out
    }

    /// What changes between `before` and `after`: the values in `first` (in their
    /// order), then every other value the lesson writes in the paragraphs shown either
    /// side and in its "Try this" (in the order it writes them), each once; and the
    /// paragraphs that appear or go.
    pub fn changes(&self, before: Wing, after: Wing, first: &[Field]) -> Changes {
        let shows = |b: &Block, (a, c): Wing| b.when.iter().all(|w| w.holds(a, c));
        let mut fields: Vec<Field> = Vec::new();
        let written = self
            .blocks
            .iter()
            .filter(|b| shows(b, before) || shows(b, after))
            .flat_map(|b| b.text.fields())
            .chain(self.try_this.iter().flat_map(Text::fields));
        for f in first.iter().copied().chain(written) {
            if !fields.contains(&f) {
                fields.push(f);
            }
        }
        let mut changes = Changes::default();
        for f in fields {
            let (old, new) = (f.value(before.0, before.1), f.value(after.0, after.1));
            if old != new {
                changes.values.push((f, old, new));
            }
        }
        for block in &self.blocks {
            match (shows(block, before), shows(block, after)) {
                (false, true) => {
                    let text = block.text.render(after.0, after.1);
                    changes.shown.push(split_paragraphs(&text).collect());
                }
                (true, false) => changes.hidden.push(first_words(
                    &block.text.render(before.0, before.1),
                    OPENING_WORDS,
                )),
                _ => {}
            }
        }
        changes
    }

    pub fn try_this(&self, a: &Analysis, curves: &Curves) -> Option<String> {
        self.try_this.as_ref().map(|t| {
            t.render(a, curves)
                .split_whitespace()
                .collect::<Vec<_>>()
                .join(" ")
        })
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLesson {
    id: Option<toml::Spanned<String>>,
    title: toml::Spanned<String>,
    paragraphs: toml::Spanned<Vec<RawBlock>>,
    #[serde(default)]
    figures: Vec<toml::Spanned<String>>,
    try_this: Option<toml::Spanned<RawText>>,
    checkpoint: Option<toml::Spanned<checkpoint::RawCheckpoint>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBlock {
    when: Option<toml::Spanned<String>>,
    text: toml::Spanned<String>,
}

/// Where each line of a source starts, so a byte offset's line is a binary search (a
/// count of newlines from the top for every paragraph made loading quadratic).
struct Lines {
    starts: Vec<usize>,
}

impl Lines {
    fn new(source: &str) -> Lines {
        let mut starts = vec![0];
        starts.extend(source.match_indices('\n').map(|(i, _)| i + 1));
        Lines { starts }
    }

    /// 1-based line of a byte offset.
    fn of(&self, offset: usize) -> usize {
        self.starts.partition_point(|&s| s <= offset).max(1)
    }
}

/// Parses one lesson file's text. `file` names it in errors.
pub fn parse(file: &str, source: &str) -> Result<Lesson, LessonError> {
    let err = |line: Option<usize>, message: String| LessonError {
        file: file.to_string(),
        line,
        message,
    };
    let lines = Lines::new(source);
    let line_of = |_: &str, offset: usize| lines.of(offset);
    let raw: RawLesson = toml::from_str(source).map_err(|e| {
        let line = e.span().map(|s| line_of(source, s.start));
        err(line, e.message().trim().to_string())
    })?;

    let id = match &raw.id {
        Some(id) => {
            let line = line_of(source, id.span().start);
            let text = id.get_ref().as_str();
            let fine = !text.is_empty()
                && text
                    .chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-' || c == '_');
            if !fine {
                return Err(err(
                    Some(line),
                    format!(
                        "the id \"{text}\" must be lower-case letters, digits, '-' or '_' (like \"complementary\")"
                    ),
                ));
            }
            text.to_string()
        }
        None => id_from_file(file),
    };
    let title_line = line_of(source, raw.title.span().start);
    let title = sanitize(raw.title.into_inner().trim());
    if title.is_empty() {
        return Err(err(Some(title_line), "the title is empty".to_string()));
    }
    if let Some(n) = longest_word(&title).filter(|&n| n > MAX_WORD) {
        return Err(err(Some(title_line), word_too_long(n)));
    }
    let para_line = line_of(source, raw.paragraphs.span().start);
    let raw_blocks = raw.paragraphs.into_inner();
    if raw_blocks.is_empty() {
        return Err(err(
            Some(para_line),
            "a lesson needs at least one paragraph".to_string(),
        ));
    }

    let mut blocks = Vec::with_capacity(raw_blocks.len());
    for rb in raw_blocks {
        let when = match rb.when {
            None => Vec::new(),
            Some(w) => {
                let line = line_of(source, w.span().start);
                w.get_ref()
                    .split(" and ")
                    .map(parse_condition)
                    .collect::<Result<Vec<_>, _>>()
                    .map_err(|m| err(Some(line), m))?
            }
        };
        let text = template(source, &lines, &rb.text).map_err(|(line, m)| err(Some(line), m))?;
        blocks.push(Block { when, text });
    }

    let mut figures = Vec::new();
    for f in raw.figures {
        let line = line_of(source, f.span().start);
        match Figure::from_name(f.get_ref().trim()) {
            Some(fig) => figures.push(fig),
            None => {
                return Err(err(
                    Some(line),
                    format!(
                        "unknown figure \"{}\" (known: {})",
                        f.get_ref(),
                        Figure::names().collect::<Vec<_>>().join(", ")
                    ),
                ));
            }
        }
    }

    let try_this = match raw.try_this {
        None => None,
        Some(t) => Some(text(source, &lines, &t).map_err(|(line, m)| err(Some(line), m))?),
    };

    let checkpoint = match raw.checkpoint {
        None => None,
        Some(c) => Some(
            checkpoint::build(source, &lines, c, blocks.len())
                .map_err(|(line, m)| err(Some(line), format!("[checkpoint]: {m}")))?,
        ),
    };

    Ok(Lesson {
        file: file.to_string(),
        id,
        title,
        blocks,
        figures,
        try_this,
        checkpoint,
    })
}

/// The id a file without `id = "…"` gets: its name without the folder, the `.toml` and a
/// leading number (`08-complementary.toml` is `complementary`).
fn id_from_file(file: &str) -> String {
    let name = file.rsplit(['/', '\\']).next().unwrap_or(file);
    let stem = name.strip_suffix(".toml").unwrap_or(name);
    let unnumbered = stem.trim_start_matches(|c: char| c.is_ascii_digit());
    match unnumbered.strip_prefix(['-', '_']) {
        Some(rest) if !rest.is_empty() && unnumbered.len() < stem.len() => rest.to_string(),
        _ => stem.to_string(),
    }
}

/// Refuses two lessons with the same id: a link to it would be ambiguous.
fn unique_ids(lessons: Vec<Lesson>) -> Result<Vec<Lesson>, LessonError> {
    for (i, lesson) in lessons.iter().enumerate() {
        if let Some(first) = lessons[..i].iter().find(|l| l.id == lesson.id) {
            return Err(LessonError {
                file: lesson.file.clone(),
                line: None,
                message: format!(
                    "the id \"{}\" is already the id of {}: give each lesson its own id = \"…\"",
                    lesson.id, first.file
                ),
            });
        }
    }
    Ok(lessons)
}

fn parse_condition(text: &str) -> Result<Condition, String> {
    let t = text.trim();
    let (negated, name) = match t.strip_prefix("not ") {
        Some(rest) => (true, rest.trim()),
        None => (false, t),
    };
    Cond::from_name(name)
        .map(|cond| Condition { negated, cond })
        .ok_or_else(|| {
            format!(
                "unknown condition \"{}\" (known: {}; any may start with \"not \", and \"and\" joins them)",
                name,
                Cond::names().collect::<Vec<_>>().join(", ")
            )
        })
}

/// The length in characters of the longest run of non-space characters, if any.
fn longest_word(s: &str) -> Option<usize> {
    s.split_whitespace().map(|w| w.chars().count()).max()
}

fn word_too_long(n: usize) -> String {
    format!(
        "a word of {n} characters; the longest a lesson may have is {MAX_WORD} (break it with a space)"
    )
}

/// Splits text into literal parts and checked placeholders, with control characters made
/// visible. Errors carry the line of the offending placeholder (or word) in the file.
fn template(
    source: &str,
    lines: &Lines,
    text: &toml::Spanned<String>,
) -> Result<Template, (usize, String)> {
    template_at(source, lines, text.get_ref(), text.span(), false)
}

/// [`template`] for the text `s` found at `span` of the source; `inner`: the span starts
/// at the words themselves, not at the string's opening quotes.
fn template_at(
    source: &str,
    lines: &Lines,
    s: &str,
    span: std::ops::Range<usize>,
    inner: bool,
) -> Result<Template, (usize, String)> {
    let start_line = lines.of(span.start);
    // A multi-line string that opens with `"""` and a newline drops that first newline.
    let raw = source.get(span).unwrap_or("");
    let skipped = usize::from(!inner && (raw.starts_with("\"\"\"\n") || raw.starts_with("'''\n")));
    // Lines are counted as the text is walked, once.
    let mut newlines = 0;
    let mut word = 0;
    let line_at = |newlines: usize| start_line + skipped + newlines;

    let mut parts = Vec::new();
    let mut literal = String::new();
    let mut chars = s.char_indices().peekable();
    while let Some((_, c)) = chars.next() {
        if c.is_whitespace() {
            word = 0;
            if c == '\n' {
                newlines += 1;
            }
        } else {
            word += 1;
            if word > MAX_WORD {
                let rest = chars
                    .clone()
                    .take_while(|(_, c)| !c.is_whitespace())
                    .count();
                return Err((line_at(newlines), word_too_long(word + rest)));
            }
        }
        match c {
            '{' if chars.peek().map(|&(_, n)| n) == Some('{') => {
                chars.next();
                literal.push('{');
            }
            '}' if chars.peek().map(|&(_, n)| n) == Some('}') => {
                chars.next();
                literal.push('}');
            }
            '{' => {
                let mut name = String::new();
                let mut closed = false;
                for (_, n) in chars.by_ref() {
                    if n == '}' {
                        closed = true;
                        break;
                    }
                    name.push(n);
                }
                if !closed {
                    return Err((
                        line_at(newlines),
                        "a '{' is never closed (write {{ for a literal brace)".to_string(),
                    ));
                }
                let field = Field::from_name(name.trim()).ok_or_else(|| {
                    (
                        line_at(newlines),
                        format!(
                            "unknown placeholder {{{}}} (see lessons/README.md for the list)",
                            name
                        ),
                    )
                })?;
                if !literal.is_empty() {
                    parts.push(Part::Text(std::mem::take(&mut literal)));
                }
                parts.push(Part::Field(field));
            }
            '}' => {
                return Err((
                    line_at(newlines),
                    "a '}' without a matching '{' (write }} for a literal brace)".to_string(),
                ));
            }
            _ => literal.push(c),
        }
    }
    if !literal.is_empty() {
        parts.push(Part::Text(literal));
    }
    for part in &mut parts {
        if let Part::Text(t) = part {
            *t = sanitize(t);
        }
    }
    Ok(Template { parts })
}

/// The lessons compiled into the binary, from the `lessons/` folder.
pub fn builtin() -> Result<Vec<Lesson>, LessonError> {
    let files: &[(&str, &str)] = &include!(concat!(env!("OUT_DIR"), "/lessons.rs"));
    let lessons = files
        .iter()
        .map(|(name, text)| {
            let file = format!("lessons/{name}");
            // The built-in lessons spell their ids out: links to them must not depend
            // on what the files are called.
            if !text.lines().any(|l| l.trim_start().starts_with("id =")) {
                return Err(LessonError {
                    file,
                    line: Some(1),
                    message: "a built-in lesson needs id = \"…\"".to_string(),
                });
            }
            parse(&file, text)
        })
        .collect::<Result<Vec<_>, _>>()?;
    let lessons = unique_ids(lessons)?;
    if lessons.is_empty() {
        return Err(LessonError {
            file: "lessons/".to_string(),
            line: None,
            message: "no lesson files were compiled in".to_string(),
        });
    }
    Ok(lessons)
}

/// The lessons from a teacher's folder `dir`, or the built-in set; the error says why
/// they cannot be used, naming the file and line at fault.
pub fn load(dir: Option<&Path>) -> Result<Vec<Lesson>, String> {
    match dir {
        Some(dir) => load_dir(dir),
        None => builtin(),
    }
    .map_err(|e| format!("cannot load the lessons: {e}"))
}

/// Every `*.toml` in `dir`, in name order. Only regular files are read (a FIFO or a
/// device is refused by name and never opened for a read that could block), each of at
/// most [`MAX_FILE`] bytes and [`MAX_FOLDER`] in all, and text that is not UTF-8 is
/// refused with the line it is on.
pub fn load_dir(dir: &Path) -> Result<Vec<Lesson>, LessonError> {
    let shown = dir.display().to_string();
    let folder_err = |message: String| LessonError {
        file: shown.clone(),
        line: None,
        message,
    };
    let mut paths = Vec::new();
    for entry in std::fs::read_dir(dir)
        .map_err(|e| folder_err(format!("cannot read the lesson folder: {e}")))?
    {
        let Ok(entry) = entry else { continue };
        let path = entry.path();
        if path.extension().is_some_and(|e| e == "toml") {
            if paths.len() == MAX_FILES {
                return Err(folder_err(format!(
                    "the folder has more than {MAX_FILES} .toml files"
                )));
            }
            paths.push(path);
        }
    }
    paths.sort();
    if paths.is_empty() {
        return Err(folder_err(
            "the folder has no .toml lesson files".to_string(),
        ));
    }
    let mut total = 0u64;
    let mut lessons = Vec::with_capacity(paths.len());
    for path in &paths {
        let name = path.display().to_string();
        let text = read_lesson_file(path, &mut total).map_err(|message| LessonError {
            file: name.clone(),
            line: None,
            message,
        })?;
        let text = match String::from_utf8(text) {
            Ok(t) => t,
            Err(e) => {
                let bytes = e.as_bytes();
                let at = e.utf8_error().valid_up_to();
                let line = bytes[..at].iter().filter(|&&b| b == b'\n').count() + 1;
                return Err(LessonError {
                    file: name,
                    line: Some(line),
                    message: "the file is not UTF-8 text here (save it as UTF-8)".to_string(),
                });
            }
        };
        lessons.push(parse(&name, &text)?);
    }
    unique_ids(lessons)
}

/// What kind of file `meta` is, in words, when it is not a regular file.
fn not_regular(meta: &std::fs::Metadata) -> Option<&'static str> {
    let t = meta.file_type();
    if t.is_file() {
        return None;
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
        if t.is_socket() {
            return Some("a socket");
        }
    }
    Some(if t.is_dir() {
        "a folder"
    } else {
        "not a regular file"
    })
}

/// Opens `path` for reading only if it is a regular file, without blocking on a FIFO or
/// a device even if one is swapped in after the check.
pub fn open_regular(path: &Path) -> Result<std::fs::File, String> {
    let meta = std::fs::metadata(path).map_err(|e| format!("cannot read the file: {e}"))?;
    if let Some(kind) = not_regular(&meta) {
        return Err(format!("{kind}, not a regular file: it is not read"));
    }
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NONBLOCK);
    }
    let file = options
        .open(path)
        .map_err(|e| format!("cannot read the file: {e}"))?;
    let meta = file
        .metadata()
        .map_err(|e| format!("cannot read the file: {e}"))?;
    if let Some(kind) = not_regular(&meta) {
        return Err(format!("{kind}, not a regular file: it is not read"));
    }
    Ok(file)
}

/// A lesson file's bytes, within [`MAX_FILE`] and what is left of [`MAX_FOLDER`].
fn read_lesson_file(path: &Path, total: &mut u64) -> Result<Vec<u8>, String> {
    use std::io::Read;
    let file = open_regular(path)?;
    let mut bytes = Vec::new();
    file.take(MAX_FILE + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("cannot read the file: {e}"))?;
    let n = bytes.len() as u64;
    if n > MAX_FILE {
        return Err(format!(
            "the file is larger than {} MiB, the most a lesson file may be",
            MAX_FILE >> 20
        ));
    }
    *total += n;
    if *total > MAX_FOLDER {
        return Err(format!(
            "the lesson files come to more than {} MiB, the most one folder may hold",
            MAX_FOLDER >> 20
        ));
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Params;

    fn a_and_curves() -> (Analysis, Curves) {
        let a = Analysis::new(&Params::airplane_w());
        let c = Curves::new(&a);
        (a, c)
    }

    #[test]
    fn fills_placeholders_and_conditions() {
        let src = r#"
title = "T"
figures = ["amplitude"]
try_this = "Raise b past {b}."

[[paragraphs]]
text = "ω_r = {omega_r} s⁻¹ and {{braces}}."

[[paragraphs]]
when = "unbounded"
text = "never shown for Airplane W"

[[paragraphs]]
when = "damped and undamped"
text = "never shown: no wing is both"

[[paragraphs]]
when = "damped and not unbounded"
text = """
first
line

second"""
"#;
        let lesson = parse("t.toml", src).unwrap();
        let (a, c) = a_and_curves();
        assert_eq!(
            lesson.paragraphs(&a, &c),
            vec!["ω_r = 2.646 s⁻¹ and {braces}.", "first line", "second"]
        );
        assert_eq!(lesson.try_this(&a, &c).unwrap(), "Raise b past 1800.");
        assert_eq!(lesson.figures, vec![Figure::Amplitude]);
    }

    #[test]
    fn ids_are_given_or_come_from_the_file_name_and_are_unique() {
        let body = "title = \"T\"\n[[paragraphs]]\ntext = \"x\"\n";
        assert_eq!(
            parse("d/07-complementary.toml", body).unwrap().id,
            "complementary"
        );
        assert_eq!(parse("d/notes.toml", body).unwrap().id, "notes");
        let given = format!("id = \"roots-2\"\n{body}");
        assert_eq!(parse("d/01-x.toml", &given).unwrap().id, "roots-2");
        let bad = parse("d/01-x.toml", &format!("id = \"Two Words\"\n{body}")).unwrap_err();
        assert_eq!(bad.line, Some(1));
        assert!(bad.message.contains("lower-case"), "{bad}");
        let twice = vec![
            parse("d/01-a.toml", &given).unwrap(),
            parse("d/02-b.toml", &given).unwrap(),
        ];
        let e = unique_ids(twice).unwrap_err();
        assert_eq!(e.file, "d/02-b.toml");
        assert!(e.message.contains("d/01-a.toml"), "{e}");
    }

    #[test]
    fn every_built_in_lesson_spells_out_a_distinct_id() {
        let lessons = builtin().unwrap();
        for l in &lessons {
            let source = std::fs::read_to_string(
                std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(&l.file),
            )
            .unwrap();
            assert!(source.contains(&format!("id = \"{}\"", l.id)), "{}", l.file);
        }
        let mut ids: Vec<&str> = lessons.iter().map(|l| l.id.as_str()).collect();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), lessons.len());
    }

    #[test]
    fn the_format_guide_lists_every_name_the_loader_accepts() {
        let guide = include_str!("../../lessons/README.md");
        let names = Field::names().chain(Cond::names()).chain(Figure::names());
        for name in names {
            assert!(
                guide.contains(&format!("`{name}`")),
                "{name} is not documented"
            );
        }
    }

    #[test]
    fn new_placeholders_for_airplane_w() {
        let (a, c) = a_and_curves();
        let v = |n: &str| Field::from_name(n).unwrap().value(&a, &c);
        assert_eq!(v("b_critical"), "5400");
        assert_eq!(v("A0"), "0.2222");
        assert_eq!(v("phase_delay"), "0.4571");
    }

    #[test]
    fn errors_name_file_and_line() {
        let cases = [
            (
                "title = \"T\"\n[[paragraphs]]\ntext = \"\"\"\nok\n{omgea}\"\"\"\n",
                5,
                "unknown placeholder {omgea}",
            ),
            (
                "title = \"T\"\n[[paragraphs]]\nwhen = \"sometimes\"\ntext = \"x\"\n",
                3,
                "unknown condition",
            ),
            (
                "title = \"T\"\nfigures = [\"wing\",\n \"pie\"]\n[[paragraphs]]\ntext = \"x\"\n",
                3,
                "unknown figure",
            ),
            (
                "title = \"T\"\n[[paragraphs]]\ntext = \"x\"\ncolour = 1\n",
                4,
                "colour",
            ),
            ("title = \"T\n", 1, ""),
            (
                "title = \"T\"\n[[paragraphs]]\ntext = \"a { b\"\n",
                3,
                "never closed",
            ),
            (
                "title = \"T\"\n[[paragraphs]]\ntext = \"a } b\"\n",
                3,
                "without a matching",
            ),
            (
                "title = \"  \"\n[[paragraphs]]\ntext = \"x\"\n",
                1,
                "title is empty",
            ),
        ];
        for (src, line, needle) in cases {
            let e = parse("bad.toml", src).unwrap_err();
            assert_eq!(e.file, "bad.toml");
            assert_eq!(e.line, Some(line), "{src:?} → {e}");
            assert!(e.message.contains(needle), "{e}");
            assert!(e.to_string().starts_with(&format!("bad.toml:{line}:")));
        }
        let missing = parse("m.toml", "title = \"T\"\n").unwrap_err();
        assert!(missing.message.contains("paragraphs"), "{missing}");
    }
}
