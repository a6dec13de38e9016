#pragma once
/// @file python/bind_view.hpp
/// view() as a method of a Python model: the self-contained viewer page of
/// `tripodyn view` (tripodyn/viewer/model_page.hpp) along a trajectory given
/// as numpy arrays, t (N,) and q (N, nq), and optionally the ground's force
/// on each contact, (N, n_contacts, 3) in world axes; or a run of simulate()
/// (its t and q). The poses are computed
/// in C++ by the model's generated code; the page is written to a temporary
/// and renamed. Bound only for a model generated with frame_transforms.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <string>

#include "tripodyn/python/array_arguments.hpp"
#include "tripodyn/python/model_state.hpp"
#include "tripodyn/viewer/model_page.hpp"

namespace tripodyn::python {

/// A C-contiguous float64 array argument of exactly the shape `dims` (-1: any size there, which is returned).
inline const double* shaped_argument(py::handle h, const char* name, std::initializer_list<py::ssize_t> dims,
                                     const std::string& expected, py::object& owner) {
  const auto refuse = [&](const std::string& why) {
    throw_value_error(std::string(name) + ": expected a float64 array of shape " + expected + ", got " + why);
  };
  owner = as_array(h);
  if (!owner) refuse(given_text(h));
  const auto* a = py::detail::array_proxy(owner.ptr());
  if (!is_native_float64(a)) refuse(given_text(owner) + " (convert it with numpy.asarray(" + name + ", dtype=float))");
  if (a->nd != static_cast<int>(dims.size())) refuse(given_text(owner));
  int i = 0;
  for (const py::ssize_t d : dims) {
    if (d >= 0 && a->dimensions[i] != d) refuse(given_text(owner));
    ++i;
  }
  constexpr int needed = py::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_ | py::detail::npy_api::NPY_ARRAY_ALIGNED_;
  if ((a->flags & needed) != needed)
    refuse("a non-contiguous or unaligned array (copy it with numpy.ascontiguousarray(" + std::string(name) + "))");
  return reinterpret_cast<const double*>(a->data);
}

/// A file-system path: a str or an os.PathLike of one.
inline std::string path_argument(py::handle h, const char* name) {
  const py::object p = py::module_::import("os").attr("fspath")(h);
  if (!py::isinstance<py::str>(p)) throw_value_error(std::string(name) + ": expected a str or os.PathLike path");
  return p.cast<std::string>();
}

/// The page of model M along (t, q), written to `path`.
template <viewer::ViewableModel M>
std::string write_view(ModelState<M>& m, py::handle t_arg, py::handle q_arg, py::handle path_arg, py::handle forces_arg,
                       long max_rows, const std::string& title) {
  py::object t_owner, q_owner, f_owner;
  const double* t = shaped_argument(t_arg, "t", {-1}, "(N,)", t_owner);
  const py::ssize_t n = py::detail::array_proxy(t_owner.ptr())->dimensions[0];
  if (n < 1) throw_value_error("t: expected at least one time, got an empty array");
  const std::string rows = "(" + std::to_string(n) + ", " + std::to_string(M::nq) + ")";
  const double* q = shaped_argument(q_arg, "q", {n, M::nq}, rows + " (one state a time of t)", q_owner);
  const double* f = nullptr;
  if (!forces_arg.is_none())
    f = shaped_argument(forces_arg, "forces", {n, M::n_contacts, 3},
                        "(" + std::to_string(n) + ", " + std::to_string(M::n_contacts) + ", 3) (one force a contact a time)",
                        f_owner);
  if (max_rows < 2) throw_value_error("max_rows: at least 2, got " + std::to_string(max_rows));
  for (py::ssize_t r = 0; r < n; ++r) {
    if (!std::isfinite(t[r])) throw_value_error("t: every time must be finite (t[" + std::to_string(r) + "] is not)");
    if (r > 0 && t[r] < t[r - 1])
      throw_value_error("t: the times may not go back (t[" + std::to_string(r) + "] < t[" + std::to_string(r - 1) + "])");
    if (first_non_finite(q + r * M::nq, M::nq) >= 0)
      throw_value_error("q: every value must be finite (state " + std::to_string(r) + " is not)");
    if (f && first_non_finite(f + r * 3 * M::n_contacts, 3 * M::n_contacts) >= 0)
      throw_value_error("forces: every value must be finite (row " + std::to_string(r) + " is not)");
  }
  const std::string path = path_argument(path_arg, "path");
  const typename M::Params params = m.params();
  std::string error;
  bool missing_three = false, io_error = false;
  {
    py::gil_scoped_release unlocked;  // the arrays stay alive: their owners are held above
    try {
      const viewer::Scene scene = viewer::make_scene<M>(
          params, static_cast<std::size_t>(n), [t](std::size_t r) { return t[r]; },
          [q](std::size_t r) { return q + r * M::nq; },
          [f](std::size_t r) { return f ? f + r * 3 * M::n_contacts : nullptr; }, static_cast<std::size_t>(max_rows));
      viewer::write_file_atomically(path, viewer::page_html(scene, title.empty() ? std::string("tripodyn: ") + M::name : title));
    } catch (const viewer::ThreeJsMissing& e) {
      missing_three = true, error = e.what();
    } catch (const viewer::WriteError& e) {
      io_error = true, error = e.what();
    } catch (const viewer::ViewerError& e) {
      error = e.what();
    }
  }
  if (missing_three || io_error) {
    PyErr_SetString(missing_three ? PyExc_FileNotFoundError : PyExc_OSError, error.c_str());
    throw py::error_already_set();
  }
  if (!error.empty()) throw_value_error(error);
  return path;
}

template <GeneratedModel M>
void bind_view(py::class_<ModelState<M>>& cls) {
  if constexpr (viewer::ViewableModel<M>) {
    cls.def("view", &write_view<M>, py::arg("t"), py::arg("q"), py::arg("path"), py::arg("forces") = py::none(),
            py::arg("max_rows") = 2000, py::arg("title") = std::string(),
            "Writes one self-contained HTML page (three.js inlined, nothing fetched) that animates the model along "
            "the trajectory: t (N,) not going back, q (N, nq), and optionally forces (N, n_contacts, 3), the ground's "
            "force on each contact in world axes (drawn as arrows). Poses at the model's current parameters, computed "
            "by its generated code; at most max_rows rows (every k-th and the last). Written to a temporary and "
            "renamed; returns path. The same page as `tripodyn view` (docs/viewer.md).");
    cls.def("view", [](ModelState<M>& m, py::handle trajectory, py::handle path, py::handle forces, long max_rows,
                       const std::string& title) {
          if (!py::hasattr(trajectory, "t") || !py::hasattr(trajectory, "q"))
            throw_value_error("trajectory: expected an object with t and q, as simulate() returns (or give "
                              "view(t, q, path)), got " + given_text(trajectory));
          return write_view<M>(m, trajectory.attr("t"), trajectory.attr("q"), path, forces, max_rows, title);
        }, py::arg("trajectory"), py::arg("path"), py::arg("forces") = py::none(), py::arg("max_rows") = 2000,
        py::arg("title") = std::string(), "view(run, path): the page of a run of simulate() (its t and q).");
  }
}

}  // namespace tripodyn::python
