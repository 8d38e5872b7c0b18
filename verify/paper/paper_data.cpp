// The embedded copy of examples/paper_lower_left (see paper_data.h); the CSV text is generated into the build
// tree by cmake/embed_text.cmake and parsed with the project's CSV reader.
#include "verify/paper/paper_data.h"

#include <string>

#include "lqr/csv_matrix.h"

namespace rtb {

const std::string& paper_table1_z_csv();
const std::string& paper_lqr_q_csv();
const std::string& paper_lqr_r_csv();
const std::string& paper_table3_k_csv();

const PaperControllerData& paper_controller_data() {
  static const PaperControllerData d = [] {
    PaperControllerData p;
    p.Z = lqr::parse_csv_matrix(paper_table1_z_csv(), "examples/paper_lower_left/Z.csv (embedded)");
    p.Q = lqr::parse_csv_matrix(paper_lqr_q_csv(), "examples/paper_lower_left/Q.csv (embedded)");
    p.R = lqr::parse_csv_matrix(paper_lqr_r_csv(), "examples/paper_lower_left/R.csv (embedded)");
    p.K = lqr::parse_csv_matrix(paper_table3_k_csv(), "examples/paper_lower_left/K_table3.csv (embedded)");
    // Illustrative y0 of docs/lqr.md and tests/lqr/paper_reproduction_test.cpp: largest entry 90 um as the
    // paper's Figure 7 text says ("the maximum displacement is more than 90 um").
    p.y0 = (Eigen::VectorXd(8) << 90, 60, 45, 30, 35, 50, 40, 55).finished();
    return p;
  }();
  return d;
}

}  // namespace rtb
