#pragma once
/// @file
/// The scenario's anatomy made real: every organ named below anatomy.organs given the organ keys, meshes
/// read (through stylet-mesh.so), the organs built in the patient frame and moved into the entry hole's,
/// and the checks across keys (template, hole, target against the organs).

#include <yaml-cpp/yaml.h>

#include <vector>

#include "apps/scenario/scenario.hpp"
#include "apps/scenario/scenario_schema.hpp"
#include "apps/scenario/scenario_validator.hpp"

namespace stylet {

/// Replaces the documented organ keys ("anatomy.organs.<name>.*") in `keys` by a copy for every organ
/// `root` names. An empty anatomy.organs is dropped from `root`; one that is not a mapping, or a name that
/// is not a word, is a problem in `v`.
void expandOrganKeys(YAML::Node root, std::vector<KeySpec>& keys, ScenarioValidator& v);

/// Mesh geometry through stylet-mesh.so (opened on first use; throws HostModuleError when it cannot be).
MeshOrganFactory scenarioMeshFactory();

/// Fills s.organs_at_risk, s.anatomy_scene and s.entry_hole from the resolved scenario (s.anatomy read);
/// problems at their keys in `v`.
void loadAnatomy(const YAML::Node& root, const YAML::Node& resolved, ScenarioValidator& v, Scenario& s);

}  // namespace stylet
