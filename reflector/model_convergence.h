// Convergence of the transfer matrix with the number of modes: |Z_n - Z_ref|_F / |Z_ref|_F for the paper's
// model (Eq. 13 with its first n selected modes), the modal-flexibility model (first n kept modes, modal
// part only, since the static residual would make every n exact) or any model given as Z(n), against a
// reference Z such as the measured influence matrix of the truth plant.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "reflector/modal_flexibility.h"
#include "reflector/paper_model.h"

namespace rtb::reflector {

struct ConvergencePoint {
  int modes_used = 0;      // n
  int last_mode = 0;       // mode number of the n-th mode added
  double rel_error = 0;    // relative Frobenius error of Z_n
};

// A labelled series, one per model, for reports.
struct LabelledConvergence {
  std::string label;
  std::vector<ConvergencePoint> points;
};

// Z_n = z_of(n) for n = 1..mode_numbers.size() (mode_numbers[n-1] is the n-th mode added).
std::vector<ConvergencePoint> convergence_series(const std::vector<int>& mode_numbers,
                                                 const std::function<Eigen::MatrixXd(int)>& z_of,
                                                 const Eigen::MatrixXd& Z_ref);

std::vector<ConvergencePoint> paper_convergence(const PaperModel& model, const Eigen::MatrixXd& Z_ref);
std::vector<ConvergencePoint> modal_convergence(const ModalFlexibilityModel& model, const Eigen::MatrixXd& Z_ref);

}  // namespace rtb::reflector
