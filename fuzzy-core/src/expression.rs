//! Formulas of the variables' values, for Takagi-Sugeno consequents written as functions
//! (fuzzylite's `Function` term): `sin(inputX) / inputX`, `fabs(outputFx - trueFx)`.
//!
//! ```text
//! expr    := or
//! or      := and ("or" and)*
//! and     := compare ("and" compare)*
//! compare := sum (("==" | "!=" | "<" | "<=" | ">" | ">=") sum)?
//! sum     := product (("+" | "-") product)*
//! product := unary (("*" | "/" | "%") unary)*
//! unary   := ("-" | "+" | "!") unary | power
//! power   := primary ("^" unary)?            (right-associative, binds tighter than unary minus)
//! primary := number | name | name "(" expr ("," expr)? ")" | "(" expr ")"
//! ```
//! Logical operators and comparisons give 1 or 0; `%` is C's `fmod`. Names are the engine's
//! variables (an output's value, `x` for the rule's activation); `pi` and `e` are constants when no
//! variable has that name. Parsing is linear in the text and nests at most [`MAX_DEPTH`] deep, so no
//! input can exhaust the stack; evaluation allocates nothing.

use crate::error::SyntaxError;
use alloc::boxed::Box;
use alloc::string::{String, ToString};
use alloc::vec::Vec;

/// The deepest nesting a formula may have.
pub const MAX_DEPTH: usize = 64;

/// The most operations and operands a formula may have (evaluation recurses over the tree).
pub const MAX_NODES: usize = 1000;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Fn1 {
    Abs,
    Acos,
    Asin,
    Atan,
    Ceil,
    Cos,
    Cosh,
    Exp,
    Floor,
    Log,
    Log10,
    Log1p,
    Expm1,
    Round,
    Sin,
    Sinh,
    Sqrt,
    Tan,
    Tanh,
    Acosh,
    Asinh,
    Atanh,
}

impl Fn1 {
    fn from_name(n: &str) -> Option<Fn1> {
        Some(match n {
            "abs" | "fabs" => Fn1::Abs,
            "acos" => Fn1::Acos,
            "asin" => Fn1::Asin,
            "atan" => Fn1::Atan,
            "ceil" => Fn1::Ceil,
            "cos" => Fn1::Cos,
            "cosh" => Fn1::Cosh,
            "exp" => Fn1::Exp,
            "floor" => Fn1::Floor,
            "log" => Fn1::Log,
            "log10" => Fn1::Log10,
            "log1p" => Fn1::Log1p,
            "expm1" => Fn1::Expm1,
            "round" => Fn1::Round,
            "sin" => Fn1::Sin,
            "sinh" => Fn1::Sinh,
            "sqrt" => Fn1::Sqrt,
            "tan" => Fn1::Tan,
            "tanh" => Fn1::Tanh,
            "acosh" => Fn1::Acosh,
            "asinh" => Fn1::Asinh,
            "atanh" => Fn1::Atanh,
            _ => return None,
        })
    }

    fn apply(self, x: f64) -> f64 {
        match self {
            Fn1::Abs => libm::fabs(x),
            Fn1::Acos => libm::acos(x),
            Fn1::Asin => libm::asin(x),
            Fn1::Atan => libm::atan(x),
            Fn1::Ceil => libm::ceil(x),
            Fn1::Cos => libm::cos(x),
            Fn1::Cosh => libm::cosh(x),
            Fn1::Exp => libm::exp(x),
            Fn1::Floor => libm::floor(x),
            Fn1::Log => libm::log(x),
            Fn1::Log10 => libm::log10(x),
            Fn1::Log1p => libm::log1p(x),
            Fn1::Expm1 => libm::expm1(x),
            Fn1::Round => libm::round(x),
            Fn1::Sin => libm::sin(x),
            Fn1::Sinh => libm::sinh(x),
            Fn1::Sqrt => libm::sqrt(x),
            Fn1::Tan => libm::tan(x),
            Fn1::Tanh => libm::tanh(x),
            Fn1::Acosh => libm::acosh(x),
            Fn1::Asinh => libm::asinh(x),
            Fn1::Atanh => libm::atanh(x),
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Fn2 {
    Pow,
    Atan2,
    Fmod,
    Min,
    Max,
    Hypot,
}

impl Fn2 {
    fn from_name(n: &str) -> Option<Fn2> {
        Some(match n {
            "pow" => Fn2::Pow,
            "atan2" => Fn2::Atan2,
            "fmod" => Fn2::Fmod,
            "min" => Fn2::Min,
            "max" => Fn2::Max,
            "hypot" => Fn2::Hypot,
            _ => return None,
        })
    }

    fn apply(self, a: f64, b: f64) -> f64 {
        match self {
            Fn2::Pow => libm::pow(a, b),
            Fn2::Atan2 => libm::atan2(a, b),
            Fn2::Fmod => libm::fmod(a, b),
            Fn2::Min => libm::fmin(a, b),
            Fn2::Max => libm::fmax(a, b),
            Fn2::Hypot => libm::hypot(a, b),
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Rem,
    Pow,
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
    And,
    Or,
}

impl BinOp {
    fn apply(self, a: f64, b: f64) -> f64 {
        let t = |c: bool| if c { 1.0 } else { 0.0 };
        match self {
            BinOp::Add => a + b,
            BinOp::Sub => a - b,
            BinOp::Mul => a * b,
            BinOp::Div => a / b,
            BinOp::Rem => libm::fmod(a, b),
            BinOp::Pow => libm::pow(a, b),
            BinOp::Eq => t(a == b),
            BinOp::Ne => t(a != b),
            BinOp::Lt => t(a < b),
            BinOp::Le => t(a <= b),
            BinOp::Gt => t(a > b),
            BinOp::Ge => t(a >= b),
            BinOp::And => t(a != 0.0 && b != 0.0),
            BinOp::Or => t(a != 0.0 || b != 0.0),
        }
    }

    fn symbol(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::Rem => "%",
            BinOp::Pow => "^",
            BinOp::Eq => "==",
            BinOp::Ne => "!=",
            BinOp::Lt => "<",
            BinOp::Le => "<=",
            BinOp::Gt => ">",
            BinOp::Ge => ">=",
            BinOp::And => "and",
            BinOp::Or => "or",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
enum Node {
    Num(f64),
    /// Index into [`Expression::variables`].
    Var(u32),
    Neg(Box<Node>),
    Not(Box<Node>),
    Bin(BinOp, Box<Node>, Box<Node>),
    Call1(Fn1, Box<Node>),
    Call2(Fn2, Box<Node>, Box<Node>),
}

/// A parsed formula; its free names are [`Expression::variables`].
#[derive(Clone, Debug, PartialEq)]
pub struct Expression {
    root: Node,
    variables: Vec<String>,
}

type PResult<T> = core::result::Result<T, SyntaxError>;

struct Parser<'a> {
    text: &'a str,
    pos: usize,
    variables: Vec<String>,
    nodes: usize,
}

impl Parser<'_> {
    fn count(&mut self) -> PResult<()> {
        self.nodes += 1;
        if self.nodes > MAX_NODES {
            Err(SyntaxError::new(
                self.pos,
                alloc::format!("more than {MAX_NODES} operations"),
            ))
        } else {
            Ok(())
        }
    }

    fn skip_ws(&mut self) {
        while let Some(c) = self.text[self.pos..].chars().next() {
            if c.is_whitespace() {
                self.pos += c.len_utf8();
            } else {
                break;
            }
        }
    }

    fn peek(&mut self) -> Option<char> {
        self.skip_ws();
        self.text[self.pos..].chars().next()
    }

    fn eat(&mut self, s: &str) -> bool {
        self.skip_ws();
        if self.text[self.pos..].starts_with(s) {
            // A word operator must not run into a name: `android` is not `and`.
            if s.chars().all(|c| c.is_ascii_alphabetic()) {
                let next = self.text[self.pos + s.len()..].chars().next();
                if next.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == '.') {
                    return false;
                }
            }
            self.pos += s.len();
            true
        } else {
            false
        }
    }

    fn binary(
        &mut self,
        depth: usize,
        ops: &[(&str, BinOp)],
        next: fn(&mut Self, usize) -> PResult<Node>,
        once: bool,
    ) -> PResult<Node> {
        let mut left = next(self, depth)?;
        'outer: loop {
            for &(s, op) in ops {
                // The lists put `<=` before `<`, so that `<` never takes half of `<=`.
                if self.eat(s) {
                    let right = next(self, depth)?;
                    self.count()?;
                    left = Node::Bin(op, Box::new(left), Box::new(right));
                    if once {
                        break 'outer;
                    }
                    continue 'outer;
                }
            }
            break;
        }
        Ok(left)
    }

    fn expr(&mut self, depth: usize) -> PResult<Node> {
        if depth > MAX_DEPTH {
            return Err(SyntaxError::new(self.pos, "nested too deeply"));
        }
        self.binary(depth + 1, &[("or", BinOp::Or)], Self::and, false)
    }

    fn and(&mut self, depth: usize) -> PResult<Node> {
        self.binary(depth, &[("and", BinOp::And)], Self::compare, false)
    }

    fn compare(&mut self, depth: usize) -> PResult<Node> {
        self.binary(
            depth,
            &[
                ("==", BinOp::Eq),
                ("!=", BinOp::Ne),
                ("<=", BinOp::Le),
                (">=", BinOp::Ge),
                ("<", BinOp::Lt),
                (">", BinOp::Gt),
            ],
            Self::sum,
            true,
        )
    }

    fn sum(&mut self, depth: usize) -> PResult<Node> {
        self.binary(
            depth,
            &[("+", BinOp::Add), ("-", BinOp::Sub)],
            Self::product,
            false,
        )
    }

    fn product(&mut self, depth: usize) -> PResult<Node> {
        self.binary(
            depth,
            &[("*", BinOp::Mul), ("/", BinOp::Div), ("%", BinOp::Rem)],
            Self::unary,
            false,
        )
    }

    fn unary(&mut self, depth: usize) -> PResult<Node> {
        if depth > MAX_DEPTH {
            return Err(SyntaxError::new(self.pos, "nested too deeply"));
        }
        if self.eat("-") {
            self.count()?;
            return Ok(Node::Neg(Box::new(self.unary(depth + 1)?)));
        }
        if self.eat("+") {
            return self.unary(depth + 1);
        }
        if self.peek() == Some('!') && !self.text[self.pos..].starts_with("!=") {
            self.pos += 1;
            return Ok(Node::Not(Box::new(self.unary(depth + 1)?)));
        }
        let base = self.primary(depth + 1)?;
        if self.eat("^") {
            let exp = self.unary(depth + 1)?;
            return Ok(Node::Bin(BinOp::Pow, Box::new(base), Box::new(exp)));
        }
        Ok(base)
    }

    fn primary(&mut self, depth: usize) -> PResult<Node> {
        let start = {
            self.skip_ws();
            self.pos
        };
        self.count()?;
        let rest = &self.text[start..];
        let Some(c) = rest.chars().next() else {
            return Err(SyntaxError::new(
                start,
                "expected a number, a name or `(`, found the end",
            ));
        };
        if c == '(' {
            self.pos += 1;
            let e = self.expr(depth + 1)?;
            if !self.eat(")") {
                return Err(SyntaxError::new(self.pos, "expected `)`"));
            }
            return Ok(e);
        }
        if c.is_ascii_digit() || c == '.' {
            let bytes = rest.as_bytes();
            let mut n = 0;
            while n < bytes.len() && (bytes[n].is_ascii_digit() || bytes[n] == b'.') {
                n += 1;
            }
            if n < bytes.len() && (bytes[n] == b'e' || bytes[n] == b'E') {
                let mut m = n + 1;
                if m < bytes.len() && (bytes[m] == b'+' || bytes[m] == b'-') {
                    m += 1;
                }
                if m < bytes.len() && bytes[m].is_ascii_digit() {
                    while m < bytes.len() && bytes[m].is_ascii_digit() {
                        m += 1;
                    }
                    n = m;
                }
            }
            let v: f64 = rest[..n].parse().map_err(|_| {
                SyntaxError::new(start, alloc::format!("`{}` is not a number", &rest[..n]))
            })?;
            self.pos += n;
            return Ok(Node::Num(v));
        }
        if c.is_alphabetic() || c == '_' {
            let n = rest
                .char_indices()
                .find(|&(_, c)| !(c.is_alphanumeric() || c == '_' || c == '.'))
                .map_or(rest.len(), |(i, _)| i);
            let name = &rest[..n];
            self.pos += n;
            if self.peek() == Some('(') {
                self.pos += 1;
                let a = self.expr(depth + 1)?;
                let node = if self.eat(",") {
                    let b = self.expr(depth + 1)?;
                    let f = Fn2::from_name(name).ok_or_else(|| {
                        SyntaxError::new(
                            start,
                            alloc::format!("`{name}` is not a function of two arguments"),
                        )
                    })?;
                    Node::Call2(f, Box::new(a), Box::new(b))
                } else {
                    let f = Fn1::from_name(name).ok_or_else(|| {
                        SyntaxError::new(
                            start,
                            alloc::format!("`{name}` is not a function of one argument"),
                        )
                    })?;
                    Node::Call1(f, Box::new(a))
                };
                if !self.eat(")") {
                    return Err(SyntaxError::new(self.pos, "expected `)`"));
                }
                return Ok(node);
            }
            let i = match self.variables.iter().position(|v| v == name) {
                Some(i) => i,
                None => {
                    self.variables.push(name.to_string());
                    self.variables.len() - 1
                }
            };
            return Ok(Node::Var(i as u32));
        }
        Err(SyntaxError::new(start, alloc::format!("unexpected `{c}`")))
    }
}

impl Expression {
    /// Parses a formula; the error is `(byte offset, message)`.
    pub fn parse(text: &str) -> PResult<Expression> {
        let mut p = Parser {
            text,
            pos: 0,
            variables: Vec::new(),
            nodes: 0,
        };
        let root = p.expr(0)?;
        p.skip_ws();
        if p.pos < text.len() {
            return Err(SyntaxError::new(
                p.pos,
                alloc::format!("unexpected `{}`", &text[p.pos..]),
            ));
        }
        Ok(Expression {
            root,
            variables: p.variables,
        })
    }

    /// The free names, in order of first appearance; [`Expression::eval`] asks for their values
    /// by index.
    pub fn variables(&self) -> &[String] {
        &self.variables
    }

    /// The value, with `value(i)` the value of `variables()[i]`.
    pub fn eval(&self, value: &dyn Fn(usize) -> f64) -> f64 {
        eval(&self.root, value)
    }

    /// How many columns of work space [`Expression::eval_columns`] needs (the right operands
    /// waiting on the way down; a left-deep sum of many terms needs one).
    pub fn work_columns(&self) -> usize {
        work_columns(&self.root)
    }

    /// The value at each of `out.len()` points at once, into `out`: `column(i)` is
    /// `variables()[i]`'s values (as long as `out`, or a constant). The same numbers as
    /// [`Expression::eval`] at each point, bit for bit (each node's operation on each point's
    /// operands; only where two NaNs meet may the NaN's sign differ, as a vectorised loop may
    /// take a sum's or product's operands in the other order), with the tree walked once for
    /// all the points. `work` holds the right
    /// operands' columns, `out.len()` values for each of [`Expression::work_columns`]; where
    /// it is shorter, the rest is evaluated point by point (the same numbers, slower).
    pub fn eval_columns<'c>(
        &self,
        column: &dyn Fn(usize) -> Column<'c>,
        out: &mut [f64],
        work: &mut [f64],
    ) {
        eval_columns(&self.root, column, out, work);
    }
}

/// A variable's values over the points of [`Expression::eval_columns`].
#[derive(Clone, Copy, Debug)]
pub enum Column<'a> {
    /// One value per point.
    Values(&'a [f64]),
    /// The same value at every point.
    Constant(f64),
}

impl Column<'_> {
    /// The value at point `p` (NaN past the end, which `eval_columns` never asks).
    #[inline]
    fn at(self, p: usize) -> f64 {
        match self {
            Column::Values(v) => v.get(p).copied().unwrap_or(f64::NAN),
            Column::Constant(c) => c,
        }
    }
}

fn work_columns(n: &Node) -> usize {
    match n {
        Node::Num(_) | Node::Var(_) => 0,
        Node::Neg(a) | Node::Not(a) | Node::Call1(_, a) => work_columns(a),
        Node::Bin(_, a, b) | Node::Call2(_, a, b) => work_columns(a).max(1 + work_columns(b)),
    }
}

fn eval_columns<'c>(
    n: &Node,
    column: &dyn Fn(usize) -> Column<'c>,
    out: &mut [f64],
    work: &mut [f64],
) {
    match n {
        Node::Num(v) => out.fill(*v),
        Node::Var(i) => match column(*i as usize) {
            Column::Values(v) => {
                for (p, y) in out.iter_mut().enumerate() {
                    *y = v.get(p).copied().unwrap_or(f64::NAN);
                }
            }
            Column::Constant(c) => out.fill(c),
        },
        Node::Neg(a) => {
            eval_columns(a, column, out, work);
            for y in out.iter_mut() {
                *y = -*y;
            }
        }
        Node::Not(a) => {
            eval_columns(a, column, out, work);
            for y in out.iter_mut() {
                *y = if *y == 0.0 { 1.0 } else { 0.0 };
            }
        }
        Node::Call1(f, a) => {
            eval_columns(a, column, out, work);
            for y in out.iter_mut() {
                *y = f.apply(*y);
            }
        }
        Node::Bin(op, a, b) => binary_columns((a, b), column, (out, work), |x, y| op.apply(x, y)),
        Node::Call2(f, a, b) => binary_columns((a, b), column, (out, work), |x, y| f.apply(x, y)),
    }
}

/// A binary node over columns: its left operand into `out` (with all of `work`), its right
/// into the first column of `work` (with the rest), then `apply` point by point.
fn binary_columns<'c>(
    (a, b): (&Node, &Node),
    column: &dyn Fn(usize) -> Column<'c>,
    (out, work): (&mut [f64], &mut [f64]),
    apply: impl Fn(f64, f64) -> f64,
) {
    eval_columns(a, column, out, work);
    let Some((right, rest)) = work.split_at_mut_checked(out.len()) else {
        // Too little work space: the right operand point by point.
        for (p, y) in out.iter_mut().enumerate() {
            *y = apply(*y, eval(b, &|i| column(i).at(p)));
        }
        return;
    };
    eval_columns(b, column, right, rest);
    for (y, &r) in out.iter_mut().zip(&*right) {
        *y = apply(*y, r);
    }
}

fn eval(n: &Node, value: &dyn Fn(usize) -> f64) -> f64 {
    match n {
        Node::Num(v) => *v,
        Node::Var(i) => value(*i as usize),
        Node::Neg(a) => -eval(a, value),
        Node::Not(a) => {
            if eval(a, value) == 0.0 {
                1.0
            } else {
                0.0
            }
        }
        Node::Bin(op, a, b) => op.apply(eval(a, value), eval(b, value)),
        Node::Call1(f, a) => f.apply(eval(a, value)),
        Node::Call2(f, a, b) => f.apply(eval(a, value), eval(b, value)),
    }
}

impl core::fmt::Display for Expression {
    /// With the parentheses precedence needs and no more, so that it parses back to the same
    /// tree (and no deeper than the text it came from).
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        fmt_node(&self.root, &self.variables, 0, f)
    }
}

/// Binding strength: or 1, and 2, comparisons 3, sums 4, products 5, unary 6, `^` 7, atoms 8.
fn precedence(n: &Node) -> u8 {
    match n {
        Node::Bin(op, ..) => match op {
            BinOp::Or => 1,
            BinOp::And => 2,
            BinOp::Eq | BinOp::Ne | BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge => 3,
            BinOp::Add | BinOp::Sub => 4,
            BinOp::Mul | BinOp::Div | BinOp::Rem => 5,
            BinOp::Pow => 7,
        },
        Node::Neg(_) | Node::Not(_) => 6,
        Node::Num(_) | Node::Var(_) | Node::Call1(..) | Node::Call2(..) => 8,
    }
}

/// Prints `n`, in parentheses when it binds less strongly than `min`.
fn fmt_node(
    n: &Node,
    vars: &[String],
    min: u8,
    f: &mut core::fmt::Formatter<'_>,
) -> core::fmt::Result {
    let p = precedence(n);
    if p < min {
        f.write_str("(")?;
    }
    match n {
        Node::Num(v) => write!(f, "{v:?}")?,
        Node::Var(i) => f.write_str(&vars[*i as usize])?,
        Node::Neg(a) => {
            f.write_str("-")?;
            fmt_node(a, vars, 6, f)?;
        }
        Node::Not(a) => {
            f.write_str("!")?;
            fmt_node(a, vars, 6, f)?;
        }
        Node::Bin(op, a, b) => {
            // Left-associative: the right operand must bind more strongly. `^` is right-
            // associative with a unary exponent; comparisons do not chain.
            let (l, r) = match op {
                BinOp::Pow => (8, 6),
                BinOp::Eq | BinOp::Ne | BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge => {
                    (p + 1, p + 1)
                }
                BinOp::Or
                | BinOp::And
                | BinOp::Add
                | BinOp::Sub
                | BinOp::Mul
                | BinOp::Div
                | BinOp::Rem => (p, p + 1),
            };
            fmt_node(a, vars, l, f)?;
            write!(f, " {} ", op.symbol())?;
            fmt_node(b, vars, r, f)?;
        }
        Node::Call1(func, a) => {
            write!(f, "{}(", alloc::format!("{func:?}").to_ascii_lowercase())?;
            fmt_node(a, vars, 0, f)?;
            f.write_str(")")?;
        }
        Node::Call2(func, a, b) => {
            write!(f, "{}(", alloc::format!("{func:?}").to_ascii_lowercase())?;
            fmt_node(a, vars, 0, f)?;
            f.write_str(", ")?;
            fmt_node(b, vars, 0, f)?;
            f.write_str(")")?;
        }
    }
    if p < min {
        f.write_str(")")?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::format;
    use proptest::prelude::*;

    /// Formulas of every kind of node over `a`, `b`, `c` and `x`.
    fn formula() -> impl Strategy<Value = String> {
        let leaf = prop_oneof![
            Just("a".to_string()),
            Just("b".to_string()),
            Just("c".to_string()),
            Just("x".to_string()),
            Just("0".to_string()),
            Just("1.5".to_string()),
            Just("pi".to_string()),
        ];
        leaf.prop_recursive(5, 40, 2, |inner| {
            let unary = ["-", "!", "sin", "sqrt", "fabs", "exp", "floor", "atanh"];
            let binary = ["+", "-", "*", "/", "%", "^", "==", "<", ">=", "and", "or"];
            let call2 = ["pow", "atan2", "max", "min", "fmod", "hypot"];
            prop_oneof![
                (0..unary.len(), inner.clone())
                    .prop_map(move |(k, e)| format!("{}({e})", unary[k])),
                (inner.clone(), 0..binary.len(), inner.clone())
                    .prop_map(move |(l, k, r)| format!("({l} {} {r})", binary[k])),
                (0..call2.len(), inner.clone(), inner)
                    .prop_map(move |(k, l, r)| format!("{}({l}, {r})", call2[k])),
            ]
        })
    }

    fn value() -> impl Strategy<Value = f64> {
        prop_oneof![
            Just(0.0),
            Just(-0.0),
            Just(f64::NAN),
            Just(f64::INFINITY),
            Just(f64::NEG_INFINITY),
            Just(1.0),
            -3.0f64..3.0,
            any::<f64>(),
        ]
    }

    proptest! {
        /// Over columns, each point's value is `eval`'s bit for bit (a NaN's sign and payload
        /// aside), with the work space
        /// `work_columns` says (each variable's column then asked for once per mention: no part
        /// of the tree point by point) and with too little.
        #[test]
        fn columns_are_eval_for_any_formula(
            text in formula(),
            columns in proptest::collection::vec(proptest::collection::vec(value(), 9), 4),
            short in 0usize..3,
        ) {
            let e = Expression::parse(&text).unwrap();
            let asked = core::cell::Cell::new(0);
            let column = |i: usize| {
                asked.set(asked.get() + 1);
                Column::Values(&columns[i % 4])
            };
            let full = e.work_columns();
            for work in [full, full.saturating_sub(short + 1)] {
                let mut out = vec![0.0; 9];
                let mut space = vec![0.0; work * 9];
                asked.set(0);
                e.eval_columns(&column, &mut out, &mut space);
                if work == full {
                    prop_assert_eq!(asked.get(), mentions(&e.root));
                }
                for (p, &y) in out.iter().enumerate() {
                    let want = e.eval(&|i| columns[i % 4][p]);
                    // A NaN is NaN either way, its sign and payload aside: of two NaN operands
                    // x86 returns the first, and a vectorised loop may take `+` and `*`'s
                    // operands in the other order.
                    if !(y.is_nan() && want.is_nan()) {
                        prop_assert_eq!(y.to_bits(), want.to_bits(), "{} at {}", text, p);
                    }
                }
            }
        }
    }

    fn ev(text: &str, vars: &[(&str, f64)]) -> f64 {
        let e = Expression::parse(text).unwrap();
        let vals: Vec<f64> = e
            .variables()
            .iter()
            .map(|n| vars.iter().find(|v| v.0 == n).unwrap().1)
            .collect();
        e.eval(&|i| vals[i])
    }

    #[test]
    fn precedence_and_functions() {
        assert_eq!(ev("1 + 2 * 3", &[]), 7.0);
        assert_eq!(ev("-2 ^ 2", &[]), -4.0);
        assert_eq!(ev("2 ^ 3 ^ 2", &[]), 512.0);
        assert_eq!(ev("(1 + 2) * 3", &[]), 9.0);
        assert_eq!(ev("7 % 4", &[]), 3.0);
        assert_eq!(ev("1 < 2 and 3 >= 3", &[]), 1.0);
        assert_eq!(ev("1 == 2 or !0", &[]), 1.0);
        assert_eq!(ev("pow(2, 10) + fabs(-1.5e1)", &[]), 1039.0);
        let x = 0.3;
        assert_eq!(ev("sin(x)/x", &[("x", x)]), libm::sin(x) / x);
        assert_eq!(
            ev(
                "fabs(outputFx-trueFx)",
                &[("outputFx", 0.25), ("trueFx", 1.0)]
            ),
            0.75
        );
    }

    /// Over columns, each point's value is `eval`'s bit for bit, with enough work space or
    /// too little (point by point then), constants and variables mixed.
    #[test]
    fn columns_are_eval_at_each_point() {
        let texts = [
            "sin(inputX)/inputX",
            "fabs(outputFx-trueFx)",
            "a - (b - (c - (a * b)))",
            "pow(a, 2) + atan2(b, c) * -a % 0.7",
            "!(a < b) or c >= 0.5 and hypot(a, c) != 1",
            "((a + b) * (c - a)) / ((b + 1) * (a + 2)) ^ 2",
            "3",
            "x",
        ];
        let xs: Vec<Vec<f64>> = (0..3)
            .map(|v| {
                (0..37)
                    .map(|p| match (v + p) % 11 {
                        0 => 0.0,
                        1 => f64::NAN,
                        2 => -0.0,
                        k => (k as f64 * 0.37 + v as f64).sin() * 3.0,
                    })
                    .collect()
            })
            .collect();
        for text in texts {
            let e = Expression::parse(text).unwrap();
            // The first variable a constant, the others columns; each asked for counted.
            let asked = core::cell::Cell::new(0);
            let column = |i: usize| {
                asked.set(asked.get() + 1);
                match i {
                    0 if e.variables().len() > 2 => Column::Constant(0.25),
                    i => Column::Values(&xs[i % 3]),
                }
            };
            let value = |i: usize, p: usize| match column(i) {
                Column::Values(v) => v[p],
                Column::Constant(c) => c,
            };
            for work in [e.work_columns(), 0] {
                let mut out = vec![0.0; 37];
                let mut space = vec![0.0; work * 37];
                asked.set(0);
                e.eval_columns(&column, &mut out, &mut space);
                // With the work space it says it needs, each variable's column once per
                // mention: no part of the tree point by point.
                if work == e.work_columns() {
                    assert_eq!(asked.get(), mentions(&e.root), "{text}");
                }
                for (p, &y) in out.iter().enumerate() {
                    let want = e.eval(&|i| value(i, p));
                    assert_eq!(y.to_bits(), want.to_bits(), "{text} at {p}, {work} columns");
                }
            }
        }
        assert_eq!(
            Expression::parse("a - (b - (c - d))")
                .unwrap()
                .work_columns(),
            3
        );
        assert_eq!(
            Expression::parse("a + b + c + d").unwrap().work_columns(),
            1
        );
    }

    /// How many times a tree names a variable.
    fn mentions(n: &Node) -> usize {
        match n {
            Node::Num(_) => 0,
            Node::Var(_) => 1,
            Node::Neg(a) | Node::Not(a) | Node::Call1(_, a) => mentions(a),
            Node::Bin(_, a, b) | Node::Call2(_, a, b) => mentions(a) + mentions(b),
        }
    }

    #[test]
    fn errors_say_where() {
        assert_eq!(Expression::parse("1 +").unwrap_err().position, 3);
        assert_eq!(Expression::parse("foo(1)").unwrap_err().position, 0);
        assert!(Expression::parse("(1").is_err());
        assert!(Expression::parse("1 2").is_err());
        assert!(Expression::parse(&"(".repeat(10_000)).is_err());
        assert!(Expression::parse(&"-".repeat(10_000)).is_err());
        assert!(Expression::parse(&"1+".repeat(5_000)).is_err());
        let long = Expression::parse(&format!("{}1", "1+".repeat(300))).unwrap();
        assert_eq!(Expression::parse(&long.to_string()).unwrap(), long);
    }

    #[test]
    fn display_parses_back() {
        for t in [
            "sin(x)/x",
            "-a^2 + b % 3",
            "max(a, b) <= 2 and !c",
            "(-2) ^ 2 - (1 - 2) - -3",
            "2 ^ -3 ^ 2",
            "(1 < 2) == (a or b and c)",
            "-----------------7",
            "-(-(-(-(-(-(-(-(-(-7)))))))))",
        ] {
            let e = Expression::parse(t).unwrap();
            let back = Expression::parse(&e.to_string()).unwrap();
            assert_eq!(e, back, "{t} printed as {e}");
        }
    }
}
