// What the emitted mass_matrix_factorize and mass_matrix_solve call: the
// pivot test and its outcome, and, for a coordinate tree of repeated
// branches, the vector of the branches and the pivot test on every lane.
// The generator writes it verbatim into the header
// tripodyn_factorization_support.hpp of each folder it generates models
// into; it holds nothing of any one model (the vector's width, 2 or 4, is a
// template argument, which the model's source names once), so that every
// model of a folder includes the same file. Needs <cmath>.

#if defined(__GNUC__)
#define TRIPODYN_COLD __attribute__((cold, noinline))
#else
#define TRIPODYN_COLD
#endif
// GCC's and Clang's vector extensions compute the branches' lanes as one
// vector (one SSE2 or AVX2 register a vector of 2 or 4 doubles); elsewhere a
// struct does the same arithmetic lane by lane, in the same order (a test
// sets 0 to compare the two).
#if !defined(TRIPODYN_LTDL_VECTORS)
#if defined(__GNUC__)
#define TRIPODYN_LTDL_VECTORS 1
#else
#define TRIPODYN_LTDL_VECTORS 0
#endif
#endif

// The factorisation's pivot test. D is symmetric positive definite away
// from singular configurations; each pivot d_k is compared with its own
// diagonal entry H_kk, which makes the test independent of the coordinates'
// units: d_k <= tolerance H_kk (NaN included) or H_kk <= 0 is singular, and,
// with a reference diagonal, so is H_kk <= tolerance reference[k] (the
// inertia of coordinate k has vanished against its earlier value).
struct tripodyn_pivot_test {
  double tolerance;
  const double* reference;
  double min_ratio = 1.0;          // the smallest d_k / H_kk and H_kk / reference[k] so far
  double max_inverse_ratio = 1.0;  // the largest H_kk / d_k (no division a pivot)
};
/// 1 / d_k into inv_dk, if d_k passes.
inline bool tripodyn_pivot_passes(tripodyn_pivot_test& p, int k, double dk, double hkk, double& inv_dk) {
  bool singular = !(dk > p.tolerance * hkk) || !(hkk > 0.0) || !std::isfinite(dk);
  if (p.reference) {
    const double ref = p.reference[k];
    if (ref > 0.0 && !(hkk / ref >= p.min_ratio)) p.min_ratio = hkk / ref;
    singular = singular || !(hkk > p.tolerance * ref);
  }
  if (singular) return false;
  inv_dk = 1.0 / dk;
  const double inverse_ratio = hkk * inv_dk;
  if (inverse_ratio > p.max_inverse_ratio) p.max_inverse_ratio = inverse_ratio;
  return true;
}
template <class Factor>
int tripodyn_regular(const tripodyn_pivot_test& p, Factor& f) {
  const double ratio = 1.0 / p.max_inverse_ratio;
  f.min_pivot_ratio = ratio < p.min_ratio ? ratio : p.min_ratio;
  f.pivot = 0.0;
  return -1;
}
/// The first singular pivot, d_k of coordinate k: reported, and the factorisation stops
/// (out of line: rare, and kept out of the registers of the code around it; p
/// by value, so that its address never escapes and it stays in registers).
template <class Factor>
TRIPODYN_COLD int tripodyn_singular(tripodyn_pivot_test p, int k, double dk, double hkk, Factor& f) {
  const double ratio = hkk > 0.0 ? dk / hkk : 0.0;
  if (!(ratio >= p.min_ratio)) p.min_ratio = ratio;  // NaN-safe
  tripodyn_regular(p, f);
  f.pivot = dk;
  return k;
}

// The repeated branches side by side: tripodyn_ltdl_vector<W>, W doubles,
// branch r in lane r (the model's source names it tripodyn_ltdl_lanes).
#if TRIPODYN_LTDL_VECTORS
template <int W>
struct tripodyn_ltdl_vector_of {
  typedef double type __attribute__((vector_size(8 * W)));
};
template <int W>
using tripodyn_ltdl_vector = typename tripodyn_ltdl_vector_of<W>::type;
// (vectors in and out by reference: by value, a vector of AVX2's width
// would change the ABI of the baseline's calls)
template <class V>
inline void tripodyn_ltdl_load(V& v, const double* p) { __builtin_memcpy(&v, p, sizeof v); }
template <class V>
inline void tripodyn_ltdl_store(double* p, const V& v) { __builtin_memcpy(p, &v, sizeof v); }
template <class V>
using tripodyn_ltdl_mask = decltype(V{} > V{});
/// What the pivots of the lanes found: a lane singular anywhere, and each lane's largest D_kk / d_k.
template <class V>
struct tripodyn_lane_pivots_of {
  tripodyn_ltdl_mask<V> singular{};
  V max_inverse_ratio = V{} + 1.0;
};
/// tripodyn_pivot_passes on every lane: the same tests, remembered instead of stopping; 1 / d_k.
template <class V>
inline void tripodyn_lane_pivot(tripodyn_lane_pivots_of<V>& p, double tolerance, const V& dk, const V& hkk, V& inv_dk) {
  const V zero{};
  // dk - dk == 0: finite (NaN for an infinity or a NaN)
  p.singular |= ~(dk > tolerance * hkk) | ~(hkk > zero) | ~(dk - dk == zero);
  inv_dk = 1.0 / dk;
  const V inverse_ratio = hkk * inv_dk;
  const tripodyn_ltdl_mask<V> larger = inverse_ratio > p.max_inverse_ratio;
  p.max_inverse_ratio = (V)(((tripodyn_ltdl_mask<V>)inverse_ratio & larger) | ((tripodyn_ltdl_mask<V>)p.max_inverse_ratio & ~larger));
}
template <class M>
inline bool tripodyn_lane_any(const M& m) {
  bool any = false;
  for (int r = 0; r < int(sizeof m / sizeof m[0]); ++r) any = any || m[r] != 0;
  return any;
}
#else
template <int W>
struct tripodyn_ltdl_vector {
  double v[W];
  double operator[](int i) const { return v[i]; }
};
#define TRIPODYN_LTDL_LANES_OP(op) \
  template <int W> \
  inline tripodyn_ltdl_vector<W> operator op(tripodyn_ltdl_vector<W> a, tripodyn_ltdl_vector<W> b) { \
    for (int i = 0; i < W; ++i) a.v[i] = a.v[i] op b.v[i]; \
    return a; \
  } \
  template <int W> \
  inline tripodyn_ltdl_vector<W> operator op(tripodyn_ltdl_vector<W> a, double b) { \
    for (int i = 0; i < W; ++i) a.v[i] = a.v[i] op b; \
    return a; \
  } \
  template <int W> \
  inline tripodyn_ltdl_vector<W> operator op(double a, tripodyn_ltdl_vector<W> b) { \
    for (int i = 0; i < W; ++i) b.v[i] = a op b.v[i]; \
    return b; \
  }
TRIPODYN_LTDL_LANES_OP(+)
TRIPODYN_LTDL_LANES_OP(-)
TRIPODYN_LTDL_LANES_OP(*)
TRIPODYN_LTDL_LANES_OP(/)
#undef TRIPODYN_LTDL_LANES_OP
template <int W>
inline void tripodyn_ltdl_load(tripodyn_ltdl_vector<W>& v, const double* p) {
  for (int i = 0; i < W; ++i) v.v[i] = p[i];
}
template <int W>
inline void tripodyn_ltdl_store(double* p, const tripodyn_ltdl_vector<W>& v) {
  for (int i = 0; i < W; ++i) p[i] = v.v[i];
}
template <class V>
struct tripodyn_lane_pivots_of {
  bool singular = false;
  V max_inverse_ratio = V{} + 1.0;
};
template <int W>
inline void tripodyn_lane_pivot(tripodyn_lane_pivots_of<tripodyn_ltdl_vector<W>>& p, double tolerance,
                                const tripodyn_ltdl_vector<W>& dk, const tripodyn_ltdl_vector<W>& hkk,
                                tripodyn_ltdl_vector<W>& inv_dk) {
  inv_dk = 1.0 / dk;
  for (int r = 0; r < W; ++r) {
    p.singular = p.singular || !(dk.v[r] > tolerance * hkk.v[r]) || !(hkk.v[r] > 0.0) || !(dk.v[r] - dk.v[r] == 0.0);
    const double inverse_ratio = hkk.v[r] * inv_dk.v[r];
    if (inverse_ratio > p.max_inverse_ratio.v[r]) p.max_inverse_ratio.v[r] = inverse_ratio;
  }
}
inline bool tripodyn_lane_any(bool m) { return m; }
#endif
/// The reference test of tripodyn_pivot_passes on the branches' lanes (k: each branch's coordinate).
template <class V, int N>
void tripodyn_lane_reference(tripodyn_pivot_test& p, bool& singular, const V& hkk, const int (&k)[N]) {
  for (int r = 0; r < N; ++r) {
    const double ref = p.reference[k[r]];
    if (ref > 0.0 && !(hkk[r] / ref >= p.min_ratio)) p.min_ratio = hkk[r] / ref;
    singular = singular || !(hkk[r] > p.tolerance * ref);
  }
}
/// The lanes' largest D_kk / d_k into p.
template <class V>
inline void tripodyn_lane_ratios(tripodyn_pivot_test& p, const tripodyn_lane_pivots_of<V>& lanes) {
  for (int r = 0; r < int(sizeof(V) / sizeof(double)); ++r)
    if (lanes.max_inverse_ratio[r] > p.max_inverse_ratio) p.max_inverse_ratio = lanes.max_inverse_ratio[r];
}
