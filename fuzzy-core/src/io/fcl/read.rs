//! Reading FCL: the text cut into statements (each with its line and column), then one pass
//! over the blocks that fills a draft of every variable and rule block, then the draft checked
//! and turned into an [`EngineSpec`].

use super::{MAX_BYTES, partner, snorm_names, tnorm_names};
use crate::activation::Activation;
use crate::defuzz::{Defuzzifier, Integration, Method};
use crate::error::Result;
use crate::io::{fll, located};
use crate::norm::{SNorm, TNorm};
use crate::rule::{Antecedent, parse_rule};
use crate::spec::{
    EngineSpec, FUZZYLITE_RESOLUTION, FUZZYLITE_THRESHOLD, Inference, InputSpec, OutOfRange,
    OutputSpec, RuleBaseSpec, Semantics, TermSpec,
};
use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;

/// Whose FCL a file is written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Dialect {
    /// fuzzylite's (its `FclExporter`).
    Fuzzylite,
    /// jFuzzyLogic's.
    JFuzzyLogic,
}

/// jFuzzyLogic's membership function keywords.
const JFL_TERMS: [&str; 8] = [
    "TRIAN", "TRAPE", "GAUSS", "GAUSS2", "GBELL", "SIGM", "DSIGM", "COSINE",
];

impl Dialect {
    /// The dialect of `text`: jFuzzyLogic's when it shows any of jFuzzyLogic's marks (block
    /// comments, a jFuzzyLogic term keyword, `ACCU` in a rule block, a fuzzify block without a
    /// range, lower-case block keywords, upper-case rule keywords), which fuzzylite's reader
    /// refuses or misreads; fuzzylite's otherwise.
    pub(crate) fn of(text: &str) -> Dialect {
        if text.contains("/*") || text.contains("(*") {
            return Dialect::JFuzzyLogic;
        }
        let (mut block, mut has_range) = ("", true);
        for raw in text.lines() {
            let line = raw.split("//").next().unwrap_or("").trim();
            let first = line.split_whitespace().next().unwrap_or("");
            let upper = first.to_ascii_uppercase();
            let is_block_word = matches!(
                upper.as_str(),
                "FUZZIFY" | "DEFUZZIFY" | "RULEBLOCK" | "VAR_INPUT" | "VAR_OUTPUT"
            );
            if is_block_word && first != upper {
                return Dialect::JFuzzyLogic;
            }
            match upper.as_str() {
                "FUZZIFY" | "DEFUZZIFY" => (block, has_range) = ("fuzzify", false),
                "RULEBLOCK" => block = "rules",
                "END_FUZZIFY" | "END_DEFUZZIFY" => {
                    if !has_range {
                        return Dialect::JFuzzyLogic;
                    }
                    block = "";
                }
                "END_RULEBLOCK" => block = "",
                "RANGE" => has_range = true,
                _ => {}
            }
            if block == "rules" && upper.starts_with("ACCU") {
                return Dialect::JFuzzyLogic;
            }
            if block == "fuzzify" && upper.starts_with("RANGE") {
                has_range = true;
            }
            if upper.starts_with("TERM") {
                if let Some((_, body)) = line.split_once(":=") {
                    let word = body.split_whitespace().next().unwrap_or("");
                    let word = word.trim_end_matches(';');
                    if word != "Cosine" && JFL_TERMS.contains(&word.to_ascii_uppercase().as_str()) {
                        return Dialect::JFuzzyLogic;
                    }
                }
            }
            if upper == "RULE" || upper.starts_with("RULE") {
                let has_upper_keyword = line.split_whitespace().any(|w| {
                    matches!(
                        w,
                        "IF" | "IS" | "THEN" | "AND" | "OR" | "NOT" | "WITH" | "If" | "Is" | "Then"
                    )
                });
                if has_upper_keyword {
                    return Dialect::JFuzzyLogic;
                }
            }
        }
        Dialect::Fuzzylite
    }
}

/// A statement of the file and where it starts (1-based line and column).
#[derive(Debug)]
struct Stmt {
    text: String,
    line: usize,
    col: usize,
}

/// `text` with the comments of `dialect` blanked out (newlines kept, so that positions stay).
fn without_comments(text: &str, dialect: Dialect) -> String {
    let mut out = String::with_capacity(text.len());
    let b = text.as_bytes();
    let mut i = 0;
    let mut block_end: Option<&str> = None;
    while i < b.len() {
        let rest = &text[i..];
        if let Some(end) = block_end {
            if rest.starts_with(end) {
                block_end = None;
                out.push_str(&" ".repeat(end.len()));
                i += end.len();
            } else {
                let c = rest.chars().next().unwrap_or(' ');
                out.push(if c == '\n' { '\n' } else { ' ' });
                i += c.len_utf8();
            }
            continue;
        }
        if dialect == Dialect::JFuzzyLogic && rest.starts_with("/*") {
            block_end = Some("*/");
            out.push_str("  ");
            i += 2;
            continue;
        }
        if dialect == Dialect::JFuzzyLogic && rest.starts_with("(*") {
            block_end = Some("*)");
            out.push_str("  ");
            i += 2;
            continue;
        }
        let line_comment =
            rest.starts_with("//") || (dialect == Dialect::Fuzzylite && rest.starts_with('#'));
        if line_comment {
            let n = rest.find('\n').unwrap_or(rest.len());
            out.push_str(&" ".repeat(rest[..n].chars().count()));
            i += n;
            continue;
        }
        let c = rest.chars().next().unwrap_or(' ');
        out.push(c);
        i += c.len_utf8();
    }
    out
}

/// The words that open or close a block.
const BLOCK_WORDS: [&str; 11] = [
    "FUNCTION_BLOCK",
    "END_FUNCTION_BLOCK",
    "VAR_INPUT",
    "VAR_OUTPUT",
    "END_VAR",
    "FUZZIFY",
    "END_FUZZIFY",
    "DEFUZZIFY",
    "END_DEFUZZIFY",
    "RULEBLOCK",
    "END_RULEBLOCK",
];

/// The statements of `text`: fuzzylite's are its lines (every `;` dropped, `%` lines
/// skipped); jFuzzyLogic's end at `;` or at the end of a line, and a block word followed by
/// more on its line starts a statement of its own (after the block's name, if it takes one).
fn statements(text: &str, dialect: Dialect) -> Vec<Stmt> {
    let mut out = Vec::new();
    for (l, line) in text.lines().enumerate() {
        let mut pieces: Vec<(usize, &str)> = Vec::new();
        match dialect {
            Dialect::Fuzzylite => pieces.push((0, line)),
            Dialect::JFuzzyLogic => {
                let mut start = 0;
                for (i, c) in line.char_indices() {
                    if c == ';' {
                        pieces.push((start, &line[start..i]));
                        start = i + 1;
                    }
                }
                pieces.push((start, &line[start..]));
            }
        }
        for (at, piece) in pieces {
            let text: String = if dialect == Dialect::Fuzzylite {
                piece.replace(';', "")
            } else {
                piece.to_string()
            };
            let lead = text.len() - text.trim_start().len();
            let text = text.trim();
            if text.is_empty() || (dialect == Dialect::Fuzzylite && text.starts_with('%')) {
                continue;
            }
            let col = at + lead + 1;
            if dialect == Dialect::JFuzzyLogic {
                split_block_words(text, l + 1, col, &mut out);
            } else {
                out.push(Stmt {
                    text: text.to_string(),
                    line: l + 1,
                    col,
                });
            }
        }
    }
    out
}

/// Pushes `text`, split after a leading block word (and the name it takes).
fn split_block_words(text: &str, line: usize, col: usize, out: &mut Vec<Stmt>) {
    let first = text.split_whitespace().next().unwrap_or("");
    let upper = first.to_ascii_uppercase();
    if BLOCK_WORDS.contains(&upper.as_str()) {
        let takes_name = matches!(
            upper.as_str(),
            "FUNCTION_BLOCK" | "FUZZIFY" | "DEFUZZIFY" | "RULEBLOCK"
        );
        let mut end = first.len();
        if takes_name {
            let after = &text[end..];
            let skip = after.len() - after.trim_start().len();
            let name_len = after.split_whitespace().next().map_or(0, str::len);
            end += skip + name_len;
        }
        let (head, rest) = text.split_at(end);
        out.push(Stmt {
            text: head.trim().to_string(),
            line,
            col,
        });
        let rest_trim = rest.trim();
        if !rest_trim.is_empty() {
            let offset = end + (rest.len() - rest.trim_start().len());
            split_block_words(rest_trim, line, col + offset, out);
        }
        return;
    }
    out.push(Stmt {
        text: text.to_string(),
        line,
        col,
    });
}

/// A variable as the blocks describe it.
#[derive(Default)]
struct Draft {
    name: String,
    line: usize,
    output: bool,
    range: Option<[f64; 2]>,
    /// jFuzzyLogic: a `RANGE` given with the declaration.
    declared_range: Option<[f64; 2]>,
    /// jFuzzyLogic: the hull of its terms' universes.
    universe: Option<[f64; 2]>,
    has_block: bool,
    terms: Vec<TermSpec>,
    enabled: Option<bool>,
    method: Option<Method>,
    accu: Option<Option<SNorm>>,
    default: Option<f64>,
    lock_previous: bool,
    lock_range: bool,
}

/// A rule block's operators and rules.
#[derive(Default)]
struct RuleBlockDraft {
    conjunction: Option<Option<TNorm>>,
    disjunction: Option<Option<SNorm>>,
    implication: Option<Option<TNorm>>,
    enabled: bool,
    rules: Vec<(usize, usize, String)>,
}

#[derive(Clone, Copy, PartialEq)]
enum Block {
    Outside,
    Vars { output: bool },
    Fuzzify(usize),
    Rules,
    Done,
}

/// A value after `key` and a separator `:` or `:=` (`KEY : VALUE`, `KEY := VALUE`).
fn value_of<'a>(s: &'a Stmt, sep: &str) -> Result<&'a str> {
    let t = s.text.as_str();
    let Some(at) = t.find(sep) else {
        return Err(located(
            s.line,
            s.col,
            format!(
                "expected `{} {sep} value`",
                t.split_whitespace().next().unwrap_or("")
            ),
        ));
    };
    Ok(t[at + sep.len()..].trim())
}

/// A number as fuzzylite reads one (also `nan`, `inf`, `-inf`).
fn number(w: &str, s: &Stmt) -> Result<f64> {
    match w {
        "nan" | "NaN" => Ok(f64::NAN),
        "inf" => Ok(f64::INFINITY),
        "-inf" => Ok(f64::NEG_INFINITY),
        _ => w
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| located(s.line, s.col, format!("`{w}` is not a number"))),
    }
}

/// `(a .. b)`.
fn range(v: &str, s: &Stmt) -> Result<[f64; 2]> {
    let inner: String = v
        .chars()
        .filter(|c| !matches!(c, '(' | ')' | ' ' | '\t'))
        .collect();
    let Some((a, b)) = inner.split_once("..") else {
        return Err(located(
            s.line,
            s.col,
            format!("expected `(start .. end)`, got `{v}`"),
        ));
    };
    Ok([number(a, s)?, number(b, s)?])
}

fn flag(v: &str, s: &Stmt) -> Result<bool> {
    match v.to_ascii_uppercase().as_str() {
        "TRUE" => Ok(true),
        "FALSE" => Ok(false),
        _ => Err(located(
            s.line,
            s.col,
            format!("expected TRUE or FALSE, got `{v}`"),
        )),
    }
}

/// A norm by its FCL name or fuzzylite's class name: `Some(None)` for `NONE`.
fn tnorm(v: &str, s: &Stmt) -> Result<Option<TNorm>> {
    if v.eq_ignore_ascii_case("NONE") {
        return Ok(None);
    }
    let upper = v.to_ascii_uppercase();
    TNorm::ALL
        .into_iter()
        .find(|t| tnorm_names(*t).contains(&upper.as_str()))
        .map(Some)
        .or_else(|| fll::tnorm(v))
        .ok_or_else(|| located(s.line, s.col, format!("unknown t-norm `{v}`")))
}

fn snorm(v: &str, s: &Stmt) -> Result<Option<SNorm>> {
    if v.eq_ignore_ascii_case("NONE") {
        return Ok(None);
    }
    let upper = v.to_ascii_uppercase();
    SNorm::ALL
        .into_iter()
        .find(|n| {
            snorm_names(*n)
                .iter()
                .any(|m| m.eq_ignore_ascii_case(&upper))
        })
        .map(Some)
        .or_else(|| fll::snorm(v))
        .ok_or_else(|| located(s.line, s.col, format!("unknown s-norm `{v}`")))
}

fn method(v: &str, s: &Stmt) -> Result<Option<Method>> {
    if v.eq_ignore_ascii_case("NONE") {
        return Ok(None);
    }
    let upper = v.to_ascii_uppercase();
    Method::ALL
        .into_iter()
        .find(|m| super::method_name(*m) == upper || fll::method_name(*m) == v)
        .map(Some)
        .ok_or_else(|| {
            located(
                s.line,
                s.col,
                format!("unknown defuzzification method `{v}` (COG, COA, LM, RM, MM, COGS, COGSS)"),
            )
        })
}

/// A `TERM name := body` statement: the term, and (jFuzzyLogic) its universe.
fn term(s: &Stmt, dialect: Dialect) -> Result<(TermSpec, Option<[f64; 2]>)> {
    let t = s.text.as_str();
    let after_kw = t[t.find(|c: char| c.is_whitespace()).unwrap_or(t.len())..].trim_start();
    let Some((name, body)) = after_kw.split_once(":=") else {
        return Err(located(s.line, s.col, "expected `TERM name := shape`"));
    };
    let name = name.split_whitespace().next().unwrap_or("");
    if name.is_empty() {
        return Err(located(s.line, s.col, "a term needs a name"));
    }
    let body = body.trim();
    let bad = |m: String| located(s.line, s.col, format!("term `{name}`: {m}"));
    // Points `(x, y) (x, y) ...`: a discrete term.
    if body.starts_with('(') {
        let numbers: Vec<&str> = body
            .split(|c: char| matches!(c, '(' | ')' | ',') || c.is_whitespace())
            .filter(|w| !w.is_empty())
            .collect();
        let mut xs = Vec::new();
        for w in &numbers {
            xs.push(number(w, s)?);
        }
        let universe =
            xs.chunks(2)
                .filter(|c| c.len() == 2)
                .fold(None, |u: Option<[f64; 2]>, c| {
                    Some(u.map_or([c[0], c[0]], |[lo, hi]| [lo.min(c[0]), hi.max(c[0])]))
                });
        let text = format!("{name} Discrete {}", numbers.join(" "));
        return Ok((fll::term(&text, s.line, s.col)?, universe));
    }
    let words: Vec<&str> = body
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter(|w| !w.is_empty())
        .collect();
    let Some(&class) = words.first() else {
        return Err(bad("no shape".into()));
    };
    // A bare number: a constant.
    if words.len() == 1 && number(class, s).is_ok() {
        let v = number(class, s)?;
        let text = format!("{name} Constant {class}");
        return Ok((fll::term(&text, s.line, s.col)?, Some([v, v])));
    }
    if class == "Function" {
        let text = format!("{name} Function {}", words[1..].concat());
        return Ok((fll::term(&text, s.line, s.col)?, None));
    }
    let params: Vec<&str> = words[1..]
        .iter()
        .map(|w| w.trim_matches(|c| c == '(' || c == ')'))
        .filter(|w| !w.is_empty())
        .collect();
    let upper = class.to_ascii_uppercase();
    if dialect == Dialect::JFuzzyLogic && class != "Cosine" && JFL_TERMS.contains(&upper.as_str()) {
        let mut v = Vec::new();
        for p in &params {
            v.push(number(p, s)?);
        }
        let (fl_class, order, universe): (&str, Vec<f64>, Option<[f64; 2]>) =
            match (upper.as_str(), v.as_slice()) {
                ("TRIAN", &[a, b, c]) => ("Triangle", [a, b, c].into(), Some([a, c])),
                ("TRAPE", &[a, b, c, d]) => ("Trapezoid", [a, b, c, d].into(), Some([a, d])),
                ("GAUSS", &[m, sd]) => (
                    "Gaussian",
                    [m, sd].into(),
                    Some([m - 4.0 * sd, m + 4.0 * sd]),
                ),
                ("GAUSS2", &[m1, s1, m2, s2]) => (
                    "GaussianProduct",
                    [m1, s1, m2, s2].into(),
                    Some([
                        (m1 - 4.0 * s1).min(m2 - 4.0 * s2),
                        (m1 + 4.0 * s1).max(m2 + 4.0 * s2),
                    ]),
                ),
                ("GBELL", &[a, b, mean]) => {
                    let d = libm::pow(999.0, 1.0 / (2.0 * b)) * a;
                    ("Bell", [mean, a, b].into(), Some([mean - d, mean + d]))
                }
                ("SIGM", &[gain, t0]) if gain != 0.0 => {
                    let d = 9.0 / gain.abs();
                    ("Sigmoid", [t0, gain].into(), Some([t0 - d, t0 + d]))
                }
                ("DSIGM", &[a1, c1, a2, c2]) if a1 != 0.0 && a2 != 0.0 => (
                    "SigmoidDifference",
                    [c1, a1, a2, c2].into(),
                    Some([
                        (c1 - 9.0 / a1.abs()).min(c2 - 9.0 / a2.abs()),
                        (c1 + 9.0 / a1.abs()).max(c2 + 9.0 / a2.abs()),
                    ]),
                ),
                ("COSINE", &[w, off]) => {
                    ("Cosine", [off, 2.0 * w].into(), Some([off - w, off + w]))
                }
                _ => {
                    return Err(bad(format!(
                        "`{class}` with {} parameters is not a jFuzzyLogic shape this reader knows",
                        v.len()
                    )));
                }
            };
        let ps: Vec<String> = order.iter().map(|x| fll::num(*x)).collect();
        let text = format!("{name} {fl_class} {}", ps.join(" "));
        return Ok((fll::term(&text, s.line, s.col)?, universe));
    }
    let text = format!("{name} {class} {}", params.join(" "));
    Ok((fll::term(&text, s.line, s.col)?, None))
}

/// Whether an antecedent uses `and` (`or` with `or_`).
fn uses(a: &Antecedent, or_: bool) -> bool {
    match a {
        Antecedent::Is { .. } => false,
        Antecedent::And(x, y) => !or_ || uses(x, or_) || uses(y, or_),
        Antecedent::Or(x, y) => or_ || uses(x, or_) || uses(y, or_),
        Antecedent::Not(x) => uses(x, or_),
    }
}

/// jFuzzyLogic's rule text as our rules write it: the consequents' commas are `and`.
fn jfl_rule(text: &str) -> String {
    let lower = text.to_ascii_lowercase();
    let mut at = None;
    for (i, _) in lower.match_indices("then") {
        let before = i == 0 || lower.as_bytes()[i - 1].is_ascii_whitespace();
        let after = lower
            .as_bytes()
            .get(i + 4)
            .is_none_or(|c| c.is_ascii_whitespace());
        if before && after {
            at = Some(i);
            break;
        }
    }
    match at {
        Some(i) => format!("{}{}", &text[..i], text[i..].replace(',', " and ")),
        None => text.to_string(),
    }
}

/// Parses an FCL function block (either dialect). Errors carry the line and column.
pub fn parse(text: &str) -> Result<EngineSpec> {
    let text = crate::io::document(text, MAX_BYTES)?;
    let dialect = Dialect::of(text);
    let jfl = dialect == Dialect::JFuzzyLogic;
    let stmts = statements(&without_comments(text, dialect), dialect);
    let mut name = String::new();
    let mut vars: Vec<Draft> = Vec::new();
    let mut blocks: Vec<RuleBlockDraft> = Vec::new();
    let mut first_accu: Option<Option<SNorm>> = None;
    let mut block = Block::Outside;
    let mut last_declared: Option<usize> = None;
    for s in &stmts {
        let first = s.text.split_whitespace().next().unwrap_or("");
        let word = if jfl {
            first.to_ascii_uppercase()
        } else {
            first.to_string()
        };
        // `KEY:VALUE` written without spaces: the key is before the separator.
        let key = word.split([':', '=']).next().unwrap_or("").to_string();
        let rest_name = || s.text[first.len()..].trim().to_string();
        let at = |m: String| located(s.line, s.col, m);
        match block {
            Block::Done => break,
            Block::Outside => match key.as_str() {
                "FUNCTION_BLOCK" => name = rest_name(),
                "END_FUNCTION_BLOCK" => block = Block::Done,
                "VAR_INPUT" => block = Block::Vars { output: false },
                "VAR_OUTPUT" => block = Block::Vars { output: true },
                "FUZZIFY" | "DEFUZZIFY" => {
                    let output = key == "DEFUZZIFY";
                    let n = rest_name();
                    let Some(i) = vars.iter().position(|v| v.name == n && v.output == output)
                    else {
                        return Err(at(format!(
                            "{key} {n}: no {} of that name is declared",
                            if output { "VAR_OUTPUT" } else { "VAR_INPUT" }
                        )));
                    };
                    vars[i].has_block = true;
                    block = Block::Fuzzify(i);
                }
                "RULEBLOCK" => {
                    blocks.push(RuleBlockDraft {
                        enabled: true,
                        ..RuleBlockDraft::default()
                    });
                    block = Block::Rules;
                }
                _ => return Err(at(format!("unknown block `{first}`"))),
            },
            Block::Vars { output } => {
                if key == "END_VAR" {
                    block = Block::Outside;
                    continue;
                }
                let upper = s.text.to_ascii_uppercase();
                if jfl && upper.starts_with("RANGE") {
                    let Some(i) = last_declared else {
                        return Err(at("a RANGE before any variable".into()));
                    };
                    vars[i].declared_range = Some(range(value_of(s, ":=")?, s)?);
                    continue;
                }
                let Some((n, ty)) = s.text.split_once(':') else {
                    return Err(at(format!("expected `name : REAL`, got `{}`", s.text)));
                };
                let n = n.trim();
                if n.is_empty() {
                    return Err(at("a variable needs a name".into()));
                }
                let mut d = Draft {
                    name: n.to_string(),
                    line: s.line,
                    output,
                    ..Draft::default()
                };
                if jfl {
                    let ty_upper = ty.to_ascii_uppercase();
                    if let Some(r) = ty_upper.find("RANGE") {
                        let r_text = &ty[r..];
                        let v = r_text.find(":=").map(|p| &r_text[p + 2..]).unwrap_or("");
                        d.declared_range = Some(range(v.trim(), s)?);
                    }
                }
                vars.push(d);
                last_declared = Some(vars.len() - 1);
            }
            Block::Fuzzify(i) => {
                let output = vars[i].output;
                let end = if output {
                    "END_DEFUZZIFY"
                } else {
                    "END_FUZZIFY"
                };
                if key == end {
                    block = Block::Outside;
                    continue;
                }
                let v = &mut vars[i];
                match key.as_str() {
                    "TERM" => {
                        let (t, universe) = term(s, dialect)?;
                        if let Some([lo, hi]) = universe {
                            v.universe =
                                Some(v.universe.map_or([lo, hi], |[a, b]| [a.min(lo), b.max(hi)]));
                        }
                        v.terms.push(t);
                    }
                    "RANGE" => v.range = Some(range(value_of(s, ":=")?, s)?),
                    "ENABLED" => v.enabled = Some(flag(value_of(s, ":")?, s)?),
                    "METHOD" if output => v.method = method(value_of(s, ":")?, s)?,
                    "ACCU" if output => v.accu = Some(snorm(value_of(s, ":")?, s)?),
                    "DEFAULT" if output => {
                        let value = value_of(s, ":=")?;
                        let mut parts = value.split('|').map(str::trim);
                        let d = parts.next().unwrap_or("");
                        let nc = parts.next();
                        if jfl && d.eq_ignore_ascii_case("NC") {
                            v.default = Some(f64::NAN);
                            v.lock_previous = true;
                        } else {
                            v.default = Some(number(d, s)?);
                            match nc {
                                None => {}
                                Some(w) if w.eq_ignore_ascii_case("NC") => v.lock_previous = true,
                                Some(w) => return Err(at(format!("expected `NC`, got `{w}`"))),
                            }
                        }
                    }
                    "LOCK" if output => {
                        let (mut prev, mut rng) = (false, false);
                        for f in value_of(s, ":")?.split('|').map(str::trim) {
                            match f.to_ascii_uppercase().as_str() {
                                "PREVIOUS" => prev = true,
                                "RANGE" => rng = true,
                                _ => {
                                    return Err(at(format!(
                                        "expected PREVIOUS or RANGE, got `{f}`"
                                    )));
                                }
                            }
                        }
                        v.lock_previous = prev;
                        v.lock_range = rng;
                    }
                    _ => {
                        return Err(at(format!(
                            "unexpected `{first}` in {}",
                            if output { "DEFUZZIFY" } else { "FUZZIFY" }
                        )));
                    }
                }
            }
            Block::Rules => {
                if key == "END_RULEBLOCK" {
                    let b = blocks
                        .last_mut()
                        .ok_or_else(|| at("END_RULEBLOCK".into()))?;
                    if jfl {
                        // jFuzzyLogic's defaults: the De Morgan partner of AND, ACT MIN.
                        if let (Some(Some(t)), None) = (b.conjunction, b.disjunction) {
                            b.disjunction = Some(Some(partner(t)));
                        }
                        if let (None, Some(Some(or))) = (b.conjunction, b.disjunction) {
                            b.conjunction =
                                TNorm::ALL.into_iter().find(|t| partner(*t) == or).map(Some);
                        }
                        if b.implication.is_none() {
                            b.implication = Some(Some(TNorm::Minimum));
                        }
                    }
                    block = Block::Outside;
                    continue;
                }
                let b = blocks
                    .last_mut()
                    .ok_or_else(|| at("a rule outside a RULEBLOCK".into()))?;
                match key.as_str() {
                    "AND" => b.conjunction = Some(tnorm(value_of(s, ":")?, s)?),
                    "OR" => b.disjunction = Some(snorm(value_of(s, ":")?, s)?),
                    "ACT" => b.implication = Some(tnorm(value_of(s, ":")?, s)?),
                    "ENABLED" => b.enabled = flag(value_of(s, ":")?, s)?,
                    "ACCU" if jfl => {
                        let a = snorm(value_of(s, ":")?, s)?;
                        first_accu.get_or_insert(a);
                    }
                    "RULE" => {
                        let t = s.text.as_str();
                        let text = match t.find(':') {
                            Some(c) => t[c + 1..].trim(),
                            None => t.get(4..).unwrap_or("").trim(),
                        };
                        let text = if jfl {
                            jfl_rule(text)
                        } else {
                            text.to_string()
                        };
                        b.rules.push((s.line, s.col, text));
                    }
                    _ => return Err(at(format!("unexpected `{first}` in RULEBLOCK"))),
                }
            }
        }
    }
    if jfl {
        // The first ACCU of the file goes to every output that has none of its own (MAX
        // without one).
        let a = first_accu.unwrap_or(Some(SNorm::Maximum));
        for v in vars.iter_mut().filter(|v| v.output && v.accu.is_none()) {
            v.accu = Some(a);
        }
    }
    build(name, vars, blocks, dialect)
}

/// The draft checked and made a specification.
fn build(
    name: String,
    vars: Vec<Draft>,
    blocks: Vec<RuleBlockDraft>,
    dialect: Dialect,
) -> Result<EngineSpec> {
    // One rule base: the blocks' operators must agree where given.
    let mut conjunction: Option<TNorm> = None;
    let mut disjunction: Option<SNorm> = None;
    let mut implication: Option<TNorm> = None;
    let mut texts = Vec::new();
    for b in blocks.iter().filter(|b| b.enabled) {
        fn join<T: Copy + PartialEq>(into: &mut Option<T>, v: Option<Option<T>>) -> bool {
            match (v.flatten(), *into) {
                (None, _) => true,
                (Some(x), None) => {
                    *into = Some(x);
                    true
                }
                (Some(x), Some(y)) => x == y,
            }
        }
        let ok = join(&mut conjunction, b.conjunction)
            & join(&mut disjunction, b.disjunction)
            & join(&mut implication, b.implication);
        let (line, col) = b.rules.first().map_or((1, 1), |r| (r.0, r.1));
        if !ok {
            return Err(located(
                line,
                col,
                "rule blocks with different operators are not supported (one rule base per engine)",
            ));
        }
        texts.extend(b.rules.iter().cloned());
    }
    let (mut needs_and, mut needs_or) = (None, None);
    for (line, col, t) in &texts {
        let rule = parse_rule(t).map_err(|e| {
            located(
                *line,
                *col,
                format!("rule `{t}`, at character {}: {}", e.position + 1, e.message),
            )
        })?;
        if uses(&rule.antecedent, false) {
            needs_and.get_or_insert((*line, *col));
        }
        if uses(&rule.antecedent, true) {
            needs_or.get_or_insert((*line, *col));
        }
    }
    if let (None, Some((l, c))) = (conjunction, needs_and) {
        return Err(located(
            l,
            c,
            "a rule uses `and` but no rule block gives AND",
        ));
    }
    if let (None, Some((l, c))) = (disjunction, needs_or) {
        return Err(located(l, c, "a rule uses `or` but no rule block gives OR"));
    }
    let mut spec = EngineSpec {
        name,
        description: String::new(),
        inputs: Vec::new(),
        outputs: Vec::new(),
        semantics: Semantics::Fuzzylite,
        rules: RuleBaseSpec {
            conjunction: conjunction.unwrap_or(TNorm::Minimum),
            disjunction: disjunction.unwrap_or(SNorm::Maximum),
            implication: implication.unwrap_or(TNorm::Minimum),
            firing_threshold: FUZZYLITE_THRESHOLD,
            activation: Activation::General,
            text: texts.into_iter().map(|(_, _, t)| t).collect(),
            tables: Vec::new(),
        },
    };
    for v in vars {
        let where_ = |m: String| located(v.line, 1, format!("variable `{}`: {m}", v.name));
        if !v.has_block {
            return Err(where_(format!(
                "it has no {} block (no terms)",
                if v.output { "DEFUZZIFY" } else { "FUZZIFY" }
            )));
        }
        let range = match (v.range, dialect) {
            (Some(r), _) => r,
            (None, Dialect::JFuzzyLogic) => match (v.declared_range, v.universe) {
                (Some(r), _) => r,
                (None, Some([lo, hi])) if lo == hi => [lo - 1.0, hi + 1.0],
                (None, Some(r)) => r,
                (None, None) => {
                    return Err(where_("no RANGE, and no term to estimate one from".into()));
                }
            },
            (None, Dialect::Fuzzylite) => return Err(where_("no RANGE".into())),
        };
        if v.output {
            let Some(method) = v.method else {
                return Err(where_("no METHOD".into()));
            };
            let weighted = method.is_weighted();
            let aggregation = match v.accu.flatten() {
                Some(a) => a,
                None if weighted => SNorm::Sum,
                None => {
                    return Err(where_(format!(
                        "no ACCU: fuzzylite cannot aggregate a `{}` output without one",
                        super::method_name(method)
                    )));
                }
            };
            if !weighted && implication.is_none() {
                return Err(where_(
                    "no rule block gives ACT, which a Mamdani output needs".into(),
                ));
            }
            spec.outputs.push(OutputSpec {
                name: v.name,
                range,
                aggregation,
                defuzzifier: Defuzzifier {
                    method,
                    integration: if weighted {
                        Integration::Exact
                    } else {
                        Integration::Midpoint {
                            cells: FUZZYLITE_RESOLUTION,
                        }
                    },
                },
                inference: Inference::Automatic,
                default: Some(v.default.unwrap_or(f64::NAN)),
                lock_previous: v.lock_previous,
                lock_range: v.lock_range,
                enabled: v.enabled.unwrap_or(true),
                terms: v.terms,
            });
        } else {
            spec.inputs.push(InputSpec {
                name: v.name,
                range,
                out_of_range: OutOfRange::AsGiven,
                enabled: v.enabled.unwrap_or(true),
                terms: v.terms,
            });
        }
    }
    Ok(spec)
}
