//! The built-in drawings a symbol can hold, as filled outlines in twips.
//!
//! A drawing becomes one or more [`Art`] layers; each becomes a SWF shape
//! placed inside the symbol's movie clip, first layer at the bottom.

use crate::document::{BallDrawing, Drawing, Rgb, SegmentDrawing};
use crate::geometry::{circle, contours_bounds, pixels_to_twips, rounded_bar, Contour, TwipRect};

/// A stroke around every contour of a layer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Outline {
    /// Width in twips; 0 is Flash's hairline.
    pub width: u16,
    pub color: Rgb,
}

/// One layer of a drawing: contours filled with one colour, maybe stroked.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Art {
    pub fill: Rgb,
    pub outline: Option<Outline>,
    pub contours: Vec<Contour>,
}

impl Art {
    /// The box around the edges themselves.
    pub fn edge_bounds(&self) -> TwipRect {
        contours_bounds(&self.contours).expect("every layer has at least one contour")
    }

    /// The box the player uses for the shape (and so for `_width`/`_height`):
    /// the edges plus half the stroke on every side, as Flash itself stores it.
    pub fn shape_bounds(&self) -> TwipRect {
        let half_stroke = self
            .outline
            .map_or(0, |outline| (i32::from(outline.width) + 1) / 2);
        self.edge_bounds().grow(half_stroke)
    }
}

/// The layers of a drawing, bottom first.
pub fn drawing_art(drawing: &Drawing) -> Vec<Art> {
    match drawing {
        Drawing::Segment(segment) => segment_art(segment),
        Drawing::Ball(ball) => vec![ball_art(ball)],
    }
}

/// The bar, then the two pivot dots on top of it (the dots are a separate
/// layer, so no fill has to be cut out of the bar under them).
fn segment_art(segment: &SegmentDrawing) -> Vec<Art> {
    let bar = Art {
        fill: segment.fill,
        outline: Some(Outline {
            width: pixels_to_twips(segment.outline_width) as u16,
            color: segment.outline,
        }),
        contours: vec![rounded_bar(0.0, segment.pivot_distance, segment.thickness)],
    };
    if segment.pivot_radius == 0.0 {
        return vec![bar];
    }
    let dots = Art {
        fill: segment.pivot_color,
        outline: None,
        contours: vec![
            circle(0.0, 0.0, segment.pivot_radius),
            circle(segment.pivot_distance, 0.0, segment.pivot_radius),
        ],
    };
    vec![bar, dots]
}

fn ball_art(ball: &BallDrawing) -> Art {
    Art {
        fill: ball.color,
        outline: None,
        contours: vec![circle(0.0, 0.0, ball.radius)],
    }
}

/// The box of the whole drawing, as the player reports it for the clip.
pub fn drawing_bounds(drawing: &Drawing) -> TwipRect {
    drawing_art(drawing)
        .iter()
        .map(Art::shape_bounds)
        .reduce(TwipRect::union)
        .expect("every drawing has at least one layer")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn book_segment() -> SegmentDrawing {
        SegmentDrawing {
            pivot_distance: 120.0,
            thickness: 20.0,
            fill: Rgb::new(0xCC, 0xCC, 0xCC),
            outline: Rgb::new(0, 0, 0),
            outline_width: 1.0,
            pivot_radius: 2.0,
            pivot_color: Rgb::new(0, 0, 0),
        }
    }

    #[test]
    fn segment_is_a_stroked_bar_under_two_dots() {
        let art = segment_art(&book_segment());
        assert_eq!(art.len(), 2);
        assert_eq!(
            art[0].outline,
            Some(Outline {
                width: 20,
                color: Rgb::new(0, 0, 0)
            })
        );
        assert_eq!(art[0].contours.len(), 1);
        assert_eq!(art[1].outline, None);
        assert_eq!(art[1].contours.len(), 2);
        assert_eq!(art[1].contours[1].start.x, 2440); // (120 + 2) px
    }

    #[test]
    fn segment_bounds_include_half_the_one_pixel_stroke() {
        // bar -10..130 x -10..10 px, plus 0.5 px of stroke all round
        let drawing = Drawing::Segment(book_segment());
        assert_eq!(
            drawing_bounds(&drawing),
            TwipRect::new(-210, 2610, -210, 210)
        );
    }

    #[test]
    fn hairline_segment_bounds_are_the_bar_itself() {
        let drawing = Drawing::Segment(SegmentDrawing {
            outline_width: 0.0,
            ..book_segment()
        });
        assert_eq!(
            drawing_bounds(&drawing),
            TwipRect::new(-200, 2600, -200, 200)
        );
    }

    #[test]
    fn segment_without_dots_has_one_layer() {
        let art = segment_art(&SegmentDrawing {
            pivot_radius: 0.0,
            ..book_segment()
        });
        assert_eq!(art.len(), 1);
    }

    #[test]
    fn ball_is_exactly_its_diameter_wide() {
        let drawing = Drawing::Ball(BallDrawing {
            radius: 20.0,
            color: Rgb::new(255, 0, 0),
        });
        let bounds = drawing_bounds(&drawing);
        assert_eq!(bounds, TwipRect::new(-400, 400, -400, 400));
        assert_eq!(bounds.width(), 800); // 40 px
    }
}
