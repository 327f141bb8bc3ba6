//! A file in the style of trueSpace 5 (PolH/Mat1 V0.06, ShBx V0.03) as ../shared/FORMAT-NOTES.md
//! describes them: a blank after the counted texture path, `Axes` written as a `Transform` block
//! with a `Unit` under it, a BitM thumbnail. Tests edit its chunks to make the other quirks.
#![allow(dead_code)]

use cobweb_codec::thumbnail;

/// A 94 x 94 thumbnail of one colour, as trueSpace stores it (the project's encoder).
pub fn thumbnail(rgb: [u8; 3]) -> (Vec<u8>, Vec<u8>, usize) {
    let img = thumbnail::Rgb { width: 94, height: 94, pixels: rgb.repeat(94 * 94) };
    let t = thumbnail::encode(&img);
    let raw = t.raw_size as usize;
    (t.header, t.zipped, raw)
}

pub fn hex(b: &[u8]) -> String {
    b.iter().map(|x| format!("{x:02x} ")).collect()
}

/// The chunks of a trueSpace 5 file: (header without size, body text).
pub fn ts5_chunks() -> Vec<(String, String)> {
    let (header, zipped, raw) = thumbnail([200, 30, 20]);
    let bitm = format!(
        "ThumbNailHdrSize 40\nThumbHeader:{}\nColorBufSize {raw}\nColorBufZipSize {}\nZippedThumbnail:{}\n",
        hex(&header),
        zipped.len(),
        hex(&zipped)
    );
    let polh = "Name Tech Panel,1\ncenter 0 0 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n\
World Vertices 4\n-1.000000 -1.000000 0.000000\n1.000000 -1.000000 0.000000\n1.000000 1.000000 0.000000\n-1.000000 1.000000 0.000000\n\
Texture Vertices 4\n0.000000 0.000000\n1.000000 0.000000\n1.000000 1.000000\n0.000000 1.000000\n\
Faces 1\nFace verts 4 flags 0 mat 0\n<0,0> <1,1> <2,2> <3,3> \nDrawFlags 0\nRadiosity Quality: 0\n";
    let axes = "Transform\n1 0 0 2\n0 1 0 3\n0 0 1 4\n0 0 0 1\n";
    let mat = "mat# 0\nshader: phong  facet: auto32\nrgb 0.784314,0.117647,0.0784314\nalpha 1  ka 0.1  ks 0.5  exp 0  ior 1\n\
texture: 30D:\\Source\\T3dcodeII\\tech01.bmp \noffset 0,0 repeats 1,1 flags 2\n";
    let shbx = "Shader class: color\nShader name: \"texture map\" (caligari texture)\nNumber of parameters: 7\n\
file name: string \"D:\\Source\\T3dcodeII\\tech01.bmp\"\nS repeat: float 1\nT repeat: float 1\nS offset: float 0\nT offset: float 0\n\
animate: bool 0\nfilter: bool 0\nFlags: 3\nShader class: transparency\nShader name: \"none\" (none)\nNumber of parameters: 0\nFlags: 3\n\
Shader class: reflectance\nShader name: \"plastic\" (plastic)\nNumber of parameters: 2\nambient factor: float 0.1\nexponent: float 3\nFlags: 3\n\
Shader class: displacement\nShader name: \"none\" (none)\nNumber of parameters: 0\nFlags: 3\n";
    vec![
        ("BitM V0.01 Id 0 Parent 0".into(), bitm),
        ("PolH V0.06 Id 1001 Parent 0".into(), polh.into()),
        ("Unit V0.01 Id 1002 Parent 1001".into(), "Units 2\n".into()),
        ("Axes V0.01 Id 1003 Parent 1001".into(), axes.into()),
        ("Unit V0.01 Id 1004 Parent 1003".into(), "Units 2\n".into()),
        ("Mat1 V0.06 Id 1005 Parent 1001".into(), mat.into()),
        ("ShBx V0.03 Id 1006 Parent 1005".into(), shbx.into()),
    ]
}

/// Sizes as trueSpace counts them (body + 1), so that no `stale-size` warning muddles the tests.
pub fn assemble(chunks: &[(String, String)]) -> Vec<u8> {
    let mut out = b"Caligari V00.01ALH             \n".to_vec();
    for (h, body) in chunks {
        out.extend_from_slice(format!("{h} Size {:08}\n{body}", body.len() + 1).as_bytes());
    }
    out.extend_from_slice(b"END  V1.00 Id 0 Parent 0 Size        0");
    out
}

/// The trueSpace 5 fixture with one chunk's body changed by `edit`.
pub fn with(kind: &str, edit: impl Fn(&str) -> String) -> Vec<u8> {
    let mut chunks = ts5_chunks();
    let c = chunks.iter_mut().find(|(h, _)| h.starts_with(kind)).expect("chunk");
    c.1 = edit(&c.1);
    assemble(&chunks)
}


/// An 8-bit palettised BMP (bottom-up, rows padded to 4 bytes), as trueSpace-era paint programs
/// saved textures.
pub fn palettised_bmp(w: u32, h: u32, palette: &[[u8; 3]], index: impl Fn(u32, u32) -> u8) -> Vec<u8> {
    let stride = (w + 3) & !3;
    let offset = 14 + 40 + palette.len() as u32 * 4;
    let mut b = b"BM".to_vec();
    b.extend_from_slice(&(offset + stride * h).to_le_bytes());
    b.extend_from_slice(&[0; 4]);
    b.extend_from_slice(&offset.to_le_bytes());
    for v in [40u32, w, h] {
        b.extend_from_slice(&v.to_le_bytes());
    }
    b.extend_from_slice(&1u16.to_le_bytes());
    b.extend_from_slice(&8u16.to_le_bytes());
    for v in [0u32, stride * h, 2835, 2835, palette.len() as u32, 0] {
        b.extend_from_slice(&v.to_le_bytes());
    }
    for c in palette {
        b.extend_from_slice(&[c[2], c[1], c[0], 0]);
    }
    for y in (0..h).rev() {
        let mut row: Vec<u8> = (0..w).map(|x| index(x, y)).collect();
        row.resize(stride as usize, 0);
        b.extend_from_slice(&row);
    }
    b
}

fn prefix(name: &str, at: [i32; 3]) -> String {
    format!(
        "Name {name}\ncenter {} {} {}\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 {}\n0 1 0 {}\n0 0 1 {}\n0 0 0 1\n",
        at[0], at[1], at[2], at[0], at[1], at[2]
    )
}

/// The trueSpace 5 file with a scene around it, one chunk of every other type the reader
/// interprets, in the layouts trueSpace writes: a group, a two-material crate (the mesh the
/// mutation tests edit), its rotate, move and vertex channels, physics, a trueSpace 7 stream,
/// a spot light with shadows, a camera and a bone. Appended after [`ts5_chunks`], whose lines
/// keep their numbers.
pub fn scene_chunks() -> Vec<(String, String)> {
    let crate_mesh = format!(
        "{}World Vertices 8\n-1.000000 -1.000000 -1.000000\n1.000000 -1.000000 -1.000000\n1.000000 1.000000 -1.000000\n-1.000000 1.000000 -1.000000\n\
-1.000000 -1.000000 1.000000\n1.000000 -1.000000 1.000000\n1.000000 1.000000 1.000000\n-1.000000 1.000000 1.000000\n\
Texture Vertices 4\n0.000000 0.000000\n1.000000 0.000000\n1.000000 1.000000\n0.000000 1.000000\n\
Faces 6\nFace verts 4 flags 0 mat 0\n<0,0> <3,3> <2,2> <1,1> \nFace verts 4 flags 0 mat 0\n<4,0> <5,1> <6,2> <7,3> \n\
Face verts 4 flags 0 mat 1\n<0,0> <1,1> <5,2> <4,3> \nFace verts 4 flags 0 mat 1\n<1,0> <2,1> <6,2> <5,3> \n\
Face verts 4 flags 0 mat 1\n<2,0> <3,1> <7,2> <6,3> \nFace verts 4 flags 0 mat 0\n<3,0> <0,1> <4,2> <7,3> \nDrawFlags 0\nRadiosity Quality: 0\n",
        prefix("Crate", [5, 0, 0])
    );
    let mat = |n: u32, rgb: &str| format!("mat# {n}\nshader: phong  facet: faceted\nrgb {rgb}\nalpha 1  ka 0.1  ks 0.5  exp 0  ior 1\n");
    let physics = "CentreOfGravity 0 0 0.5\nInitMotion 0 0 0\nInitRorationOrig 0 0 0\nInitRorationVect 0 0 1\nAccMotion 0 0 -9.81\nAccRotationOrig 0 0 0\n\
AccRotationVect 0 0 0\nWeight 2.5\nElasticity 0.3\nEnviResist 0.1\nFriction 0.4\nActive 1\nNumFxPoints 0\nCoarseness 0.5\nCharge 0\nSticky 0\nAdhesion_Power 0\n";
    let mut chunks = ts5_chunks();
    chunks.extend([
        ("Grou V0.01 Id 2000 Parent 0".to_string(), prefix("Yard", [0, 0, 0])),
        ("PolH V0.06 Id 2001 Parent 2000".into(), crate_mesh),
        ("Mat1 V0.06 Id 2002 Parent 2001".into(), mat(0, "0.6,0.4,0.2")),
        ("Mat1 V0.06 Id 2003 Parent 2001".into(), mat(1, "0.2,0.3,0.7")),
        ("Chan V0.11 Id 2004 Parent 2001".into(), "Name Crate spin\ntype Rotate\nflags 0 frames 2\ntime 0 acc 0 orientation 1  0 0 0\ntime 30 acc 0 orientation 0.707107  0 0 0.707107\n".into()),
        ("Chan V0.11 Id 2005 Parent 2001".into(), "Name Crate path\ntype Move\nflags 0 frames 2\ntime 0 acc 0 t 0 c 0 b 0 position 5 0 0\ntime 30 acc 0 t 0.5 c 0 b 0 position 5 2 0\n".into()),
        ("Chan V0.12 Id 2006 Parent 2001".into(), "Name Crate lid\ntype Vertex\nvertex 6\nflags 0 frames 2\ntime 0 acc 0 position 1 1 1\ntime 30 acc 0 position 1 1 1.5\n".into()),
        ("PhAn V0.07 Id 2007 Parent 2001".into(), physics.into()),
        ("RSOb V0.01 Id 2008 Parent 2001".into(), "RosettaVersion 1\nRosettaObjStreamSize:04 00 00 00 00 00 00 00 \nRosettaObjStream:de ad be ef \n".into()),
        (
            "Lght V0.04 Id 2009 Parent 0".into(),
            format!("{}Light type spot\nShadows 1 shadow type 2 resolution 256 sharpness 3\nrgb 1,0.9,0.8\nangle 45 hotspot 30 falloff 2\n", prefix("Lamp", [0, -4, 6])),
        ),
        ("Came V0.01 Id 2010 Parent 0".into(), format!("{}lens 50\nwidth 320 height 240\n", prefix("Camera", [0, -10, 3]))),
        ("Bone V0.01 Id 2011 Parent 2000".into(), format!("{}Length 1.5\n", prefix("Arm", [1, 0, 0]))),
    ]);
    chunks
}

/// [`scene_chunks`] with the body of the chunk whose header starts with `header` changed by `edit`.
pub fn scene_with(header: &str, edit: impl Fn(&str) -> String) -> Vec<u8> {
    let mut chunks = scene_chunks();
    let c = chunks.iter_mut().find(|(h, _)| h.starts_with(header)).expect("chunk");
    c.1 = edit(&c.1);
    assemble(&chunks)
}

/// A text conversion's copy: every `\n` becomes `\r\n`.
pub fn crlf(bytes: &[u8]) -> Vec<u8> {
    bytes.iter().flat_map(|&b| if b == b'\n' { vec![b'\r', b'\n'] } else { vec![b] }).collect()
}
