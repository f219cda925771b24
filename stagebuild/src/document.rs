//! The checked contents of a stage file: what a Flash document holds besides
//! its code (the stage, the library symbols and the instances on frame 1).
//!
//! Values here are already validated; lengths are in pixels, scales in percent
//! and angles in degrees, as Flash's Property and Transform panels show them.

/// A colour as `#RRGGBB`, always opaque.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rgb {
    pub red: u8,
    pub green: u8,
    pub blue: u8,
}

impl Rgb {
    pub const fn new(red: u8, green: u8, blue: u8) -> Self {
        Rgb { red, green, blue }
    }

    /// `#RRGGBB` in upper case, the form the stage files use.
    pub fn to_hex(self) -> String {
        format!("#{:02X}{:02X}{:02X}", self.red, self.green, self.blue)
    }
}

/// Optional notes tying the file to the book (they go to the manifest only).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MovieInfo {
    pub title: Option<String>,
    pub book_file: Option<String>,
    pub class: Option<String>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Stage {
    pub width: u16,
    pub height: u16,
    pub frame_rate: f64,
    pub background: Rgb,
}

/// A library symbol: a movie clip holding one built-in drawing.
#[derive(Clone, Debug, PartialEq)]
pub struct Symbol {
    pub name: String,
    /// Export identifier for `attachMovie`, when the symbol is exported.
    pub linkage: Option<String>,
    pub drawing: Drawing,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Drawing {
    Segment(SegmentDrawing),
    Ball(BallDrawing),
}

impl Drawing {
    pub fn kind(&self) -> &'static str {
        match self {
            Drawing::Segment(_) => "segment",
            Drawing::Ball(_) => "ball",
        }
    }
}

/// Chapter 13's segment: a bar with round ends and a pivot dot at each end;
/// the registration point is the first pivot, the second lies on the x axis.
#[derive(Clone, Debug, PartialEq)]
pub struct SegmentDrawing {
    pub pivot_distance: f64,
    pub thickness: f64,
    pub fill: Rgb,
    pub outline: Rgb,
    /// 0 means a hairline (one screen pixel at any scale).
    pub outline_width: f64,
    /// 0 means no pivot dots.
    pub pivot_radius: f64,
    pub pivot_color: Rgb,
}

/// A filled circle centred on the registration point, without an outline.
#[derive(Clone, Debug, PartialEq)]
pub struct BallDrawing {
    pub radius: f64,
    pub color: Rgb,
}

/// A named instance of a symbol placed on frame 1 of the main timeline.
#[derive(Clone, Debug, PartialEq)]
pub struct Instance {
    pub symbol: String,
    pub name: String,
    pub x: f64,
    pub y: f64,
    pub xscale: f64,
    pub yscale: f64,
    pub rotation: f64,
    pub depth: u16,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Document {
    pub movie: MovieInfo,
    pub stage: Stage,
    pub symbols: Vec<Symbol>,
    pub instances: Vec<Instance>,
}

impl Document {
    pub fn symbol(&self, name: &str) -> Option<&Symbol> {
        self.symbols.iter().find(|symbol| symbol.name == name)
    }
}
