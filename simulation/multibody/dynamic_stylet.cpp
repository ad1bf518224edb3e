// Eigen before Simbody, and no `using namespace SimTK` (their operator!= overloads clash).
#include "simulation/multibody/dynamic_stylet.hpp"

#include <Simbody.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace stylet {
namespace {

// Where the stage is during the increment being integrated: it moves at constant speed.
struct StageMotion {
  double start_time_s = 0, start_travel_mm = 0, speed_mm_per_s = 0;
  double travelAt(double time_s) const { return start_travel_mm + speed_mm_per_s * (time_s - start_time_s); }
};

// Tendons, tissue, guide, friction and cutting from the quasi-static stylet's force code.
class StyletForces : public SimTK::Force::Custom::Implementation {
 public:
  StyletForces(QuasiStaticStylet& stylet, const std::vector<SimTK::MobilizedBody::Gimbal>& links,
               const StageMotion& stage)
      : stylet_(stylet), links_(links), stage_(stage) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility_forces) const override {
    angles_.resize(3 * static_cast<Eigen::Index>(links_.size()));
    for (std::size_t i = 0; i < links_.size(); ++i) {
      const SimTK::Vec3 q = links_[i].getQ(state);
      for (int k = 0; k < 3; ++k) angles_(3 * static_cast<Eigen::Index>(i) + k) = q[k];
    }
    const Eigen::VectorXd& forces = stylet_.externalForces(angles_, stage_.travelAt(state.getTime()));
    for (std::size_t i = 0; i < links_.size(); ++i) {
      const int first = links_[i].getFirstUIndex(state);
      for (int k = 0; k < 3; ++k) mobility_forces[first + k] += forces(3 * static_cast<Eigen::Index>(i) + k);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  QuasiStaticStylet& stylet_;
  const std::vector<SimTK::MobilizedBody::Gimbal>& links_;
  const StageMotion& stage_;
  mutable Eigen::VectorXd angles_;
};

SimTK::Body::Rigid tubeBody(double length_mm, double radius_mm, double density_t_per_mm3) {
  const double mass_t = density_t_per_mm3 * M_PI * radius_mm * radius_mm * length_mm;
  const SimTK::Vec3 center(0, 0, length_mm / 2);
  const SimTK::UnitInertia about_center = SimTK::UnitInertia::cylinderAlongZ(radius_mm, length_mm / 2);
  return SimTK::Body::Rigid(
      SimTK::MassProperties(mass_t, center, mass_t * about_center.shiftFromCentroid(-center)));
}

}  // namespace

struct DynamicStylet::Simbody {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::vector<SimTK::MobilizedBody::Gimbal> links;
  StageMotion stage;
  SimTK::State state;
  long steps = 0;
};

DynamicStylet::DynamicStylet(QuasiStaticStylet& stylet, const DynamicSettings& settings)
    : stylet_(stylet), settings_(settings), simbody_(std::make_unique<Simbody>()) {
  if (!(settings.mass_scale > 0) || !(settings.damping_time_s >= 0) || !(settings.accuracy > 0) ||
      !(settings.density_t_per_mm3 > 0))
    throw std::invalid_argument(
        "dynamics: mass scale, accuracy and density must be > 0, damping time >= 0 s");
  Simbody& s = *simbody_;
  const ChainKinematics& chain = stylet.chain();
  const StyletGeometry& g = stylet.geometry();
  const Eigen::VectorXd& stiffness = stylet.jointStiffness();
  // The chain hangs from Ground at the origin; the stage's travel enters through the force code, which places
  // the base at the stage (a constant-speed base has no inertial effect on the links).
  SimTK::MobilizedBody parent = s.matter.Ground();
  double parent_length = 0.0;
  for (int i = 0; i < chain.linkCount(); ++i) {
    const double length = chain.linkLengthMm(i);
    const double radius = i < g.shaft_link_count ? g.outer_radius_mm : g.disk_radius_mm;
    SimTK::MobilizedBody::Gimbal link(
        parent, SimTK::Transform(SimTK::Vec3(0, 0, parent_length)),
        tubeBody(length, radius, settings.density_t_per_mm3 * settings.mass_scale), SimTK::Transform());
    for (int k = 0; k < 3; ++k) {
      const double k_joint = stiffness(3 * i + k);
      SimTK::Force::MobilityLinearSpring(s.forces, link, SimTK::MobilizerQIndex(k), k_joint, 0.0);
      if (settings.damping_time_s > 0)
        SimTK::Force::MobilityLinearDamper(s.forces, link, SimTK::MobilizerUIndex(k),
                                           settings.damping_time_s * k_joint);
    }
    s.links.push_back(link);
    parent = link;
    parent_length = length;
  }
  SimTK::Force::Custom(s.forces, new StyletForces(stylet_, s.links, s.stage));
  s.system.realizeTopology();
  reset();
}

DynamicStylet::~DynamicStylet() = default;

void DynamicStylet::reset() {
  Simbody& s = *simbody_;
  s.state = s.system.getDefaultState();
  const Eigen::VectorXd& q = stylet_.jointAngles();
  for (std::size_t i = 0; i < s.links.size(); ++i) {
    const Eigen::Index first = 3 * static_cast<Eigen::Index>(i);
    s.links[i].setQ(s.state, SimTK::Vec3(q(first), q(first + 1), q(first + 2)));
    s.links[i].setU(s.state, SimTK::Vec3(0));
  }
  s.state.setTime(0.0);
  s.steps = 0;
}

long DynamicStylet::integratorSteps() const { return simbody_->steps; }

Eigen::VectorXd DynamicStylet::jointAngles() const {
  const Simbody& s = *simbody_;
  Eigen::VectorXd q(3 * static_cast<Eigen::Index>(s.links.size()));
  for (std::size_t i = 0; i < s.links.size(); ++i) {
    const SimTK::Vec3 qi = s.links[i].getQ(s.state);
    for (int j = 0; j < 3; ++j) q(3 * static_cast<Eigen::Index>(i) + j) = qi[j];
  }
  return q;
}

void DynamicStylet::integrate(double duration_s) {
  Simbody& s = *simbody_;
  // The channel and the cutting line change between increments: a fresh start for the integrator each time.
  SimTK::CPodesIntegrator integrator(s.system, SimTK::CPodes::BDF, SimTK::CPodes::Newton);
  integrator.setAccuracy(settings_.accuracy);
  integrator.setAllowInterpolation(false);
  integrator.setInternalStepLimit(1 << 30);  // stepTo returns at the end, not every few hundred steps
  integrator.initialize(s.state);
  const double end_s = s.state.getTime() + duration_s;
  while (integrator.getTime() < end_s - 1e-12) {
    integrator.stepTo(end_s);
    if (integrator.isSimulationOver())
      throw std::runtime_error(
          "multibody stylet (dynamic): the integrator stopped at " + std::to_string(integrator.getTime()) +
          " s: " + SimTK::Integrator::getTerminationReasonString(integrator.getTerminationReason()));
  }
  s.steps += integrator.getNumStepsTaken();
  s.state = integrator.getState();
}

void DynamicStylet::advance(double travel_mm, double duration_s) {
  if (!std::isfinite(travel_mm) || !(std::isfinite(duration_s) && duration_s >= 0))
    throw std::invalid_argument("stage travel and duration must be finite, duration >= 0 s");
  if (duration_s == 0.0) {
    if (travel_mm != 0.0) throw std::invalid_argument("the dynamics cannot move the stage in no time");
    return;
  }
  Simbody& s = *simbody_;
  if (stylet_.tensions() != stylet_.equilibriumTensions()) {
    // As the quasi-static stylet does: the tensions change at the step's start and the stylet bends in place
    // (the stage held) before it cuts. That equilibrium is the quasi-static one; the dynamics go on from it
    // with the velocities they had (integrating the bend instead rings the lightly damped low modes for
    // seconds of integrator time, and a real tension rises with the actuator's bandwidth, not as a step).
    stylet_.advance(0.0, 0.0);
    const Eigen::VectorXd& q = stylet_.jointAngles();
    for (std::size_t i = 0; i < s.links.size(); ++i) {
      const Eigen::Index first = 3 * static_cast<Eigen::Index>(i);
      s.links[i].setQ(s.state, SimTK::Vec3(q(first), q(first + 1), q(first + 2)));
    }
  }
  const int increments = std::max(
      1, static_cast<int>(std::ceil(std::abs(travel_mm) / stylet_.settings().max_increment_mm - 1e-9)));
  const double increment_s = duration_s / increments;
  for (int k = 0; k < increments; ++k) {
    const double start = stylet_.stageTravelMm();
    stylet_.beginExternalIncrement(start + travel_mm / increments, increment_s);
    s.stage = {s.state.getTime(), start, travel_mm / duration_s};
    integrate(increment_s);
    stylet_.endExternalIncrement(jointAngles());
  }
}

}  // namespace stylet
