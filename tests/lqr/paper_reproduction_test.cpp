// Reproduction of the paper's controller results on its published data (examples/paper_lower_left):
// dlqr on Table 1's Z with the Section 4 weights against SB02OD and against Table 3, and the Figure 6
// comparison as data. Reads the paper's data file beside the repository, when present, only to check that the
// shipped copy in examples/paper_lower_left/ matches it.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "lqr/controller_comparison.h"
#include "core/number_format.h"
#include "lqr/csv_matrix.h"
#include "lqr/dlqr.h"
#include "lqr/sb02od_reference.h"
#include "paper_tables.h"

namespace {

using namespace rtb::lqr;
namespace fs = std::filesystem;

using paper_fixture::example;
using Paper = paper_fixture::PaperTables;

// Cost matrix of any stabilising gain K on x+ = (I - Z K) x: P = Acl' P Acl + Q + K'RK (Stein equation),
// solved by Kronecker vectorisation (n = 8: 64 unknowns).
Eigen::MatrixXd cost_of_gain(const Eigen::MatrixXd& Z, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                             const Eigen::MatrixXd& K) {
  const Eigen::Index n = Z.rows();
  const Eigen::MatrixXd Acl = Eigen::MatrixXd::Identity(n, n) - Z * K;
  const Eigen::MatrixXd W = Q + K.transpose() * R * K;
  Eigen::MatrixXd L = Eigen::MatrixXd::Identity(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) L.block(i * n, j * n, n, n) -= Acl(j, i) * Acl.transpose();
  // vec(Acl' P Acl) = (Acl' kron Acl') vec(P); column-major vec.
  const Eigen::VectorXd p = L.partialPivLu().solve(Eigen::Map<const Eigen::VectorXd>(W.data(), n * n));
  Eigen::MatrixXd P = Eigen::Map<const Eigen::MatrixXd>(p.data(), n, n);
  return 0.5 * (P + P.transpose());
}

TEST(LqrPaperReproduction, ShippedDataMatchesPaperDataJsonWhenPresent) {
  // The paper's tables as machine-readable JSON (Tian et al., Sensors 16(10) 1632, 2016, Tables 1 and 3; see
  // docs/references.md) are not part of the project: give their file in RTB_PAPER_DATA_JSON to check that the
  // shipped examples/paper_lower_left/ CSVs transcribe them.
  const char* env = std::getenv("RTB_PAPER_DATA_JSON");
  if (!env || !fs::exists(env)) GTEST_SKIP() << "RTB_PAPER_DATA_JSON does not name the paper's data file";
  const fs::path json = env;
  std::ifstream in(json);
  const auto d = nlohmann::json::parse(in);
  const Paper p;
  const auto z = d.at("table1_transfer_matrix_Z_lower_left_plate");
  const auto k = d.at("table3_feedback_matrix_K_lower_left_plate");
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      EXPECT_EQ(p.Z(i, j), z.at(i).at(j).get<double>());
      EXPECT_EQ(p.K_table3(i, j), k.at(i).at(j).get<double>());
    }
  const Eigen::MatrixXd& t2 = p.table2;
  const auto rows = d.at("table2_model_vs_ansys").at("rows");
  ASSERT_EQ(t2.rows(), Eigen::Index(rows.size()));
  for (int i = 0; i < int(rows.size()); ++i)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(t2(i, c), rows.at(i).at(c).get<double>());
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(p.Q(i, i), d.at("lqr_weights").at("Q_diag").at(i).get<double>());
    EXPECT_EQ(p.R(i, i), d.at("lqr_weights").at("R_diag").at(i).get<double>());
  }
}

TEST(LqrPaperReproduction, LqrOnTable1AgreesWithSb02odAndIsReportedAgainstTable3) {
  const Paper p;
  const LqrDesign d = dlqr_adjustment(p.Z, p.Q, p.R);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(8, 8);
  const Sb02odResult ref = sb02od_dare(I, p.Z, p.Q, p.R);
  const Eigen::MatrixXd K_ref = (p.Z.transpose() * ref.X * p.Z + p.R).llt().solve(p.Z.transpose() * ref.X);
  // Requirements: residual <= 1e-12, agreement with SB02OD to 1e-10 (both backward stable; SB02OD's
  // rcond 0.22 says the problem is well conditioned).
  EXPECT_LE(d.residual, 1e-12);
  EXPECT_LE((d.S - ref.X).norm() / ref.X.norm(), 1e-10);
  EXPECT_LE((d.K - K_ref).norm() / K_ref.norm(), 1e-10);
  EXPECT_LT(std::abs(d.closed_loop_eigenvalues(0)), 1.0);

  // Table 3 cannot be matched exactly (Z is printed to four digits); report the difference, and the
  // first-order worst case of rounding every Z entry by 5e-5 (sum of |dK/dZ_ij|_F 5e-5, central
  // differences with h = 1e-6: truncation O(h^2) far below the 5e-5 perturbation).
  const double diff = (d.K - p.K_table3).norm() / p.K_table3.norm();
  double rounding_bound = 0.0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      Eigen::MatrixXd Zp = p.Z, Zm = p.Z;
      Zp(i, j) += 1e-6;
      Zm(i, j) -= 1e-6;
      const Eigen::MatrixXd dK = (dlqr_adjustment(Zp, p.Q, p.R).K - dlqr_adjustment(Zm, p.Q, p.R).K) / 2e-6;
      rounding_bound += dK.norm() * 5e-5;
    }
  rounding_bound /= p.K_table3.norm();
  std::cout.precision(10);
  std::cout << "relative residual " << d.residual << ", ||S - S_sb02od||_F / ||S_sb02od||_F = "
            << (d.S - ref.X).norm() / ref.X.norm() << ", SB02OD rcond " << ref.rcond << "\n";
  std::cout << "K(1,1) = " << d.K(0, 0) << " (Table 3: " << p.K_table3(0, 0) << ")\n"
            << "||K - K_table3||_F / ||K_table3||_F = " << diff << "\n"
            << "first-order worst case from four-digit rounding of Table 1: " << rounding_bound << "\n"
            << "largest entry difference: " << (d.K - p.K_table3).cwiseAbs().maxCoeff() << "\n";
  RecordProperty("table3_relative_difference", rtb::format_number(diff, 6));
  RecordProperty("table1_rounding_bound", rtb::format_number(rounding_bound, 6));
  // The finding of docs/lqr.md: the difference from Table 3 (7.6 %) exceeds what rounding Table 1 to its printed
  // digits can explain to first order (1.8 %; second order is ~(5e-5 / 0.05)^2 = 1e-6 relative, negligible), so the
  // published Table 3 is not the exact dlqr of the published Table 1 and its Q, R.
  EXPECT_GT(diff, rounding_bound);

  // What can be asserted about Table 3: it is a stabilising gain for Table 1's model, and (LQR
  // optimality) its cost matrix exceeds S: P(K_table3) - S >= 0.
  Eigen::EigenSolver<Eigen::MatrixXd> es(I - p.Z * p.K_table3, false);
  EXPECT_LT(es.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
  const Eigen::MatrixXd P = cost_of_gain(p.Z, p.Q, p.R, p.K_table3);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> gap(P - d.S);
  // The Kronecker solve has error ~ cond(L) eps ||P||; -1e-9 ||S|| is that floor.
  EXPECT_GE(gap.eigenvalues()(0), -1e-9 * d.S.norm());
  // The optimal gain's own cost matrix is S (the same Stein equation, its fixed point).
  EXPECT_LE((cost_of_gain(p.Z, p.Q, p.R, d.K) - d.S).norm(), 1e-9 * d.S.norm());
}

TEST(LqrPaperReproduction, Figure6ComparisonAsData) {
  const Paper p;
  const Eigen::VectorXd y0 = (Eigen::VectorXd(8) << 90, 60, 45, 30, 35, 50, 40, 55).finished();
  const int steps = 60;
  const auto runs = compare_pi_and_lqr(p.Z, p.Q, p.R, y0, steps, PiTuning{}, ActuatorLimits::unlimited(8));
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].controller, "single_loop_pi");
  EXPECT_EQ(runs[1].controller, "multivariable_pi");
  EXPECT_EQ(runs[2].controller, "lqr");
  // LQR: node 1 error bounded by ||(I - ZK)^k|| |y0|; the spectral radius is 0.174, so by step 10 the
  // error is below 1e-6 of the start whatever the transient constant (measured ||(I-ZK)^10|| ~ 1e-8).
  EXPECT_LT(std::abs(runs[2].y(10, 0)), 1e-6 * y0(0));
  // Multivariable PI: poles 0.62 and -0.32 for every node: 0.62^60 ~ 4e-13.
  EXPECT_LT(std::abs(runs[1].y(steps, 0)), 1e-9 * y0(0));
  // Detuned single-loop PI: converges, slowly (slowest mode mu = 0.042 of Z diag(Z)^-1).
  EXPECT_LT(runs[0].y.row(steps).norm(), runs[0].y.row(0).norm());
  // The per-step data are in the CSV, one row per controller and step.
  const std::string csv = trajectories_csv(runs);
  std::istringstream lines(csv);
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("controller,step,y_1,", 0), 0u);
  int count = 0;
  while (std::getline(lines, line)) {
    if (count == steps + 1 + 5) {  // multivariable_pi, step 5
      EXPECT_EQ(line.rfind("multivariable_pi,5,", 0), 0u) << line;
      const double y1 = std::stod(line.substr(std::string("multivariable_pi,5,").size()));
      EXPECT_NEAR(y1, runs[1].y(5, 0), 1e-11 * y0(0));  // 12 significant digits written
    }
    ++count;
  }
  EXPECT_EQ(count, 3 * (steps + 1));
  const fs::path out = fs::temp_directory_path() / "rtb_lqr_figure6_test.csv";
  write_trajectories_csv(out, runs);
  std::ifstream back(out);
  std::stringstream all;
  all << back.rdbuf();
  EXPECT_EQ(all.str(), csv);
  fs::remove(out);
}

}  // namespace
