//! A JSON description of the built stage, for the web page and the browser
//! tests: stage size and rate, the library (with the character ids used in the
//! SWF and each symbol's bounds) and the instances as the player shows them
//! before any code runs.

use serde::Serialize;

use crate::document::{Document, Drawing, Instance, Symbol};
use crate::drawings::drawing_bounds;
use crate::geometry::{TwipRect, TWIPS_PER_PIXEL};
use crate::swfout::{instance_matrix, plan_library, SymbolPlan, SWF_VERSION};

#[derive(Serialize)]
struct Manifest<'a> {
    source: &'a str,
    movie: MovieJson<'a>,
    swf: SwfJson,
    stage: StageJson,
    symbols: Vec<SymbolJson<'a>>,
    instances: Vec<InstanceJson<'a>>,
}

#[derive(Serialize)]
struct MovieJson<'a> {
    title: Option<&'a str>,
    book_file: Option<&'a str>,
    class: Option<&'a str>,
}

#[derive(Serialize)]
struct SwfJson {
    version: u8,
    compressed: bool,
    frames: u16,
}

#[derive(Serialize)]
struct StageJson {
    width: u16,
    height: u16,
    frame_rate: f64,
    background: String,
}

#[derive(Serialize)]
struct SymbolJson<'a> {
    name: &'a str,
    linkage: Option<&'a str>,
    character_id: u16,
    drawing: DrawingJson,
    /// In pixels, around the registration point, strokes included.
    bounds: BoundsJson,
    /// `_width`/`_height` of an instance at 100% and no rotation.
    width: f64,
    height: f64,
}

#[derive(Serialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
enum DrawingJson {
    Segment {
        pivot_distance: f64,
        thickness: f64,
        fill: String,
        outline: String,
        outline_width: f64,
        pivot_radius: f64,
        pivot_color: String,
    },
    Ball {
        radius: f64,
        color: String,
    },
}

#[derive(Serialize)]
struct BoundsJson {
    x_min: f64,
    x_max: f64,
    y_min: f64,
    y_max: f64,
}

#[derive(Serialize)]
struct InstanceJson<'a> {
    name: &'a str,
    symbol: &'a str,
    depth: u16,
    x: f64,
    y: f64,
    xscale: f64,
    yscale: f64,
    rotation: f64,
    /// `_width`/`_height` as the player reports them for the placed clip.
    width: f64,
    height: f64,
}

/// The manifest as pretty-printed JSON with a final newline.
pub fn manifest_json(source: &str, document: &Document, compressed: bool) -> String {
    let plans = plan_library(document);
    let manifest = Manifest {
        source,
        movie: MovieJson {
            title: document.movie.title.as_deref(),
            book_file: document.movie.book_file.as_deref(),
            class: document.movie.class.as_deref(),
        },
        swf: SwfJson {
            version: SWF_VERSION,
            compressed,
            frames: 1,
        },
        stage: StageJson {
            width: document.stage.width,
            height: document.stage.height,
            frame_rate: document.stage.frame_rate,
            background: document.stage.background.to_hex(),
        },
        symbols: document
            .symbols
            .iter()
            .zip(&plans)
            .map(|(symbol, plan)| symbol_json(symbol, plan))
            .collect(),
        instances: document
            .instances
            .iter()
            .map(|instance| instance_json(document, instance))
            .collect(),
    };
    let mut json =
        serde_json::to_string_pretty(&manifest).expect("the manifest has only plain data");
    json.push('\n');
    json
}

fn symbol_json<'a>(symbol: &'a Symbol, plan: &SymbolPlan) -> SymbolJson<'a> {
    let bounds = drawing_bounds(&symbol.drawing);
    SymbolJson {
        name: &symbol.name,
        linkage: symbol.linkage.as_deref(),
        character_id: plan.sprite_id,
        drawing: drawing_json(&symbol.drawing),
        bounds: BoundsJson {
            x_min: pixels(bounds.x_min),
            x_max: pixels(bounds.x_max),
            y_min: pixels(bounds.y_min),
            y_max: pixels(bounds.y_max),
        },
        width: pixels(bounds.width()),
        height: pixels(bounds.height()),
    }
}

fn drawing_json(drawing: &Drawing) -> DrawingJson {
    match drawing {
        Drawing::Segment(segment) => DrawingJson::Segment {
            pivot_distance: segment.pivot_distance,
            thickness: segment.thickness,
            fill: segment.fill.to_hex(),
            outline: segment.outline.to_hex(),
            outline_width: segment.outline_width,
            pivot_radius: segment.pivot_radius,
            pivot_color: segment.pivot_color.to_hex(),
        },
        Drawing::Ball(ball) => DrawingJson::Ball {
            radius: ball.radius,
            color: ball.color.to_hex(),
        },
    }
}

fn instance_json<'a>(document: &Document, instance: &'a Instance) -> InstanceJson<'a> {
    let symbol = document
        .symbol(&instance.symbol)
        .expect("the reader checked symbol references");
    let placed = placed_bounds(drawing_bounds(&symbol.drawing), instance);
    InstanceJson {
        name: &instance.name,
        symbol: &instance.symbol,
        depth: instance.depth,
        x: instance.x,
        y: instance.y,
        xscale: instance.xscale,
        yscale: instance.yscale,
        rotation: instance.rotation,
        width: pixels(placed.width()),
        height: pixels(placed.height()),
    }
}

/// The symbol's box carried through the placement matrix (the matrix's
/// stored 16.16 values, as the player uses them), boxed again and rounded to
/// twips.
fn placed_bounds(bounds: TwipRect, instance: &Instance) -> TwipRect {
    let matrix = instance_matrix(instance);
    let (a, b, c, d) = (
        matrix.a.to_f64(),
        matrix.b.to_f64(),
        matrix.c.to_f64(),
        matrix.d.to_f64(),
    );
    let corners = [
        (bounds.x_min, bounds.y_min),
        (bounds.x_max, bounds.y_min),
        (bounds.x_min, bounds.y_max),
        (bounds.x_max, bounds.y_max),
    ];
    let transformed: Vec<(i32, i32)> = corners
        .iter()
        .map(|&(x, y)| {
            let (x, y) = (f64::from(x), f64::from(y));
            (
                (a * x + c * y).round() as i32,
                (b * x + d * y).round() as i32,
            )
        })
        .collect();
    TwipRect {
        x_min: transformed.iter().map(|p| p.0).min().unwrap_or(0),
        x_max: transformed.iter().map(|p| p.0).max().unwrap_or(0),
        y_min: transformed.iter().map(|p| p.1).min().unwrap_or(0),
        y_max: transformed.iter().map(|p| p.1).max().unwrap_or(0),
    }
}

fn pixels(twips: i32) -> f64 {
    f64::from(twips) / TWIPS_PER_PIXEL
}
