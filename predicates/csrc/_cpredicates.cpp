// predicates._cpredicates: scalar orient2d and incircle for Python floats, compiled.
//
// The binding is thin: three (or four) points given as tuples or lists of two Python floats whose
// coordinates lie in Shewchuk's safe domain (see shewchuk.hpp) are decided here; anything else
// (ints, Fractions, numpy scalars, huge or tiny values, bad input) goes to the exact Python
// implementation registered by `_setup`, which also raises the typed errors. The result is one
// of the three `Sign` members, also registered by `_setup` (module state, set once at import).
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include "shewchuk.hpp"

namespace {

struct State {
    PyObject* signs[3];  // NEGATIVE, ZERO, POSITIVE
    PyObject* orient_fallback;
    PyObject* incircle_fallback;
};

State* state_of(PyObject* module) { return static_cast<State*>(PyModule_GetState(module)); }

// The two coordinates of a point given as a tuple or list of two exact Python floats in the
// safe domain; false otherwise (no exception set).
inline bool read_point(PyObject* p, double& x, double& y) {
    PyObject *ox, *oy;
    if (PyTuple_CheckExact(p)) {
        if (PyTuple_GET_SIZE(p) != 2) return false;
        ox = PyTuple_GET_ITEM(p, 0);
        oy = PyTuple_GET_ITEM(p, 1);
    } else if (PyList_CheckExact(p)) {
        if (PyList_GET_SIZE(p) != 2) return false;
        ox = PyList_GET_ITEM(p, 0);
        oy = PyList_GET_ITEM(p, 1);
    } else {
        return false;
    }
    if (!PyFloat_CheckExact(ox) || !PyFloat_CheckExact(oy)) return false;
    x = PyFloat_AS_DOUBLE(ox);
    y = PyFloat_AS_DOUBLE(oy);
    return shewchuk::in_safe_domain(x) && shewchuk::in_safe_domain(y);
}

PyObject* sign_object(State* st, int s) {
    PyObject* r = st->signs[s + 1];
    Py_INCREF(r);
    return r;
}

PyObject* orient2d(PyObject* module, PyObject* const* args, Py_ssize_t nargs) {
    State* st = state_of(module);
    double ax, ay, bx, by, cx, cy;
    if (nargs == 3 && st->orient_fallback && read_point(args[0], ax, ay) &&
        read_point(args[1], bx, by) && read_point(args[2], cx, cy)) {
        return sign_object(st, shewchuk::orient2d(ax, ay, bx, by, cx, cy));
    }
    if (!st->orient_fallback) {
        PyErr_SetString(PyExc_RuntimeError, "predicates._cpredicates._setup was not called");
        return nullptr;
    }
    return PyObject_Vectorcall(st->orient_fallback, args, nargs, nullptr);
}

PyObject* incircle(PyObject* module, PyObject* const* args, Py_ssize_t nargs) {
    State* st = state_of(module);
    double ax, ay, bx, by, cx, cy, dx, dy;
    if (nargs == 4 && st->incircle_fallback && read_point(args[0], ax, ay) &&
        read_point(args[1], bx, by) && read_point(args[2], cx, cy) && read_point(args[3], dx, dy)) {
        return sign_object(st, shewchuk::incircle(ax, ay, bx, by, cx, cy, dx, dy));
    }
    if (!st->incircle_fallback) {
        PyErr_SetString(PyExc_RuntimeError, "predicates._cpredicates._setup was not called");
        return nullptr;
    }
    return PyObject_Vectorcall(st->incircle_fallback, args, nargs, nullptr);
}

PyObject* setup(PyObject* module, PyObject* args) {
    State* st = state_of(module);
    PyObject *neg, *zero, *pos, *of, *icf;
    if (!PyArg_ParseTuple(args, "OOOOO", &neg, &zero, &pos, &of, &icf)) return nullptr;
    PyObject* fresh[5] = {neg, zero, pos, of, icf};
    PyObject** slots[5] = {&st->signs[0], &st->signs[1], &st->signs[2], &st->orient_fallback,
                           &st->incircle_fallback};
    for (int i = 0; i < 5; ++i) {
        Py_INCREF(fresh[i]);
        Py_XSETREF(*slots[i], fresh[i]);
    }
    Py_RETURN_NONE;
}

int traverse(PyObject* module, visitproc visit, void* arg) {
    State* st = state_of(module);
    for (PyObject* o : st->signs) Py_VISIT(o);
    Py_VISIT(st->orient_fallback);
    Py_VISIT(st->incircle_fallback);
    return 0;
}

int clear(PyObject* module) {
    State* st = state_of(module);
    for (PyObject*& o : st->signs) Py_CLEAR(o);
    Py_CLEAR(st->orient_fallback);
    Py_CLEAR(st->incircle_fallback);
    return 0;
}

PyDoc_STRVAR(orient2d_doc,
             "orient2d(a, b, c) -> Sign\n\n"
             "POSITIVE when a, b, c turn counter-clockwise (y up), NEGATIVE when clockwise, ZERO\n"
             "when collinear; exact for every finite real coordinate. Compiled fast path for\n"
             "Python floats (Shewchuk's filter, then exact expansions); see predicates.core.");
PyDoc_STRVAR(incircle_doc,
             "incircle(a, b, c, d) -> Sign\n\n"
             "POSITIVE when d lies strictly inside the circle through a, b, c (counter-clockwise),\n"
             "NEGATIVE outside, ZERO when cocircular; exact. Compiled fast path for Python floats.");

PyMethodDef methods[] = {
    {"orient2d", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)(void)>(orient2d)),
     METH_FASTCALL, orient2d_doc},
    {"incircle", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)(void)>(incircle)),
     METH_FASTCALL, incircle_doc},
    {"_setup", setup, METH_VARARGS,
     "_setup(NEGATIVE, ZERO, POSITIVE, orient_fallback, incircle_fallback): called once at import"},
    {nullptr, nullptr, 0, nullptr}};

PyModuleDef module_def = {PyModuleDef_HEAD_INIT,
                          "_cpredicates",
                          "Compiled scalar orient2d and incircle (Shewchuk) for Python floats.",
                          sizeof(State),
                          methods,
                          nullptr,
                          traverse,
                          clear,
                          nullptr};

}  // namespace

PyMODINIT_FUNC PyInit__cpredicates(void) {
    PyObject* m = PyModule_Create(&module_def);
    if (m) {
        State* st = state_of(m);
        st->signs[0] = st->signs[1] = st->signs[2] = nullptr;
        st->orient_fallback = st->incircle_fallback = nullptr;
    }
    return m;
}
