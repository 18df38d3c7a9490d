//! Rules: the text-rule parser, rule tables, and the compiled form the engine evaluates.
//!
//! Grammar (keywords are case-insensitive; `and` binds tighter than `or`):
//! ```text
//! rule        := "if" expr "then" consequent ("and" consequent)* ("with" NUMBER)?
//! expr        := conj ("or" conj)*
//! conj        := factor ("and" factor)*
//! factor      := "not" factor | "(" expr ")" | VARIABLE "is" hedge* TERM
//! hedge       := "not" | "very" | "somewhat" | "extremely" | "seldom" | "any"
//! consequent  := VARIABLE "is" TERM
//! ```

use crate::error::{Error, Result};
use crate::math::sqrt;
use crate::spec::RuleTableSpec;
use alloc::boxed::Box;
use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;

/// A linguistic hedge, applied to a membership degree.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Hedge {
    /// `1 - mu`.
    Not,
    /// `mu^2`.
    Very,
    /// `sqrt(mu)`.
    Somewhat,
    /// `2 mu^2` below 0.5, `1 - 2 (1 - mu)^2` above (fuzzylite's `extremely`).
    Extremely,
    /// `sqrt(mu / 2)` below 0.5, `1 - sqrt((1 - mu) / 2)` above (fuzzylite's `seldom`).
    Seldom,
    /// Always 1.
    Any,
}

impl Hedge {
    fn from_word(w: &str) -> Option<Hedge> {
        Some(match w {
            "not" => Hedge::Not,
            "very" => Hedge::Very,
            "somewhat" => Hedge::Somewhat,
            "extremely" => Hedge::Extremely,
            "seldom" => Hedge::Seldom,
            "any" => Hedge::Any,
            _ => return None,
        })
    }

    /// The hedge's word in rule text.
    pub fn word(self) -> &'static str {
        match self {
            Hedge::Not => "not",
            Hedge::Very => "very",
            Hedge::Somewhat => "somewhat",
            Hedge::Extremely => "extremely",
            Hedge::Seldom => "seldom",
            Hedge::Any => "any",
        }
    }

    /// Applies the hedge to a degree.
    #[inline]
    pub fn apply(self, mu: f64) -> f64 {
        match self {
            Hedge::Not => 1.0 - mu,
            Hedge::Very => mu * mu,
            Hedge::Somewhat => sqrt(mu),
            Hedge::Extremely => {
                if mu <= 0.5 {
                    2.0 * mu * mu
                } else {
                    let t = 1.0 - mu;
                    1.0 - 2.0 * t * t
                }
            }
            Hedge::Seldom => {
                if mu <= 0.5 {
                    sqrt(0.5 * mu)
                } else {
                    1.0 - sqrt(0.5 * (1.0 - mu))
                }
            }
            Hedge::Any => 1.0,
        }
    }
}

/// The condition of a rule, as parsed (names not yet resolved).
#[derive(Clone, Debug, PartialEq)]
pub enum Antecedent {
    /// `VARIABLE is hedges... TERM`.
    Is {
        /// Input variable name.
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

#[derive(Clone, Debug, PartialEq)]
enum Tok<'a> {
    Word(&'a str, usize),
    Open(usize),
    Close(usize),
    Num(f64, usize),
    End(usize),
}

fn tokenize(text: &str) -> core::result::Result<Vec<Tok<'_>>, (usize, String)> {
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
        } else if c.is_ascii_alphanumeric()
            || c == b'_'
            || c == b'.'
            || c == b'-'
            || c == b'+'
            || c >= 0x80
        {
            let start = i;
            while i < b.len() {
                let c = b[i];
                if c.is_ascii_alphanumeric()
                    || c == b'_'
                    || c == b'.'
                    || c == b'-'
                    || c == b'+'
                    || c >= 0x80
                {
                    i += 1;
                } else {
                    break;
                }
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
            return Err((
                i,
                format!(
                    "unexpected character `{}`",
                    text[i..].chars().next().unwrap_or('?')
                ),
            ));
        }
    }
    out.push(Tok::End(text.len()));
    Ok(out)
}

struct Parser<'a> {
    toks: Vec<Tok<'a>>,
    pos: usize,
}

type PResult<T> = core::result::Result<T, (usize, String)>;

fn is_kw(w: &str, kw: &str) -> bool {
    w.eq_ignore_ascii_case(kw)
}

const KEYWORDS: [&str; 6] = ["if", "then", "and", "or", "is", "with"];

impl<'a> Parser<'a> {
    fn peek(&self) -> &Tok<'a> {
        &self.toks[self.pos.min(self.toks.len() - 1)]
    }
    fn at(&self) -> usize {
        match *self.peek() {
            Tok::Word(_, p) | Tok::Open(p) | Tok::Close(p) | Tok::Num(_, p) | Tok::End(p) => p,
        }
    }
    fn bump(&mut self) {
        if self.pos < self.toks.len() - 1 {
            self.pos += 1;
        }
    }
    fn keyword(&mut self, kw: &str) -> bool {
        if let Tok::Word(w, _) = *self.peek() {
            if is_kw(w, kw) {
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
            Err((
                self.at(),
                format!("expected `{kw}`, found {}", self.describe()),
            ))
        }
    }
    fn describe(&self) -> String {
        match self.peek() {
            Tok::Word(w, _) => format!("`{w}`"),
            Tok::Open(_) => "`(`".into(),
            Tok::Close(_) => "`)`".into(),
            Tok::Num(v, _) => format!("number {v}"),
            Tok::End(_) => "the end of the rule".into(),
        }
    }
    fn name(&mut self, what: &str) -> PResult<String> {
        if let Tok::Word(w, p) = *self.peek() {
            if KEYWORDS.iter().any(|k| is_kw(w, k)) {
                return Err((p, format!("expected {what}, found keyword `{w}`")));
            }
            self.bump();
            return Ok(w.to_string());
        }
        Err((
            self.at(),
            format!("expected {what}, found {}", self.describe()),
        ))
    }
    fn expr(&mut self, depth: usize) -> PResult<Antecedent> {
        if depth > 64 {
            return Err((self.at(), "expression nested too deeply".into()));
        }
        let mut left = self.conj(depth)?;
        while self.keyword("or") {
            let right = self.conj(depth)?;
            left = Antecedent::Or(Box::new(left), Box::new(right));
        }
        Ok(left)
    }
    fn conj(&mut self, depth: usize) -> PResult<Antecedent> {
        let mut left = self.factor(depth)?;
        loop {
            // `and` inside the antecedent; stop before `then`.
            if let Tok::Word(w, _) = *self.peek() {
                if is_kw(w, "and") {
                    self.bump();
                    let right = self.factor(depth)?;
                    left = Antecedent::And(Box::new(left), Box::new(right));
                    continue;
                }
            }
            return Ok(left);
        }
    }
    fn factor(&mut self, depth: usize) -> PResult<Antecedent> {
        if self.keyword("not") {
            return Ok(Antecedent::Not(Box::new(self.factor(depth + 1)?)));
        }
        if let Tok::Open(_) = self.peek() {
            self.bump();
            let e = self.expr(depth + 1)?;
            if let Tok::Close(_) = self.peek() {
                self.bump();
                return Ok(e);
            }
            return Err((
                self.at(),
                format!("expected `)`, found {}", self.describe()),
            ));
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
            let next_is_name = match self.toks.get(self.pos + 1) {
                Some(Tok::Word(n, _)) => !KEYWORDS.iter().any(|k| is_kw(n, k)),
                _ => false,
            };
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
                return Err((self.at(), "too many hedges".into()));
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
}

/// Parses one text rule. The error gives the character offset and what was expected.
///
/// ```
/// use fuzzy_core::rule::{parse_rule, Antecedent};
/// let r = parse_rule("if E is NB and EC is not Z then U is PB with 0.5").unwrap();
/// assert_eq!(r.weight, 0.5);
/// assert_eq!(r.consequents, vec![("U".to_string(), "PB".to_string())]);
/// assert!(matches!(r.antecedent, Antecedent::And(..)));
/// ```
pub fn parse_rule(text: &str) -> core::result::Result<Rule, (usize, String)> {
    let toks = tokenize(text)?;
    let mut p = Parser { toks, pos: 0 };
    p.expect_kw("if")?;
    let antecedent = p.expr(0)?;
    p.expect_kw("then")?;
    let mut consequents = Vec::new();
    let mut consequent_hedges = Vec::new();
    loop {
        let v = p.name("an output variable")?;
        p.expect_kw("is")?;
        // Hedges: words before the term (a term may itself be called `very`).
        let mut hedges = Vec::new();
        while let Tok::Word(w, pos) = *p.peek() {
            let Some(h) = Hedge::from_word(&w.to_ascii_lowercase()) else {
                break;
            };
            let next_is_name = match p.toks.get(p.pos + 1) {
                Some(Tok::Word(n, _)) => !KEYWORDS.iter().any(|k| is_kw(n, k)),
                _ => false,
            };
            if !next_is_name {
                break;
            }
            if h == Hedge::Any {
                return Err((pos, "`any` cannot qualify a consequent".into()));
            }
            hedges.push(h);
            p.bump();
            if hedges.len() > 16 {
                return Err((p.at(), "too many hedges".into()));
            }
        }
        let t = p.name("a term")?;
        consequents.push((v, t));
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
                    return Err((pos, format!("weight must be in [0, 1], got {v}")));
                }
                weight = v;
                p.bump();
            }
            _ => {
                return Err((
                    p.at(),
                    format!("expected a weight after `with`, found {}", p.describe()),
                ));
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
        Err((
            p.at(),
            format!("expected the end of the rule, found {}", p.describe()),
        ))
    }
}

impl core::fmt::Display for Antecedent {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Antecedent::Is {
                variable,
                hedges,
                term,
            } => {
                write!(f, "{variable} is")?;
                for h in hedges {
                    write!(f, " {}", h.word())?;
                }
                if !term.is_empty() {
                    write!(f, " {term}")?;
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
            write!(f, "{v} is ")?;
            for h in self.consequent_hedges.get(i).into_iter().flatten() {
                write!(f, "{} ", h.word())?;
            }
            write!(f, "{t}")?;
        }
        if self.weight != 1.0 {
            write!(f, " with {}", self.weight)?;
        }
        Ok(())
    }
}

/// Names the engine resolves rule text against.
pub(crate) trait Names {
    fn input(&self, name: &str) -> Option<usize>;
    fn input_term(&self, input: usize, term: &str) -> Option<usize>;
    fn output(&self, name: &str) -> Option<usize>;
    fn output_term(&self, output: usize, term: &str) -> Option<usize>;
    /// Whether input `i` (or output `i`, with `output`) is enabled.
    fn enabled(&self, output: bool, i: usize) -> bool;
}

/// One step of a compiled antecedent, evaluated on a small stack.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Op {
    /// Push the membership degree with this flat index.
    Load(u32),
    /// Push the activation so far of the output term with this flat cut index (a proposition
    /// about an output, as fuzzylite chains rule blocks).
    LoadCut(u32),
    /// Push 0: a proposition about a disabled variable, whatever its hedges.
    Zero,
    /// Apply a hedge to the top.
    Hedge(Hedge),
    /// Conjunction of the top two.
    And,
    /// Disjunction of the top two.
    Or,
    /// Complement of the top.
    Not,
}

/// Where the flat indices of each variable's terms start.
pub(crate) struct Offsets<'a> {
    /// Into the memberships, per input.
    pub inputs: &'a [usize],
    /// Into the cuts, per output.
    pub outputs: &'a [usize],
}

fn compile_expr(
    a: &Antecedent,
    names: &dyn Names,
    offsets: &Offsets<'_>,
    out: &mut Vec<Op>,
) -> core::result::Result<(), (String, Option<String>)> {
    match a {
        Antecedent::Is {
            variable,
            hedges,
            term,
        } => {
            // `X is any` (no term) loads any term: the `any` hedge ignores it.
            let any = term.is_empty();
            if let Some(v) = names.input(variable) {
                let t = if any {
                    Some(0)
                } else {
                    names.input_term(v, term)
                }
                .ok_or_else(|| (variable.clone(), Some(term.clone())))?;
                if !names.enabled(false, v) {
                    out.push(Op::Zero);
                    return Ok(());
                }
                out.push(Op::Load((offsets.inputs[v] + t) as u32));
            } else {
                let v = names
                    .output(variable)
                    .ok_or_else(|| (variable.clone(), None))?;
                let t = if any {
                    Some(0)
                } else {
                    names.output_term(v, term)
                }
                .ok_or_else(|| (variable.clone(), Some(term.clone())))?;
                if !names.enabled(true, v) {
                    out.push(Op::Zero);
                    return Ok(());
                }
                out.push(Op::LoadCut((offsets.outputs[v] + t) as u32));
            }
            for h in hedges.iter().rev() {
                out.push(Op::Hedge(*h));
            }
        }
        Antecedent::And(x, y) => {
            compile_expr(x, names, offsets, out)?;
            compile_expr(y, names, offsets, out)?;
            out.push(Op::And);
        }
        Antecedent::Or(x, y) => {
            compile_expr(x, names, offsets, out)?;
            compile_expr(y, names, offsets, out)?;
            out.push(Op::Or);
        }
        Antecedent::Not(x) => {
            compile_expr(x, names, offsets, out)?;
            out.push(Op::Not);
        }
    }
    Ok(())
}

/// A compiled rule: the antecedent program and the `(output, term)` consequents with their
/// hedges.
pub(crate) type CompiledRule = (Vec<Op>, Vec<(u32, u32)>, Vec<Vec<Hedge>>);

/// Compiles a parsed rule against the engine's names: `(ops, consequents)`.
pub(crate) fn compile_rule(
    index: usize,
    text: &str,
    rule: &Rule,
    names: &dyn Names,
    offsets: &Offsets<'_>,
) -> Result<CompiledRule> {
    let mut ops = Vec::new();
    compile_expr(&rule.antecedent, names, offsets, &mut ops).map_err(|(v, t)| match t {
        None => Error::UnknownVariable {
            index,
            rule: text.into(),
            name: v,
        },
        Some(term) => Error::UnknownTerm {
            index,
            rule: text.into(),
            variable: v,
            term,
        },
    })?;
    let mut cons = Vec::new();
    let mut hedges = Vec::new();
    for (v, t) in &rule.consequents {
        let o = names.output(v).ok_or_else(|| Error::UnknownVariable {
            index,
            rule: text.into(),
            name: v.clone(),
        })?;
        let k = names.output_term(o, t).ok_or_else(|| Error::UnknownTerm {
            index,
            rule: text.into(),
            variable: v.clone(),
            term: t.clone(),
        })?;
        cons.push((o as u32, k as u32));
        hedges.push(
            rule.consequent_hedges
                .get(cons.len() - 1)
                .cloned()
                .unwrap_or_default(),
        );
        if !names.enabled(true, o) {
            // A disabled output receives nothing.
            cons.pop();
            hedges.pop();
        }
    }
    Ok((ops, cons, hedges))
}

/// Expands a rule table into text rules, row by row. `terms_of(name)` lists a variable's terms.
pub(crate) fn expand_table(
    table: &RuleTableSpec,
    index: usize,
    terms_of: &dyn Fn(&str) -> Option<Vec<String>>,
) -> Result<Vec<String>> {
    let path = format!("rules.tables[{index}]");
    let lookup = |name: &str, what: &str| {
        terms_of(name).ok_or_else(|| Error::Parameter {
            path: format!("{path}.{what}"),
            message: format!("no variable named `{name}`"),
        })
    };
    let rows = match &table.row_terms {
        Some(r) => r.clone(),
        None => lookup(&table.rows, "rows")?,
    };
    let cols = match &table.column_terms {
        Some(c) => c.clone(),
        None => lookup(&table.columns, "columns")?,
    };
    lookup(&table.output, "output")?;
    if table.cells.len() != rows.len() {
        return Err(Error::Parameter {
            path: format!("{path}.cells"),
            message: format!(
                "has {} rows, but `{}` has {} row terms",
                table.cells.len(),
                table.rows,
                rows.len()
            ),
        });
    }
    let mut out = Vec::new();
    for (r, row) in table.cells.iter().enumerate() {
        if row.len() != cols.len() {
            return Err(Error::Parameter {
                path: format!("{path}.cells[{r}]"),
                message: format!(
                    "row `{}` has {} cells, but `{}` has {} column terms",
                    rows[r],
                    row.len(),
                    table.columns,
                    cols.len()
                ),
            });
        }
        for (c, cell) in row.iter().enumerate() {
            let cell = cell.trim();
            if cell.is_empty() || cell == "-" || cell == "~" {
                continue;
            }
            out.push(format!(
                "if {} is {} and {} is {} then {} is {}",
                table.columns, cols[c], table.rows, rows[r], table.output, cell
            ));
        }
    }
    Ok(out)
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
        let (pos, msg) = parse_rule("if A is then O is o").unwrap_err();
        assert_eq!(pos, 8);
        assert!(msg.contains("expected a term"), "{msg}");
        let (_, msg) = parse_rule("if A is x then O is o with 2").unwrap_err();
        assert!(msg.contains("weight"), "{msg}");
        let (_, msg) = parse_rule("A is x then O is o").unwrap_err();
        assert!(msg.contains("expected `if`"), "{msg}");
        let (_, msg) = parse_rule("if (A is x then O is o").unwrap_err();
        assert!(msg.contains("expected `)`"), "{msg}");
        let (_, msg) = parse_rule("if A is x then O is o extra").unwrap_err();
        assert!(msg.contains("end of the rule"), "{msg}");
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
                .1
                .contains("consequent")
        );
        assert!(parse_rule("if A is x ; then").is_err());
        let deep = format!(
            "if {}A is x{} then O is o",
            "(".repeat(100),
            ")".repeat(100)
        );
        assert!(parse_rule(&deep).unwrap_err().1.contains("deeply"));
    }

    #[test]
    fn hedge_values() {
        assert_eq!(Hedge::Very.apply(0.5), 0.25);
        assert_eq!(Hedge::Not.apply(0.25), 0.75);
        assert_eq!(Hedge::Any.apply(0.0), 1.0);
        let r = parse_rule("if x is any then y is b").unwrap();
        assert_eq!(r.to_string(), "if x is any then y is b");
        let r = parse_rule("if x is not any and z is very any then y is b").unwrap();
        assert_eq!(
            r.to_string(),
            "if x is not any and z is very any then y is b"
        );
        assert!((Hedge::Extremely.apply(0.25) - 0.125).abs() < 1e-15);
        assert!((Hedge::Seldom.apply(0.5) - 0.5).abs() < 1e-15);
    }
}
