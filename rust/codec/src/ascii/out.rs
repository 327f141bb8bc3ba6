//! Text output: numbers printed the way trueSpace prints them (`1`, not `1.0`), but with as many
//! digits as it takes for the value to read back as exactly the same f32 (ryu's shortest form).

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

    pub fn nl(&mut self) -> &mut Self {
        self.buf.push(b'\n');
        self
    }

    /// A float field in trueSpace style: integral values without `.0`, `-0` kept.
    pub fn f(&mut self, v: f32) -> &mut Self {
        push_f32(&mut self.buf, v, false);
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
pub fn push_f32(buf: &mut Vec<u8>, v: f32, dotted: bool) {
    if v.is_nan() {
        if v.to_bits() == f32::NAN.to_bits() {
            buf.extend_from_slice(b"nan");
        } else {
            buf.extend_from_slice(format!("nan:{:08x}", v.to_bits()).as_bytes());
        }
        return;
    }
    if v.is_infinite() {
        buf.extend_from_slice(if v > 0.0 { b"inf" } else { b"-inf" });
        return;
    }
    let mut b = ryu::Buffer::new();
    let s = b.format_finite(v).as_bytes();
    let s = if dotted { s } else { s.strip_suffix(b".0").unwrap_or(s) };
    buf.extend_from_slice(s);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(v: f32) -> String {
        let mut b = Vec::new();
        push_f32(&mut b, v, false);
        String::from_utf8(b).unwrap()
    }

    #[test]
    fn integers_print_without_a_fraction_and_negative_zero_keeps_its_sign() {
        assert_eq!(text(1.0), "1");
        assert_eq!(text(-0.0), "-0");
        assert_eq!(text(0.1), "0.1");
        for v in [1.74853e-6f32, 3.4028235e38, 1e-45, 0.8000001] {
            assert_eq!(text(v).parse::<f32>().unwrap().to_bits(), v.to_bits());
        }
    }

    #[test]
    fn nan_payloads_survive() {
        assert_eq!(text(f32::NAN), "nan");
        assert_eq!(text(f32::from_bits(0x7fc0_0001)), "nan:7fc00001");
    }
}
