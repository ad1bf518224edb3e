#include "tracking/camera_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <iomanip>
#include <numbers>
#include <set>
#include <sstream>

#include "common/strict_yaml.hpp"
#include "common/yaml_file_reader.hpp"

namespace stylet {
namespace {

class Reader : public YamlFileReader<CameraFileError> {
 public:
  using YamlFileReader::YamlFileReader;

  Eigen::Vector3d vector3(const YAML::Node& map, const std::string& path, const std::string& key) const {
    const auto v = numbers(map, path, key, 3);
    return {v[0], v[1], v[2]};
  }

  Camera camera(const YAML::Node& node, const std::string& path) const {
    if (!node.IsMap()) fail(node, path, "expected a mapping");
    onlyKnownKeys(node, path + ".",
                  {"name", "width_px", "height_px", "fx_px", "fy_px", "cx_px", "cy_px", "horizontal_fov_deg",
                   "distortion", "rotation", "translation_mm", "eye_mm", "target_mm", "up", "calibration"});
    const std::string p = path + ".";
    Camera camera;
    if (node["name"]) camera.name = node["name"].Scalar();
    const int width = static_cast<int>(integer(node, p, "width_px")),
              height = static_cast<int>(integer(node, p, "height_px"));
    if (width < 16 || height < 16 || width > 8192 || height > 8192)
      fail(node, p + "width_px", "image size must be 16..8192 px");
    if (node["horizontal_fov_deg"]) {
      if (node["fx_px"] || node["fy_px"])
        fail(node["horizontal_fov_deg"], p + "horizontal_fov_deg",
             "give either horizontal_fov_deg or fx_px/fy_px/cx_px/cy_px, not both");
      const double fov = number(node, p, "horizontal_fov_deg");
      if (!(fov > 1.0 && fov < 179.0))
        fail(node["horizontal_fov_deg"], p + "horizontal_fov_deg", "expected 1..179 degrees");
      camera.intrinsics = CameraIntrinsics::fromHorizontalFov(width, height, fov * std::numbers::pi / 180.0);
    } else {
      camera.intrinsics.width_px = width;
      camera.intrinsics.height_px = height;
      camera.intrinsics.fx_px = number(node, p, "fx_px");
      camera.intrinsics.fy_px = number(node, p, "fy_px");
      camera.intrinsics.cx_px = number(node, p, "cx_px");
      camera.intrinsics.cy_px = number(node, p, "cy_px");
    }
    if (node["distortion"]) {
      const auto d = numbers(node, p, "distortion", 5);
      std::copy(d.begin(), d.end(), camera.intrinsics.distortion.begin());
    }
    if (node["rotation"]) {
      if (node["eye_mm"])
        fail(node["eye_mm"], p + "eye_mm",
             "give either rotation/translation_mm or eye_mm/target_mm/up, not both");
      const YAML::Node rows = node["rotation"];
      if (!rows.IsSequence() || rows.size() != 3) fail(rows, p + "rotation", "expected 3 rows of 3 numbers");
      for (std::size_t r = 0; r < 3; ++r) {
        const std::string where = p + "rotation[" + std::to_string(r) + "]";
        if (!rows[r].IsSequence() || rows[r].size() != 3) fail(rows[r], where, "expected a row of 3 numbers");
        for (std::size_t c = 0; c < 3; ++c) {
          double value = 0.0;
          if (!rows[r][c].IsScalar() || !YAML::convert<double>::decode(rows[r][c], value) ||
              !std::isfinite(value))
            fail(rows[r][c], where + "[" + std::to_string(c) + "]", "expected a finite number");
          camera.pose.rotation(static_cast<int>(r), static_cast<int>(c)) = value;
        }
      }
      camera.pose.translation_mm = vector3(node, p, "translation_mm");
    } else if (node["eye_mm"]) {
      const Eigen::Vector3d eye = vector3(node, p, "eye_mm"), target = vector3(node, p, "target_mm"),
                            up = vector3(node, p, "up");
      if ((target - eye).norm() < 1e-6) fail(node["target_mm"], p + "target_mm", "must differ from eye_mm");
      if ((target - eye).normalized().cross(up).norm() < 1e-6)
        fail(node["up"], p + "up", "must not be parallel to the viewing direction");
      camera.pose = CameraPose::lookAt(eye, target, up);
    } else {
      fail(node, p + "rotation", "missing; give rotation and translation_mm, or eye_mm, target_mm and up");
    }
    if (auto problem = cameraProblem(camera)) fail(node, path, *problem);
    return camera;
  }

  CameraFile read() const {
    const YAML::Node& top = root();
    if (!top.IsMap()) fail(top, "(top level)", "expected a mapping with format and cameras");
    onlyKnownKeys(top, "", {"format", "cameras"});
    const YAML::Node format = top["format"];
    if (!format || !format.IsScalar() || format.Scalar() != "stylet-camera/1")
      fail(format, "format", "expected 'format: stylet-camera/1'");
    const YAML::Node list = top["cameras"];
    if (!list || !list.IsSequence() || list.size() < 1 || list.size() > 8)
      fail(list, "cameras", "expected a list of 1 to 8 cameras");
    CameraFile result;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string path = "cameras[" + std::to_string(i) + "]";
      result.cameras.push_back(camera(list[i], path));
      CameraCalibrationInfo info;
      if (const YAML::Node c = list[i]["calibration"]) {
        if (!c.IsMap()) fail(c, path + ".calibration", "expected a mapping");
        onlyKnownKeys(c, path + ".calibration.", {"rms_reprojection_px", "views"});
        if (c["rms_reprojection_px"])
          info.rms_reprojection_px = number(c, path + ".calibration.", "rms_reprojection_px");
        if (c["views"]) info.views = static_cast<int>(integer(c, path + ".calibration.", "views"));
      }
      result.calibration.push_back(info);
    }
    return result;
  }
};

}  // namespace

CameraFile readCameraFile(const std::string& file) {
  YAML::Node root;
  try {
    root = loadStrictYamlFile(file);
  } catch (const StrictYamlError& e) {
    throw CameraFileError(std::string("camera file ") + e.what());
  }
  return Reader(file, root).read();
}

std::string cameraFileText(const CameraFile& file, const std::string& comment) {
  std::ostringstream out;
  out << std::setprecision(17);
  out << "# " << comment << "\nformat: stylet-camera/1\ncameras:\n";
  for (std::size_t i = 0; i < file.cameras.size(); ++i) {
    const Camera& c = file.cameras[i];
    const CameraIntrinsics& k = c.intrinsics;
    out << "  - name: " << c.name << "\n    width_px: " << k.width_px << "\n    height_px: " << k.height_px
        << "\n    fx_px: " << k.fx_px << "\n    fy_px: " << k.fy_px << "\n    cx_px: " << k.cx_px
        << "\n    cy_px: " << k.cy_px << "\n    distortion: [" << k.distortion[0] << ", " << k.distortion[1]
        << ", " << k.distortion[2] << ", " << k.distortion[3] << ", " << k.distortion[4]
        << "]  # k1, k2, p1, p2, k3 (OpenCV's order)\n    rotation:  # world to camera\n";
    for (int r = 0; r < 3; ++r)
      out << "      - [" << c.pose.rotation(r, 0) << ", " << c.pose.rotation(r, 1) << ", "
          << c.pose.rotation(r, 2) << "]\n";
    out << "    translation_mm: [" << c.pose.translation_mm.x() << ", " << c.pose.translation_mm.y() << ", "
        << c.pose.translation_mm.z() << "]\n";
    if (i < file.calibration.size() && file.calibration[i].rms_reprojection_px >= 0.0)
      out << "    calibration:\n      rms_reprojection_px: " << file.calibration[i].rms_reprojection_px
          << "\n      views: " << file.calibration[i].views << "\n";
  }
  return out.str();
}

}  // namespace stylet
