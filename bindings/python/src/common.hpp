#pragma once
// Shared by the expose_<area>.cpp files: pybind11 with NumPy/Eigen support and the
// conversions of graspling's geometry types.

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <pybind11/typing.h>

#include <atomic>
#include <chrono>
#include <future>
#include <string>
#include <unordered_map>
#include <vector>

#include "graspling/common/schema.hpp"
#include "graspling/physics/math.hpp"

namespace py = pybind11;

namespace graspling::python {

/// Runs `work(cancel)` on its own thread with the GIL released, while this (the Python) thread
/// checks for signals every 50 ms: on Ctrl-C it sets `cancel`, waits for `work` to return, and
/// raises KeyboardInterrupt (the signal's Python exception). For long calls whose C++ side takes
/// a cancel flag (a stage's evaluation).
template <class Work>
auto interruptible(Work&& work) {
  std::atomic<bool> cancel{false};
  auto done = std::async(std::launch::async, [&] { return work(&cancel); });
  for (;;) {
    {
      py::gil_scoped_release release;
      if (done.wait_for(std::chrono::milliseconds(50)) == std::future_status::ready) break;
    }
    if (PyErr_CheckSignals() != 0) {
      cancel = true;
      {
        py::gil_scoped_release release;
        done.wait();
      }
      throw py::error_already_set();
    }
  }
  return done.get();
}

/// A config field's Python doc string from its schema entry: "(s, > 0) longest a reach ...".
inline std::string field_doc(const schema::Meta& meta, const char* section_unit) {
  const char* unit = meta.unit ? meta.unit : section_unit;
  std::string head = unit && *unit ? std::string(unit) : std::string();
  if (meta.range.bounded_below() || meta.range.bounded_above())
    head += (head.empty() ? "" : ", ") + meta.range.text();
  return (head.empty() ? "" : "(" + head + ") ") + meta.doc;
}

/// Binds a config struct's schema fields (common/schema.hpp) as read-write attributes whose
/// doc strings give unit, range and meaning; nested structs are bound as their own classes.
template <class Cls>
class SchemaFields {
 public:
  explicit SchemaFields(Cls& cls) : cls_(cls) {}
  template <class S, class M>
  void field(const char* key, M S::*member, const schema::Meta& meta) {
    cls_.def_readwrite(key, member, field_doc(meta, "the schedule's unit").c_str());
  }
  template <class S, class M>
  void list(const char* key, M S::*member, const schema::Meta& meta, std::size_t min_size,
            std::size_t max_size) {
    const std::string doc = field_doc(meta, "") + " (" + std::to_string(min_size) + " to " +
                            std::to_string(max_size) + " values)";
    cls_.def_readwrite(key, member, doc.c_str());
  }
  template <class S, class E, class C>
  void choice(const char* key, E S::*member, const C& choices, const char* doc) {
    std::string names;
    for (const auto& c : choices) names += (names.empty() ? "" : ", ") + std::string(c.name);
    cls_.def_readwrite(key, member, (std::string(doc) + " (" + names + ")").c_str());
  }
  template <class S, class M>
  void section(const char* key, M S::*member, const char* doc, const char* = nullptr) {
    cls_.def_readwrite(key, member, doc);
  }
  template <class S, class M>
  void flatten(const char*, M S::*) {}  // the nested struct is bound under its own name
  template <class S, class D>
  void named_sections(const char* key, std::vector<D> S::*member, std::string D::*,
                      const char* doc) {
    cls_.def_readwrite(key, member, doc);
  }

 private:
  Cls& cls_;
};

/// `with_fields(py::class_<S>(m, "S", doc)).def(...)`: the class with its schema fields bound.
template <class S, class... Options>
py::class_<S, Options...> with_fields(py::class_<S, Options...> cls) {
  SchemaFields<py::class_<S, Options...>> v(cls);
  fields(v, schema::Tag<S>{});
  return cls;
}

/// A quaternion as a NumPy array (w, x, y, z).
inline Eigen::Vector4d quat_to_array(const physics::Quat& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}
inline physics::Quat quat_from_array(const Eigen::Vector4d& a) {
  return physics::Quat(a[0], a[1], a[2], a[3]).normalized();
}

/// A NumPy view of a std::vector<double> owned by `owner`, shaped (rows, cols) or (rows,).
/// For storage that is never reallocated while `owner` lives (sized once at construction).
inline py::array_t<double> view(std::vector<double>& v, py::handle owner, std::size_t cols = 0) {
  if (cols == 0) return py::array_t<double>({v.size()}, {sizeof(double)}, v.data(), owner);
  return py::array_t<double>({v.size() / cols, cols}, {cols * sizeof(double), sizeof(double)},
                             v.data(), owner);
}

/// How many tracked views (below) of each C++ object are alive, by the object's address. Only
/// used with the GIL held.
inline std::unordered_map<const void*, std::size_t>& live_views() {
  static auto* counts = new std::unordered_map<const void*, std::size_t>();  // never destroyed
  return *counts;
}
inline bool has_live_views(const void* key) {
  return live_views().count(key) != 0;
}

/// As view(), for storage that a later call may reallocate (the readouts World.read_*_states
/// refill): the view keeps `owner` alive and is counted under `key` until NumPy frees it, so
/// the call that would reallocate can refuse while one lives (see has_live_views).
inline py::array_t<double> tracked_view(std::vector<double>& v, py::handle owner, const void* key,
                                        std::size_t cols = 0) {
  struct Base {
    const void* key;
    PyObject* owner;
  };
  auto* b = new Base{key, owner.inc_ref().ptr()};
  ++live_views()[key];
  py::capsule base(b, [](void* p) {
    auto* b = static_cast<Base*>(p);
    auto it = live_views().find(b->key);
    if (it != live_views().end() && --it->second == 0) live_views().erase(it);
    Py_XDECREF(b->owner);
    delete b;
  });
  if (cols == 0) return py::array_t<double>({v.size()}, {sizeof(double)}, v.data(), base);
  return py::array_t<double>({v.size() / cols, cols}, {cols * sizeof(double), sizeof(double)},
                             v.data(), base);
}

/// Returns `value` as a Python object that keeps `patient` alive: py::keep_alive<0, N> made by
/// hand. pybind11 3.0 runs a keep_alive<0, N> post-call hook even when the arguments did not
/// convert, and a call with a wrong argument crashes instead of raising TypeError
/// (pybind/pybind11#6154).
template <class T, class P>
py::object keeping_alive(T&& value, P& patient) {
  py::object r = py::cast(std::forward<T>(value), py::return_value_policy::move);
  py::detail::keep_alive_impl(r, py::cast(&patient, py::return_value_policy::reference));
  return r;
}

void expose_physics(py::module_& m);
void expose_body(py::module_& m);
void expose_control(py::module_& m);
void expose_scene(py::module_& m);
void expose_vision(py::module_& m);
void expose_learn(py::module_& m);
void expose_touch(py::module_& m);
void expose_experiment(py::module_& m);

}  // namespace graspling::python
