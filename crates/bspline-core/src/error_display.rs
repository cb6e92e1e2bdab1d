//! The messages of [`CurveError`] for Rust users, worded like the JavaScript package's (which
//! words the same records itself, in `web/src/core/errors.ts`, so the `.wasm` formats no floats).

use crate::CurveError;
use core::fmt;

/// Formats a number the way JavaScript prints it for the common cases (`NaN`, `Infinity`,
/// exponent notation for very large or very small magnitudes).
struct JsNumber(f64);

impl fmt::Display for JsNumber {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        if v.is_nan() {
            f.write_str("NaN")
        } else if v.is_infinite() {
            f.write_str(if v > 0.0 { "Infinity" } else { "-Infinity" })
        } else if v != 0.0 && (v.abs() >= 1e21 || v.abs() < 1e-6) {
            write!(f, "{v:e}")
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
                if value.is_finite() {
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
