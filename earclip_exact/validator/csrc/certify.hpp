// The validator's compiled fast path: prove that triangles tile a polygon, or say it cannot.
//
// Independent of the triangulator: it shares only Shewchuk's predicates (shewchuk.hpp). Plain
// functions over flat arrays; all state lives in one `Certifier` per polygon, so calls are
// reentrant and run without the GIL.
//
// What `certify_polygon` proves (the soundness argument, in full in validator/validation.py):
//   1. every triangle is counter-clockwise with positive area (orient2d > 0);
//   2. no two triangles have intersecting interiors: the triangle edges, merged by point id,
//      meet only at common endpoints (a sweep with exact neighbour tests, Shamos-Hoey), and the
//      coverage count just above every edge, carried along the sweep, is 0 or 1;
//   3. the 1-chain of triangle edges minus the oriented ring edges vanishes, pair by pair of
//      point ids.
// With 1-3 the triangles tile the region exactly. Everything else (a residual that vanishes only
// on a supporting line, T-junctions, unused vertices, Steiner corners, coordinates outside the
// safe domain, any defect) is answered "not proven" with a reason, and the exact Python path
// decides and explains. So this code can make a validation faster, never change its verdict.
//
// Every coordinate it computes with is in Shewchuk's safe domain (0 or 2^-200 <= |v| <= 2^200),
// checked before any arithmetic.
#ifndef EARCLIP_VALIDATOR_CERTIFY_HPP
#define EARCLIP_VALIDATOR_CERTIFY_HPP

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <numeric>
#include <set>
#include <vector>

#include "shewchuk.hpp"

namespace evc {

using Id = std::int32_t;

enum Status : int {
    PROVEN = 0,        // valid and conforming, no Steiner corner, area deviation 0
    UNSAFE = 1,        // a coordinate is not finite or outside the safe domain
    BAD_INDEX = 2,     // a triangle index out of range (the Python path raises)
    NOT_CCW = 3,       // a triangle is clockwise or degenerate
    STEINER = 4,       // a corner is not an input vertex
    RESIDUAL = 5,      // the chain does not cancel pair by pair of ids
    TOUCHING = 6,      // two triangle edges meet other than at a common endpoint
    OVERLAP = 7,       // the coverage count reaches 2 somewhere
    TOO_LARGE = 8,     // more points than 32-bit ids can number
};

// One polygon's input, as flat views into the caller's buffers (rows of (x, y) doubles).
struct PolygonView {
    const double* xy;           // rows [0, n_rows): input rows first, then extra vertex rows
    std::int64_t n_rows;
    std::int64_t n_input;       // rows [0, n_input) are ring vertices
    const std::int64_t* rings;  // ring r has input rows [rings[r] - ring_row0, rings[r + 1] - ring_row0)
    std::int64_t n_rings;
    std::int64_t ring_row0;
    const std::int64_t* tri;    // 3 * n_tri indices, each in [0, tri_hi - tri_lo)
    std::int64_t n_tri;
    std::int64_t tri_lo, tri_hi;  // a corner index k means row tri_lo + k
};

// Shewchuk's grow_expansion_zeroelim: h = e + b, zero components dropped; h may be e (each
// component is read before its slot is written). h needs room for elen + 1 components.
inline int Grow_Expansion_Zeroelim(int elen, const double* e, double b, double* h) {
    double Q = b, Qnew, hh;
    int hindex = 0;
    for (int eindex = 0; eindex < elen; ++eindex) {
        shewchuk::Two_Sum(Q, e[eindex], Qnew, hh);
        Q = Qnew;
        if (hh != 0.0) h[hindex++] = hh;
    }
    if (Q != 0.0 || hindex == 0) h[hindex++] = Q;
    return hindex;
}

class Certifier {
   public:
    explicit Certifier(const PolygonView& v) : v_(v) {}

    int run() {
        // ids, pieces and 2 * (3 t + k) + 1 must fit 32 bits
        if (v_.n_rows >= (std::int64_t{1} << 28) || v_.n_tri >= (std::int64_t{1} << 28)) return TOO_LARGE;
        for (std::int64_t k = 0; k < 2 * v_.n_rows; ++k)
            if (!shewchuk::in_safe_domain(v_.xy[k])) return UNSAFE;
        number_points();
        int s = read_triangles();
        if (s != PROVEN) return s;
        s = check_orientations();
        if (s != PROVEN) return s;
        build_segments();
        std::vector<Id>().swap(tri_);  // not needed by the sweep
        return sweep();
    }

   private:
    const PolygonView& v_;
    std::vector<Id> id_of_row_;     // row -> point id; ids are in lexicographic (x, y) order
    std::vector<Id> row_of_id_;     // point id -> first row holding it
    std::vector<std::uint8_t> is_input_;
    std::vector<std::uint8_t> used_;  // per point id: a triangle corner
    std::vector<Id> tri_;           // 3 point ids per triangle

    std::vector<double> pts_;       // coordinates by point id (lexicographic order: cache friendly)
    double x(Id i) const { return pts_[2 * static_cast<size_t>(i)]; }
    double y(Id i) const { return pts_[2 * static_cast<size_t>(i) + 1]; }
    int orient(Id a, Id b, Id c) const {
        return shewchuk::orient2d(x(a), y(a), x(b), y(b), x(c), y(c));
    }

    // Ids by exact lexicographic order of (x, y); equal points get one id (-0.0 equals 0.0).
    void number_points() {
        const std::int64_t n = v_.n_rows;
        std::vector<Id> order(static_cast<size_t>(n));
        std::iota(order.begin(), order.end(), 0);
        const double* xy = v_.xy;
        std::stable_sort(order.begin(), order.end(), [xy](Id a, Id b) {
            double ax = xy[2 * std::int64_t{a}], bx = xy[2 * std::int64_t{b}];
            if (ax != bx) return ax < bx;
            return xy[2 * std::int64_t{a} + 1] < xy[2 * std::int64_t{b} + 1];
        });
        id_of_row_.assign(static_cast<size_t>(n), 0);
        row_of_id_.clear();
        is_input_.clear();
        row_of_id_.reserve(static_cast<size_t>(n));  // allocate what can be counted, once
        is_input_.reserve(static_cast<size_t>(n));
        pts_.reserve(2 * static_cast<size_t>(n));
        for (std::int64_t k = 0; k < n; ++k) {
            Id row = order[static_cast<size_t>(k)];
            bool fresh = k == 0 || xy[2 * std::int64_t{row}] != xy[2 * std::int64_t{order[k - 1]}] ||
                         xy[2 * std::int64_t{row} + 1] != xy[2 * std::int64_t{order[k - 1]} + 1];
            if (fresh) {
                row_of_id_.push_back(row);
                is_input_.push_back(0);
                pts_.push_back(xy[2 * std::int64_t{row}]);
                pts_.push_back(xy[2 * std::int64_t{row} + 1]);
            }
            Id id = static_cast<Id>(row_of_id_.size() - 1);
            id_of_row_[static_cast<size_t>(row)] = id;
            if (row < v_.n_input) is_input_[static_cast<size_t>(id)] = 1;
        }
    }

    // Corner indices checked against the range (the boundary check), mapped to ids; every
    // corner an input vertex (Steiner points are reported by the exact path).
    int read_triangles() {
        const std::int64_t span = v_.tri_hi - v_.tri_lo;
        tri_.resize(static_cast<size_t>(3 * v_.n_tri));
        used_.assign(row_of_id_.size(), 0);
        for (std::int64_t k = 0; k < 3 * v_.n_tri; ++k) {
            std::int64_t c = v_.tri[k];
            if (c < 0 || c >= span) return BAD_INDEX;
            Id id = id_of_row_[static_cast<size_t>(v_.tri_lo + c)];
            tri_[static_cast<size_t>(k)] = id;
            used_[static_cast<size_t>(id)] = 1;
        }
        for (size_t id = 0; id < used_.size(); ++id)
            if (used_[id] && !is_input_[id]) return STEINER;
        return PROVEN;
    }

    int check_orientations() const {
        for (std::int64_t t = 0; t < v_.n_tri; ++t) {
            const Id* c = &tri_[static_cast<size_t>(3 * t)];
            if (orient(c[0], c[1], c[2]) <= 0) return NOT_CCW;
        }
        return PROVEN;
    }

    // Sign of the exact signed area of a ring (ids, closing repeat removed): the sum of
    // x_i * y_{i+1} - x_{i+1} * y_i as an expansion (Two_Product parts, grown one by one). In the
    // safe domain every part is a multiple of 2^-504 and below 2^401 in magnitude, so no
    // Two_Product or Two_Sum underflows or overflows and the sum is exact.
    int ring_sign(const std::vector<Id>& ring, std::vector<double>& acc) const {
        if (ring.size() < 3) return 0;
        acc.assign(1, 0.0);
        int len = 1;
        for (size_t k = 0; k < ring.size(); ++k) {
            Id a = ring[k], b = ring[(k + 1) % ring.size()];
            double p[4];
            shewchuk::Two_Product(x(a), y(b), p[0], p[1]);
            shewchuk::Two_Product(x(b), y(a), p[2], p[3]);
            p[2] = -p[2];
            p[3] = -p[3];
            for (double part : p) {
                if (acc.size() < static_cast<size_t>(len) + 1) acc.resize(static_cast<size_t>(len) + 1);
                len = Grow_Expansion_Zeroelim(len, acc.data(), part, acc.data());
            }
        }
        return shewchuk::sign_of(len, acc.data());
    }

    // Check 3 with the segments: the triangle edges and the oriented ring edges merged by id
    // pair, each with its triangle multiplicity t and boundary multiplicity b (direction lo -> hi),
    // and the triangle edges it came from. Ring 0 is oriented counter-clockwise, the others
    // clockwise, by the sign of their area; a ring of zero area is taken as given.
    void build_segments() {
        // an edge: its two ids (lo < hi) and a tag: 2 e + (1 when directed lo -> hi) for edge
        // e = 3 t + k of triangle t, -1 / -2 for a ring edge directed lo -> hi / hi -> lo
        struct Edge {
            Id lo, hi;
            std::int32_t tag;
        };
        const size_t n = row_of_id_.size();
        std::vector<std::int8_t> keep(static_cast<size_t>(v_.n_rings), 0);  // +1 as given, -1 reversed
        std::vector<Id> ring;
        std::vector<double> acc;
        auto read_ring = [&](std::int64_t r) {
            ring.clear();
            for (std::int64_t row = v_.rings[r]; row < v_.rings[r + 1]; ++row)
                ring.push_back(id_of_row_[static_cast<size_t>(row - v_.ring_row0)]);
            if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
        };
        for (std::int64_t r = 0; r < v_.n_rings; ++r) {
            read_ring(r);
            if (ring.size() < 2) continue;
            int sign = ring_sign(ring, acc);
            keep[static_cast<size_t>(r)] = static_cast<std::int8_t>(sign == 0 ? 1 : (r == 0 ? sign : -sign));
        }
        // every edge, twice: counted by lo, then placed (a counting sort; no unsorted copy)
        auto each_edge = [&](auto&& use) {
            for (std::int64_t t = 0; t < v_.n_tri; ++t)
                for (int k = 0; k < 3; ++k) {
                    Id a = tri_[static_cast<size_t>(3 * t + k)], b = tri_[static_cast<size_t>(3 * t + (k + 1) % 3)];
                    use(Edge{std::min(a, b), std::max(a, b), static_cast<std::int32_t>(2 * (3 * t + k) + (a < b))});
                }
            for (std::int64_t r = 0; r < v_.n_rings; ++r) {
                if (!keep[static_cast<size_t>(r)]) continue;
                read_ring(r);
                for (size_t k = 0; k < ring.size(); ++k) {
                    Id a = ring[k], b = ring[(k + 1) % ring.size()];
                    if (keep[static_cast<size_t>(r)] < 0) std::swap(a, b);
                    if (a != b) use(Edge{std::min(a, b), std::max(a, b), a < b ? -1 : -2});
                }
            }
        };
        std::vector<std::int64_t> at(n + 1, 0);
        each_edge([&](const Edge& e) { ++at[static_cast<size_t>(e.lo) + 1]; });
        for (size_t k = 0; k < n; ++k) at[k + 1] += at[k];
        std::vector<Edge> edges(static_cast<size_t>(at[n]));
        {
            std::vector<std::int64_t> fill(at.begin(), at.end() - 1);
            each_edge([&](const Edge& e) { edges[static_cast<size_t>(fill[static_cast<size_t>(e.lo)]++)] = e; });
        }
        for (size_t k = 0; k < n; ++k)
            std::sort(edges.begin() + at[k], edges.begin() + at[k + 1],
                      [](const Edge& e, const Edge& f) { return e.hi < f.hi || (e.hi == f.hi && e.tag < f.tag); });
        std::vector<std::int64_t>().swap(at);
        seg_edge_off_.assign(1, 0);
        const size_t most = edges.size() + 8;  // segments; the sweep may add some pieces
        seg_edge_off_.reserve(most + 1);
        seg_edges_.reserve(static_cast<size_t>(3 * v_.n_tri));
        for (auto* v : {&pc_lo_, &pc_hi_, &pc_next_, &origins_}) v->reserve(most);
        for (auto* v : {&pc_t_, &pc_b_, &pc_org_len_, &pc_org_off_}) v->reserve(most);
        for (size_t i = 0; i < edges.size();) {
            int t = 0, b = 0;
            size_t j = i;
            for (; j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi; ++j) {
                std::int32_t tag = edges[j].tag;
                if (tag >= 0) {
                    t += (tag & 1) ? 1 : -1;
                    seg_edges_.push_back(tag >> 1);
                } else {
                    b += tag == -1 ? 1 : -1;
                }
            }
            add_piece(edges[i].lo, edges[i].hi, t, b);
            origins_.push_back(static_cast<Id>(pc_lo_.size() - 1));  // the piece's own segment
            seg_edge_off_.push_back(static_cast<std::int32_t>(seg_edges_.size()));
            i = j;
        }
        n_seg_ = pc_lo_.size();
    }

    // Pieces: parts of the merged segments between the points lying on them, as the sweep meets
    // them (a piece is split where a point lies inside it; pieces from one point along one ray
    // are merged). origins_[org_off, org_off + org_len) are the segments a piece is part of.
    std::vector<std::int32_t> seg_edge_off_;  // triangle edges of segment s: seg_edges_[off[s], off[s+1])
    std::vector<std::int32_t> seg_edges_;
    size_t n_seg_ = 0;
    std::vector<Id> pc_lo_, pc_hi_, pc_next_;
    std::vector<std::int32_t> pc_t_, pc_b_;
    std::vector<std::int32_t> pc_org_off_;
    std::vector<std::int32_t> pc_org_len_;
    std::vector<Id> origins_;
    std::vector<std::int32_t> ends_left_;  // per point: pieces ending there not yet removed

    Id add_piece(Id lo, Id hi, int t, int b) {
        pc_lo_.push_back(lo);
        pc_hi_.push_back(hi);
        pc_t_.push_back(t);
        pc_b_.push_back(b);
        pc_next_.push_back(-1);
        pc_org_off_.push_back(static_cast<std::int32_t>(origins_.size()));
        pc_org_len_.push_back(1);
        return static_cast<Id>(pc_lo_.size() - 1);
    }

    // A piece lo -> hi with the counts and origins of `like` (a part of it, or a copy).
    Id copy_piece(Id lo, Id hi, Id like) {
        pc_lo_.push_back(lo);
        pc_hi_.push_back(hi);
        pc_t_.push_back(pc_t_[like]);
        pc_b_.push_back(pc_b_[like]);
        pc_next_.push_back(-1);
        pc_org_off_.push_back(pc_org_off_[like]);
        pc_org_len_.push_back(pc_org_len_[like]);
        return static_cast<Id>(pc_lo_.size() - 1);
    }

    // The triangle edges piece q is part of, as 2 * edge + 1 when the edge's id pair does not
    // cancel against the boundary ("survives", as the exact path says), 2 * edge otherwise.
    void collect_triangle_edges(Id q, std::vector<std::int64_t>& out) const {
        for (std::int64_t k = pc_org_off_[q]; k < pc_org_off_[q] + pc_org_len_[q]; ++k) {
            Id seg = origins_[static_cast<size_t>(k)];
            std::int64_t survives = pc_t_[seg] != pc_b_[seg] ? 1 : 0;  // the segment's own counts
            for (std::int64_t e = seg_edge_off_[seg]; e < seg_edge_off_[seg + 1]; ++e)
                out.push_back(2 * seg_edges_[static_cast<size_t>(e)] + survives);
        }
    }

    // Does piece s cross piece t at a point inside both (non-collinear)?
    bool cross_properly(Id s, Id t) const {
        Id a = pc_lo_[s], b = pc_hi_[s], c = pc_lo_[t], d = pc_hi_[t];
        if (a == c || a == d || b == c || b == d) return false;
        // disjoint closed boxes cannot meet (exact comparisons of the coordinates themselves)
        if (std::max(x(a), x(b)) < std::min(x(c), x(d)) || std::max(x(c), x(d)) < std::min(x(a), x(b)) ||
            std::max(y(a), y(b)) < std::min(y(c), y(d)) || std::max(y(c), y(d)) < std::min(y(a), y(b)))
            return false;
        int o1 = orient(a, b, c), o2 = orient(a, b, d);
        if (o1 * o2 >= 0) return false;
        int o3 = orient(c, d, a), o4 = orient(c, d, b);
        return o3 * o4 < 0;
    }

    // The sweep status orders the active pieces along a sweep line tilted by an infinitesimal
    // (x + eps * y = const), so that no piece is parallel to it: "above" a piece means on the left
    // of lo -> hi. A new piece (starting at the current point) is compared with an active one by
    // the side its start lies on, then (same start) by the side of its end. Finding the start on
    // the other piece's line would mean a point inside an active piece that was not split: the
    // status is then not trusted (`touched`) and the polygon is left to the exact path.
    // An active piece as the status holds it: its end points' coordinates in the node itself, so
    // that a step down the tree costs one cache miss, not three.
    struct Active {
        double ax, ay, bx, by;
        Id lo, hi, piece;
    };
    Active active(Id q) const { return Active{x(pc_lo_[q]), y(pc_lo_[q]), x(pc_hi_[q]), y(pc_hi_[q]), pc_lo_[q], pc_hi_[q], q}; }
    struct Probe {
        double x, y;
    };
    static int side(const Active& s, double px, double py) {
        return shewchuk::orient2d(s.ax, s.ay, s.bx, s.by, px, py);
    }
    struct Below {
        using is_transparent = void;
        bool* touched;
        bool operator()(const Active& s, const Active& t) const {
            if (s.piece == t.piece) return false;
            bool flip = s.lo < t.lo;
            const Active& later = flip ? t : s;
            const Active& other = flip ? s : t;
            int o = side(other, later.ax, later.ay);
            if (o == 0) {
                if (later.lo != other.lo) *touched = true;
                o = side(other, later.bx, later.by);
                if (o == 0) {
                    *touched = true;
                    return s.piece < t.piece;
                }
            }
            return flip ? o > 0 : o < 0;  // o > 0: `later` lies above `other`
        }
        // a piece is below the point when the point lies on its left; "equal" when on its line
        bool operator()(const Active& s, Probe p) const { return side(s, p.x, p.y) > 0; }
        bool operator()(Probe p, const Active& s) const { return side(s, p.x, p.y) < 0; }
    };

    // Check 2 and the chain piece by piece: pieces cross nowhere (a proper crossing stops the
    // proof), every piece has t == b (the chain vanishes there), and the coverage count just above
    // every piece is 0 or 1, hence everywhere. Along the way: T-junctions (an input vertex inside
    // a triangle edge) and unused input vertices on the region's boundary.
    int sweep() {
        const size_t n = row_of_id_.size();
        const size_t budget = 4 * n_seg_ + 64;  // pieces and origins: linear, or not proven
        std::vector<std::int64_t> start_at(n + 1, 0);
        for (size_t s = 0; s < n_seg_; ++s) ++start_at[static_cast<size_t>(pc_lo_[s]) + 1];
        for (size_t k = 0; k < n; ++k) start_at[k + 1] += start_at[k];
        ends_left_.assign(n, 0);
        for (size_t s = 0; s < n_seg_; ++s) ++ends_left_[static_cast<size_t>(pc_hi_[s])];
        std::vector<Id> queued(n, -1);  // continuations starting at a point, linked by pc_next_
        bool touched = false;
        std::set<Active, Below> status(Below{&touched});
        std::vector<std::int8_t> cover(pc_lo_.size(), 0);  // coverage count just above each piece
        using Where = std::set<Active, Below>::iterator;
        std::vector<Where> where(pc_lo_.size());            // the node of each active piece
        std::vector<std::uint8_t> is_active(pc_lo_.size(), 0);
        std::vector<Id> ends_here(n, -1);                   // an inserted piece ending at each point
        std::vector<Id> through, starting, merged;
        std::vector<std::int64_t> found;  // triangle edges with the current point inside
        for (size_t p = 0; p < n; ++p) {
            const Id here = static_cast<Id>(p);
            bool on_boundary = false;
            found.clear();
            // 1. the active pieces whose line passes through p: they end at p or pass through it
            // Where a piece ending at p is still active, p's place is its node (no search down the
            // tree); the pieces with p on their line are the run of nodes around it.
            const double px = x(here), py = y(here);
            Where first, last;
            Id known = ends_here[p];
            if (known >= 0 && is_active[static_cast<size_t>(known)]) {
                first = last = where[static_cast<size_t>(known)];
                while (first != status.begin() && side(*std::prev(first), px, py) == 0) --first;
                last = first;
            } else {
                first = last = status.lower_bound(Probe{px, py});
            }
            through.clear();
            for (; last != status.end() && side(*last, px, py) == 0; ++last) {
                through.push_back(last->piece);
                is_active[static_cast<size_t>(last->piece)] = 0;
            }
            auto after = status.erase(first, last);  // the new pieces go just below `after`
            if (after != status.begin() && after != status.end() &&
                cross_properly(std::prev(after)->piece, after->piece))
                return TOUCHING;
            starting.clear();
            for (Id q : through) {
                if (pc_b_[q] != 0) on_boundary = true;
                if (pc_hi_[q] == here) {
                    --ends_left_[p];
                    continue;
                }
                collect_triangle_edges(q, found);
                starting.push_back(copy_piece(here, pc_hi_[q], q));  // the part beyond p
            }
            if (ends_left_[p] != 0) return TOUCHING;  // a piece ending here was not found
            // 2. the pieces leaving p, bottom to top; pieces along one ray merged into the shortest
            for (std::int64_t s = start_at[p]; s < start_at[p + 1]; ++s) starting.push_back(static_cast<Id>(s));
            for (Id q = queued[p]; q >= 0; q = pc_next_[q]) {  // cut at p from a longer piece: p lies inside it
                starting.push_back(q);
                collect_triangle_edges(q, found);
            }
            std::sort(starting.begin(), starting.end(), [&](Id s, Id t) {
                int o = orient(here, pc_hi_[s], pc_hi_[t]);
                return o > 0 || (o == 0 && pc_hi_[s] < pc_hi_[t]) || (o == 0 && pc_hi_[s] == pc_hi_[t] && s < t);
            });
            merged.clear();
            for (size_t i = 0; i < starting.size();) {
                size_t j = i + 1;
                while (j < starting.size() && orient(here, pc_hi_[starting[i]], pc_hi_[starting[j]]) == 0) ++j;
                Id first = starting[i];
                if (j == i + 1) {
                    merged.push_back(first);
                    i = j;
                    continue;
                }
                // the shortest (first) takes every count and origin; the longer ones go on from its end
                Id short_end = pc_hi_[first];
                Id m = copy_piece(here, short_end, first);
                pc_org_off_[m] = static_cast<std::int32_t>(origins_.size());
                pc_org_len_[m] = 0;
                pc_t_[m] = pc_b_[m] = 0;
                for (size_t k = i; k < j; ++k) {
                    Id q = starting[k];
                    pc_t_[m] += pc_t_[q];
                    pc_b_[m] += pc_b_[q];
                    for (std::int64_t o = pc_org_off_[q]; o < pc_org_off_[q] + pc_org_len_[q]; ++o)
                        origins_.push_back(origins_[static_cast<size_t>(o)]);
                    pc_org_len_[m] += pc_org_len_[q];
                    --ends_left_[static_cast<size_t>(pc_hi_[q])];
                    if (pc_hi_[q] != short_end) {
                        Id rest = copy_piece(short_end, pc_hi_[q], q);
                        ++ends_left_[static_cast<size_t>(pc_hi_[q])];
                        pc_next_[rest] = queued[static_cast<size_t>(short_end)];
                        queued[static_cast<size_t>(short_end)] = rest;
                    }
                }
                ++ends_left_[static_cast<size_t>(short_end)];
                merged.push_back(m);
                i = j;
            }
            if (pc_lo_.size() > budget || origins_.size() > budget) return TOO_LARGE;
            cover.resize(pc_lo_.size(), 0);
            where.resize(pc_lo_.size());
            is_active.resize(pc_lo_.size(), 0);
            // 3. insert them, checking the chain, the coverage and the new neighbours
            for (Id s : merged) {
                if (pc_t_[s] != pc_b_[s]) return RESIDUAL;
                if (pc_b_[s] != 0) on_boundary = true;
                auto it = status.insert(after, active(s));  // O(1) where the hint is right, as it should be
                if (touched || it->piece != s) return TOUCHING;
                where[static_cast<size_t>(s)] = it;
                is_active[static_cast<size_t>(s)] = 1;
                ends_here[static_cast<size_t>(pc_hi_[s])] = s;
                int below = 0;
                if (it != status.begin()) {
                    Id prev = std::prev(it)->piece;
                    if (cross_properly(prev, s)) return TOUCHING;
                    below = cover[static_cast<size_t>(prev)];
                }
                auto next = std::next(it);
                if (next != status.end() && cross_properly(s, next->piece)) return TOUCHING;
                int above = below + pc_t_[s];
                if (above < 0 || above > 1) return OVERLAP;
                cover[static_cast<size_t>(s)] = static_cast<std::int8_t>(above);
            }
            if (touched) return TOUCHING;
            // 4. what the report needs about p. A T-junction: an unused input vertex on the region's
            // boundary inside any triangle edge, or a used one inside a triangle edge whose id pair
            // survives cancellation (the exact path's rule, kept so that both paths agree).
            bool used = used_[p] != 0;
            if (is_input_[p] && (used || on_boundary)) {
                for (std::int64_t e : found)
                    if (!used || (e & 1)) t_junctions_.push_back({e >> 1, static_cast<std::int64_t>(row_of_id_[p])});
                if (!used) missing_.push_back(row_of_id_[p]);
            }
        }
        std::sort(t_junctions_.begin(), t_junctions_.end());
        t_junctions_.erase(std::unique(t_junctions_.begin(), t_junctions_.end()), t_junctions_.end());
        std::sort(missing_.begin(), missing_.end());
        return PROVEN;
    }

   public:
    std::vector<std::pair<std::int64_t, std::int64_t>> t_junctions_;  // (triangle edge, row)
    std::vector<std::int64_t> missing_;                               // rows
};

// The status of one polygon, its T-junctions (triangle edge 3 t + k, input row) and the input rows
// of unused vertices on the region's boundary (both sorted; filled only when PROVEN).
inline int certify_polygon(const PolygonView& view, std::vector<std::pair<std::int64_t, std::int64_t>>& t_junctions,
                           std::vector<std::int64_t>& missing) {
    Certifier c(view);
    int status = c.run();
    if (status == PROVEN) {
        t_junctions.swap(c.t_junctions_);
        missing.swap(c.missing_);
    }
    return status;
}

}  // namespace evc

#endif
