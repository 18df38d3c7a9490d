//! fuzzylite 7's comparisons (`Op::isLt`, `isLE`, `isEq`, `isGE`, `isGt`): two numbers closer
//! than its `macheps` (1e-6) are equal, so that a point that close to a breakpoint is on it.
//! Each shape's `Shape::fuzzylite_degree` uses them as fuzzylite's `src/term/*.cpp` do.

/// fuzzylite's comparisons to within `.0`.
#[derive(Clone, Copy)]
pub(crate) struct Within(pub f64);

impl Within {
    pub(crate) fn eq(self, a: f64, b: f64) -> bool {
        a == b || (a - b).abs() < self.0
    }
    pub(crate) fn lt(self, a: f64, b: f64) -> bool {
        !self.eq(a, b) && a < b
    }
    pub(crate) fn gt(self, a: f64, b: f64) -> bool {
        !self.eq(a, b) && a > b
    }
    pub(crate) fn le(self, a: f64, b: f64) -> bool {
        self.eq(a, b) || a < b
    }
    pub(crate) fn ge(self, a: f64, b: f64) -> bool {
        self.eq(a, b) || a > b
    }
}

/// fuzzylite's S-shape from `s` to `e` at `x`.
pub(crate) fn fuzzylite_s_shape(w: Within, x: f64, s: f64, e: f64) -> f64 {
    if w.le(x, s) {
        0.0
    } else if w.le(x, 0.5 * (s + e)) {
        let t = (x - s) / (e - s);
        2.0 * t * t
    } else if w.lt(x, e) {
        let t = (x - e) / (e - s);
        1.0 - 2.0 * t * t
    } else {
        1.0
    }
}

/// fuzzylite's Z-shape from `s` to `e` at `x`.
pub(crate) fn fuzzylite_z_shape(w: Within, x: f64, s: f64, e: f64) -> f64 {
    if w.le(x, s) {
        1.0
    } else if w.le(x, 0.5 * (s + e)) {
        let t = (x - s) / (e - s);
        1.0 - 2.0 * t * t
    } else if w.lt(x, e) {
        let t = (x - e) / (e - s);
        2.0 * t * t
    } else {
        0.0
    }
}
