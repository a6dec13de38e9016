# cmake -DMODEL=<name> -DSOURCE=<generated .cpp> -DOUTPUT=<.hpp> -DFUNCTIONS=f,g
#       [-DNAMESPACE=<ns>] [-DLANE_STORES=ON] -P number_type_variant.cmake
#
# Copies the named emitted functions out of a generated .cpp into templates
# over the number type (every `double` of the body becomes T), so that the
# very emitted arithmetic can run on another type: std::complex<double> for
# the tests' complex-step derivatives (namespace complex_step, the default),
# a GCC vector of doubles for bench/bench_lanes.cpp (several states in the
# lanes of one call). The generated code itself stays plain double; the
# copies live in the build tree only (tripodyn_number_type_variant in
# cmake/TripodynNumberTypeVariant.cmake).
#
# A body that computes repeated legs in lanes (tripodyn_lanes4, a vector of
# doubles: docs/legs-as-lanes.md) gets LanesOf<T, 4>, a struct of four T with
# the same operators, defined below.
#
# LANE_STORES: an output given a double (a number or a parameter-only term:
# `D[1] = 0.0;`, `D[8] = k.c9;`) is written `T{} + (0.0)`, since a GCC vector
# is not assigned from a double.
if(NOT DEFINED NAMESPACE)
  set(NAMESPACE complex_step)
endif()
file(READ "${SOURCE}" text)
set(out "// Made by cmake/number_type_variant.cmake from ${SOURCE}: do not edit.\n#pragma once\n\n")
string(APPEND out "#include <array>\n#include <cmath>\n#include <complex>\n#include <tuple>\n#include <type_traits>\n\n#include \"${MODEL}.hpp\"\n\n")
string(APPEND out "namespace ${NAMESPACE} {\nnamespace ${MODEL}_detail {\n\n")
if(text MATCHES "tripodyn_lanes[0-9]")
  string(APPEND out [=[
// The legs' lanes on the number type T (the generated code's tripodyn_lanes<W>)
template <class T, int W>
struct LanesOf {
  T v[W];
  T operator[](int i) const { return v[i]; }
};
template <class S> inline constexpr bool is_lanes = false;
template <class T, int W> inline constexpr bool is_lanes<LanesOf<T, W>> = true;
#define TRIPODYN_VARIANT_LANES_OP(op)                                                        \
  template <class T, int W>                                                                 \
  LanesOf<T, W> operator op(LanesOf<T, W> a, const LanesOf<T, W>& b) {                      \
    for (int i = 0; i < W; ++i) a.v[i] = a.v[i] op b.v[i];                                  \
    return a;                                                                               \
  }                                                                                         \
  template <class T, int W, class S, class = std::enable_if_t<!is_lanes<S>>>               \
  LanesOf<T, W> operator op(LanesOf<T, W> a, const S& b) {                                  \
    for (int i = 0; i < W; ++i) a.v[i] = a.v[i] op b;                                       \
    return a;                                                                               \
  }                                                                                         \
  template <class T, int W, class S, class = std::enable_if_t<!is_lanes<S>>>               \
  LanesOf<T, W> operator op(const S& a, LanesOf<T, W> b) {                                  \
    for (int i = 0; i < W; ++i) b.v[i] = a op b.v[i];                                       \
    return b;                                                                               \
  }
TRIPODYN_VARIANT_LANES_OP(+)
TRIPODYN_VARIANT_LANES_OP(-)
TRIPODYN_VARIANT_LANES_OP(*)
TRIPODYN_VARIANT_LANES_OP(/)
#undef TRIPODYN_VARIANT_LANES_OP
template <class T, int W>
LanesOf<T, W> operator-(LanesOf<T, W> a) {
  for (int i = 0; i < W; ++i) a.v[i] = -a.v[i];
  return a;
}
// mass_matrix_lanes' stores: the lanes into p[0 .. W)
template <class T, int W>
void tripodyn_store_lanes(T* p, const LanesOf<T, W>& v) {
  for (int i = 0; i < W; ++i) p[i] = v.v[i];
}

]=])
endif()
# the parameter-only terms (constexpr doubles at namespace scope) that the functions use
set(terms_opening "namespace {\n// The parameter-only terms of every function")
string(FIND "${text}" "${terms_opening}" terms_begin)
if(NOT terms_begin EQUAL -1)
  string(SUBSTRING "${text}" ${terms_begin} -1 terms)
  string(FIND "${terms}" "}  // namespace\n" terms_end)
  string(SUBSTRING "${terms}" 0 ${terms_end} terms)
  string(REPLACE "namespace {\n" "" terms "${terms}")
  string(REPLACE "using baked = ${MODEL}::baked;" "using baked = tripodyn::models::${MODEL}::baked;" terms "${terms}")
  string(APPEND out "${terms}\n")
endif()
string(APPEND out "struct ${MODEL} {\nusing Model = tripodyn::models::${MODEL};\n")
string(APPEND out "using Params = Model::Params;\nusing Constants = Model::Constants;\n")
string(APPEND out "template <class T>\nstruct TrigOf {\n  std::array<T, std::tuple_size_v<decltype(Model::Trig{}.s)>> s, c;\n};\n")
string(REPLACE "," ";" FUNCTIONS "${FUNCTIONS}")
foreach(fn ${FUNCTIONS})
  set(opening "void ${MODEL}::${fn}(")
  string(FIND "${text}" "${opening}" begin)
  if(begin EQUAL -1)
    message(FATAL_ERROR "number_type_variant.cmake: no function ${fn} in ${SOURCE}")
  endif()
  string(SUBSTRING "${text}" ${begin} -1 rest)
  string(FIND "${rest}" "\n}\n" end)
  math(EXPR end "${end} + 3")
  string(SUBSTRING "${rest}" 0 ${end} body)
  string(REPLACE "${opening}" "template <class T>\nstatic void ${fn}(" body "${body}")
  string(REPLACE "[[maybe_unused]] " "" body "${body}")
  string(REPLACE "const Trig& t" "const TrigOf<T>& t" body "${body}")
  string(REPLACE "Trig& t)" "TrigOf<T>& t)" body "${body}")
  string(REPLACE "const double* " "const T* " body "${body}")
  string(REPLACE "double* " "T* " body "${body}")
  string(REPLACE "const double " "const T " body "${body}")
  # mass_matrix_lower's local lanes, from mass_matrix_lanes
  string(REPLACE "alignas(32) double " "alignas(32) T " body "${body}")
  string(REGEX REPLACE "tripodyn_lanes([0-9]+)" "LanesOf<T, \\1>" body "${body}")
  # trig: the emitted vectorised kernel is double-only; the same lanes by std::sin, std::cos of T
  string(REPLACE "  double s[" "  T s[" body "${body}")
  string(REGEX REPLACE "tripodyn_sincos_widest<([0-9]+)>\\(angle, s, c\\);"
         "for (int i = 0; i < \\1; ++i) {\n    s[i] = std::sin(angle[i]);\n    c[i] = std::cos(angle[i]);\n  }" body "${body}")
  # ... or, when the revolute coordinates are consecutive, in place on q[K..K+N-1]
  string(REGEX REPLACE "tripodyn_sincos_widest<([0-9]+)>\\(q \\+ ([0-9]+), t\\.s\\.data\\(\\) \\+ [0-9]+, t\\.c\\.data\\(\\) \\+ [0-9]+\\);"
         "for (int i = \\2; i < \\2 + \\1; ++i) {\n    t.s[i] = std::sin(q[i]);\n    t.c[i] = std::cos(q[i]);\n  }" body "${body}")
  if(LANE_STORES)
    string(REGEX REPLACE "\n  ([A-Za-z_]+\\[[0-9]+\\]) = (-?[0-9.e+-]+|-?k\\.[A-Za-z0-9_]+|-?k_[A-Za-z0-9_]+|-?baked::[A-Za-z0-9_]+);"
           "\n  \\1 = T{} + (\\2);" body "${body}")
  endif()
  string(APPEND out "\n${body}")
endforeach()
string(APPEND out "};\n\n}  // namespace ${MODEL}_detail\nusing ${MODEL}_detail::${MODEL};\n}  // namespace ${NAMESPACE}\n")
file(WRITE "${OUTPUT}.tmp" "${out}")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
