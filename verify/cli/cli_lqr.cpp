// `rtb lqr`: discrete LQR design from matrices in CSV files (paper Eq. 19-23; A = I when --a is omitted).
// Prints K, S, the closed-loop eigenvalues of A - BK and the relative Riccati residual, as text or JSON.
#include <Eigen/Core>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/error.h"
#include "lqr/csv_matrix.h"
#include "lqr/dlqr.h"
#include "verify/cli/cli_commands.h"
#include "verify/cli/cli_options.h"

namespace rtb::verify {
namespace {

struct LqrOptions {
  std::string a, b, q, q_diag, r, r_diag;
  bool json = false;
};

nlohmann::json matrix_json(const Eigen::MatrixXd& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

// A weight from either a CSV file or a diagonal list; exactly one must be given.
Eigen::MatrixXd weight(const std::string& file, const std::string& diag, const char* name, Eigen::Index size) {
  const std::string opt = std::string("--") + name;
  if (file.empty() == diag.empty())
    throw ConfigError("give exactly one of " + opt + " FILE and " + opt + "-diag LIST");
  Eigen::MatrixXd W;
  if (!file.empty()) {
    W = lqr::read_csv_matrix(file);
  } else {
    const Eigen::VectorXd d = lqr::parse_number_list(diag, opt + "-diag");
    if (d.size() != size)
      throw ConfigError(opt + "-diag has " + std::to_string(d.size()) + " entries, need " + std::to_string(size));
    W = d.asDiagonal();
  }
  return W;
}

void run_lqr(const LqrOptions& o) {
  const Eigen::MatrixXd B = lqr::read_csv_matrix(o.b);
  const Eigen::MatrixXd A =
      o.a.empty() ? Eigen::MatrixXd(Eigen::MatrixXd::Identity(B.rows(), B.rows())) : lqr::read_csv_matrix(o.a);
  const Eigen::MatrixXd Q = weight(o.q, o.q_diag, "q", A.rows());
  const Eigen::MatrixXd R = weight(o.r, o.r_diag, "r", B.cols());
  const lqr::LqrDesign d = lqr::dlqr(A, B, Q, R);
  if (o.json) {
    nlohmann::json eig = nlohmann::json::array();
    for (Eigen::Index i = 0; i < d.closed_loop_eigenvalues.size(); ++i)
      eig.push_back({d.closed_loop_eigenvalues(i).real(), d.closed_loop_eigenvalues(i).imag()});
    nlohmann::json out = {{"K", matrix_json(d.K)}, {"S", matrix_json(d.S)}, {"closed_loop_eigenvalues", eig},
                          {"residual", d.residual}, {"riccati_path", lqr::dare_path_name(d.riccati_path)}};
    std::cout << out.dump(2) << "\n";
    return;
  }
  const Eigen::IOFormat csv(Eigen::FullPrecision, Eigen::DontAlignCols, ", ", "\n");
  std::cout << "K (u = -K x), " << d.K.rows() << " x " << d.K.cols() << ":\n" << d.K.format(csv) << "\n\n";
  std::cout << "S, " << d.S.rows() << " x " << d.S.cols() << ":\n" << d.S.format(csv) << "\n\n";
  std::cout << "closed-loop eigenvalues of A - BK (re, im, |lambda|):\n";
  for (Eigen::Index i = 0; i < d.closed_loop_eigenvalues.size(); ++i) {
    const auto z = d.closed_loop_eigenvalues(i);
    std::cout << z.real() << ", " << z.imag() << ", " << std::abs(z) << "\n";
  }
  std::cout << "\nrelative Riccati residual: " << d.residual << " (" << lqr::dare_path_name(d.riccati_path)
            << " path)\n";
}

}  // namespace

void add_lqr_command(CLI::App& root) {
  auto opts = std::make_shared<LqrOptions>();
  auto* cmd = root.add_subcommand(
      "lqr", "Discrete LQR for x(k+1) = A x(k) + B u(k), J = sum x'Qx + u'Ru (A = I if --a is omitted)");
  cmd->add_option("--b", opts->b, "Input matrix B as CSV (n x m; the paper's Z)")->required();
  cmd->add_option("--a", opts->a, "State matrix A as CSV (n x n); default identity");
  auto* q = cmd->add_option("--q", opts->q, "State weight Q as CSV (n x n)");
  auto* qd = cmd->add_option("--q-diag", opts->q_diag, "Diagonal of Q, comma separated");
  auto* r = cmd->add_option("--r", opts->r, "Control weight R as CSV (m x m)");
  auto* rd = cmd->add_option("--r-diag", opts->r_diag, "Diagonal of R, comma separated");
  q->excludes(qd);
  r->excludes(rd);
  add_json_flag(cmd, opts->json, "Print {K, S, closed_loop_eigenvalues, residual, riccati_path} as JSON");
  cmd->callback([opts] { run_lqr(*opts); });
}

}  // namespace rtb::verify
