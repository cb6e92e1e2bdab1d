//! wasm-bindgen bindings of [`bspline_core`] for the `bspline-lab` npm package.
//!
//! This layer is internal: npm users work with the TypeScript classes in `web/src/`, which own a
//! [`WasmCurve`] handle, validate arguments with messages that name them, and free the handle.
//! The rules of this boundary:
//! - bulk data crosses once per call as a flat `Float64Array` (`[x0, y0, x1, y1, …]`), copied out
//!   of wasm memory by the generated glue, so no view into wasm memory outlives a call;
//! - every error is a real JavaScript `TypeError` or `RangeError` (chosen by
//!   [`CurveError::kind`]), never a panic: all inputs are validated before use;
//! - indices arrive as `f64` and are checked to be non-negative integers here, because
//!   wasm-bindgen would silently wrap or truncate a JavaScript number passed as `usize`.

use bspline_core::{
    bezier_of_polygon, blending_derivatives, blending_functions, CurveError, ErrorKind, Point,
    SampleMethod, UniformCubicBSpline, BASIS_MATRIX, MAX_SAMPLE_POINTS,
};
use wasm_bindgen::prelude::*;

/// Largest `points² × (samples + 1)` that [`sample_bezier_of_polygon`] accepts (about a second).
const MAX_BEZIER_POLYGON_WORK: f64 = 1e9;

/// Turns a core error into the JavaScript error class its kind calls for.
fn to_js_error(error: CurveError) -> JsValue {
    let message = error.to_string();
    match error.kind() {
        ErrorKind::Type => js_sys::TypeError::new(&message).into(),
        ErrorKind::Range => js_sys::RangeError::new(&message).into(),
    }
}

/// A number as JavaScript would print it in the common cases (`NaN`, `Infinity`, `-Infinity`,
/// exponent notation for very large or very small magnitudes), for error messages.
fn js_number(v: f64) -> String {
    if v.is_nan() {
        "NaN".to_string()
    } else if v.is_infinite() {
        if v > 0.0 { "Infinity" } else { "-Infinity" }.to_string()
    } else if v != 0.0 && (v.abs() >= 1e21 || v.abs() < 1e-6) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

fn range_error(message: &str) -> JsValue {
    js_sys::RangeError::new(message).into()
}

/// Checks that a JavaScript number is a non-negative integer that fits `usize`.
fn to_index(name: &str, value: f64) -> Result<usize, JsValue> {
    if value.is_finite() && value >= 0.0 && value.fract() == 0.0 && value <= u32::MAX as f64 {
        Ok(value as usize)
    } else {
        Err(range_error(&format!(
            "{name} must be a non-negative integer, got {}",
            js_number(value)
        )))
    }
}

fn flatten(points: &[Point]) -> Vec<f64> {
    points.iter().flat_map(|p| [p.x, p.y]).collect()
}

/// One uniform cubic B-spline curve living in wasm memory.
#[wasm_bindgen]
pub struct WasmCurve {
    inner: UniformCubicBSpline,
}

#[wasm_bindgen]
impl WasmCurve {
    /// Builds a curve from interleaved coordinates `[x0, y0, x1, y1, …]`.
    #[wasm_bindgen(constructor)]
    pub fn new(coords: &[f64], closed: bool) -> Result<WasmCurve, JsValue> {
        UniformCubicBSpline::from_flat(coords, closed)
            .map(|inner| WasmCurve { inner })
            .map_err(to_js_error)
    }

    /// Number of control points n.
    #[wasm_bindgen(js_name = pointCount)]
    pub fn point_count(&self) -> usize {
        self.inner.point_count()
    }

    /// Number of segments: n − 3 when open, n when closed.
    #[wasm_bindgen(js_name = segmentCount)]
    pub fn segment_count(&self) -> usize {
        self.inner.segment_count()
    }

    /// Whether the curve wraps around.
    #[wasm_bindgen(js_name = isClosed)]
    pub fn is_closed(&self) -> bool {
        self.inner.is_closed()
    }

    /// The control points, interleaved.
    pub fn points(&self) -> Vec<f64> {
        flatten(self.inner.points())
    }

    /// `[x, y]` of Q(u).
    #[wasm_bindgen(js_name = pointAt)]
    pub fn point_at(&self, u: f64) -> Result<Vec<f64>, JsValue> {
        let p = self.inner.point_at(u).map_err(to_js_error)?;
        Ok(vec![p.x, p.y])
    }

    /// `[x, y]` of the derivative of the given order (1, 2 or 3) at u.
    #[wasm_bindgen(js_name = derivativeAt)]
    pub fn derivative_at(&self, u: f64, order: f64) -> Result<Vec<f64>, JsValue> {
        let order = to_index("order", order)?;
        let order = u32::try_from(order).map_err(|_| range_error("order must be 1, 2 or 3"))?;
        let p = self.inner.derivative_at(u, order).map_err(to_js_error)?;
        Ok(vec![p.x, p.y])
    }

    /// Both sides of join j (the knot at u = j, the notes' t_{j+3}: segment j − 1 ends, segment j
    /// starts; for a closed curve join 0 is the wrap from segment n − 1), as 16 numbers:
    ///
    /// ```text
    /// [ 0.. 4) Q    left x, y,  right x, y
    /// [ 4.. 8) Q′   left x, y,  right x, y
    /// [ 8..12) Q″   left x, y,  right x, y
    /// [12..16) Q‴   left x, y,  right x, y
    /// ```
    ///
    /// "left" is the segment before at t = 1, "right" the segment after at t = 0. RangeError
    /// unless j is a join: 1 … segmentCount − 1 (open) or 0 … segmentCount − 1 (closed).
    #[wasm_bindgen(js_name = joinDerivatives)]
    pub fn join_derivatives(&self, j: f64) -> Result<Vec<f64>, JsValue> {
        let j = to_index("j", j)?;
        let d = self.inner.join_derivatives(j).map_err(to_js_error)?;
        Ok((0..4)
            .flat_map(|r| [d.left[r].x, d.left[r].y, d.right[r].x, d.right[r].y])
            .collect())
    }

    /// Signed curvature at u.
    #[wasm_bindgen(js_name = curvatureAt)]
    pub fn curvature_at(&self, u: f64) -> Result<f64, JsValue> {
        self.inner.curvature_at(u).map_err(to_js_error)
    }

    /// `[ax, bx, cx, dx, ay, by, cy, dy]` of segment k.
    #[wasm_bindgen(js_name = segmentCoefficients)]
    pub fn segment_coefficients(&self, k: f64) -> Result<Vec<f64>, JsValue> {
        let k = to_index("k", k)?;
        let s = self.inner.segment(k).map_err(to_js_error)?;
        Ok(s.x.iter().chain(s.y.iter()).copied().collect())
    }

    /// The coefficients of every segment, 8 numbers each, in segment order (one call per frame).
    #[wasm_bindgen(js_name = allCoefficients)]
    pub fn all_coefficients(&self) -> Vec<f64> {
        self.inner
            .segments()
            .iter()
            .flat_map(|s| s.x.iter().chain(s.y.iter()).copied())
            .collect()
    }

    /// The four control point indices of segment k.
    #[wasm_bindgen(js_name = segmentPointIndices)]
    pub fn segment_point_indices(&self, k: f64) -> Result<Vec<u32>, JsValue> {
        let k = to_index("k", k)?;
        let indices = self.inner.segment_point_indices(k).map_err(to_js_error)?;
        Ok(indices.iter().map(|&i| i as u32).collect())
    }

    /// Interleaved samples at u = j / samplesPerSegment.
    pub fn sample(&self, per_segment: f64, forward_differences: bool) -> Result<Vec<f64>, JsValue> {
        let per_segment = sample_count(per_segment)?;
        let method = if forward_differences {
            SampleMethod::ForwardDifferences
        } else {
            SampleMethod::Direct
        };
        let points = self
            .inner
            .sample(per_segment, method)
            .map_err(to_js_error)?;
        Ok(flatten(&points))
    }

    /// Curvature comb: for each sample, `[x, y, tipX, tipY]` where the tip is the point moved
    /// along the normal by `scale × curvature`.
    #[wasm_bindgen(js_name = curvatureComb)]
    pub fn curvature_comb(&self, per_segment: f64, scale: f64) -> Result<Vec<f64>, JsValue> {
        let per_segment = sample_count(per_segment)?;
        if !scale.is_finite() {
            return Err(range_error("scale must be a finite number"));
        }
        let comb = self
            .inner
            .curvature_comb(per_segment, scale)
            .map_err(to_js_error)?;
        Ok(comb
            .iter()
            .flat_map(|(base, tip)| [base.x, base.y, tip.x, tip.y])
            .collect())
    }

    /// Interleaved Bézier control points, 3 × segmentCount + 1 of them.
    #[wasm_bindgen(js_name = toBezier)]
    pub fn to_bezier(&self) -> Vec<f64> {
        flatten(&self.inner.to_bezier())
    }

    /// Segments (0-based, ascending) influenced by control point i.
    #[wasm_bindgen(js_name = segmentsAffectedBy)]
    pub fn segments_affected_by(&self, i: f64) -> Result<Vec<u32>, JsValue> {
        let i = to_index("i", i)?;
        let segments = self.inner.segments_affected_by(i).map_err(to_js_error)?;
        Ok(segments.iter().map(|&k| k as u32).collect())
    }

    /// Moves control point i; only the affected segments are recomputed.
    #[wasm_bindgen(js_name = setPoint)]
    pub fn set_point(&mut self, i: f64, x: f64, y: f64) -> Result<(), JsValue> {
        let i = to_index("i", i)?;
        self.inner
            .set_point(i, Point::new(x, y))
            .map_err(to_js_error)
    }

    /// Interleaved convex hull of segment k's four control points.
    #[wasm_bindgen(js_name = segmentHull)]
    pub fn segment_hull(&self, k: f64) -> Result<Vec<f64>, JsValue> {
        let k = to_index("k", k)?;
        let hull = self.inner.segment_hull(k).map_err(to_js_error)?;
        Ok(flatten(&hull))
    }

    /// N_i at u = j / samplesPerSegment over the whole domain.
    #[wasm_bindgen(js_name = basisFunction)]
    pub fn basis_function(&self, i: f64, per_segment: f64) -> Result<Vec<f64>, JsValue> {
        let i = to_index("i", i)?;
        let per_segment = sample_count(per_segment)?;
        self.inner
            .basis_function(i, per_segment)
            .map_err(to_js_error)
    }

    /// `[segment, t, i0, i1, i2, i3, w0, w1, w2, w3]`: the four points that make Q(u) and their weights.
    #[wasm_bindgen(js_name = weightsAt)]
    pub fn weights_at(&self, u: f64) -> Result<Vec<f64>, JsValue> {
        let w = self.inner.weights_at(u).map_err(to_js_error)?;
        let mut out = vec![w.segment as f64, w.t];
        out.extend(w.indices.iter().map(|&i| i as f64));
        out.extend_from_slice(&w.weights);
        Ok(out)
    }
}

fn sample_count(value: f64) -> Result<usize, JsValue> {
    if value.is_finite()
        && value >= 1.0
        && value.fract() == 0.0
        && value <= MAX_SAMPLE_POINTS as f64
    {
        Ok(value as usize)
    } else {
        Err(range_error(&format!(
            "samplesPerSegment must be a positive integer (at most {MAX_SAMPLE_POINTS}), got {}",
            js_number(value)
        )))
    }
}

/// `segments · per_segment + 1`, the number of points of a sampling, refused (like
/// [`UniformCubicBSpline::sample`]) beyond [`MAX_SAMPLE_POINTS`] so that no allocation can fail.
/// `[B_{i−3}(t), B_{i−2}(t), B_{i−1}(t), B_i(t)]`.
#[wasm_bindgen(js_name = blendingFunctions)]
pub fn blending_functions_js(t: f64) -> Result<Vec<f64>, JsValue> {
    check_unit_parameter(t)?;
    Ok(blending_functions(t).to_vec())
}

/// Derivatives of the given order (0 to 3) of the four blending functions at t.
#[wasm_bindgen(js_name = blendingDerivatives)]
pub fn blending_derivatives_js(t: f64, order: f64) -> Result<Vec<f64>, JsValue> {
    check_unit_parameter(t)?;
    let order = to_index("order", order)?;
    if order > 3 {
        return Err(range_error(&format!(
            "order must be 0, 1, 2 or 3, got {order}"
        )));
    }
    Ok(blending_derivatives(t, order as u32).to_vec())
}

fn check_unit_parameter(t: f64) -> Result<(), JsValue> {
    if (0.0..=1.0).contains(&t) {
        Ok(())
    } else {
        Err(range_error(&format!("t = {t} is outside [0, 1]")))
    }
}

/// M_BS as 16 numbers, row by row, the 1/6 factor included.
#[wasm_bindgen(js_name = basisMatrix)]
pub fn basis_matrix() -> Vec<f64> {
    BASIS_MATRIX.iter().flatten().copied().collect()
}

/// Samples of the single Bézier curve (degree n − 1) of the whole control polygon, at t = j / samples.
#[wasm_bindgen(js_name = sampleBezierOfPolygon)]
pub fn sample_bezier_of_polygon(coords: &[f64], samples: f64) -> Result<Vec<f64>, JsValue> {
    let samples = sample_count(samples)?;
    if coords.len() % 2 != 0 {
        return Err(to_js_error(CurveError::OddCoordinateCount {
            len: coords.len(),
        }));
    }
    // bezier_of_polygon validates the count and every coordinate (finite, bounded).
    let points: Vec<Point> = coords
        .chunks_exact(2)
        .map(|c| Point::new(c[0], c[1]))
        .collect();
    // de Casteljau costs O(n²) per sample: bound the work so that a huge polygon is refused
    // rather than freezing the page (a Bézier of very high degree is useless anyway).
    let work = (points.len() as f64).powi(2) * (samples as f64 + 1.0);
    if work > MAX_BEZIER_POLYGON_WORK {
        return Err(range_error(&format!(
            "sampleBezierOfPolygon: points² × (samples + 1) = {} exceeds {} (de Casteljau is O(n²) per sample)",
            js_number(work),
            js_number(MAX_BEZIER_POLYGON_WORK)
        )));
    }
    let mut out = Vec::with_capacity((samples + 1) * 2);
    for j in 0..=samples {
        let p = bezier_of_polygon(&points, j as f64 / samples as f64).map_err(to_js_error)?;
        out.extend_from_slice(&[p.x, p.y]);
    }
    Ok(out)
}
