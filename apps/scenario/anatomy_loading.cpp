#include "apps/scenario/anatomy_loading.hpp"

#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <sstream>

#include "anatomy/anatomy_scene.hpp"
#include "anatomy/mesh_file.hpp"
#include "apps/io/host_module.hpp"
#include "apps/mesh/mesh_module.hpp"
#include "apps/scenario/anatomy_settings.hpp"
#include "apps/scenario/settings_keys.hpp"
#include "apps/scenario/yaml_tree.hpp"

namespace stylet {
namespace {

bool isOrganName(const std::string& name) {
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
  return true;
}

void replaceAll(std::string& text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

Eigen::Matrix3d rotationFromDegrees(const Eigen::Vector3d& degrees) {
  const Eigen::Vector3d r = degrees * (3.14159265358979323846 / 180.0);
  return (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

std::string millimetres(double value) {
  std::ostringstream text;
  text.precision(3);
  text << std::fixed << value << " mm";
  return text.str();
}

// The node to blame for a key: the key itself when given, else its section, else the top.
YAML::Node blame(const YAML::Node& root, const std::string& key, const std::string& section) {
  if (const YAML::Node node = lookup(root, key)) return node;
  if (const YAML::Node node = lookup(root, section)) return node;
  return root;
}

// The organ's shape in the patient frame; a mesh read from its file (problems at the file key).
std::optional<OrganShape> organShape(const OrganSettings& o, const std::string& section,
                                     const YAML::Node& root, ScenarioValidator& v) {
  OrganShape shape;
  if (o.shape == "sphere") {
    shape.kind = OrganShapeKind::sphere;
    shape.center_mm = o.center_mm;
    shape.radius_mm = o.radius_mm;
  } else if (o.shape == "capsule") {
    shape.kind = OrganShapeKind::capsule;
    shape.start_mm = o.start_mm;
    shape.end_mm = o.end_mm;
    shape.radius_mm = o.radius_mm;
  } else if (o.shape == "ellipsoid") {
    shape.kind = OrganShapeKind::ellipsoid;
    shape.center_mm = o.center_mm;
    shape.radii_mm = o.radii_mm;
    shape.axes = rotationFromDegrees(o.rotation_deg);
  } else {
    shape.kind = OrganShapeKind::mesh;
    const std::string key = section + ".file";
    try {
      TriangleMesh mesh = meshModule().read_mesh_file(o.file);
      for (Eigen::Vector3d& vertex : mesh.vertices_mm) vertex *= o.scale;
      mesh = transformed(mesh, rotationFromDegrees(o.rotation_deg), o.translation_mm);
      if (const std::string problem = meshProblem(mesh); !problem.empty()) {
        v.fail(blame(root, key, section), key, o.file + " cannot bound an organ: " + problem);
        return std::nullopt;
      }
      shape.mesh = std::make_shared<TriangleMesh>(std::move(mesh));
    } catch (const MeshFileError& e) {
      v.fail(blame(root, key, section), key, e.what());
      return std::nullopt;
    } catch (const HostModuleError& e) {
      v.fail(blame(root, key, section), key, e.what());
      return std::nullopt;
    }
  }
  return shape;
}

}  // namespace

MeshOrganFactory scenarioMeshFactory() {
  return [](const TriangleMesh& mesh) { return meshModule().make_mesh_organ(mesh); };
}

void expandOrganKeys(YAML::Node root, std::vector<KeySpec>& keys, ScenarioValidator& v) {
  const std::string placeholder_section = kOrganSection + "." + kOrganKeyPlaceholder;
  std::vector<KeySpec> organ_keys, others;
  for (KeySpec& key : keys)
    (key.path.rfind(placeholder_section + ".", 0) == 0 ? organ_keys : others).push_back(key);
  keys = std::move(others);
  YAML::Node anatomy = root["anatomy"];
  if (!anatomy.IsMap() || !anatomy["organs"]) return;
  const YAML::Node organs = anatomy["organs"];
  if (!organs.IsMap() || organs.size() == 0) {
    if (!organs.IsMap() && !organs.IsNull())
      v.fail(organs, kOrganSection,
             "expected a mapping of organ names to their keys, got " + ScenarioValidator::shown(organs));
    anatomy.remove("organs");
    return;
  }
  std::vector<std::string> misnamed;
  for (auto it = organs.begin(); it != organs.end(); ++it) {
    const std::string name = it->first.Scalar();
    if (!isOrganName(name)) {
      v.fail(it->first, kOrganSection + "." + name,
             "an organ's name must start with a letter and hold only letters, digits, _ and -");
      misnamed.push_back(name);
      continue;
    }
    for (KeySpec key : organ_keys) {
      replaceAll(key.path, kOrganKeyPlaceholder, name);
      replaceAll(key.only_when_key, kOrganKeyPlaceholder, name);
      keys.push_back(std::move(key));
    }
  }
  // Reported once: the walk would call them unknown keys as well.
  YAML::Node writable = anatomy["organs"];
  for (const std::string& name : misnamed) writable.remove(name);
  if (writable.size() == 0) anatomy.remove("organs");
}

void loadAnatomy(const YAML::Node& root, const YAML::Node& resolved, ScenarioValidator& v, Scenario& s) {
  const AnatomySettings& a = s.anatomy;
  const std::string grid_problem = a.grid.problem();
  if (!grid_problem.empty()) {
    v.fail(blame(root, "anatomy.template", "anatomy"), "anatomy.template", grid_problem);
    return;
  }
  const std::optional<TemplateHole> hole = a.grid.hole(a.hole);
  if (!hole) {
    v.fail(blame(root, "anatomy.template.hole", "anatomy.template"), "anatomy.template.hole",
           "\"" + a.hole + "\" is not a hole of the template (" + holeRangeText(a.grid) + ")");
    return;
  }
  s.entry_hole = *hole;
  std::optional<Eigen::Vector3d> target;
  if (!a.target_mm.empty()) {
    if (a.target_mm.size() != 3) {
      v.fail(lookup(root, "anatomy.target_mm"), "anatomy.target_mm", "expected [x, y, z] (3 numbers)");
      return;
    }
    target = Eigen::Vector3d(a.target_mm[0], a.target_mm[1], a.target_mm[2]);
    s.anatomy_target_mm = seenFromHole(*target, a.grid, *hole);
  }
  if (s.reference.type == ReferenceType::anatomy_target) {
    if (!target) {
      v.fail(blame(root, "reference.type", "reference"), "reference.type",
             "anatomy_target needs anatomy.target_mm");
      return;
    }
    s.reference.target_mm = seenFromHole(*target, a.grid, *hole);
  }
  const YAML::Node organs = lookup(resolved, kOrganSection);
  if (!organs || !organs.IsMap()) return;
  const MeshOrganFactory meshes = scenarioMeshFactory();
  for (auto it = organs.begin(); it != organs.end(); ++it) {
    const std::string name = it->first.Scalar();
    const std::string section = kOrganSection + "." + name;
    const OrganSettings o = SettingsKeys<OrganSettings>(section).read(resolved);
    std::optional<OrganShape> shape = organShape(o, section, root, v);
    if (!shape) continue;
    try {
      s.organs_at_risk.push_back(makeOrganAtRisk(name, std::move(*shape), o.margin_mm, meshes));
    } catch (const std::exception& e) {
      v.fail(blame(root, section, kOrganSection), section, e.what());
      continue;
    }
    const OrganAtRisk& organ = s.organs_at_risk.back();
    if (!target) continue;
    const double clearance = organ.geometry->toPoint(*target).distance_mm - a.needle_radius_mm;
    if (organ.geometry->toPoint(*target).distance_mm < 0.0) {
      v.fail(lookup(root, "anatomy.target_mm"), "anatomy.target_mm", "the target lies inside " + name);
    } else if (clearance < organ.margin_mm) {
      v.fail(lookup(root, "anatomy.target_mm"), "anatomy.target_mm",
             "the target lies within " + name + "'s margin of " + millimetres(organ.margin_mm) +
                 " (a needle there clears it by " + millimetres(clearance) + "): no run can reach it safely");
    }
  }
  if (!s.organs_at_risk.empty() && v.problems.empty())
    s.anatomy_scene = std::make_shared<const AnatomyScene>(
        sceneSeenFromHole(s.organs_at_risk, a.grid, *hole, a.needle_radius_mm, meshes));
}

}  // namespace stylet
