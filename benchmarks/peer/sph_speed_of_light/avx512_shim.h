// Included before ../shared/tools/sph_speed_of_light/sph_sol.cpp (g++ -include)
// where the CPU has no AVX-512: the reference step calls ten AVX-512
// intrinsics in its `fullbuf` copy, its `fullvec` variant and its peak
// microbenchmark, none of them in the `half` variant that run_ratio.sh times.
// Each is mapped onto GCC's generic 8 × double vectors, which the compiler
// lowers to AVX2. Only the approximations rsqrt14/rcp14 become exact (fullvec
// refines them with Newton steps either way). Without AVX-512 this header is
// what makes the unmodified reference compile; with it, it is not used.
#pragma once
#include <immintrin.h>
#include <cmath>
#include <cstring>

namespace cs_avx512_shim {
using v8 = double __attribute__((vector_size(64)));
inline v8 loadu(const double* p) { v8 r; std::memcpy(&r, p, sizeof r); return r; }
inline void storeu(double* p, v8 a) { std::memcpy(p, &a, sizeof a); }
inline v8 set1(double a) { return v8{a, a, a, a, a, a, a, a}; }
inline v8 each(v8 a, double (*f)(double)) { for (int q = 0; q < 8; ++q) a[q] = f(a[q]); return a; }
inline double inv_sqrt(double a) { return 1.0 / std::sqrt(a); }
inline double inv(double a) { return 1.0 / a; }
inline double root(double a) { return std::sqrt(a); }
inline double reduce_add(v8 a) { double s = 0; for (int q = 0; q < 8; ++q) s += a[q]; return s; }
}  // namespace cs_avx512_shim

#define __m512d ::cs_avx512_shim::v8
#define _mm512_loadu_pd(p) ::cs_avx512_shim::loadu(p)
#define _mm512_storeu_pd(p, a) ::cs_avx512_shim::storeu(p, a)
#define _mm512_set1_pd(a) ::cs_avx512_shim::set1(a)
#define _mm512_add_pd(a, b) ((a) + (b))
#define _mm512_div_pd(a, b) ((a) / (b))
#define _mm512_fmadd_pd(a, b, c) ((a) * (b) + (c))
#define _mm512_sqrt_pd(a) ::cs_avx512_shim::each(a, ::cs_avx512_shim::root)
#define _mm512_rsqrt14_pd(a) ::cs_avx512_shim::each(a, ::cs_avx512_shim::inv_sqrt)
#define _mm512_rcp14_pd(a) ::cs_avx512_shim::each(a, ::cs_avx512_shim::inv)
#define _mm512_reduce_add_pd(a) ::cs_avx512_shim::reduce_add(a)
