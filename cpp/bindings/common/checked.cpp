#include "checked.hpp"

#include <structmember.h>

#include <cstddef>

namespace rvc::bindings {
namespace {

struct Checked {
  PyObject_HEAD PyObject* function;
  PyObject* handler;  // handler(function, keyword names): raises a clearer TypeError, or returns
  PyObject* dict;
  vectorcallfunc vectorcall;
};

PyObject* checked_call(PyObject* self, PyObject* const* args, size_t nargsf, PyObject* kwnames) {
  auto* c = reinterpret_cast<Checked*>(self);
  if (!c->function) {
    PyErr_SetString(PyExc_TypeError, "the wrapped function was cleared");
    return nullptr;
  }
  PyObject* result = PyObject_Vectorcall(c->function, args, nargsf, kwnames);
  if (result || !kwnames || !PyErr_ExceptionMatches(PyExc_TypeError)) return result;
  PyObject *type, *value, *traceback;
  PyErr_Fetch(&type, &value, &traceback);
  PyObject* explained = PyObject_CallFunctionObjArgs(c->handler, c->function, kwnames, nullptr);
  if (!explained) {  // the handler raised its clearer error
    Py_XDECREF(type);
    Py_XDECREF(value);
    Py_XDECREF(traceback);
    return nullptr;
  }
  Py_DECREF(explained);
  PyErr_Restore(type, value, traceback);
  return nullptr;
}

void checked_dealloc(PyObject* self) {
  auto* c = reinterpret_cast<Checked*>(self);
  PyObject_GC_UnTrack(self);
  Py_CLEAR(c->function);
  Py_CLEAR(c->handler);
  Py_CLEAR(c->dict);
  PyTypeObject* type = Py_TYPE(self);
  type->tp_free(self);
  Py_DECREF(type);  // instances of a heap type hold a reference to it
}

int checked_traverse(PyObject* self, visitproc visit, void* arg) {
  auto* c = reinterpret_cast<Checked*>(self);
  Py_VISIT(Py_TYPE(self));  // instances of a heap type visit it
  Py_VISIT(c->function);
  Py_VISIT(c->handler);
  Py_VISIT(c->dict);
  return 0;
}

int checked_clear(PyObject* self) {
  auto* c = reinterpret_cast<Checked*>(self);
  Py_CLEAR(c->function);
  Py_CLEAR(c->handler);
  Py_CLEAR(c->dict);
  return 0;
}

PyMemberDef checked_members[] = {
    {const_cast<char*>("__dictoffset__"), T_PYSSIZET, offsetof(Checked, dict), READONLY, nullptr},
    {const_cast<char*>("__vectorcalloffset__"), T_PYSSIZET, offsetof(Checked, vectorcall), READONLY, nullptr},
    {nullptr, 0, 0, 0, nullptr}};

PyObject* checked_repr(PyObject* self) {
  PyObject* name = PyObject_GetAttrString(self, "__name__");
  if (!name) {
    PyErr_Clear();
    return PyUnicode_FromString("<rvc function>");
  }
  PyObject* r = PyUnicode_FromFormat("<rvc function %S>", name);
  Py_DECREF(name);
  return r;
}

// Pickled by reference, as functions are: the name under which the module that made the
// wrapper (its __module__) exports it. pickle checks that the name finds this object.
PyObject* checked_reduce(PyObject* self, PyObject*) { return PyObject_GetAttrString(self, "__qualname__"); }

PyMethodDef checked_methods[] = {
    {"__reduce__", checked_reduce, METH_NOARGS, "The wrapper's qualified name: pickled by reference."},
    {nullptr, nullptr, 0, nullptr}};

PyGetSetDef checked_getset[] = {
    {const_cast<char*>("__dict__"), PyObject_GenericGetDict, PyObject_GenericSetDict, nullptr, nullptr},
    {nullptr, nullptr, nullptr, nullptr, nullptr}};

PyType_Slot checked_slots[] = {{Py_tp_dealloc, reinterpret_cast<void*>(checked_dealloc)},
                               {Py_tp_traverse, reinterpret_cast<void*>(checked_traverse)},
                               {Py_tp_clear, reinterpret_cast<void*>(checked_clear)},
                               {Py_tp_call, reinterpret_cast<void*>(PyVectorcall_Call)},
                               {Py_tp_members, checked_members},
                               {Py_tp_methods, checked_methods},
                               {Py_tp_getset, checked_getset},
                               {Py_tp_repr, reinterpret_cast<void*>(checked_repr)},
                               {0, nullptr}};

PyType_Spec checked_spec = {"rvc.CheckedFunction", sizeof(Checked), 0,
                            Py_TPFLAGS_DEFAULT | Py_TPFLAGS_HAVE_GC | Py_TPFLAGS_HAVE_VECTORCALL, checked_slots};

}  // namespace

void add_checked(pybind11::module_& m) {
  static PyObject* type = PyType_FromSpec(&checked_spec);
  if (!type) throw pybind11::error_already_set();
  m.def(
      "_checked",
      [](pybind11::function function, pybind11::function handler) {
        PyObject* dict = PyDict_New();
        if (!dict) throw pybind11::error_already_set();
        auto* c = PyObject_GC_New(Checked, reinterpret_cast<PyTypeObject*>(type));
        if (!c) {
          Py_DECREF(dict);
          throw pybind11::error_already_set();
        }
        c->function = function.release().ptr();
        c->handler = handler.release().ptr();
        c->dict = dict;
        c->vectorcall = checked_call;
        PyObject_GC_Track(reinterpret_cast<PyObject*>(c));
        return pybind11::reinterpret_steal<pybind11::function>(reinterpret_cast<PyObject*>(c));
      },
      pybind11::arg("function"), pybind11::arg("handler"),
      "function, forwarded without a Python frame; a TypeError of a call with keywords goes through\n"
      "handler(function, keyword_names) first, which may raise a clearer one.");
}

}  // namespace rvc::bindings
