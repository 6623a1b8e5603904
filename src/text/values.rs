//! The rules every numeric flag shares, as value parsers for clap.
//!
//! - A value is the number alone: no spaces around it (`' 5'` is refused by every flag,
//!   not read by some and refused by others), no control characters.
//! - A whole-number flag takes digits only: no sign (so `-5` and `-0` are refused with the
//!   flag's range rather than read as another flag), no exponent, no fraction; a value too
//!   long for any number is refused as out of range.
//! - A real-number flag reads what is typed and judges that, not its rounding: `1e-400` is
//!   not 0 and `1e400` is not infinity (see [`crate::model::Param::parse`]).
//! - A reason never repeats the value: clap names the flag and quotes the value, which
//!   [`cut`] shortens, once, in [`crate::app`].
//!
//! Each flag also needs `allow_hyphen_values = true`, so that `-5` and `-inf` reach these
//! parsers as values instead of being read as flags.

use crate::model::Param;

/// Longest echo of a value in an error, in characters.
pub const ECHO: usize = 40;

/// `text` made safe to echo: control characters shown as escapes, and at most [`ECHO`]
/// characters, with how long the whole was when it was cut.
pub fn cut(text: &str) -> String {
    let n = text.chars().count();
    let clean = |s: &str| crate::text::sanitize(s);
    if n <= ECHO {
        return clean(text);
    }
    let head: String = text.chars().take(ECHO - 10).collect();
    format!("{}… ({n} characters)", clean(&head))
}

/// The shared refusals, before any reading: empty, spaces around, control characters.
pub fn plain(text: &str) -> Result<&str, String> {
    if text.is_empty() {
        return Err("a value is required".to_string());
    }
    if text.trim() != text {
        return Err("write the number without spaces around it".to_string());
    }
    if text.chars().any(char::is_control) {
        return Err("a number has no control characters".to_string());
    }
    Ok(text)
}

/// A parser of whole numbers from `min` to `max`, for flags of type `T`; `what` names
/// the number in the message ("the width", "a lesson number").
pub fn whole<T>(
    what: &'static str,
    min: T,
    max: T,
) -> impl Fn(&str) -> Result<T, String> + Clone + Send + Sync + 'static
where
    T: Into<u64> + TryFrom<u64> + Copy + Send + Sync + Clone + 'static,
{
    move |text: &str| {
        let (lo, hi) = (min.into(), max.into());
        let rule = || format!("{what} is a whole number from {lo} to {hi}");
        let text = plain(text)?;
        if !text.bytes().all(|b| b.is_ascii_digit()) {
            return Err(rule());
        }
        match text.parse::<u64>() {
            Ok(n) if (lo..=hi).contains(&n) => T::try_from(n).map_err(|_| rule()),
            _ => Err(rule()),
        }
    }
}

/// A parser for one of the seven parameters: the shared refusals, then its own rule.
pub fn param(p: Param) -> impl Fn(&str) -> Result<f64, String> + Clone + Send + Sync + 'static {
    move |text: &str| {
        let text = plain(text)?;
        p.parse(text).map_err(|e| reason(&e))
    }
}

/// A parameter's rule without the value (clap shows it, cut), built from the error's
/// fields: "not a number (…)" when the text cannot be read, the reason a number that
/// reads cannot be held, or the parameter's rule ("mass must be …").
fn reason(e: &crate::model::ParamError) -> String {
    if let Some(why) = e.rule.strip_prefix("is not usable: ") {
        why.to_string()
    } else if let Some(rule) = e.rule.strip_prefix("is ") {
        rule.to_string()
    } else {
        format!("{} {}", e.param.name(), e.rule)
    }
}

/// A parser of real numbers ≥ 0 and finite, such as times in seconds; `what` and
/// `example` word the message ("a time", "seconds, like 2.5").
pub fn non_negative(
    what: &'static str,
    example: &'static str,
) -> impl Fn(&str) -> Result<f64, String> + Clone + Send + Sync + 'static {
    move |text: &str| {
        let text = plain(text)?;
        let rule = || format!("{what} is a finite number ≥ 0 ({example})");
        match text.parse::<f64>() {
            // 1e-400 reads as 0: what was typed was not 0.
            Ok(v) if v == 0.0 && mantissa_nonzero(text) => Err(format!(
                "{what} this small cannot be held and rounds to 0 (write 0 if 0 is meant)"
            )),
            Ok(v) if v.is_finite() && v >= 0.0 => Ok(if v == 0.0 { 0.0 } else { v }),
            _ => Err(rule()),
        }
    }
}

/// Whether the digits before any exponent include one that is not 0.
fn mantissa_nonzero(text: &str) -> bool {
    text.split(['e', 'E'])
        .next()
        .is_some_and(|m| m.bytes().any(|b| (b'1'..=b'9').contains(&b)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn whole_numbers_share_one_rule() {
        let width = whole::<u16>("the width", 20, 1000);
        assert_eq!(width("80"), Ok(80));
        for bad in ["-5", "-0", " 5", "5 ", "1e3", "+5", "5.0", "", "19", "1001"] {
            assert!(width(bad).is_err(), "{bad:?}");
        }
        let huge = "9".repeat(100_000);
        let e = width(&huge).unwrap_err();
        assert!(e.len() < 100, "{e}");
        let seed = whole::<u64>("a seed", 0, u64::MAX);
        assert_eq!(seed("18446744073709551615"), Ok(u64::MAX));
        assert!(seed("18446744073709551616").is_err());
    }

    #[test]
    fn echoes_are_cut_and_made_safe() {
        assert_eq!(cut("12"), "12");
        let long = cut(&"1".repeat(100_000));
        assert!(
            long.chars().count() < 60 && long.contains("100000 characters"),
            "{long}"
        );
        assert!(!cut("a\x1b]52;c;x\x07").contains('\x1b'));
    }

    #[test]
    fn times_judge_what_was_typed() {
        let t = non_negative("a time", "seconds, like 2.5");
        assert_eq!(t("0"), Ok(0.0));
        assert_eq!(t("-0"), Ok(0.0));
        assert!(t("1e-400").is_err());
        assert!(t("-1").is_err());
        assert!(t("-inf").is_err());
        assert!(t(" 1").is_err());
    }
}
