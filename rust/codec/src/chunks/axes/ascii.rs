//! `Axes` in ASCII: the local axes as the node prefix writes them (`center`, `x axis`, …), or, as
//! trueSpace 5 writes some, a `Transform` block.

use crate::ascii::cursor::Cursor;
use crate::ascii::fields::{Fields, Mode};
use crate::ascii::node::{read_axes, write_axes};
use crate::ascii::out::Out;
use crate::error::Error;
use crate::model::*;

pub fn read(c: &mut Cursor) -> Result<LocalAxes, Error> {
    read_axes(c)
}

const AXES_LABELS: &[&[u8]] = &[b"center", b"x axis", b"y axis", b"z axis", b"Transform"];

/// trueSpace 5 writes some `Axes` as a `Transform` block (4 rows of 4): its translation is the
/// centre and its first three columns the axes. Otherwise field by field (see [`Fields`]).
pub fn read_tolerant<'c, 'a>(c: &'c mut Cursor<'a>) -> (LocalAxes, Fields<'c, 'a>) {
    let mut f = Fields::new(c, Mode::Tolerant, AXES_LABELS);
    let d = LocalAxes { center: [0.0; 3], x: [1.0, 0.0, 0.0], y: [0.0, 1.0, 0.0], z: [0.0, 0.0, 1.0] };
    let field = |f: &mut Fields, label: &'static [u8], what: &str, default: Vec3| f.field(label, what, default, |c| c.vec3()).expect("tolerant");
    let at = f.c.pos;
    if f.eat(b"Transform") {
        let mut flat: Vec<f32> = (0..16).map(|k| if k / 4 == k % 4 { 1.0 } else { 0.0 }).collect();
        f.numbers("the axes' Transform", &mut flat, |k| format!("the Transform's row {} column {}", k / 4 + 1, k % 4 + 1)).expect("tolerant");
        let m: Vec<&[f32]> = flat.chunks(4).collect();
        f.quiet(at, "the axes written as a Transform block become centre and x/y/z axes (its translation and first three columns)");
        let column = |k: usize| [m[0][k], m[1][k], m[2][k]];
        return (LocalAxes { center: column(3), x: column(0), y: column(1), z: column(2) }, f);
    }
    let center = field(&mut f, b"center", "the centre", d.center);
    let x = field(&mut f, b"x axis", "the x axis", d.x);
    let y = field(&mut f, b"y axis", "the y axis", d.y);
    let z = field(&mut f, b"z axis", "the z axis", d.z);
    (LocalAxes { center, x, y, z }, f)
}

pub fn write(o: &mut Out, a: &LocalAxes) {
    write_axes(o, a);
}
