//! Reads a stage file (TOML) into a checked [`Document`].
//!
//! The TOML is parsed into a tree that keeps each key's and value's place in
//! the text, and then walked field by field, so that every problem is reported
//! with the file, line, column and the dotted path of the field, e.g.
//! `ch14_03.toml:12:9: instance[1].scale: expected a number, found a string`.
//! All problems of a file are reported at once, in source order.

use std::ops::Range;

use toml::de::{DeTable, DeValue};
use toml::Spanned;

use crate::diagnostic::{Diagnostic, Diagnostics, SourceMap};
use crate::document::{
    BallDrawing, Document, Drawing, Instance, MovieInfo, Rgb, SegmentDrawing, Stage, Symbol,
};

type Value<'i> = Spanned<DeValue<'i>>;

const TOP_LEVEL_FIELDS: &[&str] = &["movie", "stage", "symbol", "instance"];
const MOVIE_FIELDS: &[&str] = &["title", "book_file", "class"];
const STAGE_FIELDS: &[&str] = &["width", "height", "frame_rate", "background"];
const SYMBOL_FIELDS: &[&str] = &["name", "linkage", "kind"];
const SEGMENT_FIELDS: &[&str] = &[
    "pivot_distance",
    "thickness",
    "fill",
    "outline",
    "outline_width",
    "pivot_radius",
    "pivot_color",
];
const BALL_FIELDS: &[&str] = &["radius", "color"];
const INSTANCE_FIELDS: &[&str] = &[
    "symbol", "name", "x", "y", "scale", "xscale", "yscale", "rotation", "depth",
];

/// Flash stores positions and lengths in twips, 20 to the pixel.
const TWIPS_PER_PIXEL: f64 = 20.0;
/// The SWF header stores the frame rate in 8.8 fixed point.
const FRAME_RATE_STEPS: f64 = 256.0;
/// Timeline depths show in ActionScript as `getDepth() = depth - 16384`; keeping
/// them below 16384 keeps them out of the 0.. range that `attachMovie` uses.
const MAX_TIMELINE_DEPTH: i64 = 16383;

/// Reads and checks a stage file. `file` is the name used in messages.
pub fn read_document(file: &str, text: &str) -> Result<Document, Diagnostics> {
    let map = SourceMap::new(file, text);
    let root = match DeTable::parse(text) {
        Ok(root) => root,
        Err(error) => return Err(Diagnostics(vec![syntax_error(&map, &error)])),
    };
    let mut reader = Reader {
        map,
        errors: Vec::new(),
    };
    let document = reader.read_root(&root);
    reader.into_result(document)
}

fn syntax_error(map: &SourceMap, error: &toml::de::Error) -> Diagnostic {
    let span = error.span().unwrap_or(0..0);
    map.diagnostic(&span, "", format!("TOML syntax error: {}", error.message()))
}

/// The places in the text of the fields that later cross-checks talk about.
struct SymbolPlaces {
    name: Range<usize>,
    linkage: Option<Range<usize>>,
}

struct InstancePlaces {
    symbol: Range<usize>,
    name: Range<usize>,
    depth: Range<usize>,
}

/// A table being read: remembers which of its keys were asked for, so that
/// the rest can be reported as unknown.
struct Fields<'t, 'i> {
    path: String,
    table: &'t DeTable<'i>,
    span: Range<usize>,
    taken: Vec<&'static str>,
}

impl<'t, 'i> Fields<'t, 'i> {
    fn new(path: impl Into<String>, table: &'t DeTable<'i>, span: Range<usize>) -> Self {
        Fields {
            path: path.into(),
            table,
            span,
            taken: Vec::new(),
        }
    }

    fn field_path(&self, key: &str) -> String {
        if self.path.is_empty() {
            key.to_string()
        } else {
            format!("{}.{}", self.path, key)
        }
    }

    fn take(&mut self, key: &'static str) -> Option<&'t Value<'i>> {
        self.taken.push(key);
        self.table.get(key)
    }

    fn has(&self, key: &str) -> bool {
        self.table.get(key).is_some()
    }
}

struct Reader<'s> {
    map: SourceMap<'s>,
    errors: Vec<Diagnostic>,
}

impl<'s> Reader<'s> {
    fn into_result(mut self, document: Option<Document>) -> Result<Document, Diagnostics> {
        match document {
            Some(document) if self.errors.is_empty() => Ok(document),
            _ => {
                // Source order reads best; the sort is stable, so problems at one
                // place keep the order in which they were found.
                self.errors
                    .sort_by_key(|diagnostic| (diagnostic.line, diagnostic.column));
                Err(Diagnostics(self.errors))
            }
        }
    }

    fn error(&mut self, span: &Range<usize>, field: &str, message: impl Into<String>) {
        let diagnostic = self.map.diagnostic(span, field, message);
        self.errors.push(diagnostic);
    }

    // ----- the file's structure -------------------------------------------------

    fn read_root(&mut self, root: &Spanned<DeTable>) -> Option<Document> {
        let mut fields = Fields::new("", root.get_ref(), root.span());
        let movie = match fields.take("movie") {
            Some(value) => self.read_movie(value),
            None => Some(MovieInfo::default()),
        };
        let stage = self
            .required(&mut fields, "stage")
            .and_then(|value| self.read_stage(value));
        let symbols = self.read_each(&mut fields, "symbol", Self::read_symbol);
        let instances = self.read_each(&mut fields, "instance", Self::read_instance);
        self.reject_unknown_fields(&fields, TOP_LEVEL_FIELDS);

        let (symbols, symbol_places) = symbols?;
        let (instances, instance_places) = instances?;
        self.check_symbols_are_distinct(&symbols, &symbol_places);
        self.check_instances(&symbols, &instances, &instance_places);
        Some(Document {
            movie: movie?,
            stage: stage?,
            symbols,
            instances,
        })
    }

    fn read_movie(&mut self, value: &Value) -> Option<MovieInfo> {
        let mut fields = self.table(value, "movie")?;
        let title = self.optional_string(&mut fields, "title");
        let book_file = self.optional_string(&mut fields, "book_file");
        let class = self.optional_class_name(&mut fields, "class");
        self.reject_unknown_fields(&fields, MOVIE_FIELDS);
        Some(MovieInfo {
            title: title?,
            book_file: book_file?,
            class: class?,
        })
    }

    fn read_stage(&mut self, value: &Value) -> Option<Stage> {
        let mut fields = self.table(value, "stage")?;
        let width = self.required_whole(&mut fields, "width", 1, 2880);
        let height = self.required_whole(&mut fields, "height", 1, 2880);
        let frame_rate = self.required_frame_rate(&mut fields);
        let background = self.required(&mut fields, "background").and_then(|value| {
            let path = fields.field_path("background");
            self.color(value, &path)
        });
        self.reject_unknown_fields(&fields, STAGE_FIELDS);
        Some(Stage {
            width: width? as u16,
            height: height? as u16,
            frame_rate: frame_rate?,
            background: background?,
        })
    }

    /// Reads each table of the array `key` (written [[key]]) with `read_one`,
    /// going on past a bad one so that every error is reported; gives the
    /// items and their places only when all of them were read.
    fn read_each<T, P>(
        &mut self,
        root: &mut Fields,
        key: &'static str,
        read_one: impl Fn(&mut Self, &Value, &str) -> Option<(T, P)>,
    ) -> Option<(Vec<T>, Vec<P>)> {
        let tables = self.array_of_tables(root, key)?;
        let mut items = Vec::new();
        let mut places = Vec::new();
        let mut all_read = true;
        for (index, value) in tables.iter().enumerate() {
            match read_one(self, value, &format!("{key}[{index}]")) {
                Some((item, place)) => {
                    items.push(item);
                    places.push(place);
                }
                None => all_read = false,
            }
        }
        all_read.then_some((items, places))
    }

    fn read_symbol(&mut self, value: &Value, path: &str) -> Option<(Symbol, SymbolPlaces)> {
        let mut fields = self.table(value, path)?;
        let name = self.required_name(&mut fields, "name");
        let linkage = self.optional_linkage(&mut fields);
        let kind = self.required_string(&mut fields, "kind");
        let drawing = match kind.as_ref().map(|(kind, span)| (kind.as_str(), span)) {
            Some(("segment", _)) => {
                let drawing = self.read_segment(&mut fields).map(Drawing::Segment);
                self.reject_unknown_fields(&fields, &[SYMBOL_FIELDS, SEGMENT_FIELDS].concat());
                drawing
            }
            Some(("ball", _)) => {
                let drawing = self.read_ball(&mut fields).map(Drawing::Ball);
                self.reject_unknown_fields(&fields, &[SYMBOL_FIELDS, BALL_FIELDS].concat());
                drawing
            }
            Some((other, span)) => {
                let message = format!("unknown kind \"{other}\"; expected \"segment\" or \"ball\"");
                self.error(span, &fields.field_path("kind"), message);
                None
            }
            None => None,
        };
        let (name, name_span) = name?;
        let linkage = linkage?;
        let places = SymbolPlaces {
            name: name_span,
            linkage: linkage.as_ref().map(|(_, span)| span.clone()),
        };
        let symbol = Symbol {
            name,
            linkage: linkage.map(|(id, _)| id),
            drawing: drawing?,
        };
        Some((symbol, places))
    }

    fn read_segment(&mut self, fields: &mut Fields) -> Option<SegmentDrawing> {
        let pivot_distance = self.optional_length(fields, "pivot_distance", 120.0, 1.0, 1000.0);
        let thickness = self.optional_length(fields, "thickness", 20.0, 1.0, 200.0);
        let fill = self.optional_color(fields, "fill", Rgb::new(0xCC, 0xCC, 0xCC));
        let outline = self.optional_color(fields, "outline", Rgb::new(0, 0, 0));
        let outline_width = self.optional_length(fields, "outline_width", 1.0, 0.0, 20.0);
        let pivot_radius = self.optional_length(fields, "pivot_radius", 2.0, 0.0, 100.0);
        let pivot_color = self.optional_color(fields, "pivot_color", Rgb::new(0, 0, 0));
        Some(SegmentDrawing {
            pivot_distance: pivot_distance?,
            thickness: thickness?,
            fill: fill?,
            outline: outline?,
            outline_width: outline_width?,
            pivot_radius: pivot_radius?,
            pivot_color: pivot_color?,
        })
    }

    fn read_ball(&mut self, fields: &mut Fields) -> Option<BallDrawing> {
        let radius = self.optional_length(fields, "radius", 20.0, 1.0, 500.0);
        let color = self.optional_color(fields, "color", Rgb::new(0xFF, 0, 0));
        Some(BallDrawing {
            radius: radius?,
            color: color?,
        })
    }

    fn read_instance(&mut self, value: &Value, path: &str) -> Option<(Instance, InstancePlaces)> {
        let mut fields = self.table(value, path)?;
        let symbol = self.required_string(&mut fields, "symbol");
        let name = self.required_name(&mut fields, "name");
        let x = self.required_position(&mut fields, "x");
        let y = self.required_position(&mut fields, "y");
        let scales = self.read_scales(&mut fields);
        let rotation = self.optional_number(&mut fields, "rotation", 0.0, -180.0, 180.0);
        let depth = self.required(&mut fields, "depth").and_then(|value| {
            let path = fields.field_path("depth");
            let depth = self.whole_number(value, &path, 1, MAX_TIMELINE_DEPTH)?;
            Some((depth as u16, value.span()))
        });
        self.reject_unknown_fields(&fields, INSTANCE_FIELDS);

        let (symbol, symbol_span) = symbol?;
        let (name, name_span) = name?;
        let (depth, depth_span) = depth?;
        let (xscale, yscale) = scales?;
        let instance = Instance {
            symbol,
            name,
            x: x?,
            y: y?,
            xscale,
            yscale,
            rotation: rotation?,
            depth,
        };
        let places = InstancePlaces {
            symbol: symbol_span,
            name: name_span,
            depth: depth_span,
        };
        Some((instance, places))
    }

    /// `scale` sets both axes; `xscale`/`yscale` set one each; none means 100%.
    fn read_scales(&mut self, fields: &mut Fields) -> Option<(f64, f64)> {
        if fields.has("scale") {
            let conflicting: Vec<&'static str> = ["xscale", "yscale"]
                .into_iter()
                .filter(|key| fields.has(key))
                .collect();
            for key in conflicting {
                let span = fields
                    .take(key)
                    .map(|value| value.span())
                    .unwrap_or(fields.span.clone());
                self.error(
                    &span,
                    &fields.field_path(key),
                    "give either scale or xscale/yscale, not both",
                );
            }
            let scale = self.optional_scale(fields, "scale")?;
            return Some((scale, scale));
        }
        let xscale = self.optional_scale(fields, "xscale");
        let yscale = self.optional_scale(fields, "yscale");
        Some((xscale?, yscale?))
    }

    // ----- cross-checks ---------------------------------------------------------

    fn check_symbols_are_distinct(&mut self, symbols: &[Symbol], places: &[SymbolPlaces]) {
        for (index, symbol) in symbols.iter().enumerate() {
            let earlier = symbols[..index]
                .iter()
                .position(|other| other.name == symbol.name);
            if let Some(first) = earlier {
                let message = format!(
                    "duplicate symbol name \"{}\" (first used by symbol[{first}])",
                    symbol.name
                );
                self.error(
                    &places[index].name,
                    &format!("symbol[{index}].name"),
                    message,
                );
            }
            let Some(linkage) = &symbol.linkage else {
                continue;
            };
            let earlier = symbols[..index]
                .iter()
                .position(|other| other.linkage.as_ref() == Some(linkage));
            if let (Some(first), Some(span)) = (earlier, &places[index].linkage) {
                let message = format!(
                    "duplicate linkage identifier \"{linkage}\" (first used by symbol[{first}])"
                );
                self.error(span, &format!("symbol[{index}].linkage"), message);
            }
        }
    }

    fn check_instances(
        &mut self,
        symbols: &[Symbol],
        instances: &[Instance],
        places: &[InstancePlaces],
    ) {
        for (index, instance) in instances.iter().enumerate() {
            if !symbols.iter().any(|symbol| symbol.name == instance.symbol) {
                let message = format!(
                    "no symbol named \"{}\" in the library (it has: {})",
                    instance.symbol,
                    symbol_list(symbols)
                );
                self.error(
                    &places[index].symbol,
                    &format!("instance[{index}].symbol"),
                    message,
                );
            }
            if let Some(first) = instances[..index]
                .iter()
                .position(|other| other.name == instance.name)
            {
                let message = format!(
                    "duplicate instance name \"{}\" (first used by instance[{first}])",
                    instance.name
                );
                self.error(
                    &places[index].name,
                    &format!("instance[{index}].name"),
                    message,
                );
            }
            if let Some(first) = instances[..index]
                .iter()
                .position(|other| other.depth == instance.depth)
            {
                let message = format!(
                    "depth {} is already used by instance[{first}] (\"{}\")",
                    instance.depth, instances[first].name
                );
                self.error(
                    &places[index].depth,
                    &format!("instance[{index}].depth"),
                    message,
                );
            }
        }
    }

    // ----- tables and arrays ----------------------------------------------------

    fn table<'t, 'i>(&mut self, value: &'t Value<'i>, path: &str) -> Option<Fields<'t, 'i>> {
        match value.get_ref() {
            DeValue::Table(table) => Some(Fields::new(path, table, value.span())),
            other => {
                self.error(
                    &value.span(),
                    path,
                    format!("expected a table, found {}", describe(other)),
                );
                None
            }
        }
    }

    /// The elements of an optional `[[key]]` array (empty when absent).
    fn array_of_tables<'t, 'i>(
        &mut self,
        fields: &mut Fields<'t, 'i>,
        key: &'static str,
    ) -> Option<Vec<&'t Value<'i>>> {
        let Some(value) = fields.take(key) else {
            return Some(Vec::new());
        };
        match value.get_ref() {
            DeValue::Array(array) => Some(array.iter().collect()),
            other => {
                let message = format!(
                    "expected an array of tables (write each one under [[{key}]]), found {}",
                    describe(other)
                );
                self.error(&value.span(), key, message);
                None
            }
        }
    }

    fn required<'t, 'i>(
        &mut self,
        fields: &mut Fields<'t, 'i>,
        key: &'static str,
    ) -> Option<&'t Value<'i>> {
        let value = fields.take(key);
        if value.is_none() {
            let span = fields.span.clone();
            self.error(&span, &fields.field_path(key), "missing required field");
        }
        value
    }

    fn reject_unknown_fields(&mut self, fields: &Fields, allowed: &[&str]) {
        for (key, _) in fields.table.iter() {
            let name: &str = key.get_ref();
            if !fields.taken.contains(&name) {
                let message = format!("unknown field; expected one of: {}", allowed.join(", "));
                self.error(&key.span(), &fields.field_path(name), message);
            }
        }
    }

    // ----- strings --------------------------------------------------------------

    fn string(&mut self, value: &Value, path: &str) -> Option<(String, Range<usize>)> {
        match value.get_ref() {
            DeValue::String(text) => Some((text.to_string(), value.span())),
            other => {
                self.error(
                    &value.span(),
                    path,
                    format!("expected a string, found {}", describe(other)),
                );
                None
            }
        }
    }

    fn required_string(
        &mut self,
        fields: &mut Fields,
        key: &'static str,
    ) -> Option<(String, Range<usize>)> {
        let value = self.required(fields, key)?;
        self.string(value, &fields.field_path(key))
    }

    /// `Some(None)` when absent, `None` when present but wrong.
    fn optional_string(
        &mut self,
        fields: &mut Fields,
        key: &'static str,
    ) -> Option<Option<String>> {
        let Some(value) = fields.take(key) else {
            return Some(None);
        };
        let (text, _) = self.string(value, &fields.field_path(key))?;
        Some(Some(text))
    }

    /// Instance and symbol names: ActionScript identifiers, so that code can
    /// say `seg0._x` and `this["seg" + i]`.
    fn required_name(
        &mut self,
        fields: &mut Fields,
        key: &'static str,
    ) -> Option<(String, Range<usize>)> {
        let (name, span) = self.required_string(fields, key)?;
        if !is_identifier(&name) {
            let message = format!("\"{name}\" is not an ActionScript identifier (letters, digits, _ and $, not starting with a digit)");
            self.error(&span, &fields.field_path(key), message);
            return None;
        }
        Some((name, span))
    }

    fn optional_class_name(
        &mut self,
        fields: &mut Fields,
        key: &'static str,
    ) -> Option<Option<String>> {
        let Some(value) = fields.take(key) else {
            return Some(None);
        };
        let path = fields.field_path(key);
        let (name, span) = self.string(value, &path)?;
        if !name.split('.').all(is_identifier) {
            self.error(
                &span,
                &path,
                format!("\"{name}\" is not an ActionScript class name"),
            );
            return None;
        }
        Some(Some(name))
    }

    fn optional_linkage(&mut self, fields: &mut Fields) -> Option<Option<(String, Range<usize>)>> {
        let Some(value) = fields.take("linkage") else {
            return Some(None);
        };
        let path = fields.field_path("linkage");
        let (linkage, span) = self.string(value, &path)?;
        if linkage.is_empty() || linkage.chars().any(char::is_control) {
            self.error(
                &span,
                &path,
                "a linkage identifier must be non-empty, without control characters",
            );
            return None;
        }
        Some(Some((linkage, span)))
    }

    // ----- colours --------------------------------------------------------------

    fn color(&mut self, value: &Value, path: &str) -> Option<Rgb> {
        let (text, span) = self.string(value, path)?;
        let color = parse_hex_color(&text);
        if color.is_none() {
            self.error(
                &span,
                path,
                format!("expected a colour as \"#RRGGBB\", found \"{text}\""),
            );
        }
        color
    }

    fn optional_color(
        &mut self,
        fields: &mut Fields,
        key: &'static str,
        default: Rgb,
    ) -> Option<Rgb> {
        match fields.take(key) {
            Some(value) => self.color(value, &fields.field_path(key)),
            None => Some(default),
        }
    }

    // ----- numbers --------------------------------------------------------------

    fn number(&mut self, value: &Value, path: &str) -> Option<f64> {
        let number = match value.get_ref() {
            DeValue::Integer(integer) => i64::from_str_radix(integer.as_str(), integer.radix())
                .ok()
                .map(|n| n as f64),
            DeValue::Float(float) => float
                .as_str()
                .replace('_', "")
                .parse::<f64>()
                .ok()
                .filter(|n| n.is_finite()),
            other => {
                self.error(
                    &value.span(),
                    path,
                    format!("expected a number, found {}", describe(other)),
                );
                return None;
            }
        };
        if number.is_none() {
            self.error(&value.span(), path, "expected a finite number");
        }
        number
    }

    fn number_in_range(&mut self, value: &Value, path: &str, min: f64, max: f64) -> Option<f64> {
        let number = self.number(value, path)?;
        if !(min..=max).contains(&number) {
            self.error(
                &value.span(),
                path,
                format!("must be between {min} and {max}, found {number}"),
            );
            return None;
        }
        Some(number)
    }

    fn whole_number(&mut self, value: &Value, path: &str, min: i64, max: i64) -> Option<i64> {
        let DeValue::Integer(integer) = value.get_ref() else {
            let found = describe(value.get_ref());
            self.error(
                &value.span(),
                path,
                format!("expected a whole number, found {found}"),
            );
            return None;
        };
        let number = i64::from_str_radix(integer.as_str(), integer.radix()).ok();
        match number {
            Some(number) if (min..=max).contains(&number) => Some(number),
            _ => {
                let message = format!("must be between {min} and {max}, found {integer}");
                self.error(&value.span(), path, message);
                None
            }
        }
    }

    fn required_whole(
        &mut self,
        fields: &mut Fields,
        key: &'static str,
        min: i64,
        max: i64,
    ) -> Option<i64> {
        let value = self.required(fields, key)?;
        self.whole_number(value, &fields.field_path(key), min, max)
    }

    fn optional_number(
        &mut self,
        fields: &mut Fields,
        key: &'static str,
        default: f64,
        min: f64,
        max: f64,
    ) -> Option<f64> {
        match fields.take(key) {
            Some(value) => self.number_in_range(value, &fields.field_path(key), min, max),
            None => Some(default),
        }
    }

    /// A length or position in pixels, which the SWF stores in whole twips.
    fn twips_number(&mut self, value: &Value, path: &str, min: f64, max: f64) -> Option<f64> {
        let number = self.number_in_range(value, path, min, max)?;
        if !is_multiple_of_step(number, TWIPS_PER_PIXEL) {
            let message = format!("{number} is not a whole number of twips (multiples of 0.05 px)");
            self.error(&value.span(), path, message);
            return None;
        }
        Some(number)
    }

    fn required_position(&mut self, fields: &mut Fields, key: &'static str) -> Option<f64> {
        let value = self.required(fields, key)?;
        self.twips_number(value, &fields.field_path(key), -8192.0, 8192.0)
    }

    fn optional_length(
        &mut self,
        fields: &mut Fields,
        key: &'static str,
        default: f64,
        min: f64,
        max: f64,
    ) -> Option<f64> {
        match fields.take(key) {
            Some(value) => self.twips_number(value, &fields.field_path(key), min, max),
            None => Some(default),
        }
    }

    /// Scales are percentages, as in the Transform panel and `_xscale`.
    fn optional_scale(&mut self, fields: &mut Fields, key: &'static str) -> Option<f64> {
        let Some(value) = fields.take(key) else {
            return Some(100.0);
        };
        let path = fields.field_path(key);
        let scale = self.number(value, &path)?;
        if !(1.0..=1000.0).contains(&scale) {
            let message =
                format!("must be between 1 and 1000 percent, found {scale} (50 means half size)");
            self.error(&value.span(), &path, message);
            return None;
        }
        Some(scale)
    }

    fn required_frame_rate(&mut self, fields: &mut Fields) -> Option<f64> {
        let value = self.required(fields, "frame_rate")?;
        let path = fields.field_path("frame_rate");
        let rate = self.number_in_range(value, &path, 0.01, 120.0)?;
        if !is_multiple_of_step(rate, FRAME_RATE_STEPS) {
            let stored = (rate * FRAME_RATE_STEPS).floor() / FRAME_RATE_STEPS;
            let message = format!("{rate} fps cannot be stored exactly (the SWF header keeps 1/256 steps); use {stored}");
            self.error(&value.span(), &path, message);
            return None;
        }
        Some(rate)
    }
}

fn is_multiple_of_step(value: f64, steps_per_unit: f64) -> bool {
    let scaled = value * steps_per_unit;
    (scaled - scaled.round()).abs() < 1e-9
}

fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    let starts_well = chars
        .next()
        .is_some_and(|first| first.is_ascii_alphabetic() || first == '_' || first == '$');
    starts_well && chars.all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '$')
}

fn parse_hex_color(text: &str) -> Option<Rgb> {
    let hex = text.strip_prefix('#')?;
    if hex.len() != 6 || !hex.chars().all(|c| c.is_ascii_hexdigit()) {
        return None;
    }
    let channel = |at: usize| u8::from_str_radix(&hex[at..at + 2], 16).ok();
    Some(Rgb::new(channel(0)?, channel(2)?, channel(4)?))
}

fn symbol_list(symbols: &[Symbol]) -> String {
    if symbols.is_empty() {
        return "no symbols".to_string();
    }
    symbols
        .iter()
        .map(|symbol| symbol.name.as_str())
        .collect::<Vec<_>>()
        .join(", ")
}

fn describe(value: &DeValue) -> &'static str {
    match value {
        DeValue::String(_) => "a string",
        DeValue::Integer(_) => "an integer",
        DeValue::Float(_) => "a decimal number",
        DeValue::Boolean(_) => "a boolean",
        DeValue::Datetime(_) => "a date-time",
        DeValue::Array(_) => "an array",
        DeValue::Table(_) => "a table",
    }
}
