//! Reading stage files: what a good file gives, and the exact message for
//! every kind of mistake.

use fla2swf::document::{Drawing, Rgb};
use fla2swf::reader::read_document;

/// Lines 1-5.
const STAGE: &str =
    "[stage]\nwidth = 550\nheight = 400\nframe_rate = 24\nbackground = \"#FFFFFF\"\n";
/// Lines 6-8.
const SEGMENT: &str = "[[symbol]]\nname = \"segment\"\nkind = \"segment\"\n";
/// Lines 9-15 when it follows STAGE and SEGMENT.
const SEG0: &str = "[[instance]]\nsymbol = \"segment\"\nname = \"seg0\"\nx = 275\ny = 200\nscale = 50\ndepth = 1\n";

fn with_instances(instances: &str) -> String {
    format!("{STAGE}{SEGMENT}{instances}")
}

/// The messages for a file that must not read.
fn errors(text: &str) -> Vec<String> {
    match read_document("t.toml", text) {
        Ok(_) => panic!("expected errors, the file read fine:\n{text}"),
        Err(diagnostics) => diagnostics.0.iter().map(ToString::to_string).collect(),
    }
}

fn single_error(text: &str) -> String {
    let errors = errors(text);
    assert_eq!(errors.len(), 1, "expected one error, got {errors:?}");
    errors.into_iter().next().unwrap()
}

// ----- good files -----------------------------------------------------------------

#[test]
fn a_good_file_reads_into_its_stage_symbols_and_instances() {
    let text = format!(
        "[movie]\ntitle = \"T\"\nbook_file = \"ch14_03.fla\"\nclass = \"Ch14_03\"\n{}",
        with_instances(&format!("{SEG0}\n[[instance]]\nsymbol = \"segment\"\nname = \"seg1\"\nx = 215.5\ny = -3.25\nxscale = 50\nyscale = 25\nrotation = -45\ndepth = 2\n"))
    );
    let document = read_document("t.toml", &text).unwrap();
    assert_eq!(document.movie.title.as_deref(), Some("T"));
    assert_eq!(document.movie.book_file.as_deref(), Some("ch14_03.fla"));
    assert_eq!(document.movie.class.as_deref(), Some("Ch14_03"));
    assert_eq!((document.stage.width, document.stage.height), (550, 400));
    assert_eq!(document.stage.frame_rate, 24.0);
    assert_eq!(document.stage.background, Rgb::new(255, 255, 255));
    assert_eq!(document.symbols.len(), 1);
    assert_eq!(document.symbols[0].name, "segment");
    assert_eq!(document.symbols[0].linkage, None);
    let seg1 = &document.instances[1];
    assert_eq!(seg1.name, "seg1");
    assert_eq!(seg1.symbol, "segment");
    assert_eq!((seg1.x, seg1.y), (215.5, -3.25));
    assert_eq!(
        (seg1.xscale, seg1.yscale, seg1.rotation, seg1.depth),
        (50.0, 25.0, -45.0, 2)
    );
    let seg0 = &document.instances[0];
    assert_eq!((seg0.xscale, seg0.yscale, seg0.rotation), (50.0, 50.0, 0.0));
}

#[test]
fn omitted_drawing_settings_take_the_documented_defaults() {
    let text = format!("{STAGE}{SEGMENT}[[symbol]]\nname = \"ball\"\nkind = \"ball\"\n");
    let document = read_document("t.toml", &text).unwrap();
    let Drawing::Segment(segment) = &document.symbols[0].drawing else {
        panic!("not a segment")
    };
    assert_eq!(segment.pivot_distance, 120.0);
    assert_eq!(segment.thickness, 20.0);
    assert_eq!(segment.fill, Rgb::new(0xCC, 0xCC, 0xCC));
    assert_eq!(segment.outline, Rgb::new(0, 0, 0));
    assert_eq!(segment.outline_width, 1.0);
    assert_eq!(segment.pivot_radius, 2.0);
    assert_eq!(segment.pivot_color, Rgb::new(0, 0, 0));
    let Drawing::Ball(ball) = &document.symbols[1].drawing else {
        panic!("not a ball")
    };
    assert_eq!(ball.radius, 20.0);
    assert_eq!(ball.color, Rgb::new(0xFF, 0, 0));
    assert!(document.instances.is_empty());
}

#[test]
fn an_instance_without_scale_or_rotation_is_at_100_percent_and_0_degrees() {
    let text = with_instances(&SEG0.replace("scale = 50\n", ""));
    let document = read_document("t.toml", &text).unwrap();
    let seg0 = &document.instances[0];
    assert_eq!(
        (seg0.xscale, seg0.yscale, seg0.rotation),
        (100.0, 100.0, 0.0)
    );
}

#[test]
fn settings_of_a_segment_and_a_linkage_identifier_are_read() {
    let text = format!(
        "{STAGE}[[symbol]]\nname = \"segment\"\nlinkage = \"seg-export\"\nkind = \"segment\"\npivot_distance = 100\nthickness = 10.5\nfill = \"#abcdef\"\noutline = \"#123456\"\noutline_width = 0\npivot_radius = 0\npivot_color = \"#FF00FF\"\n"
    );
    let document = read_document("t.toml", &text).unwrap();
    assert_eq!(document.symbols[0].linkage.as_deref(), Some("seg-export"));
    let Drawing::Segment(segment) = &document.symbols[0].drawing else {
        panic!("not a segment")
    };
    assert_eq!((segment.pivot_distance, segment.thickness), (100.0, 10.5));
    assert_eq!(segment.fill, Rgb::new(0xAB, 0xCD, 0xEF));
    assert_eq!(segment.outline, Rgb::new(0x12, 0x34, 0x56));
    assert_eq!((segment.outline_width, segment.pivot_radius), (0.0, 0.0));
    assert_eq!(segment.pivot_color, Rgb::new(0xFF, 0, 0xFF));
}

// ----- syntax and structure ---------------------------------------------------------

#[test]
fn a_toml_syntax_error_names_its_place() {
    assert_eq!(
        single_error("[stage]\nwidth = 550\nheight = \n"),
        "t.toml:3:10: TOML syntax error: string values must be quoted, expected literal string"
    );
}

#[test]
fn a_missing_stage_is_reported_at_the_top_of_the_file() {
    assert_eq!(
        single_error(SEGMENT),
        "t.toml:1:1: stage: missing required field"
    );
}

#[test]
fn an_unknown_top_level_table_is_reported_at_its_key() {
    assert_eq!(
        single_error(&format!("{STAGE}[layers]\nname = \"x\"\n")),
        "t.toml:6:2: layers: unknown field; expected one of: movie, stage, symbol, instance"
    );
}

#[test]
fn a_single_symbol_table_instead_of_an_array_is_refused() {
    assert_eq!(
        single_error(&format!("{STAGE}[symbol]\nname = \"segment\"\n")),
        "t.toml:6:1: symbol: expected an array of tables (write each one under [[symbol]]), found a table"
    );
}

#[test]
fn the_stage_must_be_a_table() {
    assert_eq!(
        single_error("stage = 5\n"),
        "t.toml:1:9: stage: expected a table, found an integer"
    );
}

// ----- fields: missing, unknown, wrong type ----------------------------------------

#[test]
fn a_missing_instance_field_is_reported_at_the_instance_header() {
    assert_eq!(
        single_error(&with_instances(&SEG0.replace("name = \"seg0\"\n", ""))),
        "t.toml:9:1: instance[0].name: missing required field"
    );
}

#[test]
fn a_missing_stage_field_is_reported_at_the_stage_header() {
    assert_eq!(
        single_error(&STAGE.replace("frame_rate = 24\n", "")),
        "t.toml:1:1: stage.frame_rate: missing required field"
    );
}

#[test]
fn an_unknown_instance_field_lists_the_known_ones() {
    assert_eq!(
        single_error(&with_instances(&SEG0.replace("depth = 1\n", "depth = 1\ncolour = \"red\"\n"))),
        "t.toml:16:1: instance[0].colour: unknown field; expected one of: symbol, name, x, y, scale, xscale, yscale, rotation, depth"
    );
}

#[test]
fn a_string_where_a_number_belongs_is_a_type_error() {
    assert_eq!(
        single_error(&with_instances(
            &SEG0.replace("scale = 50", "scale = \"big\"")
        )),
        "t.toml:14:9: instance[0].scale: expected a number, found a string"
    );
}

#[test]
fn the_second_instance_is_named_by_its_index() {
    let second = SEG0
        .replace("seg0", "seg1")
        .replace("depth = 1", "depth = 2")
        .replace("x = 275", "x = true");
    assert_eq!(
        single_error(&with_instances(&format!("{SEG0}{second}"))),
        "t.toml:19:5: instance[1].x: expected a number, found a boolean"
    );
}

#[test]
fn a_number_where_a_string_belongs_is_a_type_error() {
    assert_eq!(
        single_error(&with_instances(
            &SEG0.replace("name = \"seg0\"", "name = 7")
        )),
        "t.toml:11:8: instance[0].name: expected a string, found an integer"
    );
}

#[test]
fn a_decimal_where_a_whole_number_belongs_is_refused() {
    assert_eq!(
        single_error(&STAGE.replace("width = 550", "width = 550.5")),
        "t.toml:2:9: stage.width: expected a whole number, found a decimal number"
    );
}

#[test]
fn a_colour_must_be_hash_and_six_hex_digits() {
    assert_eq!(
        single_error(&STAGE.replace("\"#FFFFFF\"", "\"white\"")),
        "t.toml:5:14: stage.background: expected a colour as \"#RRGGBB\", found \"white\""
    );
}

#[test]
fn an_unknown_symbol_kind_is_refused() {
    assert_eq!(
        single_error(&format!(
            "{STAGE}{}",
            SEGMENT.replace("kind = \"segment\"", "kind = \"box\"")
        )),
        "t.toml:8:8: symbol[0].kind: unknown kind \"box\"; expected \"segment\" or \"ball\""
    );
}

#[test]
fn a_setting_of_the_other_kind_is_an_unknown_field() {
    assert_eq!(
        single_error(&format!("{STAGE}[[symbol]]\nname = \"ball\"\nkind = \"ball\"\nthickness = 20\n")),
        "t.toml:9:1: symbol[0].thickness: unknown field; expected one of: name, linkage, kind, radius, color"
    );
}

#[test]
fn scale_and_xscale_together_are_refused() {
    assert_eq!(
        single_error(&with_instances(
            &SEG0.replace("scale = 50\n", "scale = 50\nxscale = 40\n")
        )),
        "t.toml:15:10: instance[0].xscale: give either scale or xscale/yscale, not both"
    );
}

#[test]
fn an_instance_name_must_be_an_actionscript_identifier() {
    assert_eq!(
        single_error(&with_instances(&SEG0.replace("\"seg0\"", "\"seg 0\""))),
        "t.toml:11:8: instance[0].name: \"seg 0\" is not an ActionScript identifier (letters, digits, _ and $, not starting with a digit)"
    );
}

#[test]
fn the_class_must_be_an_actionscript_class_name() {
    assert_eq!(
        single_error(&format!("[movie]\nclass = \"Ch14-01\"\n{STAGE}")),
        "t.toml:2:9: movie.class: \"Ch14-01\" is not an ActionScript class name"
    );
}

#[test]
fn an_empty_linkage_identifier_is_refused() {
    assert_eq!(
        single_error(&format!("{STAGE}[[symbol]]\nname = \"segment\"\nlinkage = \"\"\nkind = \"segment\"\n")),
        "t.toml:8:11: symbol[0].linkage: a linkage identifier must be non-empty, without control characters"
    );
}

// ----- ranges -------------------------------------------------------------------

#[test]
fn a_stage_wider_than_flash_allows_is_out_of_range() {
    assert_eq!(
        single_error(&STAGE.replace("width = 550", "width = 3000")),
        "t.toml:2:9: stage.width: must be between 1 and 2880, found 3000"
    );
}

#[test]
fn a_frame_rate_above_120_is_out_of_range() {
    assert_eq!(
        single_error(&STAGE.replace("frame_rate = 24", "frame_rate = 200")),
        "t.toml:4:14: stage.frame_rate: must be between 0.01 and 120, found 200"
    );
}

#[test]
fn a_frame_rate_the_header_cannot_hold_is_refused_with_the_nearest_one() {
    assert_eq!(
        single_error(&STAGE.replace("frame_rate = 24", "frame_rate = 29.97")),
        "t.toml:4:14: stage.frame_rate: 29.97 fps cannot be stored exactly (the SWF header keeps 1/256 steps); use 29.96875"
    );
}

#[test]
fn depth_zero_and_depths_past_the_timeline_range_are_refused() {
    assert_eq!(
        single_error(&with_instances(&SEG0.replace("depth = 1", "depth = 0"))),
        "t.toml:15:9: instance[0].depth: must be between 1 and 16383, found 0"
    );
    assert_eq!(
        single_error(&with_instances(&SEG0.replace("depth = 1", "depth = 16384"))),
        "t.toml:15:9: instance[0].depth: must be between 1 and 16383, found 16384"
    );
}

#[test]
fn a_scale_written_as_a_fraction_is_caught() {
    assert_eq!(
        single_error(&with_instances(&SEG0.replace("scale = 50", "scale = 0.5"))),
        "t.toml:14:9: instance[0].scale: must be between 1 and 1000 percent, found 0.5 (50 means half size)"
    );
}

#[test]
fn a_rotation_outside_the_players_range_is_refused() {
    assert_eq!(
        single_error(&with_instances(
            &SEG0.replace("depth = 1", "depth = 1\nrotation = 270")
        )),
        "t.toml:16:12: instance[0].rotation: must be between -180 and 180, found 270"
    );
}

#[test]
fn a_position_between_twips_is_refused() {
    assert_eq!(
        single_error(&with_instances(&SEG0.replace("x = 275", "x = 100.123"))),
        "t.toml:12:5: instance[0].x: 100.123 is not a whole number of twips (multiples of 0.05 px)"
    );
}

#[test]
fn a_ball_without_size_is_refused() {
    assert_eq!(
        single_error(&format!(
            "{STAGE}[[symbol]]\nname = \"ball\"\nkind = \"ball\"\nradius = 0\n"
        )),
        "t.toml:9:10: symbol[0].radius: must be between 1 and 500, found 0"
    );
}

// ----- cross-references -------------------------------------------------------------

#[test]
fn an_instance_of_a_symbol_not_in_the_library_is_refused() {
    assert_eq!(
        single_error(&with_instances(&SEG0.replace("symbol = \"segment\"", "symbol = \"segmnet\""))),
        "t.toml:10:10: instance[0].symbol: no symbol named \"segmnet\" in the library (it has: segment)"
    );
}

#[test]
fn two_instances_with_one_name_are_refused() {
    let second = SEG0.replace("depth = 1", "depth = 2");
    assert_eq!(
        single_error(&with_instances(&format!("{SEG0}{second}"))),
        "t.toml:18:8: instance[1].name: duplicate instance name \"seg0\" (first used by instance[0])"
    );
}

#[test]
fn two_instances_at_one_depth_are_refused() {
    let second = SEG0.replace("seg0", "seg1");
    assert_eq!(
        single_error(&with_instances(&format!("{SEG0}{second}"))),
        "t.toml:22:9: instance[1].depth: depth 1 is already used by instance[0] (\"seg0\")"
    );
}

#[test]
fn two_symbols_with_one_name_are_refused() {
    assert_eq!(
        single_error(&format!("{STAGE}{SEGMENT}{SEGMENT}")),
        "t.toml:10:8: symbol[1].name: duplicate symbol name \"segment\" (first used by symbol[0])"
    );
}

#[test]
fn two_symbols_with_one_linkage_identifier_are_refused() {
    let text = format!(
        "{STAGE}[[symbol]]\nname = \"a\"\nlinkage = \"x\"\nkind = \"ball\"\n[[symbol]]\nname = \"b\"\nlinkage = \"x\"\nkind = \"ball\"\n"
    );
    assert_eq!(
        single_error(&text),
        "t.toml:12:11: symbol[1].linkage: duplicate linkage identifier \"x\" (first used by symbol[0])"
    );
}

#[test]
fn all_problems_of_a_file_are_reported_in_source_order() {
    let text = with_instances(
        &SEG0
            .replace("x = 275", "x = \"a\"")
            .replace("depth = 1", "depth = 1\nzoom = 2"),
    )
    .replace("height = 400", "height = 0");
    assert_eq!(
        errors(&text),
        vec![
            "t.toml:3:10: stage.height: must be between 1 and 2880, found 0".to_string(),
            "t.toml:12:5: instance[0].x: expected a number, found a string".to_string(),
            "t.toml:16:1: instance[0].zoom: unknown field; expected one of: symbol, name, x, y, scale, xscale, yscale, rotation, depth".to_string(),
        ]
    );
}

#[test]
fn infinity_is_not_a_position() {
    assert_eq!(
        single_error(&with_instances(&SEG0.replace("x = 275", "x = inf"))),
        "t.toml:12:5: instance[0].x: expected a finite number"
    );
}

#[test]
fn numbers_may_use_underscores_exponents_and_hex() {
    let text = with_instances(
        &SEG0
            .replace("x = 275", "x = 1_000.5")
            .replace("y = 200", "y = 2.5e2")
            .replace("depth = 1", "depth = 0x10"),
    );
    let document = read_document("t.toml", &text).unwrap();
    assert_eq!(
        (
            document.instances[0].x,
            document.instances[0].y,
            document.instances[0].depth
        ),
        (1000.5, 250.0, 16)
    );
}
