//! The text-rule parser: tokens, then recursive descent over the grammar of [`super`], bounded
//! in depth so that no input can exhaust the stack.

use super::{Antecedent, Rule, is_keyword};
use crate::error::SyntaxError;
use crate::hedge::Hedge;
use alloc::boxed::Box;
use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;

#[derive(Clone, Debug, PartialEq)]
enum Tok<'a> {
    Word(&'a str, usize),
    /// A name between double quotes: never a keyword, a hedge or a number.
    Quoted(&'a str, usize),
    Open(usize),
    Close(usize),
    Num(f64, usize),
    End(usize),
}

type PResult<T> = core::result::Result<T, SyntaxError>;

fn err<T>(position: usize, message: impl Into<String>) -> PResult<T> {
    Err(SyntaxError::new(position, message))
}

/// A byte that can stand in a bare (unquoted) word of a rule.
pub(super) fn is_word_byte(c: u8) -> bool {
    c.is_ascii_alphanumeric() || c == b'_' || c == b'.' || c == b'-' || c == b'+' || c >= 0x80
}

fn tokenize(text: &str) -> PResult<Vec<Tok<'_>>> {
    let mut out = Vec::new();
    let b = text.as_bytes();
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        if c.is_ascii_whitespace() {
            i += 1;
        } else if c == b'(' {
            out.push(Tok::Open(i));
            i += 1;
        } else if c == b')' {
            out.push(Tok::Close(i));
            i += 1;
        } else if c == b'"' {
            let Some(len) = text[i + 1..].find('"') else {
                return err(i, "a quoted name needs its closing `\"`");
            };
            if len == 0 {
                return err(i, "a quoted name cannot be empty");
            }
            out.push(Tok::Quoted(&text[i + 1..i + 1 + len], i));
            i += len + 2;
        } else if is_word_byte(c) {
            let start = i;
            while i < b.len() && is_word_byte(b[i]) {
                i += 1;
            }
            let w = &text[start..i];
            let first = w.as_bytes()[0];
            if first.is_ascii_digit() || first == b'.' || first == b'-' || first == b'+' {
                match w.parse::<f64>() {
                    Ok(v) => out.push(Tok::Num(v, start)),
                    Err(_) => out.push(Tok::Word(w, start)),
                }
            } else {
                out.push(Tok::Word(w, start));
            }
        } else {
            return err(
                i,
                format!(
                    "unexpected character `{}`",
                    text[i..].chars().next().unwrap_or('?')
                ),
            );
        }
    }
    out.push(Tok::End(text.len()));
    Ok(out)
}

struct Parser<'a> {
    toks: Vec<Tok<'a>>,
    pos: usize,
    /// The `and`, `or` and `not` read so far: each is a level of the rule's tree, which the
    /// compiler, the printer and `Drop` walk recursively.
    operators: usize,
}

/// The most `and`, `or` and `not` a rule may hold: the depth of its tree (a flat chain of
/// `and` is as deep as it is long) is bounded by it, so no rule can exhaust the stack.
pub const MAX_OPERATORS: usize = 4096;

impl<'a> Parser<'a> {
    fn peek(&self) -> &Tok<'a> {
        &self.toks[self.pos.min(self.toks.len() - 1)]
    }
    fn at(&self) -> usize {
        match *self.peek() {
            Tok::Word(_, p)
            | Tok::Quoted(_, p)
            | Tok::Open(p)
            | Tok::Close(p)
            | Tok::Num(_, p)
            | Tok::End(p) => p,
        }
    }
    fn bump(&mut self) {
        if self.pos < self.toks.len() - 1 {
            self.pos += 1;
        }
    }
    fn keyword(&mut self, kw: &str) -> bool {
        if let Tok::Word(w, _) = *self.peek() {
            if w.eq_ignore_ascii_case(kw) {
                self.bump();
                return true;
            }
        }
        false
    }
    fn expect_kw(&mut self, kw: &str) -> PResult<()> {
        if self.keyword(kw) {
            Ok(())
        } else {
            err(
                self.at(),
                format!("expected `{kw}`, found {}", self.describe()),
            )
        }
    }
    fn describe(&self) -> String {
        match self.peek() {
            Tok::Word(w, _) => format!("`{w}`"),
            Tok::Quoted(w, _) => format!("`\"{w}\"`"),
            Tok::Open(_) => "`(`".into(),
            Tok::Close(_) => "`)`".into(),
            Tok::Num(v, _) => format!("number {v}"),
            Tok::End(_) => "the end of the rule".into(),
        }
    }
    fn name(&mut self, what: &str) -> PResult<String> {
        if let Tok::Quoted(w, _) = *self.peek() {
            self.bump();
            return Ok(w.to_string());
        }
        if let Tok::Word(w, p) = *self.peek() {
            if is_keyword(w) {
                return err(p, format!("expected {what}, found keyword `{w}`"));
            }
            self.bump();
            return Ok(w.to_string());
        }
        err(
            self.at(),
            format!("expected {what}, found {}", self.describe()),
        )
    }
    /// Whether the token after the current one is a word that is not a keyword: then the
    /// current word is a hedge, else it is the term itself (a term may be called `very`).
    fn next_is_name(&self) -> bool {
        match self.toks.get(self.pos + 1) {
            Some(Tok::Word(n, _)) => !is_keyword(n),
            Some(Tok::Quoted(..)) => true,
            Some(Tok::Open(_) | Tok::Close(_) | Tok::Num(..) | Tok::End(_)) | None => false,
        }
    }
    fn count_operator(&mut self) -> PResult<()> {
        self.operators += 1;
        if self.operators > MAX_OPERATORS {
            return err(
                self.at(),
                format!("a rule holds at most {MAX_OPERATORS} `and`, `or` and `not`"),
            );
        }
        Ok(())
    }
    fn expr(&mut self, depth: usize) -> PResult<Antecedent> {
        if depth > 64 {
            return err(self.at(), "expression nested too deeply");
        }
        let mut left = self.conj(depth)?;
        while self.keyword("or") {
            self.count_operator()?;
            let right = self.conj(depth)?;
            left = Antecedent::Or(Box::new(left), Box::new(right));
        }
        Ok(left)
    }
    fn conj(&mut self, depth: usize) -> PResult<Antecedent> {
        let mut left = self.factor(depth)?;
        // `and` inside the antecedent; `then` ends it.
        while self.keyword("and") {
            self.count_operator()?;
            let right = self.factor(depth)?;
            left = Antecedent::And(Box::new(left), Box::new(right));
        }
        Ok(left)
    }
    fn factor(&mut self, depth: usize) -> PResult<Antecedent> {
        if self.keyword("not") {
            self.count_operator()?;
            return Ok(Antecedent::Not(Box::new(self.factor(depth + 1)?)));
        }
        if let Tok::Open(_) = self.peek() {
            self.bump();
            let e = self.expr(depth + 1)?;
            if let Tok::Close(_) = self.peek() {
                self.bump();
                return Ok(e);
            }
            return err(
                self.at(),
                format!("expected `)`, found {}", self.describe()),
            );
        }
        let variable = self.name("an input variable")?;
        self.expect_kw("is")?;
        let mut hedges = Vec::new();
        let mut term = None;
        // Hedges are the words before the term. `any` with no term after it (a keyword, `)` or
        // the end follows) is fuzzylite's always-true proposition `X is any`.
        while let Tok::Word(w, _) = self.peek() {
            let Some(h) = Hedge::from_word(&w.to_ascii_lowercase()) else {
                break;
            };
            let next_is_name = self.next_is_name();
            if h == Hedge::Any && !next_is_name {
                self.bump();
                hedges.push(h);
                term = Some(String::new());
                break;
            }
            if !next_is_name {
                break; // the word is the term itself (a term may be called `very`)
            }
            hedges.push(h);
            self.bump();
            if hedges.len() > 16 {
                return err(self.at(), "too many hedges");
            }
        }
        let term = match term {
            Some(t) => t,
            None => self.name("a term")?,
        };
        Ok(Antecedent::Is {
            variable,
            hedges,
            term,
        })
    }
    /// `VARIABLE is hedges... TERM` after `then` or `and`: the consequent and its hedges.
    fn consequent(&mut self) -> PResult<((String, String), Vec<Hedge>)> {
        let v = self.name("an output variable")?;
        self.expect_kw("is")?;
        // Hedges: words before the term (a term may itself be called `very`).
        let mut hedges = Vec::new();
        while let Tok::Word(w, pos) = *self.peek() {
            let Some(h) = Hedge::from_word(&w.to_ascii_lowercase()) else {
                break;
            };
            if !self.next_is_name() {
                break;
            }
            if h == Hedge::Any {
                return err(pos, "`any` cannot qualify a consequent");
            }
            hedges.push(h);
            self.bump();
            if hedges.len() > 16 {
                return err(self.at(), "too many hedges");
            }
        }
        let t = self.name("a term")?;
        Ok(((v, t), hedges))
    }
}

/// Parses one text rule. The error gives the character offset and what was expected.
///
/// ```
/// use fuzzy_core::{parse_rule, Antecedent};
/// let r = parse_rule("if E is NB and EC is not Z then U is PB with 0.5").unwrap();
/// assert_eq!(r.weight, 0.5);
/// assert_eq!(r.consequents, vec![("U".to_string(), "PB".to_string())]);
/// assert!(matches!(r.antecedent, Antecedent::And(..)));
/// ```
pub fn parse_rule(text: &str) -> core::result::Result<Rule, SyntaxError> {
    let toks = tokenize(text)?;
    let mut p = Parser {
        toks,
        pos: 0,
        operators: 0,
    };
    p.expect_kw("if")?;
    let antecedent = p.expr(0)?;
    p.expect_kw("then")?;
    let mut consequents = Vec::new();
    let mut consequent_hedges = Vec::new();
    loop {
        let (c, hedges) = p.consequent()?;
        consequents.push(c);
        consequent_hedges.push(hedges);
        if !p.keyword("and") {
            break;
        }
    }
    let mut weight = 1.0;
    if p.keyword("with") {
        match *p.peek() {
            Tok::Num(v, pos) => {
                if !(0.0..=1.0).contains(&v) {
                    return err(pos, format!("weight must be in [0, 1], got {v}"));
                }
                weight = v;
                p.bump();
            }
            _ => {
                return err(
                    p.at(),
                    format!("expected a weight after `with`, found {}", p.describe()),
                );
            }
        }
    }
    if let Tok::End(_) = p.peek() {
        Ok(Rule {
            antecedent,
            consequents,
            consequent_hedges,
            weight,
        })
    } else {
        err(
            p.at(),
            format!("expected the end of the rule, found {}", p.describe()),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn precedence_and_parentheses() {
        let r = parse_rule("if A is x or B is y and C is z then O is o").unwrap();
        assert!(
            matches!(r.antecedent, Antecedent::Or(_, ref rhs) if matches!(**rhs, Antecedent::And(..)))
        );
        let r = parse_rule("IF (A is x or B is y) AND C is z THEN O is o").unwrap();
        assert!(
            matches!(r.antecedent, Antecedent::And(ref lhs, _) if matches!(**lhs, Antecedent::Or(..)))
        );
        assert_eq!(
            r.to_string(),
            "if (A is x or B is y) and C is z then O is o"
        );
    }

    #[test]
    fn hedges_not_and_weight() {
        let r = parse_rule("if A is very not x and not B is y then O is o and P is p with 0.25")
            .unwrap();
        assert_eq!(r.weight, 0.25);
        assert_eq!(r.consequents.len(), 2);
        assert_eq!(
            r.to_string(),
            "if A is very not x and not B is y then O is o and P is p with 0.25"
        );
    }

    #[test]
    fn errors_point_at_the_problem() {
        let e = parse_rule("if A is then O is o").unwrap_err();
        assert_eq!(e.position, 8);
        assert!(e.message.contains("expected a term"), "{e}");
        let e = parse_rule("if A is x then O is o with 2").unwrap_err();
        assert!(e.message.contains("weight"), "{e}");
        let e = parse_rule("A is x then O is o").unwrap_err();
        assert!(e.message.contains("expected `if`"), "{e}");
        let e = parse_rule("if (A is x then O is o").unwrap_err();
        assert!(e.message.contains("expected `)`"), "{e}");
        let e = parse_rule("if A is x then O is o extra").unwrap_err();
        assert!(e.message.contains("end of the rule"), "{e}");
        let r = parse_rule("if A is x then O is very o and P is not somewhat p").unwrap();
        assert_eq!(
            r.consequent_hedges,
            [vec![Hedge::Very], vec![Hedge::Not, Hedge::Somewhat]]
        );
        assert_eq!(
            r.to_string(),
            "if A is x then O is very o and P is not somewhat p"
        );
        // A term may be called like a hedge.
        let r = parse_rule("if A is x then O is very").unwrap();
        assert_eq!(r.consequents[0].1, "very");
        assert!(
            parse_rule("if A is x then O is any o")
                .unwrap_err()
                .message
                .contains("consequent")
        );
        assert!(parse_rule("if A is x ; then").is_err());
        let deep = format!(
            "if {}A is x{} then O is o",
            "(".repeat(100),
            ")".repeat(100)
        );
        assert!(parse_rule(&deep).unwrap_err().message.contains("deeply"));
    }

    #[test]
    fn any_is_a_proposition() {
        let r = parse_rule("if x is any then y is b").unwrap();
        assert_eq!(r.to_string(), "if x is any then y is b");
        let r = parse_rule("if x is not any and z is very any then y is b").unwrap();
        assert_eq!(
            r.to_string(),
            "if x is not any and z is very any then y is b"
        );
    }
}
