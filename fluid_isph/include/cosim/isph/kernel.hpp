// SPH smoothing kernels W(r, h) in 2D and 3D: Wendland C2, cubic spline and quintic spline.
#pragma once

#include <cmath>
#include <string>

namespace cosim::isph {

enum class KernelType { WendlandC2, CubicSpline, QuinticSpline };

KernelType kernel_from_name(const std::string& name);

template <int D>
class Kernel {
 public:
  Kernel(KernelType type, double h) : type_(type), h_(h) {
    const double hd = D == 2 ? h * h : h * h * h;
    switch (type) {
      case KernelType::WendlandC2:
        support_ = 2.0 * h;
        sigma_ = (D == 2 ? 7.0 / (4.0 * M_PI) : 21.0 / (16.0 * M_PI)) / hd;
        break;
      case KernelType::CubicSpline:
        support_ = 2.0 * h;
        sigma_ = (D == 2 ? 10.0 / (7.0 * M_PI) : 1.0 / M_PI) / hd;
        break;
      case KernelType::QuinticSpline:
        support_ = 3.0 * h;
        sigma_ = (D == 2 ? 7.0 / (478.0 * M_PI) : 1.0 / (120.0 * M_PI)) / hd;
        break;
    }
  }

  double h() const { return h_; }
  KernelType type() const { return type_; }
  double support() const { return support_; }  // radius beyond which W = 0

  double w(double r) const {
    const double q = r / h_;
    switch (type_) {
      case KernelType::WendlandC2: {
        if (q >= 2.0) return 0.0;
        const double a = 1.0 - 0.5 * q;
        return sigma_ * a * a * a * a * (2.0 * q + 1.0);
      }
      case KernelType::CubicSpline:
        if (q < 1.0) return sigma_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
        if (q < 2.0) return sigma_ * 0.25 * std::pow(2.0 - q, 3);
        return 0.0;
      case KernelType::QuinticSpline: {
        double s = 0.0;
        if (q < 3.0) s += std::pow(3.0 - q, 5);
        if (q < 2.0) s -= 6.0 * std::pow(2.0 - q, 5);
        if (q < 1.0) s += 15.0 * std::pow(1.0 - q, 5);
        return sigma_ * s;
      }
    }
    return 0.0;
  }

  // W and dW/dr for another smoothing length h (the shape scaled by h / h()).
  double w_at(double r, double h) const {
    const double s = h_ / h;
    return (D == 2 ? s * s : s * s * s) * w(r * s);
  }
  double dw_dr_at(double r, double h) const {
    const double s = h_ / h;
    return (D == 2 ? s * s * s : s * s * s * s) * dw_dr(r * s);
  }

  // dW/dr (<= 0); the gradient is dw_dr(r) * r_vec / r.
  double dw_dr(double r) const {
    const double q = r / h_;
    double d = 0.0;
    switch (type_) {
      case KernelType::WendlandC2: {
        if (q >= 2.0) return 0.0;
        const double a = 1.0 - 0.5 * q;
        d = -5.0 * q * a * a * a;
        break;
      }
      case KernelType::CubicSpline:
        if (q < 1.0)
          d = -3.0 * q + 2.25 * q * q;
        else if (q < 2.0)
          d = -0.75 * (2.0 - q) * (2.0 - q);
        break;
      case KernelType::QuinticSpline:
        if (q < 3.0) d -= 5.0 * std::pow(3.0 - q, 4);
        if (q < 2.0) d += 30.0 * std::pow(2.0 - q, 4);
        if (q < 1.0) d -= 75.0 * std::pow(1.0 - q, 4);
        break;
    }
    return sigma_ * d / h_;
  }

 private:
  KernelType type_;
  double h_;
  double support_ = 0.0;
  double sigma_ = 0.0;
};

}  // namespace cosim::isph
