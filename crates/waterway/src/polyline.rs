//! Polylines (lane centre lines, boundaries) with chainage, cross-track
//! distance, local course and turning points.
//!
//! # Sign convention
//! A polyline is directed from its first to its last vertex (the direction of
//! travel). The **cross-track distance** (XTE) of a point is positive when the
//! point lies to **starboard** (right) of the direction of travel, negative to
//! port: travelling north, a point to the east has positive XTE. Courses are
//! in radians clockwise from (grid) north, in `[0, 2*pi)`; a positive course
//! change is a turn to starboard.
//!
//! # Ends
//! For [`Polyline::locate`], [`Polyline::point_at`] and
//! [`Polyline::course_at`] the polyline is extended straight beyond its ends
//! along its first and last segments, so chainage is negative before the
//! start and greater than [`Polyline::length`] past the end, and the
//! cross-track distance stays perpendicular there.

use crate::error::Error;
use crate::segment::{build_chunks, ray_segment, Chunk, Segment};
use crate::vec2::{Aabb, Vec2};
use serde::{Deserialize, Serialize};
use shipdyn::units::wrap_pi;

/// A directed polyline in the local frame with precomputed segment data.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Polyline {
    points: Vec<Vec2>,
    /// Chainage at each vertex (m); `chainage[0] = 0`.
    chainage: Vec<f64>,
    segs: Vec<Segment>,
    /// Course of each segment (rad).
    courses: Vec<f64>,
    chunks: Vec<Chunk>,
    bbox: Aabb,
}

/// Where a point lies relative to a polyline (see [`Polyline::locate`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrackPosition {
    /// Along-track distance of the foot point from the first vertex (m);
    /// negative before the start, beyond [`Polyline::length`] past the end.
    pub chainage: f64,
    /// Signed cross-track distance (m), positive to starboard of the
    /// direction of travel.
    pub cross_track: f64,
    /// Index of the segment holding the foot point.
    pub segment: usize,
    /// Foot point (closest point on the polyline, or on its straight
    /// extension beyond an end).
    pub foot: Vec2,
    /// Course of that segment (rad, clockwise from north).
    pub course: f64,
}

/// A vertex where the course changes by more than a threshold.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TurningPoint {
    /// Vertex index in the polyline.
    pub index: usize,
    /// Chainage of the vertex (m).
    pub chainage: f64,
    /// Position of the vertex.
    pub point: Vec2,
    /// Course of the incoming segment (rad).
    pub course_in: f64,
    /// Course of the outgoing segment (rad).
    pub course_out: f64,
    /// Signed course change `course_out - course_in` wrapped to `(-pi, pi]`
    /// (rad; positive = turn to starboard).
    pub change: f64,
}

impl TurningPoint {
    /// Signed course change in degrees (positive = to starboard).
    pub fn change_deg(&self) -> f64 {
        self.change.to_degrees()
    }
}

impl Polyline {
    /// A polyline through `points`. Consecutive duplicates (closer than
    /// 1 mm) are dropped; at least two distinct finite points are required.
    pub fn new(points: Vec<Vec2>) -> Result<Self, Error> {
        let mut pts: Vec<Vec2> = Vec::with_capacity(points.len());
        for p in points {
            if !p.is_finite() {
                return Err(Error::Geometry {
                    message: "polyline has a non-finite vertex".into(),
                });
            }
            match pts.last() {
                Some(&q) if q.distance(p) < 1e-3 => {}
                _ => pts.push(p),
            }
        }
        if pts.len() < 2 {
            return Err(Error::Geometry {
                message: "polyline needs at least two distinct vertices".into(),
            });
        }
        let segs: Vec<Segment> = pts.windows(2).map(|w| Segment::new(w[0], w[1])).collect();
        let mut chainage = Vec::with_capacity(pts.len());
        let mut s = 0.0;
        chainage.push(0.0);
        for seg in &segs {
            s += seg.len;
            chainage.push(s);
        }
        let courses = segs.iter().map(|s| s.d.course()).collect();
        let chunks = build_chunks(&segs);
        let bbox = Aabb::from_points(pts.iter().copied());
        Ok(Self {
            points: pts,
            chainage,
            segs,
            courses,
            chunks,
            bbox,
        })
    }

    /// The vertices.
    pub fn points(&self) -> &[Vec2] {
        &self.points
    }

    /// The segments (`points[i] -> points[i + 1]`).
    pub fn segments(&self) -> &[Segment] {
        &self.segs
    }

    /// Chainage of each vertex (m).
    pub fn vertex_chainages(&self) -> &[f64] {
        &self.chainage
    }

    /// Course of each segment (rad, clockwise from north).
    pub fn segment_courses(&self) -> &[f64] {
        &self.courses
    }

    /// Bounding box.
    pub fn bbox(&self) -> Aabb {
        self.bbox
    }

    /// Total length (m).
    pub fn length(&self) -> f64 {
        self.chainage[self.chainage.len() - 1]
    }

    /// The same polyline traversed in the opposite direction.
    pub fn reversed(&self) -> Polyline {
        let mut pts = self.points.clone();
        pts.reverse();
        // Cannot fail: the vertices were already validated.
        Self::new(pts).unwrap_or_else(|_| self.clone())
    }

    /// Nearest segment index and clamped parameter, by brute force with a
    /// chunk bounding-box prefilter.
    #[inline]
    fn nearest(&self, p: Vec2) -> (usize, f64, f64) {
        let mut best = (0usize, 0.0f64, f64::INFINITY);
        for ch in &self.chunks {
            if ch.bbox.distance2_to_point(p) >= best.2 {
                continue;
            }
            for i in ch.start..ch.end {
                let (d2, t) = self.segs[i].distance2(p);
                if d2 < best.2 {
                    best = (i, t, d2);
                }
            }
        }
        best
    }

    /// Unsigned distance from `p` to the polyline itself (no extension) (m).
    pub fn distance(&self, p: Vec2) -> f64 {
        self.nearest(p).2.sqrt()
    }

    /// Chainage, signed cross-track distance, foot point and local course of
    /// `p` relative to the polyline. Allocation-free.
    ///
    /// When the closest point is an interior vertex (on the outside of a
    /// bend), the sign is taken from the bisector of the two adjacent
    /// segment normals, so it is continuous around the bend.
    pub fn locate(&self, p: Vec2) -> TrackPosition {
        let (i, t, _) = self.nearest(p);
        self.locate_at(p, i, t)
    }

    /// Segment chunks with their bounding boxes (the prefilter of the nearest-segment search).
    pub(crate) fn chunks(&self) -> &[Chunk] {
        &self.chunks
    }

    /// [`Polyline::locate`] from the nearest segment `i` and its clamped parameter `t` (what
    /// the nearest-segment search returned; [`crate::index::LaneIndex`] finds the same pair
    /// faster).
    #[inline]
    pub(crate) fn locate_at(&self, p: Vec2, mut i: usize, mut t: f64) -> TrackPosition {
        let n = self.segs.len();
        // Straight extension beyond the ends.
        if i == 0 && t == 0.0 {
            t = self.segs[0].param(p).min(0.0);
        }
        if i == n - 1 && t == 1.0 {
            t = self.segs[n - 1].param(p).max(1.0);
        }
        // Prefer the outgoing segment at an interior vertex for the course.
        if t == 1.0 && i + 1 < n {
            i += 1;
            t = 0.0;
        }
        let seg = &self.segs[i];
        let foot = seg.at(t);
        let r = p - foot;
        // √(x² + y²), not `hypot`: distances in metres can neither overflow nor underflow,
        // and this runs at every step of every passage evaluation (glibc's `hypot` was 3.4 %
        // of the Bosporus matrix's time; the two differ by at most an ulp).
        let dist = r.norm2().sqrt();
        let normal = if t == 0.0 && i > 0 {
            // At interior vertex i: bisector of the normals of segments i-1, i.
            let n1 = self.segs[i - 1].d * (1.0 / self.segs[i - 1].len);
            let n2 = seg.d * (1.0 / seg.len);
            let nb = (n1 + n2).right_normal();
            if nb.norm2() > 1e-24 {
                nb
            } else {
                n2.right_normal()
            }
        } else {
            seg.d.right_normal()
        };
        let sign = if r.dot(normal) < 0.0 { -1.0 } else { 1.0 };
        TrackPosition {
            chainage: self.chainage[i] + t * seg.len,
            cross_track: sign * dist,
            segment: i,
            foot,
            course: self.courses[i],
        }
    }

    /// Signed cross-track distance of `p` (m, positive to starboard).
    pub fn cross_track(&self, p: Vec2) -> f64 {
        self.locate(p).cross_track
    }

    /// Along-track distance (chainage) of the foot point of `p` (m).
    pub fn chainage_of(&self, p: Vec2) -> f64 {
        self.locate(p).chainage
    }

    /// Index of the segment containing chainage `s` (clamped to the ends; at
    /// an interior vertex the outgoing segment).
    #[inline]
    pub fn segment_at(&self, s: f64) -> usize {
        let n = self.segs.len();
        // chainage is sorted; find last vertex with chainage <= s.
        let k = self.chainage.partition_point(|&c| c <= s);
        k.saturating_sub(1).min(n - 1)
    }

    /// Course of the polyline at chainage `s` (rad, clockwise from north).
    /// At a vertex, the course of the outgoing segment.
    pub fn course_at(&self, s: f64) -> f64 {
        self.courses[self.segment_at(s)]
    }

    /// Point at chainage `s` (extended straight beyond the ends).
    pub fn point_at(&self, s: f64) -> Vec2 {
        let i = self.segment_at(s);
        let seg = &self.segs[i];
        seg.at((s - self.chainage[i]) / seg.len)
    }

    /// Interior vertices where the course changes by more than
    /// `threshold` (rad, absolute), in order of chainage.
    pub fn turning_points(&self, threshold: f64) -> Vec<TurningPoint> {
        (1..self.points.len() - 1)
            .filter_map(|i| {
                let (cin, cout) = (self.courses[i - 1], self.courses[i]);
                let change = wrap_pi(cout - cin);
                (change.abs() > threshold).then_some(TurningPoint {
                    index: i,
                    chainage: self.chainage[i],
                    point: self.points[i],
                    course_in: cin,
                    course_out: cout,
                    change,
                })
            })
            .collect()
    }

    /// The turning point (course change above `threshold`, rad) closest to
    /// `p`, if any.
    pub fn nearest_turning_point(&self, p: Vec2, threshold: f64) -> Option<TurningPoint> {
        self.turning_points(threshold)
            .into_iter()
            .min_by(|a, b| a.point.distance(p).total_cmp(&b.point.distance(p)))
    }

    /// Distance along the ray `origin + t * dir / |dir|` (`t >= 0`) to its
    /// first intersection with the polyline (m), if any.
    pub fn ray_distance(&self, origin: Vec2, dir: Vec2) -> Option<f64> {
        let n = dir.norm();
        if n == 0.0 || !n.is_finite() {
            return None;
        }
        let u = dir * (1.0 / n);
        self.segs
            .iter()
            .filter_map(|s| ray_segment(origin, u, s))
            .min_by(f64::total_cmp)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};

    fn l_shape() -> Polyline {
        // north 100 m, then east 100 m (a 90 deg starboard turn)
        Polyline::new(vec![
            Vec2::new(0.0, 0.0),
            Vec2::new(100.0, 0.0),
            Vec2::new(100.0, 100.0),
        ])
        .expect("valid")
    }

    #[test]
    fn basics() {
        let pl = l_shape();
        assert_eq!(pl.length(), 200.0);
        assert_eq!(pl.point_at(150.0), Vec2::new(100.0, 50.0));
        assert_eq!(pl.point_at(-10.0), Vec2::new(-10.0, 0.0));
        assert!((pl.point_at(210.0) - Vec2::new(100.0, 110.0)).norm() < 1e-12);
        assert!((pl.course_at(50.0)).abs() < 1e-15);
        assert!((pl.course_at(100.0) - FRAC_PI_2).abs() < 1e-15);
        let tp = pl.turning_points(0.1);
        assert_eq!(tp.len(), 1);
        assert!((tp[0].change - FRAC_PI_2).abs() < 1e-12);
        assert_eq!(tp[0].chainage, 100.0);
        let rev = pl.reversed();
        assert!((rev.turning_points(0.1)[0].change + FRAC_PI_2).abs() < 1e-12);
    }

    #[test]
    fn cross_track_sign() {
        let pl = l_shape();
        // east of the northbound leg: starboard, positive
        let a = pl.locate(Vec2::new(50.0, 10.0));
        assert!((a.cross_track - 10.0).abs() < 1e-12);
        assert!((a.chainage - 50.0).abs() < 1e-12);
        // west of it: port, negative
        assert!((pl.cross_track(Vec2::new(50.0, -10.0)) + 10.0).abs() < 1e-12);
        // on the eastbound leg, starboard is south
        assert!((pl.cross_track(Vec2::new(90.0, 50.0)) - 10.0).abs() < 1e-12);
        // outside the bend (north-west of the corner): port, distance to vertex
        let o = pl.locate(Vec2::new(110.0, -10.0));
        assert!((o.cross_track + 200f64.sqrt()).abs() < 1e-12);
        // before the start: extended, perpendicular
        let b = pl.locate(Vec2::new(-30.0, 5.0));
        assert!((b.chainage + 30.0).abs() < 1e-12);
        assert!((b.cross_track - 5.0).abs() < 1e-12);
        // past the end
        let e = pl.locate(Vec2::new(95.0, 130.0));
        assert!((e.chainage - 230.0).abs() < 1e-12);
        assert!((e.cross_track - 5.0).abs() < 1e-12);
        assert!((pl.distance(Vec2::new(95.0, 130.0)) - 925f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn ray() {
        let pl = l_shape();
        let d = pl.ray_distance(Vec2::new(50.0, 50.0), Vec2::from_course(FRAC_PI_4 * 0.0));
        assert_eq!(d, Some(50.0));
        assert_eq!(
            pl.ray_distance(Vec2::new(50.0, 50.0), Vec2::new(-1.0, 0.0)),
            None
        );
    }

    #[test]
    fn degenerate() {
        assert!(Polyline::new(vec![Vec2::ZERO, Vec2::ZERO]).is_err());
        assert!(Polyline::new(vec![Vec2::ZERO, Vec2::new(f64::NAN, 0.0)]).is_err());
    }
}
