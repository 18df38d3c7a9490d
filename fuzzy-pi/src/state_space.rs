//! Single-input single-output linear plants `x' = A x + B u`, `y = C x` (any order), and their
//! zero-order-hold discretisation.

use crate::error::{Error, Result};
use nalgebra::{DMatrix, DVector, RowDVector};

/// A SISO state-space model. Build it with [`StateSpace::new`], which checks the dimensions.
#[derive(Clone, Debug, PartialEq)]
pub struct StateSpace {
    /// `n x n` state matrix.
    pub a: DMatrix<f64>,
    /// `n x 1` input matrix.
    pub b: DVector<f64>,
    /// `1 x n` output matrix.
    pub c: RowDVector<f64>,
}

impl StateSpace {
    /// Checks that `a` is square, `b` and `c` have its order, and every entry is finite.
    pub fn new(a: DMatrix<f64>, b: DVector<f64>, c: RowDVector<f64>) -> Result<StateSpace> {
        let n = a.nrows();
        if n == 0 || a.ncols() != n {
            return Err(Error::Dimension(format!(
                "A must be square and non-empty, is {}x{}",
                a.nrows(),
                a.ncols()
            )));
        }
        if b.len() != n {
            return Err(Error::Dimension(format!(
                "B must have {n} rows (the order of A), has {}",
                b.len()
            )));
        }
        if c.len() != n {
            return Err(Error::Dimension(format!(
                "C must have {n} columns (the order of A), has {}",
                c.len()
            )));
        }
        if a.iter()
            .chain(b.iter())
            .chain(c.iter())
            .any(|v| !v.is_finite())
        {
            return Err(Error::Dimension(
                "every entry of A, B and C must be finite".into(),
            ));
        }
        Ok(StateSpace { a, b, c })
    }

    /// From rows of `A`, the entries of `B` and `C`.
    pub fn from_rows(a: &[Vec<f64>], b: &[f64], c: &[f64]) -> Result<StateSpace> {
        let n = a.len();
        if a.iter().any(|r| r.len() != n) {
            return Err(Error::Dimension(format!(
                "A must be {n}x{n}: every row needs {n} entries"
            )));
        }
        let a = DMatrix::from_fn(n, n, |i, j| a[i][j]);
        StateSpace::new(
            a,
            DVector::from_column_slice(b),
            RowDVector::from_row_slice(c),
        )
    }

    /// A first-order lag `y' = (-y + gain u) / tau`.
    pub fn first_order(tau: f64, gain: f64) -> Result<StateSpace> {
        StateSpace::from_rows(&[vec![-1.0 / tau]], &[gain / tau], &[1.0])
    }

    /// The order `n`.
    pub fn order(&self) -> usize {
        self.a.nrows()
    }

    /// The zero-order-hold equivalent at sample time `ts`: `x(k+1) = Ad x(k) + Bd u(k)` with
    /// `[Ad Bd; 0 1] = exp([A B; 0 0] ts)`.
    pub fn zoh(&self, ts: f64) -> Result<StateSpace> {
        if !(ts.is_finite() && ts > 0.0) {
            return Err(Error::Parameter {
                name: "ts",
                message: format!("must be finite and > 0, got {ts}"),
            });
        }
        let n = self.order();
        let mut m = DMatrix::zeros(n + 1, n + 1);
        m.view_mut((0, 0), (n, n)).copy_from(&(&self.a * ts));
        m.view_mut((0, n), (n, 1)).copy_from(&(&self.b * ts));
        let e = m.exp();
        let ad = e.view((0, 0), (n, n)).into_owned();
        let bd = DVector::from_iterator(n, e.view((0, n), (n, 1)).iter().copied());
        StateSpace::new(ad, bd, self.c.clone())
    }
}

/// A plant as YAML holds it: `a` as nested lists, `b` and `c` as lists (or one-column /
/// one-row nested lists).
#[derive(Clone, Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantFile {
    /// Rows of `A`.
    pub a: Vec<Vec<f64>>,
    /// `B`, as `[b1, b2, ...]` or `[[b1], [b2], ...]`.
    pub b: Vector,
    /// `C`, as `[c1, c2, ...]` or `[[c1, c2, ...]]`.
    pub c: Vector,
}

/// A vector written flat or nested.
#[derive(Clone, Debug, serde::Deserialize)]
#[serde(untagged)]
pub enum Vector {
    /// `[v1, v2, ...]`.
    Flat(Vec<f64>),
    /// `[[v1], [v2], ...]` or `[[v1, v2, ...]]`.
    Nested(Vec<Vec<f64>>),
}

impl Vector {
    fn flatten(&self) -> Vec<f64> {
        match self {
            Vector::Flat(v) => v.clone(),
            Vector::Nested(rows) => rows.iter().flatten().copied().collect(),
        }
    }
}

impl PlantFile {
    /// Parses YAML text.
    pub fn parse(text: &str) -> Result<PlantFile> {
        fuzzy_core::io::yaml::from_str(text).map_err(|e| Error::Parse(e.to_string()))
    }

    /// The validated model.
    pub fn to_state_space(&self) -> Result<StateSpace> {
        StateSpace::from_rows(&self.a, &self.b.flatten(), &self.c.flatten())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zoh_of_a_first_order_lag_is_exact() {
        let p = StateSpace::first_order(0.05, 1.0)
            .unwrap()
            .zoh(1e-3)
            .unwrap();
        let a = (-1e-3f64 / 0.05).exp();
        assert!((p.a[(0, 0)] - a).abs() < 1e-15);
        assert!((p.b[0] - (1.0 - a)).abs() < 1e-15);
    }

    #[test]
    fn zoh_of_a_double_integrator() {
        let p = StateSpace::from_rows(&[vec![0.0, 1.0], vec![0.0, 0.0]], &[0.0, 1.0], &[1.0, 0.0])
            .unwrap()
            .zoh(0.1)
            .unwrap();
        assert!((p.a[(0, 1)] - 0.1).abs() < 1e-15);
        assert!((p.b[0] - 0.005).abs() < 1e-15 && (p.b[1] - 0.1).abs() < 1e-15);
    }

    #[test]
    fn dimensions_are_checked() {
        assert!(StateSpace::from_rows(&[vec![1.0, 2.0]], &[1.0], &[1.0]).is_err());
        assert!(StateSpace::from_rows(&[vec![1.0]], &[1.0, 2.0], &[1.0]).is_err());
        assert!(StateSpace::from_rows(&[vec![f64::NAN]], &[1.0], &[1.0]).is_err());
        let f = PlantFile::parse("a: [[-1, 0], [1, -2]]\nb: [[1], [0]]\nc: [[0, 1]]\n").unwrap();
        assert_eq!(f.to_state_space().unwrap().order(), 2);
        assert!(
            PlantFile::parse("a: [[-1]]\nb: [1]\nc: [1]\nd: 0\n")
                .unwrap_err()
                .to_string()
                .contains("unknown field")
        );
    }
}
