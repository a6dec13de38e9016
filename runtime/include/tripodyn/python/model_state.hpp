#pragma once
/// @file python/model_state.hpp
/// What a Python model object holds: its runtime parameters and one
/// Data<M> for the calls on one state (made with the GIL held, so one
/// thread at a time). A batched call, which runs with the GIL released,
/// makes a Data<M> of its own from the parameters, so that another
/// thread's calls cannot meet it.

#include <cmath>
#include <memory>
#include <string>
#include <string_view>

#include "tripodyn/data.hpp"
#include "tripodyn/model_concept.hpp"

namespace tripodyn::python {

template <GeneratedModel M>
class ModelState {
 public:
  using Params = typename M::Params;

  ModelState() : data_(std::make_unique<Data<M>>(params_)) {}

  const Params& params() const noexcept { return params_; }
  /// Runtime parameter i (index into M::param_names) := value; the
  /// constants are recomputed at the next call.
  void set_param(std::size_t i, double value) {
    params_.*M::param_members[i] = value;
    stale_ = true;
  }
  double param(std::size_t i) const { return params_.*M::param_members[i]; }

  /// The Data of calls on one state, with the current parameters.
  Data<M>& data() {
    if (stale_) {
      data_->set_params(params_);
      stale_ = false;
    }
    return *data_;
  }
  /// A Data of its own for a batched call (the GIL may be released while it is used).
  std::unique_ptr<Data<M>> new_data() const { return std::make_unique<Data<M>>(params_); }

 private:
  Params params_{};
  std::unique_ptr<Data<M>> data_;
  bool stale_ = false;
};

}  // namespace tripodyn::python
