//! `PhAn` in binary: the layout's fields in order, 124 bytes.

use crate::binary::cursor::Cursor;
use crate::binary::out::Out;
use crate::model::*;
use crate::Error;

pub fn read(cur: &mut Cursor) -> Result<Physics, Error> {
    let mut fields = Vec::with_capacity(PHYSICS_V07_LAYOUT.len());
    for &(label, kind) in PHYSICS_V07_LAYOUT {
        let v = match kind {
            PhysicsKind::F32 => PhysicsValue::F32(cur.f32(label)?),
            PhysicsKind::Vec3 => PhysicsValue::Vec3(cur.vec3(label)?),
            PhysicsKind::I32 => PhysicsValue::I32(cur.i32(label)?),
            PhysicsKind::I16 => PhysicsValue::I16(cur.i16(label)?),
        };
        fields.push((label, v));
    }
    Ok(Physics { fields })
}

pub fn write(out: &mut Out, p: &Physics) -> Result<(), Error> {
    let matches = p.fields.len() == PHYSICS_V07_LAYOUT.len()
        && p.fields.iter().zip(PHYSICS_V07_LAYOUT).all(|((l, v), (label, kind))| {
            l == label
                && matches!(
                    (v, kind),
                    (PhysicsValue::F32(_), PhysicsKind::F32)
                        | (PhysicsValue::Vec3(_), PhysicsKind::Vec3)
                        | (PhysicsValue::I32(_), PhysicsKind::I32)
                        | (PhysicsValue::I16(_), PhysicsKind::I16)
                )
        });
    if !matches {
        return Err(out.error("the physics fields do not follow the PhAn V0.07 layout"));
    }
    for (_, v) in &p.fields {
        match v {
            PhysicsValue::F32(f) => out.f32(*f),
            PhysicsValue::Vec3(v) => out.vec3(*v),
            PhysicsValue::I32(i) => out.i32(*i),
            PhysicsValue::I16(i) => out.i16(*i),
        }
    }
    Ok(())
}
