//! The error type of every fallible operation in this crate, and its messages.

use core::fmt;

/// A coordinate axis, used to say which coordinate of a point was rejected.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// The `x` coordinate.
    X,
    /// The `y` coordinate.
    Y,
}

impl Axis {
    /// The lowercase name of the axis, `"x"` or `"y"`.
    pub const fn name(self) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Y => "y",
        }
    }
}

impl fmt::Display for Axis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Whether an error is about the *type* of an input (a JavaScript `TypeError`: malformed data,
/// not-a-number coordinates) or about its *range* (a JavaScript `RangeError`: too few points,
/// a parameter or index outside its domain).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    /// The input is malformed: odd-length flat arrays, non-finite or oversized coordinates.
    Type,
    /// The input is well formed but outside the accepted range.
    Range,
}

/// Everything that can go wrong when building or querying a curve.
///
/// The [`Display`](fmt::Display) messages are meant for the end user of the JavaScript package:
/// they name the argument (and the index) that was rejected.
#[derive(Clone, Debug, PartialEq)]
pub enum CurveError {
    /// Fewer control points than the operation needs (4 for an open curve, 3 for a closed one,
    /// 2 for a Bézier control polygon).
    TooFewPoints {
        /// How many points were given.
        count: usize,
        /// How many are needed at least.
        minimum: usize,
    },
    /// A flat coordinate array `[x0, y0, x1, y1, …]` of odd length.
    OddCoordinateCount {
        /// The length of the array.
        len: usize,
    },
    /// A coordinate is NaN or infinite.
    NonFiniteCoordinate {
        /// The index of the point (not of the flat coordinate).
        index: usize,
        /// Which coordinate.
        axis: Axis,
    },
    /// A coordinate exceeds [`MAX_ABS_COORDINATE`](crate::MAX_ABS_COORDINATE) in magnitude.
    CoordinateTooLarge {
        /// The index of the point.
        index: usize,
        /// Which coordinate.
        axis: Axis,
        /// The rejected value.
        value: f64,
    },
    /// A parameter is NaN, infinite or outside `[min, max]`.
    ParameterOutOfDomain {
        /// The name of the parameter (`"u"`, `"t"`).
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The smallest accepted value.
        min: f64,
        /// The largest accepted value.
        max: f64,
    },
    /// An index is `>= len`. The name `"k"` denotes a segment index, anything else (`"i"`) a
    /// control-point index.
    IndexOutOfRange {
        /// The name of the index argument.
        name: &'static str,
        /// The rejected index.
        index: usize,
        /// The number of segments (for `"k"`) or control points.
        len: usize,
    },
    /// A sample count of zero, or one that would produce more than `max` points.
    InvalidSampleCount {
        /// The rejected samples-per-segment value.
        value: usize,
        /// The largest accepted number of output points.
        max: usize,
    },
    /// A derivative order other than 1, 2 or 3.
    InvalidDerivativeOrder {
        /// The rejected order.
        order: u32,
    },
    /// A join (knot) index that is not a join of two segments: an open curve's interior joins
    /// are `1 … segments − 1`, a closed curve's joins `0 … segments − 1`.
    JoinOutOfRange {
        /// The rejected join index `j`.
        index: usize,
        /// The number of segments of the curve.
        segments: usize,
        /// Whether the curve is closed.
        closed: bool,
    },
    /// More control points than [`MAX_POINT_COUNT`](crate::MAX_POINT_COUNT).
    TooManyPoints {
        /// How many points were given.
        count: usize,
        /// The largest accepted count.
        max: usize,
    },
    /// A number that should be an index or a count is negative, fractional, NaN or too large
    /// to be one (what the bindings receive from JavaScript, where every number is an `f64`).
    NotAnIndex {
        /// The name of the argument.
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// A blending-function derivative order other than 0, 1, 2 or 3.
    InvalidBlendingOrder {
        /// The rejected order.
        order: usize,
    },
    /// A sample count of the single Bézier curve of a polygon that is zero or too large.
    InvalidPolygonSampleCount {
        /// The rejected count.
        value: usize,
        /// The largest accepted count.
        max: usize,
    },
    /// De Casteljau on the whole polygon would cost more than `max` point operations
    /// (`points² × (samples + 1)`): refused rather than freezing the caller.
    PolygonTooLarge {
        /// `points² × (samples + 1)`.
        work: f64,
        /// The largest accepted work.
        max: f64,
    },
    /// The memory an operation needs could not be allocated.
    OutOfMemory {
        /// The number of bytes requested.
        bytes: usize,
    },
    // General B-splines (knot vectors, any degree, weights) and interpolation.
    /// A degree of 0, above [`MAX_DEGREE`](crate::MAX_DEGREE), or not less than the number of
    /// control points (a curve of degree `p` needs at least `p + 1` of them).
    InvalidDegree {
        /// The rejected degree.
        degree: usize,
        /// The number of control points `n`.
        point_count: usize,
    },
    /// A knot vector whose length is not `n + degree + 1`.
    KnotCount {
        /// The number of knots given.
        len: usize,
        /// The number of control points `n`.
        point_count: usize,
        /// The degree `p`.
        degree: usize,
    },
    /// A knot vector given without control points that is too short for its degree: it needs
    /// at least `2·degree + 2` knots (`n ≥ degree + 1` control points).
    TooFewKnots {
        /// The number of knots given.
        len: usize,
        /// The degree `p`.
        degree: usize,
    },
    /// A knot that is NaN, infinite, or larger than
    /// [`MAX_ABS_COORDINATE`](crate::MAX_ABS_COORDINATE) in magnitude.
    InvalidKnot {
        /// The index of the knot.
        index: usize,
        /// The rejected value.
        value: f64,
    },
    /// `knots[index] < knots[index − 1]`.
    DecreasingKnots {
        /// The index of the first knot that is smaller than its predecessor.
        index: usize,
        /// `knots[index]`.
        value: f64,
        /// `knots[index − 1]`.
        previous: f64,
    },
    /// A knot value repeated more than `degree + 1` times (a basis function would vanish
    /// identically).
    KnotMultiplicityTooHigh {
        /// The index of the first repetition beyond `degree + 1`.
        index: usize,
        /// The repeated value.
        value: f64,
        /// The degree `p`.
        degree: usize,
    },
    /// `knots[degree] == knots[n]`: the domain `[knots[degree], knots[n]]` is a single point.
    EmptyDomain {
        /// The degree `p`.
        degree: usize,
        /// The number of control points `n`.
        point_count: usize,
        /// The common value of `knots[degree]` and `knots[n]`.
        value: f64,
    },
    /// A weight array whose length is not the number of control points.
    WeightCount {
        /// The number of weights given.
        len: usize,
        /// The number of control points `n`.
        point_count: usize,
    },
    /// A weight that is NaN, infinite, not positive, or outside
    /// `[MIN_WEIGHT, MAX_WEIGHT]` ([`MIN_WEIGHT`](crate::MIN_WEIGHT),
    /// [`MAX_WEIGHT`](crate::MAX_WEIGHT)).
    InvalidWeight {
        /// The index of the weight (= of its control point).
        index: usize,
        /// The rejected value.
        value: f64,
    },
    /// A derivative order above the degree of a general B-spline curve.
    DerivativeOrderAboveDegree {
        /// The rejected order.
        order: u32,
        /// The degree `p` of the curve.
        degree: usize,
    },
    /// A derivative whose value does not fit in an `f64` (knot spans so short, or weights so
    /// uneven, that the true derivative exceeds about `1.8e308`).
    DerivativeOverflow {
        /// The derivative order.
        order: u32,
        /// The parameter.
        u: f64,
    },
    /// Inserting the knot `u` would raise its multiplicity above the degree.
    InsertionMultiplicity {
        /// The knot to insert.
        u: f64,
        /// Its multiplicity before the insertion.
        multiplicity: usize,
        /// The degree `p`.
        degree: usize,
    },
    /// An output or scratch slice of the wrong length.
    BufferLength {
        /// The name of the slice argument.
        name: &'static str,
        /// Its length.
        len: usize,
        /// The required length.
        expected: usize,
    },
    /// Fewer data points than an interpolating curve needs (2 open, 3 closed).
    TooFewDataPoints {
        /// How many data points were given.
        count: usize,
        /// How many are needed at least.
        minimum: usize,
    },
    /// A control point of an interpolating curve would exceed
    /// [`MAX_ABS_COORDINATE`](crate::MAX_ABS_COORDINATE) (possible only for data coordinates
    /// above [`MAX_ABS_INTERPOLATION_DATA`](crate::MAX_ABS_INTERPOLATION_DATA)).
    InterpolatedPointTooLarge {
        /// The index of the control point.
        index: usize,
        /// Which coordinate.
        axis: Axis,
        /// Its value.
        value: f64,
    },
}

impl CurveError {
    /// [`ErrorKind::Type`] for `OddCoordinateCount`, `NonFiniteCoordinate` and
    /// `CoordinateTooLarge`; [`ErrorKind::Range`] for every other variant.
    pub fn kind(&self) -> ErrorKind {
        match self {
            CurveError::OddCoordinateCount { .. }
            | CurveError::NonFiniteCoordinate { .. }
            | CurveError::CoordinateTooLarge { .. } => ErrorKind::Type,
            CurveError::TooFewPoints { .. }
            | CurveError::ParameterOutOfDomain { .. }
            | CurveError::IndexOutOfRange { .. }
            | CurveError::InvalidSampleCount { .. }
            | CurveError::InvalidDerivativeOrder { .. }
            | CurveError::JoinOutOfRange { .. }
            | CurveError::TooManyPoints { .. }
            | CurveError::NotAnIndex { .. }
            | CurveError::InvalidBlendingOrder { .. }
            | CurveError::InvalidPolygonSampleCount { .. }
            | CurveError::PolygonTooLarge { .. }
            | CurveError::OutOfMemory { .. } => ErrorKind::Range,
            CurveError::InvalidDegree { .. }
            | CurveError::KnotCount { .. }
            | CurveError::TooFewKnots { .. }
            | CurveError::InvalidKnot { .. }
            | CurveError::DecreasingKnots { .. }
            | CurveError::KnotMultiplicityTooHigh { .. }
            | CurveError::EmptyDomain { .. }
            | CurveError::WeightCount { .. }
            | CurveError::InvalidWeight { .. }
            | CurveError::DerivativeOrderAboveDegree { .. }
            | CurveError::DerivativeOverflow { .. }
            | CurveError::InsertionMultiplicity { .. }
            | CurveError::BufferLength { .. }
            | CurveError::TooFewDataPoints { .. }
            | CurveError::InterpolatedPointTooLarge { .. } => ErrorKind::Range,
        }
    }
}

impl std::error::Error for CurveError {}

// The messages, worded like the JavaScript package's (`web/src/core/errors.ts` words the same
// records itself, so the `.wasm` formats no floats).

/// Formats a number the way JavaScript's `String(number)` prints it (`NaN`, `Infinity`, `0` for
/// −0, exponent notation with its sign for very large or very small magnitudes: `1e+300`,
/// `1e-7`), so that these messages and `web/src/core/errors.ts`'s say the same.
struct JsNumber(f64);

impl fmt::Display for JsNumber {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        if v.is_nan() {
            f.write_str("NaN")
        } else if v.is_infinite() {
            f.write_str(if v > 0.0 { "Infinity" } else { "-Infinity" })
        } else if v == 0.0 {
            f.write_str("0")
        } else if v.abs() >= 1e21 || v.abs() < 1e-6 {
            let text = format!("{v:e}");
            match text.split_once('e') {
                Some((mantissa, exponent)) if !exponent.starts_with('-') => {
                    write!(f, "{mantissa}e+{exponent}")
                }
                _ => f.write_str(&text),
            }
        } else {
            write!(f, "{v}")
        }
    }
}

impl fmt::Display for CurveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            CurveError::TooFewPoints { count, minimum } => {
                let what = match minimum {
                    4 => "an open curve needs",
                    3 => "a closed curve needs",
                    2 => "a Bézier control polygon needs",
                    _ => "this operation needs",
                };
                write!(f, "{what} at least {minimum} control points, got {count}")
            }
            CurveError::OddCoordinateCount { len } => write!(
                f,
                "points must be a flat array [x0, y0, x1, y1, ...] of even length, got length {len}"
            ),
            CurveError::NonFiniteCoordinate { index, axis } => {
                write!(f, "points[{index}].{axis} is not a finite number")
            }
            CurveError::CoordinateTooLarge { index, axis, value } => write!(
                f,
                "points[{index}].{axis} = {} exceeds the largest accepted magnitude {}",
                JsNumber(value),
                JsNumber(crate::MAX_ABS_COORDINATE)
            ),
            CurveError::ParameterOutOfDomain {
                name,
                value,
                min,
                max,
            } => {
                if min == -f64::MAX && max == f64::MAX {
                    // Every finite number is in the domain (a scale).
                    write!(f, "{name} must be a finite number, got {}", JsNumber(value))
                } else if value.is_finite() {
                    write!(
                        f,
                        "{name} = {} is outside the domain [{}, {}]",
                        JsNumber(value),
                        JsNumber(min),
                        JsNumber(max)
                    )
                } else {
                    write!(
                        f,
                        "{name} = {} is not a finite number (the domain is [{}, {}])",
                        JsNumber(value),
                        JsNumber(min),
                        JsNumber(max)
                    )
                }
            }
            CurveError::IndexOutOfRange { name, index, len } => {
                if name == "k" {
                    write!(
                        f,
                        "segment index k = {index} is out of range (the curve has {len} segments)"
                    )
                } else {
                    write!(
                        f,
                        "point index {name} = {index} is out of range (the curve has {len} control points)"
                    )
                }
            }
            CurveError::InvalidSampleCount { value, max } => write!(
                f,
                "samplesPerSegment must be a positive integer such that \
                 segmentCount * samplesPerSegment + 1 <= {max}, got {value}"
            ),
            CurveError::InvalidDerivativeOrder { order } => {
                write!(f, "order must be 1, 2 or 3, got {order}")
            }
            CurveError::JoinOutOfRange {
                index,
                segments,
                closed,
            } => {
                write!(f, "join index j = {index} is out of range ")?;
                match (closed, segments) {
                    (true, _) => write!(
                        f,
                        "(a closed curve with {segments} segments has the joins 0…{})",
                        segments.saturating_sub(1)
                    ),
                    (false, 0 | 1) => write!(
                        f,
                        "(an open curve with {segments} segment has no interior join)"
                    ),
                    (false, _) => write!(
                        f,
                        "(the interior joins of this open curve are 1…{})",
                        segments - 1
                    ),
                }
            }
            CurveError::TooManyPoints { count, max } => {
                write!(f, "a curve accepts at most {max} control points, got {count}")
            }
            CurveError::NotAnIndex { name, value } => write!(
                f,
                "{name} must be a non-negative integer, got {}",
                JsNumber(value)
            ),
            CurveError::InvalidBlendingOrder { order } => {
                write!(f, "order must be 0, 1, 2 or 3, got {order}")
            }
            CurveError::InvalidPolygonSampleCount { value, max } => write!(
                f,
                "samples must be a positive integer of at most {max}, got {value}"
            ),
            CurveError::PolygonTooLarge { work, max } => write!(
                f,
                "sampleBezierOfPolygon: points² × (samples + 1) = {} exceeds {} (de Casteljau is O(n²) per sample)",
                JsNumber(work),
                JsNumber(max)
            ),
            CurveError::OutOfMemory { bytes } => {
                write!(f, "not enough memory for {bytes} bytes")
            }
            CurveError::InvalidDegree {
                degree,
                point_count,
            } => {
                if degree == 0 {
                    write!(f, "degree must be at least 1, got 0")
                } else if degree > crate::MAX_DEGREE {
                    write!(
                        f,
                        "degree = {degree} exceeds the largest supported degree {}",
                        crate::MAX_DEGREE
                    )
                } else {
                    write!(
                        f,
                        "a curve of degree {degree} needs at least {} control points, got {point_count}",
                        degree + 1
                    )
                }
            }
            CurveError::KnotCount {
                len,
                point_count,
                degree,
            } => write!(
                f,
                "knots must have n + degree + 1 = {} entries (n = {point_count} control points, \
                 degree {degree}), got {len}",
                point_count.saturating_add(degree).saturating_add(1)
            ),
            CurveError::TooFewKnots { len, degree } => write!(
                f,
                "a knot vector of degree {degree} needs at least 2 * degree + 2 = {} knots, got {len}",
                degree.saturating_mul(2).saturating_add(2)
            ),
            CurveError::InvalidKnot { index, value } => {
                if value.is_finite() {
                    write!(
                        f,
                        "knots[{index}] = {} exceeds the largest accepted magnitude {}",
                        JsNumber(value),
                        JsNumber(crate::MAX_ABS_COORDINATE)
                    )
                } else {
                    write!(f, "knots[{index}] = {} is not a finite number", JsNumber(value))
                }
            }
            CurveError::DecreasingKnots {
                index,
                value,
                previous,
            } => write!(
                f,
                "knots[{index}] = {} is less than knots[{}] = {}: knots must be non-decreasing",
                JsNumber(value),
                index.saturating_sub(1),
                JsNumber(previous)
            ),
            CurveError::KnotMultiplicityTooHigh {
                index,
                value,
                degree,
            } => write!(
                f,
                "knots[{index}] = {} repeats the value more than degree + 1 = {} times",
                JsNumber(value),
                degree.saturating_add(1)
            ),
            CurveError::EmptyDomain {
                degree,
                point_count,
                value,
            } => write!(
                f,
                "knots[{degree}] = knots[{point_count}] = {}: the domain [knots[degree], knots[n]] \
                 is empty (it needs knots[{degree}] < knots[{point_count}])",
                JsNumber(value)
            ),
            CurveError::WeightCount { len, point_count } => write!(
                f,
                "weights must have one entry per control point ({point_count}), got {len}"
            ),
            CurveError::InvalidWeight { index, value } => {
                if !value.is_finite() {
                    write!(f, "weights[{index}] = {} is not a finite number", JsNumber(value))
                } else if value <= 0.0 {
                    write!(f, "weights[{index}] = {} must be positive", JsNumber(value))
                } else {
                    write!(
                        f,
                        "weights[{index}] = {} is outside the accepted range [{}, {}]",
                        JsNumber(value),
                        JsNumber(crate::MIN_WEIGHT),
                        JsNumber(crate::MAX_WEIGHT)
                    )
                }
            }
            CurveError::DerivativeOrderAboveDegree { order, degree } => write!(
                f,
                "order must be between 0 and the degree {degree}, got {order}"
            ),
            CurveError::DerivativeOverflow { order, u } => write!(
                f,
                "the derivative of order {order} at u = {} is too large to represent",
                JsNumber(u)
            ),
            CurveError::InsertionMultiplicity {
                u,
                multiplicity,
                degree,
            } => write!(
                f,
                "cannot insert u = {}: the knot already has multiplicity {multiplicity} and may \
                 have at most the degree {degree}",
                JsNumber(u)
            ),
            CurveError::BufferLength {
                name,
                len,
                expected,
            } => write!(f, "{name} has length {len}, expected {expected}"),
            CurveError::TooFewDataPoints { count, minimum } => {
                let what = if minimum == 3 {
                    "a closed interpolating curve needs"
                } else {
                    "an interpolating curve needs"
                };
                write!(f, "{what} at least {minimum} data points, got {count}")
            }
            CurveError::InterpolatedPointTooLarge { index, axis, value } => write!(
                f,
                "the interpolating curve's control point {index} would have {axis} = {}, beyond \
                 the largest accepted magnitude {} (data coordinates up to {} always fit)",
                JsNumber(value),
                JsNumber(crate::MAX_ABS_COORDINATE),
                JsNumber(crate::MAX_ABS_INTERPOLATION_DATA)
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_argument_and_index() {
        let cases: Vec<(CurveError, &str)> = vec![
            (
                CurveError::NonFiniteCoordinate {
                    index: 3,
                    axis: Axis::Y,
                },
                "points[3].y is not a finite number",
            ),
            (
                CurveError::CoordinateTooLarge {
                    index: 2,
                    axis: Axis::X,
                    value: 1e305,
                },
                "points[2].x = 1e+305 exceeds the largest accepted magnitude 1e+300",
            ),
            (
                CurveError::TooFewPoints {
                    count: 3,
                    minimum: 4,
                },
                "an open curve needs at least 4 control points, got 3",
            ),
            (
                CurveError::TooFewPoints {
                    count: 2,
                    minimum: 3,
                },
                "a closed curve needs at least 3 control points, got 2",
            ),
            (
                CurveError::ParameterOutOfDomain {
                    name: "u",
                    value: 7.5,
                    min: 0.0,
                    max: 5.0,
                },
                "u = 7.5 is outside the domain [0, 5]",
            ),
            (
                CurveError::ParameterOutOfDomain {
                    name: "u",
                    value: f64::NAN,
                    min: 0.0,
                    max: 5.0,
                },
                "u = NaN is not a finite number (the domain is [0, 5])",
            ),
            (
                CurveError::IndexOutOfRange {
                    name: "i",
                    index: 9,
                    len: 6,
                },
                "point index i = 9 is out of range (the curve has 6 control points)",
            ),
            (
                CurveError::IndexOutOfRange {
                    name: "k",
                    index: 3,
                    len: 3,
                },
                "segment index k = 3 is out of range (the curve has 3 segments)",
            ),
            (
                CurveError::InvalidDerivativeOrder { order: 4 },
                "order must be 1, 2 or 3, got 4",
            ),
            (
                CurveError::JoinOutOfRange {
                    index: 0,
                    segments: 4,
                    closed: false,
                },
                "join index j = 0 is out of range (the interior joins of this open curve are 1…3)",
            ),
            (
                CurveError::JoinOutOfRange {
                    index: 1,
                    segments: 1,
                    closed: false,
                },
                "join index j = 1 is out of range (an open curve with 1 segment has no interior join)",
            ),
            (
                CurveError::JoinOutOfRange {
                    index: 5,
                    segments: 5,
                    closed: true,
                },
                "join index j = 5 is out of range (a closed curve with 5 segments has the joins 0…4)",
            ),
            (
                CurveError::OddCoordinateCount { len: 7 },
                "points must be a flat array [x0, y0, x1, y1, ...] of even length, got length 7",
            ),
        ];
        for (error, expected) in cases {
            assert_eq!(error.to_string(), expected, "for {error:?}");
        }
        let sample = CurveError::InvalidSampleCount {
            value: 0,
            max: 4_000_000,
        }
        .to_string();
        assert!(
            sample.starts_with("samplesPerSegment must be a positive integer"),
            "{sample}"
        );
        assert!(sample.ends_with("got 0"), "{sample}");
    }

    #[test]
    fn kinds() {
        let type_errors = [
            CurveError::OddCoordinateCount { len: 1 },
            CurveError::NonFiniteCoordinate {
                index: 0,
                axis: Axis::X,
            },
            CurveError::CoordinateTooLarge {
                index: 0,
                axis: Axis::X,
                value: 1e301,
            },
        ];
        for e in &type_errors {
            assert_eq!(e.kind(), ErrorKind::Type, "{e:?}");
        }
        let range_errors = [
            CurveError::JoinOutOfRange {
                index: 0,
                segments: 1,
                closed: false,
            },
            CurveError::TooFewPoints {
                count: 0,
                minimum: 4,
            },
            CurveError::ParameterOutOfDomain {
                name: "u",
                value: -1.0,
                min: 0.0,
                max: 1.0,
            },
            CurveError::IndexOutOfRange {
                name: "i",
                index: 1,
                len: 1,
            },
            CurveError::InvalidSampleCount { value: 0, max: 1 },
            CurveError::InvalidDerivativeOrder { order: 0 },
        ];
        for e in &range_errors {
            assert_eq!(e.kind(), ErrorKind::Range, "{e:?}");
        }
    }

    #[test]
    fn is_a_std_error() {
        let e: Box<dyn std::error::Error> =
            Box::new(CurveError::InvalidDerivativeOrder { order: 9 });
        assert_eq!(e.to_string(), "order must be 1, 2 or 3, got 9");
    }

    #[test]
    fn general_bspline_messages_and_kinds() {
        let cases: Vec<(CurveError, &str)> = vec![
            (
                CurveError::InvalidDegree {
                    degree: 0,
                    point_count: 5,
                },
                "degree must be at least 1, got 0",
            ),
            (
                CurveError::InvalidDegree {
                    degree: 4,
                    point_count: 4,
                },
                "a curve of degree 4 needs at least 5 control points, got 4",
            ),
            (
                CurveError::DecreasingKnots {
                    index: 5,
                    value: 2.0,
                    previous: 3.0,
                },
                "knots[5] = 2 is less than knots[4] = 3: knots must be non-decreasing",
            ),
            (
                CurveError::WeightCount {
                    len: 2,
                    point_count: 3,
                },
                "weights must have one entry per control point (3), got 2",
            ),
            (
                CurveError::InvalidWeight {
                    index: 1,
                    value: -0.5,
                },
                "weights[1] = -0.5 must be positive",
            ),
            (
                CurveError::DerivativeOrderAboveDegree {
                    order: 4,
                    degree: 3,
                },
                "order must be between 0 and the degree 3, got 4",
            ),
            (
                CurveError::DerivativeOverflow { order: 2, u: 0.5 },
                "the derivative of order 2 at u = 0.5 is too large to represent",
            ),
            (
                CurveError::BufferLength {
                    name: "out",
                    len: 3,
                    expected: 4,
                },
                "out has length 3, expected 4",
            ),
        ];
        for (error, expected) in cases {
            assert_eq!(error.to_string(), expected, "for {error:?}");
            assert_eq!(error.kind(), ErrorKind::Range, "for {error:?}");
        }
    }
}
