// Lawson flips to the constrained Delaunay triangulation (CDT), with canonical tie-breaking.
//
// What it computes. The constraints are the region's boundary edges: the triangle edges used by
// one triangle. Every other edge is interior and may be flipped. An interior edge ab, shared by
// the counter-clockwise triangles abc and bad, is flipped to cd when d lies inside the circle
// through a, b, c (exact incircle) and both new triangles adc and dbc are counter-clockwise with
// positive area (exact orient2d; a non-convex or degenerate quadrilateral is never flipped). It
// stops when no interior edge is flippable; the triangles are then the CDT of the vertices and
// boundary edges, with no new vertices and the same triangle count.
//
// Ties: a canonical rule. Where four or more vertices are cocircular the CDT is not unique. Ties
// are broken by symbolic perturbation: vertex p is lifted to (x, y, x^2 + y^2 + eps^rank(p)),
// eps a positive infinitesimal, rank(p) = 1, 2, ... the position of p in the lexicographic order
// of the vertices' coordinates in a canonical frame F. When incircle of a flip candidate (two
// positive triangles abc, bad) is exactly zero, the four points are cocircular and no three are
// collinear, so the perturbed determinant has the sign of the cofactor of the lexicographically
// smallest of them (TieBreaker::break_tie): that point is lifted highest, and the diagonal
// avoiding it wins. (Two vertices with equal coordinates make a degenerate quadrilateral, which
// is not flipped.)
//
// The canonical frame F is the one of the eight exact maps (x, y) -> (+-x, +-y) or (+-y, +-x)
// that makes the sorted list of used vertex coordinates lexicographically smallest (then the
// sorted list of boundary edges, as coordinate pairs). It is computed only when a tie first
// occurs; neither list changes under flips, so when does not matter.
//
// Guarantee. The perturbed lifted points are in general position, so the perturbed CDT is unique
// and depends only on the set of used vertex coordinates and the set of boundary edges, i.e. on
// the region, never on a ring's start vertex, direction, or the order of the holes. For a
// transform g among the eight (or a scaling by a power of two), refine(g(X)) mapped back by g^-1
// is refine(X) whenever X has no symmetry (no non-identity map of the eight sends its vertices
// and boundary edges onto themselves): the frame of g(X) is F composed with g^-1, so the ranks
// are the same. When X is symmetric under some maps S, refine(g(X)) mapped back is s(refine(X))
// for some s in S. Nothing better exists: a square centred on the origin has two Delaunay
// triangulations, exchanged by the 90-degree rotation that maps the square onto itself.
//
// Why it terminates. Each flip replaces two triangles whose perturbed lifts form a reflex edge by
// two below them, so the piecewise-linear lifted surface goes strictly down over the
// quadrilateral and stays put elsewhere; no triangulation can come back, and there are finitely
// many. (The argument needs abc and bad counter-clockwise, so that they tile the convex
// quadrilateral: the input check below makes sure of it, and every flip keeps it.) The
// predicates being exact and the perturbation a strict order, "strictly" is decided exactly:
// there is no tolerance that could let two flips undo each other.
//
// Data layout. ApexMap maps a directed edge (u, v) to the third corner w of the counter-clockwise
// triangle (u, v, w); the twin (v, u) gives the triangle on the other side. A flip rewrites six
// entries and deletes two, so the map always holds 3m entries and is sized once. A stack of
// undirected edges (vertex pairs) holds the edges to check; an edge flipped away since it was
// pushed is found missing in the map and skipped. The order of the stack is the one of the
// Python implementation this replaces, so results are identical to it.
#ifndef EARCLIP_REFINE_HPP
#define EARCLIP_REFINE_HPP

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <vector>

#include "points.hpp"

namespace eec {

namespace refine_detail {

// Directed edge (u, v) -> apex w: open addressing with linear probing and backward-shift
// deletion (no tombstones, so the probe lengths do not grow with the number of flips). A slot
// holds the whole entry (u, v, w), so a lookup touches one cache line.
class ApexMap {
   public:
    static constexpr Index absent = -1;

    explicit ApexMap(std::size_t entries) {
        std::size_t cap = 16;
        int bits = 4;
        while (cap < entries + entries / 2 + 2) {  // load factor at most 2/3
            cap <<= 1;
            ++bits;
        }
        shift_ = 64 - bits;
        mask_ = cap - 1;
        slots_.assign(cap, Slot{absent, absent, absent});
    }

    Index get(Index u, Index v) const {
        for (std::size_t i = home(u, v);; i = (i + 1) & mask_) {
            const Slot& s = slots_[i];
            if (s.u == u && s.v == v) return s.w;
            if (s.u == absent) return absent;
        }
    }

    // Insert (u, v) -> w; false (and no change) when (u, v) is there already.
    bool insert(Index u, Index v, Index w) {
        std::size_t i = home(u, v);
        for (; slots_[i].u != absent; i = (i + 1) & mask_)
            if (slots_[i].u == u && slots_[i].v == v) return false;
        slots_[i] = Slot{u, v, w};
        ++size_;
        assert(3 * size_ <= 2 * slots_.size());
        return true;
    }

    // Insert or overwrite (u, v) -> w.
    void set(Index u, Index v, Index w) {
        std::size_t i = home(u, v);
        for (; slots_[i].u != absent; i = (i + 1) & mask_) {
            if (slots_[i].u == u && slots_[i].v == v) {
                slots_[i].w = w;
                return;
            }
        }
        slots_[i] = Slot{u, v, w};
        ++size_;
        assert(3 * size_ <= 2 * slots_.size());
    }

    // Remove (u, v), which must be present; later entries of its probe run shift back.
    void erase(Index u, Index v) {
        std::size_t i = home(u, v);
        while (!(slots_[i].u == u && slots_[i].v == v)) {
            assert(slots_[i].u != absent);
            i = (i + 1) & mask_;
        }
        for (std::size_t j = (i + 1) & mask_; slots_[j].u != absent; j = (j + 1) & mask_) {
            const std::size_t h = home(slots_[j].u, slots_[j].v);
            // entry j may fill the hole i unless its home lies cyclically in (i, j]
            const bool stays = (i < j) ? (i < h && h <= j) : (i < h || h <= j);
            if (stays) continue;
            slots_[i] = slots_[j];
            i = j;
        }
        slots_[i] = Slot{absent, absent, absent};
        --size_;
    }

    std::size_t size() const { return size_; }

    // f(u, v, w) for every entry, in slot order.
    template <class F>
    void for_each(F f) const {
        for (const Slot& s : slots_)
            if (s.u != absent) f(s.u, s.v, s.w);
    }

   private:
    struct Slot {
        Index u, v, w;  // u == absent: an empty slot (ids are never negative)
    };
    std::size_t home(Index u, Index v) const {  // Fibonacci hashing: the high bits of k * 2^64/phi
        const std::uint64_t k = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(u)) << 32) |
                                static_cast<std::uint32_t>(v);
        return static_cast<std::size_t>((k * 0x9E3779B97F4A7C15ull) >> shift_);
    }
    std::vector<Slot> slots_;
    std::size_t mask_ = 0;
    std::size_t size_ = 0;
    int shift_ = 0;
};

// One of the eight exact maps: (x, y) -> (sx * x, sy * y), then swapped when swap is set.
struct Frame {
    bool swap;
    int sx, sy;
};

// The order of the Python FRAMES tuple: ties between frames go to the first.
constexpr Frame frames[8] = {{false, 1, 1},  {false, 1, -1}, {false, -1, 1}, {false, -1, -1},
                             {true, 1, 1},   {true, 1, -1},  {true, -1, 1},  {true, -1, -1}};

// Lexicographic comparison of p's coordinates in frame f with q's in frame g (exact).
template <class P>
int compare_keys(const P& pts, Index p, const Frame& f, Index q, const Frame& g) {
    for (int k = 0; k < 2; ++k) {
        const int axis_p = f.swap ? 1 - k : k, axis_q = g.swap ? 1 - k : k;
        const int c = pts.compare_coords(p, axis_p, axis_p ? f.sy : f.sx, q, axis_q,
                                         axis_q ? g.sy : g.sx);
        if (c) return c;
    }
    return 0;
}

// A boundary edge with its ends ordered by their keys in one frame.
struct KeyedEdge {
    Index lo, hi;
};

// The frame among the eight making the sorted used vertices, then the sorted boundary edges
// (each as the sorted pair of its ends), lexicographically smallest; the first such in `frames`.
template <class P>
int find_canonical_frame(const P& pts, const ApexMap& apex) {
    std::vector<char> is_used(static_cast<std::size_t>(pts.size()), 0);
    apex.for_each([&](Index u, Index, Index) { is_used[static_cast<std::size_t>(u)] = 1; });
    std::vector<Index> used;
    for (Index i = 0; i < pts.size(); ++i)
        if (is_used[static_cast<std::size_t>(i)]) used.push_back(i);

    // Sorted lists compare by their smallest elements first: only the frames whose smallest
    // key is the least of the eight are sorted in full (all eight for a symmetric vertex set).
    std::vector<int> tied;
    std::vector<Index> least(8, 0);
    for (int f = 0; f < 8 && !used.empty(); ++f) {
        Index lo = used[0];
        for (Index i : used)
            if (compare_keys(pts, i, frames[f], lo, frames[f]) < 0) lo = i;
        least[f] = lo;
        const int c = tied.empty() ? -1 : compare_keys(pts, lo, frames[f], least[tied[0]], frames[tied[0]]);
        if (c < 0) tied.assign(1, f);
        else if (c == 0) tied.push_back(f);
    }
    if (tied.size() <= 1) return tied.empty() ? 0 : tied[0];

    auto sorted_in = [&](int f) {
        std::vector<Index> ids = used;
        std::sort(ids.begin(), ids.end(), [&](Index p, Index q) {
            return compare_keys(pts, p, frames[f], q, frames[f]) < 0;
        });
        return ids;
    };
    std::vector<int> candidates;
    candidates.swap(tied);
    tied.push_back(candidates[0]);
    std::vector<Index> best = sorted_in(candidates[0]);
    for (std::size_t t = 1; t < candidates.size(); ++t) {
        const int f = candidates[t];
        std::vector<Index> ids = sorted_in(f);
        int c = 0;
        for (std::size_t i = 0; i < ids.size() && !c; ++i)
            c = compare_keys(pts, ids[i], frames[f], best[i], frames[tied[0]]);
        if (c < 0) {
            tied.assign(1, f);
            best.swap(ids);
        } else if (c == 0) {
            tied.push_back(f);
        }
    }
    if (tied.size() == 1) return tied[0];

    // A symmetric vertex set: the boundary edges decide.
    std::vector<KeyedEdge> edges;
    apex.for_each([&](Index u, Index v, Index) {
        if (apex.get(v, u) == ApexMap::absent) edges.push_back({u, v});
    });
    auto sorted_edges = [&](int f) {
        const Frame& fr = frames[f];
        std::vector<KeyedEdge> out = edges;
        for (KeyedEdge& e : out)
            if (compare_keys(pts, e.hi, fr, e.lo, fr) < 0) std::swap(e.lo, e.hi);
        std::sort(out.begin(), out.end(), [&](const KeyedEdge& e, const KeyedEdge& h) {
            int c = compare_keys(pts, e.lo, fr, h.lo, fr);
            return (c ? c : compare_keys(pts, e.hi, fr, h.hi, fr)) < 0;
        });
        return out;
    };
    int winner = tied[0];
    std::vector<KeyedEdge> best_edges = sorted_edges(winner);
    for (std::size_t t = 1; t < tied.size(); ++t) {
        const int f = tied[t];
        std::vector<KeyedEdge> es = sorted_edges(f);
        int c = 0;
        for (std::size_t i = 0; i < es.size() && !c; ++i) {
            c = compare_keys(pts, es[i].lo, frames[f], best_edges[i].lo, frames[winner]);
            if (!c) c = compare_keys(pts, es[i].hi, frames[f], best_edges[i].hi, frames[winner]);
        }
        if (c < 0) {  // strictly smaller only: min() keeps the first of equals
            winner = f;
            best_edges.swap(es);
        }
    }
    return winner;
}

// The symbolic-perturbation sign of a zero incircle; finds the canonical frame on first use.
// One is made per call of refine, so no state outlives the call.
template <class P>
class TieBreaker {
   public:
    TieBreaker(const P& pts, const ApexMap& apex) : pts_(pts), apex_(apex) {}

    // Sign of incircle(a, b, c, d) with every lift raised by eps^rank; the plain sign was zero.
    // incircle is alternating in its four arguments, and raising the lift of its last argument
    // by a positive amount makes it negative when a, b, c are counter-clockwise; so with the
    // i-th point dominant the sign is that of an orient2d of the other three, in the order that
    // brings point i last. A repeated point (an orient2d of zero) is left as a tie.
    int break_tie(Index a, Index b, Index c, Index d) {
        if (frame_ < 0) frame_ = find_canonical_frame(pts_, apex_);
        const Frame& f = frames[frame_];
        const Index q[4] = {a, b, c, d};
        int first = 0;
        for (int i = 1; i < 4; ++i)
            if (compare_keys(pts_, q[i], f, q[first], f) < 0) first = i;
        switch (first) {
            case 3: return -pts_.orient(a, b, c);
            case 0: return pts_.orient(d, b, c);
            case 1: return pts_.orient(a, d, c);
            default: return pts_.orient(a, b, d);
        }
    }

    int frame() const { return frame_; }

   private:
    const P& pts_;
    const ApexMap& apex_;
    int frame_ = -1;  // index into frames; -1: find_canonical_frame on the first tie
};

// True when edge ab of triangles abc and bad should become cd: d in circle abc, quad convex.
template <class P>
bool is_flippable(const P& pts, TieBreaker<P>& ties, Index a, Index b, Index c, Index d) {
    int sign = pts.incircle(a, b, c, d);
    if (sign == 0) sign = ties.break_tie(a, b, c, d);
    return sign > 0 && pts.orient(a, d, c) > 0 && pts.orient(d, b, c) > 0;
}

// Every triangle counter-clockwise with positive area, every directed edge used once: what the
// termination argument needs. Fails with NOT_A_TRIANGULATION naming the first bad triangle.
template <class P>
void build_apex_map(const P& pts, const std::vector<Triangle>& tris, ApexMap& apex) {
    for (std::size_t t = 0; t < tris.size(); ++t) {
        const Triangle& r = tris[t];
        const std::int64_t where = static_cast<std::int64_t>(t);
        if (pts.orient(r.a, r.b, r.c) <= 0)
            fail(NOT_A_TRIANGULATION, {where}, "is not counter-clockwise with positive area");
        if (!apex.insert(r.a, r.b, r.c) || !apex.insert(r.b, r.c, r.a) ||
            !apex.insert(r.c, r.a, r.b))
            fail(NOT_A_TRIANGULATION, {where},
                 "shares a directed edge with an earlier triangle (overlapping triangles)");
    }
}

// Pop edges and flip every one that is not locally Delaunay, pushing the four edges around it.
template <class P>
void flip_to_delaunay(const P& pts, ApexMap& apex, std::vector<Index>& stack) {
    TieBreaker<P> ties(pts, apex);
    while (!stack.empty()) {
        const Index b = stack.back();
        stack.pop_back();
        const Index a = stack.back();
        stack.pop_back();
        const Index c = apex.get(a, b);
        const Index d = apex.get(b, a);
        if (c == ApexMap::absent || d == ApexMap::absent)
            continue;  // a boundary edge, or an edge flipped away since it was pushed
        if (!is_flippable(pts, ties, a, b, c, d)) continue;
        apex.erase(a, b);
        apex.erase(b, a);
        apex.set(a, d, c);
        apex.set(d, c, a);
        apex.set(c, a, d);
        apex.set(d, b, c);
        apex.set(b, c, d);
        apex.set(c, d, b);
        const Index around[8] = {a, d, d, b, b, c, c, a};
        stack.insert(stack.end(), around, around + 8);
    }
}

}  // namespace refine_detail

// Flip the interior edges (used by two triangles) of `tris` in place until every one is locally
// Delaunay, ties broken canonically (above). On return each triangle starts at its smallest
// corner and the rows are sorted. Fails with NOT_A_TRIANGULATION when a triangle is not
// counter-clockwise or two triangles share a directed edge.
template <class P>
void refine(const P& pts, std::vector<Triangle>& tris) {
    using namespace refine_detail;
    ApexMap apex(3 * tris.size());
    build_apex_map(pts, tris, apex);

    // The interior edges, each once, in triangle order: the order of the Python implementation.
    std::vector<Index> stack;
    stack.reserve(6 * tris.size() + 64);  // 3m/2 edges at first; flips push 4 and pop 1
    for (const Triangle& r : tris) {
        const Index ring[4] = {r.a, r.b, r.c, r.a};
        for (int k = 0; k < 3; ++k) {
            const Index u = ring[k], v = ring[k + 1];
            if (u < v && apex.get(v, u) != ApexMap::absent) {
                stack.push_back(u);
                stack.push_back(v);
            }
        }
    }
    flip_to_delaunay(pts, apex, stack);

    assert(apex.size() == 3 * tris.size());
    std::size_t m = 0;
    apex.for_each([&](Index u, Index v, Index w) {
        if (u < v && u < w) {
            assert(m < tris.size());
            if (m < tris.size()) tris[m] = {u, v, w};
            ++m;
        }
    });
    if (m != tris.size()) fail(INTERNAL, {static_cast<std::int64_t>(m)}, "refine lost triangles");
    std::sort(tris.begin(), tris.end(), [](const Triangle& s, const Triangle& t) {
        if (s.a != t.a) return s.a < t.a;
        if (s.b != t.b) return s.b < t.b;
        return s.c < t.c;
    });
}

}  // namespace eec

#endif
