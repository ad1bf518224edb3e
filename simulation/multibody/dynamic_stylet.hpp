#pragma once
/// @file
/// The same stylet integrated in time by Simbody, inertia included: the cross-check of the quasi-static
/// assumption. The chain's links become rigid bodies with the masses and inertias of their tubes (mm-N-s
/// units, so masses in tonnes), the joint springs and a stiffness-proportional damping are Simbody mobility
/// forces, and everything else (tendons, tissue, guide, friction, cutting) is one Force::Custom that asks the
/// quasi-static stylet's own force code for its generalized forces. Each increment of stage travel is
/// integrated with the channel and the cutting line fixed, and ends, like a quasi-static solve, by the
/// channel growing. Expected slow (the modes reach 1e5-1e6 rad/s); optional mass scaling trades fidelity for
/// speed. The only file of the shipped library that includes Simbody. Units: mm, N, s, rad, t (tonne).

#include <memory>

#include "simulation/multibody/quasi_static_stylet.hpp"

namespace stylet {

struct DynamicSettings {
  double mass_scale = 1.0;             ///< multiplies every link's mass and inertia
  double damping_time_s = 2e-4;        ///< joint damping c = this x joint stiffness (Rayleigh)
  double accuracy = 1e-4;              ///< the integrator's relative error tolerance (CPodes BDF)
  double density_t_per_mm3 = 6.45e-9;  ///< nitinol, 6450 kg/m^3
};

class DynamicStylet {
 public:
  /// Integrates the given stylet (its state, channel and forces); throws std::invalid_argument on bad
  /// settings.
  DynamicStylet(QuasiStaticStylet& stylet, const DynamicSettings& settings);
  ~DynamicStylet();
  DynamicStylet(const DynamicStylet&) = delete;
  DynamicStylet& operator=(const DynamicStylet&) = delete;

  /// Back to rest with the stylet (call after its reset()).
  void reset();
  /// Moves the stage by travel_mm over duration_s at constant speed, integrating the dynamics; the stylet's
  /// tensions apply from the start. Throws std::runtime_error if the integrator fails.
  void advance(double travel_mm, double duration_s);
  long integratorSteps() const;

 private:
  struct Simbody;
  void integrate(double duration_s);
  Eigen::VectorXd jointAngles() const;
  QuasiStaticStylet& stylet_;
  DynamicSettings settings_;
  std::unique_ptr<Simbody> simbody_;
};

}  // namespace stylet
