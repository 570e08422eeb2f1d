#pragma once
/// \file
/// \brief The frequency of a free vibration in a history: q(t) = a + b t + c t^2 +
/// A cos(w t) + B sin(w t) (a slowly varying static part and one mode) fitted by least
/// squares over t > t_min for trial w = w0 (1 + step i), |i| <= 200; the trial with the
/// least misfit wins. Used by the modal and plate run tests.

#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Dense>

namespace squall::program::test {

struct vibration_fit {
  double omega = 0.0;     ///< the best trial frequency
  double rms = 1e300;     ///< its RMS misfit, in the units of q
  std::size_t rows = 0;   ///< samples fitted
};

inline vibration_fit fit_vibration(const std::vector<double>& t, const std::vector<double>& q, double t_min,
                                   double w0, double step) {
  std::vector<std::size_t> rows;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] > t_min) rows.push_back(k);
  vibration_fit best;
  best.rows = rows.size();
  Eigen::MatrixXd A(Eigen::Index(rows.size()), 5);
  Eigen::VectorXd y(Eigen::Index(rows.size()));
  for (int i = -200; i <= 200; ++i) {
    const double w = w0 * (1.0 + step * i);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const double tk = t[rows[r]];
      A.row(Eigen::Index(r)) << 1.0, tk, tk * tk, std::cos(w * tk), std::sin(w * tk);
      y(Eigen::Index(r)) = q[rows[r]];
    }
    const Eigen::VectorXd c = A.colPivHouseholderQr().solve(y);
    const double rms = (A * c - y).norm() / std::sqrt(double(rows.size()));
    if (rms < best.rms) best.rms = rms, best.omega = w;
  }
  return best;
}

}  // namespace squall::program::test
