#pragma once
/// @file
/// The multibody stylet inserted quasi-statically into the tissue spring field.
///
/// Insertion at <= 25 mm/s is slow against the stylet's bending modes (~1e5 rad/s), so inertia is neglected:
/// for each stage increment the joint angles q are the equilibrium of joint stiffness, tendon forces,
/// lateral tissue springs toward the cut channel (with optional damping, as a backward-Euler term), the
/// template/guide, axial friction, the cutting force and the uncut tissue that keeps the tip on its
/// cutting line. The cutting line starts at the cut front along the mean of the tip headings at the start
/// and end of the increment (the chord of the arc the tip cuts); with TipCutModel::force_balance the cut
/// leaves it by the angle the tip's lateral force and the tissue's off-axis resistance balance at. Each
/// equilibrium is found by Newton iterations on the exact tangent (springs, tendon and load geometric
/// stiffness, the turning cutting line) in closed-form kinematics (ChainKinematics, which the tests check
/// against Simbody).
/// Units: mm, N, s, rad. World frame: the tip at t = 0 is the origin, insertion along +z.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <memory>
#include <vector>

#include "simulation/multibody/chain_force_derivatives.hpp"
#include "simulation/multibody/chain_kinematics.hpp"
#include "simulation/multibody/chain_loads.hpp"
#include "simulation/multibody/chain_tangent_solver.hpp"
#include "simulation/multibody/multibody_parameters.hpp"
#include "simulation/multibody/tendon_route.hpp"
#include "simulation/multibody/tissue_channel.hpp"

namespace stylet {

struct QuasiStaticStatistics {
  long increments = 0;
  long newton_iterations = 0;
  long tangent_factorizations = 0;
  long dense_tangent_factorizations = 0;  ///< of those, where the recursion along the chain did not apply
  long finite_difference_jacobians = 0;   ///< the fallback when Newton on the tangent stalls
};

class QuasiStaticStylet {
 public:
  /// Throws std::invalid_argument on non-physical parameters.
  QuasiStaticStylet(const StyletGeometry& geometry, const TissueParameters& tissue,
                    const QuasiStaticSettings& settings);

  void reset();
  /// Tendon tensions [N] from now on (held until changed).
  void setTensions(const Eigen::Vector3d& tensions_N);
  /// A constant external force [N] on the tip (a contact, a test load; not counted in insertionForce).
  void setTipLoad(const Eigen::Vector3d& force_N);
  /// Moves the stage by travel_mm (negative retracts) over duration_s, in increments of at most
  /// max_increment_mm, finding the equilibrium after each. With no travel it re-solves once (a tension
  /// change at rest). Throws std::runtime_error if an equilibrium is not found.
  void advance(double travel_mm, double duration_s);

  double stageTravelMm() const { return stage_travel_mm_; }
  const Eigen::Vector3d& tensions() const { return tensions_N_; }
  Eigen::Vector3d tipPosition() const;
  /// The tip link's axis (it swings with tension even at rest).
  Eigen::Vector3d tipDirection() const;
  /// The direction the tip has been cutting along: the channel's last segment (what a tracker estimates
  /// from successive tip positions); the tip link's axis before anything is cut.
  Eigen::Vector3d pathDirection() const;
  /// Joint centres from the base to the tip, then the tip.
  std::vector<Eigen::Vector3d> centerline() const;
  /// Tendon j's via points in the world at the last equilibrium, base first.
  std::vector<Eigen::Vector3d> tendonRoute(int tendon) const;
  const ChainKinematics& chain() const { return chain_; }
  const StyletGeometry& geometry() const { return geometry_; }
  const QuasiStaticSettings& settings() const { return settings_; }
  /// Twist [rad] of each articulated link about its axis relative to the last shaft link.
  std::vector<double> articulatedTwist() const;
  /// Axial force [N] the stage pushes with at the last equilibrium: minus the z part of every tissue, guide,
  /// friction and cutting force on the stylet (tendon forces are internal to stylet and stage).
  double insertionForce() const;
  const QuasiStaticStatistics& statistics() const { return statistics_; }
  /// For an integrator of the same stylet's dynamics (DynamicStylet): an increment toward stage travel
  /// new_travel_mm from the last accepted state, with the channel and the cutting line fixed over it as in
  /// the quasi-static solve.
  void beginExternalIncrement(double new_travel_mm, double duration_s);
  /// The generalized forces [N mm] of the tendons, tissue, guide, friction and cutting (not the joint
  /// springs) at angles q [rad] with the stage at travel_mm, within the increment.
  const Eigen::VectorXd& externalForces(const Eigen::VectorXd& q, double travel_mm);
  /// Ends the increment at angles q: the stylet takes them and the channel grows, as after a solve.
  void endExternalIncrement(const Eigen::VectorXd& q);
  /// Joint stiffness [N mm/rad], three per joint (two bending, one torsion).
  const Eigen::VectorXd& jointStiffness() const { return joint_stiffness_; }
  const Eigen::VectorXd& jointAngles() const { return q_; }
  const Eigen::Vector3d& equilibriumTensions() const { return equilibrium_tensions_N_; }
  /// For the tests: the largest difference between the analytic tangent and central differences of the
  /// residual [N mm/rad], at the present angles for a next increment of travel_mm over duration_s, and the
  /// largest tangent entry for scale. Leaves the state as it was.
  std::pair<double, double> tangentDifference(double travel_mm, double duration_s);
  double insertedLengthMm() const { return tissue_.pre_inserted_depth_mm + stage_travel_mm_; }

 private:
  struct Sample {
    int link;
    Eigen::Vector3d station;  ///< in the link frame
    double arc_from_tip_mm;
    double weight_mm;  ///< stylet length the spring stands for
  };
  struct ViaPoint {
    int link;  ///< -1: the base
    Eigen::Vector3d station;
  };
  /// What stays fixed during one increment's Newton iterations.
  struct Increment {
    Eigen::Vector3d start_direction;  ///< tip heading at the start
    double base_z = 0, inserted_mm = 0, cut_mm = 0;
    bool cutting = false;
    double motion = 0;   ///< sign of the stage travel
    double sliding = 0;  ///< the Coulomb friction's regularised sign of the stage travel
    double damping_per_length = 0;
  };
  /// Also places the tissue samples for the increment's inserted length.
  Increment prepareIncrement(double new_travel_mm, double duration_s);
  void placeSamples(double inserted_mm);
  void rememberLinkPoses();
  /// Whether the tip, along_mm into this increment's cut, cuts off its heading by the force balance (else
  /// the cutting line's penalty holds it: the rule, or the rigid limit of a cut too short for an angle).
  bool cutsByForceBalance(double along_mm) const;
  /// A force from outside the stylet (tissue, guide, friction, cutting), also summed for insertionForce.
  void addTissueForce(int link, const Eigen::Vector3d& point, const Eigen::Vector3d& force);
  void addTendonForces(const Increment& increment, bool with_tangent);
  /// residual_ = K q - J^T F at q_; with_tangent also gathers how the forces change with q.
  void evaluateResidual(const Increment& increment, bool with_tangent);
  /// Factors dR/dq = K - dQ/dq from what the last evaluateResidual(.., true) gathered.
  void factorTangent();
  void assembleDenseTangent();
  Eigen::VectorXd solveTangent(const Eigen::VectorXd& rhs) const;
  void factorFiniteDifferenceJacobian(const Increment& increment);
  void solveIncrement(double new_travel_mm, double duration_s);
  /// The stylet at q_ ends the increment at new_travel_mm: the channel grows, the poses are remembered.
  void acceptIncrement(const Increment& increment, double new_travel_mm);
  /// solveIncrement with the tensions going from_N -> to_N; on failure the step (travel and tension change)
  /// is taken in halves, up to 6 times.
  void solveSubdividing(double new_travel_mm, double duration_s, const Eigen::Vector3d& from_N,
                        const Eigen::Vector3d& to_N, int depth);
  double baseZ(double travel_mm) const { return travel_mm - geometry_.totalLengthMm(); }

  StyletGeometry geometry_;
  TissueParameters tissue_;
  QuasiStaticSettings settings_;
  ChainKinematics chain_;
  TissueChannel channel_;
  Eigen::VectorXd q_, joint_stiffness_;
  Eigen::Vector3d tensions_N_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d tip_load_N_ = Eigen::Vector3d::Zero();
  /// Per tendon +1 pulled, -1 released: the direction it last slid (tendon_friction_hysteresis).
  Eigen::Vector3d tendon_sliding_ = Eigen::Vector3d::Ones();
  Eigen::Vector3d tissue_force_N_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d equilibrium_tensions_N_ =
      Eigen::Vector3d::Zero();  ///< the tensions q_ is in equilibrium with
  double stage_travel_mm_ = 0.0;
  Increment external_increment_;
  double external_end_travel_mm_ = 0.0;
  Eigen::VectorXd accepted_q_;
  /// The last increment's change of q and its stage travel (0: no usable change, e.g. tensions changed);
  /// the next increment of the same travel starts from their extrapolation.
  Eigen::VectorXd last_increment_change_;
  double last_increment_travel_mm_ = 0.0;
  std::vector<std::pair<double, double>> gauss_rule_;  ///< nodes on [-1, 1] and weights
  std::vector<Sample> samples_;                        ///< placed for the present increment
  /// The links' poses at the last equilibrium (the tissue damping's reference).
  std::vector<Eigen::Vector3d> previous_link_origin_;
  std::vector<Eigen::Matrix3d> previous_link_rotation_;
  std::array<std::vector<ViaPoint>, 3> tendon_routes_;
  QuasiStaticStatistics statistics_;
  // Workspace reused across increments.
  ChainLoads loads_;
  ChainForceDerivatives force_derivatives_;
  std::vector<Eigen::Matrix3d> joint_load_stiffness_;
  TendonRouteForces tendon_forces_;
  std::vector<Eigen::Vector3d> via_world_;
  bool matrix_is_fresh_ = false;  ///< the factorization may serve the next increment
  ChainTangentSolver recursive_tangent_;
  bool tangent_is_recursive_ = false;
  Eigen::MatrixXd tangent_;  ///< the dense tangent, where the recursion does not apply
  Eigen::PartialPivLU<Eigen::MatrixXd> tangent_lu_;
  Eigen::PartialPivLU<Eigen::MatrixXd> exact_newton_;
  Eigen::VectorXd generalized_, residual_;
};

}  // namespace stylet
