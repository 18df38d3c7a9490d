//! Adaptive Gauss-Kronrod (7/15) quadrature of `(integral f, integral x f)` on an interval, and
//! of the aggregated set between its kinks: the exact centroid of shapes and operators without a
//! closed form. Bounded work, no allocation.

use super::AggregatedSet;
use crate::math::fmax;
use alloc::vec::Vec;

const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// One Kronrod rule on `[a, b]`: `(m0, m1, error estimate)`.
fn kronrod(f: &mut dyn FnMut(f64) -> f64, a: f64, b: f64) -> (f64, f64, f64) {
    let c = 0.5 * (a + b);
    let h = 0.5 * (b - a);
    let fc = f(c);
    let (mut k0, mut k1) = (WGK[7] * fc, WGK[7] * fc * c);
    let (mut g0, mut g1) = (WG[3] * fc, WG[3] * fc * c);
    for j in 0..7 {
        let dx = h * XGK[j];
        let (x1, x2) = (c - dx, c + dx);
        let (f1, f2) = (f(x1), f(x2));
        k0 += WGK[j] * (f1 + f2);
        k1 += WGK[j] * (f1 * x1 + f2 * x2);
        if j % 2 == 1 {
            g0 += WG[j / 2] * (f1 + f2);
            g1 += WG[j / 2] * (f1 * x1 + f2 * x2);
        }
    }
    let err = ((k0 - g0) * h).abs() + ((k1 - g1) * h).abs() / (1.0 + c.abs());
    (k0 * h, k1 * h, err)
}

/// Integrates `f` and `x f` over `[a, b]` to an absolute tolerance `tol` in all, shared among
/// the subintervals by length, bisecting at most `budget` times. `stack` is reused work space.
fn moments(
    f: &mut dyn FnMut(f64) -> f64,
    a: f64,
    b: f64,
    tol: f64,
    budget: &mut usize,
    stack: &mut alloc::vec::Vec<(f64, f64)>,
) -> (f64, f64) {
    stack.clear();
    stack.push((a, b));
    let (mut m0, mut m1) = (0.0, 0.0);
    let width = b - a;
    while let Some((lo, hi)) = stack.pop() {
        let (s0, s1, err) = kronrod(f, lo, hi);
        let allowed = tol * (hi - lo) / width.max(f64::MIN_POSITIVE) + 1e-300;
        if err <= allowed
            || *budget == 0
            || stack.len() + 2 > stack.capacity()
            || hi - lo <= 1e-14 * width
        {
            m0 += s0;
            m1 += s1;
        } else {
            *budget -= 1;
            let mid = 0.5 * (lo + hi);
            stack.push((mid, hi));
            stack.push((lo, mid));
        }
    }
    (m0, m1)
}

impl AggregatedSet<'_> {
    /// Adaptive quadrature of the aggregated set between the active terms' kinks.
    ///
    /// `(integral of mu, integral of x mu)` over `[lo, hi]`; `kinks` and `stack` are work
    /// space (their capacities bound the work), `samples` the number of pieces the range is
    /// first cut into.
    pub fn quadrature(
        &self,
        (lo, hi): (f64, f64),
        kinks: &mut Vec<f64>,
        stack: &mut Vec<(f64, f64)>,
        samples: usize,
    ) -> (f64, f64) {
        kinks.clear();
        kinks.push(lo);
        kinks.push(hi);
        for (k, mf) in self.terms.iter().enumerate() {
            if !self.is_active(k) {
                continue;
            }
            // At most four per term: the search for changes of formula below finds the rest.
            let mut taken = 0;
            mf.each_kink(&mut |p| {
                if taken < 4 && p > lo && p < hi && kinks.len() < kinks.capacity() {
                    kinks.push(p);
                }
                taken += 1;
            });
        }
        // Sample the set between the kinks too, and wherever the set changes its formula between
        // two samples (another term on top, a term entering or leaving its clipped plateau),
        // locate the change by bisection: quadrature must not straddle a kink it cannot see.
        for i in 1..samples {
            if kinks.len() < kinks.capacity() {
                kinks.push(lo + (hi - lo) * i as f64 / samples as f64);
            }
        }
        kinks.sort_unstable_by(f64::total_cmp);
        let n_samples = kinks.len();
        for i in 1..n_samples {
            let (a, b) = (kinks[i - 1], kinks[i]);
            let sb = self.state(b);
            let (mut from, mut s_from) = (a, self.state(a));
            // Locate the changes of formula in (from, b] one after the other.
            let mut guard = 16;
            while s_from != sb && b > from && guard > 0 && kinks.len() < kinks.capacity() {
                guard -= 1;
                let (mut l, mut r) = (from, b);
                for _ in 0..64 {
                    let m = 0.5 * (l + r);
                    if m <= l || m >= r {
                        break;
                    }
                    if self.state(m) == s_from {
                        l = m;
                    } else {
                        r = m;
                    }
                }
                kinks.push(0.5 * (l + r));
                from = r;
                s_from = self.state(r);
            }
        }
        kinks.sort_unstable_by(f64::total_cmp);
        let mut f = |x: f64| self.value(x);
        let (mut m0, mut m1) = (0.0, 0.0);
        let mut budget = 20_000;
        // The set is at most its largest activation (at most 1 for Constant terms above 1):
        // the tolerance is relative to that, so tiny activations integrate as precisely.
        let scale = self.largest_activation();
        let peak = self.terms.iter().map(|t| t.degree_bound()).fold(1.0, fmax);
        let scale = fmax(scale * peak, f64::MIN_POSITIVE);
        for w in kinks.windows(2) {
            if w[1] > w[0] {
                let tol = 1e-15 * scale * (w[1] - w[0]);
                let (a, b) = moments(&mut f, w[0], w[1], tol, &mut budget, stack);
                m0 += a;
                m1 += b;
            }
        }
        (m0, m1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_a_kinked_function() {
        // |x| on [-1, 2]: m0 = 0.5 + 2 = 2.5, m1 = -1/3 + 8/3 = 7/3.
        let mut f = |x: f64| x.abs();
        let mut budget = 1000;
        let mut stack = alloc::vec::Vec::with_capacity(64);
        let (m0, m1) = moments(&mut f, -1.0, 2.0, 1e-13, &mut budget, &mut stack);
        assert!((m0 - 2.5).abs() < 1e-12, "{m0}");
        assert!((m1 - 7.0 / 3.0).abs() < 1e-12, "{m1}");
    }
}
