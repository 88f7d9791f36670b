// Ear clipping of one weakly simple ring, every decision exact.
//
// The ring is counter-clockwise with the region on its left, may visit a point more than once
// (where it touches itself, and at both ends of each bridge), and no point of it lies in the
// open interior of one of its edges. Node b, between a and c, is an ear when
//
// 1. a, b, c turn strictly counter-clockwise;
// 2. no other node's point lies in the closed triangle abc, except at its corners (a point on
//    the open diagonal ac is refused too: that would leave a T-junction);
// 3. at each corner, no other node visiting that point has an edge pointing strictly into the
//    triangle's angle there (the sector test for points the ring visits more than once), nor
//    does a's other edge or c's other edge; and none of those edges ends on the open diagonal.
//
// Then the triangle's interior and open diagonal hold no boundary point: an edge meeting the
// interior would need an endpoint inside, or to cross a side (no crossings exist), or to leave
// a corner into the angle (refused by 3). Cutting the ear keeps the ring weakly simple and keeps
// every point off the open interior of every edge.
//
// Why an ear always exists while more than three nodes remain: any triangulation of the face
// with the bridges as edges has a tree as its dual graph (the cut face is simply connected and
// has no interior vertices), and a leaf of that tree is an ear that passes all three tests. So
// the queue below always holds one; not finding one is a bug, reported as such (INTERNAL),
// never guessed around.
//
// Why test 2 looks only at strictly reflex nodes (earcut's reflex-vertex rule), once test 3
// also refuses a corner edge that runs along the open diagonal: let H be the largest distance
// from the line ac, towards b, of a point in the triangle off its corners, and L the parallel to
// ac at that distance. The part of the triangle beyond L holds no boundary (an edge there would
// need an endpoint there, a crossing, or to leave a corner into the angle), so it lies in the
// region, and at a point p on L the node whose sector holds the direction towards b has both
// edges on or below L: it is reflex, or flat with both edges along L. Follow such a straight run
// along L; it cannot leave the triangle through a side, so it ends at a node on L whose second
// edge turns below L and whose sector therefore spans more than a straight angle: a strictly
// reflex node. For H = 0 (points only on the diagonal) the run may instead reach a or c, and
// test 3 refuses that edge. Cutting an ear only shrinks the angles at a and c, so a node never
// turns more reflex, and the set of nodes to look at only shrinks: the reflex index drops for
// good the nodes that are dead or no longer strictly reflex.
#ifndef EARCLIP_CLIP_HPP
#define EARCLIP_CLIP_HPP

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <vector>

#include "grid.hpp"
#include "points.hpp"
#include "primitives.hpp"
#include "ring.hpp"
#include "tree.hpp"

namespace eec {

// The state of clipping the rings of one call: per node the turn, the queue and the waiting
// lists; per point this ring's nodes visiting it; the strictly reflex nodes in a grid or tree. Sized
// once for all rings of the call and reset between rings.
template <class P>
class Clipper {
   public:
    Clipper(const P& pts, Rings& rings)
        : pts_(pts),
          rings_(rings),
          turn_(static_cast<std::size_t>(rings.size()), 0),
          queued_(static_cast<std::size_t>(rings.size()), 0),
          waits_on_(static_cast<std::size_t>(rings.size()), NONE),
          wait_prev_(static_cast<std::size_t>(rings.size()), NONE),
          wait_next_(static_cast<std::size_t>(rings.size()), NONE),
          wait_head_(static_cast<std::size_t>(rings.size()), NONE),
          wait_tail_(static_cast<std::size_t>(rings.size()), NONE),
          at_head_(static_cast<std::size_t>(pts.size()), NONE),
          at_next_(static_cast<std::size_t>(rings.size()), NONE) {}

    // Triangulates the ring through node start, appending triangles of point ids (CCW).
    //
    // Candidates wait in a first-in first-out queue, in ring order at first. A node that fails
    // the ear test waits on the node that blocked it, and goes back into the queue when that
    // node changes (a neighbour of it is cut, which may turn it convex or move its edges) or is
    // cut itself; the two neighbours of every cut ear go back too. So every node whose answer
    // may have changed is tested again, and a node is tested O(1) times per change near it, not
    // once per pass around the ring. Should the queue run dry while more than three nodes
    // remain, every node is tested once more before the ring is declared to have no ear (a bug).
    void clip_ring(Index start, std::vector<Triangle>& out) {
        nodes_.clear();
        rings_.nodes_of(start, nodes_);
        Index remaining = static_cast<Index>(nodes_.size());
        if (remaining < 3) return;
        prepare(remaining);
        const std::vector<Index>& nxt = rings_.next;
        const std::vector<Index>& prv = rings_.prev;
        const std::vector<Index>& point = rings_.point;
        for (Index n : nodes_) push(n);
        Index some_alive = start;
        while (remaining > 3) {
            if (queue_count_ == 0) requeue_all(some_alive, remaining);
            Index b = pop();
            if (!rings_.alive[b]) continue;
            Index blocking = blocker(b);
            if (blocking != NONE) {
                if (blocking != b) wait_on(b, blocking);
                continue;
            }
            Index a = prv[b], c = nxt[b];
            out.push_back({point[a], point[b], point[c]});
            stop_waiting(b);
            rings_.remove(b);
            --remaining;
            some_alive = a;
            update_convexity(a);
            update_convexity(c);
            push(c);
            wake(c);
            push(a);
            wake(a);
            wake(b);
        }
        Index b = some_alive, a = prv[b], c = nxt[b];
        if (pts_.orient(point[a], point[b], point[c]) <= 0)
            fail(INTERNAL, {point[a], point[b], point[c]},
                 "the last three nodes of a ring do not form a counter-clockwise triangle");
        out.push_back({point[a], point[b], point[c]});
        finish();
    }

    // NONE when node b is an ear; otherwise a node whose change could make it one: b itself
    // when b is not strictly convex, the corner (a or c) whose other edge enters the triangle,
    // the pinched node whose edge enters it, or the reflex node lying in it.
    Index blocker(Index b) {
        if (turn_[b] <= 0) return b;
        const std::vector<Index>& point = rings_.point;
        Index a = rings_.prev[b], c = rings_.next[b];
        Index ia = point[a], ib = point[b], ic = point[c];
        if (enters(ia, ib, ic, point[rings_.prev[a]], ia, ic)) return a;
        if (enters(ic, ia, ib, point[rings_.next[c]], ia, ic)) return c;
        Index q = pinched_blocker(ia, ib, ic, a, b, c, ia, ic);
        if (q == NONE) q = pinched_blocker(ib, ic, ia, a, b, c, ia, ic);
        if (q == NONE) q = pinched_blocker(ic, ia, ib, a, b, c, ia, ic);
        if (q == NONE) q = reflex_blocker(a, c, ia, ib, ic);
        return q;
    }

    bool is_ear(Index b) { return blocker(b) == NONE; }

   private:
    int turn_at(Index n) const {
        const std::vector<Index>& point = rings_.point;
        return pts_.orient(point[rings_.prev[n]], point[n], point[rings_.next[n]]);
    }
    void update_convexity(Index n) { turn_[n] = static_cast<std::int8_t>(turn_at(n)); }

    // True when point d lies strictly inside the convex angle from ray apex->first to
    // apex->second.
    bool strictly_inside_angle(Index apex, Index first, Index second, Index d) const {
        return pts_.orient(apex, first, d) > 0 && pts_.orient(apex, second, d) < 0;
    }

    // True when an edge from the corner apex to d enters the triangle: d strictly inside the
    // angle there, or d on the open diagonal ia-ic (a straight run along the diagonal).
    bool enters(Index apex, Index first, Index second, Index d, Index ia, Index ic) const {
        return strictly_inside_angle(apex, first, second, d) || on_open_segment(pts_, d, ia, ic);
    }

    // Test 3 at one corner point: another node of this ring visiting it whose edge enters.
    Index pinched_blocker(Index apex, Index first, Index second, Index a, Index b, Index c,
                          Index ia, Index ic) const {
        Index head = at_head_[apex];
        if (at_next_[head] == NONE) return NONE;  // visited once: nothing to test
        const std::vector<Index>& point = rings_.point;
        for (Index q = head; q != NONE; q = at_next_[q]) {
            if (!rings_.alive[q] || q == a || q == b || q == c) continue;
            if (enters(apex, first, second, point[rings_.next[q]], ia, ic) ||
                enters(apex, first, second, point[rings_.prev[q]], ia, ic))
                return q;
        }
        return NONE;
    }

    // Test 2: a strictly reflex node, other than a and c and off the corner points, in the
    // closed triangle ia, ib, ic, found through the reflex grid or tree.
    Index reflex_blocker(Index a, Index c, Index ia, Index ib, Index ic) {
        const std::vector<Index>& point = rings_.point;
        Index corners[3] = {ia, ib, ic};
        Index x_lo = ia, x_hi = ia, y_lo = ia, y_hi = ia;
        for (Index v : corners) {
            if (pts_.compare_x(v, x_lo) < 0) x_lo = v;
            if (pts_.compare_x(v, x_hi) > 0) x_hi = v;
            if (pts_.compare_y(v, y_lo) < 0) y_lo = v;
            if (pts_.compare_y(v, y_hi) > 0) y_hi = v;
        }
        auto keep = [&](Index q) { return rings_.alive[q] && turn_[q] < 0; };
        auto inside = [&](Index q) {
            if (q == a || q == c) return false;
            Index iq = point[q];
            if (iq == ia || iq == ib || iq == ic) return false;  // a corner: test 3 covered it
            if (pts_.compare_x(iq, x_lo) < 0 || pts_.compare_x(iq, x_hi) > 0 ||
                pts_.compare_y(iq, y_lo) < 0 || pts_.compare_y(iq, y_hi) > 0)
                return false;
            return pts_.orient(ia, ib, iq) >= 0 && pts_.orient(ib, ic, iq) >= 0 &&
                   pts_.orient(ic, ia, iq) >= 0;
        };
        if (!use_tree_) {
            const double xs[3] = {pts_.approx_x(ia), pts_.approx_x(ib), pts_.approx_x(ic)};
            const double ys[3] = {pts_.approx_y(ia), pts_.approx_y(ib), pts_.approx_y(ic)};
            return reflex_grid_.scan(reflex_grid_.frame.triangle(xs, ys), keep, inside);
        }
        double x0 = pts_.approx_x(x_lo), x1 = pts_.approx_x(x_hi);
        double y0 = pts_.approx_y(y_lo), y1 = pts_.approx_y(y_hi);
        auto outside = [&](double bx0, double by0, double bx1, double by1) {
            return box_outside_triangle(ia, ib, ic, bx0, by0, bx1, by1);
        };
        return reflex_tree_.scan(x0, y0, x1, y1, outside, keep, inside);
    }

    // True when the box lies strictly right of one side of the counter-clockwise triangle, so
    // holds none of its points. Float input only (the boxes are then of exact coordinates);
    // for exact input the box test alone filters.
    bool box_outside_triangle(Index ia, Index ib, Index ic, double bx0, double by0, double bx1,
                              double by1) const {
        if constexpr (P::exact_callbacks) {
            (void)ia, (void)ib, (void)ic, (void)bx0, (void)by0, (void)bx1, (void)by1;
            return false;
        } else {
            const Index side[3][2] = {{ia, ib}, {ib, ic}, {ic, ia}};
            for (const auto& pq : side) {
                double px = pts_.x(pq[0]), py = pts_.y(pq[0]), qx = pts_.x(pq[1]), qy = pts_.y(pq[1]);
                // the box corner furthest to the left of p -> q
                double cx = qy < py ? bx1 : bx0;
                double cy = qx > px ? by1 : by0;
                if (shewchuk::orient2d(px, py, qx, qy, cx, cy) < 0) return true;
            }
            return false;
        }
    }

    // Per-ring state: turns, the points visited more than once, the reflex index, the queue.
    void prepare(Index count) {
        const std::vector<Index>& point = rings_.point;
        reflex_nodes_.clear();
        for (Index n : nodes_) {
            update_convexity(n);
            if (turn_[n] < 0) reflex_nodes_.push_back(n);
            at_next_[n] = at_head_[point[n]];
            at_head_[point[n]] = n;
        }
        // The reflex nodes in a grid (grid.hpp), or in a k-d tree (tree.hpp) when the grid's
        // cells are crowded (points along curves: a spiral's arms, a coastline). Measured on
        // 10^5 vertices (CPU ms, grid / tree): comb 24 / 53, square with 10^4 holes 77 / 109,
        // random star 263 / 557, spiral 178 / 86; crowding there: about 1-3 except the spiral's
        // 20 and more.
        auto xy = [&](Index n, double& x, double& y) {
            x = pts_.approx_x(point[n]);
            y = pts_.approx_y(point[n]);
        };
        double x0 = 0, x1 = 0, y0 = 0, y1 = 0, big = 0;
        for (std::size_t k = 0; k < reflex_nodes_.size(); ++k) {
            double x, y;
            xy(reflex_nodes_[k], x, y);
            if (k == 0) x0 = x1 = x, y0 = y1 = y;
            x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
            big = std::max(big, std::max(std::fabs(x), std::fabs(y)));
        }
        reflex_grid_.frame.init(x0, y0, x1, y1, std::max<std::int64_t>(reflex_nodes_.size(), 1),
                                approximation_error(!P::exact_callbacks, big));
        Index count_reflex = static_cast<Index>(reflex_nodes_.size());
        reflex_grid_.build(reflex_nodes_.data(), count_reflex, xy);
        use_tree_ = reflex_grid_.crowding() > crowded;
        if (use_tree_) reflex_tree_.build(reflex_nodes_.data(), count_reflex, xy);
        queue_.assign(static_cast<std::size_t>(count), NONE);
        queue_first_ = queue_count_ = 0;
    }

    // Clears what prepare() and the clipping left in the per-node and per-point arrays.
    void finish() {
        for (Index n : nodes_) {
            at_head_[rings_.point[n]] = NONE;
            at_next_[n] = NONE;
            queued_[n] = 0;
            waits_on_[n] = wait_prev_[n] = wait_next_[n] = wait_head_[n] = wait_tail_[n] = NONE;
        }
    }

    // The queue: a circular buffer; a node is in it at most once (queued_), so the ring's
    // node count bounds it.
    void push(Index n) {
        if (queued_[n]) return;
        assert(queue_count_ < static_cast<Index>(queue_.size()));
        Index slot = queue_first_ + queue_count_;
        if (slot >= static_cast<Index>(queue_.size())) slot -= static_cast<Index>(queue_.size());
        queue_[slot] = n;
        ++queue_count_;
        queued_[n] = 1;
    }
    Index pop() {
        assert(queue_count_ > 0);
        Index n = queue_[queue_first_];
        if (++queue_first_ == static_cast<Index>(queue_.size())) queue_first_ = 0;
        --queue_count_;
        queued_[n] = 0;
        return n;
    }

    // The queue ran dry with more than three nodes left: test every node once more, and queue
    // them all again if one is an ear; none is a bug.
    void requeue_all(Index some_alive, Index remaining) {
        Index n = some_alive;
        bool ear = false;
        do {
            if (blocker(n) == NONE) {
                ear = true;
                break;
            }
            n = rings_.next[n];
        } while (n != some_alive);
        if (!ear) fail(INTERNAL, {remaining, rings_.point[some_alive]}, "no ear in a ring (a bug)");
        n = some_alive;
        do {
            push(n);
            n = rings_.next[n];
        } while (n != some_alive);
    }

    // Waiting lists: node b waits on at most one blocker at a time, in that blocker's FIFO
    // list (doubly linked in flat arrays).
    void wait_on(Index b, Index blocking) {
        if (waits_on_[b] == blocking) return;
        stop_waiting(b);
        waits_on_[b] = blocking;
        wait_prev_[b] = wait_tail_[blocking];
        wait_next_[b] = NONE;
        if (wait_tail_[blocking] != NONE) {
            wait_next_[wait_tail_[blocking]] = b;
        } else {
            wait_head_[blocking] = b;
        }
        wait_tail_[blocking] = b;
    }
    void stop_waiting(Index b) {
        Index x = waits_on_[b];
        if (x == NONE) return;
        Index p = wait_prev_[b], q = wait_next_[b];
        if (p != NONE) wait_next_[p] = q; else wait_head_[x] = q;
        if (q != NONE) wait_prev_[q] = p; else wait_tail_[x] = p;
        waits_on_[b] = wait_prev_[b] = wait_next_[b] = NONE;
    }
    // Queues again every node waiting on n.
    void wake(Index n) {
        Index w = wait_head_[n];
        wait_head_[n] = wait_tail_[n] = NONE;
        while (w != NONE) {
            Index next = wait_next_[w];
            waits_on_[w] = wait_prev_[w] = wait_next_[w] = NONE;
            if (rings_.alive[w]) push(w);
            w = next;
        }
    }

    const P& pts_;
    Rings& rings_;
    std::vector<std::int8_t> turn_;       // per node: orient(prev, node, next)
    std::vector<std::uint8_t> queued_;    // per node
    std::vector<Index> waits_on_, wait_prev_, wait_next_, wait_head_, wait_tail_;  // per node
    std::vector<Index> at_head_;          // per point: a node of this ring visiting it
    std::vector<Index> at_next_;          // per node: the next node of this ring at its point
    std::vector<Index> nodes_, reflex_nodes_, queue_;
    Index queue_first_ = 0, queue_count_ = 0;
    static constexpr double crowded = 8.0;  // the grid's crowding above which the tree serves
    PointGrid reflex_grid_;
    PointTree reflex_tree_;
    bool use_tree_ = false;
};

}  // namespace eec

#endif
