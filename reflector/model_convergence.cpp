// Error of Z against the number of modes for the paper and modal models (see model_convergence.h).
#include "reflector/model_convergence.h"

#include "reflector/comparison_metrics.h"

namespace rtb::reflector {

std::vector<ConvergencePoint> convergence_series(const std::vector<int>& mode_numbers,
                                                 const std::function<Eigen::MatrixXd(int)>& z_of,
                                                 const Eigen::MatrixXd& Z_ref) {
  std::vector<ConvergencePoint> out;
  for (int n = 1; n <= static_cast<int>(mode_numbers.size()); ++n)
    out.push_back({n, mode_numbers[static_cast<size_t>(n - 1)], relative_frobenius_error(z_of(n), Z_ref)});
  return out;
}

std::vector<ConvergencePoint> paper_convergence(const PaperModel& model, const Eigen::MatrixXd& Z_ref) {
  return convergence_series(model.mode_numbers, [&](int n) { return paper_transfer_matrix_leading(model, n); }, Z_ref);
}

std::vector<ConvergencePoint> modal_convergence(const ModalFlexibilityModel& model, const Eigen::MatrixXd& Z_ref) {
  return convergence_series(model.mode_numbers, [&](int n) { return modal_flexibility_leading(model, n); }, Z_ref);
}

}  // namespace rtb::reflector
