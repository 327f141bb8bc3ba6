//! The small fixed-layout chunks: `Unit`, `OLay`, `ObRQ`, `Axes`, `RSOb`, `BitM`.

use crate::binary::cursor::Cursor;
use crate::binary::out::Out;
use crate::model::*;
use crate::Error;

pub fn read_unit(cur: &mut Cursor) -> Result<Unit, Error> {
    Ok(Unit { units: cur.i16("units")? })
}

pub fn write_unit(out: &mut Out, u: &Unit) {
    out.i16(u.units);
}

pub fn read_layer(cur: &mut Cursor) -> Result<Layer, Error> {
    Ok(Layer {
        layer_index: cur.i16("layer index")?,
        show_notebook: cur.i16("show notebook")?,
        object_mode_off: cur.i16("object mode off")?,
    })
}

pub fn write_layer(out: &mut Out, l: &Layer) {
    out.i16(l.layer_index);
    out.i16(l.show_notebook);
    out.i16(l.object_mode_off);
}

pub fn read_radiosity(cur: &mut Cursor) -> Result<RadiosityQuality, Error> {
    Ok(RadiosityQuality {
        quality: cur.i16("radiosity quality")?,
        max_area: cur.i16("max area")?,
        min_area: cur.i16("min area")?,
        mesh_accuracy: cur.i16("mesh accuracy")?,
    })
}

pub fn write_radiosity(out: &mut Out, r: &RadiosityQuality) {
    for v in [r.quality, r.max_area, r.min_area, r.mesh_accuracy] {
        out.i16(v);
    }
}

pub fn read_stream(cur: &mut Cursor) -> Result<Stream, Error> {
    let version = cur.u32("stream version")?;
    let len = cur.u64("stream length")?;
    let len = cur.check_count(len, 1, "stream byte")?;
    Ok(Stream { version, data: cur.take(len, "stream")?.to_vec() })
}

pub fn write_stream(out: &mut Out, s: &Stream) {
    out.u32(s.version);
    out.u64(s.data.len() as u64);
    out.bytes(&s.data);
}

pub fn read_thumbnail(cur: &mut Cursor) -> Result<Thumbnail, Error> {
    let header_len = cur.u32("thumbnail header size")?;
    let header_len = cur.check_count(header_len.into(), 1, "thumbnail header byte")?;
    let header = cur.take(header_len, "thumbnail header")?.to_vec();
    let raw_size = cur.u32("thumbnail pixel size")?;
    let zipped_len = cur.u32("thumbnail zipped size")?;
    let zipped_len = cur.check_count(zipped_len.into(), 1, "thumbnail zipped byte")?;
    let zipped = cur.take(zipped_len, "thumbnail data")?.to_vec();
    Ok(Thumbnail { header, raw_size, zipped })
}

pub fn write_thumbnail(out: &mut Out, t: &Thumbnail) -> Result<(), Error> {
    out.count(t.header.len(), "thumbnail header size")?;
    out.bytes(&t.header);
    out.u32(t.raw_size);
    out.count(t.zipped.len(), "thumbnail zipped size")?;
    out.bytes(&t.zipped);
    Ok(())
}
