//! PrTx solid textures (granite, marble, wood) baked into vertex colours. trueSpace evaluates
//! them on each object's untransformed vertices as RST coordinates; so do we, with our own
//! seeded lattice noise (trueSpace's exact noise is unknown, the look — veins, speckles,
//! rings — is what matters).

use cobweb_codec::{Granite, Marble, Procedural, Wood};

fn hash(x: i32, y: i32, z: i32, seed: i32) -> f32 {
    let mut h = (x as u32).wrapping_mul(0x8da6_b343) ^ (y as u32).wrapping_mul(0xd816_3841) ^ (z as u32).wrapping_mul(0xcb1a_b31f);
    h ^= (seed as u32).wrapping_mul(0x1656_67b1);
    h = (h ^ (h >> 15)).wrapping_mul(0x2c1b_3c6d);
    h = (h ^ (h >> 12)).wrapping_mul(0x297a_2d39);
    h ^= h >> 15;
    (h & 0x00ff_ffff) as f32 / 16_777_216.0
}

/// Smooth value noise in [0, 1).
fn noise(p: [f32; 3], seed: i32) -> f32 {
    let f = p.map(|c| if c.is_finite() { c.clamp(-1e6, 1e6) } else { 0.0 });
    let i = f.map(|c| c.floor());
    let t = [f[0] - i[0], f[1] - i[1], f[2] - i[2]].map(|t| t * t * (3.0 - 2.0 * t));
    let [x, y, z] = i.map(|c| c as i32);
    let lerp = |a: f32, b: f32, t: f32| a + (b - a) * t;
    let c = |dx, dy, dz| hash(x + dx, y + dy, z + dz, seed);
    let x00 = lerp(c(0, 0, 0), c(1, 0, 0), t[0]);
    let x10 = lerp(c(0, 1, 0), c(1, 1, 0), t[0]);
    let x01 = lerp(c(0, 0, 1), c(1, 0, 1), t[0]);
    let x11 = lerp(c(0, 1, 1), c(1, 1, 1), t[0]);
    lerp(lerp(x00, x10, t[1]), lerp(x01, x11, t[1]), t[2])
}

/// Fractal turbulence in about [0, 1).
fn turbulence(p: [f32; 3], seed: i32) -> f32 {
    let (mut sum, mut amp, mut freq) = (0.0, 0.5, 1.0);
    for octave in 0..4 {
        sum += amp * (noise(p.map(|c| c * freq), seed + octave) * 2.0 - 1.0).abs();
        amp *= 0.5;
        freq *= 2.0;
    }
    sum
}

fn scaled(p: [f32; 3], scale: [f32; 3]) -> [f32; 3] {
    let s = scale.map(|s| if s.is_finite() && s.abs() > 1e-6 { s } else { 1.0 });
    [p[0] * s[0], p[1] * s[1], p[2] * s[2]]
}

fn mix(a: [f32; 3], b: [f32; 3], t: f32) -> [f32; 3] {
    let t = t.clamp(0.0, 1.0);
    [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t]
}

fn rgb(c: [f32; 4]) -> [f32; 3] {
    [c[0], c[1], c[2]].map(|v| if v.is_finite() { v.clamp(0.0, 1.0) } else { 0.0 })
}

/// The grain flag names the axis along which the pattern runs (R = 1, S = 2, T = 4).
fn axis(grain: i16) -> usize {
    match grain {
        g if g & 1 != 0 => 0,
        g if g & 2 != 0 => 1,
        g if g & 4 != 0 => 2,
        _ => 0,
    }
}

fn marble(m: &Marble, p: [f32; 3]) -> [f32; 3] {
    let q = scaled(p, m.scale);
    let a = axis(m.grain);
    let turb = (m.turbulence as f32).clamp(0.0, 10.0);
    let phase = q[a] * std::f32::consts::PI * 2.0 + turb * 1.5 * turbulence(q.map(|c| c * 2.0), m.seed as i32);
    // Veins where the stripe function crosses zero; sharpness narrows them.
    let sharp = if m.sharpness.is_finite() { m.sharpness.clamp(0.0, 1.0) } else { 0.5 };
    let vein = (1.0 - phase.sin().abs()).powf(1.0 + sharp * 12.0);
    mix(rgb(m.stone), rgb(m.vein), vein)
}

fn granite(g: &Granite, p: [f32; 3]) -> [f32; 3] {
    let q = scaled(p, g.scale).map(|c| c * 6.0);
    let sharp = if g.sharpness.is_finite() { g.sharpness.clamp(0.0, 1.0) } else { 0.5 };
    let mut sum = [0.0f32; 3];
    let mut weight = 0.0f32;
    for (i, (c, amount)) in g.colors.iter().zip(g.amounts).enumerate() {
        let amount = if amount.is_finite() { amount.clamp(0.0, 1.0) } else { 0.0 };
        let w = amount * noise(q, g.seed as i32 * 4 + i as i32).powf(1.0 + sharp * 8.0);
        let c = rgb(*c);
        sum = [sum[0] + c[0] * w, sum[1] + c[1] * w, sum[2] + c[2] * w];
        weight += w;
    }
    if weight > 1e-6 {
        sum.map(|v| v / weight)
    } else {
        rgb(g.colors[0])
    }
}

fn wood(w: &Wood, p: [f32; 3]) -> [f32; 3] {
    let q = scaled(p, w.scale);
    let a = axis(w.grain);
    let (b, c) = ((a + 1) % 3, (a + 2) % 3);
    // The document says the centre is "set to 1.0"; read it as an offset from there.
    let centre = w.center.map(|v| if v.is_finite() { v - 1.0 } else { 0.0 });
    let (db, dc) = (q[b] - centre[b], q[c] - centre[c]);
    let density = if w.ring_density.is_finite() { w.ring_density.clamp(0.1, 10.0) } else { 1.0 };
    let shape = if w.ring_shape_variation.is_finite() { w.ring_shape_variation.clamp(0.0, 1.0) } else { 0.0 };
    let width = if w.ring_width_variation.is_finite() { w.ring_width_variation.clamp(0.0, 1.0) } else { 0.0 };
    let seed = w.seed as i32;
    let r = (db * db + dc * dc).sqrt() * density * 4.0 + shape * 2.0 * noise(q.map(|v| v * 2.0), seed) + width * noise(q.map(|v| v * 8.0), seed + 1);
    let ring = r - r.floor();
    let ratio = if w.ratio.is_finite() { w.ratio.clamp(0.0, 1.0) } else { 0.5 };
    // A soft edge between spring and summer wood instead of aliasing stripes.
    let t = ((ring - ratio) / 0.08).clamp(-1.0, 1.0) * 0.5 + 0.5;
    mix(rgb(w.spring), rgb(w.summer), t)
}

/// Colour (display space, 0..1) of a procedural texture at solid coordinates `p`.
pub fn color_at(p: &Procedural, at: [f32; 3]) -> [f32; 3] {
    match p {
        Procedural::Granite(g) => granite(g, at),
        Procedural::Marble(m) => marble(m, at),
        Procedural::Wood(w) => wood(w, at),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn test_marble() -> Marble {
        Marble { reserved: 0, stone: [0.9, 0.9, 0.85, 1.0], vein: [0.1, 0.1, 0.2, 1.0], sharpness: 0.5, scale: [1.0; 3], turbulence: 3, grain: 1, seed: 7 }
    }

    #[test]
    fn marble_has_both_stone_and_veins() {
        let m = Procedural::Marble(test_marble());
        let samples: Vec<[f32; 3]> = (0..400).map(|i| color_at(&m, [i as f32 * 0.013, (i % 7) as f32 * 0.1, 0.3])).collect();
        let light = samples.iter().filter(|c| c[0] > 0.7).count();
        let dark = samples.iter().filter(|c| c[0] < 0.4).count();
        assert!(light > 100 && dark > 5, "light {light}, dark {dark}");
    }

    #[test]
    fn the_same_seed_gives_the_same_colours() {
        let m = Procedural::Marble(test_marble());
        assert_eq!(color_at(&m, [0.3, 0.2, 0.1]), color_at(&m, [0.3, 0.2, 0.1]));
        let mut other = test_marble();
        other.seed = 8;
        let samples = |p: &Procedural| (0..50).map(|i| color_at(p, [i as f32 * 0.07, 0.5, 0.5])).collect::<Vec<_>>();
        assert_ne!(samples(&m), samples(&Procedural::Marble(other)));
    }

    #[test]
    fn wood_alternates_spring_and_summer_rings() {
        let w = Procedural::Wood(Wood {
            reserved: 0,
            spring: [0.8, 0.6, 0.3, 1.0],
            summer: [0.4, 0.2, 0.1, 1.0],
            ratio: 0.5,
            ring_density: 2.0,
            ring_width_variation: 0.0,
            ring_shape_variation: 0.0,
            center: [1.0; 3],
            scale: [1.0; 3],
            grain: 4,
            seed: 1,
        });
        let reds: Vec<f32> = (0..100).map(|i| color_at(&w, [i as f32 * 0.01, 0.0, 0.0])[0]).collect();
        let changes = reds.windows(2).filter(|p| (p[0] > 0.6) != (p[1] > 0.6)).count();
        assert!(changes >= 4, "rings along the radius: {changes} changes");
    }
}
