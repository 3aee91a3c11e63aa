//! A stable hash of an image's pixels, for snapshots and the figure manifest.

/// FNV-1a, 64 bits: tiny, fast, and the same everywhere.
#[derive(Clone, Copy, Debug)]
pub struct Fnv1a64(u64);

impl Fnv1a64 {
    const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
    const PRIME: u64 = 0x0000_0100_0000_01b3;

    /// The hash of nothing.
    pub fn new() -> Self {
        Fnv1a64(Self::OFFSET)
    }

    /// Adds bytes to the hash.
    pub fn write(&mut self, bytes: &[u8]) {
        for &byte in bytes {
            self.0 = (self.0 ^ u64::from(byte)).wrapping_mul(Self::PRIME);
        }
    }

    /// The hash so far.
    pub fn finish(&self) -> u64 {
        self.0
    }
}

impl Default for Fnv1a64 {
    fn default() -> Self {
        Self::new()
    }
}

/// The hash of an 8-bit RGB image: its width and height (little-endian u32) then
/// its bytes, written as `fnv1a64:` and 16 hex digits.
pub fn pixel_hash(width: u32, height: u32, rgb8: &[u8]) -> String {
    let mut hash = Fnv1a64::new();
    hash.write(&width.to_le_bytes());
    hash.write(&height.to_le_bytes());
    hash.write(rgb8);
    format!("fnv1a64:{:016x}", hash.finish())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a64_matches_the_published_test_vectors() {
        // From the FNV reference test suite (Landon Curt Noll).
        let cases: [(&[u8], u64); 3] = [
            (b"", 0xcbf29ce484222325),
            (b"a", 0xaf63dc4c8601ec8c),
            (b"foobar", 0x85944171f73967e8),
        ];
        for (input, expected) in cases {
            let mut hash = Fnv1a64::new();
            hash.write(input);
            assert_eq!(hash.finish(), expected, "input {input:?}");
        }
    }

    #[test]
    fn a_known_buffer_gives_a_known_hash() {
        // A 2 x 1 image: one red pixel, one white. The value was computed
        // independently (Python) over 02 00 00 00 01 00 00 00 ff 00 00 ff ff ff.
        let rgb8 = [255, 0, 0, 255, 255, 255];
        assert_eq!(pixel_hash(2, 1, &rgb8), "fnv1a64:99538d38ad70ec4a");
    }

    #[test]
    fn the_size_is_part_of_the_hash() {
        let rgb8 = [0u8; 12];
        assert_ne!(pixel_hash(4, 1, &rgb8), pixel_hash(2, 2, &rgb8));
    }
}
