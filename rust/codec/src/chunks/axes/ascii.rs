//! The small fixed-layout chunks: `Unit`, `OLay`, `ObRQ` and `Axes`.

use crate::ascii::cursor::Cursor;
use crate::ascii::fields::{Fields, Mode};
use crate::ascii::node::{read_axes, write_axes};
use crate::ascii::out::Out;
use crate::error::Error;
use crate::model::*;

const SMALL_LABELS: &[&[u8]] = &[
    b"Units", b"Layer Index", b"Show Notebook", b"Object Mode Off", b"Object Radiosity Quality:", b"Object Radiosity Max Area:",
    b"Object Radiosity Min Area:", b"Object Radiosity Mesh Accuracy:",
];

pub fn read_unit(c: &mut Cursor) -> Result<Unit, Error> {
    unit_fields(&mut Fields::new(c, Mode::Strict, SMALL_LABELS))
}

pub fn read_unit_tolerant<'c, 'a>(c: &'c mut Cursor<'a>) -> (Unit, Fields<'c, 'a>) {
    let mut f = Fields::new(c, Mode::Tolerant, SMALL_LABELS);
    let u = unit_fields(&mut f).expect("a tolerant read does not fail");
    (u, f)
}

fn unit_fields(f: &mut Fields) -> Result<Unit, Error> {
    Ok(Unit { units: f.field(b"Units", "the unit", 2, |c| c.i16("the unit"))? })
}

pub fn write_unit(o: &mut Out, u: &Unit) {
    o.s("Units ").i(i64::from(u.units)).nl();
}

pub fn read_layer(c: &mut Cursor) -> Result<Layer, Error> {
    layer_fields(&mut Fields::new(c, Mode::Strict, SMALL_LABELS))
}

pub fn read_layer_tolerant<'c, 'a>(c: &'c mut Cursor<'a>) -> (Layer, Fields<'c, 'a>) {
    let mut f = Fields::new(c, Mode::Tolerant, SMALL_LABELS);
    let l = layer_fields(&mut f).expect("a tolerant read does not fail");
    (l, f)
}

fn layer_fields(f: &mut Fields) -> Result<Layer, Error> {
    let layer_index = f.field(b"Layer Index", "the layer index", 0, |c| c.i16("the layer index"))?;
    let show_notebook = f.field(b"Show Notebook", "Show Notebook", 0, |c| c.i16("Show Notebook"))?;
    let object_mode_off = f.field(b"Object Mode Off", "Object Mode Off", 0, |c| c.i16("Object Mode Off"))?;
    Ok(Layer { layer_index, show_notebook, object_mode_off })
}

pub fn write_layer(o: &mut Out, l: &Layer) {
    o.s("Layer Index ").i(i64::from(l.layer_index)).nl();
    o.s("Show Notebook ").i(i64::from(l.show_notebook)).nl();
    o.s("Object Mode Off ").i(i64::from(l.object_mode_off)).nl();
}

const RADIOSITY: [&str; 4] = [
    "Object Radiosity Quality:",
    "Object Radiosity Max Area:",
    "Object Radiosity Min Area:",
    "Object Radiosity Mesh Accuracy:",
];

pub fn read_radiosity(c: &mut Cursor) -> Result<RadiosityQuality, Error> {
    radiosity_fields(&mut Fields::new(c, Mode::Strict, SMALL_LABELS))
}

pub fn read_radiosity_tolerant<'c, 'a>(c: &'c mut Cursor<'a>) -> (RadiosityQuality, Fields<'c, 'a>) {
    let mut f = Fields::new(c, Mode::Tolerant, SMALL_LABELS);
    let r = radiosity_fields(&mut f).expect("a tolerant read does not fail");
    (r, f)
}

fn radiosity_fields(f: &mut Fields) -> Result<RadiosityQuality, Error> {
    let mut v = [0i16; 4];
    for (label, slot) in RADIOSITY.iter().zip(v.iter_mut()) {
        let what = &label[..label.len() - 1];
        *slot = f.field(label.as_bytes(), what, 0, |c| c.i16(what))?;
    }
    Ok(RadiosityQuality { quality: v[0], max_area: v[1], min_area: v[2], mesh_accuracy: v[3] })
}

pub fn write_radiosity(o: &mut Out, r: &RadiosityQuality) {
    let v = [r.quality, r.max_area, r.min_area, r.mesh_accuracy];
    for (label, x) in RADIOSITY.iter().zip(v) {
        o.s(label).s(" ").i(i64::from(x)).nl();
    }
}

pub fn read_axes_chunk(c: &mut Cursor) -> Result<LocalAxes, Error> {
    read_axes(c)
}

const AXES_LABELS: &[&[u8]] = &[b"center", b"x axis", b"y axis", b"z axis", b"Transform"];

/// trueSpace 5 writes some `Axes` as a `Transform` block (4 rows of 4): its translation is the
/// centre and its first three columns the axes. Otherwise field by field (see [`Fields`]).
pub fn read_axes_tolerant<'c, 'a>(c: &'c mut Cursor<'a>) -> (LocalAxes, Fields<'c, 'a>) {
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

pub fn write_axes_chunk(o: &mut Out, a: &LocalAxes) {
    write_axes(o, a);
}
