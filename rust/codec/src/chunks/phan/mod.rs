//! `PhAn` V0.07, physics: its model, and both flavours' readers and writers, all driven from
//! one description of its fields ([`PHYSICS_V07_LAYOUT`]).

pub(crate) mod ascii;
pub(crate) mod binary;

use crate::model::Vec3;

/// `PhAn` V0.07: physics settings. Fields named as trueSpace's ASCII writes them.
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Physics {
    /// Each field in binary order with the label ASCII gives it.
    pub fields: Vec<(&'static str, PhysicsValue)>,
}

#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub enum PhysicsValue {
    F32(f32),
    Vec3(Vec3),
    I32(i32),
    I16(i16),
}

/// The type of one `PhAn` field: how binary stores it and how ASCII prints it.
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq)]
pub enum PhysicsKind {
    F32,
    Vec3,
    I32,
    I16,
}

/// `PhAn` V0.07, 124 bytes, in binary order, labelled as trueSpace's ASCII writes them
/// (corpus/assimp/molecule*.cob; the misspelling "Roration" is trueSpace's). Both flavours use this
/// table so that a model read from either is equal. The types of `Charge`, `Sticky` and
/// `Adhesion_Power` are a guess (all zero in the corpus); any guess round-trips.
pub const PHYSICS_V07_LAYOUT: &[(&str, PhysicsKind)] = &[
    ("CentreOfGravity", PhysicsKind::Vec3),
    ("InitMotion", PhysicsKind::Vec3),
    ("InitRorationOrig", PhysicsKind::Vec3),
    ("InitRorationVect", PhysicsKind::Vec3),
    ("AccMotion", PhysicsKind::Vec3),
    ("AccRotationOrig", PhysicsKind::Vec3),
    ("AccRotationVect", PhysicsKind::Vec3),
    ("Weight", PhysicsKind::F32),
    ("Elasticity", PhysicsKind::F32),
    ("EnviResist", PhysicsKind::F32),
    ("Friction", PhysicsKind::F32),
    ("Active", PhysicsKind::I32),
    ("NumFxPoints", PhysicsKind::I32),
    ("Coarseness", PhysicsKind::F32),
    ("Charge", PhysicsKind::F32),
    ("Sticky", PhysicsKind::I32),
    ("Adhesion_Power", PhysicsKind::F32),
];
