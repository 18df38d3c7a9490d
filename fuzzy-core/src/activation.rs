//! fuzzylite's activation methods: which rules fire, and with what activation. [`Activation`]
//! is written as fuzzylite writes it and runs the engine's rules ([`Activation::run`]).

use crate::error::{Error, SyntaxError};
use alloc::format;
use alloc::string::String;
use alloc::vec::Vec;
use serde::{Deserialize, Serialize};

/// How the rules' activations are turned into firings (fuzzylite's activation methods). A
/// rule fires only if its (possibly changed) activation reaches the firing threshold.
///
/// Written as fuzzylite writes it, in lower case: `general`, `proportional`,
/// `threshold >= 0.5`, `first 2 0.3` (rules, least activation), `last 1`, `highest 2`,
/// `lowest 1`.
///
/// ```
/// use fuzzy_core::{Activation, Comparison};
/// let a: Activation = "threshold >= 0.5".parse().unwrap();
/// assert_eq!(a, Activation::Threshold { comparison: Comparison::GreaterOrEqual, value: 0.5 });
/// assert_eq!(a.to_string(), "threshold >= 0.5");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub enum Activation {
    /// Every rule, with its own activation.
    #[default]
    General,
    /// Every rule, its activation divided by the sum of all activations.
    Proportional,
    /// Only the rules whose activation compares true with `value`.
    Threshold {
        /// The comparison: `<`, `<=`, `==`, `!=`, `>=`, `>`.
        comparison: Comparison,
        /// The value compared with.
        value: f64,
    },
    /// The first `rules` rules, in order, whose activation is at least `threshold`.
    First {
        /// How many rules fire at most.
        rules: usize,
        /// The least activation that counts.
        threshold: f64,
    },
    /// The last `rules` rules, in order, whose activation is at least `threshold`.
    Last {
        /// How many rules fire at most.
        rules: usize,
        /// The least activation that counts.
        threshold: f64,
    },
    /// The `rules` most activated rules (ties: the earlier rule first).
    Highest {
        /// How many rules fire at most.
        rules: usize,
    },
    /// The `rules` least activated rules among those that fire at all (ties: the earlier first).
    Lowest {
        /// How many rules fire at most.
        rules: usize,
    },
}

impl Activation {
    pub(crate) fn is_general(&self) -> bool {
        *self == Activation::General
    }

    /// Whether the rules must run one by one in their order (every method but `general`).
    pub(crate) fn is_ordered(self) -> bool {
        self != Activation::General
    }

    /// How a block of points runs the rules under this method (`engine::columns`), given
    /// whether a rule reads an output's activation. The methods that decide a rule's firing
    /// from that rule's activation and what the rules before it did run rule after rule,
    /// each over the whole block (`proportional` from all the activations first). `highest`
    /// and `lowest`, which fire in the order of a heap, and `last`, from the last rule back,
    /// have every activation computed over the block, then pick and fire at each point.
    /// `highest` and `lowest` compute every activation before any rule fires anyway; `last`
    /// fires as it goes, so a rule of it that reads an output must read what the rules after
    /// it fired: those rule bases run point by point.
    pub(crate) fn by_blocks(self, reads_outputs: bool) -> Option<BlockActivation> {
        match self {
            Activation::General => Some(BlockActivation::General),
            Activation::Proportional => Some(BlockActivation::Proportional),
            Activation::Threshold { comparison, value } => {
                Some(BlockActivation::Threshold { comparison, value })
            }
            Activation::First { rules, threshold } => Some(BlockActivation::First {
                rules: rules as f64,
                threshold,
            }),
            Activation::Highest { .. } | Activation::Lowest { .. } => {
                Some(BlockActivation::AtEachPoint)
            }
            Activation::Last { .. } => (!reads_outputs).then_some(BlockActivation::AtEachPoint),
        }
    }

    /// Refuses what no engine can run: a method that lets no rule fire, a threshold that is
    /// not a number.
    pub(crate) fn validate(self) -> Result<(), Error> {
        let invalid = |message: String| Error::Parameter {
            path: "rules.activation".into(),
            message,
        };
        if let Activation::First { rules: 0, .. }
        | Activation::Last { rules: 0, .. }
        | Activation::Highest { rules: 0 }
        | Activation::Lowest { rules: 0 } = self
        {
            return Err(invalid(
                "must let at least one rule fire (rules >= 1)".into(),
            ));
        }
        if let Activation::Threshold { value, .. }
        | Activation::First {
            threshold: value, ..
        }
        | Activation::Last {
            threshold: value, ..
        } = self
        {
            if !value.is_finite() {
                return Err(invalid(format!(
                    "the threshold must be finite, got {value}"
                )));
            }
        }
        Ok(())
    }

    /// Runs `rules` under this method: computes the activations it needs, in the order it
    /// needs them, and fires the rules it selects, each with the activation it gives them.
    /// `fires(a)` says whether an activation reaches the firing threshold.
    #[inline]
    pub(crate) fn run<R: Rules>(self, rules: &mut R, fires: impl Fn(f64) -> bool) {
        let n = rules.len();
        match self {
            Activation::General => {
                for i in 0..n {
                    let a = rules.activation(i);
                    rules.fire(i, a);
                }
            }
            Activation::Proportional => {
                let mut sum = 0.0;
                for i in 0..n {
                    let a = rules.activation(i);
                    rules.memo()[i] = a;
                    sum += a;
                }
                if sum > 0.0 {
                    for i in 0..n {
                        let a = rules.memo()[i] / sum;
                        rules.fire(i, a);
                    }
                }
            }
            Activation::Threshold { comparison, value } => {
                for i in 0..n {
                    let a = rules.activation(i);
                    if comparison.holds(a, value) {
                        rules.fire(i, a);
                    }
                }
            }
            Activation::First {
                rules: most,
                threshold,
            }
            | Activation::Last {
                rules: most,
                threshold,
            } => {
                let mut fired = 0;
                let first = matches!(self, Activation::First { .. });
                for k in 0..n {
                    let i = if first { k } else { n - 1 - k };
                    let a = rules.activation(i);
                    if fired < most && fires(a) && a >= threshold {
                        rules.fire(i, a);
                        fired += 1;
                    }
                }
            }
            Activation::Highest { rules: most } | Activation::Lowest { rules: most } => {
                // fuzzylite keeps the candidates in a `std::priority_queue`: which of equal
                // activations comes first is that heap's order, reproduced by `Heap`.
                let highest = matches!(self, Activation::Highest { .. });
                for i in 0..n {
                    let a = rules.activation(i);
                    rules.memo()[i] = a;
                }
                // Pop the `most` first into the heap's tail (as `std::pop_heap` leaves them),
                // then fire them in that order.
                let (keys, slots) = rules.memo_and_heap();
                let mut len = 0;
                let mut heap = Heap {
                    slots,
                    len: &mut len,
                    keys,
                    highest,
                };
                for i in 0..n {
                    if fires(heap.keys[i]) {
                        heap.push(i as u32);
                    }
                }
                let candidates = *heap.len;
                let picked = most.min(candidates);
                for _ in 0..picked {
                    heap.pop();
                }
                for j in 0..picked {
                    let (keys, slots) = rules.memo_and_heap();
                    let i = slots[candidates - 1 - j] as usize;
                    let a = keys[i];
                    rules.fire(i, a);
                }
            }
        }
    }
}

/// The activation methods a block of points runs rule after rule ([`Activation::by_blocks`]),
/// as [`Activation::run`] runs them for one point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum BlockActivation {
    /// Every rule with its activation.
    General,
    /// Every activation first, then every rule with its share of their sum, if positive.
    Proportional,
    /// The rules whose activation compares true with `value`.
    Threshold { comparison: Comparison, value: f64 },
    /// The first `rules` rules (counted in a column of floats) that fire and reach
    /// `threshold`.
    First { rules: f64, threshold: f64 },
    /// Every activation over the block, then at each point the engine's method picks the
    /// rules and fires them (`highest`, `lowest`, and `last` when no rule reads an output).
    AtEachPoint,
}

impl BlockActivation {
    /// Whether the block's rules fire over its columns, leaving its cuts and activated terms
    /// there (every method but `AtEachPoint`, which fires at each point).
    pub(crate) fn fires_by_columns(self) -> bool {
        match self {
            BlockActivation::General
            | BlockActivation::Proportional
            | BlockActivation::Threshold { .. }
            | BlockActivation::First { .. } => true,
            BlockActivation::AtEachPoint => false,
        }
    }

    /// Whether the block keeps every rule's activation (`Columns::memo`).
    pub(crate) fn keeps_activations(self) -> bool {
        match self {
            BlockActivation::Proportional | BlockActivation::AtEachPoint => true,
            BlockActivation::General
            | BlockActivation::Threshold { .. }
            | BlockActivation::First { .. } => false,
        }
    }
}

/// A binary heap of rule indices ordered by their activations, with the sift-up and sift-down
/// of libstdc++'s `push_heap` and `pop_heap` (which `std::priority_queue` uses), so that equal
/// activations leave in fuzzylite's order. `highest`: a max-heap (`a < b` orders), else a
/// min-heap (`a > b`).
struct Heap<'a> {
    slots: &'a mut [u32],
    len: &'a mut usize,
    keys: &'a [f64],
    highest: bool,
}

impl Heap<'_> {
    /// Whether `a` goes below `b` (the comparator).
    fn below(&self, a: u32, b: u32) -> bool {
        let (x, y) = (self.keys[a as usize], self.keys[b as usize]);
        if self.highest { x < y } else { x > y }
    }

    /// libstdc++'s `__push_heap`.
    fn sift_up(&mut self, mut hole: usize, value: u32) {
        while hole > 0 {
            let parent = (hole - 1) / 2;
            if !self.below(self.slots[parent], value) {
                break;
            }
            self.slots[hole] = self.slots[parent];
            hole = parent;
        }
        self.slots[hole] = value;
    }

    fn push(&mut self, i: u32) {
        if *self.len < self.slots.len() {
            *self.len += 1;
            self.sift_up(*self.len - 1, i);
        }
    }

    /// The top, removed and left just past the heap's end: libstdc++'s `pop_heap`
    /// (`__adjust_heap` then `__push_heap`).
    fn pop(&mut self) -> Option<u32> {
        if *self.len == 0 {
            return None;
        }
        let top = self.slots[0];
        *self.len -= 1;
        let len = *self.len;
        if len == 0 {
            return Some(top);
        }
        let value = self.slots[len];
        let (mut hole, mut child) = (0, 0);
        while child < (len - 1) / 2 {
            child = 2 * (child + 1);
            if self.below(self.slots[child], self.slots[child - 1]) {
                child -= 1;
            }
            self.slots[hole] = self.slots[child];
            hole = child;
        }
        if len % 2 == 0 && child == (len - 2) / 2 {
            child = 2 * (child + 1);
            self.slots[hole] = self.slots[child - 1];
            hole = child - 1;
        }
        self.sift_up(hole, value);
        self.slots[len] = top;
        Some(top)
    }
}

/// The rules an [`Activation`] runs: the engine's, over one evaluation's scratch.
pub(crate) trait Rules {
    /// How many rules there are.
    fn len(&self) -> usize;
    /// Rule `i`'s activation (its antecedent times its weight).
    fn activation(&mut self, i: usize) -> f64;
    /// Fires rule `i` with activation `a` into its consequents.
    fn fire(&mut self, i: usize, a: f64);
    /// Room for one activation per rule, for the methods that look at all rules first.
    fn memo(&mut self) -> &mut [f64];
    /// The same room, and room for one rule index per rule.
    fn memo_and_heap(&mut self) -> (&mut [f64], &mut [u32]);
}

impl core::str::FromStr for Activation {
    type Err = SyntaxError;
    fn from_str(s: &str) -> Result<Self, SyntaxError> {
        parse(s)
    }
}

fn parse(s: &str) -> Result<Activation, SyntaxError> {
    let w: Vec<&str> = s.split_whitespace().collect();
    let bad = || {
        SyntaxError::new(
            0,
            format!(
                "`{s}` is not an activation: general, proportional, threshold OP VALUE, first N [MIN], last N [MIN], highest N, lowest N"
            ),
        )
    };
    let count = |i: usize| -> Result<usize, SyntaxError> {
        w.get(i).map_or(Ok(1), |t| t.parse().map_err(|_| bad()))
    };
    let real = |i: usize| -> Result<f64, SyntaxError> {
        w.get(i).map_or(Ok(0.0), |t| t.parse().map_err(|_| bad()))
    };
    let name = w
        .first()
        .map(|n| n.to_ascii_lowercase())
        .unwrap_or_default();
    let max_words = match name.as_str() {
        "general" | "proportional" => 1,
        "highest" | "lowest" => 2,
        _ => 3,
    };
    if w.len() > max_words {
        return Err(bad());
    }
    Ok(match name.as_str() {
        "general" => Activation::General,
        "proportional" => Activation::Proportional,
        "threshold" => Activation::Threshold {
            comparison: match w.get(1) {
                None => Comparison::GreaterOrEqual,
                Some(c) => Comparison::from_symbol(c).ok_or_else(bad)?,
            },
            value: real(2)?,
        },
        "first" => Activation::First {
            rules: count(1)?,
            threshold: real(2)?,
        },
        "last" => Activation::Last {
            rules: count(1)?,
            threshold: real(2)?,
        },
        "highest" => Activation::Highest { rules: count(1)? },
        "lowest" => Activation::Lowest { rules: count(1)? },
        _ => return Err(bad()),
    })
}

impl core::fmt::Display for Activation {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match *self {
            Activation::General => f.write_str("general"),
            Activation::Proportional => f.write_str("proportional"),
            Activation::Threshold { comparison, value } => {
                write!(f, "threshold {} {value:?}", comparison.symbol())
            }
            Activation::First { rules, threshold } => write!(f, "first {rules} {threshold:?}"),
            Activation::Last { rules, threshold } => write!(f, "last {rules} {threshold:?}"),
            Activation::Highest { rules } => write!(f, "highest {rules}"),
            Activation::Lowest { rules } => write!(f, "lowest {rules}"),
        }
    }
}

impl TryFrom<String> for Activation {
    type Error = SyntaxError;
    fn try_from(s: String) -> Result<Self, SyntaxError> {
        s.parse()
    }
}

impl From<Activation> for String {
    fn from(a: Activation) -> String {
        alloc::format!("{a}")
    }
}

/// A comparison of an activation with a value, for [`Activation::Threshold`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Comparison {
    /// `<`
    Less,
    /// `<=`
    LessOrEqual,
    /// `==`
    Equal,
    /// `!=`
    NotEqual,
    /// `>=`
    GreaterOrEqual,
    /// `>`
    Greater,
}

impl Comparison {
    /// `a OP b`.
    pub fn holds(self, a: f64, b: f64) -> bool {
        match self {
            Comparison::Less => a < b,
            Comparison::LessOrEqual => a <= b,
            Comparison::Equal => a == b,
            Comparison::NotEqual => a != b,
            Comparison::GreaterOrEqual => a >= b,
            Comparison::Greater => a > b,
        }
    }

    /// The operator as written.
    pub fn symbol(self) -> &'static str {
        match self {
            Comparison::Less => "<",
            Comparison::LessOrEqual => "<=",
            Comparison::Equal => "==",
            Comparison::NotEqual => "!=",
            Comparison::GreaterOrEqual => ">=",
            Comparison::Greater => ">",
        }
    }

    /// Parses an operator.
    pub fn from_symbol(s: &str) -> Option<Comparison> {
        [
            Comparison::Less,
            Comparison::LessOrEqual,
            Comparison::Equal,
            Comparison::NotEqual,
            Comparison::GreaterOrEqual,
            Comparison::Greater,
        ]
        .into_iter()
        .find(|c| c.symbol() == s)
    }
}
