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

// Where direction apex -> d lies relative to the sector swept counter-clockwise from
// apex -> first to apex -> second: +1 strictly inside, 0 on one of its two rays, -1 outside.
// A sector of exactly pi or more is handled (first == second direction means the full turn).
template <class P>
int locate_in_sector(const P& pts, Index d, Index apex, Index first, Index second) {
    int turn = pts.orient(apex, first, second);
    int of = pts.orient(apex, first, d);
    int os = pts.orient(apex, second, d);
    auto same_ray = [&](Index u, int o) {
        // d on the ray apex -> u: collinear and on the same side of apex
        if (o != 0) return false;
        return (pts.compare_x(d, apex) == pts.compare_x(u, apex)) &&
               (pts.compare_y(d, apex) == pts.compare_y(u, apex));
    };
    if (same_ray(first, of) || same_ray(second, os)) return 0;
    if (turn > 0) return (of > 0 && os < 0) ? 1 : -1;  // convex sector
    if (turn < 0) return (of > 0 || os < 0) ? 1 : -1;  // reflex sector
    // first and second collinear with apex: a straight angle, or the full turn
    bool same_direction = (pts.compare_x(first, apex) == pts.compare_x(second, apex)) &&
                          (pts.compare_y(first, apex) == pts.compare_y(second, apex));
    if (same_direction) return 1;  // full turn minus the ray itself
    return of > 0 ? 1 : -1;        // straight angle: the left side of apex -> first
}

}  // namespace eec

#endif
