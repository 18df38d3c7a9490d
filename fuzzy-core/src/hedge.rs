//! Linguistic hedges (`very`, `somewhat`, ...): functions of a membership degree that a rule
//! applies to a proposition (`E is very NB`) or to the activation a consequent receives
//! (`then U is very PB`, as fuzzylite does).

use crate::math::sqrt;
use serde::{Deserialize, Serialize};

/// A linguistic hedge, applied to a membership degree.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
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
    /// `mu^(numerator/denominator)`: what Octave's and MATLAB's hedges mean (a rule index's
    /// fraction `.05`, `.2`, `.3` is the power 0.5, 2, 3); made by the engine from a hedge word under Octave's or MATLAB's semantics, never
    /// written in a rule.
    Power {
        /// The exponent's numerator.
        numerator: u16,
        /// The exponent's denominator.
        denominator: u16,
    },
}

/// Where a hedge stands, for its meaning under a semantics.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Place {
    /// On a proposition of the antecedent.
    Antecedent,
    /// On the consequent of a Takagi-Sugeno (weighted) output: it changes the activation.
    WeightedConsequent,
    /// On the consequent of a Mamdani output.
    SetConsequent,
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
            Hedge::Power { .. } => "power",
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
            Hedge::Power {
                numerator,
                denominator,
            } => crate::math::powf(mu, f64::from(numerator) / f64::from(denominator)),
        }
    }

    /// What the hedge written `self` means at `place` under `semantics`: fuzzylite's and
    /// the exact semantics' formulas, or Octave's powers (MATLAB's files have no hedges; we
    /// read them as Octave does): `very` mu^2, `somewhat` mu^0.5, `extremely` mu^3, `seldom`
    /// mu^0.1 (the indices' `.2`, `.05`, `.3`, `.01`), and on a Takagi-Sugeno consequent the
    /// activation to the inverse power (Octave's `w^(1/h)`). `Err` names what has no meaning
    /// there: a hedge on a Mamdani consequent under Octave or MATLAB, which changes the output
    /// term (`mu(x)^h`, `1 - mu(x)`), not the activation; the engine makes such a consequent a
    /// `hedged` term of its own instead (`engine/build.rs`).
    pub(crate) fn meaning(
        self,
        semantics: crate::spec::Semantics,
        place: Place,
    ) -> core::result::Result<Hedge, &'static str> {
        use crate::spec::Semantics;
        match semantics {
            Semantics::Exact | Semantics::Fuzzylite | Semantics::Fuzzylite6 => Ok(self),
            Semantics::Matlab | Semantics::Octave => {
                let tenths: u16 = match self {
                    // `X is any` is fuzzylite's; what Octave makes of the index `.99` (a power
                    // 9.9 of a term 0?) is not known here: refused, not guessed.
                    Hedge::Any => {
                        return Err(
                            "`any` is fuzzylite's hedge: MATLAB and Octave have no such proposition",
                        );
                    }
                    Hedge::Not | Hedge::Power { .. } => {
                        return if place == Place::SetConsequent && self == Hedge::Not {
                            Err(
                                "`not` on a Mamdani consequent (MATLAB and Octave complement the output term) is not supported yet",
                            )
                        } else {
                            Ok(self)
                        };
                    }
                    Hedge::Very => 20,
                    Hedge::Somewhat => 5,
                    Hedge::Extremely => 30,
                    Hedge::Seldom => 1,
                };
                match place {
                    Place::Antecedent => Ok(Hedge::Power {
                        numerator: tenths,
                        denominator: 10,
                    }),
                    Place::WeightedConsequent => Ok(Hedge::Power {
                        numerator: 10,
                        denominator: tenths,
                    }),
                    Place::SetConsequent => Err(
                        "a hedge on a Mamdani consequent (Octave raises the output term to its power) is not supported yet",
                    ),
                }
            }
        }
    }

    /// The bounds of the hedged degree when the degree lies in `[lo, hi]`: each hedge is
    /// monotone, so the bounds map through it (`not`, decreasing, swaps them).
    pub fn apply_to_bounds(self, (lo, hi): (f64, f64)) -> (f64, f64) {
        match self {
            Hedge::Not => (self.apply(hi), self.apply(lo)),
            Hedge::Very
            | Hedge::Somewhat
            | Hedge::Extremely
            | Hedge::Seldom
            | Hedge::Any
            | Hedge::Power { .. } => (self.apply(lo), self.apply(hi)),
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

    #[test]
    fn bounds_hold_every_hedged_degree() {
        let grid: alloc::vec::Vec<f64> = (0..=20).map(|i| f64::from(i) / 20.0).collect();
        for h in Hedge::ALL {
            for (i, &lo) in grid.iter().enumerate() {
                for &hi in &grid[i..] {
                    let (l, u) = h.apply_to_bounds((lo, hi));
                    for &mu in grid.iter().filter(|&&m| lo <= m && m <= hi) {
                        let v = h.apply(mu);
                        assert!(l <= v && v <= u, "{h:?}: {v} outside [{l}, {u}]");
                    }
                }
            }
        }
    }
}
