// The two kinds of point sets the core works on, behind one interface (a template parameter P).
//
// Every algorithm of the core is a function template over P, so there is one implementation:
// * FloatPoints: float64 coordinates, every one in Shewchuk's safe domain (0 or magnitude in
//   [2^-200, 2^200]; the binding checks this once). Predicates are inline (shewchuk.hpp); no
//   Python is touched, so the binding releases the GIL around the work.
// * ExactPoints: coordinates that are not all such doubles (integers beyond 2^53, Fractions, the
//   rational crossing points of fill rules, doubles outside the safe domain). Comparisons use
//   exact ranks computed by Python (all coordinates on one signed scale, see the constructor); orient2d
//   and incircle are answered by an Oracle (the binding calls the exact Python predicates, GIL
//   held). Float approximations, monotone in the exact values and finite, feed the spatial grids.
//
// The interface (all exact, indices are point ids in [0, size())):
//   size(); orient(a, b, c) and incircle(a, b, c, d) in {-1, 0, 1} (orient > 0: a, b, c turn
//   counter-clockwise; incircle > 0: d strictly inside the circle through counter-clockwise
//   a, b, c); compare_x, compare_y, compare_xy (lexicographic: x, then y) in {-1, 0, 1};
//   same(a, b); approx_x(a), approx_y(a) (finite doubles, monotone in the exact coordinate);
//   compare_coords(a, axis_a, sign_a, b, axis_b, sign_b) in {-1, 0, 1}: sign_a * coord_a vs
//   sign_b * coord_b, any axes (0 = x, 1 = y), signs +-1 (the eight exact maps of refine's
//   canonical frame compare coordinates across axes and under negation).
#ifndef EARCLIP_POINTS_HPP
#define EARCLIP_POINTS_HPP

#include <cstdint>
#include <vector>

#include "shewchuk.hpp"

namespace eec {

using Index = std::int32_t;  // point, node, edge and triangle ids; the binding refuses larger inputs

struct Triangle {
    Index a, b, c;
};

// What went wrong inside the core. Thrown deep inside, caught only by the binding, which turns it
// into the project's typed errors: the core never raises Python exceptions itself.
enum Status : int {
    OK = 0,
    OVERLAP = 1,          // an undirected piece has net multiplicity >= 2: where = {u, v}
    CROSSING = 2,         // two boundary edges cross properly: where = {a, b, c, d}
    ALTERNATION = 3,      // edges do not alternate in/out around a vertex: where = {v}
    BASE_WINDING = 4,     // a component lies where w != 0 on its outside: where = {v}
    CALLBACK_ERROR = 5,   // the Oracle's Python callback raised; the exception is set
    INTERNAL = 6,         // an invariant failed (a bug): where = whatever helps reproduce it
    TOO_LARGE = 7,        // more than the index type can hold
    NOT_A_TRIANGULATION = 8,  // refine's input: a triangle not counter-clockwise, or two
                              // sharing a directed edge: where = {triangle}
    OUT_OF_DOMAIN = 9,    // a float coordinate outside the safe domain: use the exact path
};

struct CoreFailure {
    Status status;
    std::vector<std::int64_t> where;
    const char* what;
};

[[noreturn]] inline void fail(Status s, std::vector<std::int64_t> where, const char* what) {
    throw CoreFailure{s, std::move(where), what};
}

class FloatPoints {
   public:
    static constexpr bool exact_callbacks = false;  // no Python inside: the GIL can be released

    FloatPoints(const double* xy, Index n) : xy_(xy), n_(n) {}
    Index size() const { return n_; }
    double x(Index i) const { return xy_[2 * static_cast<std::int64_t>(i)]; }
    double y(Index i) const { return xy_[2 * static_cast<std::int64_t>(i) + 1]; }
    int orient(Index a, Index b, Index c) const {
        return shewchuk::orient2d(x(a), y(a), x(b), y(b), x(c), y(c));
    }
    int incircle(Index a, Index b, Index c, Index d) const {
        return shewchuk::incircle(x(a), y(a), x(b), y(b), x(c), y(c), x(d), y(d));
    }
    int compare_x(Index a, Index b) const { return cmp(x(a), x(b)); }
    int compare_y(Index a, Index b) const { return cmp(y(a), y(b)); }
    int compare_xy(Index a, Index b) const {
        int c = compare_x(a, b);
        return c ? c : compare_y(a, b);
    }
    bool same(Index a, Index b) const { return x(a) == x(b) && y(a) == y(b); }
    int compare_coords(Index a, int axis_a, int sign_a, Index b, int axis_b, int sign_b) const {
        return cmp(sign_a * coord(a, axis_a), sign_b * coord(b, axis_b));  // negation is exact
    }
    double approx_x(Index i) const { return x(i); }
    double approx_y(Index i) const { return y(i); }

   private:
    double coord(Index i, int axis) const { return xy_[2 * static_cast<std::int64_t>(i) + axis]; }
    static int cmp(double u, double v) { return (u > v) - (u < v); }
    const double* xy_;
    Index n_;
};

// Exact predicates on point ids, answered outside the core (by the binding, through Python).
// On a Python exception an implementation throws CoreFailure{CALLBACK_ERROR}.
struct Oracle {
    virtual int orient(Index a, Index b, Index c) = 0;
    virtual int incircle(Index a, Index b, Index c, Index d) = 0;
    virtual ~Oracle() = default;
};

class ExactPoints {
   public:
    static constexpr bool exact_callbacks = true;

    // approx_xy: n rows of finite float approximations; rank_xy: n rows of exact ranks (x rank,
    // y rank) of all 2n coordinates on one signed scale: rank(u) < rank(v) exactly when u < v,
    // whichever axes u and v come from, and rank(-v) = -rank(v) (so rank(0) = 0). For instance
    // sign(v) * (1 + the position of |v| among the distinct nonzero magnitudes); the glue's
    // exact_ranks (triangulator/core.py) computes that.
    ExactPoints(const double* approx_xy, const std::int64_t* rank_xy, Index n, Oracle* oracle)
        : approx_(approx_xy), rank_(rank_xy), n_(n), oracle_(oracle) {}
    Index size() const { return n_; }
    int orient(Index a, Index b, Index c) const { return oracle_->orient(a, b, c); }
    int incircle(Index a, Index b, Index c, Index d) const {
        return oracle_->incircle(a, b, c, d);
    }
    int compare_x(Index a, Index b) const { return cmp(rank(a, 0), rank(b, 0)); }
    int compare_y(Index a, Index b) const { return cmp(rank(a, 1), rank(b, 1)); }
    int compare_xy(Index a, Index b) const {
        int c = compare_x(a, b);
        return c ? c : compare_y(a, b);
    }
    bool same(Index a, Index b) const {
        return rank(a, 0) == rank(b, 0) && rank(a, 1) == rank(b, 1);
    }
    int compare_coords(Index a, int axis_a, int sign_a, Index b, int axis_b, int sign_b) const {
        return cmp(sign_a * rank(a, axis_a), sign_b * rank(b, axis_b));  // the scale is symmetric
    }
    double approx_x(Index i) const { return approx_[2 * static_cast<std::int64_t>(i)]; }
    double approx_y(Index i) const { return approx_[2 * static_cast<std::int64_t>(i) + 1]; }

   private:
    std::int64_t rank(Index i, int k) const { return rank_[2 * static_cast<std::int64_t>(i) + k]; }
    static int cmp(std::int64_t u, std::int64_t v) { return (u > v) - (u < v); }
    const double* approx_;
    const std::int64_t* rank_;
    Index n_;
    Oracle* oracle_;
};

}  // namespace eec

#endif
