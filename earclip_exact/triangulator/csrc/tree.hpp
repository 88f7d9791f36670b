// A static k-d tree of points whose set only shrinks: the ear clipper's strictly reflex nodes.
//
// Why not the uniform grid: points on curves (a spiral's arms, a coastline) fill only the cells
// along the curve, about sqrt(n) points each, so every ear test met O(sqrt(n)) false candidates
// and the clipper ran in n^1.5; and big triangles at a comb's base crossed long emptied stretches
// again and again. The tree's leaves hold at most eight points whatever the distribution, each
// subtree counts its live points (dropped for good once dead or no longer strictly reflex), and
// a query descends only into subtrees that are alive, meet the triangle's box and (for float
// input) are not wholly outside one of the triangle's sides.
//
// A candidate filter only, like the grids: boxes are over float approximations, monotone in the
// exact coordinates, so a point of the closed triangle always has its approximation in the box
// of the corners' approximations (the box test never loses one). The side test runs only on
// float input, where the approximations are the coordinates: a subtree is pruned when the
// corner of its box that lies furthest to the left of a side is strictly right of it (exact
// orient2d on doubles in the safe domain: box corners are coordinates of input points).
#ifndef EARCLIP_TREE_HPP
#define EARCLIP_TREE_HPP

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <vector>

#include "points.hpp"

namespace eec {

class PointTree {
   public:
    static constexpr Index leaf_size = 8;

    // ids[0 .. n) with approximate coordinates xy(id, x, y).
    template <class XY>
    void build(const Index* ids, Index n, const XY& xy) {
        items_.resize(static_cast<std::size_t>(n));
        for (Index k = 0; k < n; ++k) {
            items_[k].id = ids[k];
            xy(ids[k], items_[k].x, items_[k].y);
        }
        Index levels = 1;
        for (Index size = n; size > leaf_size; size = (size + 1) / 2) ++levels;
        nodes_.assign(static_cast<std::size_t>(1) << levels, Node{});
        if (n > 0) build_node(0, 0, n);
    }

    // The first live id (keep(id) true; the others are dropped for good) in a subtree that meets
    // the box [x0, x1] x [y0, y1] and that outside(box) does not rule out, for which visit(id)
    // is true; NONE (-1) when there is none.
    template <class Outside, class Keep, class Visit>
    Index scan(double x0, double y0, double x1, double y1, const Outside& outside, const Keep& keep,
               const Visit& visit) {
        if (items_.empty()) return -1;
        Index stack[128];
        Index top = 0;
        stack[top++] = 0;
        while (top > 0) {
            Index k = stack[--top];
            const Node& node = nodes_[k];
            if (node.live == 0) continue;
            if (node.x1 < x0 || node.x0 > x1 || node.y1 < y0 || node.y0 > y1) continue;
            bool leaf = node.hi - node.lo <= leaf_size;
            if (!leaf && outside(node.x0, node.y0, node.x1, node.y1)) continue;  // leaves: tested point by point
            if (!leaf) {
                assert(top + 2 <= 128);
                stack[top++] = 2 * k + 2;
                stack[top++] = 2 * k + 1;
                continue;
            }
            for (Index i = node.lo; i < node.lo + nodes_[k].live;) {
                Index q = items_[i].id;
                if (!keep(q)) {
                    std::swap(items_[i], items_[node.lo + nodes_[k].live - 1]);
                    for (Index up = k;; up = (up - 1) / 2) {  // one fewer live point up to the root
                        --nodes_[up].live;
                        if (up == 0) break;
                    }
                    continue;
                }
                if (visit(q)) return q;
                ++i;
            }
        }
        return -1;
    }

   private:
    struct Item {
        double x, y;
        Index id;
    };
    struct Node {
        double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the box of its points' approximations
        Index lo = 0, hi = 0, live = 0;          // its items [lo, hi), live of them not dropped
    };

    void build_node(Index k, Index lo, Index hi) {
        Node& node = nodes_[k];
        node.lo = lo, node.hi = hi, node.live = hi - lo;
        node.x0 = node.x1 = items_[lo].x;
        node.y0 = node.y1 = items_[lo].y;
        for (Index i = lo + 1; i < hi; ++i) {
            node.x0 = std::min(node.x0, items_[i].x), node.x1 = std::max(node.x1, items_[i].x);
            node.y0 = std::min(node.y0, items_[i].y), node.y1 = std::max(node.y1, items_[i].y);
        }
        if (hi - lo <= leaf_size) return;
        Index mid = lo + (hi - lo) / 2;
        bool by_x = !(node.x1 - node.x0 < node.y1 - node.y0);  // split the longer side
        std::nth_element(items_.begin() + lo, items_.begin() + mid, items_.begin() + hi,
                         [by_x](const Item& u, const Item& v) {
                             return by_x ? (u.x < v.x || (u.x == v.x && u.id < v.id))
                                         : (u.y < v.y || (u.y == v.y && u.id < v.id));
                         });
        build_node(2 * k + 1, lo, mid);
        build_node(2 * k + 2, mid, hi);
    }

    std::vector<Item> items_;
    std::vector<Node> nodes_;
};

}  // namespace eec

#endif
