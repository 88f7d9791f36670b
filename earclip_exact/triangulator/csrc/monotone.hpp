// Triangulating the region bounded by loops in O(n log n): one sweep that partitions the region
// into monotone pieces (Lee and Preparata 1977; de Berg et al., Computational Geometry, ch. 3)
// and triangulates every piece by the linear stack method while the sweep goes on. Holes need no
// bridges: they are simply more edges in the sweep.
//
// Input: exactly what triangulate_loops (loops.hpp) takes, the boundary pre-pass's loops: point
// ids, the region on the left of every edge, no point in the open interior of an edge, no two
// edges crossing, edges alternating in/out around every point (so the winding number is 0 or 1
// off the edges). Points may be visited several times (pinched: a loop touching itself, holes
// touching each other or the outer loop). Output: counter-clockwise triangles of positive area on
// the loop points only, every loop point a corner of the triangles around it (no T-junctions).
//
// Sweep order. Events are the distinct points in lexicographic (x, y) order, compare_xy of the
// point interface: the order of the linear functional x + eps*y for an infinitesimal eps > 0, a
// sweep line turned by an infinitesimal angle. No two points share a sweep position, so vertical
// edges, equal x and horizontal runs need no special case: the algorithm is de Berg's in general
// position with respect to the sweep, and all its geometric decisions are orient2d, which does not
// depend on the sweep direction. (x, y) rather than (y, x) because that is the order of the point
// interface and of the pre-pass's sweep, whose status comparator `Below` this sweep reuses; the
// two are mirror images of each other. "Left/right" below means lexicographically smaller/larger,
// "below/above" the order of the status.
//
// Status. The edges crossing the sweep line, ordered bottom to top by EndsBelow. The
// winding number changes by one across each, so the intervals between consecutive edges are
// alternately outside and inside; an inside interval (a "region") lies above an edge directed
// left to right (its lower edge) and below one directed right to left (its upper edge). Each
// region holds one monotone piece under construction, or two pieces after a merge vertex whose
// diagonal is still pending (de Berg's "helper is a merge vertex"); a piece is the stack of the
// linear method: s_0 .. s_k, where s_1 .. s_k lie on one chain and form a chain that is reflex or
// flat seen from inside, s_0 is the last vertex of the other chain (or the piece's first vertex),
// and s_k is the last vertex processed in the piece (de Berg's helper).
//
// Events at a point w (why weakly simple input is handled). All occurrences of w in the loops are
// handled together, at one event. The edges ending at w (left edges L_1 .. L_m, bottom to top) are
// contiguous in the status, because no edge passes through w (no point inside an edge) and no
// edges cross; the edges starting at w (right edges R_1 .. R_r) are inserted contiguously, ordered
// by direction. Around w the edges alternate in/out, so the sectors of w between consecutive edges
// are alternately inside and outside the region, and each inside sector is exactly one occurrence
// of w with its two edges (the pre-pass traced each loop through the empty sector at every
// visit). The sectors are of four kinds, read off the status, each handled as de Berg's vertex
// types are:
//   * between L_j and L_{j+1}, inside: an end vertex of the region between them: its piece (or
//     both pieces) is closed by a fan from w;
//   * between R_j and R_{j+1}, inside: a start vertex: a new region with the piece [w];
//   * the sector through the downward direction (between L_1 and R_1; with m = 0 or r = 0 it also
//     contains the upward direction): inside exactly when the interval below w is a region RB;
//     with m, r > 0 w is a regular vertex on RB's upper chain; with r = 0 it is a merge vertex
//     (RB merges with the region above L_m, the two pieces wait for the next vertex of the merged
//     region, where the pending diagonal is drawn); with m = 0 it is a split vertex inside RB
//     (diagonal from w to the last vertex of RB's piece, or to the pending merge vertex);
//   * the sector through the upward direction (between R_r and L_m, m, r > 0): a regular vertex on
//     the lower chain of the region above L_m.
// Every sector of w is handled once, at w's place in the status, and the regions it touches are
// disjoint, so occurrences of one point never interfere: a pinched point is simply several of
// these cases at one event. Every diagonal joins w to a vertex of the same region, drawn through
// the sector of w that faces that region, so it runs inside the region: the region between the
// sweep positions of a piece's last vertex and w contains no other loop point. Because every
// pinch is resolved at its event, each piece is a monotone polygon whose chains are strictly
// monotone in the sweep order and meet only at its first and last vertex, which is what the
// stack method needs.
//
// Collinear runs. The stack method pops a vertex only when the triangle it would cut off has
// strictly positive orientation; a flat vertex stays on the stack, so no zero-area triangle is
// made and no triangle edge passes through a loop point (every loop point is a corner). The fans
// from w over the stack are strictly oriented by the stack invariant (the chain s_0 .. s_k is
// reflex or flat and the edge from s_0 reaches w passing strictly above, or below, every s_i);
// every triangle's orientation is checked anyway, and a non-positive one is an INTERNAL failure,
// never a wrong answer.
//
// Cost: the sort and O(1) set operations per edge, O(n log n); the stack work is linear. State lives
// in the call (reentrant); broken invariants are fail(INTERNAL, ...), never out-of-bounds access.
#ifndef EARCLIP_MONOTONE_HPP
#define EARCLIP_MONOTONE_HPP

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <iterator>
#include <limits>
#include <set>
#include <type_traits>
#include <vector>

#include "boundary.hpp"
#include "points.hpp"

namespace eec {

namespace monotone_detail {

// The status order: edge e below edge f, each given by its ends (lo[e] < hi[e] in sweep order);
// the order of boundary.hpp's `Below`, on the ends' point ids. Collinear edges by id. `At` finds
// a point's place (heterogeneous lookup).
template <class P>
struct EndsBelow {
    using is_transparent = void;
    struct At {
        Index p;
    };
    const P* pts;
    const std::vector<Index>* lo;
    const std::vector<Index>* hi;
    bool operator()(Index e, Index f) const {
        if (e == f) return false;
        Index el = (*lo)[e], eh = (*hi)[e], fl = (*lo)[f], fh = (*hi)[f];
        if (pts->compare_xy(el, fl) >= 0) {
            int s = pts->orient(fl, fh, el);
            if (s == 0) s = pts->orient(fl, fh, eh);
            if (s != 0) return s < 0;
        } else {
            int s = pts->orient(el, eh, fl);
            if (s == 0) s = pts->orient(el, eh, fh);
            if (s != 0) return s > 0;
        }
        return e < f;  // collinear: by id
    }
    bool operator()(Index e, At q) const {  // edge e passes strictly below point q
        return pts->orient((*lo)[e], (*hi)[e], q.p) > 0;
    }
    bool operator()(At q, Index e) const {  // point q lies strictly below edge e
        return pts->orient((*lo)[e], (*hi)[e], q.p) < 0;
    }
};

enum Chain : std::uint8_t { LOWER = 0, UPPER = 1 };

struct Entry {
    Index v;
    Chain chain;  // meaningless for a piece's first vertex while it is alone on the stack
};

// The loop points renumbered in sweep order (point k is the k-th event): compare_xy becomes an
// integer comparison, and float coordinates are copied in that order so that the sweep reads
// memory nearly in sequence (on large inputs the random order of the loops costs more than the
// arithmetic). Exact point sets are asked through the original ids.
template <class P>
class SweepOrder {
   public:
    static constexpr bool exact_callbacks = P::exact_callbacks;
    SweepOrder(const P& base, const std::vector<Index>& ids)
        : base_(base), ids_(ids), copy_(coordinates(base, ids)),
          local_(copy_.data(), static_cast<Index>(copy_.size() / 2)) {}
    Index size() const { return static_cast<Index>(ids_.size()); }
    Index id(Index k) const { return ids_[static_cast<size_t>(k)]; }
    int orient(Index a, Index b, Index c) const {
        if constexpr (std::is_same_v<P, FloatPoints>) {
            return local_.orient(a, b, c);
        } else {
            return base_.orient(id(a), id(b), id(c));
        }
    }
    int compare_xy(Index a, Index b) const { return (a > b) - (a < b); }

   private:
    static std::vector<double> coordinates(const P& base, const std::vector<Index>& ids) {
        std::vector<double> xy;
        if constexpr (std::is_same_v<P, FloatPoints>) {
            xy.resize(2 * ids.size());
            for (size_t k = 0; k < ids.size(); ++k) {
                xy[2 * k] = base.x(ids[k]);
                xy[2 * k + 1] = base.y(ids[k]);
            }
        }
        return xy;
    }
    const P& base_;
    const std::vector<Index>& ids_;
    std::vector<double> copy_;
    FloatPoints local_;
};

// Where w lies relative to a region at w's event.
enum Where { ON_LOWER, ON_UPPER, ON_BOTH, INSIDE };

template <class P>
class Sweep {
   public:
    Sweep(const P& pts, std::vector<Triangle>& out) : pts_(pts), out_(out) {}

    Index new_piece(Index v) {
        Index p;
        if (!free_pieces_.empty()) {
            p = free_pieces_.back();
            free_pieces_.pop_back();
        } else {
            p = static_cast<Index>(pieces_.size());
            pieces_.emplace_back();
        }
        pieces_[p].clear();
        pieces_[p].push_back({v, LOWER});
        return p;
    }

    Index new_region(Index lower_piece, Index upper_piece = -1) {
        Index r;
        if (!free_regions_.empty()) {
            r = free_regions_.back();
            free_regions_.pop_back();
        } else {
            r = static_cast<Index>(regions_.size());
            regions_.emplace_back();
        }
        regions_[r] = {lower_piece, upper_piece};
        return r;
    }

    void free_region(Index r) { free_regions_.push_back(r); }

    // The piece of a region that has one (no pending merge).
    Index single_piece(Index r) const {
        const Region& g = regions_[r];
        if (g.upper != -1) fail(INTERNAL, {r}, "monotone: a merge is still pending");
        return g.lower;
    }

    // Merge two one-piece regions at w: r_below keeps both pieces, pending at w.
    void merge(Index r_below, Index r_above) {
        Index lo = single_piece(r_below), hi = single_piece(r_above);
        regions_[r_below] = {lo, hi};
        free_region(r_above);
    }

    // Process w in region r. For INSIDE (a split) returns the region created above w, which gets
    // the upper piece; r keeps the lower one. Otherwise returns -1.
    Index add(Index r, Index w, Where where) {
        Region g = regions_[r];
        if (g.upper == -1) {
            Index p = g.lower;
            switch (where) {
                case ON_LOWER: push(p, w, LOWER); return -1;
                case ON_UPPER: push(p, w, UPPER); return -1;
                case ON_BOTH:
                    close(p, w);
                    free_region(r);
                    return -1;
                case INSIDE: {
                    // de Berg's split: the diagonal from w to the helper s_k, the top of the stack
                    const Entry top = pieces_[p].back();
                    const bool alone = pieces_[p].size() == 1;
                    Index q = new_piece(top.v);  // may move pieces_: no reference kept across
                    if (alone || top.chain == LOWER) {
                        // s_k on the lower chain: below the diagonal a new piece [s_k, w]
                        pieces_[q].push_back({w, UPPER});
                        push(p, w, LOWER);
                        regions_[r] = {q, -1};
                        return new_region(p);
                    }
                    // s_k on the upper chain: above the diagonal a new piece [s_k, w]
                    pieces_[q].push_back({w, LOWER});
                    push(p, w, UPPER);
                    return new_region(q);
                }
            }
        }
        // A pending merge at v (the top of both pieces): the diagonal v-w is drawn now.
        Index lo = g.lower, hi = g.upper;
        switch (where) {
            case ON_LOWER:
                close(lo, w);
                push(hi, w, LOWER);
                regions_[r] = {hi, -1};
                return -1;
            case ON_UPPER:
                close(hi, w);
                push(lo, w, UPPER);
                regions_[r] = {lo, -1};
                return -1;
            case ON_BOTH:
                close(lo, w);
                close(hi, w);
                free_region(r);
                return -1;
            case INSIDE:
                push(lo, w, UPPER);
                push(hi, w, LOWER);
                regions_[r] = {lo, -1};
                return new_region(hi);
        }
        fail(INTERNAL, {pts_.id(w)}, "monotone: unknown case");
    }

   private:
    struct Region {
        Index lower, upper;  // pieces; upper != -1 while a merge is pending
    };

    // The triangle a, b, c that must turn as `expected` (+1 counter-clockwise, -1 clockwise),
    // emitted counter-clockwise.
    void emit(Index a, Index b, Index c, int expected) {
        int s = pts_.orient(a, b, c);
        if (s != expected) fail(INTERNAL, {pts_.id(a), pts_.id(b), pts_.id(c)}, "monotone: a triangle of the stack method is not strictly oriented");
        if (s > 0)
            out_.push_back({a, b, c});
        else
            out_.push_back({a, c, b});
    }

    // Fan from w over the whole stack (w on the other chain than s_1 .. s_k, or the last vertex).
    void fan(std::vector<Entry>& st, Index w) {
        int expected = st.back().chain == LOWER ? 1 : -1;
        for (size_t i = 0; i + 1 < st.size(); ++i) emit(st[i].v, st[i + 1].v, w, expected);
    }

    // The linear method's step for vertex w on chain c of piece p.
    void push(Index p, Index w, Chain c) {
        std::vector<Entry>& st = pieces_[p];
        assert(!st.empty());
        if (st.size() == 1) {
            st.push_back({w, c});
            return;
        }
        Entry top = st.back();
        if (top.chain != c) {  // w sees the whole funnel: fan, then the funnel is [top, w]
            fan(st, w);
            st.clear();
            st.push_back(top);
            st.push_back({w, c});
            return;
        }
        // same chain: cut off triangles while the turn t -> last -> w is strictly convex
        int convex = c == LOWER ? 1 : -1;
        Entry last = st.back();
        st.pop_back();
        while (!st.empty()) {
            Entry t = st.back();
            if (pts_.orient(t.v, last.v, w) != convex) break;
            emit(t.v, last.v, w, convex);
            last = t;
            st.pop_back();
        }
        st.push_back(last);
        st.push_back({w, c});
    }

    // w is the last vertex of piece p: fan over the stack, the piece is done.
    void close(Index p, Index w) {
        std::vector<Entry>& st = pieces_[p];
        if (st.size() < 2) fail(INTERNAL, {pts_.id(w)}, "monotone: a piece closes with fewer than three vertices");
        fan(st, w);
        st.clear();
        free_pieces_.push_back(p);
    }

    const P& pts_;
    std::vector<Triangle>& out_;
    std::vector<std::vector<Entry>> pieces_;
    std::vector<Index> free_pieces_;
    std::vector<Region> regions_;
    std::vector<Index> free_regions_;
};

}  // namespace monotone_detail

// Triangles (point ids, counter-clockwise) of the region bounded by the loops; the same input as
// triangulate_loops (loops.hpp), loop k = loop_points[loop_offsets[k] .. loop_offsets[k + 1]).
template <class P>
std::vector<Triangle> triangulate_monotone(const P& pts, const std::vector<Index>& loop_points,
                                           const std::vector<std::int64_t>& loop_offsets) {
    using namespace monotone_detail;
    const std::int64_t count = static_cast<std::int64_t>(loop_points.size());
    if (count > std::numeric_limits<Index>::max() / 2) fail(TOO_LARGE, {count}, "too many loop points");
    const Index m = static_cast<Index>(count);
    const Index n = pts.size();

    // Edges: edge k runs from loop_points[k] to the next point of its loop.
    std::vector<Index> lo(static_cast<size_t>(m)), hi(static_cast<size_t>(m));
    std::vector<std::uint8_t> rightward(static_cast<size_t>(m));
    if (loop_offsets.empty() || loop_offsets.front() != 0 || loop_offsets.back() != count)
        fail(INTERNAL, {}, "monotone: loop offsets do not cover the loop points");
    for (size_t k = 0; k + 1 < loop_offsets.size(); ++k) {
        std::int64_t a = loop_offsets[k], b = loop_offsets[k + 1];
        if (b < a) fail(INTERNAL, {static_cast<std::int64_t>(k)}, "monotone: loop offsets decrease");
        if (b == a) continue;
        if (b - a < 3) fail(INTERNAL, {static_cast<std::int64_t>(k)}, "monotone: a loop of fewer than three points");
        for (std::int64_t e = a; e < b; ++e) {
            Index u = loop_points[static_cast<size_t>(e)];
            Index v = loop_points[static_cast<size_t>(e + 1 < b ? e + 1 : a)];
            if (u < 0 || u >= n || v < 0 || v >= n) fail(INTERNAL, {e}, "monotone: point id out of range");
            int c = pts.compare_xy(u, v);
            if (c == 0) fail(INTERNAL, {e, u, v}, "monotone: an edge of zero length");
            rightward[static_cast<size_t>(e)] = c < 0;
            lo[static_cast<size_t>(e)] = c < 0 ? u : v;
            hi[static_cast<size_t>(e)] = c < 0 ? v : u;
        }
    }

    // Events: the distinct points, in sweep order; edges bucketed by their left end.
    std::vector<Index> rank(static_cast<size_t>(n), -1);
    std::vector<Index> events;
    for (Index v : loop_points) {
        if (rank[static_cast<size_t>(v)] == -1) {
            rank[static_cast<size_t>(v)] = 0;
            events.push_back(v);
        }
    }
    std::sort(events.begin(), events.end(), [&](Index a, Index b) {
        int c = pts.compare_xy(a, b);
        return c != 0 ? c < 0 : a < b;
    });
    for (size_t k = 0; k < events.size(); ++k) {
        if (k > 0 && pts.compare_xy(events[k - 1], events[k]) == 0)
            fail(INTERNAL, {events[k - 1], events[k]}, "monotone: two point ids at one point");
        rank[static_cast<size_t>(events[k])] = static_cast<Index>(k);
    }
    const size_t ne = events.size();
    std::vector<Index> start(ne + 1, 0), ending(ne, 0), some_ending(ne, -1);
    for (Index e = 0; e < m; ++e) {
        ++start[static_cast<size_t>(rank[static_cast<size_t>(lo[e])]) + 1];
        const size_t r = static_cast<size_t>(rank[static_cast<size_t>(hi[e])]);
        ++ending[r];
        some_ending[r] = e;
    }
    for (size_t k = 0; k < ne; ++k) start[k + 1] += start[k];
    {
        // edges renumbered by their left end's event: the edges starting at event k are
        // start[k] .. start[k + 1], and ends are event numbers
        std::vector<Index> fill(start.begin(), start.end() - 1);
        std::vector<Index> new_lo(static_cast<size_t>(m)), new_hi(static_cast<size_t>(m));
        std::vector<std::uint8_t> new_rightward(static_cast<size_t>(m));
        for (Index e = 0; e < m; ++e) {
            const Index j = fill[static_cast<size_t>(rank[static_cast<size_t>(lo[e])])]++;
            new_lo[j] = rank[static_cast<size_t>(lo[e])];
            new_hi[j] = rank[static_cast<size_t>(hi[e])];
            new_rightward[j] = rightward[e];
        }
        lo.swap(new_lo);
        hi.swap(new_hi);
        rightward.swap(new_rightward);
        for (Index j = 0; j < m; ++j) some_ending[static_cast<size_t>(hi[j])] = j;
    }

    std::vector<Triangle> out;
    out.reserve(static_cast<size_t>(m) + 2 * loop_offsets.size());
    using Q = SweepOrder<P>;
    const Q q(pts, events);
    Sweep<Q> sweep(q, out);
    using Cmp = EndsBelow<Q>;
    Cmp below_cmp{&q, &lo, &hi};
    using Status = std::set<Index, Cmp>;
    Status status(below_cmp);
    // Where each alive edge sits in the status: a point with edges ending at it finds its place
    // from one of them, without a search (the edges ending at it are contiguous there).
    std::vector<typename Status::iterator> where(static_cast<size_t>(m), status.end());
    std::vector<std::uint8_t> alive(static_cast<size_t>(m), 0);
    std::vector<Index> region_above(static_cast<size_t>(m), -1);  // region above an edge
    std::vector<Index> left, right;

    auto region_of = [&](Index e) {
        Index r = region_above[static_cast<size_t>(e)];
        if (r < 0) fail(INTERNAL, {q.id(lo[e]), q.id(hi[e])}, "monotone: an inside interval without a region");
        return r;
    };

    for (size_t k = 0; k < ne; ++k) {
        const Index w = static_cast<Index>(k);  // the event's point, numbered in sweep order
        const std::int64_t point = events[k];   // its id, for failures
        auto it = status.end();
        if (ending[k] > 0) {
            const Index e = some_ending[k];
            if (!alive[static_cast<size_t>(e)])
                fail(INTERNAL, {point}, "monotone: an edge ends before it starts");
            it = where[static_cast<size_t>(e)];
            while (it != status.begin() && hi[*std::prev(it)] == w) --it;
        } else {
            it = status.lower_bound(typename Cmp::At{w});
        }
        const Index below = it == status.begin() ? -1 : *std::prev(it);
        left.clear();
        auto jt = it;
        while (jt != status.end() && hi[*jt] == w) left.push_back(*jt++);
        if (static_cast<Index>(left.size()) != ending[k])
            fail(INTERNAL, {point}, "monotone: the edges ending at a point are not contiguous in the status");
        right.clear();
        for (Index e = start[k]; e < start[k + 1]; ++e) right.push_back(e);
        std::sort(right.begin(), right.end(), below_cmp);
        const size_t nl = left.size(), nr = right.size();
        if (nl + nr == 0) fail(INTERNAL, {point}, "monotone: a point without edges");

        // The interval below w is inside when the edge below is directed left to right.
        const bool below_inside = below != -1 && rightward[below];
        // Edges at w alternate: the first left (or right) edge bounds the interval below w.
        for (size_t j = 0; j < nl; ++j)
            if (static_cast<bool>(rightward[left[j]]) != (below_inside == (j % 2 == 1)))
                fail(INTERNAL, {point}, "monotone: edges ending at a point do not alternate");
        for (size_t j = 0; j < nr; ++j)
            if (static_cast<bool>(rightward[right[j]]) != (below_inside == (j % 2 == 1)))
                fail(INTERNAL, {point}, "monotone: edges starting at a point do not alternate");
        const bool above_inside = nl > 0 ? static_cast<bool>(rightward[left[nl - 1]]) : below_inside;
        if (nr > 0 && static_cast<bool>(rightward[right[nr - 1]]) != above_inside)
            fail(INTERNAL, {point}, "monotone: the sectors of a point are inconsistent");

        const Index rb = below_inside ? region_of(below) : -1;
        Index rt = -1;
        if (nl > 0) {
            if (below_inside) sweep.add(rb, w, ON_UPPER);
            for (size_t j = 0; j + 1 < nl; ++j)  // the sectors between two left edges: end vertices
                if (rightward[left[j]]) sweep.add(region_of(left[j]), w, ON_BOTH);
            if (above_inside) {
                rt = region_of(left[nl - 1]);
                sweep.add(rt, w, ON_LOWER);
            }
            for (Index e : left) {
                region_above[static_cast<size_t>(e)] = -1;
                alive[static_cast<size_t>(e)] = 0;
            }
            status.erase(it, jt);
        }
        for (Index e : right) {  // sorted, all just below jt: each insertion is O(1) with the hint
            where[static_cast<size_t>(e)] = status.insert(jt, e);
            alive[static_cast<size_t>(e)] = 1;
        }

        if (nl > 0 && nr == 0) {
            if (above_inside != below_inside)
                fail(INTERNAL, {point}, "monotone: a point's sectors do not close around it");
            if (below_inside) sweep.merge(rb, rt);  // merge vertex
        } else if (nl > 0) {
            if (above_inside) region_above[static_cast<size_t>(right[nr - 1])] = rt;  // regular
        } else if (below_inside) {  // split vertex
            region_above[static_cast<size_t>(right[nr - 1])] = sweep.add(rb, w, INSIDE);
        }
        for (size_t j = 0; j + 1 < nr; ++j)  // the sectors between two right edges: start vertices
            if (rightward[right[j]])
                region_above[static_cast<size_t>(right[j])] = sweep.new_region(sweep.new_piece(w));
    }
    if (!status.empty()) fail(INTERNAL, {}, "monotone: edges left in the status after the sweep");
    for (Triangle& t : out) t = {q.id(t.a), q.id(t.b), q.id(t.c)};
    return out;
}

}  // namespace eec

#endif
