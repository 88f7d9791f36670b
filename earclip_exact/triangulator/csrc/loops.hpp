// Triangulating the region bounded by loops: hole bridging (bridge.hpp), then ear clipping
// (clip.hpp) of each resulting ring. STUB: the implementation is being ported from the Python
// bridge.py and clip.py.
#ifndef EARCLIP_LOOPS_HPP
#define EARCLIP_LOOPS_HPP

#include <cstdint>
#include <vector>

#include "points.hpp"

namespace eec {

// Triangles (point ids, counter-clockwise) of the region whose boundary is the given loops.
// loop_points[loop_offsets[k] .. loop_offsets[k + 1]) is loop k: point ids, the region on its
// left, no point in the open interior of an edge, no crossings, edges alternating at every
// vertex (what the boundary pre-pass produces). Counter-clockwise loops bound faces, clockwise
// ones are holes of the face around them.
template <class P>
std::vector<Triangle> triangulate_loops(const P& pts, const std::vector<Index>& loop_points,
                                        const std::vector<std::int64_t>& loop_offsets) {
    (void)pts;
    (void)loop_points;
    (void)loop_offsets;
    fail(INTERNAL, {}, "triangulate_loops is not implemented yet");
}

}  // namespace eec

#endif
