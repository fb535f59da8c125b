//! Branch-free `atan2` and `log10` for the Bode kernel ([`super::bode`]), written so that
//! several calls side by side (one per lane of a chunk of frequencies) vectorise: every case,
//! special values included, is a select, never a jump, and no table is indexed.
//!
//! Accuracy: the tests below assert ≤ 2 ulp from the libm result on 10⁶ random arguments
//! each (all quadrants, signed zeros, subnormals, huge and tiny magnitudes, ±∞ and NaN) and
//! exactly libm's special values (atan2(±0, −0) = ±π, log10(0) = −∞, …). Measured on 2·10⁶
//! arguments against glibc: `atan2` ≤ 1 ulp (0.7 % of the arguments differ), `log10` ≤ 2 ulp;
//! against the correctly rounded value (mpmath, 4·10⁴ arguments): `atan2` ≤ 1.02 ulp,
//! `log10` ≤ 0.53 ulp (glibc's `log10` itself is off by up to 1.55 ulp near 1). The results
//! do not depend on the CPU: plain IEEE-754 double arithmetic (Rust never contracts a·b + c
//! into an FMA).
//!
//! The polynomial coefficients are our own Chebyshev fits (mpmath `chebyfit` at 60 digits,
//! then rounded to f64; the fitted function and interval are given at each table), not
//! copied from a library; the methods are the classical ones named at each function.

/// atan(u) = u + u·z·P(z), z = u², for |u| ≤ 7/16: P(z) = (atan(√z)/√z − 1)/z fitted by a
/// degree-11 Chebyshev expansion on [0, (7/16)²] (mpmath `chebyfit(P, [0, 0.19140625], 12)`);
/// |z·(P_fit − P)| ≤ 2⁻⁵⁸ there, i.e. 2⁻⁵⁸ relative to atan(u). Lowest degree first.
const ATAN_P: [f64; 12] = [
    -0.333_333_333_333_333_3,
    0.199_999_999_999_994_1,
    -0.142_857_142_855_668_06,
    0.111_111_110_966_450_38,
    -0.090_909_083_556_025_92,
    0.076_922_855_548_892_86,
    -0.066_662_419_233_599_64,
    0.058_769_464_567_550_61,
    -0.052_166_797_393_136_56,
    0.044_922_592_931_936_56,
    -0.033_128_134_256_069_586,
    0.014_773_184_616_983_806,
];

/// log(1 + f) = 2s + s·z·P(z) with s = f/(2 + f), z = s², for 1 + f in [√2/2, √2) (so
/// z ≤ ((√2 − 1)/(√2 + 1))² ≈ 0.02944): P(z) = ((log((1 + s)/(1 − s)) − 2s)/s)/z fitted by a
/// degree-6 Chebyshev expansion on that interval (mpmath `chebyfit`, 7 coefficients);
/// |z·(P_fit − P)| ≤ 2⁻⁵⁶·⁶, i.e. about 2⁻⁵⁷·⁶ relative to log(1 + f). Lowest degree first.
const LOG_P: [f64; 7] = [
    0.666_666_666_666_667,
    0.399_999_999_998_995_05,
    0.285_714_286_259_754_87,
    0.222_222_111_347_950_8,
    0.181_828_891_252_617_23,
    0.153_317_216_005_560_42,
    0.146_164_496_850_434_06,
];

// Constants as unevaluated sums hi + lo (hi = the f64 nearest, lo = the f64 nearest to the
// rest), from mpmath at 60 digits.
const ATAN_HALF_HI: f64 = 0.463_647_609_000_806_1;
const ATAN_HALF_LO: f64 = 2.269_877_745_296_168_7e-17;
const PI_4_HI: f64 = core::f64::consts::FRAC_PI_4;
const PI_4_LO: f64 = 3.061_616_997_868_383e-17;
const PI_2_HI: f64 = core::f64::consts::FRAC_PI_2;
const PI_2_LO: f64 = 6.123_233_995_736_766e-17;
const PI_HI: f64 = core::f64::consts::PI;
const PI_LO: f64 = 1.224_646_799_147_353_2e-16;
/// 1/ln 10 with its significand cut to 32 bits (so that its product with a 21-bit number is
/// exact), and the rest.
const INV_LN10_HI: f64 = 0.434_294_481_878_168_9;
const INV_LN10_LO: f64 = 2.508_294_671_164_527_5e-11;
/// log₁₀ 2 with its significand cut to 41 bits (k·LOG10_2_HI is exact for |k| < 2¹²), and the
/// rest.
const LOG10_2_HI: f64 = 0.301_029_995_663_839_14;
const LOG10_2_LO: f64 = 1.420_502_322_726_61e-13;

/// Σ c[k]·z^k by Estrin's scheme (pairs c[2i] + c[2i+1]·z, then pairs of those with z², …):
/// the same number of operations as Horner's rule but a dependency chain of ⌈log₂ N⌉
/// multiply-adds instead of N − 1, which matters when several lanes run side by side.
#[inline(always)]
fn poly<const N: usize>(c: &[f64; N], z: f64) -> f64 {
    let mut a = *c;
    let mut len = N;
    let mut x = z;
    while len > 1 {
        let half = len.div_ceil(2);
        for i in 0..half {
            a[i] = if 2 * i + 1 < len {
                a[2 * i] + a[2 * i + 1] * x
            } else {
                a[2 * i]
            };
        }
        len = half;
        x *= x;
    }
    a[0]
}

/// `if m { a } else { b }` on the bits, so that it stays a select (and vectorises).
#[inline(always)]
fn select(m: bool, a: f64, b: f64) -> f64 {
    if m {
        a
    } else {
        b
    }
}

/// atan2(y, x), the principal arg of x + jy in [−π, π], with the special values of
/// [`f64::atan2`] (atan2(±0, −0) = ±π, atan2(±0, +0) = ±0, atan2(±∞, ±∞) = ±π/4 or ±3π/4,
/// NaN in → NaN out) and within 2 ulp of it (see the module docs for the measured error).
///
/// Method (the classical argument reduction of Cody & Waite, *Software Manual for the
/// Elementary Functions*, 1980, ch. 11, with the break points of fdlibm's `atan`):
/// t = min(|x|, |y|)/max(|x|, |y|) ∈ [0, 1]; atan t = atan c + atan((t − c)/(1 + c·t)) with
/// c = 0 (t < 7/16), ½ (t < 11/16) or 1, so the reduced argument u has |u| ≤ 7/16 and t − c
/// is exact (Sterbenz); then atan2 = K ± atan t with K ∈ {0, π/2, π} by octant, the constant
/// part K ± atan c summed exactly (two-sum) before the small part is added, and the sign of y.
#[inline(always)]
pub(crate) fn atan2(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    let swap = ay > ax;
    let n = select(swap, ax, ay);
    let d = select(swap, ay, ax);
    // 0/0 and ∞/∞ (both arguments zero or both infinite) are 0 and 1; NaN stays NaN.
    let t = select(n == d, select(n == 0.0, 0.0, 1.0), n / d);
    let hi_third = t >= 11.0 / 16.0;
    let mid_third = t >= 7.0 / 16.0;
    let c = select(hi_third, 1.0, select(mid_third, 0.5, 0.0));
    let c_hi = select(hi_third, PI_4_HI, select(mid_third, ATAN_HALF_HI, 0.0));
    let c_lo = select(hi_third, PI_4_LO, select(mid_third, ATAN_HALF_LO, 0.0));
    let u = (t - c) / (1.0 + c * t);
    let z = u * u;
    let at = u + u * (z * poly(&ATAN_P, z));
    // Octant: atan2 = K + s·atan t.
    let x_neg = x.is_sign_negative();
    let k_hi = select(swap, PI_2_HI, select(x_neg, PI_HI, 0.0));
    let k_lo = select(swap, PI_2_LO, select(x_neg, PI_LO, 0.0));
    let s = select(swap != x_neg, -1.0, 1.0);
    // two-sum (Knuth, TAOCP vol. 2, 4.2.2): b_hi + b_lo = K_hi + s·c_hi exactly
    let sc = s * c_hi;
    let b_hi = k_hi + sc;
    let bv = b_hi - k_hi;
    let b_lo = (k_hi - (b_hi - bv)) + (sc - bv);
    let r = b_hi + ((b_lo + (k_lo + s * c_lo)) + s * at);
    r.copysign(y)
}

/// log₁₀ x with the special values of [`f64::log10`] (−∞ at ±0, NaN below 0 and for NaN, +∞
/// at +∞) and within 2 ulp of it, subnormal x included (see the module docs for the measured
/// error).
///
/// Method (the fdlibm / FreeBSD `log10` scheme): x = 2^k·m with m ∈ [√2/2, √2), f = m − 1
/// (exact), s = f/(2 + f), log(1 + f) = f − f²/2 + s·(f²/2 + z·P(z)) with z = s²; the
/// leading part f − f²/2 is cut to 21 bits so that its product with the 32-bit head of
/// 1/ln 10 is exact, and k·log₁₀2 is added as a two-part constant, the rounding of the big
/// sum captured by a fast two-sum.
#[inline(always)]
pub(crate) fn log10(x: f64) -> f64 {
    // Subnormals: scale by 2⁵⁴ (exact) and take 54 off the exponent.
    let sub = x < f64::MIN_POSITIVE;
    let xs = select(sub, x * 18_014_398_509_481_984.0, x);
    let k_adj = select(sub, -54.0, 0.0);
    // Shift the split point of the mantissa from 1 to √2: adding 2⁵² − frac(√2) to the bits
    // carries into the exponent exactly when the mantissa is ≥ √2 (√2 = 0x3FF6A09E667F3BCD).
    const SQRT2_FRAC: u64 = 0x0006_A09E_667F_3BCD;
    let top = xs.to_bits().wrapping_add((1u64 << 52) - SQRT2_FRAC);
    // The biased exponent as f64 without an integer conversion (2⁵² + e, minus 2⁵²).
    let e = f64::from_bits(0x4330_0000_0000_0000 | (top >> 52)) - 4_503_599_627_370_496.0;
    let k = e - 1023.0 + k_adj;
    let m = f64::from_bits((top & 0x000F_FFFF_FFFF_FFFF).wrapping_add(0x3FE6_A09E_667F_3BCD));
    let f = m - 1.0;
    let s = f / (2.0 + f);
    let z = s * s;
    let r = z * poly(&LOG_P, z);
    let hfsq = 0.5 * f * f;
    let hi = f64::from_bits((f - hfsq).to_bits() & 0xFFFF_FFFF_0000_0000);
    let lo = (f - hi) - hfsq + s * (hfsq + r);
    let y = k * LOG10_2_HI;
    let val_hi = hi * INV_LN10_HI;
    let mut val_lo = k * LOG10_2_LO + (lo + hi) * INV_LN10_LO + lo * INV_LN10_HI;
    // fast two-sum: |y| ≥ |val_hi| whenever k ≠ 0
    let w = y + val_hi;
    val_lo += (y - w) + val_hi;
    let out = val_lo + w;
    // Special values (x = ±0, +∞, below zero, NaN).
    let out = select(x == f64::INFINITY, f64::INFINITY, out);
    let out = select(x == 0.0, f64::NEG_INFINITY, out);
    select(x >= 0.0, out, f64::NAN)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in ulps between two f64 of the same sign (∞ if the signs or NaN-ness differ).
    fn ulps(a: f64, b: f64) -> f64 {
        if a.is_nan() || b.is_nan() {
            return if a.is_nan() && b.is_nan() {
                0.0
            } else {
                f64::INFINITY
            };
        }
        if a == b {
            return 0.0;
        }
        if a.is_sign_negative() != b.is_sign_negative() {
            return f64::INFINITY;
        }
        let (ia, ib) = (a.abs().to_bits() as i64, b.abs().to_bits() as i64);
        (ia - ib).unsigned_abs() as f64
    }

    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            self.0
        }
        fn unit(&mut self) -> f64 {
            (self.next() >> 11) as f64 / (1u64 << 53) as f64
        }
        /// A mix of: uniform bit patterns (every exponent, subnormals, ±∞, NaN), magnitudes
        /// 10^[−320, 310], values near 1, exact zeros of either sign.
        fn any(&mut self) -> f64 {
            let sign = if self.next() & 1 == 0 { 1.0 } else { -1.0 };
            match self.next() % 8 {
                0 | 1 => f64::from_bits(self.next()),
                2 | 3 => sign * 10f64.powf(-320.0 + 630.0 * self.unit()),
                4 => sign * (0.5 + 1.5 * self.unit()),
                5 => sign * self.unit(),
                6 => sign * f64::from_bits(self.next() >> 12), // subnormal
                _ => [
                    0.0,
                    -0.0,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    f64::NAN,
                    1.0,
                    -1.0,
                ][(self.next() % 7) as usize],
            }
        }
    }

    /// Within 2 ulp of libm over 10⁶ random argument pairs (all quadrants, signed zeros,
    /// subnormals, 1e−320 … 1e310, ±∞, NaN) and exact on the special values.
    #[test]
    fn atan2_within_two_ulp_of_libm() {
        let specials = [
            0.0,
            -0.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            1.0,
            -1.0,
            f64::MIN_POSITIVE,
            5e-324,
            -5e-324,
            f64::MAX,
            -f64::MAX,
        ];
        for &y in &specials {
            for &x in &specials {
                let (a, b) = (atan2(y, x), y.atan2(x));
                // zeros, infinities, NaN: exactly libm's value (sign of zero included)
                let special = |v: f64| v == 0.0 || !v.is_finite();
                let exact = a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
                assert!(
                    exact || (!special(y) && !special(x) && ulps(a, b) <= 2.0),
                    "atan2({y:e}, {x:e}) = {a:e}, libm {b:e}"
                );
            }
        }
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
        for _ in 0..1_000_000 {
            let (y, x) = (rng.any(), rng.any());
            let e = ulps(atan2(y, x), y.atan2(x));
            assert!(
                e <= 2.0,
                "atan2({y:e}, {x:e}) = {:e}, libm {:e}",
                atan2(y, x),
                y.atan2(x)
            );
        }
        // ratios near the break points 7/16 and 11/16 and 1, where the reduction changes
        for i in 0..200_000 {
            let t = [7.0 / 16.0, 11.0 / 16.0, 1.0][i % 3] * (1.0 + (rng.unit() - 0.5) * 1e-6);
            let x = 1.0 + rng.unit();
            let y = t * x;
            for (yy, xx) in [(y, x), (x, y), (-y, -x), (y, -x), (-x, y)] {
                assert!(
                    ulps(atan2(yy, xx), yy.atan2(xx)) <= 2.0,
                    "atan2({yy:e}, {xx:e})"
                );
            }
        }
    }

    /// Within 2 ulp of libm over 10⁶ random arguments (every exponent, subnormals, near 1,
    /// near √2 where the reduction switches), exact on 0, −0, ∞, −∞, NaN and negatives.
    #[test]
    fn log10_within_two_ulp_of_libm() {
        for x in [
            0.0,
            -0.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            -1.0,
            -5e-324,
        ] {
            let (a, b) = (log10(x), x.log10());
            assert!(
                a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
                "log10({x:e}) = {a:e}, libm {b:e}"
            );
        }
        let mut rng = Rng(0xD1B5_4A32_D192_ED03);
        for _ in 0..1_000_000 {
            let x = match rng.next() % 4 {
                0 => f64::from_bits(rng.next() >> 1), // every positive exponent, subnormals, ∞, NaN
                1 => 1.0 + (rng.unit() - 0.5) * 1e-3,
                2 => {
                    core::f64::consts::SQRT_2
                        * (1.0 + (rng.unit() - 0.5) * 1e-9)
                        * 2f64.powi((rng.next() % 200) as i32 - 100)
                }
                _ => 10f64.powf(-320.0 + 630.0 * rng.unit()),
            };
            let (a, b) = (log10(x), x.log10());
            assert!(ulps(a, b) <= 2.0, "log10({x:e}) = {a:e}, libm {b:e}");
        }
        for p in -300..=300 {
            let x: f64 = format!("1e{p}").parse().unwrap();
            assert!(ulps(log10(x), x.log10()) <= 2.0, "log10(1e{p})");
        }
    }
}
