// The adjustment aimed at the pattern (verify/surface/path_error_weights.h, AdjustmentTarget::Pattern): the
// second-order loss of boresight gain, 10 log10(e) k^2 var_c(delta), against the far field summed directly over the
// same aperture, with the feed's and with a uniform illumination; on the truth plant, the pattern target's
// setting against the unweighted (surface) and the paper's (zero) targets.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <complex>

#include "bodies/static_solver.h"
#include "core/spec_json.h"
#include "core/number_format.h"
#include "lqr/weighted_correction.h"
#include "rf/far_field.h"
#include "verify/adjustment/adjustment_loop.h"
#include "verify/adjustment/shape_controller_design.h"
#include "verify/surface/path_error_weights.h"
#include "verify/thermal/thermal_load.h"

namespace rtb::verify {
namespace {

constexpr double kFrequency = 183.31e9;
constexpr double kTaper = -12.0;
const double kDbPerNeper = 10.0 * std::log10(std::exp(1.0));  // 10 log10(e): dB per unit of -ln(G / G0)

std::vector<int> all_plate_nodes(const bodies::StructureModel& model) {
  std::vector<int> nodes;
  for (const auto& ids : model.plate_nodes) nodes.insert(nodes.end(), ids.begin(), ids.end());
  return nodes;
}

// Boresight gain of the node aperture with these normal displacements, relative to the same aperture's ideal
// surface [dB, >= 0 for a loss]; `uniform`: every point's field amplitude the same.
double boresight_loss_db(const bodies::StructureModel& model, const std::vector<int>& nodes, const Eigen::VectorXd& dn,
                         bool uniform) {
  auto field = rf::reflector_aperture(node_reflector_surface(model, nodes, dn, kFrequency, kTaper)).field;
  if (uniform) field.amplitude.setConstant(1.0);
  const double g = std::norm(rf::far_field_at(field, 0, 0));
  const double g0 = std::norm(rf::far_field_at(rf::ideal_aperture(field), 0, 0));
  return -10.0 * std::log10(g / g0);
}

// The remainder of the second-order loss: with phi the centred phase k (delta - <delta>), V = <phi^2>,
// |<exp(-j phi)>|^2 = <cos phi>^2 + <sin phi>^2 = 1 - V + V^2 / 4 + <phi^4> / 12 + O(phi^6) (<sin phi> = -<phi^3>/6
// is O(phi^3), its square O(phi^6)), so -ln(G / G0) = V + V^2 / 4 - <phi^4> / 12 + O(phi^6). Bound: twice the
// fourth-order terms (the sixth-order ones are smaller by phi_max^2 / 30 < 0.01 for phi_max < 0.5 rad) [dB].
double fourth_order_bound_db(const lqr::WeightedErrorMetric& m, const Eigen::VectorXd& dn) {
  const double k = 2.0 * M_PI * kFrequency / 299792458.0;
  const Eigen::VectorXd d = m.scale.cwiseProduct(dn);
  const double mean = m.weight.dot(d) / m.weight.sum();
  const Eigen::VectorXd phi = k * (d.array() - mean).matrix();
  const double v = m.weight.dot(phi.cwiseAbs2()) / m.weight.sum();
  const double mu4 = m.weight.dot(phi.array().pow(4).matrix()) / m.weight.sum();
  EXPECT_LT(phi.cwiseAbs().maxCoeff(), 0.5) << "the expansion's bound assumes small phases";
  return 2.0 * kDbPerNeper * (v * v / 4 + mu4 / 12);
}

TEST(VerifyPathErrorWeights, SecondOrderLossIsTheFarFieldsOnBoresight) {
  const auto model = bodies::build_structure_model(load_spec_or_default(""));
  const auto nodes = all_plate_nodes(model);
  // A smooth structured error with a piston, a tilt and a ripple, ~20 um: phases ~0.15 rad at 183 GHz.
  Eigen::VectorXd dn(Eigen::Index(nodes.size()));
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto& x = model.nodes[std::size_t(nodes[i])].position;
    dn[Eigen::Index(i)] = 10e-6 + 6e-6 * x.x() + 12e-6 * std::cos(2.0 * M_PI * x.y() / 2.0) - 4e-6 * x.x() * x.y();
  }
  for (const auto illumination : {Illumination::Feed, Illumination::Uniform}) {
    const bool uniform = illumination == Illumination::Uniform;
    const auto metric = path_error_metric(model, nodes, kTaper, illumination);
    const double predicted = path_variance_gain_loss_db(lqr::weighted_variance(metric, dn), kFrequency);
    const double actual = boresight_loss_db(model, nodes, dn, uniform);
    const double tol = fourth_order_bound_db(metric, dn);
    RecordProperty(uniform ? "uniform_loss_db" : "feed_loss_db", format_number(actual, 6));
    EXPECT_NEAR(actual, predicted, tol) << (uniform ? "uniform" : "feed") << " illumination";
    if (!uniform) {
      // The weights are the field amplitude times the area: the power density a^2 in their place misses the far
      // field by more than the expansion's remainder (the test tells the two apart).
      auto power = metric;
      power.weight = metric.weight.cwiseProduct(
          rf::reflector_aperture(node_reflector_surface(model, nodes, dn, kFrequency, kTaper)).field.amplitude);
      EXPECT_GT(std::abs(path_variance_gain_loss_db(lqr::weighted_variance(power, dn), kFrequency) - actual), tol);
    }
  }
}

TEST(VerifyPatternTarget, WeightedTargetLosesLessBoresightGainThanTheUnweighted) {
  // The whole antenna's actuators, stacks of unlimited stroke, from the equinox deformation (12 h).
  bodies::TruthPlant plant(bodies::build_structure_model(with_unlimited_stroke(load_spec_or_default(""))));
  bodies::StaticSolver solver(plant);
  const auto& model = plant.model();
  AdjustmentPlant adj(solver, model, adjustment_set(model, "all"), equinox_load_case(model));
  const auto inf = adj.measure_influence();
  const auto initial = adj.apply(Eigen::VectorXd::Zero(Eigen::Index(adj.set().actuators.size())));
  const auto& nodes = adj.set().panel_nodes;
  const auto feed = path_error_metric(model, nodes, kTaper, Illumination::Feed);
  const auto flat = path_error_metric(model, nodes, kTaper, Illumination::Uniform);
  const auto best_pattern = lqr::weighted_correction(inf.panel, initial.panel, feed);
  const auto best_surface = lqr::weighted_correction(inf.panel, initial.panel, flat);
  const Eigen::VectorXd tau_zero = -inf.sensors.fullPivLu().solve(initial.sensors);  // sensors to zero

  // Each setting applied on the truth plant. The truth is geometrically nonlinear: its panel differs from the
  // linear prediction x = x0 + P tau (on which the theory is exact) by a measured eps. J is a weighted variance, so
  // J(x + eps) = J(x) + 2 cov_c(x, eps) + J(eps) with |cov_c| <= sqrt(J(x) J(eps)) (Cauchy-Schwarz): the
  // linearisation moves the loss by at most 10 log10(e) k^2 (2 sqrt(J(x) J(eps)) + J(eps)).
  struct Setting {
    const char* name;
    Eigen::VectorXd tau;
    double j_linear = 0, loss = 0, bound = 0;
  };
  std::vector<Setting> settings{{"pattern", best_pattern.tau}, {"surface", best_surface.tau}, {"zero", tau_zero}};
  for (auto& s : settings) {
    const Eigen::VectorXd linear = initial.panel + inf.panel * s.tau;
    const Eigen::VectorXd truth = adj.apply(s.tau).panel;
    s.j_linear = lqr::weighted_variance(feed, linear);
    const double j_eps = lqr::weighted_variance(feed, truth - linear);
    s.loss = boresight_loss_db(model, nodes, truth, false);
    s.bound = fourth_order_bound_db(feed, truth) +
              path_variance_gain_loss_db(2 * std::sqrt(s.j_linear * j_eps) + j_eps, kFrequency);
    RecordProperty(std::string(s.name) + "_boresight_loss_db", format_number(s.loss, 6));
    RecordProperty(std::string(s.name) + "_tolerance_db", format_number(s.bound, 6));
  }
  // tau_pattern minimises J_feed over every setting, so J_feed(tau) - J_feed(tau_pattern) = |M P (tau - tau_p)|^2 /
  // sum c >= 0 (exactly, J is quadratic), strictly where M P (tau - tau_p) != 0. The far-field loss follows it to
  // the remainder and linearisation bounds of both settings; the theory's margin must exceed them for "strictly".
  const auto& p = settings[0];
  EXPECT_NEAR(p.j_linear, best_pattern.after, 1e-9 * best_pattern.before);  // round-off of the two evaluations
  for (std::size_t i = 1; i < settings.size(); ++i) {
    const auto& s = settings[i];
    const double margin = path_variance_gain_loss_db(s.j_linear - p.j_linear, kFrequency);
    const double tol = p.bound + s.bound;
    RecordProperty(std::string(s.name) + "_margin_db", format_number(margin, 6));
    EXPECT_GT(margin, tol) << s.name << ": the theory's margin is within the tolerance";
    EXPECT_GT(s.loss - p.loss, margin - tol) << s.name;
    EXPECT_LT(s.loss - p.loss, margin + tol) << s.name;
  }
  const Eigen::VectorXd pattern_panel = adj.apply(p.tau).panel;

  // The closed loop with the pattern target reaches tau_pattern: LQR on the measured Z converges at its spectral
  // radius r (r^8 ~ 1e-14 here) to the set point, up to the linearisation (theta ~ 1e-3 of the correction per step,
  // the plate rotations of the thermal case, as in adjustment_test.cpp; 8 steps).
  auto d = design_shape_controller(ControllerKind::Lqr, inf.sensors, inf.sensors, plant_force_limits(adj));
  AdjustmentOptions o;
  o.target = AdjustmentTarget::Pattern;
  o.max_steps = 8;
  const auto run = run_adjustment(adj, *d.controller, o, &inf);
  const double theta = 1e-3;
  EXPECT_LT((run.after().panel - pattern_panel).norm(),
            (8 * theta + std::pow(d.radius_on_truth, 8)) * (initial.panel - pattern_panel).norm());
}

}  // namespace
}  // namespace rtb::verify
