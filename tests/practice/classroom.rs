//! The questions exported to an LMS: every topic written as GIFT and as Moodle XML, each
//! file read back by a parser here (GIFT by a reader written from its rules, Moodle XML
//! by roxmltree), and each answer and tolerance that comes back checked against the
//! question and against the tutor's own marking at the tolerance's edges.

use resonance::practice::command::classroom::export::{self, Format};
use resonance::practice::command::classroom::items::{self, Tally};
use resonance::practice::command::classroom::{gift, moodle};
use resonance::practice::{Answer, AnswerKind, Question, Rng, Topic, Verdict, question_on};
use resonance::text::typeset;

// ---------------------------------------------------------------------------------------
// A GIFT reader, from the format's rules: `//` comment lines, questions separated by blank
// lines, `::name::`, an optional `[format]`, the text, then `{answers}`; a backslash takes
// the next character as it is (`\n` is a line break).

#[derive(Debug, Clone, PartialEq)]
struct GiftNumber {
    weight: f64,
    value: String,
    tolerance: String,
    feedback: String,
}

#[derive(Debug, Clone, PartialEq)]
enum GiftAnswers {
    Numerical(Vec<GiftNumber>),
    /// (right, text, feedback)
    Choice(Vec<(bool, String, String)>),
    Short(Vec<String>),
}

#[derive(Debug, Clone, PartialEq)]
struct GiftQuestion {
    name: String,
    format: String,
    text: String,
    answers: GiftAnswers,
    general_feedback: String,
}

#[derive(Debug, Default)]
struct GiftFile {
    comments: Vec<String>,
    categories: Vec<String>,
    questions: Vec<GiftQuestion>,
}

/// Characters with whether each was escaped.
fn tokens(s: &str) -> Vec<(char, bool)> {
    let mut out = Vec::new();
    let mut chars = s.chars();
    while let Some(c) = chars.next() {
        if c == '\\' {
            match chars.next() {
                Some('n') => out.push(('\n', true)),
                Some(next) => out.push((next, true)),
                None => panic!("a backslash ends {s:?}"),
            }
        } else {
            out.push((c, false));
        }
    }
    out
}

fn text_of(t: &[(char, bool)]) -> String {
    t.iter().map(|(c, _)| *c).collect()
}

/// Where the unescaped `pat` starts in `t`, from `from`.
fn find(t: &[(char, bool)], pat: &str, from: usize) -> Option<usize> {
    let p: Vec<char> = pat.chars().collect();
    (from..t.len().saturating_sub(p.len() - 1))
        .find(|&i| p.iter().enumerate().all(|(k, &c)| t[i + k] == (c, false)))
}

/// `t` split before each unescaped character of `marks`, with the mark.
fn split_marks(t: &[(char, bool)], marks: &[char]) -> Vec<(char, Vec<(char, bool)>)> {
    let mut out: Vec<(char, Vec<(char, bool)>)> = Vec::new();
    for &(c, esc) in t {
        if !esc && marks.contains(&c) {
            out.push((c, Vec::new()));
        } else if let Some(last) = out.last_mut() {
            last.1.push((c, esc));
        } else {
            assert!(c.is_whitespace(), "text before the first answer: {c:?}");
        }
    }
    out
}

/// An answer and its feedback (after an unescaped `#`).
fn with_feedback(t: &[(char, bool)]) -> (String, String) {
    match find(t, "#", 0) {
        Some(i) => (
            text_of(&t[..i]).trim().to_string(),
            text_of(&t[i + 1..]).trim().to_string(),
        ),
        None => (text_of(t).trim().to_string(), String::new()),
    }
}

fn read_gift(file: &str) -> GiftFile {
    let mut out = GiftFile::default();
    let mut blocks: Vec<String> = vec![String::new()];
    for line in file.lines() {
        let trimmed = line.trim();
        if let Some(c) = trimmed.strip_prefix("//") {
            out.comments.push(c.trim().to_string());
        } else if let Some(c) = trimmed.strip_prefix("$CATEGORY:") {
            out.categories.push(c.trim().to_string());
        } else if trimmed.is_empty() {
            blocks.push(String::new());
        } else if let Some(b) = blocks.last_mut() {
            b.push_str(line);
            b.push('\n');
        }
    }
    for block in blocks.iter().filter(|b| !b.trim().is_empty()) {
        let t = tokens(block.trim());
        assert_eq!(
            find(&t, "::", 0),
            Some(0),
            "a question starts with its name: {block}"
        );
        let end = find(&t, "::", 2).expect("the name ends with ::");
        let name = text_of(&t[2..end]);
        let mut at = end + 2;
        let mut format = String::new();
        if t.get(at) == Some(&('[', false)) {
            let close = find(&t, "]", at).expect("a format ends with ]");
            format = text_of(&t[at + 1..close]);
            at = close + 1;
        }
        let open = find(&t, "{", at).expect("an answer block");
        let close = find(&t, "}", open).expect("the answer block ends");
        assert!(
            text_of(&t[close + 1..]).trim().is_empty(),
            "nothing after the answers: {block}"
        );
        let text = text_of(&t[at..open]).trim().to_string();
        let mut body = &t[open + 1..close];
        let mut general_feedback = String::new();
        if let Some(g) = find(body, "####", 0) {
            general_feedback = text_of(&body[g + 4..]).trim().to_string();
            body = &body[..g];
        }
        let first = body.iter().position(|(c, _)| !c.is_whitespace());
        let answers = if first.is_some_and(|i| body[i] == ('#', false)) {
            let rest = &body[first.unwrap_or(0) + 1..];
            let list = split_marks(rest, &['='])
                .into_iter()
                .map(|(_, a)| {
                    let (answer, feedback) = with_feedback(&a);
                    let (weight, answer) = match answer.strip_prefix('%') {
                        Some(r) => {
                            let (w, a) = r.split_once('%').expect("a weight ends with %");
                            (w.parse::<f64>().expect("a weight"), a.to_string())
                        }
                        None => (100.0, answer),
                    };
                    let (value, tolerance) = answer
                        .split_once(':')
                        .expect("a numeric answer is value:tolerance");
                    GiftNumber {
                        weight,
                        value: value.to_string(),
                        tolerance: tolerance.to_string(),
                        feedback,
                    }
                })
                .collect();
            GiftAnswers::Numerical(list)
        } else {
            let parts = split_marks(body, &['=', '~']);
            if parts.iter().any(|(m, _)| *m == '~') {
                GiftAnswers::Choice(
                    parts
                        .into_iter()
                        .map(|(m, a)| {
                            let (text, feedback) = with_feedback(&a);
                            (m == '=', text, feedback)
                        })
                        .collect(),
                )
            } else {
                GiftAnswers::Short(
                    parts
                        .into_iter()
                        .map(|(_, a)| with_feedback(&a).0)
                        .collect(),
                )
            }
        };
        out.questions.push(GiftQuestion {
            name,
            format,
            text,
            answers,
            general_feedback,
        });
    }
    out
}

// ---------------------------------------------------------------------------------------
// Moodle XML read with roxmltree.

#[derive(Debug, Clone, PartialEq)]
struct XmlAnswer {
    fraction: String,
    text: String,
    tolerance: Option<String>,
    feedback: String,
}

#[derive(Debug, Clone, PartialEq)]
struct XmlQuestion {
    kind: String,
    name: String,
    text_format: String,
    text: String,
    general_feedback: String,
    answers: Vec<XmlAnswer>,
    /// Other child elements and their text, in order.
    fields: Vec<(String, String)>,
}

fn child<'a, 'i>(n: roxmltree::Node<'a, 'i>, tag: &str) -> roxmltree::Node<'a, 'i> {
    n.children()
        .find(|c| c.has_tag_name(tag))
        .unwrap_or_else(|| panic!("<{}> has no <{tag}>", n.tag_name().name()))
}

/// The text of `<tag><text>…</text></tag>`, CDATA and all.
fn text_in(n: roxmltree::Node, tag: &str) -> String {
    let t = child(child(n, tag), "text");
    t.children()
        .filter(|c| c.is_text())
        .filter_map(|c| c.text())
        .collect()
}

fn read_xml(file: &str) -> (Vec<XmlQuestion>, Vec<String>, Vec<String>) {
    let doc = roxmltree::Document::parse(file).expect("well-formed XML");
    let quiz = doc.root_element();
    assert_eq!(quiz.tag_name().name(), "quiz");
    let mut questions = Vec::new();
    let mut comments = Vec::new();
    let mut categories = Vec::new();
    for n in quiz.children() {
        if n.is_comment() {
            comments.push(n.text().unwrap_or("").trim().to_string());
            continue;
        }
        if !n.is_element() {
            assert!(n.text().unwrap_or("").trim().is_empty());
            continue;
        }
        assert_eq!(n.tag_name().name(), "question");
        let kind = n
            .attribute("type")
            .expect("a question has a type")
            .to_string();
        if kind == "category" {
            categories.push(text_in(n, "category"));
            continue;
        }
        let qt = child(n, "questiontext");
        let answers = n
            .children()
            .filter(|c| c.has_tag_name("answer"))
            .map(|a| XmlAnswer {
                fraction: a.attribute("fraction").expect("a fraction").to_string(),
                text: child(a, "text").text().unwrap_or("").to_string(),
                tolerance: a
                    .children()
                    .find(|c| c.has_tag_name("tolerance"))
                    .map(|t| t.text().unwrap_or("").to_string()),
                feedback: text_in(a, "feedback"),
            })
            .collect();
        let fields = n
            .children()
            .filter(|c| {
                c.is_element()
                    && !["name", "questiontext", "generalfeedback", "answer"]
                        .contains(&c.tag_name().name())
            })
            .map(|c| {
                (
                    c.tag_name().name().to_string(),
                    c.text().unwrap_or("").to_string(),
                )
            })
            .collect();
        questions.push(XmlQuestion {
            kind,
            name: text_in(n, "name"),
            text_format: qt.attribute("format").unwrap_or("").to_string(),
            text: text_in(n, "questiontext"),
            general_feedback: text_in(n, "generalfeedback"),
            answers,
            fields,
        });
    }
    (questions, comments, categories)
}

/// The Cloze sub-questions in a question's text: (weight, type, answers).
fn cloze_blanks(html: &str) -> Vec<(u32, String, Vec<String>)> {
    let mut out = Vec::new();
    let mut rest = html;
    while let Some(open) = rest.find('{') {
        let close = rest[open..].find('}').expect("a sub-question ends") + open;
        let inner = &rest[open + 1..close];
        let mut parts = inner.splitn(3, ':');
        let weight = parts.next().and_then(|w| w.parse().ok()).expect("a weight");
        let kind = parts.next().expect("a type").to_string();
        let answers = parts
            .next()
            .expect("answers")
            .split('~')
            .map(str::to_string)
            .collect();
        out.push((weight, kind, answers));
        rest = &rest[close + 1..];
    }
    out
}

// ---------------------------------------------------------------------------------------

fn num(s: &str) -> f64 {
    s.parse::<f64>()
        .unwrap_or_else(|_| panic!("not a plain number: {s:?}"))
}

/// Several questions on `topic`, so that every form of it comes up.
fn sample(topic: Topic) -> Vec<Question> {
    (0..24)
        .map(|i| question_on(topic, &mut Rng::for_item(0xC1A55, i)))
        .collect()
}

/// The tutor's verdict on `x` typed as a plain number.
fn verdict(q: &Question, typed: &str) -> Option<Verdict> {
    q.check(typed).ok().map(|m| m.verdict)
}

/// What the LMS says is right comes back as the question's exact answer with the tutor's
/// 0.5% band around it, and the tutor agrees at the band's edges: just inside is right,
/// just outside is not.
fn check_band(q: &Question, value: f64, tolerance: f64, exact: f64, scale: f64, what: &str) {
    assert!(
        (value - exact).abs() <= 1e-5 * exact.abs().max(1e-9),
        "{what}: {value} for {exact}\n{}",
        q.prompt
    );
    let band = 0.005 * if scale > 0.0 { scale } else { 1.0 };
    assert!(
        (tolerance - band).abs() <= 0.01 * band,
        "{what}: tolerance {tolerance}, the tutor's band {band}"
    );
}

fn the_number(q: &Question) -> Option<f64> {
    match &q.answer {
        Answer::Numbers(v) if v.len() == 1 => Some(v[0]),
        _ => None,
    }
}

#[test]
fn every_topic_exports_to_both_formats_and_each_answer_comes_back_as_written() {
    let seed = 77;
    for topic in Topic::ALL {
        if topic.is_structured() {
            // Asked in parts: see the next test.
            continue;
        }
        let questions = sample(topic);
        let list = items::items(seed, &questions);
        let count = questions.len();
        let gift_file = read_gift(&gift::write(seed, count, &list));
        let (xml, xml_comments, categories) = read_xml(&moodle::write(seed, count, &list));
        assert_eq!(
            gift_file.categories,
            [format!("$course$/top/resonance/seed {seed}")]
        );
        assert_eq!(categories, [format!("$course$/top/resonance/seed {seed}")]);
        let tally = Tally::of(&list);
        let mut left_out = 0;
        for (i, q) in questions.iter().enumerate() {
            let n = i + 1;
            let name = format!("Q{n:02} {}, seed {seed}", topic.label());
            let g: Vec<&GiftQuestion> = gift_file
                .questions
                .iter()
                .filter(|g| {
                    g.name == name
                        || (g.name.starts_with(&format!("Q{n:02}"))
                            && g.name
                                .ends_with(&format!(" {}, seed {seed}", topic.label()))
                            && g.name.len() == name.len() + 1)
                })
                .collect();
            let x: Vec<&XmlQuestion> = xml.iter().filter(|x| x.name == name).collect();
            let note = format!("Question {n} ({}) is left out", topic.label());
            if q.kind() == AnswerKind::Function {
                // Left out of both, with a comment naming it, and counted.
                assert!(g.is_empty() && x.is_empty(), "{name} was exported");
                assert!(gift_file.comments.iter().any(|c| c.starts_with(&note)));
                assert!(xml_comments.iter().any(|c| c.starts_with(&note)));
                left_out += 1;
                continue;
            }
            assert_eq!(x.len(), 1, "{name} once in the Moodle XML");
            let x = x[0];
            assert_eq!(x.text_format, "html");
            assert!(!g.is_empty(), "{name} in the GIFT");
            for gq in &g {
                assert_eq!(gq.format, "plain");
                // The text is the worksheet's question, as it is.
                assert!(gq.text.starts_with(&typeset(&q.prompt)), "{}", gq.text);
                assert_eq!(gq.general_feedback, typeset(&q.solution));
            }
            assert!(x.text.starts_with("<p>"), "{}", x.text);
            check_one(q, &g, x);
        }
        assert_eq!(tally.left_out.len(), left_out, "{topic:?}");
        assert_eq!(tally.exported + left_out, questions.len());
    }
}

/// One question's answers in both files against the question itself.
fn check_one(q: &Question, g: &[&GiftQuestion], x: &XmlQuestion) {
    match (q.kind(), &q.answer) {
        (AnswerKind::Case, Answer::Category(right)) => {
            assert_eq!(x.kind, "multichoice");
            assert!(x.fields.contains(&("single".into(), "true".into())));
            let GiftAnswers::Choice(choices) = &g[0].answers else {
                panic!("{:?}", g[0])
            };
            let texts: Vec<&str> = choices.iter().map(|(_, t, _)| t.as_str()).collect();
            assert_eq!(
                texts,
                ["undamped", "underdamped", "critically damped", "overdamped"]
            );
            let xml_texts: Vec<&str> = x.answers.iter().map(|a| a.text.as_str()).collect();
            assert_eq!(xml_texts, texts);
            for ((is_right, text, _), a) in choices.iter().zip(&x.answers) {
                // Every choice is one the tutor reads, and it marks the same one right.
                let tutor = verdict(q, text);
                assert!(tutor.is_some(), "the tutor cannot read {text}");
                assert_eq!(*is_right, tutor == Some(Verdict::Right), "{text}");
                assert_eq!(*is_right, text == right.label());
                assert_eq!(a.fraction, if *is_right { "100" } else { "0" });
            }
        }
        (AnswerKind::RealOrNone, Answer::Category(_)) => {
            assert_eq!(x.kind, "shortanswer");
            let GiftAnswers::Short(words) = &g[0].answers else {
                panic!("{:?}", g[0])
            };
            for w in words {
                assert_eq!(verdict(q, w), Some(Verdict::Right), "{w}");
            }
            let xml_words: Vec<&str> = x.answers.iter().map(|a| a.text.as_str()).collect();
            assert_eq!(xml_words, *words);
            assert!(x.answers.iter().all(|a| a.fraction == "100"));
        }
        (AnswerKind::Pair | AnswerKind::Roots, Answer::Numbers(v)) if !q.repeated_root_like() => {
            check_parts(q, v, g, x)
        }
        _ => {
            let exact = the_number(q)
                .or_else(|| match &q.answer {
                    // A double root: one number.
                    Answer::Numbers(v) if v.len() == 4 => Some(v[0]),
                    _ => None,
                })
                .unwrap_or_else(|| panic!("{:?}", q.answer));
            let scale = match &q.answer {
                Answer::Numbers(v) if v.len() == 4 => v[0].hypot(v[1]),
                _ => exact.abs(),
            };
            assert_eq!(x.kind, "numerical");
            let GiftAnswers::Numerical(gift) = &g[0].answers else {
                panic!("{:?}", g[0])
            };
            assert_eq!(gift.len(), x.answers.len());
            for (ga, xa) in gift.iter().zip(&x.answers) {
                // The same answers, written the same, in both.
                assert_eq!(Some(&ga.tolerance), xa.tolerance.as_ref());
                assert_eq!(ga.value, xa.text);
                assert_eq!(format!("{}", ga.weight), xa.fraction);
                let html = xa.feedback.replace("<p>", "").replace("</p>", "");
                let html = html
                    .replace("&lt;", "<")
                    .replace("&gt;", ">")
                    .replace("&amp;", "&");
                assert_eq!(ga.feedback, html);
            }
            assert_eq!(gift[0].weight, 100.0);
            let (v, t) = (num(&gift[0].value), num(&gift[0].tolerance));
            check_band(q, v, t, exact, scale, "the answer");
            if q.answer.is_numbers_of(1) {
                let typed = |x: f64| format!("{x}");
                assert_eq!(verdict(q, &typed(v + 0.98 * t)), Some(Verdict::Right));
                assert_eq!(verdict(q, &typed(v - 0.98 * t)), Some(Verdict::Right));
                assert_ne!(verdict(q, &typed(v + 1.1 * t)), Some(Verdict::Right));
                assert_ne!(verdict(q, &typed(v - 1.1 * t)), Some(Verdict::Right));
            }
            // The wrong answers are the question's traps, each named with its feedback.
            for w in gift.iter().skip(1) {
                assert_eq!(w.weight, 0.0);
                let value = num(&w.value);
                let trap = q
                    .traps
                    .iter()
                    .find(|t| matches!(&t.answer, Answer::Numbers(a) if a.len() == 1 && (a[0] - value).abs() <= 1e-5 * a[0].abs()))
                    .unwrap_or_else(|| panic!("{value} is no trap of {}", q.prompt));
                // The first trap of that value speaks for it, as the tutor's marking does.
                assert!(
                    w.feedback.starts_with(&typeset(&trap.explanation)),
                    "{}",
                    w.feedback
                );
                assert_ne!(verdict(q, &w.value), Some(Verdict::Right));
            }
            assert!(x.fields.contains(&("showunits".into(), "3".into())));
        }
    }
}

/// A question with two values: a Cloze question in Moodle XML, one GIFT question each.
fn check_parts(q: &Question, v: &[f64], g: &[&GiftQuestion], x: &XmlQuestion) {
    assert_eq!(x.kind, "cloze");
    let blanks = cloze_blanks(&x.text);
    assert_eq!(blanks.len(), 2, "{}", x.text);
    assert_eq!(g.len(), 2, "one GIFT question per value");
    // The exact values each part stands for, and the scale of its band.
    let (exact, scales): (Vec<f64>, Vec<f64>) = match q.kind() {
        AnswerKind::Roots if v[1] != 0.0 => {
            let size = v[0].hypot(v[1]);
            (vec![v[0], v[1].abs()], vec![size, size])
        }
        AnswerKind::Roots => {
            let (hi, lo) = (v[0].max(v[2]), v[0].min(v[2]));
            (vec![hi, lo], vec![hi.abs(), lo.abs()])
        }
        _ if matches!(q.topic, Topic::Constants | Topic::TrialCoefficients) => {
            let floor = 0.1 * v[0].abs().max(v[1].abs());
            (v.to_vec(), v.iter().map(|c| c.abs().max(floor)).collect())
        }
        _ => (v.to_vec(), v.iter().map(|c| c.abs()).collect()),
    };
    for (i, ((weight, kind, answers), gq)) in blanks.iter().zip(g).enumerate() {
        assert_eq!((*weight, kind.as_str()), (1, "NUMERICAL"));
        let GiftAnswers::Numerical(gift) = &gq.answers else {
            panic!("{gq:?}")
        };
        let written: Vec<String> = gift
            .iter()
            .map(|a| format!("={}:{}", a.value, a.tolerance))
            .collect();
        assert_eq!(&written, answers, "the same answers in both files");
        let (value, tol) = answers[0]
            .trim_start_matches('=')
            .split_once(':')
            .expect("value:tolerance");
        check_band(
            q,
            num(value),
            num(tol),
            exact[i],
            scales[i],
            &format!("part {i}"),
        );
        // A second right answer is the one worked from the prompt's rounded numbers.
        if answers.len() > 1 {
            let Some(Answer::Numbers(p)) = q.printed_working() else {
                panic!("a second answer with no printed working: {answers:?}")
            };
            let (value, _) = answers[1].trim_start_matches('=').split_once(':').unwrap();
            assert!((num(value) - p[i]).abs() <= 1e-5 * p[i].abs().max(1e-9));
        }
    }
    // The tutor takes the values as the LMS does: each just inside its band is right.
    let one_right = |i: usize| {
        let (value, tol) = blanks[i].2[0]
            .trim_start_matches('=')
            .split_once(':')
            .map(|(a, b)| (num(a), num(b)))
            .unwrap();
        (value, tol)
    };
    let ((v0, t0), (v1, t1)) = (one_right(0), one_right(1));
    if blanks.iter().all(|b| b.2.len() == 1) {
        let typed = match q.kind() {
            AnswerKind::Roots if v[1] != 0.0 => {
                format!("{} ± {}i", v0 + 0.98 * t0, v1)
            }
            _ => format!("{}, {}", v0 + 0.98 * t0, v1 - 0.98 * t1),
        };
        assert_eq!(verdict(q, &typed), Some(Verdict::Right), "{typed}");
        // Just outside; not for constants with a printed working, whose own band (within
        // the tolerance of the exact one) may hold it.
        let typed = match q.kind() {
            AnswerKind::Roots if v[1] != 0.0 => format!("{} ± {}i", v0, v1 + 1.1 * t1),
            _ => format!("{}, {}", v0, v1 + 1.1 * t1),
        };
        if q.printed_working().is_none() {
            assert_ne!(verdict(q, &typed), Some(Verdict::Right), "{typed}");
        }
    }
}

trait Shapes {
    fn repeated_root_like(&self) -> bool;
}

impl Shapes for Question {
    /// Two roots that are one: exported as one number.
    fn repeated_root_like(&self) -> bool {
        matches!(&self.answer, Answer::Numbers(v) if v.len() == 4 && v[0] == v[2] && v[1] == v[3])
    }
}

trait NumbersOf {
    fn is_numbers_of(&self, n: usize) -> bool;
}

impl NumbersOf for Answer {
    fn is_numbers_of(&self, n: usize) -> bool {
        matches!(self, Answer::Numbers(v) if v.len() == n)
    }
}

#[test]
fn the_moodle_xml_is_moodle_s_question_format_element_by_element() {
    let (text, tally) = export::export(42, 34, Format::MoodleXml);
    let list = items::items_of_set(42, &resonance::practice::families::set::items(42, 34));
    let (questions, comments, _) = read_xml(&text);
    assert_eq!(questions.len(), tally.exported);
    // The heading, each question left out, each note on a question in parts, each part
    // left out.
    let notes = list.iter().filter(|i| i.note.is_some()).count();
    assert!(notes > 0, "the set has questions in parts");
    assert_eq!(
        comments.len(),
        1 + tally.left_out.len() + notes + tally.parts_left_out.len(),
        "{comments:#?}"
    );
    for q in &questions {
        assert!(q.name.contains("seed 42"), "{}", q.name);
        assert_eq!(q.text_format, "html");
        assert!(!q.general_feedback.is_empty());
        let field = |name: &str| {
            q.fields
                .iter()
                .find(|(n, _)| n == name)
                .map(|(_, v)| v.as_str())
        };
        assert_eq!(field("hidden"), Some("0"));
        assert_eq!(field("penalty"), Some("0.3333333"));
        match q.kind.as_str() {
            "numerical" => {
                assert_eq!(field("defaultgrade"), Some("1"));
                assert_eq!(q.answers[0].fraction, "100");
                for a in &q.answers {
                    let t = num(a.tolerance.as_deref().expect("a tolerance"));
                    assert!(t > 0.0 && num(&a.text).is_finite());
                }
                assert_eq!(q.answers.iter().filter(|a| a.fraction == "100").count(), 1);
                assert_eq!(field("showunits"), Some("3"));
            }
            "multichoice" => {
                assert_eq!(field("single"), Some("true"));
                assert_eq!(q.answers.len(), 4);
                assert_eq!(q.answers.iter().filter(|a| a.fraction == "100").count(), 1);
                assert!(q.answers.iter().all(|a| a.tolerance.is_none()));
            }
            "shortanswer" => assert_eq!(field("usecase"), Some("0")),
            "cloze" => {
                assert!(q.answers.is_empty());
                let blanks = cloze_blanks(&q.text);
                assert!(blanks.len() >= 2, "{}", q.text);
                assert!(blanks.iter().all(|(w, k, _)| {
                    *w >= 1 && ["NUMERICAL", "MULTICHOICE", "SHORTANSWER"].contains(&k.as_str())
                }));
            }
            other => panic!("a question of type {other}"),
        }
        // An empty feedback is empty, not a line break and spaces.
        for a in &q.answers {
            assert_eq!(a.feedback.trim(), a.feedback);
        }
    }
}

#[test]
fn the_gift_text_comes_back_as_the_question_and_its_instruction() {
    let seed = 9;
    let questions = resonance::practice::questions(seed, 26);
    let list = items::items(seed, &questions);
    let file = read_gift(&gift::write(seed, 26, &list));
    for item in &list {
        let Some(g) = file.questions.iter().find(|g| g.name == item.name) else {
            continue;
        };
        assert_eq!(g.text, format!("{}\n{}", item.stem, item.instruction));
    }
    // A GIFT file parses whole: every exported question is there.
    let parts: usize = list
        .iter()
        .map(|i| match &i.body {
            items::Body::Parts(p) => p.len(),
            items::Body::LeftOut(_) => 0,
            _ => 1,
        })
        .sum();
    assert_eq!(file.questions.len(), parts);
}

#[test]
fn numbers_are_written_in_plain_decimals() {
    assert_eq!(items::decimal(0.0000639123, 3), "0.0000639");
    assert_eq!(items::decimal(135000.0, 6), "135000");
    assert_eq!(items::decimal(1234567.0, 3), "1230000");
    assert_eq!(items::decimal(-0.4, 6), "-0.4");
    assert_eq!(items::decimal(2.6457513110645907, 6), "2.64575");
    assert_eq!(items::decimal(0.0, 6), "0");
}

/// One exported file of each format, read by eye: seed 42's first twelve questions hold
/// a choice, numbers with their traps, a pair and a pair of roots (Cloze), and two
/// functions of t (left out).
#[test]
fn snapshot_one_export_of_each_format() {
    let (gift_text, _) = export::export(42, 12, Format::Gift);
    let (xml_text, _) = export::export(42, 12, Format::MoodleXml);
    insta::with_settings!({snapshot_path => "../../snapshots", prepend_module_to_snapshot => false, omit_expression => true}, {
        insta::assert_snapshot!("export_seed42_gift", gift_text);
        insta::assert_snapshot!("export_seed42_moodle_xml", xml_text);
    });
}

/// Every topic asked in parts exports as one Cloze question with a blank per value the
/// LMS can mark, each weighted by its part's marks and carrying the part's key and the
/// tutor's band; a part whose answer is a function of t is left out, named in a comment
/// of both files; GIFT has one question per blank with the same answers.
#[test]
fn every_question_in_parts_is_one_cloze_question_with_a_blank_per_value() {
    use resonance::practice::families::set::item_on;
    use resonance::practice::structured::Rule;
    let seed = 31;
    let structured: Vec<Topic> = Topic::ALL
        .into_iter()
        .filter(|t| t.is_structured())
        .collect();
    assert!(!structured.is_empty());
    for topic in structured {
        let set: Vec<_> = (0..6)
            .map(|i| item_on(topic, &mut Rng::for_item(0xC1A55, i)))
            .collect();
        let list = items::items_of_set(seed, &set);
        let gift_file = read_gift(&gift::write(seed, set.len(), &list));
        let (xml, xml_comments, _) = read_xml(&moodle::write(seed, set.len(), &list));
        for (i, it) in set.iter().enumerate() {
            let n = i + 1;
            let s = it.as_structured().expect("a question in parts");
            let name = format!("Q{n:02} {}, seed {seed}", topic.label());
            let x = xml
                .iter()
                .find(|x| x.name == name)
                .expect("in the Moodle XML");
            assert_eq!(x.kind, "cloze");
            let blanks = cloze_blanks(&x.text);
            let gift_parts: Vec<&GiftQuestion> = gift_file
                .questions
                .iter()
                .filter(|g| g.name.starts_with(&format!("Q{n:02}")))
                .collect();
            assert_eq!(
                gift_parts.len(),
                blanks.len(),
                "{name}: one GIFT question per blank"
            );
            let mut k = 0;
            let mut weights = 0;
            let mut left_out_marks = 0;
            for p in &s.parts {
                let note = format!("Part {n}{} of question {n}", p.label);
                if p.question.kind() == AnswerKind::Function {
                    assert!(
                        gift_file.comments.iter().any(|c| c.starts_with(&note)),
                        "{note}"
                    );
                    assert!(xml_comments.iter().any(|c| c.starts_with(&note)), "{note}");
                    left_out_marks += p.marks();
                    continue;
                }
                let here: Vec<&(u32, String, Vec<String>)> = match (&p.rule, &p.question.answer) {
                    (Rule::CaseWithReason { .. }, _) => blanks[k..k + 2].iter().collect(),
                    (_, Answer::Numbers(v)) => blanks[k..k + v.len()].iter().collect(),
                    _ => blanks[k..k + 1].iter().collect(),
                };
                weights += here.iter().map(|b| b.0).sum::<u32>();
                match (&p.rule, &p.question.answer) {
                    (Rule::CaseWithReason { reasons }, Answer::Category(c)) => {
                        assert_eq!(here[0].1, "NUMERICAL");
                        for r in reasons {
                            assert!(
                                here[0].2.iter().any(|a| {
                                    let v =
                                        num(a.trim_start_matches('=').split(':').next().unwrap());
                                    (v - r).abs() <= 1e-5 * r.abs().max(1e-9)
                                }),
                                "the reason {r} in {:?}",
                                here[0].2
                            );
                        }
                        assert_eq!(here[1].1, "MULTICHOICE");
                        assert!(here[1].2.contains(&format!("={}", c.label())));
                    }
                    (_, Answer::Category(c)) => {
                        let wanted = if c.is_case() {
                            "MULTICHOICE"
                        } else {
                            "SHORTANSWER"
                        };
                        assert_eq!(here[0].1, wanted);
                        assert!(
                            here[0].2.contains(&format!("={}", c.label())),
                            "{:?}",
                            here[0]
                        );
                    }
                    (_, Answer::Numbers(v)) => {
                        let mut edge = Vec::new();
                        for (j, (b, &e)) in here.iter().zip(v).enumerate() {
                            assert_eq!(b.1, "NUMERICAL");
                            assert_eq!(b.2.len(), 1, "the key alone: {:?}", b.2);
                            let (value, tol) =
                                b.2[0].trim_start_matches('=').split_once(':').unwrap();
                            let (value, tol) = (num(value), num(tol));
                            assert!(
                                (value - e).abs() <= 1e-5 * e.abs().max(1e-9),
                                "{name} part {}{j}: {value} for {e}",
                                p.label
                            );
                            edge.push((value, tol));
                        }
                        // The part's own scheme agrees with the band: a value just inside
                        // (the others exact) earns the part's marks, one just outside does
                        // not.
                        let typed = |xs: &[f64]| match p.question.kind() {
                            AnswerKind::Complex => format!(
                                "{} {} {}i",
                                xs[0],
                                if xs[1] < 0.0 { '-' } else { '+' },
                                xs[1].abs()
                            ),
                            _ => xs
                                .iter()
                                .map(|x| format!("{x}"))
                                .collect::<Vec<_>>()
                                .join(", "),
                        };
                        let index = s.parts.iter().position(|q| q.label == p.label).unwrap();
                        let marked = |xs: &[f64]| {
                            let text = typed(xs);
                            let mut answers: Vec<Option<&str>> = vec![None; s.parts.len()];
                            answers[index] = Some(&text);
                            s.mark(&answers).parts[index].awarded
                        };
                        for j in 0..edge.len() {
                            let mut inside: Vec<f64> = edge.iter().map(|(v, _)| *v).collect();
                            inside[j] += 0.98 * edge[j].1;
                            assert_eq!(
                                marked(&inside),
                                p.marks(),
                                "{name} ({}) {}",
                                p.label,
                                typed(&inside)
                            );
                            let mut outside: Vec<f64> = edge.iter().map(|(v, _)| *v).collect();
                            outside[j] += 1.1 * edge[j].1;
                            assert!(
                                marked(&outside) < p.marks(),
                                "{name} ({}) {} earns every mark",
                                p.label,
                                typed(&outside)
                            );
                        }
                    }
                    other => panic!("{other:?}"),
                }
                k += here.len();
            }
            assert_eq!(k, blanks.len(), "{name}: every blank is a part's");
            assert_eq!(
                weights + left_out_marks,
                s.marks(),
                "{name}: the marks add up"
            );
            // GIFT's questions hold the same answers as the blanks, in order.
            for (g, b) in gift_parts.iter().zip(&blanks) {
                match &g.answers {
                    GiftAnswers::Numerical(a) => {
                        let written: Vec<String> = a
                            .iter()
                            .filter(|x| x.weight == 100.0)
                            .map(|x| format!("={}:{}", x.value, x.tolerance))
                            .collect();
                        assert_eq!(written, b.2);
                    }
                    GiftAnswers::Choice(c) => {
                        let right: Vec<&String> = c.iter().filter(|x| x.0).map(|x| &x.1).collect();
                        assert!(b.2.contains(&format!("={}", right[0])));
                    }
                    GiftAnswers::Short(w) => assert_eq!(w.len(), b.2.len()),
                }
                assert!(g.text.starts_with(&typeset(&s.stem)), "{}", g.text);
            }
            // The teacher is told the LMS marks against the key alone.
            let said = format!("Question {n} is in parts, {} marks", s.marks());
            assert!(gift_file.comments.iter().any(|c| c.starts_with(&said)));
            assert!(xml_comments.iter().any(|c| c.starts_with(&said)));
        }
        let tally = Tally::of(&list);
        assert_eq!(tally.in_parts + tally.left_out.len(), set.len());
    }
}

/// Two questions in parts, read by eye: one with a reason and a case, a range and a
/// value that may be none, one with complex numbers and a function of t left out.
#[test]
fn snapshot_questions_in_parts_in_each_format() {
    use resonance::practice::families::set::item_on;
    let set = vec![
        item_on(Topic::PaperDampingDesign, &mut Rng::for_item(7, 0)),
        item_on(Topic::PaperErf, &mut Rng::for_item(7, 1)),
    ];
    let list = items::items_of_set(7, &set);
    let gift_text = gift::write(7, 2, &list);
    let xml_text = moodle::write(7, 2, &list);
    insta::with_settings!({snapshot_path => "../../snapshots", prepend_module_to_snapshot => false, omit_expression => true}, {
        insta::assert_snapshot!("export_in_parts_gift", gift_text);
        insta::assert_snapshot!("export_in_parts_moodle_xml", xml_text);
    });
}
