//! Input decoding shared by the fuzz targets: raw bytes to f64 without parsing, so every bit
//! pattern — NaN payloads, ±∞, subnormals, −0.0, 1e±308 — reaches the library.

/// Each 8-byte chunk as a little-endian f64 (a trailing partial chunk is dropped), at most
/// `max` values.
pub fn f64s(bytes: &[u8], max: usize) -> Vec<f64> {
    bytes
        .chunks_exact(8)
        .take(max)
        .map(|c| f64::from_le_bytes(c.try_into().expect("8-byte chunk")))
        .collect()
}

/// Splits decoded values in two at the position given by the first byte.
pub fn split(bytes: &[u8], max: usize) -> (Vec<f64>, Vec<f64>) {
    let (&head, rest) = bytes.split_first().unwrap_or((&0, &[]));
    let v = f64s(rest, max);
    let k = if v.is_empty() {
        0
    } else {
        usize::from(head) % (v.len() + 1)
    };
    let (a, b) = v.split_at(k);
    (a.to_vec(), b.to_vec())
}

/// Panics (a fuzz finding) if a promised-finite value is not finite.
pub fn assert_finite(what: &str, v: impl IntoIterator<Item = f64>) {
    for x in v {
        assert!(
            x.is_finite(),
            "{what}: non-finite value {x} in an Ok result"
        );
    }
}
