#pragma once
/// @file
/// Physical and numerical parameters of the multibody stylet in tissue. Units: mm, N, s, rad.
/// The defaults and where they come from are documented with the scenario keys (scenarios/README.md).

#include <Eigen/Core>

namespace stylet {

/// The articulated stylet: a proximal shaft of rigid links and a distal articulated section, joined by
/// spherical joints with bending and torsion stiffness, and three tendons.
struct StyletGeometry {
  int shaft_link_count = 24;
  double shaft_link_length_mm = 10.0;
  double shaft_bending_stiffness_N_mm2 = 9000.0;  ///< EI of nitinol tube + plastic needle
  double shaft_torsion_stiffness_N_mm2 = 6800.0;  ///< GJ
  double shaft_tendon_radius_mm = 0.0;            ///< tendons run in the tube's lumen

  int articulated_link_count = 8;
  double articulated_pitch_mm = 5.0;  ///< joint to joint; the tip link has the same length
  double articulated_bending_stiffness_N_mm2 = 980.0;
  double articulated_torsion_stiffness_N_mm2 = 740.0;
  /// Distance of an articulated link's two routing holes from its joints, as a fraction of the pitch (shaft
  /// tendons pass at the shaft joints).
  double via_point_setback_fraction = 0.2;

  /// A routing disk at the shaft's end brings the tendons to their articulated radius before the first
  /// articulated joint (false: they leave the axis after it, and that joint takes no tendon moment).
  bool junction_disk = false;

  /// Tendon j's channel radius in the articulated section and its capstan friction coefficient.
  Eigen::Vector3d tendon_radius_mm = Eigen::Vector3d::Constant(0.6);
  Eigen::Vector3d tendon_friction_coefficient = Eigen::Vector3d::Zero();
  /// Capstan losses follow the tendon's sliding: pulling (the tension rising) it slides toward the actuator
  /// and loses tension distally, releasing it slides back and the distal tension exceeds the commanded one.
  /// false: always the pulling losses (no hysteresis).
  bool tendon_friction_hysteresis = false;
  /// theta_e: tendon j bends the tip like the mapping's tendon j, direction 2 pi j / 3 - theta_e in the
  /// (kappa_x, kappa_y) plane, i.e. its channel lies at that angle + pi / 2 about the stylet axis.
  double tendon_angle_offset_rad = 0.0;

  /// For drawing only: the stylet's outer radius (nitinol tube, 1.3 mm) and the routing disks' radius.
  double outer_radius_mm = 0.65;
  double disk_radius_mm = 0.8;

  double totalLengthMm() const {
    return shaft_link_count * shaft_link_length_mm + articulated_link_count * articulated_pitch_mm;
  }
  int linkCount() const { return shaft_link_count + articulated_link_count; }
};

/// What sets the direction the tip cuts in.
enum class TipCutModel {
  /// The tip cuts along its own heading (the mean over each increment); a stiff penalty holds it there.
  cutting_line,
  /// The cut leaves the tip's heading by the angle at which the uncut tissue's resistance to off-axis
  /// cutting balances the lateral force on the tip: angle = lateral force / (factor E).
  force_balance,
};

/// The tissue block behind the template, and the guide that holds the stylet straight before it.
struct TissueParameters {
  double young_modulus_N_mm2 = 0.19;  ///< SimuGel, E ~ 0.19 MPa
  /// Lateral spring per unit length k = factor * E [N/mm per mm].
  double lateral_stiffness_factor = 1.3;
  double lateral_damping_N_s_per_mm2 = 0.0;        ///< viscous part of the lateral springs, per unit length
  double tip_lateral_stiffness_N_per_mm = 2000.0;  ///< uncut tissue against sideways motion of the tip
  TipCutModel tip_model = TipCutModel::cutting_line;
  /// force_balance: the lateral force [N] per radian the tip cuts off its own axis is this times E.
  double tip_off_axis_stiffness_factor_mm2 = 1.69;
  double guide_stiffness_N_per_mm2 = 20.0;  ///< template and needle guide, per unit length
  double axial_friction_N_per_mm = 0.005;   ///< along the inserted length
  /// Coulomb friction on top: mu times each tissue spring's (lateral, normal) force, along the stylet
  /// against its sliding (regularised: tanh(travel per increment / 0.01 mm)). 0: none.
  double coulomb_friction_coefficient = 0.0;
  double cutting_force_N = 0.3;  ///< at the tip
  /// Stylet length already in tissue at t = 0, in a straight pre-cut channel along z. The world origin is
  /// the tip at t = 0, so the tissue surface (template face) lies at z = -pre_inserted_depth_mm.
  double pre_inserted_depth_mm = 45.0;

  double lateralStiffnessPerLength() const { return lateral_stiffness_factor * young_modulus_N_mm2; }
  double tipOffAxisStiffnessNPerRad() const {
    return tip_off_axis_stiffness_factor_mm2 * young_modulus_N_mm2;
  }
};

/// Quasi-static equilibrium per insertion increment, by Newton iterations on the joint angles.
struct QuasiStaticSettings {
  double max_increment_mm = 0.5;      ///< stage travel per equilibrium solve
  int samples_per_link = 2;           ///< tissue spring stations per link
  double angle_tolerance_rad = 1e-8;  ///< Newton step size (max norm) at convergence
  int max_iterations = 60;
};

}  // namespace stylet
