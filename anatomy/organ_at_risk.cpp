#include "anatomy/organ_at_risk.hpp"

#include <cmath>
#include <stdexcept>

namespace stylet {

OrganShape movedShape(const OrganShape& shape, const Eigen::Matrix3d& rotation,
                      const Eigen::Vector3d& translation_mm) {
  OrganShape moved = shape;
  moved.center_mm = rotation * shape.center_mm + translation_mm;
  moved.start_mm = rotation * shape.start_mm + translation_mm;
  moved.end_mm = rotation * shape.end_mm + translation_mm;
  moved.axes = rotation * shape.axes;
  if (shape.mesh)
    moved.mesh = std::make_shared<TriangleMesh>(transformed(*shape.mesh, rotation, translation_mm));
  return moved;
}

std::unique_ptr<OrganGeometry> makeOrganGeometry(const OrganShape& shape, const MeshOrganFactory& meshes) {
  switch (shape.kind) {
    case OrganShapeKind::sphere:
      return makeSphereOrgan(shape.center_mm, shape.radius_mm);
    case OrganShapeKind::capsule:
      return makeCapsuleOrgan(shape.start_mm, shape.end_mm, shape.radius_mm);
    case OrganShapeKind::ellipsoid:
      return makeEllipsoidOrgan(shape.center_mm, shape.axes, shape.radii_mm);
    case OrganShapeKind::mesh:
      if (!shape.mesh) throw std::invalid_argument("a mesh organ without a mesh");
      if (!meshes) throw std::invalid_argument("no mesh geometry available for a mesh organ");
      return meshes(*shape.mesh);
  }
  throw std::invalid_argument("unknown organ shape");
}

OrganAtRisk makeOrganAtRisk(std::string name, OrganShape shape, double margin_mm,
                            const MeshOrganFactory& meshes) {
  if (!(margin_mm >= 0.0) || !std::isfinite(margin_mm))
    throw std::invalid_argument(name + ": the margin must be finite and >= 0 mm");
  OrganAtRisk organ{std::move(name), std::move(shape), margin_mm, nullptr};
  organ.geometry = makeOrganGeometry(organ.shape, meshes);
  return organ;
}

OrganAtRisk movedOrgan(const OrganAtRisk& organ, const Eigen::Matrix3d& rotation,
                       const Eigen::Vector3d& translation_mm, const MeshOrganFactory& meshes) {
  return makeOrganAtRisk(organ.name, movedShape(organ.shape, rotation, translation_mm), organ.margin_mm,
                         meshes);
}

}  // namespace stylet
