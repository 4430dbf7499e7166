//! Plane geometry used to rebuild a linkage from link lengths: circle–circle
//! and circle–line intersections with the branch taken from a nominal layout.

/// A point in the plane.
pub type P2 = [f64; 2];

/// `x > 0`, false for NaN: the guard for lengths and distances.
pub(crate) fn positive(x: f64) -> bool {
    x > 0.0
}

pub(crate) fn sub(a: P2, b: P2) -> P2 {
    [a[0] - b[0], a[1] - b[1]]
}

pub(crate) fn add(a: P2, b: P2) -> P2 {
    [a[0] + b[0], a[1] + b[1]]
}

pub(crate) fn scale(a: P2, s: f64) -> P2 {
    [a[0] * s, a[1] * s]
}

pub(crate) fn norm(a: P2) -> f64 {
    a[0].hypot(a[1])
}

pub(crate) fn dist(a: P2, b: P2) -> f64 {
    norm(sub(a, b))
}

pub(crate) fn cross(a: P2, b: P2) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

pub(crate) fn rotate(a: P2, ang: f64) -> P2 {
    let (s, c) = ang.sin_cos();
    [c * a[0] - s * a[1], s * a[0] + c * a[1]]
}

/// Signed angle from `u` to `v` in (−π, π].
/// Tolerance half-width of the included angle between arms `la` and `lb`
/// (REFERENCE §4): the angle change that moves the third side of the
/// triangle by `t`, Δ∠ = t·l_ab/(la·lb·|sin ∠|). A degenerate (straight)
/// ternary link would make the rule blow up; |sin| is floored at 1e-3 so the
/// band stays finite (documented in conventions.md).
pub(crate) fn included_angle_band(t: f64, la: f64, lb: f64, angle: f64) -> f64 {
    let lab = (la * la + lb * lb - 2.0 * la * lb * angle.cos())
        .max(0.0)
        .sqrt();
    t * lab / (la * lb * angle.sin().abs().max(1e-3))
}

pub(crate) fn signed_angle(u: P2, v: P2) -> f64 {
    cross(u, v).atan2(u[0] * v[0] + u[1] * v[1])
}

/// Which side of the directed line a→b the point p lies on (+1 left, −1 right).
pub(crate) fn side(a: P2, b: P2, p: P2) -> f64 {
    if cross(sub(b, a), sub(p, a)) >= 0.0 {
        1.0
    } else {
        -1.0
    }
}

/// Both intersections of circle (c1, r1) and circle (c2, r2): first the one
/// on the left of the directed line c1→c2, then the one on its right;
/// `None` when the circles do not meet.
pub(crate) fn circle_circle_both(c1: P2, r1: f64, c2: P2, r2: f64) -> Option<[P2; 2]> {
    let d = dist(c1, c2);
    if !positive(d) || !positive(r1) || !positive(r2) {
        return None;
    }
    let a = (r1 * r1 - r2 * r2 + d * d) / (2.0 * d);
    let h2 = r1 * r1 - a * a;
    if h2 < 0.0 {
        return None;
    }
    let h = h2.sqrt();
    let ex = scale(sub(c2, c1), 1.0 / d);
    let ey = [-ex[1], ex[0]];
    let m = add(c1, scale(ex, a));
    Some([add(m, scale(ey, h)), add(m, scale(ey, -h))])
}

/// The intersection of circle (c1, r1) and circle (c2, r2) that lies on side
/// `s` of the directed line c1→c2 (+1 left, −1 right).
pub(crate) fn circle_circle(c1: P2, r1: f64, c2: P2, r2: f64, s: f64) -> Option<P2> {
    circle_circle_both(c1, r1, c2, r2).map(|b| if s >= 0.0 { b[0] } else { b[1] })
}

/// The intersection of circle (c, r) with the vertical line x = x0 whose y is
/// on side `s` (+1 above the centre, −1 below).
pub(crate) fn circle_vertical(c: P2, r: f64, x0: f64, s: f64) -> Option<P2> {
    let dx = x0 - c[0];
    let h2 = r * r - dx * dx;
    if !positive(r) || h2 < 0.0 {
        return None;
    }
    Some([x0, c[1] + s * h2.sqrt()])
}

/// The axis-aligned rectangle around `points`, grown by `margin` on each
/// side, counter-clockwise from the lower-left corner.
pub fn bounding_rectangle(points: impl IntoIterator<Item = P2>, margin: f64) -> Vec<P2> {
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for p in points {
        x0 = x0.min(p[0]);
        y0 = y0.min(p[1]);
        x1 = x1.max(p[0]);
        y1 = y1.max(p[1]);
    }
    let m = margin;
    vec![
        [x0 - m, y0 - m],
        [x1 + m, y0 - m],
        [x1 + m, y1 + m],
        [x0 - m, y1 + m],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn intersections_satisfy_both_constraints() {
        let p = circle_circle([0.0, 0.0], 2.0, [3.0, 0.0], 2.5, 1.0).unwrap();
        assert!((dist(p, [0.0, 0.0]) - 2.0).abs() < 1e-12);
        assert!((dist(p, [3.0, 0.0]) - 2.5).abs() < 1e-12);
        assert!(p[1] > 0.0);
        let q = circle_circle([0.0, 0.0], 2.0, [3.0, 0.0], 2.5, -1.0).unwrap();
        assert!(q[1] < 0.0);
        assert!(circle_circle([0.0, 0.0], 1.0, [3.0, 0.0], 1.0, 1.0).is_none());
        let v = circle_vertical([1.0, 0.5], 2.0, 0.0, 1.0).unwrap();
        assert!((dist(v, [1.0, 0.5]) - 2.0).abs() < 1e-12 && v[0] == 0.0 && v[1] > 0.5);
        assert!(circle_vertical([1.0, 0.5], 0.5, 0.0, 1.0).is_none());
        let a = signed_angle([1.0, 0.0], rotate([1.0, 0.0], 2.0));
        assert!((a - 2.0).abs() < 1e-12);
    }
}
