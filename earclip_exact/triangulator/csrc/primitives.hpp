// Exact primitives built from the point interface (points.hpp): one home for each, used by every
// stage of the core. All decisions are orient2d and exact coordinate comparisons.
#ifndef EARCLIP_PRIMITIVES_HPP
#define EARCLIP_PRIMITIVES_HPP

#include "points.hpp"

namespace eec {

// True when p lies in the closed box spanned by a and b.
template <class P>
bool in_closed_box(const P& pts, Index p, Index a, Index b) {
    int xa = pts.compare_x(p, a), xb = pts.compare_x(p, b);
    int ya = pts.compare_y(p, a), yb = pts.compare_y(p, b);
    return xa * xb <= 0 && ya * yb <= 0;
}

// True when p lies in the open interior of segment ab (a != b).
template <class P>
bool on_open_segment(const P& pts, Index p, Index a, Index b) {
    if (pts.same(p, a) || pts.same(p, b)) return false;
    return in_closed_box(pts, p, a, b) && pts.orient(a, b, p) == 0;
}

// True when segments ab and cd cross properly: one common point, interior to both.
template <class P>
bool segments_cross(const P& pts, Index a, Index b, Index c, Index d) {
    int o1 = pts.orient(a, b, c);
    int o2 = pts.orient(a, b, d);
    if (o1 == 0 || o2 == 0 || o1 == o2) return false;
    int o3 = pts.orient(c, d, a);
    int o4 = pts.orient(c, d, b);
    return o3 != 0 && o4 != 0 && o3 != o4;
}

// 0 when the direction c -> q lies in the upper half-plane (angle in [0, pi)), 1 otherwise.
template <class P>
int half_towards(const P& pts, Index c, Index q) {
    int dy = pts.compare_y(q, c);
    return (dy > 0 || (dy == 0 && pts.compare_x(q, c) > 0)) ? 0 : 1;
}

// Angular order of directions center -> p and center -> q, counter-clockwise from +x inclusive:
// negative when p comes first, 0 when they point the same way.
template <class P>
int compare_around(const P& pts, Index center, Index p, Index q) {
    int hp = half_towards(pts, center, p), hq = half_towards(pts, center, q);
    if (hp != hq) return hp - hq;
    return -pts.orient(center, p, q);
}

// For collinear apex, u, v (u, v != apex): true when u and v lie on the same ray from apex.
template <class P>
bool same_direction(const P& pts, Index apex, Index u, Index v) {
    return pts.compare_x(u, apex) == pts.compare_x(v, apex) &&
           pts.compare_y(u, apex) == pts.compare_y(v, apex);
}

// Where direction apex -> d lies relative to the sector swept counter-clockwise from
// apex -> first to apex -> second: +1 strictly inside, 0 on one of its two rays or at the apex
// itself (d == apex), -1 outside. first and second differ from apex. When both rays point the
// same way the sector is the full turn less that ray. The same answers as
// predicates.derived.locate_in_sector: INSIDE +1, OUTSIDE -1, ON_FIRST / ON_SECOND / AT_APEX 0.
//
// The test is written over two probes so that it also serves a direction that is not a point
// (the bridge's ray towards -x): side(u) is orient(apex, u, apex + direction) and along(u) tells
// whether the direction is that of apex -> u (only asked when side(u) == 0).
template <class P, class Side, class Along>
int locate_direction_in_sector(const P& pts, Index apex, Index first, Index second,
                               const Side& side, const Along& along) {
    int of = side(first);
    if (of == 0 && along(first)) return 0;
    int os = side(second);
    if (os == 0 && along(second)) return 0;
    int turn = pts.orient(apex, first, second);
    if (turn > 0) return (of > 0 && os < 0) ? 1 : -1;  // convex sector
    if (turn < 0) return (of > 0 || os < 0) ? 1 : -1;  // reflex sector
    // first and second collinear with apex: the full turn, or a straight angle
    if (same_direction(pts, apex, first, second)) return 1;  // full turn less the ray
    return of > 0 ? 1 : -1;  // straight angle: the half-plane left of apex -> first
}

template <class P>
int locate_in_sector(const P& pts, Index d, Index apex, Index first, Index second) {
    if (pts.same(d, apex)) return 0;  // AT_APEX
    return locate_direction_in_sector(
        pts, apex, first, second, [&](Index u) { return pts.orient(apex, u, d); },
        [&](Index u) { return same_direction(pts, apex, u, d); });
}

// locate_in_sector for the direction -x (towards smaller x) from apex, which is not a point:
// orient(apex, u, apex + (-1, 0)) = u.y - apex.y, and -x is the direction of apex -> u when u
// has apex's y and a smaller x.
template <class P>
int locate_leftward_in_sector(const P& pts, Index apex, Index first, Index second) {
    return locate_direction_in_sector(
        pts, apex, first, second, [&](Index u) { return pts.compare_y(u, apex); },
        [&](Index u) { return pts.compare_x(u, apex) < 0; });
}

}  // namespace eec

#endif
