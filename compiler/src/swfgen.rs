//! SWF assembly: compiled action blocks into SWF tags, and tags into bytes.
//!
//! Either a new SWF is made (`-header`), or an input SWF is updated: all its tags are kept
//! byte for byte, except the class sprites (`__Packages.*`) and main call an earlier run
//! put there, which are replaced (unless `-keep`). The classes go into frame `-frame`
//! (default 1), before that frame's `ShowFrame`, as MTASC lays them out.

use std::fmt;
use std::path::Path;

use swf::read::Reader;
use swf::{Color, Compression, ExportedAsset, FileAttributes, Fixed8, Header, Rectangle, Sprite, SwfStr, Tag, TagCode, Twips};

/// Tags whose body starts with the character id they define.
const DEFINITION_TAGS: &[TagCode] = &[
    TagCode::DefineShape,
    TagCode::DefineBits,
    TagCode::DefineButton,
    TagCode::DefineFont,
    TagCode::DefineText,
    TagCode::DefineSound,
    TagCode::DefineBitsLossless,
    TagCode::DefineBitsJpeg2,
    TagCode::DefineShape2,
    TagCode::DefineShape3,
    TagCode::DefineText2,
    TagCode::DefineButton2,
    TagCode::DefineBitsJpeg3,
    TagCode::DefineBitsLossless2,
    TagCode::DefineEditText,
    TagCode::DefineSprite,
    TagCode::DefineMorphShape,
    TagCode::DefineFont2,
    TagCode::DefineVideoStream,
    TagCode::DefineFont3,
    TagCode::DefineShape4,
    TagCode::DefineMorphShape2,
    TagCode::DefineBinaryData,
    TagCode::DefineBitsJpeg4,
    TagCode::DefineFont4,
];

/// Where MTASC starts numbering its class sprites.
const FIRST_CLASS_SPRITE_ID: u16 = 0x5000;

/// Name of the single sprite holding every class with `-group`.
pub const GROUP_EXPORT_NAME: &str = "__Packages.MTASC";

/// First constant of the main-call action block: how a later run recognises it.
pub const MAIN_MARKER: &str = "MTASC_MAIN";

/// `-header w:h:fps[:RRGGBB]`: stage size in pixels, frame rate, optional background.
#[derive(Clone, Debug, PartialEq)]
pub struct HeaderSpec {
    pub width: u32,
    pub height: u32,
    pub fps: f64,
    pub background: Option<u32>,
}

impl HeaderSpec {
    /// Parses MTASC's `width:height:fps` or `width:height:fps:RRGGBB`.
    pub fn parse(text: &str) -> Option<HeaderSpec> {
        let parts: Vec<&str> = text.split(':').collect();
        if parts.len() != 3 && parts.len() != 4 {
            return None;
        }
        let width: u32 = parts[0].trim().parse().ok()?;
        let height: u32 = parts[1].trim().parse().ok()?;
        let fps: f64 = parts[2].trim().parse().ok()?;
        // The SWF stage rectangle holds up to 2^30 twips; fps is 8.8 fixed point.
        if width > 0x3FF_FFFF / 20 || height > 0x3FF_FFFF / 20 || !(0.0..256.0).contains(&fps) {
            return None;
        }
        let background = match parts.get(3) {
            Some(hex) if hex.len() == 6 => Some(u32::from_str_radix(hex, 16).ok()?),
            Some(_) => return None,
            None => None,
        };
        Some(HeaderSpec { width, height, fps, background })
    }
}

/// One compiled action block.
#[derive(Clone, Debug)]
pub struct ClassBlock {
    /// `__Packages.a.b.C`, or [`GROUP_EXPORT_NAME`].
    pub export_name: String,
    /// Action bytes, ending with the `End` action.
    pub actions: Vec<u8>,
}

/// The actions of one frame of the main timeline (`-timeline`), replacing the frame's own.
#[derive(Clone, Debug)]
pub struct FrameScript {
    /// Counted from 1.
    pub frame: u16,
    /// Action bytes, ending with the `End` action.
    pub actions: Vec<u8>,
}

/// Everything needed to produce the output SWF.
pub struct SwfPlan<'a> {
    pub classes: &'a [ClassBlock],
    /// The main-call action block (with `-main`).
    pub main: Option<&'a [u8]>,
    pub header: Option<&'a HeaderSpec>,
    /// The input SWF's bytes (`-swf` that exists); `None` to make a new SWF.
    pub input: Option<&'a [u8]>,
    /// `-version`; otherwise the input's, or 7 for a new SWF.
    pub version: Option<u8>,
    pub frame: u16,
    pub keep: bool,
    /// `-timeline`: frame scripts, each after the classes and main call of its frame.
    pub scripts: &'a [FrameScript],
}

#[derive(Debug, Clone, PartialEq)]
pub enum SwfError {
    Corrupt(String),
    FrameNotFound(u16),
    /// `-timeline` into a movie whose FileAttributes say ActionScript 3: its frames run no
    /// AVM1 actions.
    ActionScript3,
}

impl fmt::Display for SwfError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SwfError::Corrupt(why) => write!(f, "Input swf is corrupted ({why})"),
            SwfError::FrameNotFound(n) => write!(f, "Frame {n} not found in SWF"),
            SwfError::ActionScript3 => write!(f, "Input swf is an ActionScript 3 movie: its frames run no AVM1 actions (-timeline)"),
        }
    }
}

/// A tag of the input, kept as its original bytes.
#[derive(Clone, Copy, Debug)]
struct RawTag<'a> {
    /// `None` for a code the `swf` crate does not know.
    code: Option<TagCode>,
    body: &'a [u8],
    /// Header and body exactly as read.
    bytes: &'a [u8],
}

/// The SWF version the output will have, given the plan (codegen needs it before the SWF is built).
pub fn effective_version(version: Option<u8>, input: Option<&[u8]>) -> Result<u8, SwfError> {
    if let Some(v) = version {
        return Ok(v);
    }
    match input {
        Some(bytes) => Ok(decompress(bytes)?.header.version()),
        None => Ok(7),
    }
}

fn decompress(bytes: &[u8]) -> Result<swf::SwfBuf, SwfError> {
    swf::decompress_swf(bytes).map_err(|e| SwfError::Corrupt(e.to_string()))
}

/// Builds the output SWF's bytes.
pub fn build(plan: &SwfPlan) -> Result<Vec<u8>, SwfError> {
    let input = match plan.input {
        Some(bytes) => Some(decompress(bytes)?),
        None => None,
    };
    let raw_tags = match &input {
        Some(buf) => split_tags(&buf.data, buf.header.version())?,
        None => Vec::new(),
    };
    let version = plan.version.unwrap_or_else(|| input.as_ref().map_or(7, |b| b.header.version()));
    let mut header = match &input {
        Some(buf) => buf.header.swf_header().clone(),
        None => Header::default_with_swf_version(version),
    };
    header.version = version;
    // Written uncompressed, then compressed here (see `zlib_compressed`).
    header.compression = Compression::None;
    if let Some(spec) = plan.header {
        header.stage_size = Rectangle {
            x_min: Twips::ZERO,
            y_min: Twips::ZERO,
            x_max: Twips::new(spec.width as i32 * 20),
            y_max: Twips::new(spec.height as i32 * 20),
        };
        header.frame_rate = Fixed8::from_f64(spec.fps);
    }

    let mut out = Vec::new();
    if input.is_none() {
        write_new_timeline(&mut out, plan, version)?;
    } else {
        write_updated_timeline(&mut out, plan, &raw_tags, version)?;
    }
    out.extend_from_slice(&[0, 0]); // End tag
    header.num_frames = count_frames(&out, version);

    let mut bytes = Vec::new();
    swf::write::write_swf_raw_tags(&header, &out, &mut bytes).map_err(|e| SwfError::Corrupt(e.to_string()))?;
    zlib_compressed(&bytes)
}

/// zlib's best level with its largest hash memory: the output is as small as miniz_oxide's
/// best (within 0.05 %; on the real libraries 3-7 % smaller than MTASC's) in about half the
/// time. Level 6 would take a tenth off a large job's time, but makes every SWF up to 2 %
/// larger, the examples larger than MTASC's (figures: README.md, Benchmarks).
const DEFLATE: zlib_rs::DeflateConfig = zlib_rs::DeflateConfig {
    level: 9,
    method: zlib_rs::Method::Deflated,
    window_bits: 15,
    mem_level: 9,
    strategy: zlib_rs::Strategy::Default,
};

/// An uncompressed SWF (`FWS`) as a zlib one (`CWS`): the same 8-byte header, whose length
/// stays the uncompressed one, then the rest deflated (deterministic: the same bytes in,
/// the same bytes out).
fn zlib_compressed(swf: &[u8]) -> Result<Vec<u8>, SwfError> {
    let (head, body) = swf.split_at(8);
    let mut out = vec![0; 8 + zlib_rs::compress_bound(body.len())];
    let (compressed, code) = zlib_rs::compress_slice(&mut out[8..], body, DEFLATE);
    if code != zlib_rs::ReturnCode::Ok {
        return Err(SwfError::Corrupt(format!("deflate failed: {code:?}")));
    }
    let compressed_len = compressed.len();
    out.truncate(8 + compressed_len);
    out[..8].copy_from_slice(head);
    out[0] = b'C';
    Ok(out)
}

/// A new SWF: background colour, `frame` frames, classes in the last one.
fn write_new_timeline(out: &mut Vec<u8>, plan: &SwfPlan, version: u8) -> Result<(), SwfError> {
    if version >= 8 {
        write_tag(out, &Tag::FileAttributes(FileAttributes::empty()), version);
    }
    let color = plan.header.and_then(|h| h.background).unwrap_or(0xFFFFFF);
    write_tag(out, &Tag::SetBackgroundColor(rgb(color)), version);
    let used = Vec::new();
    let last = plan.scripts.iter().map(|s| s.frame).chain(std::iter::once(plan.frame)).max().unwrap_or(plan.frame);
    for frame in 1..=last {
        if frame == plan.frame {
            write_class_tags(out, plan.classes, &class_sprite_ids(plan.classes.len(), &used), version);
            if let Some(main) = plan.main {
                write_tag(out, &Tag::DoAction(main), version);
            }
        }
        if let Some(script) = script_of(plan, frame) {
            write_tag(out, &Tag::DoAction(&script.actions), version);
        }
        write_tag(out, &Tag::ShowFrame, version);
    }
    Ok(())
}

/// An existing SWF: every tag kept, old classes dropped or replaced, new ones inserted.
fn write_updated_timeline(out: &mut Vec<u8>, plan: &SwfPlan, tags: &[RawTag], version: u8) -> Result<(), SwfError> {
    let mut pending: Vec<&ClassBlock> = plan.classes.iter().collect();
    let mut kept_tags: Vec<Vec<u8>> = Vec::new();
    let used_ids = used_character_ids(tags, plan.keep);
    // DoInitActions registering classes on symbols must run after the classes exist.
    let mut registrations: Vec<&[u8]> = Vec::new();
    let mut frame = 1u16;
    let mut inserted = false;
    let mut i = 0;
    if !plan.scripts.is_empty() && tags.first().is_some_and(is_actionscript3) {
        return Err(SwfError::ActionScript3);
    }
    if version >= 8 && tags.first().and_then(|t| t.code) != Some(TagCode::FileAttributes) {
        kept_tags.push(tag_bytes(&Tag::FileAttributes(FileAttributes::empty()), version));
    }
    while i < tags.len() {
        let tag = tags[i];
        if let Some(export_name) = class_sprite_at(tags, i) {
            handle_old_class(&mut kept_tags, &mut pending, plan, &tags[i..i + 3], &export_name, version);
            i += 3;
            continue;
        }
        match tag.code {
            Some(TagCode::DoAction) if is_main_call(tag.body) => {}
            // `-timeline` replaces the frame's own actions.
            Some(TagCode::DoAction) if script_of(plan, frame).is_some() => {}
            Some(TagCode::DoInitAction) if !inserted && registers_class(tag.body) => registrations.push(tag.bytes),
            Some(TagCode::SetBackgroundColor) if plan.header.and_then(|h| h.background).is_some() => {
                let color = plan.header.and_then(|h| h.background).unwrap_or(0xFFFFFF);
                kept_tags.push(tag_bytes(&Tag::SetBackgroundColor(rgb(color)), version));
            }
            Some(TagCode::ShowFrame) if frame == plan.frame && !inserted => {
                // The frame's own script (a DoAction just before ShowFrame) runs after the classes.
                let frame_script = match kept_tags.last() {
                    Some(last) if tag_code_of(last) == Some(TagCode::DoAction) => kept_tags.pop(),
                    _ => None,
                };
                let ids = class_sprite_ids(pending.len(), &used_ids);
                let classes: Vec<ClassBlock> = pending.iter().map(|c| (*c).clone()).collect();
                let mut inserted_bytes = Vec::new();
                write_class_tags(&mut inserted_bytes, &classes, &ids, version);
                for registration in &registrations {
                    inserted_bytes.extend_from_slice(registration);
                }
                if let Some(main) = plan.main {
                    write_tag(&mut inserted_bytes, &Tag::DoAction(main), version);
                }
                kept_tags.push(inserted_bytes);
                kept_tags.extend(frame_script);
                kept_tags.extend(script_of(plan, frame).map(|s| tag_bytes(&Tag::DoAction(&s.actions), version)));
                kept_tags.push(tag.bytes.to_vec());
                inserted = true;
                frame += 1;
            }
            Some(TagCode::ShowFrame) => {
                kept_tags.extend(script_of(plan, frame).map(|s| tag_bytes(&Tag::DoAction(&s.actions), version)));
                kept_tags.push(tag.bytes.to_vec());
                frame = frame.saturating_add(1);
            }
            _ => kept_tags.push(tag.bytes.to_vec()),
        }
        i += 1;
    }
    if !inserted {
        return Err(SwfError::FrameNotFound(plan.frame));
    }
    if let Some(script) = plan.scripts.iter().find(|s| s.frame >= frame) {
        return Err(SwfError::FrameNotFound(script.frame));
    }
    for bytes in kept_tags {
        out.extend_from_slice(&bytes);
    }
    Ok(())
}

/// A FileAttributes tag whose ActionScript 3 flag is set.
fn is_actionscript3(tag: &RawTag) -> bool {
    tag.code == Some(TagCode::FileAttributes)
        && tag.body.first().is_some_and(|&flags| FileAttributes::from_bits_truncate(flags).contains(FileAttributes::IS_ACTION_SCRIPT_3))
}

/// The `-timeline` script of `frame`, if any.
fn script_of<'p>(plan: &SwfPlan<'p>, frame: u16) -> Option<&'p FrameScript> {
    plan.scripts.iter().find(|s| s.frame == frame)
}

/// A class sprite from an earlier run: dropped, kept (`-keep`), or given the new code in place.
fn handle_old_class(
    kept_tags: &mut Vec<Vec<u8>>,
    pending: &mut Vec<&ClassBlock>,
    plan: &SwfPlan,
    triple: &[RawTag],
    export_name: &str,
    version: u8,
) {
    if !plan.keep || export_name == GROUP_EXPORT_NAME {
        return;
    }
    let id = character_id(triple[0].body).unwrap_or(0);
    kept_tags.push(triple[0].bytes.to_vec());
    kept_tags.push(triple[1].bytes.to_vec());
    match pending.iter().position(|c| c.export_name == export_name) {
        Some(index) => {
            let block = pending.remove(index);
            kept_tags.push(tag_bytes(&Tag::DoInitAction { id, action_data: &block.actions }, version));
        }
        None => kept_tags.push(triple[2].bytes.to_vec()),
    }
}

/// `DefineSprite` + `ExportAssets("__Packages.*")` + `DoInitAction` for that sprite, at `i`.
fn class_sprite_at(tags: &[RawTag], i: usize) -> Option<String> {
    let [sprite, export, init] = tags.get(i..i + 3)? else { return None };
    let codes = [sprite.code, export.code, init.code];
    if codes != [Some(TagCode::DefineSprite), Some(TagCode::ExportAssets), Some(TagCode::DoInitAction)] {
        return None;
    }
    let sprite_id = character_id(sprite.body)?;
    let assets = tag_reader(export.body).read_export_assets().ok()?;
    let [asset] = assets.as_slice() else { return None };
    if asset.id != sprite_id || character_id(init.body)? != sprite_id {
        return None;
    }
    let name = asset.name.to_string_lossy(swf::UTF_8);
    name.starts_with("__Packages.").then_some(name)
}

/// The main call a previous run wrote: its constant pool starts with [`MAIN_MARKER`].
fn is_main_call(actions: &[u8]) -> bool {
    let mut reader = swf::avm1::read::Reader::new(actions, 8);
    match reader.read_action() {
        Ok(swf::avm1::types::Action::ConstantPool(pool)) => pool.strings.first().map(|s| s.as_bytes()) == Some(MAIN_MARKER.as_bytes()),
        _ => false,
    }
}

/// Whether a DoInitAction calls `registerClass` (linking a symbol to an AS2 class).
fn registers_class(body: &[u8]) -> bool {
    body.windows(14).any(|w| w == b"registerClass\0")
}

fn write_class_tags(out: &mut Vec<u8>, classes: &[ClassBlock], ids: &[u16], version: u8) {
    for (class, &id) in classes.iter().zip(ids) {
        write_tag(out, &Tag::DefineSprite(Sprite { id, num_frames: 1, tags: Vec::new() }), version);
        let export = vec![ExportedAsset { id, name: SwfStr::from_utf8_str(&class.export_name) }];
        write_tag(out, &Tag::ExportAssets(export), version);
        write_tag(out, &Tag::DoInitAction { id, action_data: &class.actions }, version);
    }
}

/// `count` fresh sprite ids from [`FIRST_CLASS_SPRITE_ID`] up, skipping ids in use.
fn class_sprite_ids(count: usize, used: &[u16]) -> Vec<u16> {
    let mut ids = Vec::with_capacity(count);
    let mut next = FIRST_CLASS_SPRITE_ID;
    while ids.len() < count {
        if !used.contains(&next) {
            ids.push(next);
        }
        next = next.wrapping_add(1).max(1);
    }
    ids
}

/// Character ids the input defines, leaving out class sprites this run will drop.
fn used_character_ids(tags: &[RawTag], keep: bool) -> Vec<u16> {
    let mut ids = Vec::new();
    let mut i = 0;
    while i < tags.len() {
        if let Some(name) = class_sprite_at(tags, i) {
            if keep && name != GROUP_EXPORT_NAME {
                ids.extend(character_id(tags[i].body));
            }
            i += 3;
            continue;
        }
        if tags[i].code.is_some_and(|code| DEFINITION_TAGS.contains(&code)) {
            ids.extend(character_id(tags[i].body));
        }
        i += 1;
    }
    ids
}

/// Splits a tag stream into raw tags, up to the `End` tag: each tag's header is read by
/// the `swf` crate, its body kept unread.
fn split_tags(data: &[u8], version: u8) -> Result<Vec<RawTag<'_>>, SwfError> {
    let mut tags = Vec::new();
    let mut reader = Reader::new(data, version);
    while !reader.get_ref().is_empty() {
        let start = data.len() - reader.get_ref().len();
        let truncated = || SwfError::Corrupt(format!("tag at byte {start} runs past the end of the file"));
        let (code, length) = reader.read_tag_code_and_length().map_err(|_| truncated())?;
        let rest = reader.get_ref();
        let body = rest.get(..length).ok_or_else(truncated)?;
        let code = TagCode::from_u16(code);
        if code == Some(TagCode::End) {
            return Ok(tags);
        }
        let end = data.len() - rest.len() + length;
        tags.push(RawTag { code, body, bytes: &data[start..end] });
        *reader.get_mut() = &rest[length..];
    }
    // Some tools omit the End tag: what was read is complete.
    Ok(tags)
}

fn count_frames(tag_stream: &[u8], version: u8) -> u16 {
    let tags = split_tags(tag_stream, version).unwrap_or_default();
    tags.iter().filter(|t| t.code == Some(TagCode::ShowFrame)).count() as u16
}

/// The code of a tag written out (`kept_tags`).
fn tag_code_of(bytes: &[u8]) -> Option<TagCode> {
    tag_reader(bytes).read_tag_code().ok().and_then(TagCode::from_u16)
}

/// The character id a definition tag's body starts with.
fn character_id(body: &[u8]) -> Option<u16> {
    tag_reader(body).read_character_id().ok()
}

/// The `swf` crate's reader on a tag's bytes. The SWF version matters to none of the
/// reads made here (class names are UTF-8 in every version MTASC writes).
fn tag_reader(bytes: &[u8]) -> Reader<'_> {
    Reader::new(bytes, 8)
}

fn rgb(color: u32) -> Color {
    Color { r: (color >> 16) as u8, g: (color >> 8) as u8, b: color as u8, a: 255 }
}

fn tag_bytes(tag: &Tag, version: u8) -> Vec<u8> {
    let mut out = Vec::new();
    write_tag(&mut out, tag, version);
    out
}

fn write_tag(out: &mut Vec<u8>, tag: &Tag, version: u8) {
    // Writing these few tag kinds to a Vec cannot fail.
    let _ = swf::write::write_tag(tag, version, &mut *out);
}

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename, so
/// that the output is never half written.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let file_name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "out.swf".into());
    let temp = path.with_file_name(format!(".{file_name}.{}.tmp", std::process::id()));
    let result = std::fs::write(&temp, bytes).and_then(|_| std::fs::rename(&temp, path));
    if result.is_err() {
        let _ = std::fs::remove_file(&temp);
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(bytes: &[u8]) -> swf::SwfBuf {
        swf::decompress_swf(bytes).expect("valid SWF")
    }

    fn class(name: &str, marker: u8) -> ClassBlock {
        // Push Int(marker); Pop; End
        ClassBlock { export_name: name.into(), actions: vec![0x96, 5, 0, 7, marker, 0, 0, 0, 0x17, 0] }
    }

    fn plan<'a>(classes: &'a [ClassBlock], header: Option<&'a HeaderSpec>, input: Option<&'a [u8]>) -> SwfPlan<'a> {
        SwfPlan { classes, main: None, header, input, version: None, frame: 1, keep: false, scripts: &[] }
    }

    #[test]
    fn header_parses_pixels_fps_and_colour() {
        assert_eq!(HeaderSpec::parse("550:400:24"), Some(HeaderSpec { width: 550, height: 400, fps: 24.0, background: None }));
        assert_eq!(HeaderSpec::parse("10:20:12.5:FF0000").unwrap().background, Some(0xFF0000));
        assert_eq!(HeaderSpec::parse("10:20"), None);
        assert_eq!(HeaderSpec::parse("a:20:12"), None);
        assert_eq!(HeaderSpec::parse("10:20:12:red"), None);
    }

    #[test]
    fn new_swf_has_header_background_and_one_frame() {
        let spec = HeaderSpec::parse("550:400:24").unwrap();
        let bytes = build(&plan(&[], Some(&spec), None)).unwrap();
        assert_eq!(&bytes[..3], b"CWS");
        let buf = parse(&bytes);
        let swf = swf::parse_swf(&buf).unwrap();
        assert_eq!(swf.header.version(), 7);
        assert_eq!(swf.header.stage_size().x_max, Twips::new(11000));
        assert_eq!(swf.header.stage_size().y_max, Twips::new(8000));
        assert_eq!(swf.header.frame_rate(), Fixed8::from_f64(24.0));
        assert_eq!(swf.header.num_frames(), 1);
        assert_eq!(swf.tags, vec![Tag::SetBackgroundColor(Color { r: 255, g: 255, b: 255, a: 255 }), Tag::ShowFrame]);
    }

    #[test]
    fn version_8_gets_file_attributes_first() {
        let spec = HeaderSpec::parse("100:100:12").unwrap();
        let mut p = plan(&[], Some(&spec), None);
        p.version = Some(8);
        let bytes = build(&p).unwrap();
        let buf = parse(&bytes);
        let swf = swf::parse_swf(&buf).unwrap();
        assert!(matches!(swf.tags[0], Tag::FileAttributes(_)));
    }

    #[test]
    fn classes_go_in_a_sprite_each_before_show_frame() {
        let spec = HeaderSpec::parse("100:100:12").unwrap();
        let classes = [class("__Packages.A", 1), class("__Packages.b.B", 2)];
        let bytes = build(&plan(&classes, Some(&spec), None)).unwrap();
        let buf = parse(&bytes);
        let swf = swf::parse_swf(&buf).unwrap();
        let names: Vec<String> = swf
            .tags
            .iter()
            .filter_map(|t| match t {
                Tag::ExportAssets(e) => Some(e[0].name.to_string_lossy(swf::UTF_8)),
                _ => None,
            })
            .collect();
        assert_eq!(names, ["__Packages.A", "__Packages.b.B"]);
        assert!(matches!(swf.tags[1], Tag::DefineSprite(Sprite { id: 0x5000, num_frames: 1, .. })));
        assert!(matches!(swf.tags[3], Tag::DoInitAction { id: 0x5000, .. }));
        assert!(matches!(swf.tags.last(), Some(Tag::ShowFrame)));
    }

    /// A stage SWF with a shape, a placed instance and a frame script over two frames.
    fn stage_swf() -> Vec<u8> {
        let header = Header {
            compression: Compression::Zlib,
            version: 8,
            stage_size: Rectangle { x_min: Twips::ZERO, y_min: Twips::ZERO, x_max: Twips::new(2000), y_max: Twips::new(2000) },
            frame_rate: Fixed8::from_f64(30.0),
            num_frames: 2,
        };
        let frame_script: &[u8] = &[0x07, 0x00]; // Stop; End
        let tags = vec![
            Tag::FileAttributes(FileAttributes::empty()),
            Tag::SetBackgroundColor(rgb(0x336699)),
            Tag::DefineSprite(Sprite { id: 1, num_frames: 1, tags: vec![Tag::ShowFrame] }),
            Tag::DoAction(frame_script),
            Tag::ShowFrame,
            Tag::ShowFrame,
        ];
        let mut bytes = Vec::new();
        swf::write_swf(&header, &tags, &mut bytes).unwrap();
        bytes
    }

    fn tags_of(bytes: &[u8]) -> Vec<String> {
        let buf = parse(bytes);
        let swf = swf::parse_swf(&buf).unwrap();
        swf.tags
            .iter()
            .map(|t| match t {
                Tag::ExportAssets(e) => format!("Export({})", e[0].name.to_string_lossy(swf::UTF_8)),
                Tag::DefineSprite(s) => format!("Sprite({})", s.id),
                Tag::DoInitAction { id, action_data } => format!("Init({id},{})", action_data.get(4).copied().unwrap_or(0)),
                Tag::DoAction(_) => "DoAction".into(),
                Tag::ShowFrame => "ShowFrame".into(),
                Tag::FileAttributes(_) => "FileAttributes".into(),
                Tag::SetBackgroundColor(c) => format!("Bg({:02X}{:02X}{:02X})", c.r, c.g, c.b),
                other => format!("{other:?}"),
            })
            .collect()
    }

    #[test]
    fn update_keeps_every_tag_and_inserts_before_the_frame_script() {
        let input = stage_swf();
        let classes = [class("__Packages.A", 1)];
        let out = build(&plan(&classes, None, Some(&input))).unwrap();
        assert_eq!(
            tags_of(&out),
            ["FileAttributes", "Bg(336699)", "Sprite(1)", "Sprite(20480)", "Export(__Packages.A)", "Init(20480,1)", "DoAction", "ShowFrame", "ShowFrame"]
        );
        let buf = parse(&out);
        assert_eq!(buf.header.version(), 8, "input version kept");
        assert_eq!(buf.header.num_frames(), 2);
    }

    #[test]
    fn second_run_replaces_old_classes_unless_keep() {
        let input = stage_swf();
        let first = build(&plan(&[class("__Packages.A", 1), class("__Packages.Old", 9)], None, Some(&input))).unwrap();
        let second = build(&plan(&[class("__Packages.A", 2)], None, Some(&first))).unwrap();
        assert_eq!(
            tags_of(&second),
            ["FileAttributes", "Bg(336699)", "Sprite(1)", "Sprite(20480)", "Export(__Packages.A)", "Init(20480,2)", "DoAction", "ShowFrame", "ShowFrame"]
        );
        let replacement = [class("__Packages.A", 3)];
        let mut keep = plan(&replacement, None, Some(&first));
        keep.keep = true;
        let kept = build(&keep).unwrap();
        assert_eq!(
            tags_of(&kept),
            [
                "FileAttributes", "Bg(336699)", "Sprite(1)",
                "Sprite(20480)", "Export(__Packages.A)", "Init(20480,3)",
                "Sprite(20481)", "Export(__Packages.Old)", "Init(20481,9)",
                "DoAction", "ShowFrame", "ShowFrame"
            ]
        );
    }

    /// The raw tags of a SWF, each as its bytes.
    fn raw_tags(bytes: &[u8]) -> Vec<Vec<u8>> {
        let buf = parse(bytes);
        split_tags(&buf.data, buf.header.version()).unwrap().iter().map(|t| t.bytes.to_vec()).collect()
    }

    fn script(frame: u16, marker: u8) -> FrameScript {
        // Push marker; Pop; End
        FrameScript { frame, actions: vec![0x96, 0x02, 0x00, 0x07, marker, 0x17, 0x00] }
    }

    #[test]
    fn timeline_scripts_replace_the_frames_actions_and_keep_every_other_tag_byte_for_byte() {
        let input = stage_swf();
        let scripts = [script(1, 0x41), script(2, 0x42)];
        let classes = [class("__Packages.A", 1)];
        let mut p = plan(&classes, None, Some(&input));
        p.main = Some(&[0x00]);
        p.scripts = &scripts;
        let out = build(&p).unwrap();
        assert_eq!(
            tags_of(&out),
            ["FileAttributes", "Bg(336699)", "Sprite(1)", "Sprite(20480)", "Export(__Packages.A)", "Init(20480,1)", "DoAction", "DoAction", "ShowFrame", "DoAction", "ShowFrame"]
        );
        let (before, after) = (raw_tags(&input), raw_tags(&out));
        let do_action = |t: &Vec<u8>| tag_code_of(t) == Some(TagCode::DoAction);
        let kept: Vec<&Vec<u8>> = before.iter().filter(|t| !do_action(t)).collect();
        let added_by_the_class = |name: &str| name == "Sprite(20480)" || name.starts_with("Export(") || name.starts_with("Init(");
        let written: Vec<&Vec<u8>> =
            after.iter().zip(tags_of(&out)).filter(|(t, name)| !do_action(t) && !added_by_the_class(name)).map(|(t, _)| t).collect();
        assert_eq!(kept, written, "every tag but the frame's actions, byte for byte, in order");
        let actions: Vec<Vec<u8>> = after.iter().filter(|t| do_action(t)).map(|t| t[2..].to_vec()).collect();
        assert_eq!(actions, [vec![0x00], scripts[0].actions.clone(), scripts[1].actions.clone()], "main call, then frame 1's script; frame 2's");
        assert_eq!(parse(&out).header.num_frames(), 2);
    }

    #[test]
    fn a_timeline_script_past_the_last_frame_is_refused() {
        let input = stage_swf();
        let scripts = [script(3, 0x41)];
        let mut p = plan(&[], None, Some(&input));
        p.scripts = &scripts;
        assert_eq!(build(&p).unwrap_err().to_string(), "Frame 3 not found in SWF");
    }

    #[test]
    fn a_new_swf_gets_as_many_frames_as_its_last_script() {
        let header = HeaderSpec { width: 100, height: 100, fps: 24.0, background: None };
        let scripts = [script(3, 0x43)];
        let mut p = plan(&[], Some(&header), None);
        p.scripts = &scripts;
        let out = build(&p).unwrap();
        assert_eq!(tags_of(&out), ["Bg(FFFFFF)", "ShowFrame", "ShowFrame", "DoAction", "ShowFrame"]);
    }

    #[test]
    fn a_timeline_script_into_an_actionscript_3_movie_is_refused() {
        let mut input = stage_swf();
        let mut buf = parse(&input).data;
        let at = buf.windows(2).position(|w| w == [0x44, 0x11]).unwrap();
        buf[at + 2] = FileAttributes::IS_ACTION_SCRIPT_3.bits() as u8;
        let header = parse(&input).header.swf_header().clone();
        input.clear();
        swf::write::write_swf_raw_tags(&header, &buf, &mut input).unwrap();
        let scripts = [script(1, 0x41)];
        let mut p = plan(&[], None, Some(&input));
        p.scripts = &scripts;
        assert_eq!(build(&p).unwrap_err().to_string(), "Input swf is an ActionScript 3 movie: its frames run no AVM1 actions (-timeline)");
    }

    #[test]
    fn an_avm1_movie_of_swf_10_keeps_its_version() {
        let mut input = stage_swf();
        input[3] = 10; // the header's version byte; FileAttributes says AVM1
        assert_eq!(effective_version(None, Some(&input)).unwrap(), 10);
        let scripts = [script(1, 0x41)];
        let mut p = plan(&[], None, Some(&input));
        p.scripts = &scripts;
        p.version = Some(effective_version(None, Some(&input)).unwrap());
        assert_eq!(parse(&build(&p).unwrap()).header.version(), 10);
    }

    #[test]
    fn frame_option_targets_a_later_frame_or_fails() {
        let input = stage_swf();
        let classes = [class("__Packages.A", 1)];
        let mut p = plan(&classes, None, Some(&input));
        p.frame = 2;
        let out = build(&p).unwrap();
        let tags = tags_of(&out);
        assert_eq!(&tags[tags.len() - 4..], ["Sprite(20480)", "Export(__Packages.A)", "Init(20480,1)", "ShowFrame"]);
        p.frame = 3;
        assert_eq!(build(&p), Err(SwfError::FrameNotFound(3)));
    }

    #[test]
    fn header_overrides_size_and_fps_of_an_input() {
        let input = stage_swf();
        let spec = HeaderSpec::parse("550:400:24").unwrap();
        let out = build(&plan(&[], Some(&spec), Some(&input))).unwrap();
        let buf = parse(&out);
        assert_eq!(buf.header.stage_size().x_max, Twips::new(11000));
        assert_eq!(buf.header.frame_rate(), Fixed8::from_f64(24.0));
        assert_eq!(tags_of(&out)[1], "Bg(336699)", "background kept when -header gives none");
    }

    #[test]
    fn main_call_is_replaced_on_update() {
        let input = stage_swf();
        let main: Vec<u8> = {
            let mut a = crate::codegen::asm::Assembler::new();
            a.action(swf::avm1::types::Action::ConstantPool(swf::avm1::types::ConstantPool {
                strings: vec![SwfStr::from_utf8_str(MAIN_MARKER)],
            }));
            a.finish(true).unwrap()
        };
        let mut p = plan(&[], None, Some(&input));
        p.main = Some(&main);
        let once = build(&p).unwrap();
        let mut again = plan(&[], None, Some(&once));
        again.main = Some(&main);
        let twice = build(&again).unwrap();
        assert_eq!(tags_of(&once), tags_of(&twice));
        assert_eq!(tags_of(&twice).iter().filter(|t| *t == "DoAction").count(), 2, "main + frame script");
    }

    #[test]
    fn symbol_class_registrations_move_after_the_classes() {
        let header = Header {
            compression: Compression::None,
            version: 8,
            stage_size: Rectangle::default(),
            frame_rate: Fixed8::from_f64(12.0),
            num_frames: 1,
        };
        // Object.registerClass("clip", Seg): names pushed as strings, then End.
        let mut registration = vec![0x96, 15, 0, 0];
        registration.extend_from_slice(b"registerClass\0");
        registration.push(0);
        let tags = vec![
            Tag::DefineSprite(Sprite { id: 1, num_frames: 1, tags: vec![Tag::ShowFrame] }),
            Tag::DoInitAction { id: 1, action_data: &registration },
            Tag::ShowFrame,
        ];
        let mut input = Vec::new();
        swf::write_swf(&header, &tags, &mut input).unwrap();
        let classes = [class("__Packages.Seg", 1)];
        let out = build(&plan(&classes, None, Some(&input))).unwrap();
        assert_eq!(
            tags_of(&out),
            ["FileAttributes", "Sprite(1)", "Sprite(20480)", "Export(__Packages.Seg)", "Init(20480,1)", "Init(1,114)", "ShowFrame"]
        );
    }

    #[test]
    fn garbage_is_reported_as_corrupt() {
        assert!(matches!(build(&plan(&[], None, Some(b"not a swf at all"))), Err(SwfError::Corrupt(_))));
    }

    #[test]
    fn output_is_deterministic() {
        let input = stage_swf();
        let classes = [class("__Packages.A", 1)];
        assert_eq!(build(&plan(&classes, None, Some(&input))).unwrap(), build(&plan(&classes, None, Some(&input))).unwrap());
    }
}
