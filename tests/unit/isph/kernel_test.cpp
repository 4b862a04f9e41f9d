#include <gtest/gtest.h>

#include "cosim/isph/kernel.hpp"

using namespace cosim::isph;

namespace {

// Integral of W over a fine lattice (spacing h/20) and the finite-difference check of dW/dr.
template <int D>
void check_kernel(KernelType type) {
  const double h = 0.01;
  Kernel<D> kernel(type, h);
  const double step = h / 20.0;
  const int reach = static_cast<int>(kernel.support() / step) + 1;
  double integral = 0.0;
  const int side = 2 * reach + 1;
  const long total =
      D == 2 ? static_cast<long>(side) * side : static_cast<long>(side) * side * side;
  for (long k = 0; k < total; ++k) {
    long rest = k;
    double r2 = 0.0;
    for (int a = 0; a < D; ++a) {
      const double c = static_cast<double>(rest % side - reach) * step;
      r2 += c * c;
      rest /= side;
    }
    integral += kernel.w(std::sqrt(r2));
  }
  integral *= std::pow(step, D);
  EXPECT_NEAR(integral, 1.0, 2e-3);
  for (double r = 0.05 * h; r < kernel.support(); r += 0.13 * h) {
    const double fd = (kernel.w(r + 1e-7) - kernel.w(r - 1e-7)) / 2e-7;
    EXPECT_NEAR(kernel.dw_dr(r), fd, 1e-5 * std::abs(kernel.w(0.0)) / h) << "r/h = " << r / h;
  }
  EXPECT_EQ(kernel.w(kernel.support()), 0.0);
  EXPECT_EQ(kernel.dw_dr(kernel.support() * 1.01), 0.0);
}

}  // namespace

TEST(Kernel, WendlandC2_2D) {
  check_kernel<2>(KernelType::WendlandC2);
}
TEST(Kernel, WendlandC2_3D) {
  check_kernel<3>(KernelType::WendlandC2);
}
TEST(Kernel, CubicSpline2D) {
  check_kernel<2>(KernelType::CubicSpline);
}
TEST(Kernel, CubicSpline3D) {
  check_kernel<3>(KernelType::CubicSpline);
}
TEST(Kernel, QuinticSpline2D) {
  check_kernel<2>(KernelType::QuinticSpline);
}
TEST(Kernel, QuinticSpline3D) {
  check_kernel<3>(KernelType::QuinticSpline);
}

// A kernel evaluated at another smoothing length (adaptive_smoothing) is that length's kernel.
template <int D>
void expect_rescaled_kernel(cosim::isph::KernelType type) {
  const cosim::isph::Kernel<D> base(type, 1.3e-3);
  for (double h : {1.3e-3, 1.9e-3, 2.6e-3}) {
    const cosim::isph::Kernel<D> own(type, h);
    for (double q = 0.0; q < 3.2; q += 0.05) {
      const double r = q * h;
      EXPECT_NEAR(base.w_at(r, h), own.w(r), 1e-12 * own.w(0.0)) << "h = " << h << ", q = " << q;
      EXPECT_NEAR(base.dw_dr_at(r, h), own.dw_dr(r), 1e-12 * own.w(0.0) / h)
          << "h = " << h << ", q = " << q;
    }
  }
}

TEST(Kernel, AnotherSmoothingLengthIsThatLengthsKernel) {
  for (auto type : {cosim::isph::KernelType::WendlandC2, cosim::isph::KernelType::CubicSpline,
                    cosim::isph::KernelType::QuinticSpline}) {
    expect_rescaled_kernel<2>(type);
    expect_rescaled_kernel<3>(type);
  }
}
