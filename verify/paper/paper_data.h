// The paper's published controller data for the lower left plate (source paper, Section 4; the files of
// examples/paper_lower_left, embedded in the program at build time so that `rtb run` needs no data files):
// Table 1's transfer matrix Z, the LQR weights Q and R of the text, Table 3's printed LQR gain K, and the illustrative initial displacement
// used for Figure 6 (the paper does not print its thermal displacement vector, only that the largest entry
// exceeds 90 um; docs/lqr.md).
#pragma once
#include <Eigen/Core>

namespace rtb::verify {

// Micrometres per metre: the paper's data are printed in um and N (Table 1 Z in um/N, Table 3 K in N/um, Q on
// um^2); RTB converts with this factor where they enter its SI computations.
inline constexpr double kPaperUmPerM = 1e6;

struct PaperControllerData {
  Eigen::MatrixXd Z;    // 8 x 8, Table 1 [um/N as assumed in examples/paper_lower_left/README.md]
  Eigen::MatrixXd Q;    // 8 x 8 diagonal state weight
  Eigen::MatrixXd R;    // 8 x 8 diagonal control weight
  Eigen::MatrixXd K;    // 8 x 8, Table 3: U = -K X with X in um and U in N [N/um]
  Eigen::VectorXd y0;   // 8 initial node displacements [um]
};

const PaperControllerData& paper_controller_data();

}  // namespace rtb::verify
