// earclip_exact.triangulator._core: the binding of the compiled triangulator.
//
// Thin on purpose: it reads buffers (numpy arrays) once, checks every index that comes from
// input, releases the GIL around work on FloatPoints, and turns the core's CoreFailure into a
// plain (status, where, message) tuple that the Python glue (triangulator/core.py) turns into
// the project's typed errors. Nothing here decides geometry.
//
// Return convention of the work functions: on success a bytes object holding int64 triples (the
// triangles); on a CoreFailure a tuple (status, where, message); on a Python exception raised by
// an exact callback (or a bad argument), NULL with the exception set.
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <new>
#include <algorithm>
#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "boundary.hpp"
#include "loops.hpp"
#include "monotone.hpp"
#include "points.hpp"
#include "refine.hpp"

namespace {

using eec::Index;

constexpr std::int64_t max_points = std::numeric_limits<Index>::max() / 4;

// A read-only C-contiguous buffer of one element type, released on scope exit.
struct Buffer {
    Py_buffer view{};
    bool held = false;
    ~Buffer() {
        if (held) PyBuffer_Release(&view);
    }
    // kind: 'd' float64, 'q' int64, 'B' uint8. False with an exception set on mismatch.
    bool read(PyObject* obj, char kind, const char* name) {
        if (PyObject_GetBuffer(obj, &view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) != 0) return false;
        held = true;
        const char* f = view.format ? view.format : "B";
        if (*f == '<' || *f == '=' || *f == '@') ++f;
        bool ok = false;
        if (kind == 'd') ok = (std::strcmp(f, "d") == 0 && view.itemsize == 8);
        if (kind == 'q')
            ok = ((std::strcmp(f, "q") == 0 || std::strcmp(f, "l") == 0) && view.itemsize == 8);
        if (kind == 'B') ok = ((std::strcmp(f, "B") == 0 || std::strcmp(f, "?") == 0) && view.itemsize == 1);
        if (!ok) {
            PyErr_Format(PyExc_TypeError, "%s: expected a contiguous buffer of %s, got format '%s'",
                         name, kind == 'd' ? "float64" : (kind == 'q' ? "int64" : "uint8"), f);
            return false;
        }
        return true;
    }
    Py_ssize_t count() const { return view.len / view.itemsize; }
    const double* doubles() const { return static_cast<const double*>(view.buf); }
    const std::int64_t* int64s() const { return static_cast<const std::int64_t*>(view.buf); }
    const std::uint8_t* bytes() const { return static_cast<const std::uint8_t*>(view.buf); }
};

// The exact predicates of ExactPoints, answered by two Python callables f(a, b, c) and
// g(a, b, c, d) on point ids (the GIL is held throughout).
class PythonOracle final : public eec::Oracle {
   public:
    PythonOracle(PyObject* orient, PyObject* incircle) : orient_(orient), incircle_(incircle) {}
    int orient(Index a, Index b, Index c) override { return call(orient_, {a, b, c}); }
    int incircle(Index a, Index b, Index c, Index d) override {
        return call(incircle_, {a, b, c, d});
    }

   private:
    int call(PyObject* f, std::initializer_list<Index> ids) {
        PyObject* args[4] = {nullptr, nullptr, nullptr, nullptr};
        size_t n = 0;
        for (Index i : ids) {
            args[n] = PyLong_FromLong(i);
            if (!args[n]) break;
            ++n;
        }
        PyObject* r = (n == ids.size()) ? PyObject_Vectorcall(f, args, n, nullptr) : nullptr;
        for (size_t k = 0; k < n; ++k) Py_DECREF(args[k]);
        if (!r) eec::fail(eec::CALLBACK_ERROR, {}, "an exact predicate callback raised");
        long s = PyLong_AsLong(r);
        Py_DECREF(r);
        if (s == -1 && PyErr_Occurred()) eec::fail(eec::CALLBACK_ERROR, {}, "callback result");
        return (s > 0) - (s < 0);
    }
    PyObject* orient_;
    PyObject* incircle_;
};

PyObject* triangles_to_bytes(const std::vector<eec::Triangle>& tris) {
    PyObject* out = PyBytes_FromStringAndSize(nullptr, static_cast<Py_ssize_t>(tris.size()) * 24);
    if (!out) return nullptr;
    auto* dst = reinterpret_cast<std::int64_t*>(PyBytes_AS_STRING(out));
    for (size_t k = 0; k < tris.size(); ++k) {
        dst[3 * k] = tris[k].a;
        dst[3 * k + 1] = tris[k].b;
        dst[3 * k + 2] = tris[k].c;
    }
    return out;
}

PyObject* failure_tuple(const eec::CoreFailure& f) {
    PyObject* where = PyTuple_New(static_cast<Py_ssize_t>(f.where.size()));
    if (!where) return nullptr;
    for (size_t k = 0; k < f.where.size(); ++k) {
        PyObject* v = PyLong_FromLongLong(f.where[k]);
        if (!v) {
            Py_DECREF(where);
            return nullptr;
        }
        PyTuple_SET_ITEM(where, static_cast<Py_ssize_t>(k), v);
    }
    return Py_BuildValue("(iNs)", static_cast<int>(f.status), where, f.what ? f.what : "");
}

// Runs work() (GIL released when release is true), catching everything the core may throw, then
// finish() builds the Python result with the GIL held. Returns that result, a failure tuple, or
// NULL with an exception set.
template <class Work, class Finish>
PyObject* run(bool release, Work work, Finish finish) {
    eec::CoreFailure failure{eec::OK, {}, nullptr};
    bool no_memory = false;
    std::string internal;
    PyThreadState* saved = release ? PyEval_SaveThread() : nullptr;
    try {
        work();
    } catch (const eec::CoreFailure& f) {
        failure = f;
    } catch (const std::bad_alloc&) {
        no_memory = true;
    } catch (const std::exception& e) {
        internal = e.what();
        failure = eec::CoreFailure{eec::INTERNAL, {}, nullptr};
    }
    if (saved) PyEval_RestoreThread(saved);
    if (no_memory) return PyErr_NoMemory();
    if (failure.status == eec::CALLBACK_ERROR) {
        if (!PyErr_Occurred()) PyErr_SetString(PyExc_RuntimeError, "exact callback failed");
        return nullptr;
    }
    if (failure.status != eec::OK) {
        if (!internal.empty()) {
            eec::CoreFailure f{eec::INTERNAL, {}, internal.c_str()};
            return failure_tuple(f);
        }
        return failure_tuple(failure);
    }
    return finish();
}

template <class Work>
PyObject* run_triangles(bool release, Work work) {
    std::vector<eec::Triangle> tris;
    return run(release, [&] { work(tris); }, [&] { return triangles_to_bytes(tris); });
}

PyObject* int64_bytes(const std::int64_t* v, size_t n) {
    return PyBytes_FromStringAndSize(reinterpret_cast<const char*>(v),
                                     static_cast<Py_ssize_t>(n * sizeof(std::int64_t)));
}

PyObject* loops_to_tuple(const eec::BoundaryLoops& loops) {
    std::vector<std::int64_t> ids(loops.points.begin(), loops.points.end());
    PyObject* a = int64_bytes(ids.data(), ids.size());
    PyObject* b = a ? int64_bytes(loops.offsets.data(), loops.offsets.size()) : nullptr;
    if (!b) {
        Py_XDECREF(a);
        return nullptr;
    }
    return Py_BuildValue("(NN)", a, b);
}

bool check_points(const Buffer& xy, Index& n) {
    if (xy.count() % 2) {
        PyErr_SetString(PyExc_ValueError, "points: expected an (n, 2) array");
        return false;
    }
    std::int64_t count = xy.count() / 2;
    if (count > max_points) {
        PyErr_Format(PyExc_ValueError, "too many points for the core (%lld > %lld)",
                     static_cast<long long>(count), static_cast<long long>(max_points));
        return false;
    }
    n = static_cast<Index>(count);
    return true;
}

// Every coordinate of a FloatPoints set must be in the safe domain (shewchuk.hpp).
bool check_safe_domain(const Buffer& xy) {
    const double* v = xy.doubles();
    for (Py_ssize_t k = 0; k < xy.count(); ++k) {
        if (!shewchuk::in_safe_domain(v[k])) {
            PyErr_Format(PyExc_ValueError,
                         "coordinate %zd is outside the float core's safe domain; use the exact path",
                         k);
            return false;
        }
    }
    return true;
}

// Loops as (point ids, offsets), every id checked against n and the offsets against the ids.
bool read_loops(PyObject* ids_obj, PyObject* offsets_obj, Index n, std::vector<Index>& ids,
                std::vector<std::int64_t>& offsets) {
    Buffer ib, ob;
    if (!ib.read(ids_obj, 'q', "loop_points") || !ob.read(offsets_obj, 'q', "loop_offsets"))
        return false;
    const std::int64_t* iv = ib.int64s();
    const std::int64_t* ov = ob.int64s();
    if (ob.count() < 1 || ov[0] != 0 || ov[ob.count() - 1] != ib.count()) {
        PyErr_SetString(PyExc_ValueError, "loop_offsets must start at 0 and end at len(loop_points)");
        return false;
    }
    for (Py_ssize_t k = 1; k < ob.count(); ++k) {
        if (ov[k] < ov[k - 1]) {
            PyErr_SetString(PyExc_ValueError, "loop_offsets must not decrease");
            return false;
        }
    }
    ids.resize(static_cast<size_t>(ib.count()));
    for (Py_ssize_t k = 0; k < ib.count(); ++k) {
        if (iv[k] < 0 || iv[k] >= n) {
            PyErr_Format(PyExc_IndexError, "loop point %zd: id %lld not in [0, %d)", k,
                         static_cast<long long>(iv[k]), static_cast<int>(n));
            return false;
        }
        ids[static_cast<size_t>(k)] = static_cast<Index>(iv[k]);
    }
    offsets.assign(ov, ov + ob.count());
    return true;
}

bool read_triangles(PyObject* obj, Index n, std::vector<eec::Triangle>& tris) {
    Buffer tb;
    if (!tb.read(obj, 'q', "triangles")) return false;
    if (tb.count() % 3) {
        PyErr_SetString(PyExc_ValueError, "triangles: expected an (m, 3) array");
        return false;
    }
    const std::int64_t* v = tb.int64s();
    tris.resize(static_cast<size_t>(tb.count() / 3));
    for (Py_ssize_t k = 0; k < tb.count(); ++k) {
        if (v[k] < 0 || v[k] >= n) {
            PyErr_Format(PyExc_IndexError, "triangle corner %zd: id %lld not in [0, %d)", k,
                         static_cast<long long>(v[k]), static_cast<int>(n));
            return false;
        }
    }
    for (size_t t = 0; t < tris.size(); ++t)
        tris[t] = {static_cast<Index>(v[3 * t]), static_cast<Index>(v[3 * t + 1]),
                   static_cast<Index>(v[3 * t + 2])};
    return true;
}

// Exact point sets: approximations (n, 2) float64 and ranks (n, 2) int64 of the same n.
bool read_exact(PyObject* approx_obj, PyObject* rank_obj, Buffer& ab, Buffer& rb, Index& n) {
    if (!ab.read(approx_obj, 'd', "approx") || !rb.read(rank_obj, 'q', "ranks")) return false;
    if (!check_points(ab, n)) return false;
    if (rb.count() != ab.count()) {
        PyErr_SetString(PyExc_ValueError, "approx and ranks must have the same shape");
        return false;
    }
    return true;
}

// triangulate_loops_f64(xy, loop_points, loop_offsets)
PyObject* triangulate_loops_f64(PyObject*, PyObject* const* args, Py_ssize_t nargs) {
    if (nargs != 3) {
        PyErr_SetString(PyExc_TypeError, "triangulate_loops_f64(xy, loop_points, loop_offsets)");
        return nullptr;
    }
    Buffer xy;
    Index n;
    std::vector<Index> ids;
    std::vector<std::int64_t> offsets;
    if (!xy.read(args[0], 'd', "xy") || !check_points(xy, n) || !check_safe_domain(xy) ||
        !read_loops(args[1], args[2], n, ids, offsets))
        return nullptr;
    eec::FloatPoints pts(xy.doubles(), n);
    return run_triangles(true, [&](std::vector<eec::Triangle>& out) {
        out = eec::triangulate_loops(pts, ids, offsets);
    });
}

// triangulate_loops_exact(approx, ranks, loop_points, loop_offsets, orient_cb, incircle_cb)
PyObject* triangulate_loops_exact(PyObject*, PyObject* const* args, Py_ssize_t nargs) {
    if (nargs != 6) {
        PyErr_SetString(PyExc_TypeError,
                        "triangulate_loops_exact(approx, ranks, loop_points, loop_offsets, orient, incircle)");
        return nullptr;
    }
    Buffer ab, rb;
    Index n;
    std::vector<Index> ids;
    std::vector<std::int64_t> offsets;
    if (!read_exact(args[0], args[1], ab, rb, n) || !read_loops(args[2], args[3], n, ids, offsets))
        return nullptr;
    PythonOracle oracle(args[4], args[5]);
    eec::ExactPoints pts(ab.doubles(), rb.int64s(), n, &oracle);
    return run_triangles(false, [&](std::vector<eec::Triangle>& out) {
        out = eec::triangulate_loops(pts, ids, offsets);
    });
}

// triangulate_loops_monotone_f64(xy, loop_points, loop_offsets): the sweep of monotone.hpp
PyObject* triangulate_loops_monotone_f64(PyObject*, PyObject* const* args, Py_ssize_t nargs) {
    if (nargs != 3) {
        PyErr_SetString(PyExc_TypeError,
                        "triangulate_loops_monotone_f64(xy, loop_points, loop_offsets)");
        return nullptr;
    }
    Buffer xy;
    Index n;
    std::vector<Index> ids;
    std::vector<std::int64_t> offsets;
    if (!xy.read(args[0], 'd', "xy") || !check_points(xy, n) || !check_safe_domain(xy) ||
        !read_loops(args[1], args[2], n, ids, offsets))
        return nullptr;
    eec::FloatPoints pts(xy.doubles(), n);
    return run_triangles(true, [&](std::vector<eec::Triangle>& out) {
        out = eec::triangulate_monotone(pts, ids, offsets);
    });
}

// triangulate_loops_monotone_exact(approx, ranks, loop_points, loop_offsets, orient_cb, incircle_cb)
PyObject* triangulate_loops_monotone_exact(PyObject*, PyObject* const* args, Py_ssize_t nargs) {
    if (nargs != 6) {
        PyErr_SetString(PyExc_TypeError,
                        "triangulate_loops_monotone_exact(approx, ranks, loop_points, loop_offsets, orient, incircle)");
        return nullptr;
    }
    Buffer ab, rb;
    Index n;
    std::vector<Index> ids;
    std::vector<std::int64_t> offsets;
    if (!read_exact(args[0], args[1], ab, rb, n) || !read_loops(args[2], args[3], n, ids, offsets))
        return nullptr;
    PythonOracle oracle(args[4], args[5]);
    eec::ExactPoints pts(ab.doubles(), rb.int64s(), n, &oracle);
    return run_triangles(false, [&](std::vector<eec::Triangle>& out) {
        out = eec::triangulate_monotone(pts, ids, offsets);
    });
}

// refine_f64(xy, triangles)
PyObject* refine_f64(PyObject*, PyObject* const* args, Py_ssize_t nargs) {
    if (nargs != 2) {
        PyErr_SetString(PyExc_TypeError, "refine_f64(xy, triangles)");
        return nullptr;
    }
    Buffer xy;
    Index n;
    std::vector<eec::Triangle> tris;
    if (!xy.read(args[0], 'd', "xy") || !check_points(xy, n) || !check_safe_domain(xy) ||
        !read_triangles(args[1], n, tris))
        return nullptr;
    eec::FloatPoints pts(xy.doubles(), n);
    return run_triangles(true, [&](std::vector<eec::Triangle>& out) {
        eec::refine(pts, tris);
        out.swap(tris);
    });
}

// refine_exact(approx, ranks, triangles, orient_cb, incircle_cb)
PyObject* refine_exact(PyObject*, PyObject* const* args, Py_ssize_t nargs) {
    if (nargs != 5) {
        PyErr_SetString(PyExc_TypeError, "refine_exact(approx, ranks, triangles, orient, incircle)");
        return nullptr;
    }
    Buffer ab, rb;
    Index n;
    std::vector<eec::Triangle> tris;
    if (!read_exact(args[0], args[1], ab, rb, n) || !read_triangles(args[2], n, tris))
        return nullptr;
    PythonOracle oracle(args[3], args[4]);
    eec::ExactPoints pts(ab.doubles(), rb.int64s(), n, &oracle);
    return run_triangles(false, [&](std::vector<eec::Triangle>& out) {
        eec::refine(pts, tris);
        out.swap(tris);
    });
}

// Rings: ring_starts (R + 1) int64 increasing from 0 to n, is_outer (R) uint8, optional area
// signs (R) int8 given as int64 (exact path only; the float path computes them).
struct Rings {
    Buffer starts, outer;
    std::vector<std::int8_t> signs;
    eec::RingInput input{};
    bool read(PyObject* starts_obj, PyObject* outer_obj, PyObject* signs_obj, Index n) {
        if (!starts.read(starts_obj, 'q', "ring_starts") || !outer.read(outer_obj, 'B', "is_outer"))
            return false;
        const std::int64_t* s = starts.int64s();
        Py_ssize_t r = starts.count() - 1;
        if (r < 0 || s[0] != 0 || s[r] != n || outer.count() != r) {
            PyErr_SetString(PyExc_ValueError,
                            "ring_starts must run from 0 to n with one is_outer flag per ring");
            return false;
        }
        for (Py_ssize_t k = 1; k <= r; ++k) {
            if (s[k] < s[k - 1]) {
                PyErr_SetString(PyExc_ValueError, "ring_starts must not decrease");
                return false;
            }
        }
        if (signs_obj && signs_obj != Py_None) {
            Buffer sb;
            if (!sb.read(signs_obj, 'q', "area_signs")) return false;
            if (sb.count() != r) {
                PyErr_SetString(PyExc_ValueError, "one area sign per ring");
                return false;
            }
            signs.resize(static_cast<size_t>(r));
            for (Py_ssize_t k = 0; k < r; ++k) {
                std::int64_t v = sb.int64s()[k];
                signs[static_cast<size_t>(k)] = static_cast<std::int8_t>((v > 0) - (v < 0));
            }
        }
        input = eec::RingInput{s, static_cast<Index>(r), outer.bytes(),
                               signs.empty() ? nullptr : signs.data()};
        return true;
    }
};

// boundary_f64(xy, ring_starts, is_outer) -> (loop_points, loop_offsets) as int64 bytes
PyObject* boundary_f64(PyObject*, PyObject* const* args, Py_ssize_t nargs) {
    if (nargs != 3) {
        PyErr_SetString(PyExc_TypeError, "boundary_f64(xy, ring_starts, is_outer)");
        return nullptr;
    }
    Buffer xy;
    Index n;
    Rings rings;
    if (!xy.read(args[0], 'd', "xy") || !check_points(xy, n) || !check_safe_domain(xy) ||
        !rings.read(args[1], args[2], nullptr, n))
        return nullptr;
    eec::FloatPoints pts(xy.doubles(), n);
    eec::BoundaryLoops loops;
    return run(true, [&] { loops = eec::build_boundary(pts, rings.input); },
               [&] { return loops_to_tuple(loops); });
}

// The method of the last stage: 0 ear clipping (loops.hpp), 1 the monotone sweep (monotone.hpp),
// 2 "auto", which is the sweep: it measured faster than ear clipping on every benchmark family
// and size (ARCHITECTURE.md, "Choosing the method").
enum Method : int { EARCLIP = 0, MONOTONE = 1, AUTO = 2 };

bool read_method(PyObject* const* args, Py_ssize_t nargs, Py_ssize_t at, int& method) {
    method = AUTO;
    if (nargs <= at) return true;
    long m = PyLong_AsLong(args[at]);
    if (m == -1 && PyErr_Occurred()) return false;
    if (m < 0 || m > 2) {
        PyErr_SetString(PyExc_ValueError, "method must be 0 (earclip), 1 (monotone) or 2 (auto)");
        return false;
    }
    method = static_cast<int>(m);
    return true;
}

template <class P>
std::vector<eec::Triangle> triangulate_by(const P& pts, const eec::BoundaryLoops& loops, int method) {
    if (method == EARCLIP) return eec::triangulate_loops(pts, loops.points, loops.offsets);
    return eec::triangulate_monotone(pts, loops.points, loops.offsets);
}

// triangulate_f64(xy, ring_starts, is_outer[, method]): the whole strict pipeline on float64 points
PyObject* triangulate_f64(PyObject*, PyObject* const* args, Py_ssize_t nargs) {
    if (nargs != 3 && nargs != 4) {
        PyErr_SetString(PyExc_TypeError, "triangulate_f64(xy, ring_starts, is_outer[, method])");
        return nullptr;
    }
    Buffer xy;
    Index n;
    Rings rings;
    int method;
    if (!xy.read(args[0], 'd', "xy") || !check_points(xy, n) ||
        !rings.read(args[1], args[2], nullptr, n) || !read_method(args, nargs, 3, method))
        return nullptr;
    for (Py_ssize_t k = 0; k < xy.count(); ++k)  // outside the safe domain: the caller goes exact
        if (!shewchuk::in_safe_domain(xy.doubles()[k]))
            return failure_tuple(eec::CoreFailure{eec::OUT_OF_DOMAIN, {k / 2}, "outside the safe domain"});
    eec::FloatPoints pts(xy.doubles(), n);
    return run_triangles(true, [&](std::vector<eec::Triangle>& out) {
        out = triangulate_by(pts, eec::build_boundary(pts, rings.input), method);
    });
}

// triangulate_exact(approx, ranks, ring_starts, is_outer, area_signs, orient_cb, incircle_cb
//                   [, method])
PyObject* triangulate_exact(PyObject*, PyObject* const* args, Py_ssize_t nargs) {
    if (nargs != 7 && nargs != 8) {
        PyErr_SetString(PyExc_TypeError,
                        "triangulate_exact(approx, ranks, ring_starts, is_outer, area_signs, orient, incircle[, method])");
        return nullptr;
    }
    Buffer ab, rb;
    Index n;
    Rings rings;
    int method;
    if (!read_exact(args[0], args[1], ab, rb, n) || !rings.read(args[2], args[3], args[4], n) ||
        !read_method(args, nargs, 7, method))
        return nullptr;
    PythonOracle oracle(args[5], args[6]);
    eec::ExactPoints pts(ab.doubles(), rb.int64s(), n, &oracle);
    return run_triangles(false, [&](std::vector<eec::Triangle>& out) {
        out = triangulate_by(pts, eec::build_boundary(pts, rings.input), method);
    });
}

// boundary_exact(approx, ranks, ring_starts, is_outer, area_signs, orient_cb, incircle_cb)
PyObject* boundary_exact(PyObject*, PyObject* const* args, Py_ssize_t nargs) {
    if (nargs != 7) {
        PyErr_SetString(PyExc_TypeError,
                        "boundary_exact(approx, ranks, ring_starts, is_outer, area_signs, orient, incircle)");
        return nullptr;
    }
    Buffer ab, rb;
    Index n;
    Rings rings;
    if (!read_exact(args[0], args[1], ab, rb, n) || !rings.read(args[2], args[3], args[4], n))
        return nullptr;
    PythonOracle oracle(args[5], args[6]);
    eec::ExactPoints pts(ab.doubles(), rb.int64s(), n, &oracle);
    eec::BoundaryLoops loops;
    return run(false, [&] { loops = eec::build_boundary(pts, rings.input); },
               [&] { return loops_to_tuple(loops); });
}

// One polygon of a batch through the strict pipeline; false when it is not handled natively
// (outside the safe domain, not well formed, anything the caller must look at polygon by
// polygon), in which case the caller runs `triangulate` on it for the exact result or error.
bool triangulate_one(const double* xy, std::int64_t n, const std::int64_t* ring_starts,
                     Index ring_count, int method, std::vector<eec::Triangle>& out) {
    for (std::int64_t k = 0; k < 2 * n; ++k)
        if (!shewchuk::in_safe_domain(xy[k])) return false;
    std::vector<std::uint8_t> outer(static_cast<size_t>(ring_count), 0);
    if (ring_count > 0) outer[0] = 1;
    eec::RingInput in{ring_starts, ring_count, outer.data(), nullptr};
    eec::FloatPoints pts(xy, static_cast<Index>(n));
    try {
        out = triangulate_by(pts, eec::build_boundary(pts, in), method);
    } catch (const eec::CoreFailure&) {
        out.clear();
        return false;
    }
    return true;
}

// triangulate_many_f64(coords, ring_offsets, polygon_offsets, threads)
//   -> (triangles, triangle_offsets, status): int64 triples local to each polygon's vertex block,
//      int64 (P + 1), int8 (P) with 0 = triangulated, 1 = not handled natively.
PyObject* triangulate_many_f64(PyObject*, PyObject* const* args, Py_ssize_t nargs) {
    if (nargs != 4 && nargs != 5) {
        PyErr_SetString(PyExc_TypeError,
                        "triangulate_many_f64(coords, ring_offsets, polygon_offsets, threads[, method])");
        return nullptr;
    }
    Buffer xy, rb, pb;
    int method;
    if (!xy.read(args[0], 'd', "coords") || !rb.read(args[1], 'q', "ring_offsets") ||
        !pb.read(args[2], 'q', "polygon_offsets") || !read_method(args, nargs, 4, method))
        return nullptr;
    long threads = PyLong_AsLong(args[3]);
    if (threads == -1 && PyErr_Occurred()) return nullptr;
    if (threads < 1) threads = 1;
    if (xy.count() % 2) {
        PyErr_SetString(PyExc_ValueError, "coords: expected an (n, 2) array");
        return nullptr;
    }
    const std::int64_t n = xy.count() / 2;
    const std::int64_t* ro = rb.int64s();
    const std::int64_t* po = pb.int64s();
    const Py_ssize_t R = rb.count() - 1, P = pb.count() - 1;
    if (R < 0 || P < 0 || ro[0] != 0 || ro[R] != n || po[0] != 0 || po[P] != R) {
        PyErr_SetString(PyExc_ValueError,
                        "ring_offsets must run from 0 to len(coords) and polygon_offsets from 0 to the ring count");
        return nullptr;
    }
    for (Py_ssize_t k = 1; k <= R; ++k)
        if (ro[k] < ro[k - 1]) {
            PyErr_SetString(PyExc_ValueError, "ring_offsets must not decrease");
            return nullptr;
        }
    for (Py_ssize_t k = 1; k <= P; ++k)
        if (po[k] < po[k - 1]) {
            PyErr_SetString(PyExc_ValueError, "polygon_offsets must not decrease");
            return nullptr;
        }
    for (Py_ssize_t p = 0; p < P; ++p)
        if (ro[po[p + 1]] - ro[po[p]] > max_points) {
            PyErr_SetString(PyExc_ValueError, "a polygon has too many vertices for the core");
            return nullptr;
        }
    std::vector<std::vector<eec::Triangle>> results(static_cast<size_t>(P));
    std::vector<std::int8_t> status(static_cast<size_t>(P), 0);
    bool no_memory = false;
    auto work = [&](std::atomic<Py_ssize_t>& next, std::atomic<bool>& oom) {
        std::vector<std::int64_t> starts;
        constexpr Py_ssize_t chunk = 16;
        for (;;) {
            Py_ssize_t first = next.fetch_add(chunk);
            if (first >= P) return;
            Py_ssize_t last = std::min<Py_ssize_t>(first + chunk, P);
            for (Py_ssize_t p = first; p < last; ++p) {
                try {
                    std::int64_t base = ro[po[p]];
                    starts.clear();
                    for (std::int64_t r = po[p]; r <= po[p + 1]; ++r) starts.push_back(ro[r] - base);
                    bool ok = triangulate_one(xy.doubles() + 2 * base, ro[po[p + 1]] - base,
                                              starts.data(),
                                              static_cast<Index>(po[p + 1] - po[p]), method,
                                              results[static_cast<size_t>(p)]);
                    status[static_cast<size_t>(p)] = ok ? 0 : 1;
                } catch (const std::bad_alloc&) {
                    oom = true;
                    status[static_cast<size_t>(p)] = 1;
                } catch (...) {
                    status[static_cast<size_t>(p)] = 1;
                }
            }
        }
    };
    PyThreadState* saved = PyEval_SaveThread();
    {
        std::atomic<Py_ssize_t> next{0};
        std::atomic<bool> oom{false};
        std::vector<std::thread> pool;
        long extra = std::min<long>(threads, std::max<Py_ssize_t>(P / 16, 1)) - 1;
        try {
            for (long t = 0; t < extra; ++t) pool.emplace_back(work, std::ref(next), std::ref(oom));
        } catch (...) {
            // fewer threads than asked: the calling thread does the rest
        }
        work(next, oom);
        for (auto& t : pool) t.join();
        no_memory = oom;
    }
    PyEval_RestoreThread(saved);
    if (no_memory) return PyErr_NoMemory();
    std::vector<std::int64_t> offsets(static_cast<size_t>(P) + 1, 0);
    for (Py_ssize_t p = 0; p < P; ++p)
        offsets[p + 1] = offsets[p] + static_cast<std::int64_t>(results[p].size());
    PyObject* tri = PyBytes_FromStringAndSize(nullptr, static_cast<Py_ssize_t>(offsets[P] * 24));
    if (!tri) return nullptr;
    auto* dst = reinterpret_cast<std::int64_t*>(PyBytes_AS_STRING(tri));
    for (Py_ssize_t p = 0; p < P; ++p) {
        for (const eec::Triangle& t : results[p]) {
            *dst++ = t.a;
            *dst++ = t.b;
            *dst++ = t.c;
        }
        std::vector<eec::Triangle>().swap(results[p]);
    }
    PyObject* off = int64_bytes(offsets.data(), offsets.size());
    PyObject* st = off ? PyBytes_FromStringAndSize(reinterpret_cast<const char*>(status.data()),
                                                   static_cast<Py_ssize_t>(status.size()))
                       : nullptr;
    if (!st) {
        Py_DECREF(tri);
        Py_XDECREF(off);
        return nullptr;
    }
    return Py_BuildValue("(NNN)", tri, off, st);
}

#define FASTCALL(f) reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)(void)>(f))

PyMethodDef methods[] = {
    {"triangulate_loops_f64", FASTCALL(triangulate_loops_f64), METH_FASTCALL,
     "triangulate_loops_f64(xy, loop_points, loop_offsets) -> bytes | (status, where, message)"},
    {"triangulate_loops_exact", FASTCALL(triangulate_loops_exact), METH_FASTCALL,
     "triangulate_loops_exact(approx, ranks, loop_points, loop_offsets, orient, incircle)"},
    {"triangulate_loops_monotone_f64", FASTCALL(triangulate_loops_monotone_f64), METH_FASTCALL,
     "triangulate_loops_monotone_f64(xy, loop_points, loop_offsets) -> bytes | (status, where, message)"},
    {"triangulate_loops_monotone_exact", FASTCALL(triangulate_loops_monotone_exact), METH_FASTCALL,
     "triangulate_loops_monotone_exact(approx, ranks, loop_points, loop_offsets, orient, incircle)"},
    {"refine_f64", FASTCALL(refine_f64), METH_FASTCALL,
     "refine_f64(xy, triangles) -> bytes | (status, where, message)"},
    {"refine_exact", FASTCALL(refine_exact), METH_FASTCALL,
     "refine_exact(approx, ranks, triangles, orient, incircle)"},
    {"boundary_f64", FASTCALL(boundary_f64), METH_FASTCALL,
     "boundary_f64(xy, ring_starts, is_outer) -> (loop_points, loop_offsets) | (status, where, message)"},
    {"boundary_exact", FASTCALL(boundary_exact), METH_FASTCALL,
     "boundary_exact(approx, ranks, ring_starts, is_outer, area_signs, orient, incircle)"},
    {"triangulate_f64", FASTCALL(triangulate_f64), METH_FASTCALL,
     "triangulate_f64(xy, ring_starts, is_outer) -> bytes | (status, where, message)"},
    {"triangulate_exact", FASTCALL(triangulate_exact), METH_FASTCALL,
     "triangulate_exact(approx, ranks, ring_starts, is_outer, area_signs, orient, incircle)"},
    {"triangulate_many_f64", FASTCALL(triangulate_many_f64), METH_FASTCALL,
     "triangulate_many_f64(coords, ring_offsets, polygon_offsets, threads) -> (triangles, triangle_offsets, status)"},
    {nullptr, nullptr, 0, nullptr}};

PyModuleDef module_def = {PyModuleDef_HEAD_INIT, "_core",
                          "The compiled triangulator core (see earclip_exact/triangulator/core.py).",
                          0, methods, nullptr, nullptr, nullptr, nullptr};

}  // namespace

PyMODINIT_FUNC PyInit__core(void) { return PyModule_Create(&module_def); }
