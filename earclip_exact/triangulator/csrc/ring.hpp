// Ring topology: doubly linked rings of nodes in flat arrays. No geometry here.
//
// A node is an index; point[n] is the id of the point it visits. Several nodes may visit the
// same point, which is how a ring touches itself and how bridges are built. The arrays are
// reserved up front by the caller (n loop points and h holes give n + 2h nodes), so building
// and cutting never reallocate.
#ifndef EARCLIP_RING_HPP
#define EARCLIP_RING_HPP

#include <cassert>
#include <cstdint>
#include <utility>
#include <vector>

#include "points.hpp"

namespace eec {

constexpr Index NONE = -1;

struct Rings {
    std::vector<Index> point;
    std::vector<Index> prev;
    std::vector<Index> next;
    std::vector<std::uint8_t> alive;

    void reserve(std::size_t nodes) {
        point.reserve(nodes);
        prev.reserve(nodes);
        next.reserve(nodes);
        alive.reserve(nodes);
    }

    Index size() const { return static_cast<Index>(point.size()); }

    Index new_node(Index pid) {
        Index n = size();
        point.push_back(pid);
        prev.push_back(n);
        next.push_back(n);
        alive.push_back(1);
        return n;
    }

    // Add a closed ring visiting pids[0 .. count) in order; return its first node.
    Index add_loop(const Index* pids, Index count) {
        assert(count > 0);
        Index first = size();
        for (Index k = 0; k < count; ++k) {
            point.push_back(pids[k]);
            prev.push_back(first + (k == 0 ? count - 1 : k - 1));
            next.push_back(first + (k + 1 == count ? 0 : k + 1));
            alive.push_back(1);
        }
        return first;
    }

    // Unlink node n from its ring.
    void remove(Index n) {
        assert(alive[n]);
        Index p = prev[n], q = next[n];
        next[p] = q;
        prev[q] = p;
        alive[n] = 0;
    }

    // Join the ring through node m into the ring through node r by a two-way bridge r <-> m.
    // Afterwards the ring runs r -> m -> ... (m's old ring) ... -> m' -> r' -> (r's old next),
    // where m' and r' are new nodes visiting the same points as m and r. Returns (m', r').
    std::pair<Index, Index> split_in(Index r, Index m) {
        Index r_next = next[r];
        Index m_prev = prev[m];
        Index m2 = new_node(point[m]);
        Index r2 = new_node(point[r]);
        next[r] = m;
        prev[m] = r;
        next[m_prev] = m2;
        prev[m2] = m_prev;
        next[m2] = r2;
        prev[r2] = m2;
        next[r2] = r_next;
        prev[r_next] = r2;
        return {m2, r2};
    }

    // The nodes of the ring through start, in order, appended to out.
    void nodes_of(Index start, std::vector<Index>& out) const {
        Index n = start;
        do {
            out.push_back(n);
            n = next[n];
        } while (n != start);
    }
};

}  // namespace eec

#endif
