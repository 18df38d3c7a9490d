//! Membership functions: the closed family of shapes a linguistic term can take.
//!
//! Gaussian comes first (the seed paper's choice); the rest are the shapes MATLAB's Fuzzy Logic
//! Toolbox, Octave's fuzzy-logic-toolkit and fuzzylite share. Parameters are named, validated by
//! [`MembershipFunction::validate`], and written in YAML as `{ type: gaussian, mean: 0, sigma: 1 }`.

use crate::aggregate::segment::{Elementary, Segment, Segments};
use crate::math::{cos, exp, powf};
use alloc::format;
use alloc::string::String;
use alloc::vec::Vec;
use serde::{Deserialize, Serialize};

/// A membership function `mu(x)` with values in `[0, 1]` (a `constant` may be any finite value).
///
/// ```
/// use fuzzy_core::MembershipFunction;
/// let z = MembershipFunction::Gaussian { mean: 0.0, sigma: 1.0 };
/// assert_eq!(z.degree(0.0), 1.0);
/// assert!((z.degree(1.0) - (-0.5f64).exp()).abs() < 1e-15);
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum MembershipFunction {
    /// `exp(-(x - mean)^2 / (2 sigma^2))` (MATLAB `gaussmf [sigma mean]`). `sigma > 0`.
    Gaussian {
        /// Centre.
        mean: f64,
        /// Standard deviation, `> 0`.
        sigma: f64,
    },
    /// Two-sided Gaussian (MATLAB `gauss2mf [sigma1 mean1 sigma2 mean2]`): the left flank of the
    /// first Gaussian below `mean1`, the right flank of the second above `mean2`, 1 between.
    Gaussian2 {
        /// Centre of the left flank.
        mean1: f64,
        /// Width of the left flank, `> 0`.
        sigma1: f64,
        /// Centre of the right flank.
        mean2: f64,
        /// Width of the right flank, `> 0`.
        sigma2: f64,
    },
    /// Triangle with feet `a`, `c` and peak `b`, `a <= b <= c` (MATLAB `trimf`).
    Triangle {
        /// Left foot.
        a: f64,
        /// Peak.
        b: f64,
        /// Right foot.
        c: f64,
    },
    /// Trapezoid with feet `a`, `d` and shoulders `b`, `c`, `a <= b <= c <= d` (MATLAB `trapmf`).
    Trapezoid {
        /// Left foot.
        a: f64,
        /// Left shoulder.
        b: f64,
        /// Right shoulder.
        c: f64,
        /// Right foot.
        d: f64,
    },
    /// Generalised bell `1 / (1 + |(x - center)/width|^(2 slope))` (MATLAB `gbellmf [a b c]`).
    Bell {
        /// Half width `a`, `> 0`.
        width: f64,
        /// Slope exponent `b`, `> 0`.
        slope: f64,
        /// Centre `c`.
        center: f64,
    },
    /// Sigmoid `1 / (1 + exp(-slope (x - center)))` (MATLAB `sigmf [a c]`).
    Sigmoid {
        /// Slope `a` (negative opens to the left).
        slope: f64,
        /// Inflection point `c`.
        center: f64,
    },
    /// `|sig1(x) - sig2(x)|` (MATLAB `dsigmf [a1 c1 a2 c2]`, fuzzylite `SigmoidDifference`).
    DiffSigmoid {
        /// Slope of the first sigmoid.
        slope1: f64,
        /// Centre of the first sigmoid.
        center1: f64,
        /// Slope of the second sigmoid.
        slope2: f64,
        /// Centre of the second sigmoid.
        center2: f64,
    },
    /// `sig1(x) * sig2(x)` (MATLAB `psigmf [a1 c1 a2 c2]`, fuzzylite `SigmoidProduct`).
    ProdSigmoid {
        /// Slope of the first sigmoid.
        slope1: f64,
        /// Centre of the first sigmoid.
        center1: f64,
        /// Slope of the second sigmoid.
        slope2: f64,
        /// Centre of the second sigmoid.
        center2: f64,
    },
    /// S-shaped spline from 0 at `start` to 1 at `end`, `start <= end` (MATLAB `smf`).
    SShape {
        /// Foot.
        start: f64,
        /// Shoulder.
        end: f64,
    },
    /// Z-shaped spline from 1 at `start` to 0 at `end`, `start <= end` (MATLAB `zmf`).
    ZShape {
        /// Shoulder.
        start: f64,
        /// Foot.
        end: f64,
    },
    /// Pi shape: S rising over `[a, b]`, Z falling over `[c, d]`, `a <= b <= c <= d` (`pimf`).
    PiShape {
        /// Left foot.
        a: f64,
        /// Left shoulder.
        b: f64,
        /// Right shoulder.
        c: f64,
        /// Right foot.
        d: f64,
    },
    /// 1 on `[start, end]`, 0 elsewhere, `start <= end`.
    Rectangle {
        /// Left edge.
        start: f64,
        /// Right edge.
        end: f64,
    },
    /// The same value everywhere (also a Takagi-Sugeno consequent).
    Constant {
        /// The value.
        value: f64,
    },
    /// fuzzylite `Ramp`: 0 up to `start`, 1 from `end` on, linear between; it falls when
    /// `end < start`. `start != end`.
    Ramp {
        /// Where the ramp leaves 0.
        start: f64,
        /// Where it reaches 1.
        end: f64,
    },
    /// fuzzylite `Concave`: rises (`inflection <= end`) as `(end - inflection) / (2 end -
    /// inflection - x)` to 1 at `end` and stays 1; mirrored when `inflection > end`.
    Concave {
        /// Where the degree is 0.5.
        inflection: f64,
        /// Where it reaches 1.
        end: f64,
    },
    /// fuzzylite `Cosine`: `(1 + cos(2 pi (x - center) / width)) / 2` on `center +- width/2`, 0
    /// outside. `width > 0`.
    Cosine {
        /// Peak.
        center: f64,
        /// Support width, `> 0`.
        width: f64,
    },
    /// fuzzylite `Spike`: `exp(-|10 (x - center) / width|)`. `width > 0`.
    Spike {
        /// Peak.
        center: f64,
        /// Width, `> 0`.
        width: f64,
    },
    /// fuzzylite `Discrete`: straight lines through the points `[x, y]` (x not decreasing), the
    /// first point's `y` to the left of it and the last one's to the right.
    Discrete {
        /// The points `[x, y]`.
        points: Vec<[f64; 2]>,
    },
    /// A Takagi-Sugeno consequent `c_1 v_1 + ... + c_n v_n (+ c_0)` over the engine's inputs
    /// `v_i` in order, with an optional constant last (fuzzylite `Linear`, MATLAB `linear`).
    /// Only in the outputs of a weighted defuzzifier.
    Linear {
        /// One coefficient per input, then optionally the constant.
        coefficients: Vec<f64>,
    },
    /// A Takagi-Sugeno consequent given as a formula of the variables' values (fuzzylite
    /// `Function`), e.g. `sin(inputX) / inputX`: `+ - * / % ^`, comparisons, `pi`, `e`, and the C
    /// maths functions. `x` is the rule's activation (even if a variable is called `x`). Only in the outputs of a weighted
    /// defuzzifier.
    Function {
        /// The formula.
        expression: String,
    },
    /// Another shape times `height` (fuzzylite's term height, its optional last parameter):
    /// `{ type: scaled, height: 0.5, function: { type: triangle, a: 0, b: 1, c: 2 } }`.
    Scaled {
        /// The factor, finite and `>= 0`.
        height: f64,
        /// The shape scaled (not a Takagi-Sugeno consequent, not itself scaled).
        function: alloc::boxed::Box<MembershipFunction>,
    },
}

/// Linear interpolation through sorted points, flat beyond the ends (fuzzylite `Discrete`).
fn discrete(points: &[[f64; 2]], x: f64) -> f64 {
    let (Some(first), Some(last)) = (points.first(), points.last()) else {
        return f64::NAN;
    };
    if x.is_nan() {
        return x;
    }
    if x <= first[0] {
        return first[1];
    }
    if x >= last[0] {
        return last[1];
    }
    // The first point with x_i >= x: it exists and is not the first one.
    let i = points.partition_point(|p| p[0] < x);
    let ([x0, y0], [x1, y1]) = (points[i - 1], points[i]);
    if x == x1 {
        // On a point: its own degree (the first of equal abscissas, as fuzzylite).
        return y1;
    }
    y0 + (y1 - y0) * (x - x0) / (x1 - x0)
}

#[inline]
fn sigmoid(slope: f64, center: f64, x: f64) -> f64 {
    1.0 / (1.0 + exp(-slope * (x - center)))
}

#[inline]
fn s_shape(start: f64, end: f64, x: f64) -> f64 {
    if x <= start {
        0.0
    } else if x >= end {
        1.0
    } else if x <= 0.5 * (start + end) {
        let t = (x - start) / (end - start);
        2.0 * t * t
    } else {
        let t = (x - end) / (end - start);
        1.0 - 2.0 * t * t
    }
}

impl MembershipFunction {
    /// The degree of membership of `x`. Defined for every finite `x`; NaN gives NaN.
    #[inline]
    pub fn degree(&self, x: f64) -> f64 {
        match *self {
            Self::Ramp { start, end } => {
                if start < end {
                    if x <= start {
                        0.0
                    } else if x >= end {
                        1.0
                    } else {
                        (x - start) / (end - start)
                    }
                } else if start > end {
                    if x >= start {
                        0.0
                    } else if x <= end {
                        1.0
                    } else {
                        (start - x) / (start - end)
                    }
                } else {
                    0.0
                }
            }
            Self::Concave { inflection, end } => {
                if inflection <= end {
                    if x < end {
                        (end - inflection) / (2.0 * end - inflection - x)
                    } else {
                        1.0
                    }
                } else if x > end {
                    (inflection - end) / (inflection - 2.0 * end + x)
                } else {
                    1.0
                }
            }
            Self::Cosine { center, width } => {
                if x < center - 0.5 * width || x > center + 0.5 * width {
                    0.0
                } else {
                    0.5 * (1.0 + cos(2.0 / width * core::f64::consts::PI * (x - center)))
                }
            }
            Self::Spike { center, width } => exp(-(10.0 / width * (x - center)).abs()),
            Self::Discrete { ref points } => discrete(points, x),
            Self::Linear { .. } | Self::Function { .. } => f64::NAN,
            Self::Scaled {
                height,
                ref function,
            } => height * function.degree(x),
            Self::Gaussian { mean, sigma } => {
                let t = (x - mean) / sigma;
                exp(-0.5 * t * t)
            }
            Self::Gaussian2 {
                mean1,
                sigma1,
                mean2,
                sigma2,
            } => {
                let mut y = 1.0;
                if x < mean1 {
                    let t = (x - mean1) / sigma1;
                    y *= exp(-0.5 * t * t);
                }
                if x > mean2 {
                    let t = (x - mean2) / sigma2;
                    y *= exp(-0.5 * t * t);
                }
                y
            }
            Self::Triangle { a, b, c } => {
                if x < a || x > c {
                    0.0
                } else if x == b {
                    1.0
                } else if x < b {
                    (x - a) / (b - a)
                } else {
                    (c - x) / (c - b)
                }
            }
            Self::Trapezoid { a, b, c, d } => {
                if x < a || x > d {
                    0.0
                } else if x < b {
                    (x - a) / (b - a)
                } else if x <= c {
                    1.0
                } else {
                    (d - x) / (d - c)
                }
            }
            Self::Bell {
                width,
                slope,
                center,
            } => 1.0 / (1.0 + powf(((x - center) / width).abs(), 2.0 * slope)),
            Self::Sigmoid { slope, center } => sigmoid(slope, center, x),
            Self::DiffSigmoid {
                slope1,
                center1,
                slope2,
                center2,
            } => (sigmoid(slope1, center1, x) - sigmoid(slope2, center2, x)).abs(),
            Self::ProdSigmoid {
                slope1,
                center1,
                slope2,
                center2,
            } => sigmoid(slope1, center1, x) * sigmoid(slope2, center2, x),
            Self::SShape { start, end } => s_shape(start, end, x),
            Self::ZShape { start, end } => 1.0 - s_shape(start, end, x),
            Self::PiShape { a, b, c, d } => s_shape(a, b, x) * (1.0 - s_shape(c, d, x)),
            Self::Rectangle { start, end } => {
                if x >= start && x <= end {
                    1.0
                } else {
                    0.0
                }
            }
            Self::Constant { value } => value,
        }
    }

    /// The shape named `kind` (its YAML `type`) from its parameters in the order its fields are
    /// declared, e.g. `("gaussian", [mean, sigma])`; `None` for an unknown name or a shape that
    /// is not a fixed list of numbers (discrete, linear, function, scaled). The file formats map
    /// their own names and parameter orders onto this one form.
    pub fn from_params(kind: &str, p: &[f64]) -> Option<MembershipFunction> {
        // One row per shape: its name, its parameters (the slice pattern fixes how many).
        Some(match (kind, p) {
            ("constant", &[value]) => Self::Constant { value },
            ("gaussian", &[mean, sigma]) => Self::Gaussian { mean, sigma },
            ("sigmoid", &[slope, center]) => Self::Sigmoid { slope, center },
            ("s_shape", &[start, end]) => Self::SShape { start, end },
            ("z_shape", &[start, end]) => Self::ZShape { start, end },
            ("rectangle", &[start, end]) => Self::Rectangle { start, end },
            ("ramp", &[start, end]) => Self::Ramp { start, end },
            ("concave", &[inflection, end]) => Self::Concave { inflection, end },
            ("cosine", &[center, width]) => Self::Cosine { center, width },
            ("spike", &[center, width]) => Self::Spike { center, width },
            ("triangle", &[a, b, c]) => Self::Triangle { a, b, c },
            ("bell", &[width, slope, center]) => Self::Bell {
                width,
                slope,
                center,
            },
            ("gaussian2", &[mean1, sigma1, mean2, sigma2]) => Self::Gaussian2 {
                mean1,
                sigma1,
                mean2,
                sigma2,
            },
            ("trapezoid", &[a, b, c, d]) => Self::Trapezoid { a, b, c, d },
            ("diff_sigmoid", &[slope1, center1, slope2, center2]) => Self::DiffSigmoid {
                slope1,
                center1,
                slope2,
                center2,
            },
            ("prod_sigmoid", &[slope1, center1, slope2, center2]) => Self::ProdSigmoid {
                slope1,
                center1,
                slope2,
                center2,
            },
            ("pi_shape", &[a, b, c, d]) => Self::PiShape { a, b, c, d },
            _ => return None,
        })
    }

    /// The inverse of [`MembershipFunction::from_params`]: the parameters in field order, or
    /// `None` for the shapes that are not a fixed list of numbers.
    pub fn params(&self) -> Option<Vec<f64>> {
        Some(match *self {
            Self::Constant { value } => alloc::vec![value],
            Self::Gaussian { mean, sigma } => alloc::vec![mean, sigma],
            Self::Sigmoid { slope, center } => alloc::vec![slope, center],
            Self::SShape { start, end }
            | Self::ZShape { start, end }
            | Self::Rectangle { start, end }
            | Self::Ramp { start, end } => alloc::vec![start, end],
            Self::Concave { inflection, end } => alloc::vec![inflection, end],
            Self::Cosine { center, width } | Self::Spike { center, width } => {
                alloc::vec![center, width]
            }
            Self::Triangle { a, b, c } => alloc::vec![a, b, c],
            Self::Bell {
                width,
                slope,
                center,
            } => alloc::vec![width, slope, center],
            Self::Gaussian2 {
                mean1,
                sigma1,
                mean2,
                sigma2,
            } => alloc::vec![mean1, sigma1, mean2, sigma2],
            Self::Trapezoid { a, b, c, d } | Self::PiShape { a, b, c, d } => {
                alloc::vec![a, b, c, d]
            }
            Self::DiffSigmoid {
                slope1,
                center1,
                slope2,
                center2,
            }
            | Self::ProdSigmoid {
                slope1,
                center1,
                slope2,
                center2,
            } => alloc::vec![slope1, center1, slope2, center2],
            Self::Discrete { .. }
            | Self::Linear { .. }
            | Self::Function { .. }
            | Self::Scaled { .. } => return None,
        })
    }

    /// `(mean, sigma)` of a Gaussian term, for the engine's Gaussian fast paths.
    pub(crate) fn as_gaussian(&self) -> Option<(f64, f64)> {
        match *self {
            Self::Gaussian { mean, sigma } => Some((mean, sigma)),
            _ => None,
        }
    }

    /// Whether this is a Takagi-Sugeno consequent (linear or formula), which has no membership
    /// degree of its own.
    pub fn is_consequent(&self) -> bool {
        matches!(self, Self::Linear { .. } | Self::Function { .. })
    }

    /// An upper bound of the degree over all `x` (1, or the value of a constant).
    pub fn degree_bound(&self) -> f64 {
        match *self {
            Self::Constant { value } => value.abs().max(1.0),
            Self::Discrete { ref points } => points.iter().fold(1.0, |m, p| p[1].abs().max(m)),
            Self::Scaled {
                height,
                ref function,
            } => height * function.degree_bound(),
            _ => 1.0,
        }
    }

    /// The MATLAB/Octave name of the shape (`gaussmf`, `trimf`, ...), used in messages.
    pub fn kind(&self) -> &'static str {
        match self {
            Self::Gaussian { .. } => "gaussian",
            Self::Gaussian2 { .. } => "gaussian2",
            Self::Triangle { .. } => "triangle",
            Self::Trapezoid { .. } => "trapezoid",
            Self::Bell { .. } => "bell",
            Self::Sigmoid { .. } => "sigmoid",
            Self::DiffSigmoid { .. } => "diff_sigmoid",
            Self::ProdSigmoid { .. } => "prod_sigmoid",
            Self::SShape { .. } => "s_shape",
            Self::ZShape { .. } => "z_shape",
            Self::PiShape { .. } => "pi_shape",
            Self::Rectangle { .. } => "rectangle",
            Self::Constant { .. } => "constant",
            Self::Ramp { .. } => "ramp",
            Self::Concave { .. } => "concave",
            Self::Cosine { .. } => "cosine",
            Self::Spike { .. } => "spike",
            Self::Discrete { .. } => "discrete",
            Self::Linear { .. } => "linear",
            Self::Function { .. } => "function",
            Self::Scaled { .. } => "scaled",
        }
    }

    /// Checks the parameters: all finite, widths positive, breakpoints in order.
    /// The message says which parameter and why.
    pub fn validate(&self) -> Result<(), String> {
        fn finite(name: &str, v: f64) -> Result<(), String> {
            if v.is_finite() {
                Ok(())
            } else {
                Err(format!("{name} must be finite, got {v}"))
            }
        }
        fn positive(name: &str, v: f64) -> Result<(), String> {
            finite(name, v)?;
            if v > 0.0 {
                Ok(())
            } else {
                Err(format!("{name} must be > 0, got {v}"))
            }
        }
        fn ordered(names: &[&str], vals: &[f64]) -> Result<(), String> {
            for (n, v) in names.iter().zip(vals) {
                finite(n, *v)?;
            }
            for i in 1..vals.len() {
                if vals[i - 1] > vals[i] {
                    return Err(format!(
                        "parameters must satisfy {}, but {} = {} > {} = {}",
                        names.join(" <= "),
                        names[i - 1],
                        vals[i - 1],
                        names[i],
                        vals[i]
                    ));
                }
            }
            Ok(())
        }
        match *self {
            Self::Gaussian { mean, sigma } => {
                finite("mean", mean)?;
                positive("sigma", sigma)
            }
            Self::Gaussian2 {
                mean1,
                sigma1,
                mean2,
                sigma2,
            } => {
                finite("mean1", mean1)?;
                finite("mean2", mean2)?;
                positive("sigma1", sigma1)?;
                positive("sigma2", sigma2)
            }
            Self::Triangle { a, b, c } => {
                ordered(&["a", "b", "c"], &[a, b, c])?;
                if a == c {
                    Err(format!("triangle has zero width (a = c = {a})"))
                } else {
                    Ok(())
                }
            }
            Self::Trapezoid { a, b, c, d } => ordered(&["a", "b", "c", "d"], &[a, b, c, d]),
            Self::Bell {
                width,
                slope,
                center,
            } => {
                positive("width", width)?;
                positive("slope", slope)?;
                finite("center", center)
            }
            Self::Sigmoid { slope, center } => {
                finite("slope", slope)?;
                finite("center", center)
            }
            Self::DiffSigmoid {
                slope1,
                center1,
                slope2,
                center2,
            }
            | Self::ProdSigmoid {
                slope1,
                center1,
                slope2,
                center2,
            } => {
                finite("slope1", slope1)?;
                finite("center1", center1)?;
                finite("slope2", slope2)?;
                finite("center2", center2)
            }
            Self::SShape { start, end } | Self::ZShape { start, end } => {
                ordered(&["start", "end"], &[start, end])?;
                if start == end {
                    Err(format!("zero width (start = end = {start})"))
                } else {
                    Ok(())
                }
            }
            Self::PiShape { a, b, c, d } => {
                ordered(&["a", "b", "c", "d"], &[a, b, c, d])?;
                if a == b || c == d {
                    Err("pi_shape needs a < b and c < d".into())
                } else {
                    Ok(())
                }
            }
            Self::Rectangle { start, end } => ordered(&["start", "end"], &[start, end]),
            Self::Constant { value } => finite("value", value),
            Self::Ramp { start, end } => {
                finite("start", start)?;
                finite("end", end)?;
                if start == end {
                    Err(format!("zero width (start = end = {start})"))
                } else {
                    Ok(())
                }
            }
            Self::Concave { inflection, end } => {
                finite("inflection", inflection)?;
                finite("end", end)?;
                if inflection == end {
                    Err(format!("inflection = end = {end} leaves no shape"))
                } else {
                    Ok(())
                }
            }
            Self::Cosine { center, width } | Self::Spike { center, width } => {
                finite("center", center)?;
                positive("width", width)
            }
            Self::Discrete { ref points } => {
                if points.is_empty() {
                    return Err("needs at least one point".into());
                }
                for (i, p) in points.iter().enumerate() {
                    finite(&format!("points[{i}].x"), p[0])?;
                    finite(&format!("points[{i}].y"), p[1])?;
                    if i > 0 && points[i - 1][0] > p[0] {
                        return Err(format!(
                            "points must be sorted by x, but points[{}].x = {} > points[{i}].x = {}",
                            i - 1,
                            points[i - 1][0],
                            p[0]
                        ));
                    }
                }
                Ok(())
            }
            Self::Linear { ref coefficients } => {
                for (i, c) in coefficients.iter().enumerate() {
                    finite(&format!("coefficients[{i}]"), *c)?;
                }
                Ok(())
            }
            Self::Scaled {
                height,
                ref function,
            } => {
                finite("height", height)?;
                if height < 0.0 {
                    return Err(format!("height must be >= 0, got {height}"));
                }
                if function.is_consequent() || matches!(**function, Self::Scaled { .. }) {
                    return Err(format!("a `{}` term cannot be scaled", function.kind()));
                }
                function
                    .validate()
                    .map_err(|m| format!("{} {m}", function.kind()))
            }
            Self::Function { ref expression } => crate::expression::Expression::parse(expression)
                .map(|_| ())
                .map_err(|(at, m)| format!("expression `{expression}`, column {}: {m}", at + 1)),
        }
    }

    /// The points where the shape changes its formula (kinks and plateau edges), for
    /// quadrature that must not straddle them. At most four.
    pub(crate) fn kinks(&self, out: &mut [f64; 4]) -> usize {
        let pts: &[f64] = match self {
            Self::Gaussian2 { mean1, mean2, .. } => &[*mean1, *mean2],
            Self::Triangle { a, b, c } => &[*a, *b, *c],
            Self::Trapezoid { a, b, c, d } | Self::PiShape { a, b, c, d } => &[*a, *b, *c, *d],
            Self::SShape { start, end } | Self::ZShape { start, end } => {
                out[0] = *start;
                out[1] = 0.5 * (start + end);
                out[2] = *end;
                return 3;
            }
            Self::Rectangle { start, end } => &[*start, *end],
            Self::Bell { center, .. } | Self::Spike { center, .. } => &[*center],
            Self::Ramp { start, end } => &[*start, *end],
            Self::Concave { end, .. } => &[*end],
            Self::Cosine { center, width } => {
                out[0] = center - 0.5 * width;
                out[1] = *center;
                out[2] = center + 0.5 * width;
                return 3;
            }
            Self::Scaled { function, .. } => return function.kinks(out),
            Self::Discrete { points } => {
                let n = points.len().min(4);
                for (o, p) in out.iter_mut().zip(points) {
                    *o = p[0];
                }
                return n;
            }
            Self::DiffSigmoid { .. } => {
                // |s1 - s2| has a kink where the two sigmoids cross; no closed form in general.
                return 0;
            }
            _ => &[],
        };
        out[..pts.len()].copy_from_slice(pts);
        pts.len()
    }

    /// Splits the shape into elementary segments (constant, Gaussian, linear) covering the real
    /// line, or `None` when it has no such form (bells, sigmoids, splines). The exact centroid
    /// and the constant-time grid sums work on these.
    pub(crate) fn segments(&self, out: &mut Segments) -> bool {
        out.clear();
        const INF: f64 = f64::INFINITY;
        let ninf = f64::NEG_INFINITY;
        // A line through (x0, y0) and (x1, y1), anchored at its foot (the end where it is 0).
        let lin = |x0: f64, y0: f64, x1: f64, y1: f64| {
            let slope = (y1 - y0) / (x1 - x0);
            if y0 <= y1 {
                Elementary::Linear { slope, x0, y0 }
            } else {
                Elementary::Linear {
                    slope,
                    x0: x1,
                    y0: y1,
                }
            }
        };
        match *self {
            Self::Gaussian { mean, sigma } => {
                out.push(Segment {
                    lo: ninf,
                    hi: INF,
                    shape: Elementary::Gauss {
                        mean,
                        sigma,
                        scale: 1.0,
                    },
                });
            }
            Self::Gaussian2 {
                mean1,
                sigma1,
                mean2,
                sigma2,
            } => {
                if mean1 <= mean2 {
                    out.push(Segment {
                        lo: ninf,
                        hi: mean1,
                        shape: Elementary::Gauss {
                            mean: mean1,
                            sigma: sigma1,
                            scale: 1.0,
                        },
                    });
                    out.push(Segment {
                        lo: mean1,
                        hi: mean2,
                        shape: Elementary::Const(1.0),
                    });
                    out.push(Segment {
                        lo: mean2,
                        hi: INF,
                        shape: Elementary::Gauss {
                            mean: mean2,
                            sigma: sigma2,
                            scale: 1.0,
                        },
                    });
                } else {
                    // Between mean2 and mean1 both flanks multiply: a Gaussian again.
                    let (v1, v2) = (sigma1 * sigma1, sigma2 * sigma2);
                    let v = v1 * v2 / (v1 + v2);
                    let mean = v * (mean1 / v1 + mean2 / v2);
                    let d = mean1 - mean2;
                    let scale = exp(-0.5 * d * d / (v1 + v2));
                    out.push(Segment {
                        lo: ninf,
                        hi: mean2,
                        shape: Elementary::Gauss {
                            mean: mean1,
                            sigma: sigma1,
                            scale: 1.0,
                        },
                    });
                    out.push(Segment {
                        lo: mean2,
                        hi: mean1,
                        shape: Elementary::Gauss {
                            mean,
                            sigma: crate::math::sqrt(v),
                            scale,
                        },
                    });
                    out.push(Segment {
                        lo: mean1,
                        hi: INF,
                        shape: Elementary::Gauss {
                            mean: mean2,
                            sigma: sigma2,
                            scale: 1.0,
                        },
                    });
                }
            }
            Self::Triangle { a, b, c } => {
                out.push(Segment {
                    lo: ninf,
                    hi: a,
                    shape: Elementary::Const(0.0),
                });
                if a < b {
                    out.push(Segment {
                        lo: a,
                        hi: b,
                        shape: lin(a, 0.0, b, 1.0),
                    });
                }
                if b < c {
                    out.push(Segment {
                        lo: b,
                        hi: c,
                        shape: lin(b, 1.0, c, 0.0),
                    });
                }
                out.push(Segment {
                    lo: c,
                    hi: INF,
                    shape: Elementary::Const(0.0),
                });
            }
            Self::Trapezoid { a, b, c, d } => {
                out.push(Segment {
                    lo: ninf,
                    hi: a,
                    shape: Elementary::Const(0.0),
                });
                if a < b {
                    out.push(Segment {
                        lo: a,
                        hi: b,
                        shape: lin(a, 0.0, b, 1.0),
                    });
                }
                out.push(Segment {
                    lo: b,
                    hi: c,
                    shape: Elementary::Const(1.0),
                });
                if c < d {
                    out.push(Segment {
                        lo: c,
                        hi: d,
                        shape: lin(c, 1.0, d, 0.0),
                    });
                }
                out.push(Segment {
                    lo: d,
                    hi: INF,
                    shape: Elementary::Const(0.0),
                });
            }
            Self::Rectangle { start, end } => {
                out.push(Segment {
                    lo: ninf,
                    hi: start,
                    shape: Elementary::Const(0.0),
                });
                out.push(Segment {
                    lo: start,
                    hi: end,
                    shape: Elementary::Const(1.0),
                });
                out.push(Segment {
                    lo: end,
                    hi: INF,
                    shape: Elementary::Const(0.0),
                });
            }
            Self::Constant { value } => {
                out.push(Segment {
                    lo: ninf,
                    hi: INF,
                    shape: Elementary::Const(value),
                });
            }
            Self::Ramp { start, end } => {
                let (a, b) = if start < end {
                    (start, end)
                } else {
                    (end, start)
                };
                let (ya, yb) = if start < end { (0.0, 1.0) } else { (1.0, 0.0) };
                out.push(Segment {
                    lo: ninf,
                    hi: a,
                    shape: Elementary::Const(ya),
                });
                out.push(Segment {
                    lo: a,
                    hi: b,
                    shape: lin(a, ya, b, yb),
                });
                out.push(Segment {
                    lo: b,
                    hi: INF,
                    shape: Elementary::Const(yb),
                });
            }
            Self::Discrete { ref points } => {
                let (Some(first), Some(last)) = (points.first(), points.last()) else {
                    return false;
                };
                out.push(Segment {
                    lo: ninf,
                    hi: first[0],
                    shape: Elementary::Const(first[1]),
                });
                for w in points.windows(2) {
                    let ([x0, y0], [x1, y1]) = (w[0], w[1]);
                    if x1 > x0 {
                        out.push(Segment {
                            lo: x0,
                            hi: x1,
                            shape: if y0 == y1 {
                                Elementary::Const(y0)
                            } else {
                                lin(x0, y0, x1, y1)
                            },
                        });
                    }
                }
                out.push(Segment {
                    lo: last[0],
                    hi: INF,
                    shape: Elementary::Const(last[1]),
                });
                if out.overflowed() {
                    return false;
                }
            }
            Self::Scaled {
                height,
                ref function,
            } => {
                if !function.segments(out) {
                    return false;
                }
                out.scale(height);
                return true;
            }
            _ => return false,
        }
        out.drop_empty();
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every fixed shape goes to its parameters and back, and names itself by its YAML type.
    #[test]
    fn params_round_trip() {
        for kind in [
            "constant",
            "gaussian",
            "sigmoid",
            "s_shape",
            "z_shape",
            "rectangle",
            "ramp",
            "concave",
            "cosine",
            "spike",
            "triangle",
            "bell",
            "gaussian2",
            "trapezoid",
            "diff_sigmoid",
            "prod_sigmoid",
            "pi_shape",
        ] {
            let n = (1..=4)
                .find(|&n| MembershipFunction::from_params(kind, &[0.5; 4][..n]).is_some())
                .unwrap();
            let p: Vec<f64> = (0..n).map(|i| 1.0 + i as f64).collect();
            let f = MembershipFunction::from_params(kind, &p).unwrap();
            assert_eq!(f.kind(), kind);
            assert_eq!(f.params().unwrap(), p, "{kind}");
        }
        assert!(MembershipFunction::from_params("triangle", &[1.0, 2.0]).is_none());
        assert!(MembershipFunction::from_params("blob", &[1.0]).is_none());
    }
}
