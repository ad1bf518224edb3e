#pragma once
/// @file
/// An organ at risk: its name, the clearance a needle must keep from it, and its shape as plain data (what
/// a scenario gives and the controller ABI passes) with the distance geometry made from it.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>

#include "anatomy/organ_geometry.hpp"
#include "anatomy/triangle_mesh.hpp"

namespace stylet {

enum class OrganShapeKind { sphere, capsule, ellipsoid, mesh };

struct OrganShape {
  OrganShapeKind kind = OrganShapeKind::sphere;
  Eigen::Vector3d center_mm = Eigen::Vector3d::Zero();  ///< sphere, ellipsoid
  double radius_mm = 0.0;                               ///< sphere, capsule
  Eigen::Vector3d start_mm = Eigen::Vector3d::Zero(), end_mm = Eigen::Vector3d::Zero();  ///< capsule axis
  Eigen::Vector3d radii_mm = Eigen::Vector3d::Zero();                                    ///< ellipsoid
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  ///< ellipsoid: its axes as columns (organ to world)
  std::shared_ptr<const TriangleMesh> mesh;            ///< mesh
};

/// The shape moved rigidly: p -> rotation * p + translation_mm.
OrganShape movedShape(const OrganShape& shape, const Eigen::Matrix3d& rotation,
                      const Eigen::Vector3d& translation_mm);
/// What makes a mesh's geometry (makeMeshOrgan, which needs FCL: the host reaches it through its mesh module,
/// so that the primitives need no library).
using MeshOrganFactory = std::function<std::unique_ptr<OrganGeometry>(const TriangleMesh&)>;

/// Throws std::invalid_argument when the shape is not a valid one (radii, a mesh that is not closed, a mesh
/// without a factory).
std::unique_ptr<OrganGeometry> makeOrganGeometry(const OrganShape& shape, const MeshOrganFactory& meshes);

struct OrganAtRisk {
  std::string name;
  OrganShape shape;
  double margin_mm = 0.0;  ///< the clearance the needle's surface keeps from the organ's
  std::shared_ptr<const OrganGeometry> geometry;
};

/// An organ with its geometry made. Throws std::invalid_argument as makeOrganGeometry.
OrganAtRisk makeOrganAtRisk(std::string name, OrganShape shape, double margin_mm,
                            const MeshOrganFactory& meshes = {});
/// The same organ moved rigidly (p -> rotation * p + translation_mm), its geometry made anew.
OrganAtRisk movedOrgan(const OrganAtRisk& organ, const Eigen::Matrix3d& rotation,
                       const Eigen::Vector3d& translation_mm, const MeshOrganFactory& meshes = {});

}  // namespace stylet
