// Lawson flips to the constrained Delaunay triangulation, with canonical tie-breaking.
// STUB: the implementation is being ported from the Python refine.py.
#ifndef EARCLIP_REFINE_HPP
#define EARCLIP_REFINE_HPP

#include <vector>

#include "points.hpp"

namespace eec {

// Flip the interior edges (used by two triangles) of `tris` in place until every one is locally
// Delaunay; ties (cocircular quadrilaterals) broken as refine.py does.
template <class P>
void refine(const P& pts, std::vector<Triangle>& tris) {
    (void)pts;
    (void)tris;
    fail(INTERNAL, {}, "refine is not implemented yet");
}

}  // namespace eec

#endif
