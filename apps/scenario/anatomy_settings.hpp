#pragma once
/// @file
/// The scenario's `anatomy` section: the needle's radius, the target, the template and its hole (declared
/// here), and the organs at risk, one named section each below anatomy.organs (OrganSettings; the loader
/// gives every organ named in a scenario a copy of the organ keys, "<name>" in the documented paths).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "anatomy/insertion_template.hpp"

namespace stylet {

/// Where an organ's keys are documented: anatomy.organs.<name>.shape and so on.
inline constexpr const char* kOrganKeyPlaceholder = "<name>";
inline const std::string kOrganSection = "anatomy.organs";

struct OrganSettings {
  std::string shape = "sphere";
  Eigen::Vector3d center_mm = Eigen::Vector3d::Zero();
  double radius_mm = 1.0;
  Eigen::Vector3d start_mm = Eigen::Vector3d::Zero(), end_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d radii_mm = Eigen::Vector3d::Ones();
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();
  std::string file;
  double scale = 1.0;
  Eigen::Vector3d translation_mm = Eigen::Vector3d::Zero();
  double margin_mm = 0.0;

  /// `section`: the organ's own section, "anatomy.organs.<name>" with the placeholder or the name.
  template <typename Keys>
  static void declareKeys(Keys& k, const std::string& section) {
    using S = OrganSettings;
    const std::string shape_key = section + ".shape";
    k.choice("shape", &S::shape, {"sphere", "capsule", "ellipsoid", "mesh"},
             "sphere (center_mm, radius_mm), capsule (start_mm, end_mm, radius_mm: a tube with round ends), "
             "ellipsoid (center_mm, radii_mm, rotation_deg) or mesh (a closed surface from file).");
    k.vector3("center_mm", &S::center_mm, "mm", "Centre, patient frame.")
        .required()
        .when(shape_key, {"sphere", "ellipsoid"});
    k.number("radius_mm", &S::radius_mm, "mm", "Radius of the ball or of the tube.")
        .above(0)
        .required()
        .when(shape_key, {"sphere", "capsule"});
    k.vector3("start_mm", &S::start_mm, "mm", "One end of the capsule's axis, patient frame.")
        .required()
        .when(shape_key, {"capsule"});
    k.vector3("end_mm", &S::end_mm, "mm", "The other end of the capsule's axis.")
        .required()
        .when(shape_key, {"capsule"});
    k.vector3("radii_mm", &S::radii_mm, "mm", "Semi-axes along the ellipsoid's own x, y, z.")
        .above(0)
        .required()
        .when(shape_key, {"ellipsoid"});
    k.vector3(
         "rotation_deg", &S::rotation_deg, "deg",
         "[a, b, c]: the ellipsoid or mesh turned about the patient x axis by a, then about y by b, then "
         "about z by c (R = Rz(c) Ry(b) Rx(a)).")
        .within(-360, 360)
        .when(shape_key, {"ellipsoid", "mesh"});
    k.file("file", &S::file,
           "A closed triangle surface (STL, OBJ, PLY, ... read with Assimp): every edge shared by two "
           "triangles.")
        .required()
        .when(shape_key, {"mesh"});
    k.number("scale", &S::scale, "", "mm per unit of the mesh file (1000 for a file in metres).")
        .above(0)
        .when(shape_key, {"mesh"});
    k.vector3("translation_mm", &S::translation_mm, "mm",
              "Where the mesh's origin goes, patient frame (after scale and rotation_deg).")
        .when(shape_key, {"mesh"});
    k.number("margin_mm", &S::margin_mm, "mm",
             "Clearance the needle's surface keeps from the organ's: closer is a violation (the run fails), "
             "and the constrained controller plans to keep it.")
        .atLeast(0)
        .required();
  }
};

struct AnatomySettings {
  double needle_radius_mm = 0.75;
  std::vector<double> target_mm;  ///< empty: none; else three numbers, patient frame
  double target_radius_mm = 0.0;
  InsertionTemplate grid;
  std::string hole = "A1";

  template <typename Keys>
  static void declareKeys(Keys& k) {
    using S = AnatomySettings;
    k.number("needle_radius_mm", &S::needle_radius_mm, "mm",
             "Outer radius of the needle around the stylet (17 G brachytherapy needle: 0.75): clearances are "
             "from its surface.")
        .atLeast(0);
    k.numberList("target_mm", &S::target_mm, "mm",
                 "[x, y, z] of the target, patient frame; reference.type anatomy_target steers to it.");
    k.number("target_radius_mm", &S::target_radius_mm, "mm",
             "The target as a small ball (0: a point); summary.json says whether the tip ended inside it.")
        .atLeast(0);
    k.integer(
         "template.rows", [](auto& s) -> auto& { return s.grid.rows; }, "",
         "Rows of holes in the template, lettered A, B, ...")
        .within(1, 26);
    k.integer(
         "template.columns", [](auto& s) -> auto& { return s.grid.columns; }, "",
         "Columns of holes, numbered 1, 2, ...")
        .within(1, 99);
    k.number(
         "template.spacing_mm", [](auto& s) -> auto& { return s.grid.spacing_mm; }, "mm",
         "Distance between neighbouring holes.")
        .above(0);
    k.vector3(
        "template.origin_mm", [](auto& s) -> auto& { return s.grid.origin_mm; }, "mm",
        "The grid's centre on the template's face, patient frame.");
    k.vector3(
        "template.axis", [](auto& s) -> auto& { return s.grid.axis; }, "",
        "The insertion direction through every hole, patient frame (normalised).");
    k.vector3(
        "template.row_direction", [](auto& s) -> auto& { return s.grid.row_direction; }, "",
        "Along a row (columns grow), patient frame; its part across the axis is used.");
    k.text("template.hole", &S::hole,
           "The entry hole, e.g. C4. The run's frame is the hole's: origin at the hole, z along the axis, x "
           "along the row; plant, reference and results are in it, organs and target are moved into it.");
  }
};

}  // namespace stylet
