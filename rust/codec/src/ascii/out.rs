//! Text output: numbers printed the way trueSpace prints them (`1`, not `1.0`), but with as many
//! digits as it takes for the value to read back as exactly the same f32 (ryu's shortest form).

use crate::chunks::I16Field;

/// A growing ASCII chunk body.
#[derive(Default)]
pub struct Out {
    pub buf: Vec<u8>,
}

impl Out {
    pub fn s(&mut self, text: &str) -> &mut Self {
        self.buf.extend_from_slice(text.as_bytes());
        self
    }

    pub fn b(&mut self, bytes: &[u8]) -> &mut Self {
        self.buf.extend_from_slice(bytes);
        self
    }

    /// One `label value` line per i16 field.
    pub fn i16_lines(&mut self, fields: &[I16Field], values: &[i16]) {
        for (field, v) in fields.iter().zip(values) {
            self.s(field.label).s(" ").i(i64::from(*v)).nl();
        }
    }

    pub fn nl(&mut self) -> &mut Self {
        self.buf.push(b'\n');
        self
    }

    /// A float field in trueSpace's `%g` style where that is exact (`1`, `0.8`, `-0`).
    pub fn f(&mut self, v: f32) -> &mut Self {
        push_f32_g(&mut self.buf, v);
        self
    }

    /// Floats separated by `sep`.
    pub fn fs(&mut self, vs: &[f32], sep: &str) -> &mut Self {
        for (i, v) in vs.iter().enumerate() {
            if i > 0 {
                self.s(sep);
            }
            self.f(*v);
        }
        self
    }

    pub fn i(&mut self, v: i64) -> &mut Self {
        push_int(&mut self.buf, v);
        self
    }

    pub fn hex(&mut self, bytes: &[u8]) -> &mut Self {
        const DIGITS: &[u8; 16] = b"0123456789abcdef";
        self.buf.reserve(bytes.len() * 3);
        for &c in bytes {
            self.buf.push(DIGITS[usize::from(c >> 4)]);
            self.buf.push(DIGITS[usize::from(c & 15)]);
            self.buf.push(b' ');
        }
        self
    }
}

pub fn push_int(buf: &mut Vec<u8>, v: i64) {
    let mut tmp = [0u8; 20];
    let mut n = v.unsigned_abs();
    let mut i = tmp.len();
    loop {
        i -= 1;
        tmp[i] = b'0' + (n % 10) as u8;
        n /= 10;
        if n == 0 {
            break;
        }
    }
    if v < 0 {
        buf.push(b'-');
    }
    buf.extend_from_slice(&tmp[i..]);
}

/// NaN keeps its bit pattern (`nan:7fc00001`) unless it is the canonical quiet NaN, so that a
/// binary → ASCII → binary trip is byte-identical even for odd payloads.
fn push_special(buf: &mut Vec<u8>, v: f32) -> bool {
    if v.is_nan() {
        if v.to_bits() == f32::NAN.to_bits() {
            buf.extend_from_slice(b"nan");
        } else {
            buf.extend_from_slice(format!("nan:{:08x}", v.to_bits()).as_bytes());
        }
        return true;
    }
    if v.is_infinite() {
        buf.extend_from_slice(if v > 0.0 { b"inf" } else { b"-inf" });
        return true;
    }
    false
}

/// The shortest text that reads back as `v` (ryu), without a trailing `.0` unless `dotted`.
pub fn push_f32(buf: &mut Vec<u8>, v: f32, dotted: bool) {
    if push_special(buf, v) {
        return;
    }
    let mut b = ryu::Buffer::new();
    let s = b.format_finite(v).as_bytes();
    let s = if dotted { s } else { s.strip_suffix(b".0").unwrap_or(s) };
    buf.extend_from_slice(s);
}

/// The sign, significant digits (no leading or trailing zeros) and decimal exponent of the
/// shortest form of `v`: v = 0.d1d2d3... x 10^(exp + 1), i.e. d1 is at 10^exp.
fn shortest_digits(v: f32) -> (bool, Vec<u8>, i32) {
    let mut b = ryu::Buffer::new();
    let s = b.format_finite(v).as_bytes();
    let (neg, s) = match s.strip_prefix(b"-") {
        Some(r) => (true, r),
        None => (false, s),
    };
    let (mant, e10) = match s.iter().position(|&c| c == b'e') {
        Some(i) => (&s[..i], std::str::from_utf8(&s[i + 1..]).ok().and_then(|t| t.parse::<i32>().ok()).unwrap_or(0)),
        None => (s, 0),
    };
    let point = mant.iter().position(|&c| c == b'.').unwrap_or(mant.len()) as i32;
    let all: Vec<u8> = mant.iter().copied().filter(|&c| c != b'.').collect();
    let lead = all.iter().take_while(|&&c| c == b'0').count();
    let mut digits = all[lead..].to_vec();
    while digits.last() == Some(&b'0') {
        digits.pop();
    }
    (neg, digits, point - 1 - lead as i32 + e10)
}

/// trueSpace's `%g` (6 significant digits, MSVC's 3-digit exponents: `6.90593e-005`) when that
/// reads back as exactly `v`; else the shortest form, so nothing is lost.
pub fn push_f32_g(buf: &mut Vec<u8>, v: f32) {
    if push_special(buf, v) {
        return;
    }
    let (neg, digits, exp) = shortest_digits(v);
    if digits.len() > 6 {
        return push_f32(buf, v, false);
    }
    if neg {
        buf.push(b'-');
    }
    if digits.is_empty() {
        buf.push(b'0');
        return;
    }
    if !(-4..6).contains(&exp) {
        buf.push(digits[0]);
        if digits.len() > 1 {
            buf.push(b'.');
            buf.extend_from_slice(&digits[1..]);
        }
        buf.extend_from_slice(format!("e{}{:03}", if exp < 0 { '-' } else { '+' }, exp.unsigned_abs()).as_bytes());
    } else if exp >= 0 {
        let int_len = exp as usize + 1;
        for i in 0..int_len {
            buf.push(*digits.get(i).unwrap_or(&b'0'));
        }
        if digits.len() > int_len {
            buf.push(b'.');
            buf.extend_from_slice(&digits[int_len..]);
        }
    } else {
        buf.extend_from_slice(b"0.");
        buf.extend(std::iter::repeat_n(b'0', (-exp - 1) as usize));
        buf.extend_from_slice(&digits);
    }
}

/// trueSpace's `%f` for vertices (`0.451615`, `-0.000000`) when it reads back as exactly `v`;
/// else the shortest form.
pub fn push_f32_f(buf: &mut Vec<u8>, v: f32) {
    if push_special(buf, v) {
        return;
    }
    // Below 16 an f32 step is finer than 1e-6, so at most one 6-decimal text reads back as v,
    // and the shortest form padded with zeros is it. Above, several may: print v exactly
    // rounded to 6 decimals, as printf does, and keep it if it reads back.
    if v.abs() >= 16.0 {
        let s = format!("{v:.6}");
        if s.parse::<f32>().is_ok_and(|r| r.to_bits() == v.to_bits()) {
            buf.extend_from_slice(s.as_bytes());
        } else {
            push_f32(buf, v, false);
        }
        return;
    }
    if let Some(text) = six_decimals(v) {
        buf.extend_from_slice(&text.0[..text.1]);
        return;
    }
    let mut b = ryu::Buffer::new();
    let s = b.format_finite(v).as_bytes();
    if !s.contains(&b'e') {
        if let Some(p) = s.iter().position(|&c| c == b'.') {
            let decimals = s.len() - p - 1;
            if decimals <= 6 {
                buf.extend_from_slice(s);
                buf.extend(std::iter::repeat_n(b'0', 6 - decimals));
                return;
            }
        }
    }
    push_f32(buf, v, false)
}

/// What [`push_f32_f`] prints for `|v| < 16`, found without ryu when `v` has a 6-decimal text
/// at all: the multiple of 1e-6 nearest `v` (exact in f64 here), kept if it reads back as `v`.
/// It is then what the ryu path prints: ryu's shortest form lies on the coarsest decimal grid
/// that has a point reading back as `v`, so it has at most 6 decimals (and no exponent, from
/// 1e-6 up), and padded it is a 6-decimal text reading back as `v`; below 16 an f32's rounding
/// interval is narrower than 1e-6, so there is only one such text. `None`: the ryu path decides.
fn six_decimals(v: f32) -> Option<([u8; 12], usize)> {
    let scaled = f64::from(v).abs() * 1e6;
    let m = scaled.round();
    // Most values (the benchmark sphere's all) are nowhere near a multiple of 1e-6: a text
    // reading back as `v` is within half a step of the f32 above |v| (the wider side), and the
    // f64 arithmetic here is off by far less than the 1e-8 allowed for it.
    let step = f64::from(f32::from_bits(v.abs().to_bits() + 1)) - f64::from(v.abs());
    if (scaled - m).abs() > step * 0.5e6 + 1e-8 {
        return None;
    }
    let m = m as u32;
    let mut text = [0u8; 12];
    let mut n = 0;
    if v.is_sign_negative() {
        text[0] = b'-';
        n = 1;
    }
    let whole = m / 1_000_000;
    if whole >= 10 {
        text[n] = b'0' + (whole / 10) as u8;
        n += 1;
    }
    text[n] = b'0' + (whole % 10) as u8;
    text[n + 1] = b'.';
    n += 2;
    let mut frac = m % 1_000_000;
    for k in (0..6).rev() {
        text[n + k] = b'0' + (frac % 10) as u8;
        frac /= 10;
    }
    n += 6;
    let back: f32 = fast_float2::parse(&text[..n]).ok()?;
    (back.to_bits() == v.to_bits()).then_some((text, n))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(v: f32) -> String {
        let mut b = Vec::new();
        push_f32_g(&mut b, v);
        String::from_utf8(b).unwrap()
    }

    fn fixed(v: f32) -> String {
        let mut b = Vec::new();
        push_f32_f(&mut b, v);
        String::from_utf8(b).unwrap()
    }

    #[test]
    fn floats_print_as_truespaces_g_where_that_is_exact() {
        assert_eq!(text(1.0), "1");
        assert_eq!(text(-0.0), "-0");
        assert_eq!(text(0.1), "0.1");
        assert_eq!(text(100.0), "100");
        assert_eq!(text(2.70702), "2.70702");
        assert_eq!(text(6.90593e-5), "6.90593e-005");
        assert_eq!(text(4.37341e-27), "4.37341e-027");
        assert_eq!(text(1e6), "1e+006");
        assert_eq!(text(0.0001), "0.0001");
        // Not exact in 6 digits: the shortest round-trip form instead.
        assert_eq!(text(0.8000001), "0.8000001");
    }

    #[test]
    fn vertices_print_as_truespaces_f_where_that_is_exact() {
        assert_eq!(fixed(0.451615), "0.451615");
        assert_eq!(fixed(-0.0), "-0.000000");
        assert_eq!(fixed(53.50737), "53.507370");
        // 50.24138 is shorter, but printf prints the value's own 6 decimals.
        assert_eq!(fixed(50.241379), "50.241379");
        assert_eq!(fixed(1.0), "1.000000");
        assert_eq!(fixed(0.0038107545), "0.0038107545");
        assert_eq!(fixed(1e-7), "1e-7");
    }

    /// `push_f32_f` as it was before the 6-decimal shortcut: ryu's form, padded.
    fn fixed_by_ryu(v: f32) -> String {
        let s = ryu::Buffer::new().format_finite(v).to_string();
        match s.find('.') {
            Some(p) if !s.contains('e') && s.len() - p - 1 <= 6 => format!("{s}{}", "0".repeat(6 - (s.len() - p - 1))),
            _ => s.strip_suffix(".0").unwrap_or(&s).to_string(),
        }
    }

    #[test]
    fn the_six_decimal_shortcut_prints_what_ryu_padded_prints() {
        let check = |v: f32| {
            if v.is_finite() && v.abs() < 16.0 {
                assert_eq!(fixed(v), fixed_by_ryu(v), "{v:e} ({:08x})", v.to_bits());
            }
        };
        // Every f32 around the edges where the shortcut could go wrong: the 1e-6 steps near
        // zero, binade edges, 10 and 16, and values of exactly six decimals.
        for edge in [0.0f32, 1e-6, 5e-7, 1e-5, 0.5, 1.0, 2.0, 4.0, 8.0, 9.999999, 10.0, 15.999999, 16.0] {
            let bits = edge.to_bits();
            for d in 0..4096u32 {
                for b in [bits.wrapping_add(d), bits.wrapping_sub(d)] {
                    check(f32::from_bits(b));
                    check(-f32::from_bits(b));
                }
            }
        }
        for m in (0..16_000_000u32).step_by(997) {
            check(m as f32 / 1e6);
            check(-(m as f32) / 1e6);
        }
        let mut x: u32 = 0x9e37_79b9;
        for _ in 0..400_000 {
            x = x.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            // Exponents from 2^-24 to 2^3: where |v| < 16 lives.
            let e = 103 + (x >> 8) % 28;
            check(f32::from_bits((x & 0x8000_0000) | (e << 23) | (x.rotate_left(7) & 0x7f_ffff)));
        }
    }

    #[test]
    fn every_form_reads_back_to_the_same_bits() {
        let mut x: u32 = 0x1234_5678;
        for _ in 0..20000 {
            x = x.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            let v = f32::from_bits(x);
            if !v.is_finite() {
                continue;
            }
            for t in [text(v), fixed(v)] {
                assert_eq!(t.parse::<f32>().unwrap().to_bits(), v.to_bits(), "{t}");
            }
        }
        for v in [1.74853e-6f32, 3.4028235e38, 1e-45, 0.8000001, 123456.0, 1234567.0, 0.00001] {
            assert_eq!(text(v).parse::<f32>().unwrap().to_bits(), v.to_bits());
        }
    }

    #[test]
    fn nan_payloads_survive() {
        assert_eq!(text(f32::NAN), "nan");
        assert_eq!(text(f32::from_bits(0x7fc0_0001)), "nan:7fc00001");
    }
}
