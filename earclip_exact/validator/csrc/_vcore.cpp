// earclip_exact.validator._vcore: the binding of the validator's compiled fast path.
//
// Thin on purpose: it reads buffers (numpy arrays) once, checks every offset and range that
// comes from the caller before any work, releases the GIL around the work, and returns one
// status byte per polygon (evc::Status in certify.hpp). Nothing here decides geometry; corner
// indices are checked inside certify_polygon, before they are used.
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <cstdint>
#include <cstring>
#include <new>
#include <vector>

#include "certify.hpp"

namespace {

// A read-only C-contiguous buffer of one element type, released on scope exit.
struct Buffer {
    Py_buffer view{};
    bool held = false;
    ~Buffer() {
        if (held) PyBuffer_Release(&view);
    }
    // kind: 'd' float64, 'q' int64. False with an exception set on mismatch.
    bool read(PyObject* obj, char kind, const char* name) {
        if (PyObject_GetBuffer(obj, &view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) != 0) return false;
        held = true;
        const char* f = view.format ? view.format : "B";
        if (*f == '<' || *f == '=' || *f == '@') ++f;
        bool ok = kind == 'd' ? (std::strcmp(f, "d") == 0 && view.itemsize == 8)
                              : ((std::strcmp(f, "q") == 0 || std::strcmp(f, "l") == 0) && view.itemsize == 8);
        if (!ok) {
            PyErr_Format(PyExc_TypeError, "%s: expected a contiguous buffer of %s, got format '%s'", name,
                         kind == 'd' ? "float64" : "int64", f);
            return false;
        }
        return true;
    }
    Py_ssize_t count() const { return view.len / view.itemsize; }
    const double* doubles() const { return static_cast<const double*>(view.buf); }
    const std::int64_t* int64s() const { return static_cast<const std::int64_t*>(view.buf); }
};

bool fail(const char* message) {
    PyErr_SetString(PyExc_ValueError, message);
    return false;
}

// offsets[0..len) non-decreasing, first >= lo, last <= hi.
bool check_offsets(const Buffer& b, Py_ssize_t len, std::int64_t lo, std::int64_t hi, const char* message) {
    if (b.count() != len) return fail(message);
    const std::int64_t* v = b.int64s();
    for (Py_ssize_t k = 0; k < len; ++k) {
        if (v[k] < lo || v[k] > hi || (k && v[k] < v[k - 1])) return fail(message);
    }
    return true;
}

PyDoc_STRVAR(certify_doc,
             "certify(xy, point_offsets, input_ends, ring_ends, polygon_rings, triangles,\n"
             "        triangle_offsets, corner_lo, corner_hi) -> (status, t_junctions, missing)\n\n"
             "status: one byte per polygon p (0: proven valid; else why not proven); for proven\n"
             "polygons, t_junctions: int64 (polygon, triangle edge 3t+k, input row) triples and\n"
             "missing: int64 (polygon, row) pairs of unused input vertices on the boundary (bytes).\n"
             "xy: float64 (2K,) rows; polygon p owns rows [point_offsets[p], point_offsets[p+1]), of\n"
             "which [point_offsets[p], input_ends[p]) are ring vertices; its rings r are\n"
             "polygon_rings[p]..polygon_rings[p+1], laid end to end from row point_offsets[p],\n"
             "ring r ending at row ring_ends[r] (at most input_ends[p]);\n"
             "its triangles are rows triangle_offsets[p]..triangle_offsets[p+1] of the int64 (3M,)\n"
             "triangles, a corner c meaning row corner_lo[p] + c, valid when\n"
             "0 <= c < corner_hi[p] - corner_lo[p]. All int64 arrays; checked here.");

PyObject* certify(PyObject*, PyObject* const* args, Py_ssize_t nargs) {
    if (nargs != 9) {
        PyErr_SetString(PyExc_TypeError, "certify takes 9 arrays");
        return nullptr;
    }
    Buffer xy, point_offsets, input_ends, ring_ends, polygon_rings, tri, tri_offsets, corner_lo, corner_hi;
    if (!xy.read(args[0], 'd', "xy") || !point_offsets.read(args[1], 'q', "point_offsets") ||
        !input_ends.read(args[2], 'q', "input_ends") || !ring_ends.read(args[3], 'q', "ring_ends") ||
        !polygon_rings.read(args[4], 'q', "polygon_rings") || !tri.read(args[5], 'q', "triangles") ||
        !tri_offsets.read(args[6], 'q', "triangle_offsets") || !corner_lo.read(args[7], 'q', "corner_lo") ||
        !corner_hi.read(args[8], 'q', "corner_hi"))
        return nullptr;
    if (xy.count() % 2 || tri.count() % 3) {
        PyErr_SetString(PyExc_ValueError, "xy must hold (x, y) rows and triangles corner triples");
        return nullptr;
    }
    const std::int64_t rows = xy.count() / 2, n_tri = tri.count() / 3;
    const Py_ssize_t n_poly = point_offsets.count() - 1;
    if (n_poly < 0 || !check_offsets(point_offsets, n_poly + 1, 0, rows, "point_offsets out of range") ||
        !check_offsets(tri_offsets, n_poly + 1, 0, n_tri, "triangle_offsets out of range") ||
        !check_offsets(polygon_rings, n_poly + 1, 0, ring_ends.count(), "polygon_rings out of range") ||
        input_ends.count() != n_poly || corner_lo.count() != n_poly || corner_hi.count() != n_poly)
        return nullptr;
    const std::int64_t *po = point_offsets.int64s(), *ie = input_ends.int64s(), *re = ring_ends.int64s(),
                       *pr = polygon_rings.int64s(), *to = tri_offsets.int64s(), *lo = corner_lo.int64s(),
                       *hi = corner_hi.int64s();
    for (Py_ssize_t p = 0; p < n_poly; ++p) {
        // every range of polygon p inside its own rows: input rows, then the corner rows
        bool ok = po[p] <= ie[p] && ie[p] <= po[p + 1] && po[p] <= lo[p] && lo[p] <= hi[p] && hi[p] <= po[p + 1];
        std::int64_t last = po[p];  // rings end to end, inside the input rows
        for (std::int64_t r = pr[p]; ok && r < pr[p + 1]; ++r) {
            ok = last <= re[r] && re[r] <= ie[p];
            last = re[r];
        }
        if (!ok) {
            PyErr_Format(PyExc_ValueError, "polygon %zd: ranges outside its rows", p);
            return nullptr;
        }
    }
    std::vector<char> status(static_cast<size_t>(n_poly), 0);
    std::vector<std::int64_t> tj, missing;  // (polygon, edge, row) and (polygon, row), flat
    bool no_memory = false;
    Py_BEGIN_ALLOW_THREADS
    try {
        std::vector<std::pair<std::int64_t, std::int64_t>> tj_one;
        std::vector<std::int64_t> missing_one, ring_offsets;
        for (Py_ssize_t p = 0; p < n_poly; ++p) {
            ring_offsets.assign(1, po[p]);
            ring_offsets.insert(ring_offsets.end(), re + pr[p], re + pr[p + 1]);
            evc::PolygonView view{xy.doubles() + 2 * po[p], po[p + 1] - po[p], ie[p] - po[p],
                                  ring_offsets.data(), pr[p + 1] - pr[p], po[p],
                                  tri.int64s() + 3 * to[p], to[p + 1] - to[p], lo[p] - po[p], hi[p] - po[p]};
            tj_one.clear();
            missing_one.clear();
            status[static_cast<size_t>(p)] = static_cast<char>(evc::certify_polygon(view, tj_one, missing_one));
            for (auto& er : tj_one) tj.insert(tj.end(), {p, er.first, er.second});
            for (std::int64_t row : missing_one) missing.insert(missing.end(), {p, row});
        }
    } catch (const std::bad_alloc&) {
        no_memory = true;
    }
    Py_END_ALLOW_THREADS
    if (no_memory) return PyErr_NoMemory();
    static const char nothing[1] = {0};  // y# turns a null pointer into None
    auto bytes_of = [](const void* data, size_t len) { return len ? static_cast<const char*>(data) : nothing; };
    return Py_BuildValue("(y#y#y#)", bytes_of(status.data(), status.size()), static_cast<Py_ssize_t>(status.size()),
                         bytes_of(tj.data(), tj.size()), static_cast<Py_ssize_t>(tj.size() * 8),
                         bytes_of(missing.data(), missing.size()), static_cast<Py_ssize_t>(missing.size() * 8));
}

PyMethodDef methods[] = {
    {"certify", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)(void)>(certify)), METH_FASTCALL,
     certify_doc},
    {nullptr, nullptr, 0, nullptr}};

PyModuleDef module_def = {PyModuleDef_HEAD_INIT, "_vcore",
                          "The validator's compiled fast path (shares only the predicates).", 0, methods,
                          nullptr, nullptr, nullptr, nullptr};

}  // namespace

PyMODINIT_FUNC PyInit__vcore(void) { return PyModule_Create(&module_def); }
