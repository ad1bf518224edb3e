#include "apps/camera/track_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "apps/camera/image_io.hpp"
#include "apps/exit_codes.hpp"
#include "apps/io/command_input_error.hpp"
#include "apps/io/interruption.hpp"
#include "apps/io/output_is_input.hpp"
#include "common/checked_output.hpp"
#include "tracking/camera_file.hpp"

namespace stylet {
namespace {

namespace fs = std::filesystem;

// Frames from an image folder, a video file or a camera device, with their times. Every frame must have the
// camera's size, checked in a file's header (or the video's) before anything is decoded.
class FrameSource {
 public:
  FrameSource(const TrackOptions& o, const ImageReadLimits& limits)
      : folder_rate_(o.folder_frames_per_second), limits_(limits) {
    std::error_code ec;
    if (fs::is_directory(o.input, ec)) {
      files_ = imageFilesIn(o.input);
      if (files_.empty())
        throw CommandInputError(o.input + ": no image files (png, jpg, bmp, tif) in the folder");
      return;
    }
    const bool number = !o.input.empty() && o.input.find_first_not_of("0123456789") == std::string::npos;
    live_ = number || o.input.rfind("/dev/", 0) == 0;
    if (!number && !fs::exists(o.input, ec))
      throw CommandInputError(o.input + ": no such file, folder or device");
    const bool opened = number ? capture_.open(std::stoi(o.input), cv::CAP_V4L2)
                               : capture_.open(o.input, live_ ? cv::CAP_V4L2 : cv::CAP_FFMPEG);
    if (!opened || !capture_.isOpened())
      throw CommandInputError(o.input + ": OpenCV cannot open it as a " +
                              (live_ ? "V4L2 device" : "video file"));
    const ImageHeaderSize size{static_cast<std::int64_t>(capture_.get(cv::CAP_PROP_FRAME_WIDTH)),
                               static_cast<std::int64_t>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT))};
    if (auto problem = imageSizeProblem(size, limits_))
      throw CommandInputError(o.input + ": its frames are " + *problem);
    if (!live_) expected_frames_ = static_cast<long>(capture_.get(cv::CAP_PROP_FRAME_COUNT));
    start_ = std::chrono::steady_clock::now();
  }

  // The next frame and its time; false at the end.
  bool next(RgbImage& frame, double& time_s) {
    if (!files_.empty() || capture_.isOpened() == false) {
      if (index_ >= files_.size()) return false;
      frame = readImageFile(files_[index_], limits_);
      time_s = static_cast<double>(index_++) / folder_rate_;
      return true;
    }
    if (!capture_.read(bgr_) || bgr_.empty()) return false;
    if (auto problem = imageSizeProblem({bgr_.cols, bgr_.rows}, limits_))
      throw CommandInputError("frame " + std::to_string(index_) + " is " + *problem);
    time_s = live_ ? std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count()
                   : capture_.get(cv::CAP_PROP_POS_MSEC) / 1000.0;
    frame.resize(bgr_.cols, bgr_.rows);
    cv::Mat rgb(bgr_.rows, bgr_.cols, CV_8UC3, frame.pixels.data());
    cv::cvtColor(bgr_, rgb, cv::COLOR_BGR2RGB);
    ++index_;
    return true;
  }

  const std::vector<fs::path>& files() const { return files_; }
  /// The frames a video file's container declares (0 for a folder, a device, or a container that does not
  /// say).
  long expectedFrames() const { return expected_frames_; }

 private:
  std::vector<fs::path> files_;
  std::size_t index_ = 0;
  double folder_rate_;
  ImageReadLimits limits_;
  cv::VideoCapture capture_;
  cv::Mat bgr_;
  bool live_ = false;
  long expected_frames_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

int runTrackCommand(const TrackOptions& o) {
  try {
    if (o.camera_file.empty())
      throw CommandInputError("--camera: a camera file is needed (stylet camera-calibrate writes one)");
    const CameraFile cameras = readCameraFile(o.camera_file);
    if (o.view < 1 || o.view > static_cast<int>(cameras.cameras.size()))
      throw CommandInputError("--view " + std::to_string(o.view) + ": " + o.camera_file + " has " +
                              std::to_string(cameras.cameras.size()) + " camera(s)");
    if (!(o.folder_frames_per_second > 0.0)) throw CommandInputError("--fps: must be above 0");
    if (!(o.sensor.needle_radius_mm > 0.0 && o.sensor.needle_radius_mm < 10.0))
      throw CommandInputError("--needle-radius: expected 0..10 mm");
    const Camera& camera = cameras.cameras[static_cast<std::size_t>(o.view - 1)];
    TrackOptions checked = o;
    MotionPlane& plane = checked.sensor.plane;
    if (!plane.normal.allFinite() || plane.normal.norm() < 1e-9 || !plane.point_mm.allFinite())
      throw CommandInputError(
          "--plane-normal/--plane-point: a finite point and a non-zero normal are needed");
    plane.normal.normalize();
    if (!o.sensor.insertion_direction.allFinite() || o.sensor.insertion_direction.norm() < 1e-9)
      throw CommandInputError("--insertion-direction: must be a non-zero vector");
    if (auto problem = trackerSettingsProblem(o.sensor.tracker))
      throw CommandInputError("tracker: " + *problem);
    const auto entry = camera.project(o.sensor.entry_point_mm);
    const auto ahead =
        camera.project(o.sensor.entry_point_mm + 10.0 * o.sensor.insertion_direction.normalized());
    if (!entry || !ahead || (*ahead - *entry).norm() < 1e-6)
      throw CommandInputError("the camera does not see the insertion direction at the entry point");
    const Eigen::Vector2d behind = *entry - 5000.0 * (*ahead - *entry).normalized();
    ImageReadLimits limits;
    limits.max_pixels = pixelBudgetFromMegapixels(o.max_megapixels);
    limits.required_width_height_px = {camera.intrinsics.width_px, camera.intrinsics.height_px};
    FrameSource source(o, limits);
    std::vector<NamedInput> inputs = {{o.camera_file, "the camera file"}, {o.input, "the input"}};
    for (const auto& file : source.files()) inputs.push_back({file, "a frame of the input folder"});
    refuseOutputThatIsAnInput("--out", o.out_file, inputs);
    TipTracker tracker(o.sensor.tracker);
    CheckedFile csv(o.out_file);
    csv << "frame,time_s,status,tip_u_px,tip_v_px,axis_u,axis_v,x_mm,y_mm,z_mm,dx,dy,dz\n";
    csv.stream().precision(10);
    RgbImage frame;
    double time_s = 0.0;
    long frames = 0, found = 0;
    while ((o.max_frames == 0 || frames < o.max_frames) && !interruptionRequested() &&
           source.next(frame, time_s)) {
      const TipObservation observation = tracker.track(frame, behind);
      csv << frames << ',' << time_s << ',' << trackStatusName(observation.status) << ',';
      if (observation.found()) {
        ++found;
        csv << observation.tip_px.x() << ',' << observation.tip_px.y() << ',' << observation.axis.x() << ','
            << observation.axis.y() << ',';
        if (const auto tip = locateTipOnPlane(camera, observation, plane, o.sensor.needle_radius_mm))
          csv << tip->position_mm.x() << ',' << tip->position_mm.y() << ',' << tip->position_mm.z() << ','
              << tip->direction.x() << ',' << tip->direction.y() << ',' << tip->direction.z();
        else
          csv << ",,,,,";
      } else {
        csv << ",,,,,,,,,";
      }
      csv << '\n';
      csv.flush();
      ++frames;
    }
    csv.close();
    if (frames == 0) throw CommandInputError(o.input + ": no frames could be read");
    std::printf("track: %ld frames, tip found in %ld; %s\n", frames, found, o.out_file.c_str());
    if (interruptionRequested()) return interruptionExitCode();
    const long expected = source.expectedFrames();
    if (expected > 0 && frames < expected && (o.max_frames == 0 || frames < o.max_frames)) {
      std::cerr << (o.allow_short_video ? "warning: " : "error: ") << o.input << ": " << frames << " of the "
                << expected << " frames its container declares could be read (damaged or truncated)"
                << (o.allow_short_video ? "" : "; --allow-short-video accepts what was read") << "\n";
      if (!o.allow_short_video) return kExitBadInput;
    }
    return kExitOk;
  } catch (const OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitRunStopped;
  } catch (const std::exception& e) {  // bad input: a camera file, an image, a frame size, an option
    std::cerr << "error: " << e.what() << "\n";
  }
  return kExitBadInput;
}

}  // namespace stylet
