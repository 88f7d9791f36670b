// The boundary pre-pass under the strict rule: from input rings to the oriented boundary loops of
// the region {w = 1}, or the first reason why w leaves {0, 1}.
//
// Stages (build_boundary below, in call order):
//   1. dedupe        every vertex gets the point id of the smallest input vertex at its point;
//   2. orient        rings cleaned of repeated points, outer rings turned counter-clockwise and
//                    holes clockwise by the exact sign of their area (zero area: as given);
//   3. split sweep   one exact sweep (events: points in lexicographic order) cuts every edge at
//                    the input points in its open interior and stops at the first proper
//                    crossing of two pieces (status CROSSING: the caller's exact arrangement
//                    decides those inputs, which need rational crossing points);
//   4. cancel        pieces running both ways cancel; a net multiplicity of 2 or more is OVERLAP;
//   5. alternation   at every vertex, outgoing and incoming edges alternate around it;
//   6. base winding  the face just left of each connected component's lowest vertex has w = 0
//                    or 1 as the component's edges there require (the split sweep recorded
//                    the piece directly below every event; only when that piece cancelled in
//                    stage 4 does a second sweep over the net edges find the edge below);
//   7. trace         loops: from each edge u -> v go on along the first edge clockwise at v.
// Why the checks suffice (w in {0, 1} everywhere exactly when they pass) is written in
// triangulator/boundary.py's docstring; this file implements the same checks.
//
// The sweep: the sweep line is vertical, turned by an infinitesimal angle so that events in
// lexicographic (x, y) order need no special case for vertical edges. Two pieces alive at once
// are ordered by the later of their lower endpoints, which lies below, on or above the other piece
// (one orient2d), directions deciding between pieces that meet there, edge ids between collinear
// ones. With no proper crossing this order is consistent, the pieces through an event point are
// contiguous in it, and (Shamos and Hoey) the first proper crossing is between two pieces that
// became neighbours at an earlier event, which is where each new neighbour pair is tested.
#ifndef EARCLIP_BOUNDARY_HPP
#define EARCLIP_BOUNDARY_HPP

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <numeric>
#include <set>
#include <vector>

#include "points.hpp"
#include "primitives.hpp"

namespace eec {

struct RingInput {
    const std::int64_t* ring_starts;  // ring k is vertices [ring_starts[k], ring_starts[k + 1])
    Index ring_count;
    const std::uint8_t* is_outer;     // per ring
    const std::int8_t* area_signs;    // per ring, or nullptr: computed here (FloatPoints only)
};

struct BoundaryLoops {
    std::vector<Index> points;          // point ids (smallest input vertex index at the point)
    std::vector<std::int64_t> offsets;  // loop k is points[offsets[k] .. offsets[k + 1])
};

// Sign of the exact signed area of a ring of float points: a float filter with a proven bound,
// then an exact expansion sum. Coordinates in the safe domain, so no product underflows (each is
// 0 or at least 2^-504) or overflows.
inline int ring_area_sign(const FloatPoints& pts, const std::vector<Index>& ring) {
    size_t n = ring.size();
    if (n < 3) return 0;
    double area = 0.0, magnitude = 0.0;
    for (size_t i = 0; i < n; ++i) {
        Index a = ring[i], b = ring[i + 1 < n ? i + 1 : 0];
        double left = pts.x(a) * pts.y(b), right = pts.x(b) * pts.y(a);
        area += left - right;
        magnitude += std::fabs(left) + std::fabs(right);
    }
    // Each product and difference rounds with relative error eps, the running sums add at most
    // (2n) eps of the magnitude: (2n + 4) eps (1 + 1e-3) bounds it all for n < 2^40.
    double bound = (2.0 * static_cast<double>(n) + 4.0) * shewchuk::epsilon * magnitude * 1.001;
    if (area > bound) return 1;
    if (area < -bound) return -1;
    std::vector<double> sum(1, 0.0), next, term(4);
    for (size_t i = 0; i < n; ++i) {
        Index a = ring[i], b = ring[i + 1 < n ? i + 1 : 0];
        double p1, p0, q1, q0;
        shewchuk::Two_Product(pts.x(a), pts.y(b), p1, p0);
        shewchuk::Two_Product(-pts.x(b), pts.y(a), q1, q0);
        double e[2] = {p0, p1}, f[2] = {q0, q1};
        int tlen = shewchuk::Fast_Expansion_Sum_Zeroelim(2, e, 2, f, term.data());
        next.resize(sum.size() + static_cast<size_t>(tlen));
        int len = shewchuk::Fast_Expansion_Sum_Zeroelim(static_cast<int>(sum.size()), sum.data(),
                                                        tlen, term.data(), next.data());
        next.resize(static_cast<size_t>(len));
        sum.swap(next);
    }
    return shewchuk::sign_of(static_cast<int>(sum.size()), sum.data());
}

// Directed segments between point ids, with their lexicographically lower and upper ends.
struct Segments {
    std::vector<Index> lo, hi;      // lo < hi in (x, y) order
    std::vector<std::uint8_t> up;   // 1 when the segment runs lo -> hi
    std::vector<std::int64_t> origin;  // input vertex index where the input edge starts
};

// The segments of a sweep, each with the lower end of its part still ahead of the sweep line
// (it moves when the segment is cut at a point). For FloatPoints the coordinates of both ends
// are kept next to each other (one cache line a segment), so the sweep's comparisons read no
// point ids; the decisions are the same orient2d and coordinate comparisons as through P.
template <class P>
class AliveSegments {
   public:
    AliveSegments(const P& pts, const std::vector<Index>& lo, const std::vector<Index>& hi)
        : pts_(pts), lo_(lo), hi_(hi) {
        if constexpr (!P::exact_callbacks) {
            ends_.resize(lo.size());
            for (size_t e = 0; e < lo.size(); ++e)
                ends_[e] = Ends{pts.x(lo[e]), pts.y(lo[e]), pts.x(hi[e]), pts.y(hi[e])};
        }
    }
    Index lower(Index e) const { return lo_[e]; }
    Index upper(Index e) const { return hi_[e]; }
    void cut(Index e, Index p) {  // the part of e ahead of the sweep now starts at p
        lo_[e] = p;
        if constexpr (!P::exact_callbacks) ends_[e].lx = pts_.x(p), ends_[e].ly = pts_.y(p);
    }
    // compare_xy of the lower ends of e and f
    int compare_lower(Index e, Index f) const {
        if constexpr (P::exact_callbacks) {
            return pts_.compare_xy(lo_[e], lo_[f]);
        } else {
            const Ends &a = ends_[e], &b = ends_[f];
            if (a.lx != b.lx) return a.lx < b.lx ? -1 : 1;
            return (a.ly > b.ly) - (a.ly < b.ly);
        }
    }
    // orient2d(lower(f), upper(f), lower(e)) or, with upper_end, upper(e)
    int side(Index f, Index e, bool upper_end) const {
        if constexpr (P::exact_callbacks) {
            return pts_.orient(lo_[f], hi_[f], upper_end ? hi_[e] : lo_[e]);
        } else {
            const Ends &a = ends_[f], &b = ends_[e];
            return upper_end ? shewchuk::orient2d(a.lx, a.ly, a.hx, a.hy, b.hx, b.hy)
                             : shewchuk::orient2d(a.lx, a.ly, a.hx, a.hy, b.lx, b.ly);
        }
    }
    // orient2d(lower(e), upper(e), p)
    int side_of_point(Index e, Index p) const {
        if constexpr (P::exact_callbacks) {
            return pts_.orient(lo_[e], hi_[e], p);
        } else {
            const Ends& a = ends_[e];
            return shewchuk::orient2d(a.lx, a.ly, a.hx, a.hy, pts_.x(p), pts_.y(p));
        }
    }

   private:
    struct Ends {
        double lx, ly, hx, hy;
    };
    const P& pts_;
    std::vector<Index> lo_, hi_;
    std::vector<Ends> ends_;  // FloatPoints only
};

// Nodes of one size for a sweep's std::set, from blocks held for the whole call and reused when
// freed: no malloc per insertion. The first block holds capacity nodes (a sweep has at most one
// node per segment alive), later ones as many again.
class NodePool {
   public:
    explicit NodePool(size_t capacity) : capacity_(capacity < 16 ? 16 : capacity) {}
    NodePool(const NodePool&) = delete;
    NodePool& operator=(const NodePool&) = delete;
    void* get(size_t size) {
        if (free_) {
            void* p = free_;
            free_ = *static_cast<void**>(p);
            return p;
        }
        if (node_ == 0) {
            const size_t align = alignof(std::max_align_t);
            node_ = (std::max(size, sizeof(void*)) + align - 1) / align * align;
        }
        if (blocks_.empty() || used_ == capacity_) {
            blocks_.emplace_back(new unsigned char[capacity_ * node_]);
            used_ = 0;
        }
        return blocks_.back().get() + node_ * used_++;
    }
    void put(void* p) {
        *static_cast<void**>(p) = free_;
        free_ = p;
    }
    size_t node_size() const { return node_; }

   private:
    size_t capacity_, node_ = 0, used_ = 0;
    void* free_ = nullptr;
    std::vector<std::unique_ptr<unsigned char[]>> blocks_;
};

template <class T>
struct PoolAllocator {
    using value_type = T;
    NodePool* pool;
    explicit PoolAllocator(NodePool* p) : pool(p) {}
    template <class U>
    PoolAllocator(const PoolAllocator<U>& other) : pool(other.pool) {}
    T* allocate(size_t n) {  // a std::set allocates its nodes one at a time, all of one type
        if (n != 1 || (pool->node_size() != 0 && sizeof(T) > pool->node_size()))
            return static_cast<T*>(::operator new(n * sizeof(T)));
        return static_cast<T*>(pool->get(sizeof(T)));
    }
    void deallocate(T* p, size_t n) {
        if (n != 1 || sizeof(T) > pool->node_size()) ::operator delete(p);
        else pool->put(p);
    }
    template <class U>
    bool operator==(const PoolAllocator<U>& other) const { return pool == other.pool; }
    template <class U>
    bool operator!=(const PoolAllocator<U>& other) const { return pool != other.pool; }
};

// The sweep's order of alive segments (see the header comment): true when e passes below f.
// Over any view of the segments' ends with compare_lower(e, f) (compare_xy of their lower ends),
// side(f, e, upper_end) (orient2d of f's line and an end of e) and side_of_point(e, p).
template <class Ends>
bool passes_below(const Ends& segs, Index e, Index f) {
    if (e == f) return false;
    if (segs.compare_lower(e, f) >= 0) {
        int s = segs.side(f, e, false);
        if (s == 0) s = segs.side(f, e, true);
        if (s != 0) return s < 0;
    } else {
        int s = segs.side(e, f, false);
        if (s == 0) s = segs.side(e, f, true);
        if (s != 0) return s > 0;
    }
    return e < f;  // collinear: by id
}

// The order as a std::set comparator over a view of segment ends (as passes_below), with the
// transparent queries against a point.
template <class Ends>
struct BelowIn {
    using is_transparent = void;
    struct At {
        Index p;
    };
    const Ends* segs;
    bool operator()(Index e, Index f) const { return passes_below(*segs, e, f); }
    bool operator()(Index e, At q) const {  // segment e passes strictly below point q
        return segs->side_of_point(e, q.p) > 0;
    }
    bool operator()(At q, Index e) const {  // point q lies strictly below segment e
        return segs->side_of_point(e, q.p) < 0;
    }
};

// The order over segments given as point ids: cur_lo (the lower end of the part ahead of the
// sweep line) and hi (monotone.hpp's sweep uses it this way).
template <class P>
struct Below {
    using is_transparent = void;
    using At = typename BelowIn<Below>::At;
    const P* pts;
    const std::vector<Index>* cur_lo;
    const std::vector<Index>* hi;
    int compare_lower(Index e, Index f) const { return pts->compare_xy((*cur_lo)[e], (*cur_lo)[f]); }
    int side(Index f, Index e, bool upper_end) const {
        return pts->orient((*cur_lo)[f], (*hi)[f], upper_end ? (*hi)[e] : (*cur_lo)[e]);
    }
    int side_of_point(Index e, Index p) const { return pts->orient((*cur_lo)[e], (*hi)[e], p); }
    bool operator()(Index e, Index f) const { return passes_below(*this, e, f); }
    bool operator()(Index e, At q) const { return side_of_point(e, q.p) > 0; }
    bool operator()(At q, Index e) const { return side_of_point(e, q.p) < 0; }
};

// Points in lexicographic order (their event order); equal points are already one id.
template <class P>
std::vector<Index> event_order(const P& pts, const std::vector<Index>& ids) {
    std::vector<Index> order(ids);
    std::sort(order.begin(), order.end(),
              [&](Index a, Index b) { return pts.compare_xy(a, b) < 0; });
    return order;
}

// Stage 3: cut the segments at input points inside them; the pieces, in their input direction,
// each with the origin of its segment. Throws CROSSING at the first proper crossing.
// below_piece[k]: the piece directly below event k (the last one of the alive pieces that pass
// strictly below it, in the sweep's order), or -1 when there is none; stage 6 uses it.
template <class P>
void split_at_points(const P& pts, const Segments& segs, const std::vector<Index>& events,
                     std::vector<Index>& from, std::vector<Index>& to,
                     std::vector<std::int64_t>& origin, std::vector<Index>& below_piece) {
    const size_t m = segs.lo.size();
    AliveSegments<P> alive(pts, segs.lo, segs.hi);
    // segments by lower end, in event order
    std::vector<Index> rank(static_cast<size_t>(pts.size()), -1);
    for (size_t k = 0; k < events.size(); ++k) rank[events[k]] = static_cast<Index>(k);
    std::vector<Index> start_count(events.size() + 1, 0);
    for (size_t e = 0; e < m; ++e) ++start_count[rank[segs.lo[e]] + 1];
    std::partial_sum(start_count.begin(), start_count.end(), start_count.begin());
    std::vector<Index> starting(m);
    {
        std::vector<Index> fill(start_count.begin(), start_count.end() - 1);
        for (size_t e = 0; e < m; ++e) starting[fill[rank[segs.lo[e]]]++] = static_cast<Index>(e);
    }
    using Cmp = BelowIn<AliveSegments<P>>;
    using Status = std::set<Index, Cmp, PoolAllocator<Index>>;
    NodePool pool(m);
    Status status(Cmp{&alive}, PoolAllocator<Index>(&pool));
    std::vector<Index> bundle, fresh, sorted;
    // A segment ending at each event (-1: none), and each alive segment's node: at an event where
    // a segment ends, the segments through the event point are found from its node, without a
    // search (they are contiguous in the order, and it is one of them).
    std::vector<Index> ending(events.size(), -1);
    for (size_t e = 0; e < m; ++e) ending[rank[segs.hi[e]]] = static_cast<Index>(e);
    std::vector<typename Status::iterator> node_of(m);
    // The segment below an event is cut into its piece there later: events wait on it.
    below_piece.assign(events.size(), -1);
    std::vector<Index> wait_head(m, -1), wait_next(events.size(), -1);
    auto emit = [&](Index e, Index a, Index b) {
        for (Index q = wait_head[e]; q >= 0; q = wait_next[q])
            below_piece[q] = static_cast<Index>(from.size());
        wait_head[e] = -1;
        if (segs.up[e]) {
            from.push_back(a);
            to.push_back(b);
        } else {
            from.push_back(b);
            to.push_back(a);
        }
        origin.push_back(segs.origin[e]);
    };
    auto check = [&](Index e, Index f) {
        Index a = alive.lower(e), b = segs.hi[e], c = alive.lower(f), d = segs.hi[f];
        if (segments_cross(pts, a, b, c, d))
            fail(CROSSING, {a, b, c, d, segs.origin[e], segs.origin[f]},
                 "edges cross");
    };
    for (size_t k = 0; k < events.size(); ++k) {
        Index p = events[k];
        typename Status::iterator it;
        if (ending[k] >= 0) {  // the first segment through p, from one of them
            it = node_of[ending[k]];
            while (it != status.begin() && alive.side_of_point(*std::prev(it), p) == 0) --it;
        } else {
            it = status.lower_bound(typename Cmp::At{p});
        }
        bool has_below = it != status.begin();
        Index below = has_below ? *std::prev(it) : -1;
        if (has_below) {
            wait_next[k] = wait_head[below];
            wait_head[below] = static_cast<Index>(k);
        }
        bundle.clear();
        while (it != status.end() && alive.side_of_point(*it, p) == 0) {
            bundle.push_back(*it);
            it = status.erase(it);
        }
        bool has_above = it != status.end();
        Index above = has_above ? *it : -1;
        fresh.clear();
        for (Index e : bundle) {
            emit(e, alive.lower(e), p);
            if (segs.hi[e] != p) {  // p lies inside e: cut it there
                alive.cut(e, p);
                fresh.push_back(e);
            }
        }
        for (Index s = start_count[k]; s < start_count[k + 1]; ++s) fresh.push_back(starting[s]);
        if (fresh.empty()) {
            if (has_below && has_above) check(below, above);
            continue;
        }
        // The pieces starting at p go between below and above (the order is consistent up to
        // the first crossing, which lies ahead), sorted among themselves: each is inserted just
        // before above, with one comparison on each side to confirm the place. Pieces that
        // start at p cannot cross each other properly, so only the two outer new neighbour
        // pairs are tested, in the order in which one test per inserted piece would meet them.
        sorted.assign(fresh.begin(), fresh.end());
        std::sort(sorted.begin(), sorted.end(), status.key_comp());
        for (Index e : sorted) node_of[e] = status.insert(it, e);
        Index lowest = sorted.front(), highest = sorted.back();
        auto lowest_first = std::find(fresh.begin(), fresh.end(), lowest) <=
                            std::find(fresh.begin(), fresh.end(), highest);
        if (lowest_first && has_below) check(below, lowest);
        if (has_above) check(highest, above);
        if (!lowest_first && has_below) check(below, lowest);
    }
    if (!status.empty()) fail(INTERNAL, {}, "split sweep ended with alive segments");
}

struct Net {
    std::vector<Index> from, to;            // directed net edges, multiplicity 1
};

// Stage 4: net multiplicity of each undirected piece; pieces running both ways cancel.
// net_of_piece[k]: the net edge of piece k's undirected piece, or -1 when it cancelled.
inline Net cancel_pieces(Index point_count, const std::vector<Index>& from,
                         const std::vector<Index>& to, const std::vector<std::int64_t>& origin,
                         std::vector<Index>& net_of_piece) {
    const size_t m = from.size();
    auto key = [&](Index k) {
        Index a = from[k], b = to[k];
        return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
    };
    // Pieces by key: counted into buckets by the smaller end (point ids are below point_count),
    // each bucket (a few pieces: those at one vertex) sorted by the larger end, equal keys in
    // piece order.
    std::vector<Index> order(m), bucket(static_cast<size_t>(point_count) + 1, 0);
    for (size_t k = 0; k < m; ++k) ++bucket[key(static_cast<Index>(k)).first + 1];
    std::partial_sum(bucket.begin(), bucket.end(), bucket.begin());
    {
        std::vector<Index> fill(bucket.begin(), bucket.end() - 1);
        for (size_t k = 0; k < m; ++k) order[fill[key(static_cast<Index>(k)).first]++] = static_cast<Index>(k);
    }
    for (size_t v = 0; v + 1 < bucket.size(); ++v)
        if (bucket[v + 1] - bucket[v] > 1)
            std::stable_sort(order.begin() + bucket[v], order.begin() + bucket[v + 1],
                             [&](Index i, Index j) { return key(i).second < key(j).second; });
    Net net;
    net_of_piece.assign(m, -1);
    for (size_t s = 0; s < m;) {
        auto k = key(order[s]);
        int mult = 0;
        size_t t = s;
        for (; t < m && key(order[t]) == k; ++t) mult += from[order[t]] < to[order[t]] ? 1 : -1;
        if (mult >= 2 || mult <= -2) {
            std::vector<std::int64_t> where{k.first, k.second};
            for (size_t u = s; u < t; ++u) where.push_back(origin[order[u]]);
            fail(OVERLAP, std::move(where), "edges overlap in the same direction (rings overlap)");
        }
        if (mult != 0)
            for (size_t u = s; u < t; ++u) net_of_piece[order[u]] = static_cast<Index>(net.from.size());
        if (mult == 1) {
            net.from.push_back(k.first);
            net.to.push_back(k.second);
        } else if (mult == -1) {
            net.from.push_back(k.second);
            net.to.push_back(k.first);
        }
        s = t;
    }
    return net;
}

// The edges around each vertex, counter-clockwise from +x: CSR over point ids.
struct Around {
    std::vector<Index> start;      // per point id, into nbr (size n + 1)
    std::vector<Index> nbr;        // neighbour point id
    std::vector<std::uint8_t> out; // 1 when the edge goes out of the vertex
    std::vector<Index> edge;       // net edge index
};

template <class P>
Around sort_around(const P& pts, const Net& net) {
    const size_t n = static_cast<size_t>(pts.size());
    Around ar;
    ar.start.assign(n + 1, 0);
    for (size_t e = 0; e < net.from.size(); ++e) {
        ++ar.start[net.from[e] + 1];
        ++ar.start[net.to[e] + 1];
    }
    std::partial_sum(ar.start.begin(), ar.start.end(), ar.start.begin());
    size_t total = 2 * net.from.size();
    ar.nbr.resize(total);
    ar.out.resize(total);
    ar.edge.resize(total);
    std::vector<Index> fill(ar.start.begin(), ar.start.end() - 1);
    for (size_t e = 0; e < net.from.size(); ++e) {
        Index a = net.from[e], b = net.to[e];
        Index i = fill[a]++, j = fill[b]++;
        ar.nbr[i] = b, ar.out[i] = 1, ar.edge[i] = static_cast<Index>(e);
        ar.nbr[j] = a, ar.out[j] = 0, ar.edge[j] = static_cast<Index>(e);
    }
    // Two edges need no sorting: each is the other's neighbour both ways round, which is all
    // that the alternation check and the tracing look at. Buffers are reused across vertices.
    std::vector<Index> slot, nb, ed;
    std::vector<std::uint8_t> ou;
    for (size_t v = 0; v < n; ++v) {
        Index s = ar.start[v], t = ar.start[v + 1];
        if (t - s <= 2) continue;
        slot.resize(static_cast<size_t>(t - s));
        std::iota(slot.begin(), slot.end(), s);
        Index center = static_cast<Index>(v);
        std::sort(slot.begin(), slot.end(), [&](Index i, Index j) {
            return compare_around(pts, center, ar.nbr[i], ar.nbr[j]) < 0;
        });
        nb.resize(slot.size()), ed.resize(slot.size()), ou.resize(slot.size());
        for (size_t k = 0; k < slot.size(); ++k) {
            nb[k] = ar.nbr[slot[k]], ou[k] = ar.out[slot[k]], ed[k] = ar.edge[slot[k]];
        }
        std::copy(nb.begin(), nb.end(), ar.nbr.begin() + s);
        std::copy(ou.begin(), ou.end(), ar.out.begin() + s);
        std::copy(ed.begin(), ed.end(), ar.edge.begin() + s);
    }
    return ar;
}

// Stage 5: outgoing and incoming edges alternate around every vertex.
inline void check_alternation(const Around& ar, Index n) {
    for (Index v = 0; v < n; ++v) {
        Index s = ar.start[v], t = ar.start[v + 1];
        if (s == t) continue;
        bool ok = (t - s) % 2 == 0;
        for (Index i = s; ok && i < t; ++i) {
            Index prev = i == s ? t - 1 : i - 1;
            if (ar.out[i] == ar.out[prev]) ok = false;
        }
        if (!ok) fail(ALTERNATION, {v}, "the boundary winds more than once around a vertex");
    }
}

// Union-find labels of point ids connected by net edges.
inline std::vector<Index> components(const Net& net, Index n) {
    std::vector<Index> parent(static_cast<size_t>(n));
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](Index x) {
        while (parent[x] != x) {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        return x;
    };
    for (size_t e = 0; e < net.from.size(); ++e) {
        Index ra = find(net.from[e]), rb = find(net.to[e]);
        if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
    }
    for (Index x = 0; x < n; ++x) parent[x] = find(x);
    return parent;
}

// Stage 6: the face just left of each component's lowest vertex v must have w = 0 when the first
// edge counter-clockwise from the -x direction at v goes out of v, and w = 1 when it comes in.
// A sweep over the net edges finds the edge directly below v, whose own component was checked
// before (its lowest vertex comes earlier), so every one of its edges has w = 1 on its left and
// 0 on its right: w at v is 1 exactly when that edge runs lo -> hi (the region above it).
// The w that the edges around a component's lowest vertex p require just left of p.
template <class P>
int required_left_winding(const P& pts, const Around& ar, Index p) {
    // The first edge counter-clockwise from the -x direction: the first one in the lower
    // half-plane, or the first one of all when none lies there (lists of two are not sorted,
    // so take the minimum rather than the first entry).
    Index s = ar.start[p], t = ar.start[p + 1];
    Index first = -1;
    bool lower = false;
    for (Index i = s; i < t; ++i) {
        bool in_lower = half_towards(pts, p, ar.nbr[i]) != 0;
        if (first < 0 || (in_lower && !lower) ||
            (in_lower == lower && compare_around(pts, p, ar.nbr[i], ar.nbr[first]) < 0)) {
            first = i;
            lower = lower || in_lower;
        }
    }
    return ar.out[first] ? 0 : 1;
}

// The edge directly below v is known from the split sweep (below_net), unless the piece directly
// below v there cancelled: then the net edges are swept again (sweep_base_winding).
template <class P>
void sweep_base_winding(const P& pts, const Net& net, const Around& ar,
                        const std::vector<Index>& events, const std::vector<Index>& label);

// below_net[k]: the net edge directly below event k, -1 when there is none, -2 when the piece
// directly below it in the split sweep cancelled (the net edge below is then unknown). The split
// sweep's alive pieces at an event are the net edges alive there plus the cancelled pieces, in
// the same order (Below), and coincident pieces are the same undirected piece, which after
// stage 4 is one net edge or none.
template <class P>
void check_base_winding(const P& pts, const Net& net, const Around& ar,
                        const std::vector<Index>& events, const std::vector<Index>& label,
                        bool several, const std::vector<Index>& below_net) {
    const Index n = pts.size();
    if (!several) {  // one component: nothing else is around it, w = 0 there
        for (Index p : events) {
            if (ar.start[p] == ar.start[p + 1]) continue;
            if (required_left_winding(pts, ar, p) != 0)
                fail(BASE_WINDING, {p},
                     "a ring lies outside the outer ring or inside a hole, or rings overlap");
            return;
        }
        return;
    }
    std::vector<std::uint8_t> seen(static_cast<size_t>(n), 0);
    for (size_t k = 0; k < events.size(); ++k) {
        Index p = events[k];
        if (ar.start[p] == ar.start[p + 1]) continue;  // not on the net boundary
        Index root = label[p];
        if (seen[root]) continue;
        seen[root] = 1;
        Index e = below_net[k];
        if (e == -2) return sweep_base_winding(pts, net, ar, events, label);
        int w = e >= 0 && pts.compare_xy(net.from[e], net.to[e]) < 0 ? 1 : 0;
        if (w != required_left_winding(pts, ar, p))
            fail(BASE_WINDING, {p},
                 "a ring lies outside the outer ring or inside a hole, or rings overlap");
    }
}

template <class P>
void sweep_base_winding(const P& pts, const Net& net, const Around& ar,
                        const std::vector<Index>& events, const std::vector<Index>& label) {
    const Index n = pts.size();
    std::vector<std::uint8_t> seen(static_cast<size_t>(n), 0);
    Segments segs;
    const size_t m = net.from.size();
    segs.lo.resize(m), segs.hi.resize(m), segs.up.resize(m);
    for (size_t e = 0; e < m; ++e) {
        bool up = pts.compare_xy(net.from[e], net.to[e]) < 0;
        segs.lo[e] = up ? net.from[e] : net.to[e];
        segs.hi[e] = up ? net.to[e] : net.from[e];
        segs.up[e] = up;
    }
    AliveSegments<P> alive(pts, segs.lo, segs.hi);
    using Cmp = BelowIn<AliveSegments<P>>;
    NodePool pool(m);
    std::set<Index, Cmp, PoolAllocator<Index>> status(Cmp{&alive}, PoolAllocator<Index>(&pool));
    for (Index p : events) {
        Index s = ar.start[p], t = ar.start[p + 1];
        if (s == t) continue;  // not on the net boundary
        for (Index i = s; i < t; ++i) {  // edges ending here leave the sweep
            Index e = ar.edge[i];
            if (segs.hi[e] == p) status.erase(e);
        }
        Index root = label[p];
        if (!seen[root]) {
            seen[root] = 1;
            auto it = status.lower_bound(typename Cmp::At{p});
            int w = 0;
            if (it != status.begin()) w = segs.up[*std::prev(it)] ? 1 : 0;
            if (w != required_left_winding(pts, ar, p))
                fail(BASE_WINDING, {p},
                     "a ring lies outside the outer ring or inside a hole, or rings overlap");
        }
        for (Index i = s; i < t; ++i) {  // edges starting here enter it
            Index e = ar.edge[i];
            if (segs.lo[e] == p) status.insert(e);
        }
    }
}

// Stage 7: loops of the boundary; from each edge u -> v go on along the first edge clockwise at v
// from the ray v -> u.
inline BoundaryLoops trace_loops(const Net& net, const Around& ar) {
    const size_t m = net.from.size();
    // position of each net edge's entry in the list of its head vertex
    std::vector<Index> at_head(m, -1), at_tail(m, -1);
    for (size_t i = 0; i < ar.nbr.size(); ++i) {
        if (ar.out[i]) at_tail[ar.edge[i]] = static_cast<Index>(i);
        else at_head[ar.edge[i]] = static_cast<Index>(i);
    }
    std::vector<Index> owner(ar.nbr.size());
    for (size_t v = 0; v + 1 < ar.start.size(); ++v)
        for (Index i = ar.start[v]; i < ar.start[v + 1]; ++i) owner[i] = static_cast<Index>(v);
    std::vector<std::uint8_t> used(m, 0);
    BoundaryLoops loops;
    loops.offsets.push_back(0);
    for (size_t first = 0; first < m; ++first) {
        if (used[first]) continue;
        Index e = static_cast<Index>(first);
        while (!used[e]) {
            used[e] = 1;
            loops.points.push_back(net.from[e]);
            Index i = at_head[e];  // entry of e in the list of v = to[e]
            Index v = owner[i];
            Index s = ar.start[v], t = ar.start[v + 1];
            Index j = i == s ? t - 1 : i - 1;  // first neighbour clockwise from v -> u
            if (!ar.out[j]) fail(INTERNAL, {v}, "trace: expected an outgoing edge");
            e = ar.edge[j];
        }
        if (e != static_cast<Index>(first)) fail(INTERNAL, {}, "trace: a loop did not close");
        loops.offsets.push_back(static_cast<std::int64_t>(loops.points.size()));
    }
    return loops;
}

// Stages 1-2: point ids and oriented segments of the cleaned rings.
template <class P>
Segments oriented_segments(const P& pts, const RingInput& in, std::vector<Index>& pid,
                           std::vector<Index>& events) {
    const Index n = pts.size();
    std::vector<Index> order(static_cast<size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    if constexpr (P::exact_callbacks) {
        std::sort(order.begin(), order.end(), [&](Index a, Index b) {
            int c = pts.compare_xy(a, b);
            return c ? c < 0 : a < b;
        });
    } else {  // the same order (compare_xy, then index), sorting the coordinates themselves
        struct Key {
            double x, y;
            Index i;
        };
        std::vector<Key> keys(static_cast<size_t>(n));
        for (Index i = 0; i < n; ++i) keys[static_cast<size_t>(i)] = Key{pts.x(i), pts.y(i), i};
        std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
            if (a.x != b.x) return a.x < b.x;
            if (a.y != b.y) return a.y < b.y;
            return a.i < b.i;
        });
        for (size_t k = 0; k < keys.size(); ++k) order[k] = keys[k].i;
    }
    pid.assign(static_cast<size_t>(n), 0);
    events.clear();
    for (size_t k = 0; k < order.size(); ++k) {
        if (k > 0 && pts.same(order[k], order[k - 1])) {
            pid[order[k]] = pid[order[k - 1]];
        } else {
            pid[order[k]] = order[k];  // the smallest index at this point comes first
            events.push_back(order[k]);
        }
    }
    Segments segs;
    std::vector<Index> ring, ring_vertex;
    for (Index r = 0; r < in.ring_count; ++r) {
        std::int64_t a = in.ring_starts[r], b = in.ring_starts[r + 1];
        ring.clear(), ring_vertex.clear();
        for (std::int64_t i = a; i < b; ++i) {
            Index q = pid[static_cast<size_t>(i)];
            if (ring.empty() || ring.back() != q) {
                ring.push_back(q);
                ring_vertex.push_back(static_cast<Index>(i));
            }
        }
        while (ring.size() > 1 && ring.back() == ring.front()) {
            ring.pop_back();
            ring_vertex.pop_back();
        }
        if (ring.size() < 2) continue;
        int sign;
        if constexpr (P::exact_callbacks) {
            sign = in.area_signs ? in.area_signs[r] : 0;
        } else {
            sign = in.area_signs ? in.area_signs[r] : ring_area_sign(pts, ring);
        }
        int want = in.is_outer[r] ? 1 : -1;
        bool reverse = sign == -want;
        for (size_t k = 0; k < ring.size(); ++k) {
            Index u = ring[k], v = ring[k + 1 < ring.size() ? k + 1 : 0];
            if (reverse) std::swap(u, v);
            bool up = pts.compare_xy(u, v) < 0;
            segs.lo.push_back(up ? u : v);
            segs.hi.push_back(up ? v : u);
            segs.up.push_back(up);
            segs.origin.push_back(ring_vertex[k]);
        }
    }
    return segs;
}

// The whole strict pre-pass (stages 1-7).
template <class P>
BoundaryLoops build_boundary(const P& pts, const RingInput& in) {
    std::vector<Index> pid, events;
    Segments segs = oriented_segments(pts, in, pid, events);
    std::vector<Index> from, to;
    std::vector<std::int64_t> origin;
    std::vector<Index> below_piece, net_of_piece;
    from.reserve(segs.lo.size()), to.reserve(segs.lo.size()), origin.reserve(segs.lo.size());
    split_at_points(pts, segs, events, from, to, origin, below_piece);
    segs = Segments();
    Net net = cancel_pieces(pts.size(), from, to, origin, net_of_piece);
    from = std::vector<Index>(), to = std::vector<Index>(), origin = std::vector<std::int64_t>();
    std::vector<Index>& below_net = below_piece;  // piece ids become net edge ids
    for (Index& e : below_net)
        if (e >= 0) e = net_of_piece[e] >= 0 ? net_of_piece[e] : -2;
    Around ar = sort_around(pts, net);
    check_alternation(ar, pts.size());
    std::vector<Index> label = components(net, pts.size());
    bool several = false;
    for (size_t e = 1; e < net.from.size() && !several; ++e)
        several = label[net.from[e]] != label[net.from[0]];
    check_base_winding(pts, net, ar, events, label, several, below_net);
    return trace_loops(net, ar);
}

}  // namespace eec

#endif
