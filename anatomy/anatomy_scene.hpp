#pragma once
/// @file
/// The organs at risk of one run, in the run's (the entry hole's) frame, and the needle's clearance from
/// each: the distance between the needle's surface (its centerline widened by its radius) and the organ's.

#include <Eigen/Core>
#include <vector>

#include "anatomy/insertion_template.hpp"
#include "anatomy/organ_at_risk.hpp"

namespace stylet {

class AnatomyScene final {
 public:
  AnatomyScene() = default;
  AnatomyScene(std::vector<OrganAtRisk> organs, double needle_radius_mm)
      : organs_(std::move(organs)), needle_radius_mm_(needle_radius_mm) {}

  const std::vector<OrganAtRisk>& organs() const { return organs_; }
  bool empty() const { return organs_.empty(); }
  double needleRadiusMm() const { return needle_radius_mm_; }

  /// The clearance of a needle tip at `tip_mm` from organ `organ` [mm] (negative: the needle is in it).
  double tipClearance(std::size_t organ, const Eigen::Vector3d& tip_mm) const;
  /// The smallest clearance along the whole centerline (base first), every segment measured, not sampled.
  double needleClearance(std::size_t organ, const std::vector<Eigen::Vector3d>& centerline_mm) const;

 private:
  std::vector<OrganAtRisk> organs_;
  double needle_radius_mm_ = 0.0;
};

/// A point of the patient frame in the frame of `hole` (origin at the hole, z along the template's axis).
Eigen::Vector3d seenFromHole(const Eigen::Vector3d& patient_mm, const InsertionTemplate& grid,
                             const TemplateHole& hole);
/// The organs (patient frame) moved into the frame of `hole`. Throws std::invalid_argument as
/// makeOrganGeometry.
AnatomyScene sceneSeenFromHole(const std::vector<OrganAtRisk>& organs, const InsertionTemplate& grid,
                               const TemplateHole& hole, double needle_radius_mm,
                               const MeshOrganFactory& meshes = {});

}  // namespace stylet
