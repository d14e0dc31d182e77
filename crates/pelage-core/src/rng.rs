//! A small seeded generator (SplitMix64): deterministic across platforms and dependency-free.

/// A small deterministic random generator (SplitMix64): the same seed, the same fur.
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    /// A generator started at `seed`.
    pub fn new(seed: u64) -> Rng {
        Rng(seed ^ 0x5EED_F0F0_1234_ABCD)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn next_f32(&mut self) -> f32 {
        (self.next_u64() >> 40) as f32 / (1u64 << 24) as f32
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.next_f32()
    }
}

/// A hash of integer lattice coordinates to [0, 1), for noise that needs no state.
pub fn hash2(x: i32, y: i32, seed: u64) -> f32 {
    let mut r =
        Rng::new(seed ^ ((x as u32 as u64) << 32 | y as u32 as u64).wrapping_mul(0x2545_F491_4F6C_DD1D));
    r.next_f32()
}
