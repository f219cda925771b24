//! Every stage file in fla_equivalents/ builds, and each holds what the
//! book's chapter says its .fla holds (the three exercises beyond the
//! chapter: what their classes need).

use std::path::PathBuf;

use fla2swf::{build, BuildOptions};
use swf::{PlaceObjectAction, Tag};

/// Instance name, x, y, scale (percent) and depth, as chosen for each movie.
type Expected = &'static [(&'static str, i32, i32, i32, u16)];

const ONE_REACHING: Expected = &[("seg0", 275, 200, 100, 1)];
const ONE_DRAGGING: Expected = &[("seg0", 215, 200, 100, 1)];
const TWO_DRAGGING: Expected = &[("seg0", 275, 200, 50, 1), ("seg1", 215, 200, 50, 2)];
const SIX_DRAGGING: Expected = &[
    ("seg0", 395, 200, 50, 1),
    ("seg1", 335, 200, 50, 2),
    ("seg2", 275, 200, 50, 3),
    ("seg3", 215, 200, 50, 4),
    ("seg4", 155, 200, 50, 5),
    ("seg5", 95, 200, 50, 6),
];
const TWO_REACHING: Expected = &[("seg0", 335, 200, 50, 1), ("seg1", 275, 200, 50, 2)];
const ARM_AND_BALL: Expected = &[
    ("seg0", 335, 300, 50, 1),
    ("seg1", 275, 300, 50, 2),
    ("ball", 60, 60, 100, 3),
];
// Beyond the chapter: the exercises' arms stand low on the left (and right).
const ARM_LEFT_AND_BALL: Expected = &[
    ("seg0", 190, 300, 50, 1),
    ("seg1", 130, 300, 50, 2),
    ("ball", 60, 60, 100, 3),
];
const TWO_ARMS_AND_BALL: Expected = &[
    ("seg0", 190, 300, 50, 1),
    ("seg1", 130, 300, 50, 2),
    ("seg2", 480, 300, 50, 3),
    ("seg3", 420, 300, 50, 4),
    ("ball", 60, 60, 100, 5),
];

/// What each stage places, by its example's name (the examples and their classes come from the
/// catalogue, examples.json).
fn placed_on_stage(name: &str) -> Expected {
    match name {
        "ch14_01" => ONE_REACHING,
        "ch14_02" => ONE_DRAGGING,
        "drag_two_segments_inline" | "ch14_03" => TWO_DRAGGING,
        "ch14_04" => SIX_DRAGGING,
        "ch14_05" => &[],
        "ch14_06"
        | "reach_with_reach_function"
        | "ch14_07"
        | "ch14_09"
        | "law_of_cosines_bend_other"
        | "bend_either_way" => TWO_REACHING,
        "ch14_08" => ARM_AND_BALL,
        "basketball" => ARM_LEFT_AND_BALL,
        "two_arms_play_catch" => TWO_ARMS_AND_BALL,
        _ => {
            panic!("examples.json lists {name}, for which this test expects no stage: add it here")
        }
    }
}

/// The catalogue's examples, in its order: (name, class).
fn catalogue() -> Vec<(String, String)> {
    let path: PathBuf = [env!("CARGO_MANIFEST_DIR"), "..", "examples.json"]
        .iter()
        .collect();
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|error| panic!("{}: {error}", path.display()));
    let catalogue: serde_json::Value =
        serde_json::from_str(&text).unwrap_or_else(|error| panic!("{}: {error}", path.display()));
    catalogue["examples"]
        .as_array()
        .expect("examples.json: no examples")
        .iter()
        .map(|example| {
            let field = |key: &str| {
                example[key]
                    .as_str()
                    .unwrap_or_else(|| panic!("examples.json: an example without {key}: {example}"))
                    .to_string()
            };
            (field("name"), field("className"))
        })
        .collect()
}

fn stage_file(name: &str) -> (String, String) {
    let path: PathBuf = [
        env!("CARGO_MANIFEST_DIR"),
        "..",
        "fla_equivalents",
        &format!("{name}.toml"),
    ]
    .iter()
    .collect();
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|error| panic!("{}: {error}", path.display()));
    (format!("fla_equivalents/{name}.toml"), text)
}

#[test]
fn there_is_a_stage_file_for_each_example_of_the_catalogue_and_the_new_movie_and_no_other() {
    let folder: PathBuf = [env!("CARGO_MANIFEST_DIR"), "..", "fla_equivalents"]
        .iter()
        .collect();
    let mut found: Vec<String> = std::fs::read_dir(folder)
        .unwrap()
        .filter_map(|entry| entry.ok()?.file_name().into_string().ok())
        .filter_map(|name| name.strip_suffix(".toml").map(str::to_string))
        .collect();
    found.sort();
    let mut expected: Vec<String> = catalogue().into_iter().map(|(name, _)| name).collect();
    expected.push(NEW_MOVIE.to_string());
    expected.sort();
    assert_eq!(found, expected);
}

#[test]
fn every_stage_builds_to_a_550_by_400_swf_8_at_24_fps() {
    for (name, _) in catalogue() {
        let (file, text) = stage_file(&name);
        let built =
            build(&file, &text, BuildOptions::default()).unwrap_or_else(|error| panic!("{error}"));
        let buffer = swf::decompress_swf(&built.swf[..]).unwrap();
        let movie = swf::parse_swf(&buffer).unwrap();
        assert_eq!(movie.header.version(), 8, "{name}");
        assert_eq!(movie.header.stage_size().x_max.get(), 11000, "{name}");
        assert_eq!(movie.header.stage_size().y_max.get(), 8000, "{name}");
        assert_eq!(movie.header.frame_rate().to_f64(), 24.0, "{name}");
        assert_eq!(
            movie.header.background_color(),
            Some(swf::Color {
                r: 255,
                g: 255,
                b: 255,
                a: 255
            }),
            "{name}"
        );
    }
}

#[test]
fn every_stage_places_the_instances_the_chapter_names() {
    for (name, class) in catalogue() {
        let expected = placed_on_stage(&name);
        let (file, text) = stage_file(&name);
        let built = build(&file, &text, BuildOptions::default()).unwrap();
        let buffer = swf::decompress_swf(&built.swf[..]).unwrap();
        let movie = swf::parse_swf(&buffer).unwrap();
        let placed: Vec<(String, i32, i32, i32, u16)> = movie
            .tags
            .iter()
            .filter_map(|tag| match tag {
                Tag::PlaceObject(place) => {
                    let matrix = place.matrix.unwrap();
                    let scale = (matrix.a.to_f64() * 100.0).round() as i32;
                    assert_eq!(matrix.a, matrix.d, "{name}: scaled alike on both axes");
                    let name = place.name.unwrap().to_str_lossy(swf::UTF_8).into_owned();
                    Some((
                        name,
                        matrix.tx.get() / 20,
                        matrix.ty.get() / 20,
                        scale,
                        place.depth,
                    ))
                }
                _ => None,
            })
            .collect();
        let expected: Vec<(String, i32, i32, i32, u16)> = expected
            .iter()
            .map(|&(n, x, y, s, d)| (n.to_string(), x, y, s, d))
            .collect();
        assert_eq!(placed, expected, "{name}");
        let manifest: serde_json::Value = serde_json::from_str(&built.manifest).unwrap();
        assert_eq!(manifest["movie"]["class"], class.as_str(), "{name}");
    }
}

#[test]
fn ch14_05_exports_the_segment_for_attach_movie_and_places_nothing() {
    let (file, text) = stage_file("ch14_05");
    let built = build(&file, &text, BuildOptions::default()).unwrap();
    let buffer = swf::decompress_swf(&built.swf[..]).unwrap();
    let movie = swf::parse_swf(&buffer).unwrap();
    let sprite_id = movie.tags.iter().find_map(|tag| match tag {
        Tag::DefineSprite(sprite) => Some(sprite.id),
        _ => None,
    });
    let exports: Vec<(u16, String)> = movie
        .tags
        .iter()
        .filter_map(|tag| match tag {
            Tag::ExportAssets(exports) => Some(exports),
            _ => None,
        })
        .flatten()
        .map(|export| (export.id, export.name.to_str_lossy(swf::UTF_8).into_owned()))
        .collect();
    assert_eq!(exports, vec![(sprite_id.unwrap(), "segment".to_string())]);
    let main_timeline_places = movie
        .tags
        .iter()
        .filter(|tag| matches!(tag, Tag::PlaceObject(_)))
        .count();
    assert_eq!(main_timeline_places, 0);
}

#[test]
fn ch14_08s_ball_reports_40_px_and_sits_inside_the_walls() {
    let (file, text) = stage_file("ch14_08");
    let manifest: serde_json::Value = serde_json::from_str(
        &build(&file, &text, BuildOptions::default())
            .unwrap()
            .manifest,
    )
    .unwrap();
    let ball = manifest["instances"]
        .as_array()
        .unwrap()
        .iter()
        .find(|i| i["name"] == "ball")
        .unwrap()
        .clone();
    assert_eq!(ball["width"], 40.0);
    assert_eq!(ball["height"], 40.0);
    let (x, y) = (ball["x"].as_f64().unwrap(), ball["y"].as_f64().unwrap());
    assert!((20.0..=530.0).contains(&x) && (20.0..=380.0).contains(&y));
    // The arm's base (seg1) can reach a ball resting on the floor (centre y = 380):
    // two 60 px segments plus the ball's 20 px radius.
    let base = manifest["instances"]
        .as_array()
        .unwrap()
        .iter()
        .find(|i| i["name"] == "seg1")
        .unwrap()
        .clone();
    assert!(380.0 - base["y"].as_f64().unwrap() < 120.0 + 20.0);
}

/// The linkage names a stage exports, in order.
fn exported_names(movie: &swf::Swf) -> Vec<String> {
    movie
        .tags
        .iter()
        .filter_map(|tag| match tag {
            Tag::ExportAssets(assets) => Some(
                assets
                    .iter()
                    .map(|a| a.name.to_string_lossy(swf::UTF_8))
                    .collect::<Vec<_>>(),
            ),
            _ => None,
        })
        .flatten()
        .collect()
}

/// The New movie page's blank document (web/new-movie.js).
const NEW_MOVIE: &str = "new_movie";

#[test]
fn the_new_movie_is_a_blank_550_by_400_document_exporting_segment_and_ball() {
    let (file, text) = stage_file(NEW_MOVIE);
    let built = build(&file, &text, BuildOptions::default()).unwrap();
    let buffer = swf::decompress_swf(&built.swf[..]).unwrap();
    let movie = swf::parse_swf(&buffer).unwrap();
    assert_eq!(movie.header.version(), 8);
    assert_eq!(movie.header.stage_size().x_max.get(), 11000);
    assert_eq!(movie.header.stage_size().y_max.get(), 8000);
    assert_eq!(movie.header.frame_rate().to_f64(), 24.0);
    let exported = exported_names(&movie);
    assert_eq!(exported, vec!["segment".to_string(), "ball".to_string()]);
    assert!(!movie
        .tags
        .iter()
        .any(|tag| matches!(tag, Tag::PlaceObject(_))));
}

#[test]
fn every_movie_exports_the_segment_and_only_the_segment() {
    for (name, _) in catalogue() {
        let (file, text) = stage_file(&name);
        let built = build(&file, &text, BuildOptions::default()).unwrap();
        let buffer = swf::decompress_swf(&built.swf[..]).unwrap();
        let movie = swf::parse_swf(&buffer).unwrap();
        let exported = exported_names(&movie);
        assert_eq!(exported, vec!["segment".to_string()], "{name}");
        for tag in &movie.tags {
            if let Tag::PlaceObject(place) = tag {
                assert!(
                    matches!(place.action, PlaceObjectAction::Place(_)),
                    "{name}"
                );
            }
        }
    }
}
