// Triangulating the region bounded by loops: hole bridging (bridge.hpp), then ear clipping
// (clip.hpp) of each resulting ring.
#ifndef EARCLIP_LOOPS_HPP
#define EARCLIP_LOOPS_HPP

#include <cstdint>
#include <limits>
#include <vector>

#include "bridge.hpp"
#include "clip.hpp"
#include "points.hpp"
#include "ring.hpp"

namespace eec {

// Triangles (point ids, counter-clockwise) of the region whose boundary is the given loops.
// loop_points[loop_offsets[k] .. loop_offsets[k + 1]) is loop k: point ids of distinct points,
// the region on its left, no point in the open interior of an edge, no crossings, edges
// alternating at every vertex (what the boundary pre-pass produces). Counter-clockwise loops
// bound faces, clockwise ones are holes of the face around them. Faces come in loop order.
// The caller has checked every id against pts.size() and the offsets against loop_points.
template <class P>
std::vector<Triangle> triangulate_loops(const P& pts, const std::vector<Index>& loop_points,
                                        const std::vector<std::int64_t>& loop_offsets) {
    std::vector<Triangle> out;
    if (loop_offsets.size() < 2) return out;
    std::size_t loops = loop_offsets.size() - 1;
    // n loop points and h holes give n + 2h nodes: all must be valid Index values
    if (loop_points.size() + 2 * loops >= static_cast<std::size_t>(std::numeric_limits<Index>::max()))
        fail(TOO_LARGE, {static_cast<std::int64_t>(loop_points.size())}, "too many loop points for the core");
    Rings rings;
    rings.reserve(loop_points.size() + 2 * loops);
    std::vector<Index> starts = bridge_holes(pts, rings, loop_points, loop_offsets);
    // every ring of k nodes gives k - 2 triangles
    out.reserve(static_cast<std::size_t>(rings.size()) - 2 * starts.size());
    Clipper<P> clipper(pts, rings);
    for (Index start : starts) clipper.clip_ring(start, out);
    return out;
}

}  // namespace eec

#endif
