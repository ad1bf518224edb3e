#include "apps/camera/camera_calibrate_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "apps/camera/image_header.hpp"
#include "apps/camera/image_io.hpp"
#include "apps/exit_codes.hpp"
#include "apps/io/command_input_error.hpp"
#include "apps/io/interruption.hpp"
#include "apps/io/output_is_input.hpp"
#include "common/checked_output.hpp"
#include "render/bench_cameras.hpp"
#include "tracking/camera_calibration_procedure.hpp"
#include "tracking/camera_file.hpp"

namespace stylet {
namespace {

CheckerboardSpec boardFrom(const CameraCalibrateOptions& o) {
  CheckerboardSpec board;
  char separator = 0;
  std::istringstream text(o.board);
  if (!(text >> board.inner_columns >> separator >> board.inner_rows) ||
      (separator != 'x' && separator != 'X') || !text.eof())
    throw CommandInputError("--board: expected inner corners as COLUMNSxROWS, e.g. 9x6, got '" + o.board +
                            "'");
  board.square_mm = o.square_mm;
  if (auto problem = board.problem()) throw CommandInputError("--board/--square-mm: " + *problem);
  return board;
}

Eigen::Vector3d vectorFrom(const std::string& text, const char* option) {
  Eigen::Vector3d v;
  char a = 0, b = 0;
  std::istringstream in(text);
  if (!(in >> v.x() >> a >> v.y() >> b >> v.z()) || a != ',' || b != ',' || !in.eof() || !v.allFinite())
    throw CommandInputError(std::string(option) + ": expected three numbers x,y,z, got '" + text + "'");
  return v;
}

void printComparison(const Camera& truth, const CameraCalibrationResult& r) {
  const CameraIntrinsics &t = truth.intrinsics, &k = r.camera.intrinsics;
  std::printf("  %-14s %14s %14s %12s\n", "parameter", "true", "calibrated", "difference");
  const auto row = [](const char* name, double a, double b) {
    std::printf("  %-14s %14.6g %14.6g %12.3g\n", name, a, b, b - a);
  };
  row("fx_px", t.fx_px, k.fx_px);
  row("fy_px", t.fy_px, k.fy_px);
  row("cx_px", t.cx_px, k.cx_px);
  row("cy_px", t.cy_px, k.cy_px);
  const char* names[5] = {"k1", "k2", "p1", "p2", "k3"};
  for (int i = 0; i < 5; ++i) row(names[i], t.distortion[i], k.distortion[i]);
  const Eigen::Vector3d tc = truth.pose.centerMm(), kc = r.camera.pose.centerMm();
  row("centre x_mm", tc.x(), kc.x());
  row("centre y_mm", tc.y(), kc.y());
  row("centre z_mm", tc.z(), kc.z());
  const double angle =
      Eigen::AngleAxisd(Eigen::Matrix3d(truth.pose.rotation.transpose() * r.camera.pose.rotation)).angle();
  std::printf("  %-14s %14s %14s %12.3g\n", "rotation_rad", "", "", angle);
}

void printFit(const CameraCalibrationResult& r) {
  std::printf("camera %s: board found in %d of %d views, RMS reprojection %.4f px; reference board %.4f px\n",
              r.camera.name.c_str(), r.intrinsic.views, r.views_offered, r.intrinsic.rms_reprojection_px,
              r.pose_rms_reprojection_px);
}

CameraFile calibrateRendered(const CameraCalibrateOptions& o, const CheckerboardSpec& board) {
  std::vector<Camera> truth;
  if (o.true_camera_file.empty())
    truth = {benchTopCamera(), benchSideCamera()};
  else
    truth = readCameraFile(o.true_camera_file).cameras;
  if (o.cameras < 1 || o.cameras > static_cast<int>(truth.size()))
    throw CommandInputError("--cameras: " + std::to_string(o.cameras) + " asked, " +
                            std::to_string(truth.size()) + " camera(s) known");
  CameraFile file;
  for (int i = 0; i < o.cameras; ++i) {
    RenderedCalibrationSettings settings;
    settings.board = board;
    settings.views = o.board_views;
    settings.pixel_noise_std = o.pixel_noise_std;
    settings.seed = o.seed + static_cast<std::uint64_t>(i);
    const CameraCalibrationResult r = calibrateFromRenders(truth[static_cast<std::size_t>(i)], settings);
    printFit(r);
    printComparison(truth[static_cast<std::size_t>(i)], r);
    file.cameras.push_back(r.camera);
    file.calibration.push_back({r.intrinsic.rms_reprojection_px, r.intrinsic.views});
  }
  return file;
}

CameraFile calibrateImages(const CameraCalibrateOptions& o, const CheckerboardSpec& board) {
  if (o.reference_image.empty())
    throw CommandInputError("--images needs --reference (a view of the board at its known place)");
  BoardPlacement placement;
  placement.first_corner_mm = vectorFrom(o.reference_corner_mm, "--reference-corner-mm");
  placement.u_axis = vectorFrom(o.reference_u_axis, "--reference-u").normalized();
  placement.v_axis = vectorFrom(o.reference_v_axis, "--reference-v").normalized();
  if (std::abs(placement.u_axis.dot(placement.v_axis)) > 1e-3)
    throw CommandInputError("--reference-u and --reference-v must be perpendicular");
  std::error_code ec;
  if (!std::filesystem::is_directory(o.images_dir, ec))
    throw CommandInputError("--images: not a folder: " + o.images_dir);
  const std::vector<std::filesystem::path> files = imageFilesIn(o.images_dir);
  if (files.empty()) throw CommandInputError("--images: no image files in " + o.images_dir);
  // Every header is read before any image is decoded: a file over the budget, of another size or not an
  // image is refused at once, not after minutes of board searches.
  ImageReadLimits limits;
  limits.max_pixels = pixelBudgetFromMegapixels(o.max_megapixels);
  const ImageHeaderSize first = readImageHeaderSize(files.front());
  limits.required_width_height_px = {first.width_px, first.height_px};
  for (const auto& path : files)
    if (auto problem = imageSizeProblem(readImageHeaderSize(path), limits))
      throw CommandInputError(path.string() + ": " + *problem + " (the first view, " +
                              files.front().string() + ")");
  if (auto problem = imageSizeProblem(readImageHeaderSize(o.reference_image), limits))
    throw CommandInputError(o.reference_image + ": " + *problem);
  const CameraCalibrationResult r = calibrateFromImages(
      o.camera_name, static_cast<int>(files.size()),
      [&](int i) { return readImageFile(files[static_cast<std::size_t>(i)], limits); },
      [&] { return readImageFile(o.reference_image, limits); }, placement, board);
  printFit(r);
  CameraFile file;
  file.cameras.push_back(r.camera);
  file.calibration.push_back({r.intrinsic.rms_reprojection_px, r.intrinsic.views});
  return file;
}

}  // namespace

int runCameraCalibrateCommand(const CameraCalibrateOptions& o) {
  try {
    const CheckerboardSpec board = boardFrom(o);
    if (o.board_views < 3 || o.board_views > 200) throw CommandInputError("--board-views: expected 3..200");
    if (!(o.pixel_noise_std >= 0.0 && o.pixel_noise_std <= 100.0))
      throw CommandInputError("--noise: expected 0..100 levels");
    const bool from_images = !o.images_dir.empty();
    std::vector<NamedInput> inputs = {{o.true_camera_file, "the --true-cameras file"},
                                      {o.reference_image, "the --reference image"},
                                      {o.images_dir, "the --images folder"}};
    if (from_images && std::filesystem::is_directory(o.images_dir))
      for (const auto& path : imageFilesIn(o.images_dir)) inputs.push_back({path, "an image of --images"});
    refuseOutputThatIsAnInput("--out", o.out_file, inputs);
    makeInterruptionImmediate();  // nothing is written before the end, so a signal can end it at once
    const CameraFile file = from_images ? calibrateImages(o, board) : calibrateRendered(o, board);
    const std::filesystem::path out(o.out_file);
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
    const std::string comment = from_images
                                    ? "calibrated by stylet camera-calibrate from " + o.images_dir
                                    : "calibrated by stylet camera-calibrate from rendered checkerboards";
    writeFileAtomically(out, cameraFileText(file, comment));
    std::printf("camera file: %s\n", out.string().c_str());
    return kExitOk;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: calibration failed: " << e.what() << "\n";
  } catch (const std::exception& e) {  // bad options, camera or image files, an unwritable output
    std::cerr << "error: " << e.what() << "\n";
  }
  return kExitBadInput;
}

}  // namespace stylet
