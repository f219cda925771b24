//! The SWF a stage file becomes, decoded back with the `swf` crate's reader.

use fla2swf::{build, BuildOptions};
use swf::{Compression, PlaceObjectAction, ShapeRecord, Tag, Twips};

/// ch14_08's layout: a segment symbol, a ball symbol exported as "ball", and
/// three instances given out of depth order.
const BALL_AND_ARM: &str = r##"
[stage]
width = 550
height = 400
frame_rate = 24
background = "#FFFFFF"

[[symbol]]
name = "segment"
kind = "segment"

[[symbol]]
name = "ball"
linkage = "ballExport"
kind = "ball"

[[instance]]
symbol = "ball"
name = "ball"
x = 60
y = 60
depth = 3

[[instance]]
symbol = "segment"
name = "seg0"
x = 335
y = 300
scale = 50
depth = 1

[[instance]]
symbol = "segment"
name = "seg1"
x = 275.5
y = 300.05
xscale = 50
yscale = 200
rotation = 90
depth = 2
"##;

fn swf_of(text: &str, compress: bool) -> Vec<u8> {
    build("t.toml", text, BuildOptions { compress })
        .expect("the test file is valid")
        .swf
}

/// Runs `check` on the decoded movie.
fn with_decoded<R>(bytes: &[u8], check: impl FnOnce(&swf::Swf) -> R) -> R {
    let buffer = swf::decompress_swf(bytes).expect("the SWF decompresses");
    let movie = swf::parse_swf(&buffer).expect("the SWF parses");
    check(&movie)
}

fn tag_name(tag: &Tag) -> String {
    match tag {
        Tag::FileAttributes(_) => "FileAttributes".into(),
        Tag::SetBackgroundColor(_) => "SetBackgroundColor".into(),
        Tag::DefineShape(shape) => format!("DefineShape{}#{}", shape.version, shape.id),
        Tag::DefineSprite(sprite) => format!("DefineSprite#{}", sprite.id),
        Tag::ExportAssets(_) => "ExportAssets".into(),
        Tag::PlaceObject(place) => format!("PlaceObject{}@{}", place.version, place.depth),
        Tag::ShowFrame => "ShowFrame".into(),
        other => format!("{other:?}"),
    }
}

fn placed<'a>(movie: &'a swf::Swf, name: &str) -> &'a swf::PlaceObject<'a> {
    movie
        .tags
        .iter()
        .find_map(|tag| match tag {
            Tag::PlaceObject(place) if place.name.is_some_and(|placed| placed == name) => {
                Some(&**place)
            }
            _ => None,
        })
        .unwrap_or_else(|| panic!("no instance named {name}"))
}

/// The named instance's matrix as raw fixed-point numbers:
/// ((a, b, c, d) in 16.16, (tx, ty) in twips).
fn matrix_of(movie: &swf::Swf, name: &str) -> ((i32, i32, i32, i32), (i32, i32)) {
    let matrix = placed(movie, name).matrix.expect("instances have a matrix");
    (
        (
            matrix.a.get(),
            matrix.b.get(),
            matrix.c.get(),
            matrix.d.get(),
        ),
        (matrix.tx.get(), matrix.ty.get()),
    )
}

fn shape(movie: &swf::Swf, id: u16) -> swf::Shape {
    movie
        .tags
        .iter()
        .find_map(|tag| match tag {
            Tag::DefineShape(shape) if shape.id == id => Some((**shape).clone()),
            _ => None,
        })
        .unwrap_or_else(|| panic!("no shape {id}"))
}

fn twips_rect(rect: &swf::Rectangle<Twips>) -> (i32, i32, i32, i32) {
    (
        rect.x_min.get(),
        rect.x_max.get(),
        rect.y_min.get(),
        rect.y_max.get(),
    )
}

#[test]
fn the_header_is_swf_8_at_the_stage_size_and_rate_with_one_frame() {
    with_decoded(&swf_of(BALL_AND_ARM, false), |movie| {
        let header = &movie.header;
        assert_eq!(header.version(), 8);
        assert_eq!(header.compression(), Compression::None);
        assert_eq!(twips_rect(header.stage_size()), (0, 11000, 0, 8000));
        assert_eq!(header.frame_rate().to_f64(), 24.0);
        assert_eq!(header.num_frames(), 1);
        assert_eq!(
            header.background_color(),
            Some(swf::Color {
                r: 255,
                g: 255,
                b: 255,
                a: 255
            })
        );
    });
}

#[test]
fn tags_come_in_flash_order_with_instances_by_depth() {
    let names = with_decoded(&swf_of(BALL_AND_ARM, false), |movie| {
        movie.tags.iter().map(tag_name).collect::<Vec<_>>()
    });
    assert_eq!(
        names,
        vec![
            "FileAttributes",
            "SetBackgroundColor",
            "DefineShape1#1",
            "DefineShape1#2",
            "DefineSprite#3",
            "DefineShape1#4",
            "DefineSprite#5",
            "ExportAssets",
            "PlaceObject2@1",
            "PlaceObject2@2",
            "PlaceObject2@3",
            "ShowFrame",
        ]
    );
}

#[test]
fn file_attributes_declare_an_actionscript_2_movie() {
    with_decoded(&swf_of(BALL_AND_ARM, false), |movie| {
        assert!(matches!(&movie.tags[0], Tag::FileAttributes(flags) if flags.is_empty()));
    });
}

#[test]
fn each_symbol_sprite_holds_its_shapes_bottom_first_and_one_frame() {
    with_decoded(&swf_of(BALL_AND_ARM, false), |movie| {
        let Tag::DefineSprite(segment) = &movie.tags[4] else {
            panic!("tag 4 is not a sprite")
        };
        assert_eq!(segment.num_frames, 1);
        let contents: Vec<(u16, PlaceObjectAction)> = segment
            .tags
            .iter()
            .filter_map(|tag| match tag {
                Tag::PlaceObject(place) => Some((place.depth, place.action)),
                _ => None,
            })
            .collect();
        assert_eq!(
            contents,
            vec![
                (1, PlaceObjectAction::Place(1)),
                (2, PlaceObjectAction::Place(2))
            ]
        );
        assert!(matches!(segment.tags.last(), Some(Tag::ShowFrame)));
    });
}

#[test]
fn a_linkage_identifier_exports_the_symbols_sprite() {
    with_decoded(&swf_of(BALL_AND_ARM, false), |movie| {
        let Tag::ExportAssets(exports) = &movie.tags[7] else {
            panic!("tag 7 is not ExportAssets")
        };
        assert_eq!(exports.len(), 1);
        assert_eq!(exports[0].id, 5);
        assert_eq!(exports[0].name, "ballExport");
    });
}

#[test]
fn instances_carry_their_names_and_sprite_ids() {
    with_decoded(&swf_of(BALL_AND_ARM, false), |movie| {
        assert_eq!(placed(movie, "seg0").action, PlaceObjectAction::Place(3));
        assert_eq!(placed(movie, "seg1").action, PlaceObjectAction::Place(3));
        assert_eq!(placed(movie, "ball").action, PlaceObjectAction::Place(5));
    });
}

#[test]
fn a_half_size_instance_has_scale_half_and_its_position_in_twips() {
    with_decoded(&swf_of(BALL_AND_ARM, false), |movie| {
        let (scale_and_skew, translation) = matrix_of(movie, "seg0");
        assert_eq!(scale_and_skew, (32768, 0, 0, 32768));
        assert_eq!(translation, (6700, 6000));
    });
}

#[test]
fn a_rotated_instance_with_unequal_scales_has_the_rotation_in_its_matrix() {
    // 90 degrees: x axis -> down (b = xscale), y axis -> left (c = -yscale)
    with_decoded(&swf_of(BALL_AND_ARM, false), |movie| {
        let (scale_and_skew, translation) = matrix_of(movie, "seg1");
        assert_eq!(scale_and_skew, (0, 32768, -131072, 0));
        assert_eq!(translation, (5510, 6001));
    });
}

#[test]
fn an_unscaled_instance_has_the_identity_scale() {
    with_decoded(&swf_of(BALL_AND_ARM, false), |movie| {
        let (scale_and_skew, translation) = matrix_of(movie, "ball");
        assert_eq!(scale_and_skew, (65536, 0, 0, 65536));
        assert_eq!(translation, (1200, 1200));
    });
}

#[test]
fn the_segment_bar_is_140_by_20_px_plus_half_its_1_px_stroke() {
    with_decoded(&swf_of(BALL_AND_ARM, false), |movie| {
        let bar = shape(movie, 1);
        assert_eq!(twips_rect(&bar.shape_bounds), (-210, 2610, -210, 210));
        assert_eq!(
            bar.styles.fill_styles,
            vec![swf::FillStyle::Color(swf::Color {
                r: 0xCC,
                g: 0xCC,
                b: 0xCC,
                a: 255
            })]
        );
        assert_eq!(bar.styles.line_styles.len(), 1);
        assert_eq!(bar.styles.line_styles[0].width().get(), 20);
    });
}

#[test]
fn the_pivot_dots_sit_on_both_pivots() {
    with_decoded(&swf_of(BALL_AND_ARM, false), |movie| {
        let dots = shape(movie, 2);
        // radius 2 px round (0, 0) and (120, 0)
        assert_eq!(twips_rect(&dots.shape_bounds), (-40, 2440, -40, 40));
        assert!(dots.styles.line_styles.is_empty());
    });
}

#[test]
fn the_ball_is_exactly_40_px_wide_and_high() {
    with_decoded(&swf_of(BALL_AND_ARM, false), |movie| {
        let ball = shape(movie, 4);
        assert_eq!(twips_rect(&ball.shape_bounds), (-400, 400, -400, 400));
        assert_eq!(
            ball.styles.fill_styles,
            vec![swf::FillStyle::Color(swf::Color {
                r: 255,
                g: 0,
                b: 0,
                a: 255
            })]
        );
        assert!(ball.styles.line_styles.is_empty());
    });
}

/// Walks the edge records: counts curves and lines and checks that every
/// contour ends where it started.
fn edge_summary(shape: &swf::Shape) -> (usize, usize, usize) {
    let (mut curves, mut lines, mut contours) = (0, 0, 0);
    let mut position = (0, 0);
    let mut contour_start = None;
    for record in &shape.shape {
        match record {
            ShapeRecord::StyleChange(change) => {
                if let Some(start) = contour_start {
                    assert_eq!(
                        position, start,
                        "a contour of shape {} is not closed",
                        shape.id
                    );
                }
                if let Some(to) = change.move_to {
                    position = (to.x.get(), to.y.get());
                    contour_start = Some(position);
                    contours += 1;
                }
            }
            ShapeRecord::StraightEdge { delta } => {
                lines += 1;
                position = (position.0 + delta.dx.get(), position.1 + delta.dy.get());
            }
            ShapeRecord::CurvedEdge {
                control_delta,
                anchor_delta,
            } => {
                curves += 1;
                position = (
                    position.0 + control_delta.dx.get() + anchor_delta.dx.get(),
                    position.1 + control_delta.dy.get() + anchor_delta.dy.get(),
                );
            }
        }
    }
    assert_eq!(
        Some(position),
        contour_start,
        "the last contour of shape {} is not closed",
        shape.id
    );
    (curves, lines, contours)
}

#[test]
fn outlines_are_closed_quadratic_curves_and_lines() {
    with_decoded(&swf_of(BALL_AND_ARM, false), |movie| {
        // bar: two straight sides, four 45-degree curves round each end
        assert_eq!(edge_summary(&shape(movie, 1)), (8, 2, 1));
        // dots: two circles of eight curves
        assert_eq!(edge_summary(&shape(movie, 2)), (16, 0, 2));
        assert_eq!(edge_summary(&shape(movie, 4)), (8, 0, 1));
    });
}

#[test]
fn the_bar_starts_at_its_top_left_corner_filled_on_the_right() {
    with_decoded(&swf_of(BALL_AND_ARM, false), |movie| {
        let ShapeRecord::StyleChange(start) = &shape(movie, 1).shape[0] else {
            panic!("no style change first")
        };
        let to = start.move_to.expect("the first record moves to the start");
        assert_eq!((to.x.get(), to.y.get()), (0, -200));
        assert_eq!(
            (start.fill_style_0, start.fill_style_1, start.line_style),
            (Some(0), Some(1), Some(1))
        );
    });
}

#[test]
fn the_same_file_gives_the_same_bytes() {
    assert_eq!(swf_of(BALL_AND_ARM, false), swf_of(BALL_AND_ARM, false));
    assert_eq!(swf_of(BALL_AND_ARM, true), swf_of(BALL_AND_ARM, true));
}

#[test]
fn a_compressed_movie_holds_the_same_tags() {
    let plain = swf_of(BALL_AND_ARM, false);
    let compressed = swf_of(BALL_AND_ARM, true);
    assert_eq!(&compressed[..3], b"CWS");
    assert_eq!(&plain[..3], b"FWS");
    let plain_tags = with_decoded(&plain, |movie| format!("{:?}", movie.tags));
    let compressed_tags = with_decoded(&compressed, |movie| {
        assert_eq!(movie.header.compression(), Compression::Zlib);
        format!("{:?}", movie.tags)
    });
    assert_eq!(plain_tags, compressed_tags);
}

#[test]
fn the_manifest_describes_stage_symbols_and_instances() {
    let manifest = build("t.toml", BALL_AND_ARM, BuildOptions::default())
        .unwrap()
        .manifest;
    let json: serde_json::Value = serde_json::from_str(&manifest).unwrap();
    assert_eq!(json["source"], "t.toml");
    assert_eq!(json["stage"]["width"], 550);
    assert_eq!(json["stage"]["height"], 400);
    assert_eq!(json["stage"]["frame_rate"], 24.0);
    assert_eq!(json["stage"]["background"], "#FFFFFF");
    assert_eq!(json["swf"]["version"], 8);
    assert_eq!(json["symbols"][0]["name"], "segment");
    assert_eq!(json["symbols"][0]["character_id"], 3);
    assert_eq!(json["symbols"][0]["width"], 141.0);
    assert_eq!(json["symbols"][0]["height"], 21.0);
    assert_eq!(json["symbols"][0]["bounds"]["x_min"], -10.5);
    assert_eq!(json["symbols"][0]["drawing"]["kind"], "segment");
    assert_eq!(json["symbols"][1]["linkage"], "ballExport");
    assert_eq!(json["symbols"][1]["width"], 40.0);
    assert_eq!(json["instances"][0]["name"], "ball");
    assert_eq!(json["instances"][0]["width"], 40.0);
    assert_eq!(json["instances"][1]["name"], "seg0");
    assert_eq!(json["instances"][1]["xscale"], 50.0);
    assert_eq!(json["instances"][1]["width"], 70.5);
    assert_eq!(json["instances"][1]["height"], 10.5);
    // seg1 is turned 90 degrees, 50% along its length and 200% across it
    assert_eq!(json["instances"][2]["width"], 42.0);
    assert_eq!(json["instances"][2]["height"], 70.5);
    assert!(manifest.ends_with("}\n"));
}

#[test]
fn an_empty_stage_has_only_the_frame() {
    let text = "[stage]\nwidth = 100\nheight = 50\nframe_rate = 12.5\nbackground = \"#102030\"\n";
    with_decoded(&swf_of(text, false), |movie| {
        let names: Vec<String> = movie.tags.iter().map(tag_name).collect();
        assert_eq!(
            names,
            vec!["FileAttributes", "SetBackgroundColor", "ShowFrame"]
        );
        assert_eq!(movie.header.frame_rate().to_f64(), 12.5);
        assert_eq!(
            movie.header.background_color(),
            Some(swf::Color {
                r: 0x10,
                g: 0x20,
                b: 0x30,
                a: 255
            })
        );
    });
}
