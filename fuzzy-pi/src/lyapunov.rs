//! Lyapunov equations, solved in nalgebra by the Kronecker (vectorised) form, which is exact
//! and simple for the small orders of control loops (up to order 20):
//!
//! - continuous: `A^T P + P A = -Q`, `(I (x) A^T + A^T (x) I) vec(P) = -vec(Q)`;
//! - discrete: `A^T P A - P = -Q`, `(A^T (x) A^T - I) vec(P) = -vec(Q)`.
//!
//! For `Q` positive definite, `P` is positive definite exactly when `A` is stable (Hurwitz, or
//! Schur for the discrete equation). Every solution comes with its residual.

use crate::error::{Error, Result};
use nalgebra::DMatrix;

/// The largest order solved.
pub const MAX_ORDER: usize = 20;

/// A solution `P` with its relative residual and whether it is positive definite.
#[derive(Clone, Debug, PartialEq)]
pub struct Lyapunov {
    /// The symmetric solution.
    pub p: DMatrix<f64>,
    /// `||residual||_F / (2 ||A||_F ||P||_F + ||Q||_F)`.
    pub residual: f64,
    /// Whether `P` passed a Cholesky factorisation.
    pub positive_definite: bool,
}

fn check(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<usize> {
    let n = a.nrows();
    if n == 0 || a.ncols() != n || q.nrows() != n || q.ncols() != n {
        return Err(Error::Dimension(format!(
            "A ({}x{}) and Q ({}x{}) must be square of one order",
            a.nrows(),
            a.ncols(),
            q.nrows(),
            q.ncols()
        )));
    }
    if n > MAX_ORDER {
        return Err(Error::Dimension(format!(
            "order {n} is above the {MAX_ORDER} this solver handles"
        )));
    }
    if a.iter().chain(q.iter()).any(|v| !v.is_finite()) {
        return Err(Error::Numerical("A and Q must be finite".into()));
    }
    Ok(n)
}

fn solve(op: DMatrix<f64>, q: &DMatrix<f64>, n: usize) -> Result<DMatrix<f64>> {
    let rhs = -nalgebra::DVector::from_column_slice(q.as_slice());
    let lu = op.lu();
    let x = lu.solve(&rhs).ok_or_else(|| {
        Error::Numerical(
            "the Lyapunov operator is singular (eigenvalues on the stability boundary)".into(),
        )
    })?;
    if x.iter().any(|v| !v.is_finite()) {
        return Err(Error::Numerical("the Lyapunov operator is singular".into()));
    }
    let p = DMatrix::from_column_slice(n, n, x.as_slice());
    Ok((&p + p.transpose()) * 0.5)
}

fn finish(p: DMatrix<f64>, residual: DMatrix<f64>, a: &DMatrix<f64>, q: &DMatrix<f64>) -> Lyapunov {
    let scale = 2.0 * a.norm() * p.norm() + q.norm();
    let residual = if scale > 0.0 {
        residual.norm() / scale
    } else {
        residual.norm()
    };
    let positive_definite = p.clone().cholesky().is_some();
    Lyapunov {
        p,
        residual,
        positive_definite,
    }
}

/// Solves `A^T P + P A = -Q`.
///
/// ```
/// use nalgebra::DMatrix;
/// let a = DMatrix::from_row_slice(1, 1, &[-2.0]);
/// let l = fuzzy_pi::lyapunov::continuous(&a, &DMatrix::identity(1, 1)).unwrap();
/// assert!((l.p[(0, 0)] - 0.25).abs() < 1e-15 && l.positive_definite);
/// ```
pub fn continuous(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<Lyapunov> {
    let n = check(a, q)?;
    let at = a.transpose();
    let i = DMatrix::<f64>::identity(n, n);
    let op = i.kronecker(&at) + at.kronecker(&i);
    let p = solve(op, q, n)?;
    let r = &at * &p + &p * a + q;
    Ok(finish(p, r, a, q))
}

/// Solves `A^T P A - P = -Q`.
pub fn discrete(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<Lyapunov> {
    let n = check(a, q)?;
    let at = a.transpose();
    let op = at.kronecker(&at) - DMatrix::<f64>::identity(n * n, n * n);
    let p = solve(op, q, n)?;
    let r = &at * &p * a - &p + q;
    Ok(finish(p, r, a, q))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_form_continuous() {
        // Diagonal A: p_ii = q_ii / (-2 a_ii).
        let a = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![-1.0, -3.0]));
        let l = continuous(&a, &DMatrix::identity(2, 2)).unwrap();
        assert!((l.p[(0, 0)] - 0.5).abs() < 1e-15 && (l.p[(1, 1)] - 1.0 / 6.0).abs() < 1e-15);
        assert!(l.p[(0, 1)].abs() < 1e-15 && l.positive_definite && l.residual < 1e-15);
        // Harmonic oscillator with damping: A = [0 1; -k -c], Q = I.
        let (k, c) = (2.0, 3.0);
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -k, -c]);
        let l = continuous(&a, &DMatrix::identity(2, 2)).unwrap();
        // Known solution: p12 = 1/(2k), p22 = (1 + 1/k)/(2c), p11 = c p12 + k p22.
        let p12 = 1.0 / (2.0 * k);
        let p22 = (1.0 + 1.0 / k) / (2.0 * c);
        let p11 = c * p12 + k * p22;
        assert!(
            (l.p[(0, 1)] - p12).abs() < 1e-14
                && (l.p[(1, 1)] - p22).abs() < 1e-14
                && (l.p[(0, 0)] - p11).abs() < 1e-14
        );
    }

    #[test]
    fn closed_form_discrete() {
        // Scalar: p = q / (1 - a^2).
        let a = DMatrix::from_row_slice(1, 1, &[0.5]);
        let l = discrete(&a, &DMatrix::identity(1, 1)).unwrap();
        assert!((l.p[(0, 0)] - 4.0 / 3.0).abs() < 1e-15 && l.positive_definite);
        let a = DMatrix::from_row_slice(1, 1, &[1.5]);
        let l = discrete(&a, &DMatrix::identity(1, 1)).unwrap();
        assert!(!l.positive_definite && (l.p[(0, 0)] + 0.8).abs() < 1e-15);
    }

    #[test]
    fn boundary_is_singular_and_sizes_are_checked() {
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -1.0, 0.0]); // eigenvalues +-i
        assert!(matches!(
            continuous(&a, &DMatrix::identity(2, 2)),
            Err(Error::Numerical(_))
        ));
        assert!(continuous(&a, &DMatrix::identity(3, 3)).is_err());
        assert!(discrete(&DMatrix::identity(1, 1), &DMatrix::identity(1, 1)).is_err());
    }
}
