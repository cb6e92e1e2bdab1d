//! The state the core keeps between calls, and how a call reports its outcome.

#[cfg(feature = "general")]
use bspline_core::BSpline;
use bspline_core::{Axis, Curve, CurveError, ErrorKind, SampleCursor, UniformCubicBSpline};
use std::cell::RefCell;

/// The number of resident curve slots.
pub const SLOTS: usize = 4;
/// The size of the staging area in numbers (32 KiB: stays in the L1 cache while it is copied).
pub const STAGING_LEN: usize = 4096;
/// The size of the result area in numbers (the longest record, [`bs_error_codes`](crate::bs_error_codes)'s,
/// has 34).
pub const RESULT_LEN: usize = 64;
/// The version of this interface; `raw.ts` refuses a module of another version.
pub const ABI_VERSION: u32 = 1;

/// A curve the core holds: the notes' uniform cubic curve (with cached coefficients), or a
/// general one (any degree, knots, weights).
pub(crate) enum Resident {
    Uniform(UniformCubicBSpline),
    #[cfg(feature = "general")]
    General(BSpline),
}

impl Resident {
    /// The curve, whatever its kind: the exports that serve both kinds call through this.
    pub(crate) fn curve(&self) -> &dyn Curve {
        match self {
            Resident::Uniform(c) => c,
            #[cfg(feature = "general")]
            Resident::General(c) => c,
        }
    }

    /// 0 for the uniform cubic curve, 1 for a general one (the first number of `bs_info`).
    pub(crate) fn kind(&self) -> f64 {
        match self {
            Resident::Uniform(_) => 0.0,
            #[cfg(feature = "general")]
            Resident::General(_) => 1.0,
        }
    }
}

pub(crate) struct Session {
    pub(crate) slots: [Option<Resident>; SLOTS],
    /// The slot that curve operations apply to (set by [`bs_select`] and [`bs_load`]).
    pub(crate) current: usize,
    pub(crate) input: Vec<f64>,
    pub(crate) staging: Vec<f64>,
    pub(crate) result: [f64; RESULT_LEN],
    /// The sampling under way on the current slot (reset whenever the slot changes).
    pub(crate) cursor: Option<SampleCursor>,
    /// Results whose size depends on the curve (knot insertion, Bézier segments, interpolation):
    /// JavaScript copies them out at once, through a view that does not outlive the call.
    #[cfg(feature = "general")]
    pub(crate) output: Vec<f64>,
    pub(crate) scratch: Vec<f64>,
}

thread_local! {
    // A constant initialiser: no lazy-initialisation code, and `staging` is allocated on first use.
    static SESSION: RefCell<Session> = const {
        RefCell::new(Session {
            slots: [None, None, None, None],
            current: 0,
            input: Vec::new(),
            staging: Vec::new(),
            result: [0.0; RESULT_LEN],
            cursor: None,
            scratch: Vec::new(),
            #[cfg(feature = "general")]
            output: Vec::new(),
        })
    };
}

/// The status of a call made while another one is running (impossible from JavaScript, which
/// cannot re-enter the module; answered with an error rather than a panic).
pub(crate) const BUSY: i32 = 255;

/// Runs `f` on the session; `busy` is what a re-entrant call returns instead.
pub(crate) fn with_session_or<R>(busy: R, f: impl FnOnce(&mut Session) -> R) -> R {
    SESSION.with(|s| match s.try_borrow_mut() {
        Ok(mut session) => f(&mut session),
        Err(_) => busy,
    })
}

pub(crate) fn with_session(f: impl FnOnce(&mut Session) -> i32) -> i32 {
    with_session_or(BUSY, f)
}

/// The name codes of the arguments that errors name (`web/src/core/errors.ts` has the same
/// table, checked by a test).
const NAMES: [&str; 15] = [
    "u",
    "t",
    "k",
    "i",
    "j",
    "order",
    "samplesPerSegment",
    "samples",
    "scale",
    "x",
    "knots",
    "out",
    "degree",
    "input",
    "n",
];

fn name_code(name: &str) -> f64 {
    NAMES.iter().position(|&n| n == name).unwrap_or(NAMES.len()) as f64
}

fn axis_code(axis: Axis) -> f64 {
    match axis {
        Axis::X => 0.0,
        Axis::Y => 1.0,
    }
}

/// Encodes an error as `[code, …numbers]` (and `result[5]` = its kind: 0 type, 1 range) and
/// returns the code. Codes: 1 TooFewPoints [count,
/// minimum], 2 OddCoordinateCount [len], 3 NonFiniteCoordinate [index, axis], 4
/// CoordinateTooLarge [index, axis, value], 5 ParameterOutOfDomain [name, value, min, max], 6
/// IndexOutOfRange [name, index, len], 7 InvalidSampleCount [value, max], 8
/// InvalidDerivativeOrder [order], 9 JoinOutOfRange [index, segments, closed], 10 TooManyPoints
/// [count, max], 11 NotAnIndex [name, value], 12 InvalidBlendingOrder [order], 13
/// InvalidPolygonSampleCount [value, max], 14 PolygonTooLarge [work, max], 15 OutOfMemory
/// [bytes], 16 no curve loaded in the slot (a bug of the caller), 17–31 the general-curve
/// errors in the order of `CurveError` (see `web/src/core/errors.ts`), 254 an operation of the
/// uniform cubic curve on a general one, 255 a re-entrant call.
pub(crate) fn error_record(error: &CurveError) -> (i32, [f64; 4]) {
    use CurveError as E;
    let u = |v: usize| v as f64;
    match *error {
        E::TooFewPoints { count, minimum } => (1, [u(count), u(minimum), 0.0, 0.0]),
        E::OddCoordinateCount { len } => (2, [u(len), 0.0, 0.0, 0.0]),
        E::NonFiniteCoordinate { index, axis } => (3, [u(index), axis_code(axis), 0.0, 0.0]),
        E::CoordinateTooLarge { index, axis, value } => {
            (4, [u(index), axis_code(axis), value, 0.0])
        }
        E::ParameterOutOfDomain {
            name,
            value,
            min,
            max,
        } => (5, [name_code(name), value, min, max]),
        E::IndexOutOfRange { name, index, len } => (6, [name_code(name), u(index), u(len), 0.0]),
        E::InvalidSampleCount { value, max } => (7, [u(value), u(max), 0.0, 0.0]),
        E::InvalidDerivativeOrder { order } => (8, [order as f64, 0.0, 0.0, 0.0]),
        E::JoinOutOfRange {
            index,
            segments,
            closed,
        } => (9, [u(index), u(segments), f64::from(u8::from(closed)), 0.0]),
        E::TooManyPoints { count, max } => (10, [u(count), u(max), 0.0, 0.0]),
        E::NotAnIndex { name, value } => (11, [name_code(name), value, 0.0, 0.0]),
        E::InvalidBlendingOrder { order } => (12, [u(order), 0.0, 0.0, 0.0]),
        E::InvalidPolygonSampleCount { value, max } => (13, [u(value), u(max), 0.0, 0.0]),
        E::PolygonTooLarge { work, max } => (14, [work, max, 0.0, 0.0]),
        E::OutOfMemory { bytes } => (15, [u(bytes), 0.0, 0.0, 0.0]),
        E::InvalidDegree {
            degree,
            point_count,
        } => (17, [u(degree), u(point_count), 0.0, 0.0]),
        E::KnotCount {
            len,
            point_count,
            degree,
        } => (18, [u(len), u(point_count), u(degree), 0.0]),
        E::TooFewKnots { len, degree } => (19, [u(len), u(degree), 0.0, 0.0]),
        E::InvalidKnot { index, value } => (20, [u(index), value, 0.0, 0.0]),
        E::DecreasingKnots {
            index,
            value,
            previous,
        } => (21, [u(index), value, previous, 0.0]),
        E::KnotMultiplicityTooHigh {
            index,
            value,
            degree,
        } => (22, [u(index), value, u(degree), 0.0]),
        E::EmptyDomain {
            degree,
            point_count,
            value,
        } => (23, [u(degree), u(point_count), value, 0.0]),
        E::WeightCount { len, point_count } => (24, [u(len), u(point_count), 0.0, 0.0]),
        E::InvalidWeight { index, value } => (25, [u(index), value, 0.0, 0.0]),
        E::DerivativeOrderAboveDegree { order, degree } => {
            (26, [f64::from(order), u(degree), 0.0, 0.0])
        }
        E::DerivativeOverflow { order, u: at } => (27, [f64::from(order), at, 0.0, 0.0]),
        E::InsertionMultiplicity {
            u: at,
            multiplicity,
            degree,
        } => (28, [at, u(multiplicity), u(degree), 0.0]),
        E::BufferLength {
            name,
            len,
            expected,
        } => (29, [name_code(name), u(len), u(expected), 0.0]),
        E::TooFewDataPoints { count, minimum } => (30, [u(count), u(minimum), 0.0, 0.0]),
        E::InterpolatedPointTooLarge { index, axis, value } => {
            (31, [u(index), axis_code(axis), value, 0.0])
        }
    }
}

/// The status of a call on an empty slot: a bug of the caller, not of its data.
pub(crate) const NO_CURVE: i32 = 16;

/// The status of an operation of the uniform cubic curve called on a general one.
#[cfg(feature = "general")]
pub(crate) const NOT_UNIFORM: i32 = 254;

/// The codes of [`error_record`], one per variant of `CurveError`, ascending (a test checks
/// that every variant's code is here and nothing else is). Exported by `bs_error_codes` in the
/// package's module.
#[cfg(any(feature = "general", test))]
pub(crate) const CURVE_ERROR_CODES: [i32; 30] = [
    1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27,
    28, 29, 30, 31,
];

/// The statuses of the bindings' own failures, ascending: every status a call can return is 0,
/// one of [`CURVE_ERROR_CODES`] or one of these.
#[cfg(feature = "general")]
pub(crate) const BINDING_CODES: [i32; 3] = [NO_CURVE, NOT_UNIFORM, BUSY];
/// The statuses of the bindings' own failures, ascending: every status a call can return is 0,
/// one of [`CURVE_ERROR_CODES`] or one of these.
#[cfg(all(not(feature = "general"), test))]
pub(crate) const BINDING_CODES: [i32; 2] = [NO_CURVE, BUSY];

/// Why a call failed: the core refused its arguments, or the slot holds no curve.
pub(crate) enum Failure {
    Curve(CurveError),
    NoCurve,
    #[cfg(feature = "general")]
    NotUniform,
}

impl From<CurveError> for Failure {
    fn from(error: CurveError) -> Self {
        Failure::Curve(error)
    }
}

/// Runs `f`, writing its error (if any) into the result area; returns the status.
pub(crate) fn status(
    session: &mut Session,
    f: impl FnOnce(&mut Session) -> Result<(), Failure>,
) -> i32 {
    match f(session) {
        Ok(()) => 0,
        Err(Failure::NoCurve) => NO_CURVE,
        #[cfg(feature = "general")]
        Err(Failure::NotUniform) => NOT_UNIFORM,
        Err(Failure::Curve(error)) => {
            let (code, numbers) = error_record(&error);
            session.result[0] = f64::from(code);
            session.result[1..5].copy_from_slice(&numbers);
            session.result[5] = match error.kind() {
                ErrorKind::Type => 0.0,
                ErrorKind::Range => 1.0,
            };
            code
        }
    }
}

/// Runs `f` on the current slot's uniform cubic curve, writing its outputs into `result`.
pub(crate) fn on_curve(
    f: impl FnOnce(&UniformCubicBSpline, &mut [f64; RESULT_LEN]) -> Result<(), CurveError>,
) -> i32 {
    on_resident(|resident, result| match resident {
        Resident::Uniform(curve) => Ok(f(curve, result)?),
        #[cfg(feature = "general")]
        Resident::General(_) => Err(Failure::NotUniform),
    })
}

/// Runs `f` on the current slot's curve, whatever its kind.
pub(crate) fn on_resident(
    f: impl FnOnce(&Resident, &mut [f64; RESULT_LEN]) -> Result<(), Failure>,
) -> i32 {
    with_session(|s| {
        status(s, |s| {
            let resident = s.slots[s.current].as_ref().ok_or(Failure::NoCurve)?;
            f(resident, &mut s.result)
        })
    })
}

pub(crate) fn write_point(result: &mut [f64], at: usize, p: bspline_core::Point) {
    result[at] = p.x;
    result[at + 1] = p.y;
}

/// Allocates the staging area on first use (a constant initialiser cannot).
pub(crate) fn ensure_staging(session: &mut Session) {
    if session.staging.len() != STAGING_LEN {
        session.staging.resize(STAGING_LEN, 0.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use bspline_core::CurveError as E;

    /// One error of every variant of `CurveError`.
    fn one_of_each() -> Vec<CurveError> {
        let all = vec![
            E::TooFewPoints {
                count: 1,
                minimum: 4,
            },
            E::OddCoordinateCount { len: 3 },
            E::NonFiniteCoordinate {
                index: 0,
                axis: Axis::X,
            },
            E::CoordinateTooLarge {
                index: 0,
                axis: Axis::Y,
                value: 1e301,
            },
            E::ParameterOutOfDomain {
                name: "u",
                value: 2.0,
                min: 0.0,
                max: 1.0,
            },
            E::IndexOutOfRange {
                name: "i",
                index: 9,
                len: 4,
            },
            E::InvalidSampleCount { value: 0, max: 1 },
            E::InvalidDerivativeOrder { order: 4 },
            E::JoinOutOfRange {
                index: 9,
                segments: 1,
                closed: false,
            },
            E::TooManyPoints { count: 9, max: 1 },
            E::NotAnIndex {
                name: "i",
                value: 0.5,
            },
            E::InvalidBlendingOrder { order: 4 },
            E::InvalidPolygonSampleCount { value: 0, max: 1 },
            E::PolygonTooLarge {
                work: 2.0,
                max: 1.0,
            },
            E::OutOfMemory { bytes: 8 },
            E::InvalidDegree {
                degree: 0,
                point_count: 4,
            },
            E::KnotCount {
                len: 1,
                point_count: 4,
                degree: 3,
            },
            E::TooFewKnots { len: 1, degree: 3 },
            E::InvalidKnot {
                index: 0,
                value: f64::NAN,
            },
            E::DecreasingKnots {
                index: 1,
                value: 0.0,
                previous: 1.0,
            },
            E::KnotMultiplicityTooHigh {
                index: 0,
                value: 0.0,
                degree: 1,
            },
            E::EmptyDomain {
                degree: 1,
                point_count: 2,
                value: 0.0,
            },
            E::WeightCount {
                len: 1,
                point_count: 2,
            },
            E::InvalidWeight {
                index: 0,
                value: 0.0,
            },
            E::DerivativeOrderAboveDegree {
                order: 4,
                degree: 3,
            },
            E::DerivativeOverflow { order: 1, u: 0.0 },
            E::InsertionMultiplicity {
                u: 0.0,
                multiplicity: 3,
                degree: 3,
            },
            E::BufferLength {
                name: "out",
                len: 1,
                expected: 2,
            },
            E::TooFewDataPoints {
                count: 1,
                minimum: 2,
            },
            E::InterpolatedPointTooLarge {
                index: 0,
                axis: Axis::X,
                value: 1e301,
            },
        ];
        // A new variant fails to compile here (no wildcard): give it an example above, a code in
        // `error_record` and in `CURVE_ERROR_CODES`.
        for e in &all {
            match e {
                E::TooFewPoints { .. }
                | E::OddCoordinateCount { .. }
                | E::NonFiniteCoordinate { .. }
                | E::CoordinateTooLarge { .. }
                | E::ParameterOutOfDomain { .. }
                | E::IndexOutOfRange { .. }
                | E::InvalidSampleCount { .. }
                | E::InvalidDerivativeOrder { .. }
                | E::JoinOutOfRange { .. }
                | E::TooManyPoints { .. }
                | E::NotAnIndex { .. }
                | E::InvalidBlendingOrder { .. }
                | E::InvalidPolygonSampleCount { .. }
                | E::PolygonTooLarge { .. }
                | E::OutOfMemory { .. }
                | E::InvalidDegree { .. }
                | E::KnotCount { .. }
                | E::TooFewKnots { .. }
                | E::InvalidKnot { .. }
                | E::DecreasingKnots { .. }
                | E::KnotMultiplicityTooHigh { .. }
                | E::EmptyDomain { .. }
                | E::WeightCount { .. }
                | E::InvalidWeight { .. }
                | E::DerivativeOrderAboveDegree { .. }
                | E::DerivativeOverflow { .. }
                | E::InsertionMultiplicity { .. }
                | E::BufferLength { .. }
                | E::TooFewDataPoints { .. }
                | E::InterpolatedPointTooLarge { .. } => {}
            }
        }
        all
    }

    #[test]
    fn every_variant_has_its_own_listed_code() {
        let mut codes: Vec<i32> = one_of_each().iter().map(|e| error_record(e).0).collect();
        codes.sort_unstable();
        // One code per variant, and exactly the listed ones.
        assert_eq!(codes, CURVE_ERROR_CODES);
        for code in BINDING_CODES {
            assert!(!CURVE_ERROR_CODES.contains(&code), "{code}");
        }
        assert!(BINDING_CODES.windows(2).all(|w| w[0] < w[1]));
        assert!(1 + CURVE_ERROR_CODES.len() + BINDING_CODES.len() <= RESULT_LEN);
    }

    /// The argument names of `web/src/core/errors.ts` (its `NAMES` array, in order).
    fn typescript_names() -> Vec<String> {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../web/src/core/errors.ts");
        let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let start = text
            .find("const NAMES = [")
            .unwrap_or_else(|| panic!("{path}: no `const NAMES = [`"));
        let body = &text[start + "const NAMES = [".len()..];
        let body = &body[..body
            .find(']')
            .unwrap_or_else(|| panic!("{path}: unclosed NAMES"))];
        body.split(',')
            .map(str::trim)
            .filter(|s| !s.is_empty())
            .map(|s| {
                s.strip_prefix('"')
                    .and_then(|s| s.strip_suffix('"'))
                    .unwrap_or_else(|| panic!("{path}: NAMES entry {s} is not a \"string\""))
                    .to_string()
            })
            .collect()
    }

    #[test]
    fn the_name_table_is_the_typescript_one() {
        assert_eq!(
            typescript_names(),
            NAMES,
            "NAMES of session.rs and errors.ts differ"
        );
    }

    /// One error of every variant, and one more for each other branch of its wording (the
    /// minimum of `TooFewPoints`, a closed or open join, the three ways a degree or a weight is
    /// wrong, …). Integers and short decimals, so that Rust and JavaScript print them alike.
    fn wording_samples() -> Vec<CurveError> {
        let mut all = one_of_each();
        all.extend([
            E::TooFewPoints {
                count: 2,
                minimum: 3,
            },
            E::TooFewPoints {
                count: 1,
                minimum: 2,
            },
            E::TooFewPoints {
                count: 0,
                minimum: 1,
            },
            E::ParameterOutOfDomain {
                name: "t",
                value: -0.25,
                min: 0.0,
                max: 1.5,
            },
            E::ParameterOutOfDomain {
                name: "u",
                value: f64::NAN,
                min: 0.0,
                max: 3.0,
            },
            E::ParameterOutOfDomain {
                name: "scale",
                value: f64::INFINITY,
                min: -f64::MAX,
                max: f64::MAX,
            },
            E::IndexOutOfRange {
                name: "k",
                index: 5,
                len: 3,
            },
            E::InvalidSampleCount {
                value: 600_000,
                max: 4_000_000,
            },
            E::JoinOutOfRange {
                index: 7,
                segments: 4,
                closed: true,
            },
            E::JoinOutOfRange {
                index: 0,
                segments: 4,
                closed: false,
            },
            E::TooManyPoints {
                count: 1_000_001,
                max: 1_000_000,
            },
            E::NotAnIndex {
                name: "samples",
                value: -1.0,
            },
            E::NotAnIndex {
                name: "n",
                value: f64::NEG_INFINITY,
            },
            E::PolygonTooLarge {
                work: 3e9,
                max: 1e8,
            },
            E::InvalidDegree {
                degree: 33,
                point_count: 40,
            },
            E::InvalidDegree {
                degree: 3,
                point_count: 2,
            },
            E::InvalidKnot {
                index: 2,
                value: -1e301,
            },
            E::InvalidKnot {
                index: 3,
                value: f64::INFINITY,
            },
            E::InvalidWeight {
                index: 1,
                value: f64::NAN,
            },
            E::InvalidWeight {
                index: 2,
                value: -0.5,
            },
            E::InvalidWeight {
                index: 3,
                value: 1e101,
            },
            E::InvalidWeight {
                index: 4,
                value: 1e-101,
            },
            E::DerivativeOverflow { order: 2, u: 0.125 },
            E::TooFewDataPoints {
                count: 2,
                minimum: 3,
            },
            E::NonFiniteCoordinate {
                index: 12,
                axis: Axis::Y,
            },
        ]);
        all
    }

    /// A record number in JSON: non-finite ones as the strings `"NaN"`, `"Infinity"`,
    /// `"-Infinity"` (JSON has no such numbers; the Vitest test reads them back with `Number`).
    fn json_number(v: f64) -> serde_json::Value {
        if v.is_finite() {
            serde_json::json!(v)
        } else {
            serde_json::json!(if v.is_nan() {
                "NaN"
            } else if v > 0.0 {
                "Infinity"
            } else {
                "-Infinity"
            })
        }
    }

    /// `web/test/core/error-wording.json`: each sample's record as the bindings write it
    /// (`[code, …numbers, kind]`) and its `Display` text. `web/test/core/error-wording.test.ts`
    /// checks that `coreError` in `web/src/core/errors.ts` words every record the same.
    #[test]
    fn the_wording_file_is_current() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../web/test/core/error-wording.json"
        );
        let rows: Vec<serde_json::Value> = wording_samples()
            .iter()
            .map(|error| {
                let (code, numbers) = error_record(error);
                let kind = match error.kind() {
                    ErrorKind::Type => 0.0,
                    ErrorKind::Range => 1.0,
                };
                let mut record = vec![serde_json::json!(code)];
                record.extend(numbers.iter().map(|&v| json_number(v)));
                record.push(serde_json::json!(kind));
                serde_json::json!({ "code": code, "record": record, "rust": error.to_string() })
            })
            .collect();
        let text = serde_json::to_string_pretty(&rows).expect("serialisable") + "\n";
        if std::env::var_os("UPDATE_WORDING").is_some() {
            std::fs::write(path, &text).unwrap_or_else(|e| panic!("{path}: {e}"));
            return;
        }
        let committed = std::fs::read_to_string(path).unwrap_or_default();
        assert!(
            committed == text,
            "{path} is not what the core's messages give; regenerate it with \
             `UPDATE_WORDING=1 cargo test -p bspline-wasm` and run \
             `npx vitest run web/test/core/error-wording.test.ts`"
        );
    }

    #[test]
    fn names_code_their_position() {
        for (code, name) in NAMES.iter().enumerate() {
            assert_eq!(name_code(name), code as f64);
        }
        assert_eq!(name_code("unknown"), NAMES.len() as f64);
    }
}
