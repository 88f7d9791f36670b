// Hole bridging: join every hole loop to the ring of its face by a two-way bridge (Eberly's
// method), every decision exact.
//
// Holes are taken in lexicographic order of their smallest point M. The ray from M towards -x
// first meets the boundary at a point R, or inside an edge ab at I; in the second case the
// visible point is the one of smallest angle to the ray inside the closed triangle M, I, P (P
// the end of ab with the smaller (x, y)), nearest to M on ties: nothing lies strictly inside
// that triangle nearer the ray, so the segment M-R crosses no edge and passes through no point.
// Why the bridge joins the right rings: every hole whose M comes earlier is already part of a
// ring, and no later hole reaches left of M (its points are all lexicographically at least its
// own M >= this M), so the first boundary met by the ray lies on the ring of M's face, which is
// the face's outer ring with its earlier holes. Where the rings visit R (or a hole visits M) more
// than once, the node to join is the one whose sector holds the direction towards M (towards -x
// at M): an exact sector test, which is what keeps touching holes and pinched rings right.
//
// Whether a loop is a hole is read off its smallest point M: the open ray from M towards -x
// meets no point of the loop, so -x points into the unbounded side of the loop, which is on
// the loop's left exactly when the loop is clockwise. So the loop is a hole exactly when one of
// its visits of M has a sector (from the next edge counter-clockwise to the previous one)
// holding -x, and that visit is the node to bridge from. No area is computed.
#ifndef EARCLIP_BRIDGE_HPP
#define EARCLIP_BRIDGE_HPP

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <vector>

#include "grid.hpp"
#include "points.hpp"
#include "primitives.hpp"
#include "ring.hpp"

namespace eec {

template <class P>
class Bridging {
   public:
    Bridging(const P& pts, Rings& rings) : pts_(pts), rings_(rings) {}

    // Adds the loops to rings and links every hole into the ring of its face. Returns one node
    // of each face's ring (the first node of each counter-clockwise loop, in loop order).
    std::vector<Index> bridge_holes(const std::vector<Index>& loop_points,
                                    const std::vector<std::int64_t>& loop_offsets) {
        std::vector<Index> outers;
        std::vector<Hole> holes;
        at_head_.assign(static_cast<std::size_t>(pts_.size()), NONE);
        std::size_t loops = loop_offsets.size() - 1;
        at_next_.assign(loop_points.size() + 2 * loops, NONE);  // every node, bridges included
        for (std::size_t k = 0; k < loops; ++k) {
            Index count = static_cast<Index>(loop_offsets[k + 1] - loop_offsets[k]);
            if (count < 3) fail(INTERNAL, {static_cast<std::int64_t>(k)}, "a loop of fewer than three points");
            Index first = rings_.add_loop(loop_points.data() + loop_offsets[k], count);
            for (Index n = first; n < first + count; ++n) add_node_at(n);
            Index m = smallest_point(first, count);
            Index m_node = leftward_node(first, count, m);
            if (m_node == NONE) {
                outers.push_back(first);
            } else {
                holes.push_back({m, m_node});
            }
        }
        if (holes.empty()) return outers;
        build_grids(loop_points, loop_offsets, holes.size());
        std::stable_sort(holes.begin(), holes.end(),
                         [&](const Hole& u, const Hole& v) { return pts_.compare_xy(u.m, v.m) < 0; });
        for (const Hole& hole : holes) {
            ++ray_;
            Hit hit = first_hit(hole.m);
            if (hit.kind == Hit::NO) fail(INTERNAL, {hole.m}, "bridge: a hole whose ray meets no boundary");
            Index r = hit.kind == Hit::VERTEX ? hit.a : visible_vertex(hole.m, hit.a, hit.b);
            Index r_node = node_towards(r, hole.m);
            auto bridge = rings_.split_in(r_node, hole.m_node);
            add_node_at(bridge.first);
            add_node_at(bridge.second);
            add_segment(hole.m, r);
        }
        return outers;
    }

   private:
    struct Hole {
        Index m;       // the hole's smallest point
        Index m_node;  // its visit of m whose sector holds -x
    };
    struct Hit {  // the ray's first hit: a point, or the inside of edge lo -> hi (lo below)
        enum Kind { NO, VERTEX, EDGE } kind = NO;
        Index a = NONE, b = NONE;
    };

    void add_node_at(Index n) {
        Index p = rings_.point[n];
        assert(static_cast<std::size_t>(n) < at_next_.size());
        at_next_[n] = at_head_[p];
        at_head_[p] = n;
    }

    // The lexicographically smallest point of the loop of nodes first .. first + count.
    Index smallest_point(Index first, Index count) const {
        Index m = rings_.point[first];
        for (Index n = first + 1; n < first + count; ++n)
            if (pts_.compare_xy(rings_.point[n], m) < 0) m = rings_.point[n];
        return m;
    }

    // The visit of point m in the loop whose sector holds the direction -x; NONE when there is
    // none (the loop is counter-clockwise). Two such visits would be a bug.
    Index leftward_node(Index first, Index count, Index m) const {
        Index found = NONE;
        for (Index n = first; n < first + count; ++n) {
            if (rings_.point[n] != m) continue;
            if (locate_leftward_in_sector(pts_, m, rings_.point[rings_.next[n]],
                                          rings_.point[rings_.prev[n]]) > 0) {
                if (found != NONE) fail(INTERNAL, {m}, "bridge: two visits of a hole's smallest point hold -x");
                found = n;
            }
        }
        return found;
    }

    // The one node visiting point r whose sector holds the direction towards point m.
    Index node_towards(Index r, Index m) const {
        Index found = NONE;
        for (Index n = at_head_[r]; n != NONE; n = at_next_[n]) {
            if (locate_in_sector(pts_, m, r, rings_.point[rings_.next[n]], rings_.point[rings_.prev[n]]) > 0) {
                if (found != NONE) fail(INTERNAL, {r, m}, "bridge: two nodes see the bridge direction");
                found = n;
            }
        }
        if (found == NONE) fail(INTERNAL, {r, m}, "bridge: no node sees the bridge direction");
        return found;
    }

    void build_grids(const std::vector<Index>& loop_points, const std::vector<std::int64_t>& loop_offsets,
                     std::size_t hole_count) {
        std::vector<Index> points;  // the distinct points of the loops
        for (Index p = 0; p < pts_.size(); ++p)
            if (at_head_[p] != NONE) points.push_back(p);
        double x0 = pts_.approx_x(points[0]), x1 = x0, y0 = pts_.approx_y(points[0]), y1 = y0, big = 0;
        for (Index p : points) {
            double x = pts_.approx_x(p), y = pts_.approx_y(p);
            x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
            big = std::max(big, std::max(std::fabs(x), std::fabs(y)));
        }
        double err = approximation_error(!P::exact_callbacks, big);
        std::size_t edges = loop_points.size();
        seg_a_.reserve(edges + hole_count);
        seg_b_.reserve(edges + hole_count);
        seen_.reserve(edges + hole_count);
        segments_.frame.init(x0, y0, x1, y1, static_cast<std::int64_t>(edges), err);
        segments_.reset();
        for (std::size_t k = 0; k + 1 < loop_offsets.size(); ++k) {
            for (std::int64_t j = loop_offsets[k]; j < loop_offsets[k + 1]; ++j) {
                std::int64_t i = (j + 1 == loop_offsets[k + 1]) ? loop_offsets[k] : j + 1;
                add_segment(loop_points[j], loop_points[i]);
            }
        }
        points_.frame.init(x0, y0, x1, y1, static_cast<std::int64_t>(points.size()), err);
        points_.build(points.data(), static_cast<Index>(points.size()), [&](Index p, double& x, double& y) {
            x = pts_.approx_x(p);
            y = pts_.approx_y(p);
        });
    }

    void add_segment(Index a, Index b) {
        Index k = static_cast<Index>(seg_a_.size());
        seg_a_.push_back(a);
        seg_b_.push_back(b);
        seen_.push_back(0);
        segments_.add(k, pts_.approx_x(a), pts_.approx_y(a), pts_.approx_x(b), pts_.approx_y(b));
    }

    // Where segment ab meets the ray from m towards -x first, if at all (a point, or the open
    // inside of the edge, named lo -> hi upwards).
    Hit hit_of(Index m, Index a, Index b) const {
        Hit h;
        int ya = pts_.compare_y(a, m), yb = pts_.compare_y(b, m);
        if (ya == 0 && yb == 0) {  // along the ray's line: its end nearer m
            Index v = pts_.compare_x(a, b) > 0 ? a : b;
            if (pts_.compare_x(v, m) < 0) h = {Hit::VERTEX, v, NONE};
        } else if (ya == 0) {
            if (pts_.compare_x(a, m) < 0) h = {Hit::VERTEX, a, NONE};
        } else if (yb == 0) {
            if (pts_.compare_x(b, m) < 0) h = {Hit::VERTEX, b, NONE};
        } else if (ya < 0 && yb > 0) {
            if (pts_.orient(a, b, m) < 0) h = {Hit::EDGE, a, b};  // m right of upward a -> b
        } else if (yb < 0 && ya > 0) {
            if (pts_.orient(b, a, m) < 0) h = {Hit::EDGE, b, a};
        }
        return h;
    }

    // The sign of x1 - x2 where two edges (lo -> hi, both crossing the ray's line strictly)
    // cross that line. Edges neither cross nor touch inside, so their order along any
    // horizontal line of their common height range is the same: read it at the higher of the
    // two lower ends (or, when they share the lower end, at the lower of the two upper ends).
    int compare_crossings(Index lo1, Index hi1, Index lo2, Index hi2) const {
        if (lo1 == lo2 && hi1 == hi2) return 0;
        int s;
        bool second_tested;  // true: a point of edge 2 is tested against edge 1
        if (lo1 == lo2) {
            second_tested = pts_.compare_y(hi2, hi1) <= 0;
            s = second_tested ? pts_.orient(lo1, hi1, hi2) : pts_.orient(lo2, hi2, hi1);
        } else {
            second_tested = pts_.compare_y(lo2, lo1) >= 0;
            s = second_tested ? pts_.orient(lo1, hi1, lo2) : pts_.orient(lo2, hi2, lo1);
        }
        if (s == 0) fail(INTERNAL, {lo1, hi1, lo2, hi2}, "bridge: two edges touch inside");
        // s > 0: the tested point is left of the other edge, so its edge crosses further left
        return second_tested ? s : -s;
    }

    // True when hit h lies strictly right of (nearer m than) hit best.
    bool nearer(const Hit& h, const Hit& best) const {
        if (h.kind == Hit::VERTEX && best.kind == Hit::VERTEX) return pts_.compare_x(h.a, best.a) > 0;
        if (h.kind == Hit::VERTEX) return pts_.orient(best.a, best.b, h.a) < 0;
        if (best.kind == Hit::VERTEX) return pts_.orient(h.a, h.b, best.a) > 0;
        return compare_crossings(h.a, h.b, best.a, best.b) > 0;
    }

    // The lowest column that can still hold a hit nearer m than best (see grid.hpp: a segment
    // is stored in the cells that any of its points, the crossing included, can land in).
    Index last_column(const Hit& best, Index m) const {
        const GridFrame& f = segments_.frame;
        if (best.kind == Hit::VERTEX) return f.column(pts_.approx_x(best.a)) - 1;
        double xa = pts_.approx_x(best.a), xb = pts_.approx_x(best.b);
        Index floor_column = f.column(std::min(xa, xb)) - 1;  // monotone: always safe
        if (!f.walks_triangles()) return floor_column;
        double ya = f.gy(pts_.approx_y(best.a)), yb = f.gy(pts_.approx_y(best.b)), ym = f.gy(pts_.approx_y(m));
        double ga = f.gx(xa), gb = f.gx(xb);
        double t = (ym - ya) / (yb - ya);
        if (!(t >= 0 && t <= 1)) return floor_column;
        double g = ga + t * (gb - ga) - 2.0 - 2.0 * f.margin_x();
        return std::max(floor_column, f.clamp_column(g) - 1);
    }

    // The first boundary hit of the ray from m towards -x: the cells of m's row, from m's
    // column leftwards, until no nearer hit can come.
    Hit first_hit(Index m) {
        const GridFrame& f = segments_.frame;
        Index row = f.row(pts_.approx_y(m));
        Hit best;
        Index stop = -1;
        for (Index i = f.column(pts_.approx_x(m)); i >= 0 && i >= stop; --i) {
            segments_.scan_cell(f.cell(i, row), [&](Index k) {
                if (seen_[k] == ray_) return;
                seen_[k] = ray_;
                Hit h = hit_of(m, seg_a_[k], seg_b_[k]);
                if (h.kind != Hit::NO && (best.kind == Hit::NO || nearer(h, best))) {
                    best = h;
                    stop = last_column(best, m);
                }
            });
        }
        return best;
    }

    // The point that m sees along the hit edge ab (Eberly's rule, decided exactly). A point q is
    // in the closed triangle M, I, P when it is on P's side of the horizontal line through M
    // (the line MI), on M's side of the line ab (the line IP), and on the triangle's side of the
    // line PM; so I itself is never constructed. The triangle lies in triangle M, a, b and in
    // the box of M and P: the grid walks the first within the second.
    Index visible_vertex(Index m, Index a, Index b) {
        Index p = pts_.compare_xy(a, b) < 0 ? a : b;
        Index other = p == a ? b : a;
        bool upper = pts_.compare_y(p, m) > 0;
        int side_of_m = pts_.orient(a, b, m);
        int side_of_mp = pts_.orient(p, m, other);
        Index best = p;
        const GridFrame& f = points_.frame;
        double xm = pts_.approx_x(m), ym = pts_.approx_y(m), xp = pts_.approx_x(p), yp = pts_.approx_y(p);
        const double xs[3] = {xm, pts_.approx_x(a), pts_.approx_x(b)};
        const double ys[3] = {ym, pts_.approx_y(a), pts_.approx_y(b)};
        auto consider = [&](Index q) {
            if (q == m || q == best || q == p) return false;
            if (pts_.compare_x(q, m) >= 0) return false;
            int cy = pts_.compare_y(q, m);
            if (upper ? cy < 0 : cy > 0) return false;
            if (pts_.orient(a, b, q) * side_of_m < 0) return false;
            if (pts_.orient(p, m, q) * side_of_mp < 0) return false;
            int turn = pts_.orient(m, best, q);
            if (upper ? turn < 0 : turn > 0) return false;      // further from the ray than best
            if (turn == 0 && !(pts_.compare_x(q, best) > 0)) return false;  // same direction, not nearer
            best = q;
            return false;
        };
        points_.scan(f.triangle(xs, ys, f.column(xp), f.column(xm), f.row(std::min(yp, ym)),
                                f.row(std::max(yp, ym))),
                     [](Index) { return true; }, consider);
        return best;
    }

    const P& pts_;
    Rings& rings_;
    std::vector<Index> at_head_;  // per point: the last node visiting it, NONE if none
    std::vector<Index> at_next_;  // per node: the previous node visiting the same point
    std::vector<Index> seg_a_, seg_b_;
    std::vector<Index> seen_;  // per segment: the last ray that looked at it
    Index ray_ = 0;
    SegmentGrid segments_;
    PointGrid points_;
};

// Adds the loops to rings, links every hole into its face's ring and returns one node of each
// face's ring, in loop order.
template <class P>
std::vector<Index> bridge_holes(const P& pts, Rings& rings, const std::vector<Index>& loop_points,
                                const std::vector<std::int64_t>& loop_offsets) {
    Bridging<P> bridging(pts, rings);
    return bridging.bridge_holes(loop_points, loop_offsets);
}

}  // namespace eec

#endif
