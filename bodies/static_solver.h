// Static equilibrium of the truth plant: Newton iterations on Simbody's own generalized forces with the
// sparse tangent stiffness of the elements, factorised once (SimplicialLDLT, AMD ordering) and reused across
// load cases. Converged when the generalized-force residual |r| is below `tolerance` times the load scale
// |f_0| (the generalized force of the undeformed structure under the load), or, for loads so small that this
// lies below what double precision can resolve, when |r| stops halving below the round-off floor: coordinate j
// carries rounding eps h (translations, h the largest element size) or eps (rotations), which the stiffness turns
// into a residual of about sum_j |K_ij| eps h_j on row i. The result says which criterion ended the iterations.
// A structure that can move without deforming is reported as a ModelError naming the free motion.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "bodies/truth_plant.h"

namespace rtb::bodies {

struct StaticOptions {
  double tolerance = 1e-9;   // relative residual
  int max_iterations = 20;
};

struct StaticResult {
  std::string name;
  int iterations = 0;
  double residual_rel = 0;             // final |r| / |f_0|
  double floor_rel = 0;                // round-off floor / |f_0|
  bool at_floor = false;               // ended at the round-off floor rather than at `tolerance`
  Eigen::MatrixX3d displacement;       // per model node [m]
  Eigen::MatrixX3d rotation;           // per model node, rotation vector [rad]
  Eigen::VectorXd actuator_voltage;    // applied after the limits [V]
  Eigen::VectorXd actuator_force;      // K_T (free stroke - elongation) [N], > 0 pushes the reflector out
  std::vector<VoltageClamp> clamps;
  double seconds = 0;
};

class StaticSolver {
 public:
  // Assembles and factorises the tangent stiffness; throws ModelError for an unsupported structure.
  explicit StaticSolver(TruthPlant& plant, StaticOptions options = {});
  ~StaticSolver();

  StaticResult solve(const ModelLoadCase& load);
  // Solves K x = f for a generalized-force vector with the stored factorisation (linear response).
  Eigen::VectorXd solve_linear(const Eigen::VectorXd& f) const;

  double assemble_seconds() const { return assemble_s_; }
  double factor_seconds() const { return factor_s_; }
  const Eigen::SparseMatrix<double>& stiffness() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  TruthPlant& plant_;
  StaticOptions options_;
  double assemble_s_ = 0, factor_s_ = 0;
  double residual_floor_ = 0;
};

// Human description of the rigid motions the stiffness cannot resist ("the structure containing plate
// 'lower_left' (225 nodes) can translate along z"), empty if none; `K` in the plant's generalized speeds.
std::vector<std::string> find_free_motions(TruthPlant& plant, const Eigen::SparseMatrix<double>& K);

}  // namespace rtb::bodies
