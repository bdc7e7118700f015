#pragma once
// SPH smoothing kernels (docs/DESIGN.md section 3.2), shared by the solver backends and the
// post-processing tools. q = r/h in [0, 2]; support 2h. grad W = F(r) * r_vec.
#include "common/case_description.h"
#include "common/hd.h"

namespace sph {

template <class T>
struct KernelCoeffs {
  T h = 0, inv_h = 0, inv_h2 = 0;
  T support2 = 0;  // (2h)^2
  T aD = 0;        // normalisation for the chosen kernel and dimension
};

// Normalisation constants (pi written out so the header has no <numbers> on device).
template <class T>
SPH_HD inline KernelCoeffs<T> make_kernel_coeffs(KernelType kind, int dim, double h) {
  constexpr double pi = 3.14159265358979323846;
  KernelCoeffs<T> k;
  k.h = T(h);
  k.inv_h = T(1.0 / h);
  k.inv_h2 = T(1.0 / (h * h));
  k.support2 = T(4.0 * h * h);
  if (kind == KernelType::Wendland)
    k.aD = T(dim == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h));
  else
    k.aD = T(dim == 2 ? 10.0 / (7.0 * pi * h * h) : 1.0 / (pi * h * h * h));
  return k;
}

// Wendland C2: W = aD (1 - q/2)^4 (2q + 1); F = -5 aD (1 - q/2)^3 / h^2.
template <class T>
SPH_HD SPH_INLINE T wendland_w(const KernelCoeffs<T>& k, T r) {
  const T q = r * k.inv_h;
  if (q >= T(2)) return T(0);
  const T a = T(1) - T(0.5) * q;
  const T a2 = a * a;
  return k.aD * a2 * a2 * (T(2) * q + T(1));
}

template <class T>
SPH_HD SPH_INLINE T wendland_f(const KernelCoeffs<T>& k, T r) {
  const T q = r * k.inv_h;
  if (q >= T(2)) return T(0);
  const T a = T(1) - T(0.5) * q;
  return T(-5) * k.aD * a * a * a * k.inv_h2;
}

// Cubic spline: W = aD (1 - 1.5 q^2 + 0.75 q^3) for q <= 1, aD/4 (2 - q)^3 for 1 < q <= 2.
template <class T>
SPH_HD SPH_INLINE T cubic_w(const KernelCoeffs<T>& k, T r) {
  const T q = r * k.inv_h;
  if (q >= T(2)) return T(0);
  if (q <= T(1)) return k.aD * (T(1) - T(1.5) * q * q + T(0.75) * q * q * q);
  const T b = T(2) - q;
  return T(0.25) * k.aD * b * b * b;
}

// F = (dW/dq) / (h r): for q <= 1 aD (-3 + 2.25 q)/h^2; for 1 < q < 2 -0.75 aD (2 - q)^2/(h^2 q).
template <class T>
SPH_HD SPH_INLINE T cubic_f(const KernelCoeffs<T>& k, T r) {
  const T q = r * k.inv_h;
  if (q >= T(2)) return T(0);
  if (q <= T(1)) return k.aD * (T(-3) + T(2.25) * q) * k.inv_h2;
  const T b = T(2) - q;
  return T(-0.75) * k.aD * b * b * k.inv_h2 / q;
}

// Compile-time kernel choice for templated inner loops.
template <KernelType K, class T>
SPH_HD SPH_INLINE T kernel_w(const KernelCoeffs<T>& k, T r) {
  if constexpr (K == KernelType::Wendland) return wendland_w(k, r);
  else return cubic_w(k, r);
}

template <KernelType K, class T>
SPH_HD SPH_INLINE T kernel_f(const KernelCoeffs<T>& k, T r) {
  if constexpr (K == KernelType::Wendland) return wendland_f(k, r);
  else return cubic_f(k, r);
}

// Run-time kernel choice (generic paths, post-processing).
template <class T>
SPH_HD inline T kernel_w(KernelType kind, const KernelCoeffs<T>& k, T r) {
  return kind == KernelType::Wendland ? wendland_w(k, r) : cubic_w(k, r);
}

template <class T>
SPH_HD inline T kernel_f(KernelType kind, const KernelCoeffs<T>& k, T r) {
  return kind == KernelType::Wendland ? wendland_f(k, r) : cubic_f(k, r);
}

}  // namespace sph
