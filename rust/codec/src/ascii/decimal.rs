//! Plain decimals (`-0.000120837285`, `12.5`, `3`) read to the nearest f32 through one exact f64
//! division, the numbers of nearly every vertex and UV line.
//!
//! fast-float's own shortcut (Clinger's, in f32) needs at most 7 significant digits, and the
//! shortest round-trip form of an f32 often has 8 or 9; past it comes the Eisel-Lemire
//! algorithm, whose 128-bit products WebAssembly has no instruction for. In f64 the shortcut
//! holds for up to 15 digits: the digits as an integer m < 2^53 and 10^k (k ≤ 22) are both
//! exact, so m / 10^k is the exact quotient correctly rounded to f64. Rounding that f64 to f32
//! again gives the correctly rounded f32 unless the f64 lies exactly on a midpoint between two
//! f32s (the exact quotient may then be on either side); those, numbers outside the normal f32
//! range and every other form (exponents, `inf`, `nan`, more digits) are left to fast-float, so
//! the result is fast-float's, bit for bit.

const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20,
    1e21, 1e22,
];

/// The f32 nearest `[-]digits[.digits]` at the start of `s` and the bytes it took, or `None`
/// when the text is not such a decimal or is one the shortcut cannot round surely.
#[inline]
pub fn plain_f32(s: &[u8]) -> Option<(f32, usize)> {
    let neg = s.first() == Some(&b'-');
    let mut p = usize::from(neg);
    let mut m: u64 = 0;
    let digits = take_digits(s, &mut p, &mut m);
    if digits == 0 {
        return None;
    }
    let mut k = 0usize;
    if s.get(p) == Some(&b'.') {
        p += 1;
        k = take_digits(s, &mut p, &mut m);
        if k == 0 {
            return None;
        }
    }
    // 19 digits cannot overflow a u64; exponents, hex and the like are fast-float's.
    if digits + k > 19 || k >= POW10.len() || m >= 1 << 53 || matches!(s.get(p), Some(b'e' | b'E' | b'x' | b'X' | b'i' | b'I' | b'n' | b'N')) {
        return None;
    }
    if m == 0 {
        return Some((if neg { -0.0 } else { 0.0 }, p));
    }
    let d = m as f64 / POW10[k];
    // Normal f32s only (subnormals have fewer bits); and not a midpoint between two f32s,
    // where the 29 bits below an f32's mantissa are exactly 1000…0.
    if !(f64::from(f32::MIN_POSITIVE)..=f64::from(f32::MAX)).contains(&d) || d.to_bits() & 0x1fff_ffff == 0x1000_0000 {
        return None;
    }
    let v = d as f32;
    Some((if neg { -v } else { v }, p))
}

/// Appends the digits at `s[*p..]` to `m` (wrapping: the caller refuses more than 19 digits)
/// and moves past them; how many there were.
#[inline]
fn take_digits(s: &[u8], p: &mut usize, m: &mut u64) -> usize {
    let start = *p;
    while let Some(&c) = s.get(*p).filter(|c| c.is_ascii_digit()) {
        *m = m.wrapping_mul(10).wrapping_add(u64::from(c - b'0'));
        *p += 1;
    }
    *p - start
}

/// MSVC's printf forms of the special values, which trueSpace (an MSVC program) writes for a
/// degenerate object's NaNs and infinities: `1.#INF00`, `-1.#IND00` (the indefinite NaN,
/// sign bit set), `1.#QNAN0`, `1.#SNAN0`, as `%f`, `%g` (`1.#INF`) or `%e` (`1.#INF00e+000`)
/// print them. The value and the bytes the form takes, or `None`.
pub fn msvc_special(s: &[u8]) -> Option<(f32, usize)> {
    let neg = s.first() == Some(&b'-');
    let p = usize::from(neg || s.first() == Some(&b'+'));
    let rest = s.get(p..)?.strip_prefix(b"1.#")?;
    let (bits, word) = [(0x7f80_0000u32, &b"INF"[..]), (0x7fc0_0000, b"IND"), (0x7fc0_0000, b"QNAN"), (0x7fa0_0000, b"SNAN")]
        .into_iter()
        .find(|(_, w)| rest.starts_with(w))?;
    let mut n = p + 3 + word.len();
    while s.get(n).is_some_and(u8::is_ascii_digit) {
        n += 1;
    }
    // `%e`: an exponent after the digits.
    if matches!(s.get(n), Some(b'e' | b'E')) && matches!(s.get(n + 1), Some(b'+' | b'-')) && s.get(n + 2).is_some_and(u8::is_ascii_digit) {
        n += 2;
        while s.get(n).is_some_and(u8::is_ascii_digit) {
            n += 1;
        }
    }
    Some((f32::from_bits(bits | if neg { 0x8000_0000 } else { 0 }), n))
}

/// Whether the shortcut, where it reads `s`, reads what fast-float reads (the fuzz check).
pub fn agrees_with_fast_float(s: &[u8]) -> bool {
    match plain_f32(s) {
        None => true,
        Some((v, n)) => matches!(fast_float2::parse_partial::<f32, _>(s), Ok((w, m)) if (w.to_bits(), m) == (v.to_bits(), n)),
    }
}

#[cfg(test)]
mod tests {
    use super::{msvc_special, plain_f32};

    #[test]
    fn msvc_forms_of_infinity_and_nan_read_as_those_values() {
        let bits = |s: &str| msvc_special(s.as_bytes()).map(|(v, n)| (v.to_bits(), n));
        assert_eq!(bits("1.#INF00 2"), Some((f32::INFINITY.to_bits(), 8)));
        assert_eq!(bits("-1.#INF"), Some((f32::NEG_INFINITY.to_bits(), 7)));
        assert_eq!(bits("-1.#IND00"), Some((0xffc0_0000, 9)));
        assert_eq!(bits("1.#QNAN0\n"), Some((0x7fc0_0000, 8)));
        assert_eq!(bits("1.#SNAN"), Some((0x7fa0_0000, 7)));
        assert_eq!(bits("1.#INF00e+000 "), Some((f32::INFINITY.to_bits(), 13)));
        assert_eq!(bits("1.#INF00e+"), Some((f32::INFINITY.to_bits(), 8)), "no exponent digits: not part of it");
        assert_eq!(bits("2.#INF"), None);
        assert_eq!(bits("1.#NAN"), None);
    }

    fn fast_float(s: &str) -> Option<(f32, usize)> {
        fast_float2::parse_partial::<f32, _>(s.as_bytes()).ok().filter(|(_, n)| *n > 0)
    }

    fn same_as_fast_float(s: &str) {
        if let Some((v, n)) = plain_f32(s.as_bytes()) {
            let (w, m) = fast_float(s).unwrap_or_else(|| panic!("{s:?}: fast-float refuses what the shortcut read"));
            assert_eq!((v.to_bits(), n), (w.to_bits(), m), "{s:?}");
        }
    }

    #[test]
    fn the_shortest_forms_of_f32s_read_back_bit_for_bit_as_fast_float_reads_them() {
        // Every 997th positive f32 bit pattern, negated too: the forms ryu (and so our writer)
        // prints, `{}` and six decimals.
        let mut taken = 0;
        for bits in (0..0x7f80_0000u32).step_by(997 * 4093) {
            for v in [f32::from_bits(bits), -f32::from_bits(bits)] {
                for s in [ryu::Buffer::new().format_finite(v).to_string(), format!("{v}"), format!("{v:.6}")] {
                    same_as_fast_float(&s);
                    taken += usize::from(plain_f32(s.as_bytes()).is_some());
                }
            }
        }
        assert!(taken > 500, "the shortcut took only {taken} of them");
    }

    #[test]
    fn random_decimals_round_as_fast_float_rounds_them() {
        // Up to 19 digits with the point anywhere: the shortcut either declines or agrees.
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut taken = 0;
        for _ in 0..200_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let len = 1 + (x % 19) as usize;
            let digits: String = (0..len).map(|i| char::from(b'0' + ((x >> (i * 3 % 61)) % 10) as u8)).collect();
            let point = (x >> 40) as usize % (len + 1);
            let s = if point == len { digits.clone() } else { format!("{}.{}", &digits[..point.max(1)], &digits[point.max(1)..]) };
            let s = if x >> 63 == 1 { format!("-{s}") } else { s };
            same_as_fast_float(&format!("{s} 1"));
            taken += usize::from(plain_f32(s.as_bytes()).is_some());
        }
        assert!(taken > 100_000, "the shortcut took only {taken}");
    }

    #[test]
    fn midpoints_between_f32s_are_left_to_fast_float() {
        // 1 + 2^-24 lies exactly between 1 and the next f32: as an f64 it is a midpoint.
        let s = "1.000000059604644775390625";
        assert_eq!(plain_f32(s.as_bytes()), None, "26 digits");
        // 16777217 = 2^24 + 1, a midpoint between two f32s, written with few digits.
        assert_eq!(plain_f32(b"16777217"), None);
        assert_eq!(fast_float("16777217").map(|(v, _)| v), Some(16_777_216.0));
        assert_eq!(plain_f32(b"16777218.5").map(|(v, _)| v), Some(16_777_218.0));
    }

    #[test]
    fn other_forms_are_left_to_fast_float() {
        for s in ["1e5", "1.5E-3", "inf", "-nan", ".5", "5.", "-", "", "+1", "0x10", "12345678901234567890", "1.0e"] {
            assert_eq!(plain_f32(s.as_bytes()), None, "{s:?}");
        }
        assert_eq!(plain_f32(b"-0.0 "), Some((-0.0, 4)));
        assert!(plain_f32(b"-0.0").unwrap().0.is_sign_negative());
        assert_eq!(plain_f32(b"3,4"), Some((3.0, 1)));
        assert_eq!(plain_f32(b"0.25>"), Some((0.25, 4)));
        // Beyond f32's normal range: fast-float's (infinity, subnormals) decide.
        assert_eq!(plain_f32(b"400000000000000000000000000000000000000"), None);
        assert_eq!(plain_f32(b"0.0000000000000000000001"), None);
    }
}
