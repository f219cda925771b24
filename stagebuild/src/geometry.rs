//! Outlines in twips made of straight lines and quadratic curves, the only
//! edges a SWF shape has, plus their exact bounding boxes.
//!
//! Points are kept as absolute whole twips; the SWF's relative edge records
//! are differences of these, so every outline closes exactly.

use std::f64::consts::PI;

/// Flash stores coordinates in twips, 20 to the pixel.
pub const TWIPS_PER_PIXEL: f64 = 20.0;

/// A point in whole twips.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TwipPoint {
    pub x: i32,
    pub y: i32,
}

impl TwipPoint {
    /// The nearest twip to a point given in pixels.
    pub fn from_pixels(x: f64, y: f64) -> Self {
        TwipPoint {
            x: pixels_to_twips(x),
            y: pixels_to_twips(y),
        }
    }
}

pub fn pixels_to_twips(pixels: f64) -> i32 {
    (pixels * TWIPS_PER_PIXEL).round() as i32
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Edge {
    Line { to: TwipPoint },
    Curve { control: TwipPoint, to: TwipPoint },
}

impl Edge {
    pub fn end(&self) -> TwipPoint {
        match *self {
            Edge::Line { to } | Edge::Curve { to, .. } => to,
        }
    }
}

/// A closed outline: a start point and the edges that lead back to it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Contour {
    pub start: TwipPoint,
    pub edges: Vec<Edge>,
}

/// An axis-aligned box in twips (inclusive bounds, as SWF RECTs are).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TwipRect {
    pub x_min: i32,
    pub x_max: i32,
    pub y_min: i32,
    pub y_max: i32,
}

impl TwipRect {
    /// For tests: the bounds in the order a SWF RECT stores them.
    #[cfg(test)]
    pub(crate) fn new(x_min: i32, x_max: i32, y_min: i32, y_max: i32) -> Self {
        TwipRect {
            x_min,
            x_max,
            y_min,
            y_max,
        }
    }

    fn around(point: TwipPoint) -> Self {
        TwipRect {
            x_min: point.x,
            x_max: point.x,
            y_min: point.y,
            y_max: point.y,
        }
    }

    fn include(&mut self, x: i32, y: i32) {
        self.x_min = self.x_min.min(x);
        self.x_max = self.x_max.max(x);
        self.y_min = self.y_min.min(y);
        self.y_max = self.y_max.max(y);
    }

    pub fn union(self, other: TwipRect) -> TwipRect {
        TwipRect {
            x_min: self.x_min.min(other.x_min),
            x_max: self.x_max.max(other.x_max),
            y_min: self.y_min.min(other.y_min),
            y_max: self.y_max.max(other.y_max),
        }
    }

    pub fn grow(self, amount: i32) -> TwipRect {
        TwipRect {
            x_min: self.x_min - amount,
            x_max: self.x_max + amount,
            y_min: self.y_min - amount,
            y_max: self.y_max + amount,
        }
    }

    pub fn width(&self) -> i32 {
        self.x_max - self.x_min
    }

    pub fn height(&self) -> i32 {
        self.y_max - self.y_min
    }
}

/// Arcs are split into pieces of at most this angle, as Flash's own drawing
/// tools do (eight curves to a circle); the curve then stays within a tiny
/// fraction of a pixel of the true circle.
const ARC_PIECE: f64 = PI / 4.0;

/// A circle as eight quadratic curves, drawn clockwise on screen (y points
/// down) from its rightmost point.
pub fn circle(center_x: f64, center_y: f64, radius: f64) -> Contour {
    let start = point_on_circle(center_x, center_y, radius, 0.0);
    let edges = arc(center_x, center_y, radius, 0.0, 2.0 * PI);
    Contour { start, edges }
}

/// A bar with fully rounded ends (a stadium): the centre line runs from
/// `(from_x, 0)` to `(to_x, 0)` and the bar is `thickness` tall. Drawn
/// clockwise on screen, starting at the top-left end of the straight part.
pub fn rounded_bar(from_x: f64, to_x: f64, thickness: f64) -> Contour {
    let half = thickness / 2.0;
    let start = TwipPoint::from_pixels(from_x, -half);
    let mut edges = vec![Edge::Line {
        to: TwipPoint::from_pixels(to_x, -half),
    }];
    edges.extend(arc(to_x, 0.0, half, -PI / 2.0, PI / 2.0));
    edges.push(Edge::Line {
        to: TwipPoint::from_pixels(from_x, half),
    });
    edges.extend(arc(from_x, 0.0, half, PI / 2.0, 3.0 * PI / 2.0));
    Contour { start, edges }
}

/// Quadratic curves following a circular arc from angle `from` to `to`
/// (radians, clockwise on screen because y points down).
fn arc(center_x: f64, center_y: f64, radius: f64, from: f64, to: f64) -> Vec<Edge> {
    let pieces = ((to - from) / ARC_PIECE).ceil().max(1.0) as usize;
    let step = (to - from) / pieces as f64;
    // The control point is where the tangents at both ends of a piece meet.
    let control_radius = radius / (step / 2.0).cos();
    (0..pieces)
        .map(|piece| {
            let start_angle = from + step * piece as f64;
            Edge::Curve {
                control: point_on_circle(
                    center_x,
                    center_y,
                    control_radius,
                    start_angle + step / 2.0,
                ),
                to: point_on_circle(center_x, center_y, radius, start_angle + step),
            }
        })
        .collect()
}

fn point_on_circle(center_x: f64, center_y: f64, radius: f64, angle: f64) -> TwipPoint {
    TwipPoint::from_pixels(
        center_x + radius * angle.cos(),
        center_y + radius * angle.sin(),
    )
}

/// The exact box around the drawn outline: its anchors plus, for each curve,
/// the extreme point of the curve itself (not its control point, which lies
/// off the curve).
pub fn contour_bounds(contour: &Contour) -> TwipRect {
    let mut bounds = TwipRect::around(contour.start);
    let mut current = contour.start;
    for edge in &contour.edges {
        if let Edge::Curve { control, to } = *edge {
            let (x_low, x_high) = curve_extent(current.x, control.x, to.x);
            let (y_low, y_high) = curve_extent(current.y, control.y, to.y);
            bounds.include(x_low, y_low);
            bounds.include(x_high, y_high);
        }
        let end = edge.end();
        bounds.include(end.x, end.y);
        current = end;
    }
    bounds
}

pub fn contours_bounds(contours: &[Contour]) -> Option<TwipRect> {
    contours.iter().map(contour_bounds).reduce(TwipRect::union)
}

/// Lowest and highest value along one axis of a quadratic curve, rounded
/// outwards to whole twips.
fn curve_extent(start: i32, control: i32, end: i32) -> (i32, i32) {
    let (p0, p1, p2) = (start as f64, control as f64, end as f64);
    let mut low = p0.min(p2);
    let mut high = p0.max(p2);
    let denominator = p0 - 2.0 * p1 + p2;
    if denominator != 0.0 {
        let t = (p0 - p1) / denominator;
        if t > 0.0 && t < 1.0 {
            let value = (1.0 - t) * (1.0 - t) * p0 + 2.0 * (1.0 - t) * t * p1 + t * t * p2;
            low = low.min(value);
            high = high.max(value);
        }
    }
    (low.floor() as i32, high.ceil() as i32)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn closes(contour: &Contour) -> bool {
        contour.edges.last().map(Edge::end) == Some(contour.start)
    }

    #[test]
    fn circle_of_radius_20_has_eight_curves_and_closes() {
        let circle = circle(0.0, 0.0, 20.0);
        assert_eq!(circle.edges.len(), 8);
        assert!(circle
            .edges
            .iter()
            .all(|edge| matches!(edge, Edge::Curve { .. })));
        assert_eq!(circle.start, TwipPoint { x: 400, y: 0 });
        assert!(closes(&circle));
    }

    #[test]
    fn circle_bounds_are_exactly_the_diameter() {
        let bounds = contour_bounds(&circle(0.0, 0.0, 20.0));
        assert_eq!(bounds, TwipRect::new(-400, 400, -400, 400));
    }

    #[test]
    fn circle_anchors_lie_on_the_circle() {
        let circle = circle(0.0, 0.0, 20.0);
        for edge in &circle.edges {
            let end = edge.end();
            let distance = ((end.x * end.x + end.y * end.y) as f64).sqrt();
            assert!(
                (distance - 400.0).abs() <= 1.0,
                "anchor {end:?} is {distance} twips from the centre"
            );
        }
    }

    #[test]
    fn curve_midpoints_stay_near_the_circle() {
        // A quadratic piece of 45 degrees bulges at most ~0.03% of the radius.
        let circle = circle(0.0, 0.0, 20.0);
        let mut from = circle.start;
        for edge in &circle.edges {
            let Edge::Curve { control, to } = *edge else {
                panic!("circle has a straight edge")
            };
            let mid_x = 0.25 * from.x as f64 + 0.5 * control.x as f64 + 0.25 * to.x as f64;
            let mid_y = 0.25 * from.y as f64 + 0.5 * control.y as f64 + 0.25 * to.y as f64;
            let distance = (mid_x * mid_x + mid_y * mid_y).sqrt();
            assert!(
                (distance - 400.0).abs() < 1.5,
                "curve midpoint {distance} twips from centre"
            );
            from = to;
        }
    }

    #[test]
    fn rounded_bar_spans_thickness_beyond_each_pivot() {
        let bar = rounded_bar(0.0, 120.0, 20.0);
        assert!(closes(&bar));
        assert_eq!(bar.start, TwipPoint { x: 0, y: -200 });
        // top line, 4 curves round the right end, bottom line, 4 curves round the left end
        assert_eq!(bar.edges.len(), 10);
        assert_eq!(contour_bounds(&bar), TwipRect::new(-200, 2600, -200, 200));
    }

    #[test]
    fn curve_extent_finds_the_bulge_between_anchors() {
        // from 0 through control 10 back to 0: the curve peaks at 5
        assert_eq!(curve_extent(0, 10, 0), (0, 5));
        assert_eq!(curve_extent(0, 5, 10), (0, 10));
    }

    #[test]
    fn union_and_grow() {
        let a = TwipRect::new(0, 10, 0, 10);
        let b = TwipRect::new(-5, 5, 2, 20);
        assert_eq!(a.union(b), TwipRect::new(-5, 10, 0, 20));
        assert_eq!(a.grow(10), TwipRect::new(-10, 20, -10, 20));
    }
}
