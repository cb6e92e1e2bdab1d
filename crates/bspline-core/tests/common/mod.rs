//! What the integration tests share: the helpers of `src/test_util.rs` (tolerances, proptest
//! strategies, the Cox–de Boor reference), included from that same file so that they exist once
//! for unit and integration tests, and a tiny JSON reader for the committed fixtures.
//!
//! The JSON reader handles objects, arrays, numbers, strings without escapes beyond `\"` and
//! `\\`, `true`, `false`, `null`, so the tests need no dependency. Numbers are parsed by
//! `str::parse::<f64>`, which reads Python's shortest round-trip `repr` back to the same `f64`.

#![allow(dead_code, unused_imports)] // each test binary uses part of it

use std::collections::BTreeMap;

pub use bspline_core::{CurveError, Point, UniformCubicBSpline};

#[path = "../../src/test_util.rs"]
mod test_util;

pub use test_util::*;

/// A parsed JSON value.
#[derive(Clone, Debug, PartialEq)]
pub enum Json {
    Null,
    Bool(bool),
    Number(f64),
    String(String),
    Array(Vec<Json>),
    Object(BTreeMap<String, Json>),
}

impl Json {
    /// Parses a whole document.
    pub fn parse(text: &str) -> Result<Json, String> {
        let mut p = Parser {
            bytes: text.as_bytes(),
            pos: 0,
        };
        let v = p.value()?;
        p.ws();
        if p.pos != p.bytes.len() {
            return Err(format!("trailing characters at {}", p.pos));
        }
        Ok(v)
    }

    /// The member `key` of an object (panics with the key if absent: a broken fixture).
    pub fn get(&self, key: &str) -> &Json {
        match self {
            Json::Object(m) => m
                .get(key)
                .unwrap_or_else(|| panic!("fixture: missing key {key:?}")),
            _ => panic!("fixture: {key:?} looked up in a non-object"),
        }
    }

    /// The member `key`, or `None` if absent or `null`.
    pub fn opt(&self, key: &str) -> Option<&Json> {
        match self {
            Json::Object(m) => m.get(key).filter(|v| **v != Json::Null),
            _ => None,
        }
    }

    pub fn f64(&self) -> f64 {
        match self {
            Json::Number(v) => *v,
            other => panic!("fixture: expected a number, got {other:?}"),
        }
    }

    pub fn usize(&self) -> usize {
        let v = self.f64();
        assert!(
            v >= 0.0 && v.fract() == 0.0,
            "fixture: expected an index, got {v}"
        );
        v as usize
    }

    pub fn bool(&self) -> bool {
        match self {
            Json::Bool(b) => *b,
            other => panic!("fixture: expected a boolean, got {other:?}"),
        }
    }

    pub fn str(&self) -> &str {
        match self {
            Json::String(s) => s,
            other => panic!("fixture: expected a string, got {other:?}"),
        }
    }

    pub fn array(&self) -> &[Json] {
        match self {
            Json::Array(a) => a,
            other => panic!("fixture: expected an array, got {other:?}"),
        }
    }

    pub fn f64s(&self) -> Vec<f64> {
        self.array().iter().map(Json::f64).collect()
    }

    pub fn usizes(&self) -> Vec<usize> {
        self.array().iter().map(Json::usize).collect()
    }
}

struct Parser<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl Parser<'_> {
    fn ws(&mut self) {
        while self.pos < self.bytes.len() && self.bytes[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
    }

    fn peek(&self) -> Option<u8> {
        self.bytes.get(self.pos).copied()
    }

    fn expect(&mut self, b: u8) -> Result<(), String> {
        self.ws();
        if self.peek() == Some(b) {
            self.pos += 1;
            Ok(())
        } else {
            Err(format!("expected {:?} at {}", b as char, self.pos))
        }
    }

    fn literal(&mut self, word: &str, value: Json) -> Result<Json, String> {
        if self.bytes[self.pos..].starts_with(word.as_bytes()) {
            self.pos += word.len();
            Ok(value)
        } else {
            Err(format!("bad literal at {}", self.pos))
        }
    }

    fn value(&mut self) -> Result<Json, String> {
        self.ws();
        match self.peek() {
            Some(b'{') => self.object(),
            Some(b'[') => self.array(),
            Some(b'"') => self.string().map(Json::String),
            Some(b't') => self.literal("true", Json::Bool(true)),
            Some(b'f') => self.literal("false", Json::Bool(false)),
            Some(b'n') => self.literal("null", Json::Null),
            Some(_) => self.number(),
            None => Err("unexpected end".to_string()),
        }
    }

    fn object(&mut self) -> Result<Json, String> {
        self.expect(b'{')?;
        let mut map = BTreeMap::new();
        self.ws();
        if self.peek() == Some(b'}') {
            self.pos += 1;
            return Ok(Json::Object(map));
        }
        loop {
            self.ws();
            let key = self.string()?;
            self.expect(b':')?;
            let value = self.value()?;
            map.insert(key, value);
            self.ws();
            match self.peek() {
                Some(b',') => self.pos += 1,
                Some(b'}') => {
                    self.pos += 1;
                    return Ok(Json::Object(map));
                }
                _ => return Err(format!("expected , or }} at {}", self.pos)),
            }
        }
    }

    fn array(&mut self) -> Result<Json, String> {
        self.expect(b'[')?;
        let mut items = Vec::new();
        self.ws();
        if self.peek() == Some(b']') {
            self.pos += 1;
            return Ok(Json::Array(items));
        }
        loop {
            items.push(self.value()?);
            self.ws();
            match self.peek() {
                Some(b',') => self.pos += 1,
                Some(b']') => {
                    self.pos += 1;
                    return Ok(Json::Array(items));
                }
                _ => return Err(format!("expected , or ] at {}", self.pos)),
            }
        }
    }

    fn string(&mut self) -> Result<String, String> {
        self.expect(b'"')?;
        let mut out = Vec::new();
        loop {
            match self.peek() {
                Some(b'"') => {
                    self.pos += 1;
                    return String::from_utf8(out).map_err(|e| e.to_string());
                }
                Some(b'\\') => {
                    let escaped = self.bytes.get(self.pos + 1).copied();
                    match escaped {
                        Some(c @ (b'"' | b'\\' | b'/')) => out.push(c),
                        _ => return Err(format!("unsupported escape at {}", self.pos)),
                    }
                    self.pos += 2;
                }
                Some(c) => {
                    out.push(c);
                    self.pos += 1;
                }
                None => return Err("unterminated string".to_string()),
            }
        }
    }

    fn number(&mut self) -> Result<Json, String> {
        let start = self.pos;
        while let Some(c) = self.peek() {
            if c.is_ascii_digit() || matches!(c, b'-' | b'+' | b'.' | b'e' | b'E') {
                self.pos += 1;
            } else {
                break;
            }
        }
        let text = std::str::from_utf8(&self.bytes[start..self.pos]).map_err(|e| e.to_string())?;
        text.parse::<f64>()
            .map(Json::Number)
            .map_err(|e| format!("bad number {text:?} at {start}: {e}"))
    }
}

/// Reads and parses `tests/fixtures/<name>`.
pub fn fixture(name: &str) -> Json {
    let path = format!("{}/tests/fixtures/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    Json::parse(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[test]
fn parses_the_subset() {
    let v = Json::parse(r#"{"a": [1, -2.5e-3, true, null], "b": "x\"y", "c": {}}"#);
    let v = v.unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(v.get("a").array()[1].f64(), -2.5e-3);
    assert_eq!(v.get("b").str(), "x\"y");
    assert!(v.opt("c").is_some() && v.get("a").array()[3] == Json::Null);
    assert!(Json::parse("[1,]").is_err());
    assert_eq!(Json::parse("0.1").map(|v| v.f64()), Ok(0.1));
}
