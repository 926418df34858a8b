//! The reference path the geometric steering laws follow and the speed plan reads its curvature
//! from: the polyline through the start and the targets, or a cubic spline through the same
//! points (`driver.path_shape`). Either way it is kept as a dense polyline with the station
//! (arc length), heading and curvature at every vertex; past its ends it goes on straight.

use crate::math as m;

/// How the path between the points is drawn (`driver.path_shape`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PathShape {
    /// straight segments; the curvature at a corner is that of the circle through it and its
    /// two neighbours, spread linearly over the segments beside it
    Polyline,
    /// a cubic spline through every point, by chord length, leaving the start along +x (the
    /// car's heading) and free at the end: it passes through every target with a continuous
    /// curvature
    Spline,
}

/// Spacing of the spline's vertices, m.
const SPLINE_STEP_M: f64 = 0.25;

#[derive(Clone, Debug)]
pub struct ReferencePath {
    pts: Vec<[f64; 2]>,
    /// station of every vertex, m
    s: Vec<f64>,
    /// heading of the path at every vertex, rad (unwrapped)
    heading: Vec<f64>,
    /// signed curvature at every vertex (positive = turning left), 1/m
    kappa: Vec<f64>,
    /// the heading varies along a segment (a spline's); else it is the segment's own
    smooth: bool,
}

/// Where a point lies relative to the path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    /// station of the foot point, m (negative before the start, beyond the length after the end)
    pub station_m: f64,
    /// signed distance from the path, positive to its left, m
    pub offset_m: f64,
    /// the path's heading at the foot point, rad
    pub heading_rad: f64,
    /// the segment the foot point is on (a hint for the next projection)
    pub segment: usize,
}

impl ReferencePath {
    /// The path through `points` (the start first); consecutive repeated points are dropped.
    pub fn new(points: &[[f64; 2]], shape: PathShape) -> ReferencePath {
        let mut p: Vec<[f64; 2]> = Vec::with_capacity(points.len());
        for q in points {
            if p.last()
                .is_none_or(|l| m::hypot(q[0] - l[0], q[1] - l[1]) > 1e-9)
            {
                p.push(*q);
            }
        }
        if p.len() < 2 {
            // a path of one point: straight on along +x
            let o = p.first().copied().unwrap_or([0.0, 0.0]);
            p = vec![o, [o[0] + 1.0, o[1]]];
        }
        match shape {
            PathShape::Polyline => Self::polyline(p),
            PathShape::Spline => Self::spline(&p),
        }
    }

    fn polyline(pts: Vec<[f64; 2]>) -> ReferencePath {
        let n = pts.len();
        let seg_heading: Vec<f64> = pts
            .windows(2)
            .map(|w| m::atan2(w[1][1] - w[0][1], w[1][0] - w[0][0]))
            .collect();
        let mut heading = Vec::with_capacity(n);
        let mut kappa = vec![0.0; n];
        for i in 0..n {
            // the heading of the segment that leaves the vertex (the last: the one that arrives)
            heading.push(seg_heading[i.min(n - 2)]);
            if i > 0 && i + 1 < n {
                kappa[i] = menger_curvature(pts[i - 1], pts[i], pts[i + 1]);
            }
        }
        let mut r = ReferencePath {
            s: stations(&pts),
            pts,
            heading,
            kappa,
            smooth: false,
        };
        r.unwrap_headings();
        r
    }

    fn spline(p: &[[f64; 2]]) -> ReferencePath {
        let mut t = vec![0.0];
        for w in p.windows(2) {
            t.push(t.last().unwrap() + m::hypot(w[1][0] - w[0][0], w[1][1] - w[0][1]));
        }
        let xs: Vec<f64> = p.iter().map(|q| q[0]).collect();
        let ys: Vec<f64> = p.iter().map(|q| q[1]).collect();
        let sx = Cubic::clamped_natural(&t, &xs, 1.0);
        let sy = Cubic::clamped_natural(&t, &ys, 0.0);
        let mut pts = Vec::new();
        let mut heading = Vec::new();
        let mut kappa = Vec::new();
        for i in 0..t.len() - 1 {
            let h = t[i + 1] - t[i];
            let n = (h / SPLINE_STEP_M).ceil().max(1.0) as usize;
            let last = i == t.len() - 2;
            for j in 0..n + usize::from(last) {
                let u = h * j as f64 / n as f64;
                let (x, dx, ddx) = sx.eval(i, u);
                let (y, dy, ddy) = sy.eval(i, u);
                pts.push([x, y]);
                heading.push(m::atan2(dy, dx));
                let speed = m::hypot(dx, dy);
                kappa.push((dx * ddy - dy * ddx) / (speed * speed * speed));
            }
        }
        let mut r = ReferencePath {
            s: stations(&pts),
            pts,
            heading,
            kappa,
            smooth: true,
        };
        r.unwrap_headings();
        r
    }

    fn unwrap_headings(&mut self) {
        for i in 1..self.heading.len() {
            let d = self.heading[i] - self.heading[i - 1];
            self.heading[i] -= (d / std::f64::consts::TAU).round() * std::f64::consts::TAU;
        }
    }

    /// The path's length between its first and last point, m.
    pub fn length_m(&self) -> f64 {
        *self.s.last().unwrap()
    }

    /// The vertices of the dense polyline (what the page draws).
    pub fn points(&self) -> &[[f64; 2]] {
        &self.pts
    }

    /// The foot point of `q` on the path, found by walking from segment `hint` to the nearest
    /// segment around it (the car moves little between two samples, and a walk cannot jump to
    /// a later part of a path that comes back near itself).
    pub fn project(&self, q: [f64; 2], hint: usize) -> Projection {
        let last = self.pts.len() - 2;
        let mut k = hint.min(last);
        let d = |k: usize| self.segment_foot(q, k).1;
        let mut dk = d(k);
        while k < last && d(k + 1) <= dk {
            k += 1;
            dk = d(k);
        }
        while k > 0 && d(k - 1) < dk {
            k -= 1;
            dk = d(k);
        }
        let (u, _) = self.segment_foot(q, k);
        // before the start and past the end the path goes on straight
        let u = match k {
            0 if u <= 0.0 => u,
            _ if k == last && u >= 1.0 => u,
            _ => u.clamp(0.0, 1.0),
        };
        let (a, b) = (self.pts[k], self.pts[k + 1]);
        let len = self.s[k + 1] - self.s[k];
        let foot = [a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1])];
        let (tx, ty) = ((b[0] - a[0]) / len, (b[1] - a[1]) / len);
        let heading = if u <= 0.0 || !self.smooth {
            self.heading[k]
        } else if u >= 1.0 {
            self.heading[k + 1]
        } else {
            self.heading[k] + u * (self.heading[k + 1] - self.heading[k])
        };
        Projection {
            station_m: self.s[k] + u * len,
            offset_m: tx * (q[1] - foot[1]) - ty * (q[0] - foot[0]),
            heading_rad: heading,
            segment: k,
        }
    }

    /// The unclamped parameter of the foot of `q` on segment `k`, and the squared distance to
    /// the segment.
    fn segment_foot(&self, q: [f64; 2], k: usize) -> (f64, f64) {
        let (a, b) = (self.pts[k], self.pts[k + 1]);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let u = ((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / (dx * dx + dy * dy);
        let w = u.clamp(0.0, 1.0);
        (u, m::sq(q[0] - a[0] - w * dx) + m::sq(q[1] - a[1] - w * dy))
    }

    /// The segment that holds station `s` (the first or last beyond the ends).
    fn segment_at(&self, s: f64) -> usize {
        let k = self.s.partition_point(|&x| x <= s);
        k.saturating_sub(1).min(self.pts.len() - 2)
    }

    /// The point at station `s` (on the straight continuation beyond the ends).
    pub fn point_at(&self, s: f64) -> [f64; 2] {
        let k = self.segment_at(s);
        let (a, b) = (self.pts[k], self.pts[k + 1]);
        let u = (s - self.s[k]) / (self.s[k + 1] - self.s[k]);
        [a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1])]
    }

    /// The signed curvature at station `s`, linear between vertices, 0 beyond the ends, 1/m.
    pub fn curvature_at(&self, s: f64) -> f64 {
        if s <= 0.0 || s >= self.length_m() {
            return 0.0;
        }
        let k = self.segment_at(s);
        let u = (s - self.s[k]) / (self.s[k + 1] - self.s[k]);
        self.kappa[k] + u * (self.kappa[k + 1] - self.kappa[k])
    }

    /// The first point ahead of station `from_m` at distance `radius_m` from `c` (pure
    /// pursuit's goal point), searching forward along the path and its continuation.
    pub fn point_at_distance(&self, c: [f64; 2], from_m: f64, radius_m: f64) -> [f64; 2] {
        let r2 = radius_m * radius_m;
        let dist2 = |p: [f64; 2]| m::sq(p[0] - c[0]) + m::sq(p[1] - c[1]);
        let mut a = self.point_at(from_m);
        if dist2(a) >= r2 {
            return a;
        }
        let mut k = self.segment_at(from_m);
        loop {
            let b = if k + 1 < self.pts.len() - 1 {
                self.pts[k + 1]
            } else {
                // the straight continuation past the end, long enough to leave the circle
                let (p, q) = (self.pts[k], self.pts[k + 1]);
                let l = m::hypot(q[0] - p[0], q[1] - p[1]);
                let reach = 2.0 * radius_m + dist2(q).sqrt() + 1.0;
                [
                    q[0] + (q[0] - p[0]) / l * reach,
                    q[1] + (q[1] - p[1]) / l * reach,
                ]
            };
            if dist2(b) >= r2 {
                // |a + u (b - a) - c| = r with a inside the circle: the root in (0, 1]
                let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                let (fx, fy) = (a[0] - c[0], a[1] - c[1]);
                let qa = dx * dx + dy * dy;
                let qb = 2.0 * (fx * dx + fy * dy);
                let qc = fx * fx + fy * fy - r2;
                let u = (-qb + (qb * qb - 4.0 * qa * qc).max(0.0).sqrt()) / (2.0 * qa);
                return [a[0] + u * dx, a[1] + u * dy];
            }
            a = b;
            k += 1;
        }
    }
}

/// The stations of a polyline's vertices.
fn stations(pts: &[[f64; 2]]) -> Vec<f64> {
    let mut s = vec![0.0];
    for w in pts.windows(2) {
        s.push(s.last().unwrap() + m::hypot(w[1][0] - w[0][0], w[1][1] - w[0][1]));
    }
    s
}

/// The signed curvature of the circle through three points (positive = turning left), 1/m.
pub fn menger_curvature(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    let cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    let d = |p: [f64; 2], q: [f64; 2]| m::hypot(q[0] - p[0], q[1] - p[1]);
    2.0 * cross / (d(a, b) * d(b, c) * d(a, c))
}

/// A cubic spline of one coordinate over knots `t` by its second derivatives at the knots.
// written out: the crates at hand fit Catmull-Rom or natural splines, not a clamped start with a
// free end, and the tridiagonal solve is a dozen lines
struct Cubic<'a> {
    t: &'a [f64],
    y: &'a [f64],
    m2: Vec<f64>,
}

impl<'a> Cubic<'a> {
    /// The spline with slope `slope0` at the first knot and no curvature at the last.
    fn clamped_natural(t: &'a [f64], y: &'a [f64], slope0: f64) -> Cubic<'a> {
        let n = t.len();
        let h: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
        // rows: (sub, diag, sup, rhs); Thomas algorithm (the matrix is diagonally dominant)
        let mut sub = vec![0.0; n];
        let mut diag = vec![1.0; n];
        let mut sup = vec![0.0; n];
        let mut rhs = vec![0.0; n];
        diag[0] = 2.0 * h[0];
        sup[0] = h[0];
        rhs[0] = 6.0 * ((y[1] - y[0]) / h[0] - slope0);
        for i in 1..n - 1 {
            sub[i] = h[i - 1];
            diag[i] = 2.0 * (h[i - 1] + h[i]);
            sup[i] = h[i];
            rhs[i] = 6.0 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1]);
        }
        for i in 1..n {
            let w = sub[i] / diag[i - 1];
            diag[i] -= w * sup[i - 1];
            rhs[i] -= w * rhs[i - 1];
        }
        let mut m2 = vec![0.0; n];
        m2[n - 1] = rhs[n - 1] / diag[n - 1];
        for i in (0..n - 1).rev() {
            m2[i] = (rhs[i] - sup[i] * m2[i + 1]) / diag[i];
        }
        Cubic { t, y, m2 }
    }

    /// Value, first and second derivative at `u` into interval `i`.
    fn eval(&self, i: usize, u: f64) -> (f64, f64, f64) {
        let h = self.t[i + 1] - self.t[i];
        let (m0, m1) = (self.m2[i], self.m2[i + 1]);
        let b = (self.y[i + 1] - self.y[i]) / h - h * (2.0 * m0 + m1) / 6.0;
        let c3 = (m1 - m0) / (6.0 * h);
        (
            self.y[i] + u * (b + u * (m0 / 2.0 + u * c3)),
            b + u * (m0 + 3.0 * c3 * u),
            m0 + 6.0 * c3 * u,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spline_passes_through_the_points_and_leaves_along_x() {
        let pts = [[0.0, 0.0], [30.0, 12.0], [60.0, 0.0], [90.0, 8.0]];
        let p = ReferencePath::new(&pts, PathShape::Spline);
        for q in &pts {
            let d = p
                .points()
                .iter()
                .map(|v| m::hypot(v[0] - q[0], v[1] - q[1]))
                .fold(f64::INFINITY, f64::min);
            assert!(d < 1e-9, "{q:?}: {d}");
        }
        assert!(p.heading[0].abs() < 1e-12);
        // free end: no curvature at the last point
        assert!(p.kappa.last().unwrap().abs() < 1e-12);
    }

    #[test]
    fn points_on_a_circle_give_its_curvature() {
        // 10-degree steps on a circle of radius 40 m, centre (0, 40): a left turn
        let r = 40.0;
        let pts: Vec<[f64; 2]> = (0..=30)
            .map(|i| {
                let a = (i as f64 * 10.0).to_radians();
                [r * a.sin(), r - r * a.cos()]
            })
            .collect();
        let p = ReferencePath::new(&pts, PathShape::Spline);
        // away from the ends (the free end and the clamped start bend the spline there)
        for s in [60.0, 100.0, 140.0] {
            let k = p.curvature_at(s);
            assert!((k * r - 1.0).abs() < 0.01, "s = {s}: {k}");
        }
        // the polyline's corners: the circle through three of its points is the circle itself
        let p = ReferencePath::new(&pts, PathShape::Polyline);
        assert!((p.kappa[5] * r - 1.0).abs() < 1e-12);
    }

    #[test]
    fn projection_hand_computed() {
        let p = ReferencePath::new(
            &[[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]],
            PathShape::Polyline,
        );
        let pr = p.project([4.0, 1.5], 0);
        assert!((pr.station_m - 4.0).abs() < 1e-12 && (pr.offset_m - 1.5).abs() < 1e-12);
        assert!(pr.heading_rad.abs() < 1e-12);
        // right of the second segment (heading +y): negative offset, station 10 + 3
        let pr = p.project([11.0, 3.0], 0);
        assert!((pr.station_m - 13.0).abs() < 1e-12 && (pr.offset_m + 1.0).abs() < 1e-12);
        assert!((pr.heading_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        // past the end: on the continuation
        let pr = p.project([10.0, 14.0], 1);
        assert!((pr.station_m - 24.0).abs() < 1e-12 && pr.offset_m.abs() < 1e-12);
        assert_eq!(p.point_at(24.0), [10.0, 14.0]);
    }

    #[test]
    fn goal_point_on_the_circle_around_the_car() {
        let p = ReferencePath::new(&[[0.0, 0.0], [100.0, 0.0]], PathShape::Polyline);
        // car 1 m to the left of the line at x = 5: the goal 2 m away is at x = 5 + sqrt(3)
        let g = p.point_at_distance([5.0, 1.0], 5.0, 2.0);
        assert!((g[0] - 5.0 - 3f64.sqrt()).abs() < 1e-12 && g[1].abs() < 1e-12);
        // near the end the goal lies on the continuation
        let g = p.point_at_distance([99.0, 0.0], 99.0, 5.0);
        assert!((g[0] - 104.0).abs() < 1e-9 && g[1].abs() < 1e-12);
    }

    #[test]
    fn menger_sign_and_size() {
        // a unit circle's quarter points, counter-clockwise: +1
        let k = menger_curvature([1.0, 0.0], [0.0, 1.0], [-1.0, 0.0]);
        assert!((k - 1.0).abs() < 1e-12);
        assert!((menger_curvature([-1.0, 0.0], [0.0, 1.0], [1.0, 0.0]) + 1.0).abs() < 1e-12);
    }
}
