//! What the fuzz targets share: turning the fuzzer's bytes into hostile arguments, and the
//! invariants every result must keep (no panic is checked by libFuzzer itself).
//!
//! Numbers come from a mix of the boundary values that matter here (NaN, ±∞, ±f64::MAX, ±1e308,
//! the coordinate bound 1e300 and its neighbours, −0, subnormals, index and count limits) and
//! arbitrary bit patterns, so that a few bytes reach every branch of the checks.

use bspline_core::{Point, MAX_ABS_COORDINATE, MAX_POINT_COUNT, MAX_SAMPLE_POINTS};

/// The largest index the wasm bindings accept from a JavaScript number, `u32::MAX`, and so a
/// boundary worth trying.
const MAX_INDEX: f64 = u32::MAX as f64;
use libfuzzer_sys::arbitrary::Unstructured;

/// The largest number of points a target builds (the fuzzer's inputs are a few KiB anyway).
pub const MAX_FUZZ_POINTS: usize = 300;

/// The most numbers one `…_into` call may write, so that one input stays fast.
pub const MAX_OUT: usize = 2048;

/// Boundary values of `f64` for coordinates, parameters, scales and indices.
const SPECIAL: [f64; 34] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MAX,
    -f64::MAX,
    1e308,
    -1e308,
    MAX_ABS_COORDINATE,
    -MAX_ABS_COORDINATE,
    1.000_000_000_000_000_2e300,
    -1.000_000_000_000_000_2e300,
    9.999_999_999_999_999e299,
    0.0,
    -0.0,
    f64::MIN_POSITIVE,
    -f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    1.0,
    -1.0,
    0.5,
    1.0 - f64::EPSILON / 2.0,
    1.0 + f64::EPSILON,
    3.0,
    1e-300,
    1e9,
    -1e9,
    9_007_199_254_740_992.0,
    MAX_INDEX,
    MAX_INDEX + 1.0,
    MAX_SAMPLE_POINTS as f64,
    MAX_POINT_COUNT as f64,
    1e12,
    0.1,
];

/// Hostile arguments read from the fuzzer's bytes; once the bytes run out every reader returns
/// a fixed value (libFuzzer shortens and mutates inputs, so that is common and fine).
pub struct Input<'a> {
    u: Unstructured<'a>,
}

impl<'a> Input<'a> {
    /// Reads from `data`.
    pub fn new(data: &'a [u8]) -> Self {
        Input {
            u: Unstructured::new(data),
        }
    }

    /// `true` once every byte was read.
    pub fn is_empty(&self) -> bool {
        self.u.is_empty()
    }

    /// A byte.
    pub fn byte(&mut self) -> u8 {
        self.u.arbitrary().unwrap_or(0)
    }

    /// A boolean.
    pub fn bool(&mut self) -> bool {
        self.byte() & 1 == 1
    }

    /// Any `f64`: a boundary value, a small number, or raw bits (NaN payloads included).
    pub fn f64(&mut self) -> f64 {
        match self.byte() % 4 {
            0 => SPECIAL[usize::from(self.byte()) % SPECIAL.len()],
            1 => f64::from(self.byte() as i8) / 8.0,
            2 => f64::from(self.u.arbitrary::<i32>().unwrap_or(0)),
            _ => f64::from_bits(self.u.arbitrary().unwrap_or(0)),
        }
    }

    /// A coordinate: mostly accepted values of every magnitude, sometimes any `f64`.
    pub fn coordinate(&mut self) -> f64 {
        match self.byte() % 8 {
            0 => self.f64(),
            1 => {
                let unit = f64::from(self.u.arbitrary::<i16>().unwrap_or(0)) / 32768.0;
                unit * MAX_ABS_COORDINATE
            }
            2 => 1e12 + f64::from(self.byte()) * 1e-3,
            _ => f64::from(self.u.arbitrary::<i16>().unwrap_or(0)) / 64.0,
        }
    }

    /// A point made of two [`coordinate`](Self::coordinate)s.
    pub fn point(&mut self) -> Point {
        Point::new(self.coordinate(), self.coordinate())
    }

    /// Interleaved coordinates of up to [`MAX_FUZZ_POINTS`] points, sometimes of odd length.
    pub fn coords(&mut self) -> Vec<f64> {
        let points = usize::from(self.byte()) % (MAX_FUZZ_POINTS + 1);
        let mut coords: Vec<f64> = (0..2 * points).map(|_| self.coordinate()).collect();
        if self.byte().is_multiple_of(16) {
            coords.push(self.coordinate());
        }
        coords
    }

    /// A parameter for a domain `[0, max]`: the ends, knots, values just outside, or any `f64`.
    pub fn parameter(&mut self, max: f64) -> f64 {
        match self.byte() % 6 {
            0 => self.f64(),
            1 => 0.0,
            2 => max,
            3 => f64::from(self.byte()).min(max),
            4 => max * (1.0 + f64::EPSILON),
            _ => max * f64::from(self.u.arbitrary::<u16>().unwrap_or(0)) / 65535.0,
        }
    }

    /// An index or count for something of length `len`: inside, at the end, just past it, or
    /// huge.
    pub fn index(&mut self, len: usize) -> usize {
        match self.byte() % 8 {
            0 => usize::MAX,
            1 => len,
            2 => len.saturating_add(1),
            3 => self.u.arbitrary().unwrap_or(0),
            4 => usize::from(self.byte()),
            _ => usize::from(self.u.arbitrary::<u16>().unwrap_or(0)) % len.max(1),
        }
    }

    /// A samples-per-segment value: small ones, limits and huge ones.
    pub fn per_segment(&mut self) -> usize {
        match self.byte() % 6 {
            0 => 0,
            1 => MAX_SAMPLE_POINTS,
            2 => self.u.arbitrary().unwrap_or(0),
            3 => usize::from(self.u.arbitrary::<u16>().unwrap_or(0)),
            _ => usize::from(self.byte() % 40),
        }
    }

    /// A buffer of up to [`MAX_OUT`] numbers, filled with NaN so that an unwritten entry that is
    /// reported as written shows up as non-finite.
    pub fn buffer(&mut self) -> Vec<f64> {
        let len = usize::from(self.u.arbitrary::<u16>().unwrap_or(0)) % (MAX_OUT + 1);
        vec![f64::NAN; len]
    }
}

/// Panics unless every number is finite.
#[track_caller]
pub fn assert_finite(values: &[f64], what: &str) {
    if let Some((i, v)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        panic!("{what}: entry {i} = {v} is not finite");
    }
}

/// Panics unless the point is finite.
#[track_caller]
pub fn assert_finite_point(p: Point, what: &str) {
    assert!(p.is_finite(), "{what}: {p:?} is not finite");
}

/// Formats an error (its `Display` must never panic) and checks it is not empty.
pub fn describe(error: &bspline_core::CurveError) {
    let text = error.to_string();
    assert!(!text.is_empty(), "{error:?} has an empty message");
    let _ = error.kind();
}
