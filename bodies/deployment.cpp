// Deployment and latching on Simbody (see deployment.h): bus + retainer on a Free (orbit) or Weld (rig)
// mobilizer, wing plates on Pin mobilizers with torsion spring, damper and hard stop; hold-down release by
// scheduled events, latches by triggered events with a momentum-conserving plastic impulse followed by
// MobilizedBody::lockAt (enabling a constraint alone in the handler makes the integrator fail; lockAt works,
// docs/references.md, platform facts). The mobilizer coordinate is
// q = theta - theta_deployed, so q = -theta_deployed is stowed and q = 0 deployed.
#include "bodies/deployment.h"

#include "core/number_format.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "Simbody.h"
#include "bodies/latch_settling.h"
#include "bodies/plate_mesher.h"
#include "bodies/sweep_clearance.h"
#include "bodies/shell_section.h"
#include "core/error.h"

namespace rtb::bodies {
namespace {

struct HingeData {
  HingeSpec hinge;
  DeploymentHingeSpec drive;
  int plate = -1;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();  // positive rotation deploys
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  RigidMassProperties mass;                        // the whole moving body, deployed configuration, antenna frame
  RigidMassProperties hardware;                    // hinge and latch masses at the hinge line's midpoint
  std::shared_ptr<const WingReduction> wing;       // Craig-Bampton wing (flexible), or null
  std::vector<int> stack_nodes;                    // plate mesh nodes of its stacks (all nodes when none)
  double q0() const { return drive.preload / drive.stiffness; }  // spring neutral in mobilizer q
  double q_stowed() const { return -hinge.deployed_angle; }
  double q_latch() const { return drive.latch_offset; }
  double stop_low() const { return q_stowed() - drive.stop_overtravel; }
  double stop_high() const { return q_latch() + drive.stop_overtravel; }
  bool compliant() const { return drive.latch && drive.latch_model == DeploymentHingeSpec::LatchModel::Compliant; }
  // Hunt-Crossley stop force of Force::MobilityLinearStop and its conservative part -k x.
  double stop_force(double q, double u, double* conservative) const {
    const double k = drive.stop_stiffness, d = drive.stop_dissipation;
    double x = 0, f = 0;
    if (q > stop_high()) {
      x = q - stop_high();
      f = std::min(0.0, -k * x * (1 + d * u));
    } else if (q < stop_low()) {
      x = q - stop_low();
      f = std::max(0.0, -k * x * (1 - d * u));
    }
    *conservative = -k * x;
    return f;
  }
  // Compliant latch contact torque and its conservative part: the latch face at q_latch always, the pawl at
  // q_latch - play once engaged; a contact only pushes.
  double latch_force(double q, double u, bool engaged, double* conservative) const {
    const double k = drive.latch_stiffness, c = drive.latch_damping;
    double x = 0, f = 0;
    if (!compliant()) {
    } else if (q > q_latch()) {
      x = q - q_latch();
      f = std::min(0.0, -k * x - c * u);
    } else if (engaged && q < q_latch() - drive.latch_play) {
      x = q - (q_latch() - drive.latch_play);
      f = std::max(0.0, -k * x - c * u);
    }
    *conservative = -k * x;
    return f;
  }
  double latch_energy(double q, bool engaged) const {
    if (!compliant()) return 0;
    double c = 0;
    latch_force(q, 0, engaged, &c);
    return c * c / (2 * drive.latch_stiffness);
  }
  double torque(double q, double u, bool engaged) const {
    double c = 0;
    return drive.stiffness * (q0() - q) - drive.damping * u + stop_force(q, u, &c) + latch_force(q, u, engaged, &c);
  }
  double dissipation_power(double q, double u, bool engaged) const {
    double c = 0;
    const double f = stop_force(q, u, &c);
    double cl = 0;
    const double fl = latch_force(q, u, engaged, &cl);
    return drive.damping * u * u - (f - c) * u - (fl - cl) * u;
  }
};

Eigen::Matrix3d rotation(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

double areal_mass_of(const PlateMaterial& m) {
  const auto& l = m.layer;
  if (m.kind == PlateMaterial::Kind::Sandwich) {
    return sandwich_shell_section(l.E, l.nu, l.thickness, l.density, l.cte, m.core.G_L, m.core.G_W, m.core.density,
                                      m.core.thickness).areal_mass;
  }
  return isotropic_shell_section(l.E, l.nu, l.thickness, l.density, l.cte).areal_mass;
}

SimTK::Vec3 vec(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
Eigen::Vector3d vec(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

// The pose of a body whose frame X_GB has its origin at `origin` (antenna frame, deployed configuration).
RigidPose pose_of(const SimTK::Transform& X, const Eigen::Vector3d& origin) {
  RigidPose p;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.rotation(i, j) = X.R().asMat33()(i, j);
  p.translation = vec(X.p()) - p.rotation * origin;
  return p;
}

SimTK::MassProperties mass_about(const RigidMassProperties& m, const Eigen::Vector3d& origin) {
  const Eigen::Matrix3d I = m.inertia_about(origin);
  return SimTK::MassProperties(m.mass, vec(Eigen::Vector3d(m.centre - origin)),
                               SimTK::Inertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
}

// Smallest clear gap between the stowed plates: for every node of one plate over the other plate's projected
// triangles, the vertical distance between the mid-surfaces minus the half thicknesses. The stowed plates lie
// within a few degrees of horizontal, so the vertical gap is the normal gap to within cos(slope).
double clearance(const std::vector<SurfaceMesh>& meshes, const std::vector<double>& thickness) {
  double gap = std::numeric_limits<double>::infinity();
  for (size_t a = 0; a < meshes.size(); ++a) {
    for (size_t b = 0; b < meshes.size(); ++b) {
      if (a == b) continue;
      const auto& B = meshes[b];
      // Projected bounding box of each quad of B: most node-quad pairs are rejected by it.
      Eigen::MatrixX4d box(B.quads.rows(), 4);
      for (Eigen::Index c = 0; c < B.quads.rows(); ++c) {
        box.row(c) << 1e300, -1e300, 1e300, -1e300;
        for (int k = 0; k < 4; ++k) {
          const auto v = B.nodes.row(B.quads(c, k));
          box(c, 0) = std::min(box(c, 0), v(0));
          box(c, 1) = std::max(box(c, 1), v(0));
          box(c, 2) = std::min(box(c, 2), v(1));
          box(c, 3) = std::max(box(c, 3), v(1));
        }
      }
      for (Eigen::Index i = 0; i < meshes[a].nodes.rows(); ++i) {
        const Eigen::Vector3d p = meshes[a].nodes.row(i);
        for (Eigen::Index c = 0; c < B.quads.rows(); ++c) {
          if (p.x() < box(c, 0) - 1e-9 || p.x() > box(c, 1) + 1e-9 || p.y() < box(c, 2) - 1e-9 ||
              p.y() > box(c, 3) + 1e-9) {
            continue;
          }
          const auto q = B.quads.row(c);
          for (const auto& t : {std::array<int, 3>{q(0), q(1), q(2)}, std::array<int, 3>{q(0), q(2), q(3)}}) {
            const Eigen::Vector3d v0 = B.nodes.row(t[0]), v1 = B.nodes.row(t[1]), v2 = B.nodes.row(t[2]);
            Eigen::Matrix2d T;
            T << v1.x() - v0.x(), v2.x() - v0.x(), v1.y() - v0.y(), v2.y() - v0.y();
            if (std::abs(T.determinant()) < 1e-14) continue;
            const Eigen::Vector2d l = T.inverse() * Eigen::Vector2d(p.x() - v0.x(), p.y() - v0.y());
            const double eps = 1e-9;
            if (l(0) < -eps || l(1) < -eps || l(0) + l(1) > 1 + eps) continue;
            const double z = v0.z() + l(0) * (v1.z() - v0.z()) + l(1) * (v2.z() - v0.z());
            gap = std::min(gap, std::abs(p.z() - z) - 0.5 * (thickness[a] + thickness[b]));
          }
        }
      }
    }
  }
  return gap;
}

// Compliant latch of one hinge (Force::Custom): the contact torque on the pin and its potential; whether the pawl
// has engaged is a discrete state variable of the force subsystem, set by EngageHandler.
class CompliantLatch : public SimTK::Force::Custom::Implementation {
 public:
  CompliantLatch(const SimTK::GeneralForceSubsystem& forces, const HingeData* h, SimTK::MobilizedBody::Pin pin)
      : forces_(forces), h_(h), pin_(pin) {}
  void realizeTopology(SimTK::State& s) const override {
    index_ = forces_.allocateDiscreteVariable(s, SimTK::Stage::Dynamics, new SimTK::Value<bool>(false));
  }
  bool engaged(const SimTK::State& s) const {
    return SimTK::Value<bool>::downcast(forces_.getDiscreteVariable(s, index_)).get();
  }
  void engage(SimTK::State& s) const { SimTK::Value<bool>::updDowncast(forces_.updDiscreteVariable(s, index_)).upd() = true; }
  double torque(const SimTK::State& s) const {
    double c = 0;
    return h_->latch_force(pin_.getOneQ(s, 0), pin_.getOneU(s, 0), engaged(s), &c);
  }
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility) const override {
    pin_.applyOneMobilityForce(s, 0, torque(s), mobility);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
    return h_->latch_energy(pin_.getOneQ(s, 0), engaged(s));
  }

 private:
  const SimTK::GeneralForceSubsystem& forces_;
  const HingeData* h_;
  SimTK::MobilizedBody::Pin pin_;
  mutable SimTK::DiscreteVariableIndex index_;
};

// A modal body's mobility and its modal damper (the dissipation bookkeeping).
struct ModalDamper {
  SimTK::MobilizedBody body;
  double c = 0;                       // [N s/m] or [N m s/rad]
};

// Power dissipated by the hinge dampers, stops and compliant latches and the modal dampers, integrated by
// Measure::Integrate alongside the motion.
struct DissipationSources {
  const std::vector<HingeData>* hinges = nullptr;
  const std::vector<SimTK::MobilizedBody::Pin>* pins = nullptr;
  std::vector<const CompliantLatch*> latches;  // per hinge, null without a compliant latch
  std::vector<ModalDamper> modal;
  double power(const SimTK::State& s) const {
    double value = 0;
    for (size_t i = 0; i < hinges->size(); ++i) {
      const auto& pin = (*pins)[i];
      value += (*hinges)[i].dissipation_power(pin.getOneQ(s, 0), pin.getOneU(s, 0), latches[i] && latches[i]->engaged(s));
    }
    for (const auto& m : modal) value += m.c * m.body.getOneU(s, 0) * m.body.getOneU(s, 0);
    return value;
  }
};

// A power (of the dissipation sources) integrated by Measure::Integrate alongside the motion.
class DissipationPower : public SimTK::Measure_<SimTK::Real> {
 public:
  class Implementation;
  DissipationPower(SimTK::Subsystem& sub, std::function<double(const SimTK::State&)> power);
};

class DissipationPower::Implementation : public SimTK::Measure_<SimTK::Real>::Implementation {
 public:
  explicit Implementation(std::function<double(const SimTK::State&)> p)
      : SimTK::Measure_<SimTK::Real>::Implementation(0.0, 1), power_(std::move(p)) {}
  Implementation* cloneVirtual() const override { return new Implementation(*this); }
  int getNumTimeDerivativesVirtual() const override { return 0; }
  SimTK::Stage getDependsOnStageVirtual(int) const override { return SimTK::Stage::Velocity; }
  void calcCachedValueVirtual(const SimTK::State& s, int, SimTK::Real& value) const override { value = power_(s); }

 private:
  std::function<double(const SimTK::State&)> power_;
};

DissipationPower::DissipationPower(SimTK::Subsystem& sub, std::function<double(const SimTK::State&)> power)
    : SimTK::Measure_<SimTK::Real>(sub, new Implementation(std::move(power)), SimTK::AbstractMeasure::SetHandle()) {}

struct LatchLog {
  std::vector<double> time, impulse, energy_loss, rate;
  double total_loss = 0;
};

// Holds a stowed plate until its release time (the hold-down of the sequence).
class ReleaseHandler : public SimTK::ScheduledEventHandler {
 public:
  ReleaseHandler(SimTK::MobilizedBody::Pin pin, double t) : pin_(pin), t_(t) {}
  SimTK::Real getNextEventTime(const SimTK::State& s, bool include_current) const override {
    const double now = s.getTime();
    return (t_ > now || (include_current && t_ == now)) ? t_ : SimTK::Infinity;
  }
  void handleEvent(SimTK::State& s, SimTK::Real, bool&) const override {
    if (pin_.isLocked(s)) pin_.unlock(s);
  }

 private:
  SimTK::MobilizedBody::Pin pin_;
  double t_;
};

// Locks hinge `index` when its angle rises through the latch angle. The witness is +1 while the hinge is
// locked (hold-down or latched), so it stays away from zero after the lock.
class LatchHandler : public SimTK::TriggeredEventHandler {
 public:
  LatchHandler(const SimTK::MultibodySystem& sys, const std::vector<SimTK::MobilizedBody::Pin>& pins, int index,
               double q_latch, LatchLog* log)
      : SimTK::TriggeredEventHandler(SimTK::Stage::Position), sys_(sys), pins_(pins), index_(index),
        q_latch_(q_latch), log_(log) {
    getTriggerInfo().setTriggerOnFallingSignTransition(false);
    getTriggerInfo().setTriggerOnRisingSignTransition(true);
  }
  SimTK::Real getValue(const SimTK::State& s) const override {
    const auto& pin = pins_[index_];
    return pin.isLocked(s) ? 1.0 : pin.getOneQ(s, 0) - q_latch_;
  }
  void handleEvent(SimTK::State& s, SimTK::Real, bool&) const override {
    const auto& matter = sys_.getMatterSubsystem();
    sys_.realize(s, SimTK::Stage::Dynamics);
    const double e_before = sys_.calcEnergy(s);
    const auto& pin = pins_[index_];
    const double rate = pin.getOneU(s, 0);
    // Plastic latch impact: the constraint set G is every locked hinge rate plus this one.
    std::vector<int> rows;
    for (size_t j = 0; j < pins_.size(); ++j) {
      if (static_cast<int>(j) != index_ && pins_[j].isLocked(s)) rows.push_back(static_cast<int>(j));
    }
    rows.push_back(index_);
    const int n = static_cast<int>(rows.size());
    const int nu = s.getNU();
    std::vector<SimTK::Vector> X(n);
    Eigen::MatrixXd A(n, n);
    Eigen::VectorXd b(n);
    const SimTK::Vector u = s.getU();
    for (int k = 0; k < n; ++k) {
      SimTK::Vector e(nu, 0.0);
      e[pins_[rows[k]].getFirstUIndex(s)] = 1.0;
      matter.multiplyByMInv(s, e, X[k]);
    }
    for (int i = 0; i < n; ++i) {
      const int ui = pins_[rows[i]].getFirstUIndex(s);
      b(i) = u[ui];
      for (int k = 0; k < n; ++k) A(i, k) = X[k][ui];
    }
    const Eigen::VectorXd lambda = A.ldlt().solve(b);
    SimTK::Vector unew = u;
    for (int k = 0; k < n; ++k) unew -= X[k] * lambda(k);
    s.updU() = unew;
    pin.lockAt(s, q_latch_);
    sys_.realize(s, SimTK::Stage::Dynamics);
    const double loss = e_before - sys_.calcEnergy(s);
    log_->time[index_] = s.getTime();
    log_->impulse[index_] = lambda(n - 1);
    log_->energy_loss[index_] = loss;
    log_->rate[index_] = rate;
    log_->total_loss += loss;
  }

 private:
  const SimTK::MultibodySystem& sys_;
  const std::vector<SimTK::MobilizedBody::Pin>& pins_;
  int index_;
  double q_latch_;
  LatchLog* log_;
};

// Engages the compliant latch of hinge `index` when its angle first rises through the latch angle (the pawl drops
// in; its force is zero there, so the engagement changes no force). The witness is +1 once engaged.
class EngageHandler : public SimTK::TriggeredEventHandler {
 public:
  EngageHandler(const CompliantLatch* latch, SimTK::MobilizedBody::Pin pin, int index, double q_latch, LatchLog* log)
      : SimTK::TriggeredEventHandler(SimTK::Stage::Position), latch_(latch), pin_(pin), index_(index),
        q_latch_(q_latch), log_(log) {
    getTriggerInfo().setTriggerOnFallingSignTransition(false);
    getTriggerInfo().setTriggerOnRisingSignTransition(true);
  }
  SimTK::Real getValue(const SimTK::State& s) const override {
    return latch_->engaged(s) || pin_.isLocked(s) ? 1.0 : pin_.getOneQ(s, 0) - q_latch_;
  }
  void handleEvent(SimTK::State& s, SimTK::Real, bool&) const override {
    latch_->engage(s);
    log_->time[index_] = s.getTime();
    log_->rate[index_] = pin_.getOneU(s, 0);
  }

 private:
  const CompliantLatch* latch_;
  SimTK::MobilizedBody::Pin pin_;
  int index_;
  double q_latch_;
  LatchLog* log_;
};

}  // namespace

struct DeploymentModel::Impl {
  StructureSpec spec;
  DeploymentSpec dep;
  std::vector<HingeData> hinges;
  RigidMassProperties bus;
  std::vector<SurfaceMesh> deployed, stowed;
  std::vector<double> thickness;
  double gap = 0;
};

namespace {

// The hinge and latch hardware as a point mass at the hinge line's midpoint, the stacks' mesh nodes, and the wing's
// Craig-Bampton reduction when the description asks for flexible wings (its rigid mass then replaces the plate's).
void add_hardware_and_wing(const StructureSpec& spec, const SurfaceMesh& mesh,
                           const std::optional<DeploymentFlexSpec>& flex, HingeData& h) {
  h.hardware.mass = h.drive.hinge_mass + h.drive.latch_mass;
  h.hardware.centre = Eigen::Vector3d(0.5 * (h.hinge.line[0].x() + h.hinge.line[1].x()),
                                      0.5 * (h.hinge.line[0].y() + h.hinge.line[1].y()), h.drive.axis_z);
  for (const auto& a : spec.actuators) {
    if (a.point.plate != h.hinge.moving_plate) continue;
    Eigen::Index best = 0;
    (mesh.nodes.leftCols<2>().rowwise() - a.point.at.transpose()).rowwise().squaredNorm().minCoeff(&best);
    h.stack_nodes.push_back(static_cast<int>(best));
  }
  if (h.stack_nodes.empty()) {
    for (Eigen::Index n = 0; n < mesh.nodes.rows(); ++n) h.stack_nodes.push_back(static_cast<int>(n));
  }
  if (flex) {
    WingReductionOptions o;
    o.hinge_point = h.point;
    o.hinge_axis = h.axis;
    o.cutoff_hz = flex->cutoff_hz;
    o.max_modes = flex->max_modes;
    o.stiffness_scale = flex->stiffness_scale;
    o.actuator_mass = flex->actuator_mass;
    o.hinge_region = flex->hinge_region;
    h.wing = std::make_shared<const WingReduction>(reduce_wing(spec, h.hinge, o));
    h.mass = h.wing->rigid;
  }
  if (h.hardware.mass > 0) h.mass = combine(h.mass, h.hardware);
}

}  // namespace

DeploymentModel::DeploymentModel(const StructureSpec& spec) : impl_(std::make_unique<Impl>()) {
  auto& m = *impl_;
  if (!spec.deployment) {
    throw ConfigError("the description has no \"deployment\" section (docs/configuration.md): add bus, base and "
                      "hinge drives");
  }
  m.spec = spec;
  m.dep = *spec.deployment;
  auto& thickness = m.thickness;
  for (const auto& p : spec.plates) {
    m.deployed.push_back(mesh_plate(p, spec.surface));
    const auto it = spec.plate_materials.find(p.material);
    if (it == spec.plate_materials.end()) throw ConfigError("plate " + p.name + ": unknown material " + p.material);
    thickness.push_back(it->second.total_thickness());
  }
  auto mass_of = [&](int plate) {
    return rigid_plate_mass(m.deployed[plate], areal_mass_of(spec.plate_materials.at(spec.plates[plate].material)),
                            thickness[plate]);
  };
  std::string fixed;
  m.stowed = m.deployed;
  for (const auto& d : m.dep.hinges) {
    HingeData h;
    h.drive = d;
    h.hinge = *std::find_if(spec.hinges.begin(), spec.hinges.end(), [&](const HingeSpec& s) { return s.name == d.hinge; });
    if (fixed.empty()) fixed = h.hinge.fixed_plate;
    if (h.hinge.fixed_plate != fixed) {
      throw ConfigError("deployment: hinge " + h.hinge.name + " folds from " + h.hinge.fixed_plate + ", but " + fixed +
                        " is the bus-mounted plate of the other hinges; chains of folding plates are not modelled");
    }
    h.plate = static_cast<int>(std::find_if(spec.plates.begin(), spec.plates.end(),
                                            [&](const PlateSpec& p) { return p.name == h.hinge.moving_plate; }) -
                               spec.plates.begin());
    if (h.plate >= static_cast<int>(spec.plates.size()) || !(h.hinge.deployed_angle > 0)) {
      throw ConfigError("deployment: hinge " + h.hinge.name + " needs a moving plate and a positive deployed angle");
    }
    h.mass = mass_of(h.plate);
    h.point = Eigen::Vector3d(h.hinge.line[0].x(), h.hinge.line[0].y(), d.axis_z);
    const Eigen::Vector2d dir2 = h.hinge.line[1] - h.hinge.line[0];
    if (!(dir2.norm() > 0)) throw ConfigError("hinge " + h.hinge.name + ": line_m endpoints coincide");
    const Eigen::Vector3d a(dir2.x() / dir2.norm(), dir2.y() / dir2.norm(), 0);
    Eigen::Vector3d r = h.mass.centre - h.point;
    r -= a * a.dot(r);
    // Fold to the back: half-way between stowed and deployed the plate's centre is below the hinge axis.
    h.axis = a.cross(r).z() > 0 ? a : Eigen::Vector3d(-a);
    add_hardware_and_wing(spec, m.deployed[h.plate], m.dep.flexible, h);
    const Eigen::Matrix3d R = rotation(h.axis, h.q_stowed());
    auto& nodes = m.stowed[h.plate].nodes;
    for (Eigen::Index i = 0; i < nodes.rows(); ++i) {
      const Eigen::Vector3d p = nodes.row(i).transpose();
      nodes.row(i) = (h.point + R * (p - h.point)).transpose();
    }
    m.hinges.push_back(h);
  }
  const auto fp = std::find_if(spec.plates.begin(), spec.plates.end(), [&](const PlateSpec& p) { return p.name == fixed; });
  if (fp == spec.plates.end()) throw ConfigError("deployment: fixed plate " + fixed + " is not a plate");
  RigidMassProperties bus;
  bus.mass = m.dep.bus_mass;
  bus.centre = m.dep.bus_centre;
  bus.inertia = m.dep.bus_inertia.asDiagonal();
  m.bus = combine(bus, mass_of(static_cast<int>(fp - spec.plates.begin())));
  m.gap = clearance(m.stowed, thickness);
  if (!(m.gap > 0)) {
    throw ModelError("deployment: the stowed plates pass through each other (clear gap " + format_number(m.gap, 6) +
                     " m); stack the folded plates by moving the axis_z_m of the lower wing's hinges down");
  }
}

DeploymentModel::~DeploymentModel() = default;

const RigidMassProperties& DeploymentModel::plate_mass(int h) const { return impl_->hinges.at(h).mass; }
const RigidMassProperties& DeploymentModel::bus_mass() const { return impl_->bus; }
Eigen::Vector3d DeploymentModel::hinge_axis(int h) const { return impl_->hinges.at(h).axis; }
Eigen::Vector3d DeploymentModel::hinge_point(int h) const { return impl_->hinges.at(h).point; }
const std::vector<SurfaceMesh>& DeploymentModel::stowed_meshes() const { return impl_->stowed; }
const std::vector<SurfaceMesh>& DeploymentModel::deployed_meshes() const { return impl_->deployed; }
double DeploymentModel::stowed_clearance() const { return impl_->gap; }
int DeploymentModel::hinge_count() const { return static_cast<int>(impl_->hinges.size()); }
const WingReduction* DeploymentModel::wing(int h) const { return impl_->hinges.at(h).wing.get(); }

Eigen::MatrixX3d DeploymentModel::plate_deflection(int h, const Eigen::VectorXd& eta) const {
  const auto& d = impl_->hinges.at(h);
  Eigen::MatrixX3d u = Eigen::MatrixX3d::Zero(impl_->deployed[d.plate].nodes.rows(), 3);
  if (!d.wing) return u;
  for (Eigen::Index i = 0; i < eta.size() && i < static_cast<Eigen::Index>(d.wing->plate_translation.size()); ++i) {
    u += eta(i) * d.wing->plate_translation[i];
  }
  return u;
}

namespace {

// The energy balance (kinetic + potential + dissipated + latch losses against the start) and the change of the
// angular momentum, each relative to its largest value along the run.
void energy_and_momentum_errors(const std::vector<HingeData>& hinges, DeploymentResult& out) {
  const size_t nh = hinges.size();
  const double e0 = out.kinetic[0] + out.potential[0];
  double escale = std::abs(e0), hscale = out.angular_momentum[0].norm();
  for (size_t k = 0; k < out.time.size(); ++k) {
    escale = std::max(escale, out.kinetic[k]);
    double h = 0;
    for (size_t i = 0; i < nh; ++i) {
      const Eigen::Vector3d a = hinges[i].axis;
      h += a.dot(hinges[i].mass.inertia_about(hinges[i].point) * a) * std::abs(out.hinges[i].rate[k]);
    }
    hscale = std::max(hscale, h);
  }
  for (size_t k = 0; k < out.time.size(); ++k) {
    const double bal = out.kinetic[k] + out.potential[k] + out.dissipated[k] + out.latch_loss[k] - e0;
    out.energy_error_rel = std::max(out.energy_error_rel, std::abs(bal) / std::max(escale, 1e-300));
    out.momentum_error_rel = std::max(out.momentum_error_rel,
                                      (out.angular_momentum[k] - out.angular_momentum[0]).norm() / std::max(hscale, 1e-300));
  }
}

// Each hinge's lock time, impulse, energy loss and rate at the lock from the latch handlers' log; the largest hinge
// rate after the last lock when every hinge locked.
void record_latches(const LatchLog& log, DeploymentResult& out) {
  const size_t nh = out.hinges.size();
  double last_lock = -1;
  bool all_locked = true;
  for (size_t i = 0; i < nh; ++i) {
    auto& d = out.hinges[i];
    d.lock_time = log.time[i];
    d.latch_impulse = log.impulse[i];
    d.latch_energy_loss = log.energy_loss[i];
    d.rate_at_lock = log.rate[i];
    d.final_angle = d.angle.back();
    last_lock = std::max(last_lock, d.lock_time);
    all_locked = all_locked && d.lock_time >= 0;
  }
  if (all_locked) {
    for (size_t k = 0; k < out.time.size(); ++k) {
      if (out.time[k] <= last_lock) continue;
      for (const auto& d : out.hinges) out.residual_hinge_rate = std::max(out.residual_hinge_rate, std::abs(d.rate[k]));
    }
  }
}

// Locked-geometry misalignment: worst case of the latch error, offset plus half the play, as the normal
// displacement of each moving plate's nodes.
std::vector<PlateMisalignment> latch_misalignments(const SurfaceSpec& surface, const std::vector<HingeData>& hinges,
                                                   const std::vector<SurfaceMesh>& deployed, const DeploymentResult& out) {
  std::vector<PlateMisalignment> all;
  for (size_t i = 0; i < hinges.size(); ++i) {
    const auto& h = hinges[i];
    const auto& d = out.hinges[i];
    PlateMisalignment mis;
    mis.plate = d.plate;
    const double err = d.final_angle - d.target_angle;
    mis.rotation = err + (err < 0 ? -0.5 : 0.5) * h.drive.latch_play;
    mis.mesh = deployed[h.plate];
    mis.normal_displacement.resize(mis.mesh.nodes.rows());
    for (Eigen::Index n = 0; n < mis.mesh.nodes.rows(); ++n) {
      const Eigen::Vector3d p = mis.mesh.nodes.row(n).transpose();
      const Eigen::Vector3d u = mis.rotation * h.axis.cross(p - h.point);
      mis.normal_displacement(n) = u.dot(surface_normal(surface, p.x(), p.y()));
    }
    all.push_back(std::move(mis));
  }
  return all;
}

}  // namespace

namespace {

// The modal bodies of a wing on its interface body (see wing_reduction.h): a point mass on a Slider or a flywheel on
// a Pin per mode, with the modal spring k = m omega^2 and damper c = 2 zeta omega m on its coordinate.
struct ModalChain {
  std::vector<SimTK::MobilizedBody> bodies;
  Eigen::VectorXd scale;              // eta_i = scale_i q_i
};

ModalChain add_modal_bodies(SimTK::GeneralForceSubsystem& forces, SimTK::MobilizedBody& carrier, const HingeData& h,
                            double zeta, std::vector<ModalDamper>* dampers) {
  ModalChain c;
  const auto& w = *h.wing;
  c.scale.resize(static_cast<Eigen::Index>(w.bodies.size()));
  for (size_t i = 0; i < w.bodies.size(); ++i) {
    const auto& b = w.bodies[i];
    const SimTK::Vec3 at = vec(Eigen::Vector3d(b.point - h.point));
    const double k = b.mass * w.omega(i) * w.omega(i), damp = 2 * zeta * w.omega(i) * b.mass;
    if (b.flywheel) {
      // Flywheel: the rod inertia of ModalBody in the pin's frame (z along the axis); a tiny mass keeps the body's
      // mass properties valid, 1e-9 kg against a wing of tens of kilograms.
      const SimTK::Rotation R(SimTK::UnitVec3(vec(b.direction)), SimTK::ZAxis);
      Eigen::Matrix3d Rm;
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) Rm(r, k) = R.asMat33()(r, k);
      const Eigen::Matrix3d I = Rm.transpose() * b.flywheel_inertia() * Rm;
      SimTK::Body::Rigid body(SimTK::MassProperties(1e-9, SimTK::Vec3(0),
                                                    SimTK::Inertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2))));
      c.bodies.push_back(SimTK::MobilizedBody::Pin(carrier, SimTK::Transform(R, at), body, SimTK::Transform(R, SimTK::Vec3(0))));
    } else {
      const SimTK::Rotation R(SimTK::UnitVec3(vec(b.direction)), SimTK::XAxis);
      SimTK::Body::Rigid body(SimTK::MassProperties(b.mass, SimTK::Vec3(0), SimTK::Inertia(0)));
      c.bodies.push_back(SimTK::MobilizedBody::Slider(carrier, SimTK::Transform(R, at), body, SimTK::Transform(R, SimTK::Vec3(0))));
    }
    c.scale(static_cast<Eigen::Index>(i)) = std::sqrt(b.mass);
    SimTK::Force::MobilityLinearSpring(forces, c.bodies.back(), SimTK::MobilizerQIndex(0), k, 0.0);
    if (damp > 0) {
      SimTK::Force::MobilityLinearDamper(forces, c.bodies.back(), SimTK::MobilizerUIndex(0), damp);
      dampers->push_back({c.bodies.back(), damp});
    }
  }
  return c;
}

// The modal coordinates eta_i = sqrt(m_i) q_i (rates: false) or their rates (true).
Eigen::VectorXd modal_coordinates(const SimTK::State& s, const ModalChain& c, bool rates = false) {
  Eigen::VectorXd eta(c.scale.size());
  for (Eigen::Index i = 0; i < eta.size(); ++i)
    eta(i) = c.scale(i) * (rates ? c.bodies[i].getOneU(s, 0) : c.bodies[i].getOneQ(s, 0));
  return eta;
}

// Latch shock, settling, the settled shape and the plate-plate sweep clearance from the sampled run.
void latch_metrics(const StructureSpec& spec, const std::vector<HingeData>& hinges, const std::vector<SurfaceMesh>& deployed,
                   const std::optional<DeploymentFlexSpec>& flex, bool flexible, DeploymentResult& out) {
  const double threshold = flex ? flex->settle_threshold : 1e-6;
  for (size_t i = 0; i < hinges.size(); ++i) {
    const auto& h = hinges[i];
    auto& d = out.hinges[i];
    WingGeometry g;
    g.axis = h.axis;
    g.point = h.point;
    g.wing = flexible ? h.wing.get() : nullptr;
    g.mesh = &deployed[h.plate];
    g.stack_nodes = h.stack_nodes;
    g.surface = &spec.surface;
    std::vector<double> q;
    for (double a : d.angle) q.push_back(a - h.hinge.deployed_angle);
    g.damping_ratio = flex ? flex->damping_ratio : 0.0;
    const auto r = latch_settling(g, out.time, q, {d.modal, d.modal_rate}, d.lock_time, threshold);
    d.vibration_rms = r.vibration_rms;
    d.settling_time = r.settling_time;
    for (double t : d.latch_torque_peak) d.peak_latch_torque = std::max(d.peak_latch_torque, t);
    d.peak_latch_force = h.compliant() ? d.peak_latch_torque / h.drive.latch_arm : -1;
    for (double e : d.strain_peak) d.peak_strain = std::max(d.peak_strain, e);
    out.plates.push_back({d.plate, deployed[h.plate], r.deployed_normal, r.deployed_rms});
  }
}

void sweep_check(const StructureSpec& spec, const std::vector<SurfaceMesh>& deployed, const std::vector<double>& thickness,
                 bool contact_is_error, DeploymentResult& out) {
  std::vector<std::vector<PlacedPose>> poses;
  for (const auto& k : out.plate_poses) {
    poses.emplace_back();
    for (const auto& p : k) poses.back().push_back({p.rotation, p.translation});
  }
  const auto hit = sweep_clearance(deployed, thickness, poses);
  out.clearance = {hit.clearance, out.time[hit.sample], spec.plates[hit.plate_a].name, spec.plates[hit.plate_b].name};
  out.clearance.contact = !(hit.clearance > 0);
  if (out.clearance.contact && contact_is_error) {
    throw ModelError("deployment: plates " + out.clearance.plate_a + " and " + out.clearance.plate_b +
                     " collide at t = " + format_number(out.clearance.time, 6) + " s (clearance " +
                     format_number(hit.clearance, 4) + " m); change the release times, the hinge heights (axis_z_m) "
                     "or the folding order");
  }
}

// The wings on the bus: per hinge a pin with its drive spring, damper and end stops, its compliant latch and, for
// flexible wings, the modal bodies on the wing's interface body.
void add_hinges(SimTK::GeneralForceSubsystem& forces, SimTK::MobilizedBody& bus, const std::vector<HingeData>& hinges,
                bool flexible, double damping_ratio, std::vector<SimTK::MobilizedBody::Pin>& pins,
                DissipationSources& sources, std::vector<ModalChain>& chains) {
  for (size_t i = 0; i < hinges.size(); ++i) {
    const auto& h = hinges[i];
    const SimTK::Rotation RF(SimTK::UnitVec3(vec(h.axis)), SimTK::ZAxis);
    const RigidMassProperties body_mass = flexible ? combine(h.wing->carrier, h.hardware) : h.mass;
    SimTK::Body::Rigid body(mass_about(body_mass, h.point));
    pins.emplace_back(bus, SimTK::Transform(RF, vec(h.point)), body, SimTK::Transform(RF, SimTK::Vec3(0)));
    const auto& d = h.drive;
    SimTK::Force::MobilityLinearSpring(forces, pins.back(), SimTK::MobilizerQIndex(0), d.stiffness, h.q0());
    if (d.damping > 0) SimTK::Force::MobilityLinearDamper(forces, pins.back(), SimTK::MobilizerUIndex(0), d.damping);
    SimTK::Force::MobilityLinearStop(forces, pins.back(), SimTK::MobilizerQIndex(0), d.stop_stiffness,
                                     d.stop_dissipation, h.stop_low(), h.stop_high());
    if (h.compliant()) {
      auto* latch = new CompliantLatch(forces, &h, pins.back());
      SimTK::Force::Custom(forces, latch);
      sources.latches[i] = latch;
    }
    if (flexible) chains[i] = add_modal_bodies(forces, pins.back(), h, damping_ratio, &sources.modal);
  }
}

// The energy each compliant latch removes: its contact dissipation alone, integrated alongside the motion (null
// for a hinge without a compliant latch).
std::vector<std::unique_ptr<SimTK::Measure::Integrate>> latch_dissipation(
    SimTK::SimbodyMatterSubsystem& matter, const std::vector<HingeData>& hinges, const DissipationSources& sources,
    const std::vector<SimTK::MobilizedBody::Pin>& pins) {
  std::vector<std::unique_ptr<SimTK::Measure::Integrate>> out(hinges.size());
  for (size_t i = 0; i < hinges.size(); ++i) {
    if (!sources.latches[i]) continue;
    const HingeData* h = &hinges[i];
    const CompliantLatch* latch = sources.latches[i];
    const SimTK::MobilizedBody::Pin pin = pins[i];
    DissipationPower p(matter, [h, latch, pin](const SimTK::State& st) {
      double c = 0;
      const double q = pin.getOneQ(st, 0), u = pin.getOneU(st, 0);
      return -(h->latch_force(q, u, latch->engaged(st), &c) - c) * u;
    });
    out[i] = std::make_unique<SimTK::Measure::Integrate>(matter, p, SimTK::Measure::Zero());
  }
  return out;
}

// The events of every hinge: a compliant latch's engagement or a rigid latch's lock (with `latches`) and the
// release of a held wing; the latch times and losses go to `log`.
void add_hinge_events(SimTK::MultibodySystem& system, const std::vector<SimTK::MobilizedBody::Pin>& pins,
                      const std::vector<HingeData>& hinges, const DissipationSources& sources, bool latches,
                      LatchLog* log) {
  const size_t nh = hinges.size();
  log->time.assign(nh, -1.0);
  log->impulse.assign(nh, 0.0);
  log->energy_loss.assign(nh, 0.0);
  log->rate.assign(nh, 0.0);
  for (size_t i = 0; i < nh; ++i) {
    if (latches && hinges[i].compliant()) {
      system.addEventHandler(new EngageHandler(sources.latches[i], pins[i], static_cast<int>(i), hinges[i].q_latch(), log));
    } else if (latches && hinges[i].drive.latch) {
      system.addEventHandler(new LatchHandler(system, pins, static_cast<int>(i), hinges[i].q_latch(), log));
    }
    if (hinges[i].drive.release_time > 0) {
      system.addEventHandler(new ReleaseHandler(pins[i], hinges[i].drive.release_time));
    }
  }
}

// The stowed start: every wing at its stowed angle (locked there until its release time), the modal bodies of
// flexible wings at the given initial modal coordinates.
void set_stowed_state(SimTK::State& s, const std::vector<SimTK::MobilizedBody::Pin>& pins,
                      const std::vector<HingeData>& hinges, const std::vector<ModalChain>& chains, bool flexible,
                      const std::vector<Eigen::VectorXd>& initial_modal) {
  for (size_t i = 0; i < hinges.size(); ++i) {
    pins[i].setOneQ(s, 0, hinges[i].q_stowed());
    if (hinges[i].drive.release_time > 0) pins[i].lockAt(s, hinges[i].q_stowed());
    if (flexible && i < initial_modal.size()) {
      const auto& eta = initial_modal[i];
      for (Eigen::Index k = 0; k < eta.size() && k < chains[i].scale.size(); ++k) {
        chains[i].bodies[k].setOneQ(s, 0, eta(k) / chains[i].scale(k));
      }
    }
  }
}

// The hinges' fixed records (name, plate, target and latch angles) before the first sample.
std::vector<DeployedHinge> hinge_records(const std::vector<HingeData>& hinges) {
  std::vector<DeployedHinge> out;
  for (const auto& h : hinges) {
    DeployedHinge d;
    d.name = h.hinge.name;
    d.plate = h.hinge.moving_plate;
    d.target_angle = h.hinge.deployed_angle;
    d.latch_angle = h.hinge.deployed_angle + h.drive.latch_offset;
    d.release_time = h.drive.release_time;
    d.latch_arm = h.drive.latch_arm;
    d.compliant_latch = h.compliant();
    out.push_back(d);
  }
  return out;
}

// Plate poses: a body frame X_GB maps body coordinates to ground. The bus frame is the antenna frame at t = 0; a
// wing body's frame sits on its hinge point with the antenna frame's orientation when deployed (its mass properties
// are taken about the hinge point), so x = R_GB (x_deployed - point) + p_GB.
std::vector<RigidPose> plate_poses(const SimTK::State& st, const SimTK::MobilizedBody& bus,
                                   const std::vector<SimTK::MobilizedBody::Pin>& pins,
                                   const std::vector<HingeData>& hinges, size_t plates) {
  std::vector<RigidPose> poses(plates, pose_of(bus.getBodyTransform(st), Eigen::Vector3d::Zero()));
  for (size_t i = 0; i < hinges.size(); ++i) poses[hinges[i].plate] = pose_of(pins[i].getBodyTransform(st), hinges[i].point);
  return poses;
}

// Steps `ts` to `end_time` in report intervals, calling `sample` after each, `between` at every state stepTo returns
// before an interval's end (each accepted step when the integrator returns every internal step) and `progress`
// about once per simulated second; SolverError when the integrator stops before an interval's end.
template <class Sample, class Between>
void step_to_end(SimTK::TimeStepper& ts, const SimTK::Integrator& integ, double end_time, double interval,
                 const std::function<void(double)>& progress, Sample&& sample, Between&& between) {
  const int steps = static_cast<int>(std::ceil(end_time / interval - 1e-9));
  double next_progress = 1.0;
  for (int k = 1; k <= steps; ++k) {
    const double t = std::min(end_time, k * interval);
    while (ts.getState().getTime() < t) {
      const auto status = ts.stepTo(t);
      if (status == SimTK::Integrator::InvalidSuccessfulStepStatus || integ.isSimulationOver()) {
        if (ts.getState().getTime() < t - 1e-12) {
          throw SolverError("deployment: the integrator stopped at t = " + format_number(ts.getState().getTime(), 6) +
                            " s: " + integ.getTerminationReasonString(integ.getTerminationReason()));
        }
        break;
      }
      if (ts.getState().getTime() < t) between(ts.getState());
    }
    sample(ts.getState());
    if (progress && t >= next_progress) {
      progress(t);
      next_progress += 1.0;
    }
  }
}

}  // namespace

DeploymentResult DeploymentModel::run(const DeploymentOptions& opt) const {
  const auto& m = *impl_;
  const auto wall0 = std::chrono::steady_clock::now();
  const double end_time = opt.end_time > 0 ? opt.end_time : m.dep.end_time;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const bool free_base = m.dep.base == DeploymentSpec::Base::Free;
  const bool flexible = m.dep.flexible.has_value() && !opt.rigid_wings;
  SimTK::Body::Rigid bus_body(mass_about(m.bus, Eigen::Vector3d::Zero()));
  SimTK::MobilizedBody bus = free_base
      ? SimTK::MobilizedBody(SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), bus_body, SimTK::Transform()))
      : SimTK::MobilizedBody(SimTK::MobilizedBody::Weld(matter.Ground(), SimTK::Transform(), bus_body, SimTK::Transform()));
  std::vector<SimTK::MobilizedBody::Pin> pins;
  const size_t nh = m.hinges.size();
  DissipationSources sources;
  sources.hinges = &m.hinges;
  sources.pins = &pins;
  sources.latches.assign(nh, nullptr);
  std::vector<ModalChain> chains(nh);
  add_hinges(forces, bus, m.hinges, flexible, flexible ? m.dep.flexible->damping_ratio : 0.0, pins, sources, chains);
  const Eigen::Vector3d g = m.dep.gravity * (1.0 - m.dep.offload_fraction);
  if (g.norm() > 0) SimTK::Force::Gravity(forces, matter, SimTK::UnitVec3(vec(g)), g.norm());
  DissipationPower power(matter, [&sources](const SimTK::State& st) { return sources.power(st); });
  SimTK::Measure::Integrate dissipated(matter, power, SimTK::Measure::Zero());
  const auto latch_dissipated = latch_dissipation(matter, m.hinges, sources, pins);
  LatchLog log;
  add_hinge_events(system, pins, m.hinges, sources, opt.latches, &log);
  SimTK::State s = system.realizeTopology();
  system.realizeModel(s);
  set_stowed_state(s, pins, m.hinges, chains, flexible, opt.initial_modal);
  system.realize(s, SimTK::Stage::Acceleration);
  const SimTK::Rotation R0 = bus.getBodyRotation(s);

  DeploymentResult out;
  out.flexible = flexible;
  out.hinges = hinge_records(m.hinges);
  // Peaks over the accepted integrator steps between two samples (DeployedHinge::latch_torque_peak).
  std::vector<double> latch_peak(nh, 0.0), strain_peak(nh, 0.0);
  auto track_peaks = [&](const SimTK::State& st) {
    for (size_t i = 0; i < nh; ++i) {
      if (sources.latches[i]) latch_peak[i] = std::max(latch_peak[i], std::abs(sources.latches[i]->torque(st)));
      if (flexible) strain_peak[i] = std::max(strain_peak[i], hinge_peak_strain(*m.hinges[i].wing, modal_coordinates(st, chains[i])));
    }
  };
  auto sample = [&](const SimTK::State& st) {
    system.realize(st, SimTK::Stage::Acceleration);
    track_peaks(st);
    out.time.push_back(st.getTime());
    for (size_t i = 0; i < nh; ++i) {
      const double q = pins[i].getOneQ(st, 0), u = pins[i].getOneU(st, 0);
      const bool engaged = sources.latches[i] && sources.latches[i]->engaged(st);
      auto& d = out.hinges[i];
      d.angle.push_back(q + m.hinges[i].hinge.deployed_angle);
      d.rate.push_back(u);
      d.torque.push_back(m.hinges[i].torque(q, u, engaged));
      d.peak_torque = std::max(d.peak_torque, std::abs(d.torque.back()));
      d.latch_torque.push_back(sources.latches[i] ? sources.latches[i]->torque(st) : 0.0);
      d.latch_torque_peak.push_back(std::exchange(latch_peak[i], 0.0));
      d.strain_peak.push_back(std::exchange(strain_peak[i], 0.0));
      if (flexible) d.modal.push_back(modal_coordinates(st, chains[i]));
      if (flexible) d.modal_rate.push_back(modal_coordinates(st, chains[i], true));
    }
    out.kinetic.push_back(matter.calcKineticEnergy(st));
    out.potential.push_back(system.calcPotentialEnergy(st));
    out.dissipated.push_back(dissipated.getValue(st));
    out.latch_loss.push_back(log.total_loss);
    out.angular_momentum.push_back(vec(matter.calcSystemCentralMomentum(st)[0]));
    out.plate_poses.push_back(plate_poses(st, bus, pins, m.hinges, m.spec.plates.size()));
  };
  sample(s);
  SimTK::RungeKuttaMersonIntegrator integ(system);
  integ.setAccuracy(m.dep.accuracy);
  // Every accepted step reaches track_peaks when there is a peak between samples to hold (compliant latches or
  // flexible wings); an impact latch's force is an impulse and rigid plates have no strain.
  const bool hold_peaks = flexible || std::any_of(m.hinges.begin(), m.hinges.end(), [](const HingeData& h) { return h.compliant(); });
  integ.setReturnEveryInternalStep(hold_peaks);
  SimTK::TimeStepper ts(system, integ);
  ts.setReportAllSignificantStates(hold_peaks);  // stepTo returns after each of those steps (and each event)
  ts.initialize(s);
  step_to_end(ts, integ, end_time, m.dep.report_interval, opt.progress, sample, track_peaks);
  const SimTK::State& fin = ts.getState();
  out.simulated = fin.getTime();
  energy_and_momentum_errors(m.hinges, out);
  const SimTK::Rotation dR = ~R0 * bus.getBodyRotation(fin);
  out.bus_attitude_change = std::abs(dR.convertRotationToAngleAxis()[0]);
  out.bus_rate_final = vec(bus.getBodyAngularVelocity(fin));
  record_latches(log, out);
  for (size_t i = 0; i < nh; ++i) {
    if (latch_dissipated[i]) out.hinges[i].latch_energy_loss = latch_dissipated[i]->getValue(fin);
  }
  out.misalignment = latch_misalignments(m.spec.surface, m.hinges, m.deployed, out);
  latch_metrics(m.spec, m.hinges, m.deployed, m.dep.flexible, flexible, out);
  if (opt.sweep_check) sweep_check(m.spec, m.deployed, m.thickness, opt.contact_is_error, out);
  out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

}  // namespace rtb::bodies
