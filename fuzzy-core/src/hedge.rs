//! Linguistic hedges (`very`, `somewhat`, ...): functions of a membership degree that a rule
//! applies to a proposition (`E is very NB`) or to the activation a consequent receives
//! (`then U is very PB`, as fuzzylite does).

use crate::math::sqrt;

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
    /// Every hedge, in the order of the declaration.
    pub const ALL: [Hedge; 6] = [
        Hedge::Not,
        Hedge::Very,
        Hedge::Somewhat,
        Hedge::Extremely,
        Hedge::Seldom,
        Hedge::Any,
    ];

    /// The hedge a (lower-case) word of rule text names.
    pub fn from_word(w: &str) -> Option<Hedge> {
        Hedge::ALL.into_iter().find(|h| h.word() == w)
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hedge_values() {
        assert_eq!(Hedge::Very.apply(0.5), 0.25);
        assert_eq!(Hedge::Not.apply(0.25), 0.75);
        assert_eq!(Hedge::Any.apply(0.0), 1.0);
        assert!((Hedge::Extremely.apply(0.25) - 0.125).abs() < 1e-15);
        assert!((Hedge::Seldom.apply(0.5) - 0.5).abs() < 1e-15);
    }

    #[test]
    fn every_hedge_is_named_by_its_word() {
        for h in Hedge::ALL {
            assert_eq!(Hedge::from_word(h.word()), Some(h));
        }
        assert_eq!(Hedge::from_word("rather"), None);
    }
}
