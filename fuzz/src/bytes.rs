//! The fuzzer's bytes read as the values of a call: small counts, choices, and reals that a
//! hostile host would pass (the extremes of f64, NaN, signed zeros) as often as raw bit
//! patterns. Every read past the end gives `None`, which ends the sequence.

/// Reals a hostile host tries, chosen by one byte: extremes, non-finite values, zeros, and a
/// few in the models' own ranges so that sequences also reach the physics.
pub const HOSTILE: [f64; 24] = [
    0.0,
    -0.0,
    f64::MIN_POSITIVE,
    5e-324,
    1e-300,
    1e-12,
    1e-6,
    1e-4,
    1e-3,
    0.01,
    0.1,
    0.5,
    1.0,
    -1.0,
    2.2,
    3.1,
    45.0,
    60.0,
    1e6,
    1e300,
    f64::MAX,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NAN,
];

/// A cursor over the fuzzer's bytes.
pub struct Bytes<'a> {
    data: &'a [u8],
}

impl<'a> Bytes<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Bytes { data }
    }

    /// The next byte.
    pub fn byte(&mut self) -> Option<u8> {
        let (&b, rest) = self.data.split_first()?;
        self.data = rest;
        Some(b)
    }

    /// A number below `n` (n >= 1), from one byte.
    pub fn below(&mut self, n: usize) -> Option<usize> {
        Some(self.byte()? as usize % n.max(1))
    }

    /// A yes or no.
    pub fn flag(&mut self) -> Option<bool> {
        Some(self.byte()? & 1 == 1)
    }

    /// A real: one of [`HOSTILE`], or (for a first byte past them) the next 8 bytes' bits.
    pub fn real(&mut self) -> Option<f64> {
        let b = self.byte()? as usize;
        if b < HOSTILE.len() * 8 {
            return Some(HOSTILE[b % HOSTILE.len()]);
        }
        let raw: [u8; 8] = self.data.get(..8)?.try_into().ok()?;
        self.data = &self.data[8..];
        Some(f64::from_le_bytes(raw))
    }

    /// `n` reals.
    pub fn reals(&mut self, n: usize) -> Option<Vec<f64>> {
        (0..n).map(|_| self.real()).collect()
    }

    /// The bytes left.
    pub fn rest(&mut self) -> &'a [u8] {
        std::mem::take(&mut self.data)
    }
}
