// Argument conversion shared by every binding.
//
// Bound functions declare what they accept with the typed argument wrappers below, so the
// generated stubs and the docstrings' first lines carry real types (numpy.typing.ArrayLike,
// float, typing.Literal[...]), while the conversion itself happens in the body, where a bad
// value raises rvc.InvalidInputError naming the argument (not pybind11's TypeError listing
// the signature). Outputs are numpy arrays of a fixed dtype.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "rvc/error.hpp"

namespace rvc::bindings {

namespace py = pybind11;

// The argument wrappers own a reference to what they were given: pybind11 may hand a caster
// a temporary (an item of a sequence it converts, say), which must outlive the call.

/// Anything numpy can turn into an array; converted by the as_* helpers below.
struct ArrayLike {
  py::object h;
};

/// A real number (a Python float or int, a numpy scalar or a one-element array).
struct Number {
  py::object h;
};

/// An integer (a Python int or a numpy integer), range-checked in the body by as_int, so
/// that a value out of range raises InvalidInput naming the argument and the range instead
/// of pybind11's TypeError.
struct Integer {
  py::object h;
};

/// A text argument, converted by as_string (so a non-str raises InvalidInput, not TypeError).
struct Text {
  py::object h;
};

/// A file path (str or os.PathLike), converted by as_path.
struct PathArg {
  py::object h;
};

/// A string option, shown in the stubs as typing.Literal[...] of the names in `Names`
/// (a string such as "'velocities', 'accelerations'").
template <const auto& Names>
struct Choice {
  std::string value;
};

/// A sequence of float64 arrays (output buffers).
struct ArrayList {
  py::object h;
};

/// An array result of the input's dtype (shown as numpy.ndarray).
struct Array {
  py::array a;
};

/// A matplotlib figure returned by a plot method.
struct Figure {
  py::object o;
};

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using ByteArray = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;

/// A::ensure(h), but a failed conversion leaves numpy's error set (pybind11's ensure()
/// clears it), so that the caller can report it or, for an interrupt, pass it on.
template <class A>
struct RawArray;
template <>
struct RawArray<py::array> : py::array {
  static PyObject* make(PyObject* h) { return raw_array(h); }
};
template <class T, int Flags>
struct RawArray<py::array_t<T, Flags>> : py::array_t<T, Flags> {
  static PyObject* make(PyObject* h) { return py::array_t<T, Flags>::raw_array_t(h); }
};
template <class A>
A convert_array(py::handle h) {
  return py::reinterpret_steal<A>(RawArray<A>::make(h.ptr()));
}

/// After a conversion that failed: an error of the input (TypeError, ValueError, ...) is
/// dropped, so that the caller raises its InvalidInput naming the argument. A
/// KeyboardInterrupt or SystemExit raised meanwhile (Ctrl-C while numpy converts) goes on.
inline void clear_conversion_error() {
  if (PyErr_Occurred() && !PyErr_ExceptionMatches(PyExc_Exception)) throw py::error_already_set();
  PyErr_Clear();
}

/// A::ensure(h) that never returns an empty handle: when numpy's conversion raises (an
/// overflowing cast under a warnings filter, memory), InvalidInput carries its message.
template <class A>
A ensured(py::handle h, const char* name = "array") {
  A a = convert_array<A>(h);
  if (!a) {
    std::string why = "it cannot be converted";
    if (PyErr_Occurred()) {
      if (!PyErr_ExceptionMatches(PyExc_Exception)) throw py::error_already_set();
      py::error_already_set e;
      why = e.what();
    }
    throw InvalidInput(str(name, ": ", why));
  }
  return a;
}

/// "(H, W)" / "(N,)" for messages.
inline std::string shape_of(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

/// `h` as an array of a numeric or bool dtype, or InvalidInput naming `name`.
inline py::array as_numeric(py::handle h, const char* name) {
  py::array a = convert_array<py::array>(h);
  if (!a) {
    clear_conversion_error();
    throw InvalidInput(str(name, " must be an array"));
  }
  const char k = a.dtype().kind();
  if (k != 'f' && k != 'i' && k != 'u' && k != 'b')
    throw InvalidInput(str(name, " must be numeric, got dtype ", std::string(py::str(a.dtype()))));
  return a;
}
inline py::array as_numeric(const ArrayLike& x, const char* name) { return as_numeric(x.h, name); }

/// `h` as C-contiguous doubles (no copy for float64 input).
inline DoubleArray as_array(py::handle h, const char* name) {
  DoubleArray a = convert_array<DoubleArray>(h);
  if (!a) {
    clear_conversion_error();
    throw InvalidInput(str(name, " must be a number or an array of numbers"));
  }
  return a;
}
inline DoubleArray as_array(const ArrayLike& x, const char* name) { return as_array(x.h, name); }

/// (N, cols) values as C-contiguous doubles (no copy for float64 input).
inline DoubleArray as_rows(py::handle h, const char* name, py::ssize_t cols) {
  const py::array a = as_numeric(h, name);
  if (a.ndim() != 2 || a.shape(1) != cols)
    throw InvalidInput(str(name, " must have shape (N, ", cols, "), got ", shape_of(a)));
  return ensured<DoubleArray>(a, name);
}
inline DoubleArray as_rows(const ArrayLike& x, const char* name, py::ssize_t cols) { return as_rows(x.h, name, cols); }

inline bool is_number(py::handle h) { return PyFloat_Check(h.ptr()) || PyLong_Check(h.ptr()); }

/// A number: a float, an int within the double range, or a one-element array.
inline double as_double(py::handle h, const char* name) {
  if (PyFloat_Check(h.ptr())) return PyFloat_AS_DOUBLE(h.ptr());
  if (PyLong_Check(h.ptr())) {
    const double v = PyLong_AsDouble(h.ptr());
    if (v == -1.0 && PyErr_Occurred()) {  // an int beyond the double range
      PyErr_Clear();
      throw InvalidInput(str(name, " is an integer too large for a double"));
    }
    return v;
  }
  if (h.is_none()) throw InvalidInput(str(name, " must be a number, got None"));  // numpy would make it NaN
  DoubleArray a = convert_array<DoubleArray>(h);
  if (!a) clear_conversion_error();
  if (!a || a.size() != 1) throw InvalidInput(str(name, " must be a number"));
  return *a.data();
}
inline double as_double(const Number& x, const char* name) { return as_double(x.h, name); }

/// `x` as an integer in [lo, hi], or InvalidInput naming `name` and the range.
inline long long as_int(const Integer& x, const char* name, long long lo, long long hi) {
  PyObject* index = PyNumber_Index(x.h.ptr());  // int, numpy integer; not float
  if (!index) {
    clear_conversion_error();
    throw InvalidInput(
        str(name, " must be an integer, got ", std::string(py::str(py::type::of(x.h).attr("__name__")))));
  }
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(index, &overflow);
  const std::string text = py::str(py::handle(index));
  Py_DECREF(index);
  if (overflow || v < lo || v > hi) throw InvalidInput(str(name, "=", text, " must be in [", lo, ", ", hi, "]"));
  return v;
}

/// The largest int argument accepted where a count or size is a C int.
constexpr long long kMaxInt = 2147483647;

/// A random seed: any integer in [0, 2**63 - 1].
inline std::uint64_t as_seed(const Integer& x, const char* name = "seed") {
  return static_cast<std::uint64_t>(as_int(x, name, 0, 9223372036854775807LL));
}

/// Throws InvalidInput when one call would allocate more than half of this machine's memory
/// (`what` names the request): refused up front rather than failing midway.
void check_allocation(double bytes, const std::string& what);

inline std::optional<double> as_optional(const std::optional<Number>& x, const char* name) {
  if (!x || x->h.is_none()) return std::nullopt;
  return as_double(*x, name);
}

/// A number or 1-D array for `dof` axes (a number is broadcast).
inline Eigen::VectorXd as_vector(py::handle h, Eigen::Index dof, const char* name) {
  if (is_number(h)) return Eigen::VectorXd::Constant(dof, as_double(h, name));
  const DoubleArray a = as_array(h, name);
  if (a.ndim() == 0) return Eigen::VectorXd::Constant(dof, *a.data());
  if (a.ndim() != 1 || a.shape(0) != dof)
    throw InvalidInput(str(name, " must be a number or have shape (", dof, ",), got ",
                           a.ndim() == 1 ? str("(", a.shape(0), ",)") : str(a.ndim(), "-D")));
  return Eigen::Map<const Eigen::VectorXd>(a.data(), dof);
}
inline Eigen::VectorXd as_vector(const ArrayLike& x, Eigen::Index dof, const char* name) {
  return as_vector(x.h, dof, name);
}

/// A point (3,).
inline Eigen::Vector3d as_point(const ArrayLike& x, const char* name) {
  const DoubleArray a = as_array(x, name);
  if (a.ndim() != 1 || a.shape(0) != 3) throw InvalidInput(str(name, " must have shape (3,), got ", shape_of(a)));
  return Eigen::Vector3d(a.data()[0], a.data()[1], a.data()[2]);
}

/// A 3 x 3 matrix (row-major input).
inline Eigen::Matrix3d as_matrix3(py::handle h, const char* name) {
  const DoubleArray a = as_array(h, name);
  if (a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != 3)
    throw InvalidInput(str(name, " must have shape (3, 3), got ", shape_of(a)));
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(a.data());
}

/// A text argument (a str), or InvalidInput naming `name`.
inline std::string as_string(py::handle h, const char* name);
inline std::string as_string(const Text& x, const char* name) { return as_string(x.h, name); }
inline std::string as_string(py::handle h, const char* name) {
  if (!PyUnicode_Check(h.ptr()))
    throw InvalidInput(str(name, " must be a str, got ", std::string(py::str(py::type::of(h).attr("__name__")))));
  return h.cast<std::string>();
}

/// A file path: a str or an os.PathLike (pathlib.Path), or InvalidInput naming `name`.
inline std::string as_path(py::handle h, const char* name);
inline std::string as_path(const PathArg& x, const char* name) { return as_path(x.h, name); }
inline std::string as_path(py::handle h, const char* name) {
  if (!PyUnicode_Check(h.ptr()) && !py::hasattr(h, "__fspath__"))
    throw InvalidInput(
        str(name, " must be a str or a path, got ", std::string(py::str(py::type::of(h).attr("__name__")))));
  const py::object p = py::module_::import("os").attr("fspath")(h);
  return as_string(p, name);
}

/// `a` made read-only (views of a C++ object's data).
template <class A>
A readonly(A a) {
  a.attr("flags").attr("writeable") = false;
  return a;
}

/// Calls rvc.<module>.plot.<function>(self, *args, **kwargs): plots live in Python.
inline Figure call_plot(const char* module, const char* function, py::object self, py::args args, py::kwargs kwargs) {
  return Figure{py::module_::import(module).attr(function)(self, *args, **kwargs)};
}

}  // namespace rvc::bindings

namespace pybind11::detail {

template <>
struct type_caster<rvc::bindings::ArrayLike> {
  PYBIND11_TYPE_CASTER(rvc::bindings::ArrayLike, const_name("numpy.typing.ArrayLike"));
  bool load(handle src, bool) {
    value.h = reinterpret_borrow<object>(src);
    return static_cast<bool>(src);
  }
  static handle cast(const rvc::bindings::ArrayLike& v, return_value_policy, handle) { return v.h.inc_ref(); }
};

template <>
struct type_caster<rvc::bindings::Number> {
  PYBIND11_TYPE_CASTER(rvc::bindings::Number, const_name("float"));
  bool load(handle src, bool) {
    value.h = reinterpret_borrow<object>(src);
    return static_cast<bool>(src);
  }
  static handle cast(const rvc::bindings::Number& v, return_value_policy, handle) { return v.h.inc_ref(); }
};

template <>
struct type_caster<rvc::bindings::Integer> {
  PYBIND11_TYPE_CASTER(rvc::bindings::Integer, const_name("int"));
  bool load(handle src, bool) {
    value.h = reinterpret_borrow<object>(src);
    return static_cast<bool>(src);
  }
  static handle cast(const rvc::bindings::Integer& v, return_value_policy, handle) { return v.h.inc_ref(); }
};

template <>
struct type_caster<rvc::bindings::Text> {
  PYBIND11_TYPE_CASTER(rvc::bindings::Text, const_name("str"));
  bool load(handle src, bool) {
    value.h = reinterpret_borrow<object>(src);
    return static_cast<bool>(src);
  }
  static handle cast(const rvc::bindings::Text& v, return_value_policy, handle) { return v.h.inc_ref(); }
};

template <>
struct type_caster<rvc::bindings::PathArg> {
  PYBIND11_TYPE_CASTER(rvc::bindings::PathArg, const_name("str | os.PathLike[str]"));
  bool load(handle src, bool) {
    value.h = reinterpret_borrow<object>(src);
    return static_cast<bool>(src);
  }
  static handle cast(const rvc::bindings::PathArg& v, return_value_policy, handle) { return v.h.inc_ref(); }
};

template <const auto& Names>
struct type_caster<rvc::bindings::Choice<Names>> {
  PYBIND11_TYPE_CASTER(rvc::bindings::Choice<Names>,
                       const_name("typing.Literal[") + const_name(Names) + const_name("]"));
  bool load(handle src, bool) {
    if (!src) return false;
    value.value = pybind11::str(src).cast<std::string>();  // the body names a wrong value
    return true;
  }
  static handle cast(const rvc::bindings::Choice<Names>& v, return_value_policy, handle) {
    return pybind11::str(v.value).release();
  }
};

template <>
struct type_caster<rvc::bindings::ArrayList> {
  PYBIND11_TYPE_CASTER(rvc::bindings::ArrayList,
                       const_name("collections.abc.Sequence[numpy.typing.NDArray[numpy.float64]]"));
  bool load(handle src, bool) {
    value.h = reinterpret_borrow<object>(src);
    return static_cast<bool>(src);
  }
  static handle cast(const rvc::bindings::ArrayList& v, return_value_policy, handle) { return v.h.inc_ref(); }
};

template <>
struct type_caster<rvc::bindings::Array> {
  PYBIND11_TYPE_CASTER(rvc::bindings::Array, const_name("numpy.ndarray"));
  bool load(handle, bool) { return false; }
  static handle cast(const rvc::bindings::Array& v, return_value_policy, handle) { return v.a.inc_ref(); }
};

template <>
struct type_caster<rvc::bindings::Figure> {
  PYBIND11_TYPE_CASTER(rvc::bindings::Figure, const_name("matplotlib.figure.Figure"));
  bool load(handle, bool) { return false; }
  static handle cast(const rvc::bindings::Figure& v, return_value_policy, handle) { return v.o.inc_ref(); }
};

}  // namespace pybind11::detail
