//! Rules: their parsed form ([`Rule`], [`Antecedent`]), the text-rule parser ([`parse_rule`]),
//! rule tables expanded into text rules, and the compiled program the engine runs with its
//! interpreter.
//!
//! Grammar (keywords are case-insensitive; `and` binds tighter than `or`):
//! ```text
//! rule        := "if" expr "then" consequent ("and" consequent)* ("with" NUMBER)?
//! expr        := conj ("or" conj)*
//! conj        := factor ("and" factor)*
//! factor      := "not" factor | "(" expr ")" | VARIABLE "is" hedge* TERM
//! VARIABLE, TERM := a bare word | "\"" any characters but \" "\""   (see RuleName)
//! hedge       := "not" | "very" | "somewhat" | "extremely" | "seldom" | "any"
//! consequent  := VARIABLE "is" hedge* TERM
//! ```

mod parse;
pub(crate) mod program;
mod table;

pub use parse::parse_rule;
pub(crate) use table::expanded_rules;

use crate::hedge::Hedge;
use alloc::boxed::Box;
use alloc::string::String;
use alloc::vec::Vec;

/// The words that structure a rule: a variable or term cannot be called by one, and a word
/// before one of them is a term, not a hedge.
pub(crate) const KEYWORDS: [&str; 6] = ["if", "then", "and", "or", "is", "with"];

/// Whether `w` is one of the [`KEYWORDS`] (in any case).
pub(crate) fn is_keyword(w: &str) -> bool {
    KEYWORDS.iter().any(|k| w.eq_ignore_ascii_case(k))
}

/// Whether `w` cannot name a variable or a term: a keyword, or `not`, which also opens a
/// negated proposition (`not E is NB`), so that a variable called `not` would be ambiguous.
pub(crate) fn is_reserved(w: &str) -> bool {
    is_keyword(w) || w.eq_ignore_ascii_case(Hedge::Not.word())
}

/// A variable's or term's name as a rule writes it: bare where the rule parser reads it back as
/// that name (a word of letters, digits, `_`, `.`, `-`, `+` or non-ASCII characters that is not
/// reserved and does not read as a number), else between double quotes.
///
/// ```
/// use fuzzy_core::RuleName;
/// assert_eq!(RuleName("NB").to_string(), "NB");
/// assert_eq!(RuleName("Amount of Cloth").to_string(), "\"Amount of Cloth\"");
/// assert_eq!(RuleName("de/dt").to_string(), "\"de/dt\"");
/// ```
#[derive(Clone, Copy, Debug)]
pub struct RuleName<'a>(pub &'a str);

impl RuleName<'_> {
    /// Whether the name stands bare in a rule.
    pub fn is_bare(&self) -> bool {
        let n = self.0;
        let first = n.as_bytes().first().copied().unwrap_or(b' ');
        !n.is_empty()
            && n.bytes().all(parse::is_word_byte)
            && !is_reserved(n)
            // `X is any` is the always-true proposition: a term called `any` needs its quotes.
            && !n.eq_ignore_ascii_case(Hedge::Any.word())
            && !((first.is_ascii_digit() || first == b'.' || first == b'-' || first == b'+')
                && n.parse::<f64>().is_ok())
    }
}

impl core::fmt::Display for RuleName<'_> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        if self.is_bare() {
            f.write_str(self.0)
        } else {
            write!(f, "\"{}\"", self.0)
        }
    }
}

/// The condition of a rule, as parsed (names not yet resolved).
#[derive(Clone, Debug, PartialEq)]
pub enum Antecedent {
    /// `VARIABLE is hedges... TERM`.
    Is {
        /// The variable's name: an input, or an output whose activation so far the rule reads.
        variable: String,
        /// Hedges in the order written (the last one applies first).
        hedges: Vec<Hedge>,
        /// Term name.
        term: String,
    },
    /// Both.
    And(Box<Antecedent>, Box<Antecedent>),
    /// Either.
    Or(Box<Antecedent>, Box<Antecedent>),
    /// The complement.
    Not(Box<Antecedent>),
}

/// A parsed rule.
#[derive(Clone, Debug, PartialEq)]
pub struct Rule {
    /// The condition.
    pub antecedent: Antecedent,
    /// `(output variable, term)` pairs.
    pub consequents: Vec<(String, String)>,
    /// The hedges of each consequent, in the order written (the last applies first): they
    /// change the activation the consequent receives (`then U is very PB`, as fuzzylite).
    pub consequent_hedges: Vec<Vec<Hedge>>,
    /// The weight (default 1), in `[0, 1]`.
    pub weight: f64,
}

impl core::fmt::Display for Antecedent {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Antecedent::Is {
                variable,
                hedges,
                term,
            } => {
                write!(f, "{} is", RuleName(variable))?;
                for h in hedges {
                    write!(f, " {}", h.word())?;
                }
                if !term.is_empty() {
                    write!(f, " {}", RuleName(term))?;
                }
                Ok(())
            }
            // Operators group to the left: a right operand of the same operator keeps its
            // parentheses, so that the text parses back to the same tree.
            Antecedent::And(a, b) => {
                fmt_operand(f, a, matches!(**a, Antecedent::Or(..)))?;
                write!(f, " and ")?;
                fmt_operand(
                    f,
                    b,
                    matches!(**b, Antecedent::Or(..) | Antecedent::And(..)),
                )
            }
            Antecedent::Or(a, b) => {
                fmt_operand(f, a, false)?;
                write!(f, " or ")?;
                fmt_operand(f, b, matches!(**b, Antecedent::Or(..)))
            }
            Antecedent::Not(a) => {
                write!(f, "not ")?;
                match **a {
                    Antecedent::Is { .. } | Antecedent::Not(_) => write!(f, "{a}"),
                    _ => write!(f, "({a})"),
                }
            }
        }
    }
}

fn fmt_operand(f: &mut core::fmt::Formatter<'_>, a: &Antecedent, paren: bool) -> core::fmt::Result {
    if paren {
        write!(f, "({a})")
    } else {
        write!(f, "{a}")
    }
}

impl core::fmt::Display for Rule {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "if {} then ", self.antecedent)?;
        for (i, (v, t)) in self.consequents.iter().enumerate() {
            if i > 0 {
                write!(f, " and ")?;
            }
            write!(f, "{} is ", RuleName(v))?;
            for h in self.consequent_hedges.get(i).into_iter().flatten() {
                write!(f, "{} ", h.word())?;
            }
            write!(f, "{}", RuleName(t))?;
        }
        if self.weight != 1.0 {
            write!(f, " with {}", self.weight)?;
        }
        Ok(())
    }
}
