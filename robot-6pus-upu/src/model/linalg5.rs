//! The Cholesky factorisation `M = L L^T` of the 5 x 5 symmetric positive definite matrices on
//! the simulation's hot path (the mass matrices, `J^T W J`; five solves per step). nalgebra's
//! general factorisation divides by the diagonal in every solve and moves its matrices by
//! value; with its copies it was an eighth of a step's wall time. This one keeps the
//! reciprocals of the diagonal, so a solve only multiplies, and lives where it is made. (An LU
//! of the same make for the forward kinematics' slider Jacobian measured no faster than
//! nalgebra's, which stays.)

// Triangular factors read clearest, and compile tightest, with indices.
#![allow(clippy::needless_range_loop)]

use crate::model::dynamics::{Generalised, Matrix5};

/// The Cholesky factor of a 5 x 5 symmetric positive definite matrix.
#[derive(Clone, Copy, Debug)]
pub struct Cholesky5 {
    /// `L` below the diagonal, row-major (`l[i][j]`, `j < i`).
    l: [[f64; 5]; 5],
    /// `1 / L_ii`.
    inv: [f64; 5],
}

impl Cholesky5 {
    /// Factors the matrix whose lower triangle `m` holds; `None` unless it is positive definite
    /// (a NaN anywhere also gives `None`).
    ///
    /// ```
    /// use robot_6pus_upu::model::dynamics::{Generalised, Matrix5};
    /// use robot_6pus_upu::model::linalg5::Cholesky5;
    /// let m = Matrix5::from_fn(|i, j| if i == j { 4.0 } else { 1.0 });
    /// let b = Generalised::from([1.0, 2.0, 3.0, 4.0, 5.0]);
    /// let x = Cholesky5::new(&m).unwrap().solve(&b);
    /// assert!((m * x - b).amax() < 1e-14);
    /// assert!(Cholesky5::new(&(-m)).is_none());
    /// ```
    pub fn new(m: &Matrix5) -> Option<Cholesky5> {
        let mut l = [[0.0; 5]; 5];
        let mut inv = [0.0; 5];
        for j in 0..5 {
            let mut d = m[(j, j)];
            for k in 0..j {
                d -= l[j][k] * l[j][k];
            }
            // Every L_jk computed so far enters a later pivot, squared: a NaN or an infinity
            // anywhere in the lower triangle ends here.
            if !(d > 0.0 && d < f64::INFINITY) {
                return None;
            }
            let r = 1.0 / d.sqrt();
            inv[j] = r;
            for i in j + 1..5 {
                let mut s = m[(i, j)];
                for k in 0..j {
                    s -= l[i][k] * l[j][k];
                }
                l[i][j] = s * r;
            }
        }
        Some(Cholesky5 { l, inv })
    }

    /// `M^-1 b`.
    pub fn solve(&self, b: &Generalised) -> Generalised {
        let mut y = [0.0; 5];
        for i in 0..5 {
            let mut s = b[i];
            for k in 0..i {
                s -= self.l[i][k] * y[k];
            }
            y[i] = s * self.inv[i];
        }
        let mut x = [0.0; 5];
        for i in (0..5).rev() {
            let mut s = y[i];
            for k in i + 1..5 {
                s -= self.l[k][i] * x[k];
            }
            x[i] = s * self.inv[i];
        }
        Generalised::from(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// Against nalgebra's factorisation on random well-conditioned SPD matrices.
        #[test]
        fn agrees_with_nalgebra(a in prop::collection::vec(-1.0f64..1.0, 25),
                                b in prop::collection::vec(-10.0f64..10.0, 5),
                                scale in 1e-3f64..1e3) {
            let a = Matrix5::from_iterator(a);
            let m = (a * a.transpose() + Matrix5::identity()) * scale;
            let b = Generalised::from_iterator(b);
            let ours = Cholesky5::new(&m).map(|c| c.solve(&b));
            let theirs = m.cholesky().map(|c| c.solve(&b));
            prop_assert!(ours.is_some() && theirs.is_some());
            let (ours, theirs) = (ours.unwrap_or_default(), theirs.unwrap_or_default());
            prop_assert!((ours - theirs).amax() <= 1e-12 * theirs.amax().max(1e-300), "{ours} vs {theirs}");
        }
    }

    #[test]
    fn refuses_what_is_not_positive_definite() {
        let mut m = Matrix5::identity();
        m[(3, 3)] = 0.0;
        assert!(Cholesky5::new(&m).is_none());
        m[(3, 3)] = f64::NAN;
        assert!(Cholesky5::new(&m).is_none());
        m[(3, 3)] = 1.0;
        for (i, j) in [(4, 3), (1, 0), (4, 0), (2, 1)] {
            for bad in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
                let mut m = Matrix5::identity();
                m[(i, j)] = bad;
                assert!(Cholesky5::new(&m).is_none(), "{bad} at ({i}, {j})");
            }
        }
        m[(0, 0)] = f64::INFINITY;
        assert!(Cholesky5::new(&m).is_none());
        // Indefinite: [[1, 2], [2, 1]] in the corner.
        let mut m = Matrix5::identity();
        m[(1, 0)] = 2.0;
        assert!(Cholesky5::new(&m).is_none());
    }
}
