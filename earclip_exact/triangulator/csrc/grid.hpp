// Uniform grids over float approximations of the coordinates: candidate filters only.
//
// A grid never decides geometry; a query returns a superset of the items that can matter, and
// exact predicates decide the rest. Two guarantees make that superset:
//
// * Monotone cells. The cell of a coordinate is clamp(floor((v / 2 - min / 2) * scale)): halving,
//   subtracting the minimum, scaling by a positive constant and truncating are each monotone in
//   floating point, and so is rounding an exact number to a float (the approximation of an
//   ExactPoints coordinate). So a point in a closed box lands in the box's cell range: the box
//   walk (walk_box) is always a superset.
//
// * Triangle walks with a margin. Walking the bounding box of a long thin diagonal triangle
//   visits about (length / cell)^2 cells where the triangle meets only about length / cell of
//   them; the ear queue and the bridge's ray degraded that way. walk_triangle visits, column by
//   column, only the rows that the triangle meets within that column's strip, widened by a
//   margin M (in cell units) that covers every rounding error. Why M suffices: let G be the
//   exact affine map into cell units and g the computed one. G maps the triangle onto the
//   triangle of the images of its corners, and |g - G| <= e for every point (e: the
//   approximation error of the coordinates, times the scale, plus a few roundings of values at
//   most the cell count in size, relative 2^-53 each). For q = sum l_k v_k in the triangle, g(q) is
//   within e of G(q) = sum l_k G(v_k), which is within e of sum l_k g(v_k), a point of the
//   computed triangle T'. So g(q) lies within 2e (per coordinate) of T': its column strip,
//   widened by 2e, meets T' at a point whose height is within 2e of g(q)'s; the computed height
//   range of T' over the strip is off by at most a few more roundings. M = 2^-8 + 2e is far more
//   than all of it for float64 input (e < 2^-26: at most 2^24 columns and rows). For exact input the
//   approximation error enters e; when that makes M a large part of a cell (huge or tiny
//   numbers far from their spread), or is unknown (clamped values), the grid walks boxes.
#ifndef EARCLIP_GRID_HPP
#define EARCLIP_GRID_HPP

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "points.hpp"

namespace eec {

// An absolute bound on |approximation - exact value| for coordinates whose approximations have
// magnitude at most maxabs: 0 when the approximations are the coordinates themselves, else half
// an ulp (round to nearest) plus the subnormal spacing; infinity when values were clamped.
inline double approximation_error(bool exact_doubles, double maxabs) {
    if (exact_doubles) return 0.0;
    if (!(maxabs < std::numeric_limits<double>::max())) return std::numeric_limits<double>::infinity();
    return maxabs * 0x1p-52 + 0x1p-1073;  // twice the bound, to cover the halving of subnormals
}

// The map from approximate coordinates to cells, and the walks over cells.
class GridFrame {
   public:
    // The grid spans [xmin, xmax] x [ymin, ymax] (approximations) with about count cells; err is
    // approximation_error() of the coordinates that will be mapped.
    void init(double xmin, double ymin, double xmax, double ymax, std::int64_t count, double err) {
        hx0_ = xmin * 0.5;
        hy0_ = ymin * 0.5;
        double width = xmax * 0.5 - hx0_, height = ymax * 0.5 - hy0_;
        // about count cells, as near square as the box allows (a long thin box gets long thin
        // cell counts, not long thin cells: a comb's teeth would otherwise share cells by the
        // hundred)
        double cells = static_cast<double>(std::max<std::int64_t>(count, 1));
        double columns = 1, rows = 1;
        if (width > 0 && height > 0) {
            columns = std::sqrt(cells * (width / height));
            columns = std::min(std::max(columns, 1.0), cells);
            rows = std::max(1.0, cells / columns);
        } else if (width > 0) {
            columns = cells;
        } else if (height > 0) {
            rows = cells;
        }
        if (!(columns >= 1)) columns = 1;  // NaN from an overflowing ratio
        if (!(rows >= 1)) rows = 1;
        nx_ = static_cast<Index>(std::min(columns, 0x1p24));
        ny_ = static_cast<Index>(std::min(rows, 0x1p24));
        sx_ = width > 0 ? nx_ / width : 0.0;
        sy_ = height > 0 ? ny_ / height : 0.0;
        if (!std::isfinite(sx_)) sx_ = 0.0;  // a width below the float range: one column
        if (!std::isfinite(sy_)) sy_ = 0.0;
        mx_ = 0x1p-8 + 2.0 * err * sx_;
        my_ = 0x1p-8 + 2.0 * err * sy_;
        triangles_ = (mx_ < 0.5 && my_ < 0.5);  // false for NaN and infinity too
    }

    Index columns() const { return nx_; }
    Index rows() const { return ny_; }
    std::int64_t cells() const { return static_cast<std::int64_t>(nx_) * ny_; }
    double gx(double x) const { return (x * 0.5 - hx0_) * sx_; }
    double gy(double y) const { return (y * 0.5 - hy0_) * sy_; }
    Index clamp_column(double v) const { return clamp(v, nx_); }
    Index clamp_row(double v) const { return clamp(v, ny_); }
    Index column(double x) const { return clamp_column(gx(x)); }
    Index row(double y) const { return clamp_row(gy(y)); }
    std::int64_t cell(Index i, Index j) const { return static_cast<std::int64_t>(i) * ny_ + j; }
    std::int64_t cell_of(double x, double y) const { return cell(column(x), row(y)); }
    double margin_x() const { return mx_; }
    bool walks_triangles() const { return triangles_; }

    // Calls f(cell) for the cells of columns i0..i1, rows j0..j1; stops when f returns true.
    template <class F>
    bool walk_cells(Index i0, Index i1, Index j0, Index j1, const F& f) const {
        for (Index i = i0; i <= i1; ++i)
            for (Index j = j0; j <= j1; ++j)
                if (f(cell(i, j))) return true;
        return false;
    }

    // Every cell that a point of the closed box [x0, x1] x [y0, y1] can land in.
    template <class F>
    bool walk_box(double x0, double y0, double x1, double y1, const F& f) const {
        return walk_cells(column(x0), column(x1), row(y0), row(y1), f);
    }

    // The cells that a point of the closed triangle (or segment, when two corners coincide)
    // can land in, as a row range for each column first .. last: see the comment at the top.
    // Restricted to columns i0..i1 and rows j0..j1 (the box walk's ranges of any box known to
    // hold the points that matter, or the whole grid).
    class TriangleWalk {
       public:
        TriangleWalk(const GridFrame& f, const double (&xs)[3], const double (&ys)[3], Index i0,
                     Index i1, Index j0, Index j1)
            : f_(f), j0_(j0), j1_(j1) {
            double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
            for (int k = 0; k < 3; ++k) {
                X_[k] = f.gx(xs[k]);
                Y_[k] = f.gy(ys[k]);
                xlo = k ? std::min(xlo, X_[k]) : X_[k];
                xhi = k ? std::max(xhi, X_[k]) : X_[k];
                ylo = k ? std::min(ylo, Y_[k]) : Y_[k];
                yhi = k ? std::max(yhi, Y_[k]) : Y_[k];
            }
            double mx = f.triangles_ ? f.mx_ : 0.0, my = f.triangles_ ? f.my_ : 0.0;
            first = std::max(i0, f.clamp_column(xlo - mx));
            last = std::min(i1, f.clamp_column(xhi + mx));
            box_r0_ = std::max(j0, f.clamp_row(ylo - my));
            box_r1_ = std::max(box_r0_ - 1, std::min(j1, f.clamp_row(yhi + my)));
            // the box walk (monotone cells alone make it a superset), and for one column the
            // rows are the box's anyway
            by_box_ = !f.triangles_ || first >= last;
        }

        Index first, last;  // the columns

        // The rows r0 .. r1 of column i to visit; false when there are none.
        bool rows(Index i, Index& r0, Index& r1) const {
            if (by_box_) {
                r0 = box_r0_, r1 = box_r1_;
                return r0 <= r1;
            }
            const double inf = std::numeric_limits<double>::infinity();
            double lo = (i == 0) ? -inf : i - f_.mx_;
            double hi = (i == f_.nx_ - 1) ? inf : i + 1 + f_.mx_;
            double ylo = inf, yhi = -inf;
            for (int k = 0; k < 3; ++k) {
                if (X_[k] >= lo && X_[k] <= hi) {
                    ylo = std::min(ylo, Y_[k]);
                    yhi = std::max(yhi, Y_[k]);
                }
                int l = (k + 1) % 3;
                for (double bound : {lo, hi}) {  // where edge k, l crosses the strip's sides
                    if ((X_[k] < bound && X_[l] > bound) || (X_[k] > bound && X_[l] < bound)) {
                        double t = (bound - X_[k]) / (X_[l] - X_[k]);
                        double y = Y_[k] + t * (Y_[l] - Y_[k]);
                        ylo = std::min(ylo, y);
                        yhi = std::max(yhi, y);
                    }
                }
            }
            if (!(ylo <= yhi)) return false;  // the widened strip misses the triangle
            r0 = std::max(j0_, f_.clamp_row(ylo - f_.my_));
            r1 = std::min(j1_, f_.clamp_row(yhi + f_.my_));
            return r0 <= r1;
        }

       private:
        const GridFrame& f_;
        double X_[3], Y_[3];
        Index j0_, j1_, box_r0_, box_r1_;
        bool by_box_;
    };

    TriangleWalk triangle(const double (&xs)[3], const double (&ys)[3]) const {
        return TriangleWalk(*this, xs, ys, 0, nx_ - 1, 0, ny_ - 1);
    }
    TriangleWalk triangle(const double (&xs)[3], const double (&ys)[3], Index i0, Index i1, Index j0,
                          Index j1) const {
        return TriangleWalk(*this, xs, ys, i0, i1, j0, j1);
    }

    // Calls f(cell) for every cell of the walk; stops when f returns true.
    template <class F>
    bool walk(const TriangleWalk& w, const F& f) const {
        Index r0, r1;
        for (Index i = w.first; i <= w.last; ++i) {
            if (!w.rows(i, r0, r1)) continue;
            for (Index j = r0; j <= r1; ++j)
                if (f(cell(i, j))) return true;
        }
        return false;
    }

   private:
    static Index clamp(double v, Index count) {
        return v > 0 ? (v < count ? static_cast<Index>(v) : count - 1) : 0;
    }
    Index nx_ = 1, ny_ = 1;
    double hx0_ = 0, hy0_ = 0, sx_ = 0, sy_ = 0, mx_ = 1, my_ = 1;
    bool triangles_ = false;
};

// Items that are points, each in the one cell of its point, in flat buckets (counted, then
// filled: no per-cell allocation). Buckets can drop items for good (for sets that only shrink,
// such as the ear clipper's reflex nodes). A cell once empty stays empty, so empty cells are
// skipped with "next non-empty cell" pointers (union-find with path halving, cells in column
// order): a walk costs the non-empty cells and columns it meets, not the cells it spans (the
// ear clipper's big triangles at a comb's base cross long emptied stretches again and again).
class PointGrid {
   public:
    GridFrame frame;

    // ids[0 .. n) with approximate coordinates x(id), y(id); the frame must be initialised.
    template <class XY>
    void build(const Index* ids, Index n, const XY& xy) {
        std::int64_t cells = frame.cells();
        first_.assign(static_cast<std::size_t>(cells) + 1, 0);
        live_.assign(static_cast<std::size_t>(cells), 0);
        cell_.resize(static_cast<std::size_t>(n));
        for (Index k = 0; k < n; ++k) {
            double x, y;
            xy(ids[k], x, y);
            cell_[k] = frame.cell_of(x, y);
            ++first_[cell_[k] + 1];
        }
        for (std::int64_t c = 0; c < cells; ++c) first_[c + 1] += first_[c];
        items_.resize(static_cast<std::size_t>(n));
        for (Index k = 0; k < n; ++k) items_[first_[cell_[k]] + live_[cell_[k]]++] = ids[k];
        skip_.resize(static_cast<std::size_t>(cells) + 1);
        for (std::int64_t c = 0; c <= cells; ++c) skip_[c] = (c < cells && live_[c] == 0) ? c + 1 : c;
    }

    // How many items an item shares its cell with, on average (the sum of squared bucket sizes
    // over the item count): about 1 for spread points, about sqrt(n) for points on a curve.
    double crowding() const {
        double sum = 0;
        for (Index live : live_) sum += static_cast<double>(live) * live;
        return items_.empty() ? 0.0 : sum / static_cast<double>(items_.size());
    }

    // The first cell at or after c that may hold items (cells() when none).
    std::int64_t next_nonempty(std::int64_t c) {
        while (skip_[c] != c) {
            skip_[c] = skip_[skip_[c]];
            c = skip_[c];
        }
        return c;
    }

    // Like scan_cell over every cell of the walk, skipping the empty ones; returns the first id
    // for which visit returns true, or NONE (-1).
    template <class Keep, class Visit>
    Index scan(const GridFrame::TriangleWalk& w, const Keep& keep, const Visit& visit) {
        const std::int64_t ny = frame.rows(), cells = frame.cells();
        Index r0, r1;
        for (Index i = w.first; i <= w.last;) {
            if (!w.rows(i, r0, r1)) {
                ++i;
                continue;
            }
            std::int64_t c = next_nonempty(frame.cell(i, r0));
            if (c >= cells) break;
            if (c / ny > i) {  // the rest of this column is empty: on to the next non-empty one
                i = static_cast<Index>(c / ny);
                continue;
            }
            std::int64_t end = frame.cell(i, r1);
            while (c <= end) {
                Index q = scan_cell(c, keep, visit);
                if (q != -1) return q;
                if (live_[c] == 0) skip_[c] = c + 1;
                c = next_nonempty(c + 1);
            }
            i = std::max<Index>(i + 1, static_cast<Index>(std::min(c, cells - 1) / ny));
        }
        return -1;
    }

    // Calls visit(id) on the kept ids of one cell, dropping for good those that keep(id)
    // refuses; returns the first id for which visit returns true, or NONE (-1).
    template <class Keep, class Visit>
    Index scan_cell(std::int64_t c, const Keep& keep, const Visit& visit) {
        Index begin = first_[c];
        Index& live = live_[c];
        for (Index k = begin; k < begin + live;) {
            Index q = items_[k];
            if (!keep(q)) {
                items_[k] = items_[begin + live - 1];  // order changes, deterministically
                items_[begin + live - 1] = q;
                --live;
                continue;
            }
            if (visit(q)) return q;
            ++k;
        }
        return -1;
    }

   private:
    std::vector<Index> first_, live_, items_;
    std::vector<std::int64_t> cell_, skip_;
};

// Items that are segments, each in every cell its walk visits; segments can be added later
// (the bridges), so the buckets are linked lists in flat arrays.
class SegmentGrid {
   public:
    GridFrame frame;

    void reset() { head_.assign(static_cast<std::size_t>(frame.cells()), -1); }

    void add(Index item, double ax, double ay, double bx, double by) {
        const double xs[3] = {ax, bx, bx}, ys[3] = {ay, by, by};
        frame.walk(frame.triangle(xs, ys), [&](std::int64_t c) {
            item_.push_back(item);
            next_.push_back(head_[c]);
            head_[c] = static_cast<Index>(item_.size() - 1);
            return false;
        });
    }

    // Calls f(item) for the items stored in cell c (an item in several cells comes once per cell).
    template <class F>
    void scan_cell(std::int64_t c, const F& f) const {
        for (Index e = head_[c]; e != -1; e = next_[e]) f(item_[e]);
    }

   private:
    std::vector<Index> head_, item_, next_;
};

}  // namespace eec

#endif
