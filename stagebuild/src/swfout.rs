//! Turns a checked [`Document`] into the tags of a one-frame SWF 8 movie and
//! writes them with the `swf` crate.
//!
//! Tag order, as Flash 8 publishes a stage: FileAttributes, SetBackgroundColor,
//! then per symbol its shapes and its DefineSprite, ExportAssets for the
//! symbols with a linkage identifier, a PlaceObject2 per instance (by depth)
//! and one ShowFrame. Character ids are handed out in file order, each
//! symbol's shapes before its sprite, so the same file always gives the same
//! bytes.

use swf::{
    CharacterId, Color, Compression, ExportedAsset, FileAttributes, FillStyle, Fixed16, Fixed8,
    Header, LineStyle, Matrix, PlaceObject, PlaceObjectAction, Point, PointDelta, Rectangle, Shape,
    ShapeFlag, ShapeRecord, ShapeStyles, Sprite, StyleChangeData, SwfStr, Tag, Twips,
};

use crate::document::{Document, Instance, Rgb, Symbol};
use crate::drawings::{drawing_art, Art};
use crate::geometry::{pixels_to_twips, Contour, Edge, TwipPoint, TwipRect};

/// The SWF version Flash 8 publishes.
pub const SWF_VERSION: u8 = 8;

/// DefineShape (the first version): opaque colours and plain strokes are all
/// these drawings need, and every player reads it.
const SHAPE_VERSION: u8 = 1;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BuildOptions {
    /// zlib-compress the body (a `CWS` file) instead of writing `FWS`.
    pub compress: bool,
}

/// Where one symbol went in the SWF.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SymbolPlan {
    pub sprite_id: CharacterId,
    pub shape_ids: Vec<CharacterId>,
    pub art: Vec<Art>,
}

/// The character ids of every symbol, in file order.
pub fn plan_library(document: &Document) -> Vec<SymbolPlan> {
    let mut next_id: CharacterId = 1;
    let mut take_id = || {
        let id = next_id;
        next_id += 1;
        id
    };
    document
        .symbols
        .iter()
        .map(|symbol| {
            let art = drawing_art(&symbol.drawing);
            let shape_ids = art.iter().map(|_| take_id()).collect();
            SymbolPlan {
                sprite_id: take_id(),
                shape_ids,
                art,
            }
        })
        .collect()
}

/// The complete SWF file.
pub fn swf_bytes(document: &Document, options: BuildOptions) -> Result<Vec<u8>, swf::error::Error> {
    let plans = plan_library(document);
    let tags = movie_tags(document, &plans);
    let mut bytes = Vec::new();
    swf::write_swf(&header(document, options), &tags, &mut bytes)?;
    Ok(bytes)
}

fn header(document: &Document, options: BuildOptions) -> Header {
    let stage = &document.stage;
    Header {
        compression: if options.compress {
            Compression::Zlib
        } else {
            Compression::None
        },
        version: SWF_VERSION,
        stage_size: Rectangle {
            x_min: Twips::ZERO,
            x_max: Twips::from_pixels_i32(i32::from(stage.width)),
            y_min: Twips::ZERO,
            y_max: Twips::from_pixels_i32(i32::from(stage.height)),
        },
        // The reader only lets through rates that are whole 1/256 steps.
        frame_rate: Fixed8::from_bits((stage.frame_rate * 256.0).round() as i16),
        num_frames: 1,
    }
}

fn movie_tags<'a>(document: &'a Document, plans: &[SymbolPlan]) -> Vec<Tag<'a>> {
    let mut tags = vec![
        // No flags: an ActionScript 1/2 movie with Flash 8's default local
        // playback security (local files only).
        Tag::FileAttributes(FileAttributes::empty()),
        Tag::SetBackgroundColor(color(document.stage.background)),
    ];
    for plan in plans {
        tags.extend(symbol_tags(plan));
    }
    let exports = exported_assets(&document.symbols, plans);
    if !exports.is_empty() {
        tags.push(Tag::ExportAssets(exports));
    }
    for instance in instances_by_depth(document) {
        let sprite_id = sprite_id_of(document, plans, &instance.symbol);
        tags.push(place_instance(instance, sprite_id));
    }
    tags.push(Tag::ShowFrame);
    tags
}

fn symbol_tags<'a>(plan: &SymbolPlan) -> Vec<Tag<'a>> {
    let mut tags: Vec<Tag> = plan
        .shape_ids
        .iter()
        .zip(&plan.art)
        .map(|(&id, art)| Tag::DefineShape(Box::new(shape(id, art))))
        .collect();
    let mut sprite_tags: Vec<Tag> = plan
        .shape_ids
        .iter()
        .enumerate()
        .map(|(layer, &id)| Tag::PlaceObject(Box::new(place(id, layer as u16 + 1, None, None))))
        .collect();
    sprite_tags.push(Tag::ShowFrame);
    tags.push(Tag::DefineSprite(Sprite {
        id: plan.sprite_id,
        num_frames: 1,
        tags: sprite_tags,
    }));
    tags
}

fn exported_assets<'a>(symbols: &'a [Symbol], plans: &[SymbolPlan]) -> Vec<ExportedAsset<'a>> {
    symbols
        .iter()
        .zip(plans)
        .filter_map(|(symbol, plan)| {
            let linkage = symbol.linkage.as_deref()?;
            Some(ExportedAsset {
                id: plan.sprite_id,
                name: SwfStr::from_utf8_str(linkage),
            })
        })
        .collect()
}

/// Instances in stacking order, bottom first, as Flash writes a frame.
fn instances_by_depth(document: &Document) -> Vec<&Instance> {
    let mut instances: Vec<&Instance> = document.instances.iter().collect();
    instances.sort_by_key(|instance| instance.depth);
    instances
}

fn sprite_id_of(document: &Document, plans: &[SymbolPlan], symbol_name: &str) -> CharacterId {
    let index = document
        .symbols
        .iter()
        .position(|symbol| symbol.name == symbol_name)
        .expect("the reader checked that every instance names a library symbol");
    plans[index].sprite_id
}

fn place_instance(instance: &Instance, sprite_id: CharacterId) -> Tag<'_> {
    let matrix = instance_matrix(instance);
    let name = SwfStr::from_utf8_str(&instance.name);
    Tag::PlaceObject(Box::new(place(
        sprite_id,
        instance.depth,
        Some(matrix),
        Some(name),
    )))
}

fn place<'a>(
    id: CharacterId,
    depth: u16,
    matrix: Option<Matrix>,
    name: Option<&'a SwfStr>,
) -> PlaceObject<'a> {
    PlaceObject {
        version: 2,
        action: PlaceObjectAction::Place(id),
        depth,
        matrix,
        color_transform: None,
        ratio: None,
        name,
        clip_depth: None,
        class_name: None,
        filters: None,
        background_color: None,
        blend_mode: None,
        clip_actions: None,
        has_image: false,
        is_bitmap_cached: None,
        is_visible: None,
        amf_data: None,
    }
}

/// Scale, then rotate, then move, as `_xscale`, `_yscale`, `_rotation`, `_x`
/// and `_y` combine in the player.
pub fn instance_matrix(instance: &Instance) -> Matrix {
    let radians = instance.rotation.to_radians();
    let (sin, cos) = radians.sin_cos();
    let x_scale = instance.xscale / 100.0;
    let y_scale = instance.yscale / 100.0;
    Matrix {
        a: fixed16(x_scale * cos),
        b: fixed16(x_scale * sin),
        c: fixed16(-y_scale * sin),
        d: fixed16(y_scale * cos),
        tx: Twips::new(pixels_to_twips(instance.x)),
        ty: Twips::new(pixels_to_twips(instance.y)),
    }
}

/// Nearest 16.16 value (the crate's own conversion truncates, which would
/// turn cos(0) computed as 0.99999... into less than one).
fn fixed16(value: f64) -> Fixed16 {
    Fixed16::from_bits((value * 65536.0).round() as i32)
}

fn color(rgb: Rgb) -> Color {
    Color {
        r: rgb.red,
        g: rgb.green,
        b: rgb.blue,
        a: 255,
    }
}

fn shape(id: CharacterId, art: &Art) -> Shape {
    let line_styles = art
        .outline
        .iter()
        .map(|outline| {
            LineStyle::new()
                .with_width(Twips::new(i32::from(outline.width)))
                .with_color(color(outline.color))
        })
        .collect();
    let styles = ShapeStyles {
        fill_styles: vec![FillStyle::Color(color(art.fill))],
        line_styles,
    };
    let line_style = art.outline.map(|_| 1);
    let records = art
        .contours
        .iter()
        .flat_map(|contour| contour_records(contour, line_style))
        .collect();
    Shape {
        version: SHAPE_VERSION,
        id,
        shape_bounds: rectangle(art.shape_bounds()),
        edge_bounds: rectangle(art.edge_bounds()),
        flags: ShapeFlag::empty(),
        styles,
        shape: records,
    }
}

/// A move to the contour's start, then its edges. The contours are drawn
/// clockwise on screen, so the fill lies to the right of each edge: fill
/// style 1 in SWF terms.
fn contour_records(contour: &Contour, line_style: Option<u32>) -> Vec<ShapeRecord> {
    let mut records = vec![ShapeRecord::StyleChange(Box::new(StyleChangeData {
        move_to: Some(Point::new(
            Twips::new(contour.start.x),
            Twips::new(contour.start.y),
        )),
        fill_style_0: Some(0),
        fill_style_1: Some(1),
        line_style: Some(line_style.unwrap_or(0)),
        new_styles: None,
    }))];
    let mut current = contour.start;
    for edge in &contour.edges {
        records.push(edge_record(current, edge));
        current = edge.end();
    }
    records
}

fn edge_record(from: TwipPoint, edge: &Edge) -> ShapeRecord {
    match *edge {
        Edge::Line { to } => ShapeRecord::StraightEdge {
            delta: delta(from, to),
        },
        Edge::Curve { control, to } => ShapeRecord::CurvedEdge {
            control_delta: delta(from, control),
            anchor_delta: delta(control, to),
        },
    }
}

fn delta(from: TwipPoint, to: TwipPoint) -> PointDelta<Twips> {
    PointDelta::new(Twips::new(to.x - from.x), Twips::new(to.y - from.y))
}

fn rectangle(rect: TwipRect) -> Rectangle<Twips> {
    Rectangle {
        x_min: Twips::new(rect.x_min),
        x_max: Twips::new(rect.x_max),
        y_min: Twips::new(rect.y_min),
        y_max: Twips::new(rect.y_max),
    }
}
