//! Expressions: parsed from tokens, evaluated, and written out again.

use super::error::{FORMS, FUNCTION_FORMS, ParseError};
use super::lex::{Func, Name, T, Tok};
use super::units::{Dimension, Unit};
use num_complex::Complex64;
use std::f64::consts::PI;

/// Deepest nesting of brackets, signs and powers accepted.
const MAX_DEPTH: usize = 128;

/// An expression as read.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Expr {
    Num(f64),
    Pi,
    E,
    I,
    T,
    /// A free constant, by its index in [`Function::constants`].
    Const(usize),
    Neg(Box<Expr>),
    Add(Box<Expr>, Box<Expr>),
    Sub(Box<Expr>, Box<Expr>),
    /// a ± b: a + b on the first reading, a − b on the second.
    PlusMinus(Box<Expr>, Box<Expr>),
    Mul(Box<Expr>, Box<Expr>),
    Div(Box<Expr>, Box<Expr>),
    Pow(Box<Expr>, Box<Expr>),
    Call(Func, Box<Expr>),
    Atan2(Box<Expr>, Box<Expr>),
    /// An angle with its unit: `69.4°` is Scale(69.4, °).
    Scale(Box<Expr>, Unit),
}

/// One value of a list, with its label and unit.
pub(super) struct Item {
    pub(super) label: Option<String>,
    pub(super) expr: Expr,
    pub(super) unit: Option<Unit>,
    pub(super) plus_minus: usize,
    /// The significant figures of a value typed as one number (`-2.63`), else None (an
    /// expression such as sqrt(7) is exact).
    pub(super) figures: Option<u8>,
}

pub(super) struct Parser {
    pub(super) tokens: Vec<Tok>,
    pub(super) pos: usize,
    pub(super) depth: usize,
    pub(super) function: bool,
    /// Values without commas: `-0.125 -0.354` is two values (see [`Parser::sign_starts_value`]).
    pub(super) split_signs: bool,
    pub(super) constants: Vec<String>,
    pub(super) uses_t: bool,
}

fn bx(e: Expr) -> Box<Expr> {
    Box::new(e)
}

fn count_pm(e: &Expr) -> usize {
    match e {
        Expr::PlusMinus(a, b) => 1 + count_pm(a) + count_pm(b),
        Expr::Neg(a) | Expr::Call(_, a) | Expr::Scale(a, _) => count_pm(a),
        Expr::Add(a, b)
        | Expr::Sub(a, b)
        | Expr::Mul(a, b)
        | Expr::Div(a, b)
        | Expr::Pow(a, b)
        | Expr::Atan2(a, b) => count_pm(a) + count_pm(b),
        _ => 0,
    }
}

impl Parser {
    fn forms(&self) -> &'static str {
        if self.function { FUNCTION_FORMS } else { FORMS }
    }

    fn peek(&self) -> Option<&T> {
        self.tokens.get(self.pos).map(|t| &t.t)
    }

    /// Whether the next token has white space before it.
    fn spaced(&self) -> bool {
        self.tokens.get(self.pos).is_some_and(|t| t.space)
    }

    fn bump(&mut self) -> Option<T> {
        let t = self.tokens.get(self.pos).map(|t| t.t.clone());
        if t.is_some() {
            self.pos += 1;
        }
        t
    }

    fn enter(&mut self) -> Result<(), ParseError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            Err(ParseError::new(
                "that expression nests too deeply to read: simplify it",
            ))
        } else {
            Ok(())
        }
    }

    fn leave(&mut self) {
        self.depth = self.depth.saturating_sub(1);
    }

    /// In a list without commas, a minus with a space before it and none after, followed
    /// by a real number, starts a new value: `-0.125 -0.354` is two values, `2 - 1`,
    /// `2-1` and `(2 -1)` are one, and `-1 -2.83i` stays one complex number.
    fn sign_starts_value(&self) -> bool {
        let at = |k: usize| self.tokens.get(self.pos + k);
        self.split_signs
            && self.depth == 0
            && matches!(
                at(0),
                Some(Tok {
                    t: T::Minus,
                    space: true,
                    ..
                })
            )
            && matches!(
                at(1),
                Some(Tok {
                    t: T::Num(_),
                    space: false,
                    ..
                })
            )
            && !matches!(
                at(2),
                Some(Tok {
                    t: T::Name(Name::I),
                    ..
                })
            )
    }

    /// One expression and nothing after it.
    pub(super) fn whole(&mut self) -> Result<Expr, ParseError> {
        let e = self.expr()?;
        if self.pos < self.tokens.len() {
            return Err(ParseError::new(format!(
                "could not read the end of that: {}",
                self.forms()
            )));
        }
        Ok(e)
    }

    /// list := item ((',' | label | spaced number | spaced sign) item)*
    pub(super) fn list(&mut self) -> Result<Vec<Item>, ParseError> {
        let mut items = vec![self.item()?];
        loop {
            match self.peek() {
                None => return Ok(items),
                Some(T::Comma) => {
                    self.bump();
                }
                Some(T::Label(_)) => {}
                Some(T::Num(_)) if self.spaced() => {}
                Some(T::Minus) if self.sign_starts_value() => {}
                Some(T::Close) => {
                    return Err(ParseError::new(
                        "there is a ')' without a matching '(': check the brackets",
                    ));
                }
                Some(T::Unit(_)) => {
                    return Err(ParseError::new(
                        "one unit per value, right after it (0.354 m, 2.65 rad/s)",
                    ));
                }
                Some(_) => {
                    return Err(ParseError::new(format!(
                        "could not read the end of that answer: {}",
                        self.forms()
                    )));
                }
            }
            items.push(self.item()?);
        }
    }

    /// item := [label] expr [unit]
    fn item(&mut self) -> Result<Item, ParseError> {
        let label = match self.peek() {
            Some(T::Label(name)) => {
                let name = name.clone();
                self.bump();
                if matches!(self.peek(), Some(T::Label(_))) {
                    return Err(ParseError::new(
                        "one label per value, as in c1 = 0.5, c2 = -0.125",
                    ));
                }
                Some(name)
            }
            _ => None,
        };
        let from = self.pos;
        let expr = self.expr()?;
        // One number, with its sign and an angle's unit (`-2.63`, `69.4°`).
        let core: Vec<&Tok> = self.tokens[from..self.pos]
            .iter()
            .skip_while(|t| matches!(t.t, T::Minus | T::Plus))
            .filter(|t| !matches!(t.t, T::Unit(_)))
            .collect();
        let figures = match core.as_slice() {
            [n] if matches!(n.t, T::Num(_)) => n.figures,
            _ => None,
        };
        let unit = match self.peek() {
            Some(T::Unit(u)) => {
                let u = *u;
                self.bump();
                Some(u)
            }
            _ => None,
        };
        let plus_minus = count_pm(&expr);
        Ok(Item {
            label,
            expr,
            unit,
            plus_minus,
            figures,
        })
    }

    /// expr := term (('+' | '-' | '±') term)*
    fn expr(&mut self) -> Result<Expr, ParseError> {
        let mut acc = self.term()?;
        loop {
            match self.peek() {
                Some(T::Plus) => {
                    self.bump();
                    acc = Expr::Add(bx(acc), bx(self.term()?));
                }
                Some(T::Minus) if !self.sign_starts_value() => {
                    self.bump();
                    acc = Expr::Sub(bx(acc), bx(self.term()?));
                }
                Some(T::PlusMinus) => {
                    self.bump();
                    acc = Expr::PlusMinus(bx(acc), bx(self.term()?));
                }
                _ => return Ok(acc),
            }
        }
    }

    /// Whether the next token continues a product without a `*` (`2pi`, `2 sqrt(7)`,
    /// `e^(-t)(A + B)`). A number after a space starts a new value instead.
    fn implicit(&self) -> bool {
        match self.peek() {
            Some(T::Num(_)) => !self.spaced(),
            Some(T::Open | T::Root | T::Name(_) | T::Var | T::Const(_)) => true,
            _ => false,
        }
    }

    /// term := signed (('*' | '/') signed | power)*, the bare `power` being an implicit product.
    fn term(&mut self) -> Result<Expr, ParseError> {
        let mut acc = self.signed()?;
        loop {
            match self.peek() {
                Some(T::Star) => {
                    self.bump();
                    acc = Expr::Mul(bx(acc), bx(self.signed()?));
                }
                Some(T::Slash) => {
                    self.bump();
                    acc = Expr::Div(bx(acc), bx(self.signed()?));
                }
                _ if self.implicit() => {
                    acc = Expr::Mul(bx(acc), bx(self.power()?));
                }
                _ => return Ok(acc),
            }
        }
    }

    /// signed := ('+' | '-' | '±') signed | power
    fn signed(&mut self) -> Result<Expr, ParseError> {
        self.enter()?;
        let result = match self.peek() {
            Some(T::Minus) => {
                self.bump();
                self.signed().map(|v| Expr::Neg(bx(v)))
            }
            Some(T::Plus) => {
                self.bump();
                self.signed()
            }
            Some(T::PlusMinus) => {
                self.bump();
                self.signed()
                    .map(|v| Expr::PlusMinus(bx(Expr::Num(0.0)), bx(v)))
            }
            _ => self.power(),
        };
        self.leave();
        result
    }

    /// power := postfix ('^' exponent)?
    fn power(&mut self) -> Result<Expr, ParseError> {
        let base = self.postfix()?;
        if self.peek() == Some(&T::Caret) {
            self.bump();
            self.enter()?;
            let exponent = self.exponent();
            self.leave();
            return Ok(Expr::Pow(bx(base), bx(exponent?)));
        }
        Ok(base)
    }

    /// An exponent: a sign, then a power, and (when it starts with a number or a name) the
    /// letters and numbers written right after it: `e^-2t` is e^(−2t), `e^(-t)(…)` is
    /// e^(−t)·(…).
    fn exponent(&mut self) -> Result<Expr, ParseError> {
        self.enter()?;
        let result = match self.peek() {
            Some(T::Minus) => {
                self.bump();
                self.exponent().map(|v| Expr::Neg(bx(v)))
            }
            Some(T::Plus) => {
                self.bump();
                self.exponent()
            }
            _ => self.tight_product(),
        };
        self.leave();
        result
    }

    /// A power, then any `t`, constants, π, e, i written against it (`2t`, `2.83t`, `2pi`).
    fn tight_product(&mut self) -> Result<Expr, ParseError> {
        let plain = matches!(
            self.peek(),
            Some(T::Num(_) | T::Var | T::Const(_) | T::Name(Name::Pi | Name::E | Name::I))
        );
        let mut acc = self.power()?;
        while plain
            && !self.spaced()
            && matches!(
                self.peek(),
                Some(T::Var | T::Const(_) | T::Name(Name::Pi | Name::E | Name::I))
            )
        {
            acc = Expr::Mul(bx(acc), bx(self.power()?));
        }
        Ok(acc)
    }

    /// postfix := primary (angle unit)*
    fn postfix(&mut self) -> Result<Expr, ParseError> {
        let mut v = self.primary()?;
        while let Some(T::Unit(u)) = self.peek() {
            if u.dimension != Dimension::Angle {
                break;
            }
            let u = *u;
            self.bump();
            v = Expr::Scale(bx(v), u);
        }
        Ok(v)
    }

    fn primary(&mut self) -> Result<Expr, ParseError> {
        self.enter()?;
        let result = self.primary_inner();
        self.leave();
        result
    }

    fn constant(&mut self, name: String) -> Expr {
        let i = match self.constants.iter().position(|c| *c == name) {
            Some(i) => i,
            None => {
                self.constants.push(name);
                self.constants.len() - 1
            }
        };
        Expr::Const(i)
    }

    fn primary_inner(&mut self) -> Result<Expr, ParseError> {
        let forms = self.forms();
        match self.bump() {
            Some(T::Num(v)) => Ok(Expr::Num(v)),
            Some(T::Name(Name::Pi)) => Ok(Expr::Pi),
            Some(T::Name(Name::E)) => Ok(Expr::E),
            Some(T::Name(Name::I)) => Ok(Expr::I),
            Some(T::Var) => {
                self.uses_t = true;
                Ok(Expr::T)
            }
            Some(T::Const(name)) => Ok(self.constant(name)),
            Some(T::Open) => {
                let v = self.expr()?;
                self.close("(")?;
                Ok(v)
            }
            Some(T::Root) => {
                let v = self.postfix()?;
                Ok(Expr::Call(Func::Sqrt, bx(v)))
            }
            Some(T::Name(Name::Func(f))) => self.call(f),
            Some(T::Unit(u)) => Err(ParseError::new(format!(
                "a unit ('{}') goes after a number, as in 0.354 m or 69.3deg",
                u.shown
            ))),
            Some(T::Label(name)) => Err(ParseError::new(format!(
                "the label '{name} =' goes before a value, as in c1 = 0.5"
            ))),
            Some(T::Close) => Err(ParseError::new(
                "a ')' came where a number was expected: check the brackets",
            )),
            Some(T::Comma) | Some(T::PlusMinus) => Err(ParseError::new(format!(
                "a value is missing before or after a ',' or '±': {forms}"
            ))),
            Some(T::Plus) | Some(T::Minus) | Some(T::Star) | Some(T::Slash) | Some(T::Caret) => {
                Err(ParseError::new(format!(
                    "two operators in a row, or one with nothing on its left: {forms}"
                )))
            }
            None => Err(ParseError::new(format!(
                "the answer stops where a number was expected: {forms}"
            ))),
        }
    }

    fn close(&mut self, what: &str) -> Result<(), ParseError> {
        match self.bump() {
            Some(T::Close) => Ok(()),
            _ => Err(ParseError::new(format!(
                "a '{what}' is not closed: add ')'"
            ))),
        }
    }

    fn call(&mut self, f: Func) -> Result<Expr, ParseError> {
        if f == Func::Atan2 {
            if self.bump() != Some(T::Open) {
                return Err(ParseError::new("write atan2 as atan2(y, x)"));
            }
            let y = self.expr()?;
            if self.bump() != Some(T::Comma) {
                return Err(ParseError::new("write atan2 as atan2(y, x)"));
            }
            let x = self.expr()?;
            self.close("atan2(")?;
            return Ok(Expr::Atan2(bx(y), bx(x)));
        }
        // `sqrt(7)`, or without brackets `sqrt 7`, `sin 2t` (the product written against it).
        let arg = if self.peek() == Some(&T::Open) {
            self.bump();
            let v = self.expr()?;
            self.close("(")?;
            v
        } else {
            self.enter()?;
            let v = self.tight_product();
            self.leave();
            v?
        };
        Ok(Expr::Call(f, bx(arg)))
    }
}

/// Where an expression is evaluated.
pub(super) struct Env<'a> {
    pub(super) t: f64,
    pub(super) constants: &'a [f64],
    /// +1 or −1: which branch of a ± is taken.
    pub(super) pm: f64,
}

fn real(x: f64) -> Complex64 {
    Complex64::new(x, 0.0)
}

/// Where an expression is evaluated with complex constants (`A e^((−1 + 2.83i)t)`).
pub(super) struct ComplexEnv<'a> {
    pub(super) t: f64,
    pub(super) constants: &'a [Complex64],
}

pub(super) fn eval(e: &Expr, env: &Env) -> Result<Complex64, ParseError> {
    let constant = |i: usize| real(env.constants.get(i).copied().unwrap_or(0.0));
    eval_with(e, env.t, env.pm, &constant)
}

pub(super) fn eval_complex(e: &Expr, env: &ComplexEnv) -> Result<Complex64, ParseError> {
    let constant = |i: usize| env.constants.get(i).copied().unwrap_or_default();
    eval_with(e, env.t, 1.0, &constant)
}

fn eval_with(
    e: &Expr,
    t: f64,
    pm: f64,
    constant: &dyn Fn(usize) -> Complex64,
) -> Result<Complex64, ParseError> {
    let eval = |e: &Expr, _: &()| eval_with(e, t, pm, constant);
    let env = &();
    Ok(match e {
        Expr::Num(v) => real(*v),
        Expr::Pi => real(PI),
        Expr::E => real(std::f64::consts::E),
        Expr::I => Complex64::new(0.0, 1.0),
        Expr::T => real(t),
        Expr::Const(i) => constant(*i),
        Expr::Neg(a) => -eval(a, env)?,
        Expr::Add(a, b) => eval(a, env)? + eval(b, env)?,
        Expr::Sub(a, b) => eval(a, env)? - eval(b, env)?,
        Expr::PlusMinus(a, b) => eval(a, env)? + eval(b, env)? * pm,
        Expr::Mul(a, b) => {
            let (x, y) = (eval(a, env)?, eval(b, env)?);
            if x.im == 0.0 && y.im == 0.0 {
                real(x.re * y.re)
            } else {
                x * y
            }
        }
        Expr::Div(a, b) => divide(eval(a, env)?, eval(b, env)?)?,
        Expr::Pow(a, b) => pow(eval(a, env)?, eval(b, env)?)?,
        Expr::Scale(a, u) => eval(a, env)? * u.factor,
        Expr::Atan2(y, x) => {
            let (y, x) = (eval(y, env)?, eval(x, env)?);
            if y.im != 0.0 || x.im != 0.0 {
                return Err(ParseError::new("atan2 takes two real numbers"));
            }
            real(y.re.atan2(x.re))
        }
        Expr::Call(f, a) => {
            let arg = eval(a, env)?;
            match f {
                Func::Sqrt => sqrt(arg),
                Func::Atan => {
                    if arg.im == 0.0 {
                        real(arg.re.atan())
                    } else {
                        arg.atan()
                    }
                }
                Func::Sin if arg.im == 0.0 => real(arg.re.sin()),
                Func::Cos if arg.im == 0.0 => real(arg.re.cos()),
                Func::Tan if arg.im == 0.0 => real(arg.re.tan()),
                Func::Exp if arg.im == 0.0 => real(arg.re.exp()),
                Func::Sin => arg.sin(),
                Func::Cos => arg.cos(),
                Func::Tan => arg.tan(),
                Func::Exp => arg.exp(),
                Func::Ln => {
                    if arg.norm() == 0.0 {
                        return Err(ParseError::new("ln(0) has no value"));
                    }
                    if arg.im == 0.0 && arg.re > 0.0 {
                        real(arg.re.ln())
                    } else {
                        arg.ln()
                    }
                }
                Func::Abs => real(arg.norm()),
                Func::Re => real(arg.re),
                Func::Im => real(arg.im),
                Func::Atan2 => real(f64::NAN),
            }
        }
    })
}

fn sqrt(v: Complex64) -> Complex64 {
    if v.im == 0.0 && v.re >= 0.0 {
        real(v.re.sqrt())
    } else if v.im == 0.0 {
        Complex64::new(0.0, (-v.re).sqrt())
    } else {
        v.sqrt()
    }
}

fn divide(a: Complex64, b: Complex64) -> Result<Complex64, ParseError> {
    if b.norm() == 0.0 {
        return Err(ParseError::new("that expression divides by zero"));
    }
    if a.im == 0.0 && b.im == 0.0 {
        return Ok(real(a.re / b.re));
    }
    Ok(a / b)
}

fn pow(base: Complex64, exponent: Complex64) -> Result<Complex64, ParseError> {
    if base.im == 0.0 && exponent.im == 0.0 {
        let (b, x) = (base.re, exponent.re);
        if b >= 0.0 {
            if b == 0.0 && x < 0.0 {
                return Err(ParseError::new(
                    "that expression divides by zero (0 to a negative power)",
                ));
            }
            return Ok(real(b.powf(x)));
        }
        if x.fract() == 0.0 && x.abs() <= 1024.0 {
            return Ok(real(b.powi(x as i32)));
        }
    }
    if base.norm() == 0.0 {
        return if exponent.re > 0.0 {
            Ok(real(0.0))
        } else {
            Err(ParseError::new("0 to that power has no value"))
        };
    }
    Ok(base.powc(exponent))
}

/// How tightly an expression binds, for writing it back with the brackets it needs.
fn precedence(e: &Expr) -> u8 {
    match e {
        Expr::Add(..) | Expr::Sub(..) | Expr::PlusMinus(..) => 1,
        Expr::Mul(..) | Expr::Div(..) => 2,
        Expr::Neg(..) => 3,
        Expr::Pow(..) => 4,
        Expr::Scale(..) => 4,
        _ => 5,
    }
}

fn number_text(x: f64) -> String {
    let s = format!("{x}");
    if s.len() > 12 {
        crate::format::sig(x, 10)
    } else {
        s
    }
}

/// Writes an expression back in the tutor's notation: `0.354·cos(2.65t − 1.21)`.
pub(super) fn show(e: &Expr, names: &[String]) -> String {
    let wrap = |child: &Expr, min: u8| {
        let s = show(child, names);
        if precedence(child) < min {
            format!("({s})")
        } else {
            s
        }
    };
    match e {
        Expr::Num(v) => number_text(*v),
        Expr::Pi => "π".to_string(),
        Expr::E => "e".to_string(),
        Expr::I => "i".to_string(),
        Expr::T => "t".to_string(),
        Expr::Const(i) => names.get(*i).cloned().unwrap_or_else(|| "?".to_string()),
        Expr::Neg(a) => format!("−{}", wrap(a, 3)),
        Expr::Add(a, b) => match &**b {
            Expr::Neg(inner) => format!("{} − {}", wrap(a, 1), wrap(inner, 2)),
            _ => format!("{} + {}", wrap(a, 1), wrap(b, 2)),
        },
        Expr::Sub(a, b) => format!("{} − {}", wrap(a, 1), wrap(b, 2)),
        Expr::PlusMinus(a, b) => {
            if **a == Expr::Num(0.0) {
                format!("±{}", wrap(b, 2))
            } else {
                format!("{} ± {}", wrap(a, 1), wrap(b, 2))
            }
        }
        Expr::Mul(a, b) => {
            let left = wrap(a, 2);
            let right = wrap(b, 4);
            // A number against a letter or a bracket reads as a product: 2.65t, 3sin(t).
            let number = match &**a {
                Expr::Num(_) => true,
                Expr::Neg(inner) => matches!(**inner, Expr::Num(_)),
                _ => false,
            };
            let tight = number
                && right
                    .chars()
                    .next()
                    .is_some_and(|c| c.is_alphabetic() || c == '(' || c == 'π');
            if tight {
                format!("{left}{right}")
            } else {
                format!("{left}·{right}")
            }
        }
        Expr::Div(a, b) => format!("{}/{}", wrap(a, 2), wrap(b, 3)),
        Expr::Pow(a, b) => format!("{}^{}", wrap(a, 5), wrap(b, 5)),
        Expr::Scale(a, u) => {
            if u.shown == "°" {
                format!("{}°", wrap(a, 5))
            } else {
                format!("{} {}", wrap(a, 5), u.shown)
            }
        }
        Expr::Call(f, a) => format!("{}({})", f.name(), show(a, names)),
        Expr::Atan2(y, x) => format!("atan2({}, {})", show(y, names), show(x, names)),
    }
}
