//! `PhAn` in ASCII: one labelled line per field of the layout (`Weight 2.5`).

use crate::ascii::cursor::Cursor;
use crate::ascii::fields::{Fields, Mode};
use crate::ascii::out::Out;
use crate::error::Error;
use crate::model::*;

pub fn read(c: &mut Cursor) -> Result<Physics, Error> {
    let mut fields = Vec::with_capacity(PHYSICS_V07_LAYOUT.len());
    for &(label, kind) in PHYSICS_V07_LAYOUT {
        c.expect(label.as_bytes())?;
        let v = match kind {
            PhysicsKind::F32 => PhysicsValue::F32(c.f32()?),
            PhysicsKind::Vec3 => PhysicsValue::Vec3(c.vec3()?),
            PhysicsKind::I32 => PhysicsValue::I32(c.i32(label)?),
            PhysicsKind::I16 => PhysicsValue::I16(c.i16(label)?),
        };
        fields.push((label, v));
    }
    Ok(Physics { fields })
}

pub fn write(o: &mut Out, p: &Physics) {
    for (label, v) in &p.fields {
        o.s(label).s(" ");
        match v {
            PhysicsValue::F32(x) => o.f(*x),
            PhysicsValue::Vec3(x) => o.fs(x, " "),
            PhysicsValue::I32(x) => o.i(i64::from(*x)),
            PhysicsValue::I16(x) => o.i(i64::from(*x)),
        };
        o.nl();
    }
}

/// `PhAn`'s labels, from the one layout both flavours use.
static PHYSICS_LABELS: std::sync::LazyLock<Vec<&'static [u8]>> = std::sync::LazyLock::new(|| PHYSICS_V07_LAYOUT.iter().map(|(l, _)| l.as_bytes()).collect());

/// Field by field (see [`Fields`]); a value that does not read takes 0.
pub fn read_tolerant<'c, 'a>(c: &'c mut Cursor<'a>) -> (Physics, Fields<'c, 'a>) {
    let mut f = Fields::new(c, Mode::Tolerant, PHYSICS_LABELS.as_slice());
    let mut fields = Vec::with_capacity(PHYSICS_V07_LAYOUT.len());
    for &(label, kind) in PHYSICS_V07_LAYOUT {
        let l = label.as_bytes();
        let v = match kind {
            PhysicsKind::F32 => f.field(l, label, 0.0, |c| c.f32()).map(PhysicsValue::F32),
            PhysicsKind::Vec3 => f.field(l, label, [0.0; 3], |c| c.vec3()).map(PhysicsValue::Vec3),
            PhysicsKind::I32 => f.field(l, label, 0, |c| c.i32(label)).map(PhysicsValue::I32),
            PhysicsKind::I16 => f.field(l, label, 0, |c| c.i16(label)).map(PhysicsValue::I16),
        };
        fields.push((label, v.expect("a tolerant read does not fail")));
    }
    (Physics { fields }, f)
}
