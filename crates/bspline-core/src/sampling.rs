//! What sampling means for every curve: the evenly spaced parameters of `per_segment` steps per
//! segment, `segment_count · per_segment + 1` points in all (at most [`MAX_SAMPLE_POINTS`]), and
//! [`SampleCursor`], which streams them window by window.

use crate::limits::MAX_SAMPLE_POINTS;
use crate::uniform::ForwardDifferences;
use crate::CurveError;

/// How [`UniformCubicBSpline::sample`](crate::UniformCubicBSpline::sample) evaluates each segment.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SampleMethod {
    /// Horner's rule at every parameter.
    Direct,
    /// [`ForwardDifferences`], restarted at every segment.
    ForwardDifferences,
}

/// Where a sampling of curve points stands: created by [`Curve::sample_cursor`](crate::Curve::sample_cursor) (or the
/// methods of the same name of [`UniformCubicBSpline`](crate::UniformCubicBSpline) and [`BSpline`](crate::BSpline)),
/// advanced by [`Curve::sample_next`](crate::Curve::sample_next).
///
/// A cursor belongs to the curve that created it, in the state it had then: after
/// [`set_point`](crate::UniformCubicBSpline::set_point) or
/// [`reload`](crate::UniformCubicBSpline::reload) start a new one. Used on a curve with another number
/// of segments it writes nothing.
#[derive(Clone, Debug)]
pub struct SampleCursor {
    /// The segment count of the curve the cursor was made for.
    pub(crate) segments: usize,
    pub(crate) per_segment: usize,
    pub(crate) method: SampleMethod,
    pub(crate) total: usize,
    /// The index of the next point; `next ≤ total`.
    pub(crate) next: usize,
    /// For [`SampleMethod::ForwardDifferences`] on the uniform cubic curve: the differences of
    /// the segment that contains `next`, positioned at `next` (`None` at a segment start).
    pub(crate) differences: Option<ForwardDifferences>,
    /// `t = j / per_segment` for `j = 0 … per_segment − 1`, or empty (then each `t` is divided
    /// out where it is used).
    pub(crate) parameters: Vec<f64>,
}

impl SampleCursor {
    /// A cursor at the start of a sampling of `total` points of a curve of `segments` segments.
    pub(crate) fn new(
        segments: usize,
        per_segment: usize,
        method: SampleMethod,
        total: usize,
        parameters: Vec<f64>,
    ) -> Self {
        SampleCursor {
            segments,
            per_segment,
            method,
            total,
            next: 0,
            differences: None,
            parameters,
        }
    }

    /// The number of points of the whole sampling, `segment_count · per_segment + 1`.
    pub fn total(&self) -> usize {
        self.total
    }

    /// The index of the next point [`Curve::sample_next`](crate::Curve::sample_next) writes.
    pub fn position(&self) -> usize {
        self.next
    }

    /// `true` once every point was written.
    pub fn is_done(&self) -> bool {
        self.next >= self.total
    }
}

/// `segments · per_segment + 1`, the number of entries of a sampling with `per_segment` steps
/// per segment; [`CurveError::InvalidSampleCount`] if `per_segment == 0` or the count exceeds
/// [`MAX_SAMPLE_POINTS`].
pub(crate) fn sample_total(segments: usize, per_segment: usize) -> Result<usize, CurveError> {
    segments
        .checked_mul(per_segment)
        .and_then(|v| v.checked_add(1))
        .filter(|&total| per_segment > 0 && total <= MAX_SAMPLE_POINTS)
        .ok_or(CurveError::InvalidSampleCount {
            value: per_segment,
            max: MAX_SAMPLE_POINTS,
        })
}
