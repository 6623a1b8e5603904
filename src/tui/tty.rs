//! Bytes from the terminal become key presses, as a terminal emulator reads them.
//!
//! The tutor reads the terminal itself (a thread blocked in `read(2)` on stdin, see
//! terminal.rs) and decodes the bytes here, instead of using crossterm's event reader:
//! that reader decides "Esc or the start of a sequence?" from whether more bytes are
//! already waiting, so an arrow key split by a slow link (`ESC`, then `[A` 50 ms later)
//! becomes Esc (quit) and then `[` and `A`; and it waits without limit for the end of a
//! paste or mouse report that never ends, swallowing every key after it. Here:
//!
//! - an `ESC` alone is the Esc key only after [`ESC_TIMEOUT`] of silence (vim's
//!   `ttimeoutlen` is 100 ms too); an `ESC` followed by `[` or `O` starts a sequence and is
//!   never a bare Esc; `ESC` before a key is Alt with that key (so `ESC ESC [A` is Alt+↑);
//! - every partial sequence is bounded: a control sequence longer than [`MAX_SEQUENCE`]
//!   bytes is skipped to its end, and one that stops arriving for [`ESC_TIMEOUT`] is
//!   dropped, so the keys after it are keys again (`ESC[<0;10` then, later, `q` quits);
//! - a bracketed paste (`ESC[200~ … ESC[201~`) is one event holding at most
//!   [`MAX_PASTE`] bytes of text. It ends only at its end marker, or once [`MAX_PASTE_RUN`]
//!   bytes have come: a paste that stalls on a slow link (a second, a minute) and then
//!   goes on is still pasted text, never commands, so a pasted `q` cannot quit.
//!
//! The decoder does no I/O and keeps no clock of its own: the loop hands it bytes and the
//! time they came, asks [`Decoder::deadline`] how long it may sleep, and calls
//! [`Decoder::timeout`] when that time has passed with nothing new.

use ratatui::crossterm::event::{
    Event, KeyCode, KeyEvent, KeyEventKind, KeyEventState, KeyModifiers,
};
use std::time::{Duration, Instant};

/// How long an `ESC` (or any unfinished sequence) waits for the rest of it.
pub const ESC_TIMEOUT: Duration = Duration::from_millis(100);
/// Longest control sequence kept; the rest of a longer one is skipped.
pub const MAX_SEQUENCE: usize = 64;
/// Most bytes of one paste kept; the rest is dropped.
pub const MAX_PASTE: usize = 64 * 1024;
/// Most bytes one paste may run to before it is ended without its end marker (a
/// terminal that never sends it): what comes after that is keys again.
pub const MAX_PASTE_RUN: usize = 1 << 20;

const ESC: u8 = 0x1b;
const PASTE_END: &[u8] = b"\x1b[201~";

#[derive(Debug, Clone, PartialEq)]
enum State {
    Ground,
    /// After `ESC` (`alt`: after two, the first one being Alt for what follows).
    Escape {
        alt: bool,
    },
    /// Inside `ESC [` (or `ESC O` when `ss3`), with the bytes after the introducer.
    Sequence {
        alt: bool,
        ss3: bool,
        bytes: Vec<u8>,
    },
    /// A sequence past [`MAX_SEQUENCE`]: skipped up to its final byte.
    Skipping,
    /// The lead byte(s) of a UTF-8 character; `need` bytes in all.
    Utf8 {
        alt: bool,
        bytes: Vec<u8>,
        need: usize,
    },
    /// Inside a bracketed paste; `matched` bytes of its end marker seen, `run` bytes
    /// taken in all.
    Paste {
        text: Vec<u8>,
        matched: usize,
        run: usize,
    },
}

/// The byte decoder: feed it bytes, take events out.
#[derive(Debug)]
pub struct Decoder {
    state: State,
    /// When the last byte of an unfinished sequence came.
    last: Instant,
}

impl Default for Decoder {
    fn default() -> Self {
        Decoder::new()
    }
}

fn key(code: KeyCode, modifiers: KeyModifiers) -> Event {
    Event::Key(KeyEvent {
        code,
        modifiers,
        kind: KeyEventKind::Press,
        state: KeyEventState::NONE,
    })
}

fn alt_if(alt: bool) -> KeyModifiers {
    if alt {
        KeyModifiers::ALT
    } else {
        KeyModifiers::NONE
    }
}

/// The key a single byte stands for outside any sequence, if any.
fn plain_byte(b: u8, alt: bool) -> Option<Event> {
    let m = alt_if(alt);
    Some(match b {
        b'\r' | b'\n' => key(KeyCode::Enter, m),
        b'\t' => key(KeyCode::Tab, m),
        0x7f | 0x08 => key(KeyCode::Backspace, m),
        0x00 => key(KeyCode::Char(' '), m | KeyModifiers::CONTROL),
        0x01..=0x1a => key(
            KeyCode::Char(char::from(b - 1 + b'a')),
            m | KeyModifiers::CONTROL,
        ),
        0x1c..=0x1f => key(
            KeyCode::Char(char::from(b - 0x1c + b'4')),
            m | KeyModifiers::CONTROL,
        ),
        0x20..=0x7e => {
            let c = char::from(b);
            let shift = if c.is_ascii_uppercase() {
                KeyModifiers::SHIFT
            } else {
                KeyModifiers::NONE
            };
            key(KeyCode::Char(c), m | shift)
        }
        _ => return None,
    })
}

/// Modifiers from a sequence's second parameter (xterm: 1 + shift·1 + alt·2 + ctrl·4).
fn modifiers(param: Option<u32>, alt: bool) -> KeyModifiers {
    let mut m = alt_if(alt);
    if let Some(p) = param.filter(|&p| p >= 2) {
        let bits = p - 1;
        if bits & 1 != 0 {
            m |= KeyModifiers::SHIFT;
        }
        if bits & 2 != 0 {
            m |= KeyModifiers::ALT;
        }
        if bits & 4 != 0 {
            m |= KeyModifiers::CONTROL;
        }
    }
    m
}

/// What a finished sequence means: a key, the start of a paste, or nothing the tutor uses.
enum Finished {
    Key(Event),
    PasteStart,
    Nothing,
}

fn finished(bytes: &[u8], ss3: bool, alt: bool) -> Finished {
    let Some((&last, body)) = bytes.split_last() else {
        return Finished::Nothing;
    };
    // An SGR mouse report (`ESC [ < button ; column ; row M`, or `m` on release): the
    // tutor asks for these (1000 and 1006) to read the wheel, and uses nothing else.
    if let Some(report) = body.strip_prefix(b"<") {
        return mouse(report, last);
    }
    // Only plain numeric parameters name keys; `?` and `>` mark replies, which the
    // tutor never asked for.
    if body.iter().any(|b| !(b.is_ascii_digit() || *b == b';')) {
        return Finished::Nothing;
    }
    let params: Vec<Option<u32>> = if body.is_empty() {
        Vec::new()
    } else {
        body.split(|&b| b == b';')
            .map(|p| std::str::from_utf8(p).ok().and_then(|s| s.parse().ok()))
            .collect()
    };
    let first = params.first().copied().flatten();
    let m = modifiers(params.get(1).copied().flatten(), alt);
    let code = match (last, ss3) {
        (b'A', _) => KeyCode::Up,
        (b'B', _) => KeyCode::Down,
        (b'C', _) => KeyCode::Right,
        (b'D', _) => KeyCode::Left,
        (b'H', _) => KeyCode::Home,
        (b'F', _) => KeyCode::End,
        (b'P', _) => KeyCode::F(1),
        (b'Q', _) => KeyCode::F(2),
        (b'R', _) => KeyCode::F(3),
        (b'S', _) => KeyCode::F(4),
        (b'Z', false) => {
            return Finished::Key(key(KeyCode::BackTab, m | KeyModifiers::SHIFT));
        }
        (b'~', false) => match first {
            Some(1 | 7) => KeyCode::Home,
            Some(2) => KeyCode::Insert,
            Some(3) => KeyCode::Delete,
            Some(4 | 8) => KeyCode::End,
            Some(5) => KeyCode::PageUp,
            Some(6) => KeyCode::PageDown,
            Some(n @ 11..=15) => KeyCode::F((n - 10) as u8),
            Some(n @ 17..=21) => KeyCode::F((n - 11) as u8),
            Some(n @ 23..=24) => KeyCode::F((n - 12) as u8),
            Some(200) => return Finished::PasteStart,
            _ => return Finished::Nothing,
        },
        _ => return Finished::Nothing,
    };
    Finished::Key(key(code, m))
}

/// The wheel in an SGR mouse report (button 64 up, 65 down, modifier bits 4, 8, 16
/// added), as crossterm's mouse event; clicks and drags are nothing to the tutor.
fn mouse(report: &[u8], last: u8) -> Finished {
    use ratatui::crossterm::event::{MouseEvent, MouseEventKind};
    if last != b'M' {
        return Finished::Nothing;
    }
    let fields: Vec<Option<u16>> = report
        .split(|&b| b == b';')
        .map(|p| std::str::from_utf8(p).ok().and_then(|s| s.parse().ok()))
        .collect();
    let [Some(button), Some(column), Some(row)] = fields[..] else {
        return Finished::Nothing;
    };
    let kind = match button & !(4 | 8 | 16) {
        64 => MouseEventKind::ScrollUp,
        65 => MouseEventKind::ScrollDown,
        _ => return Finished::Nothing,
    };
    let mut modifiers = KeyModifiers::NONE;
    if button & 4 != 0 {
        modifiers |= KeyModifiers::SHIFT;
    }
    if button & 8 != 0 {
        modifiers |= KeyModifiers::ALT;
    }
    if button & 16 != 0 {
        modifiers |= KeyModifiers::CONTROL;
    }
    Finished::Key(Event::Mouse(MouseEvent {
        kind,
        column: column.saturating_sub(1),
        row: row.saturating_sub(1),
        modifiers,
    }))
}

impl Decoder {
    pub fn new() -> Decoder {
        Decoder {
            state: State::Ground,
            last: Instant::now(),
        }
    }

    /// Whether part of a sequence is waiting for more bytes.
    pub fn is_partial(&self) -> bool {
        self.state != State::Ground
    }

    /// When the unfinished sequence (if any) is to be given up on: the loop may sleep
    /// until then, and must call [`Decoder::timeout`] if nothing came by that time.
    pub fn deadline(&self) -> Option<Instant> {
        match self.state {
            // A paste waits for its end however long the link stalls.
            State::Ground | State::Paste { .. } => None,
            _ => Some(self.last + ESC_TIMEOUT),
        }
    }

    /// Decodes `bytes`, which arrived at `now`, appending what they complete to `out`.
    pub fn feed(&mut self, bytes: &[u8], now: Instant, out: &mut Vec<Event>) {
        for &b in bytes {
            self.byte(b, out);
        }
        self.last = now;
    }

    /// Nothing came by [`Decoder::deadline`]: a lone `ESC` is the Esc key, and a partial
    /// sequence is dropped. (A paste has no deadline.)
    pub fn timeout(&mut self, now: Instant, out: &mut Vec<Event>) {
        if self.deadline().is_none_or(|d| now < d) {
            return;
        }
        if let State::Escape { alt } = std::mem::replace(&mut self.state, State::Ground) {
            out.push(key(KeyCode::Esc, alt_if(alt)));
        }
    }

    fn byte(&mut self, b: u8, out: &mut Vec<Event>) {
        match std::mem::replace(&mut self.state, State::Ground) {
            State::Ground => self.ground(b, false, out),
            State::Escape { alt } => match b {
                b'[' => {
                    self.state = State::Sequence {
                        alt,
                        ss3: false,
                        bytes: Vec::new(),
                    }
                }
                b'O' => {
                    self.state = State::Sequence {
                        alt,
                        ss3: true,
                        bytes: Vec::new(),
                    }
                }
                // ESC ESC: the first is Alt for whatever the second starts; a third is a
                // key of its own.
                ESC if !alt => self.state = State::Escape { alt: true },
                ESC => {
                    out.push(key(KeyCode::Esc, KeyModifiers::ALT));
                    self.state = State::Escape { alt: false };
                }
                _ => self.ground(b, true, out),
            },
            State::Sequence {
                alt,
                ss3,
                mut bytes,
            } => {
                if ss3 {
                    // SS3 is one byte: ESC O A is ↑ (application cursor keys). Any other
                    // byte makes ESC O itself Alt+O, followed by that byte.
                    if (0x40..=0x7e).contains(&b) {
                        if let Finished::Key(k) = finished(&[b], true, alt) {
                            out.push(k);
                        }
                    } else {
                        out.push(key(
                            KeyCode::Char('O'),
                            KeyModifiers::ALT | KeyModifiers::SHIFT,
                        ));
                        self.ground(b, false, out);
                    }
                    return;
                }
                match b {
                    // Parameter and intermediate bytes.
                    0x20..=0x3f => {
                        if bytes.len() >= MAX_SEQUENCE {
                            self.state = State::Skipping;
                        } else {
                            bytes.push(b);
                            self.state = State::Sequence { alt, ss3, bytes };
                        }
                    }
                    // The final byte.
                    0x40..=0x7e => {
                        bytes.push(b);
                        match finished(&bytes, false, alt) {
                            Finished::Key(k) => out.push(k),
                            Finished::PasteStart => {
                                self.state = State::Paste {
                                    text: Vec::new(),
                                    matched: 0,
                                    run: 0,
                                }
                            }
                            Finished::Nothing => {}
                        }
                    }
                    // Anything else cannot be in a sequence: the sequence is dropped and
                    // the byte read afresh (a key pressed after a cut-off report).
                    _ => self.ground(b, false, out),
                }
            }
            State::Skipping => match b {
                0x20..=0x3f => self.state = State::Skipping,
                0x40..=0x7e => {}
                _ => self.ground(b, false, out),
            },
            State::Utf8 {
                alt,
                mut bytes,
                need,
            } => {
                if b & 0xc0 != 0x80 {
                    // Not a continuation: the broken character is dropped.
                    self.ground(b, false, out);
                    return;
                }
                bytes.push(b);
                if bytes.len() < need {
                    self.state = State::Utf8 { alt, bytes, need };
                } else if let Some(c) = std::str::from_utf8(&bytes)
                    .ok()
                    .and_then(|s| s.chars().next())
                {
                    out.push(key(KeyCode::Char(c), alt_if(alt)));
                }
            }
            State::Paste {
                mut text,
                mut matched,
                run,
            } => {
                let run = run + 1;
                if b == PASTE_END[matched] {
                    matched += 1;
                    if matched == PASTE_END.len() {
                        out.push(paste(&text));
                        return;
                    }
                } else {
                    // A false start of the end marker is paste text too.
                    let start = if b == PASTE_END[0] { 1 } else { 0 };
                    push_bounded(&mut text, &PASTE_END[..matched]);
                    if start == 0 {
                        push_bounded(&mut text, &[b]);
                    }
                    matched = start;
                }
                if run >= MAX_PASTE_RUN {
                    // The end marker never came: what is held is the paste.
                    push_bounded(&mut text, &PASTE_END[..matched]);
                    out.push(paste(&text));
                    return;
                }
                self.state = State::Paste { text, matched, run };
            }
        }
    }

    /// A byte outside any sequence (`alt`: an `ESC` came just before it).
    fn ground(&mut self, b: u8, alt: bool, out: &mut Vec<Event>) {
        match b {
            ESC => self.state = State::Escape { alt: false },
            0xc2..=0xf4 => {
                let need = match b {
                    0xc2..=0xdf => 2,
                    0xe0..=0xef => 3,
                    _ => 4,
                };
                self.state = State::Utf8 {
                    alt,
                    bytes: vec![b],
                    need,
                };
            }
            _ => {
                if let Some(k) = plain_byte(b, alt) {
                    out.push(k);
                }
            }
        }
    }
}

fn push_bounded(text: &mut Vec<u8>, bytes: &[u8]) {
    let room = MAX_PASTE.saturating_sub(text.len());
    text.extend_from_slice(&bytes[..bytes.len().min(room)]);
}

fn paste(text: &[u8]) -> Event {
    Event::Paste(String::from_utf8_lossy(text).into_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn keys(events: &[Event]) -> Vec<(KeyCode, KeyModifiers)> {
        events
            .iter()
            .filter_map(|e| match e {
                Event::Key(k) => Some((k.code, k.modifiers)),
                _ => None,
            })
            .collect()
    }

    /// Feeds each chunk `gap` apart, letting timeouts fire between them.
    fn decode(chunks: &[&[u8]], gap: Duration) -> Vec<Event> {
        let mut d = Decoder::new();
        let mut out = Vec::new();
        let mut now = Instant::now();
        for chunk in chunks {
            d.timeout(now, &mut out);
            d.feed(chunk, now, &mut out);
            now += gap;
        }
        d.timeout(now + ESC_TIMEOUT, &mut out);
        out
    }

    const NONE: KeyModifiers = KeyModifiers::NONE;

    #[test]
    fn a_split_arrow_is_an_arrow_within_the_timeout() {
        let slow = ESC_TIMEOUT - Duration::from_millis(20);
        assert_eq!(
            keys(&decode(&[b"\x1b", b"[", b"A"], slow)),
            [(KeyCode::Up, NONE)]
        );
        // After the timeout the ESC was a key of its own.
        let late = ESC_TIMEOUT + Duration::from_millis(1);
        assert_eq!(
            keys(&decode(&[b"\x1b", b"j"], late)),
            [(KeyCode::Esc, NONE), (KeyCode::Char('j'), NONE)]
        );
        // ESC then `[` and silence: the start of a sequence, never a bare Esc.
        assert_eq!(keys(&decode(&[b"\x1b", b"["], slow)), []);
    }

    #[test]
    fn escape_before_a_key_is_alt() {
        let now = Duration::ZERO;
        assert_eq!(
            keys(&decode(&[b"\x1b\x1b[A"], now)),
            [(KeyCode::Up, KeyModifiers::ALT)]
        );
        assert_eq!(
            keys(&decode(&[b"\x1bj"], now)),
            [(KeyCode::Char('j'), KeyModifiers::ALT)]
        );
        assert_eq!(
            keys(&decode(&[b"\x1b[1;2C\x1bOA\x1b[6~\x1b[Z"], now)),
            [
                (KeyCode::Right, KeyModifiers::SHIFT),
                (KeyCode::Up, NONE),
                (KeyCode::PageDown, NONE),
                (KeyCode::BackTab, KeyModifiers::SHIFT),
            ]
        );
    }

    #[test]
    fn the_wheel_is_read_and_clicks_are_not() {
        use ratatui::crossterm::event::MouseEventKind;
        let events = decode(
            &[b"\x1b[<65;30;5M\x1b[<0;3;4M\x1b[<0;3;4m\x1b[<64;1;1Mq"],
            Duration::ZERO,
        );
        let wheel: Vec<(MouseEventKind, u16, u16)> = events
            .iter()
            .filter_map(|e| match e {
                Event::Mouse(m) => Some((m.kind, m.column, m.row)),
                _ => None,
            })
            .collect();
        assert_eq!(
            wheel,
            [
                (MouseEventKind::ScrollDown, 29, 4),
                (MouseEventKind::ScrollUp, 0, 0)
            ]
        );
        assert_eq!(keys(&events), [(KeyCode::Char('q'), NONE)]);
        // A report with a field too large or missing is nothing, and keys go on.
        let events = decode(&[b"\x1b[<65;99999999;1M\x1b[<65;1Mj"], Duration::ZERO);
        assert_eq!(events.len(), 1);
        assert_eq!(keys(&events), [(KeyCode::Char('j'), NONE)]);
    }

    #[test]
    fn cut_off_reports_and_pastes_give_the_keys_back() {
        let late = ESC_TIMEOUT + Duration::from_millis(1);
        // A mouse report cut off, then q after a pause.
        assert_eq!(
            keys(&decode(&[b"\x1b[<0;10", b"q"], late)),
            [(KeyCode::Char('q'), NONE)]
        );
        // A control character ends a partial sequence at once and is a key itself.
        assert_eq!(
            keys(&decode(&[b"\x1b[<0;10\x03"], Duration::ZERO)),
            [(KeyCode::Char('c'), KeyModifiers::CONTROL)]
        );
        // A whole paste is one event, and its keys are not keys.
        let events = decode(&[b"\x1b[200~q\x1b[A\x1b[201~j"], Duration::ZERO);
        assert_eq!(events[0], Event::Paste("q\x1b[A".into()));
        assert_eq!(keys(&events), [(KeyCode::Char('j'), NONE)]);
    }

    #[test]
    fn a_paste_that_stalls_is_still_pasted_text() {
        // Its parts a second, then a minute apart (a slow link): one paste, no keys.
        for gap in [Duration::from_secs(1), Duration::from_secs(60)] {
            let events = decode(&[b"\x1b[200~abc", b"qnnn", b"\x1b[20", b"1~j"], gap);
            assert_eq!(events[0], Event::Paste("abcqnnn".into()), "{gap:?}");
            assert_eq!(keys(&events), [(KeyCode::Char('j'), NONE)], "{gap:?}");
        }
        // Waiting for the rest of a paste, the loop may sleep until input comes.
        let mut d = Decoder::new();
        d.feed(b"\x1b[200~ab", Instant::now(), &mut Vec::new());
        assert_eq!(d.deadline(), None);
        assert!(d.is_partial());
    }

    #[test]
    fn a_paste_whose_end_never_comes_ends_at_its_bound() {
        let mut run = b"\x1b[200~".to_vec();
        run.extend(std::iter::repeat_n(b'x', MAX_PASTE_RUN - 1));
        // The last byte of the run holds the start of an end marker: kept as text.
        run.push(0x1b);
        run.extend_from_slice(b"q");
        let events = decode(&[&run], Duration::ZERO);
        match &events[0] {
            Event::Paste(s) => assert_eq!(s.len(), MAX_PASTE),
            other => panic!("{other:?}"),
        }
        // What comes after the bound is keys again.
        assert_eq!(keys(&events), [(KeyCode::Char('q'), NONE)]);
        // One byte short of the bound, q is still pasted text.
        let mut short = b"\x1b[200~".to_vec();
        short.extend(std::iter::repeat_n(b'x', MAX_PASTE_RUN - 2));
        short.extend_from_slice(b"q");
        assert_eq!(keys(&decode(&[&short], Duration::ZERO)), []);
    }

    #[test]
    fn long_sequences_and_pastes_are_bounded() {
        let mut long = b"\x1b[".to_vec();
        long.extend(std::iter::repeat_n(b'1', 100_000));
        long.extend_from_slice(b"~q");
        // The digits of an overlong sequence are not lesson jumps.
        assert_eq!(
            keys(&decode(&[&long], Duration::ZERO)),
            [(KeyCode::Char('q'), NONE)]
        );
        let mut big = b"\x1b[200~".to_vec();
        big.extend(std::iter::repeat_n(b'x', 3 * MAX_PASTE));
        big.extend_from_slice(b"\x1b[201~q");
        let events = decode(&[&big], Duration::ZERO);
        match &events[0] {
            Event::Paste(s) => assert_eq!(s.len(), MAX_PASTE),
            other => panic!("{other:?}"),
        }
        assert_eq!(keys(&events), [(KeyCode::Char('q'), NONE)]);
    }

    #[test]
    fn bytes_become_the_keys_a_terminal_sends() {
        assert_eq!(
            keys(&decode(&["jH\r\x7f\x03\x1aω".as_bytes()], Duration::ZERO)),
            [
                (KeyCode::Char('j'), NONE),
                (KeyCode::Char('H'), KeyModifiers::SHIFT),
                (KeyCode::Enter, NONE),
                (KeyCode::Backspace, NONE),
                (KeyCode::Char('c'), KeyModifiers::CONTROL),
                (KeyCode::Char('z'), KeyModifiers::CONTROL),
                (KeyCode::Char('ω'), NONE),
            ]
        );
        // A character split across reads is still one character.
        let omega = "ω".as_bytes();
        assert_eq!(
            keys(&decode(&[&omega[..1], &omega[1..]], Duration::ZERO)),
            [(KeyCode::Char('ω'), NONE)]
        );
    }
}
