#include "render/video_overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace stylet {
namespace {

const cv::Scalar kWhite(255, 255, 255), kBlack(20, 20, 20), kGreen(40, 200, 60), kRed(230, 40, 40),
    kGrey(150, 150, 150);
const cv::Scalar kTendon[3] = {{220, 50, 40}, {40, 160, 60}, {50, 90, 220}};  // as the rendered tendons

void text(cv::Mat& image, const std::string& line, int x, int y, double scale = 0.5) {
  cv::putText(image, line, {x + 1, y + 1}, cv::FONT_HERSHEY_SIMPLEX, scale, kBlack, 2, cv::LINE_AA);
  cv::putText(image, line, {x, y}, cv::FONT_HERSHEY_SIMPLEX, scale, kWhite, 1, cv::LINE_AA);
}

// One small plot: `series` over the run's time, scaled to its maximum, with a cursor at `index`.
void plot(cv::Mat& strip, const cv::Rect& box, const std::vector<LoggedStep>& log, std::size_t index,
          const char* title, int curves, double (*value)(const LoggedStep&, int), const cv::Scalar* colours) {
  cv::rectangle(strip, box, kGrey, 1);
  double top = 1e-9;
  for (const auto& s : log)
    for (int c = 0; c < curves; ++c) top = std::max(top, value(s, c));
  const double t0 = log.front().time_s, t1 = std::max(log.back().time_s, t0 + 1e-9);
  const auto at = [&](std::size_t i, int c) {
    const double x = box.x + (log[i].time_s - t0) / (t1 - t0) * (box.width - 1);
    const double y = box.y + box.height - 1 - value(log[i], c) / top * (box.height - 16);
    return cv::Point(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)));
  };
  for (int c = 0; c < curves; ++c)
    for (std::size_t i = 1; i < log.size(); ++i)
      cv::line(strip, at(i - 1, c), at(i, c), colours[c], 1, cv::LINE_AA);
  const int cursor = at(index, 0).x;
  cv::line(strip, {cursor, box.y}, {cursor, box.y + box.height - 1}, kWhite, 1);
  char label[96];
  std::snprintf(label, sizeof label, "%s (max %.3g)", title, top);
  cv::putText(strip, label, {box.x + 4, box.y + 12}, cv::FONT_HERSHEY_SIMPLEX, 0.38, kWhite, 1, cv::LINE_AA);
}

void marker(cv::Mat& image, const Camera& camera, const Eigen::Vector3d& point, bool cross,
            const cv::Scalar& colour) {
  const auto pixel = camera.project(point);
  if (!pixel || !camera.insideImage(*pixel)) return;
  const cv::Point p(static_cast<int>(std::lround(pixel->x())), static_cast<int>(std::lround(pixel->y())));
  if (cross) {
    cv::line(image, p - cv::Point(6, 6), p + cv::Point(6, 6), colour, 1, cv::LINE_AA);
    cv::line(image, p - cv::Point(6, -6), p + cv::Point(6, -6), colour, 1, cv::LINE_AA);
  } else {
    cv::circle(image, p, 7, colour, 1, cv::LINE_AA);
  }
}

void label(cv::Mat& image, const Camera& camera, const VideoLabel& l) {
  const auto pixel = camera.project(l.at_mm);
  if (!pixel || !camera.insideImage(*pixel)) return;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(l.text, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &baseline);
  const cv::Point at(static_cast<int>(std::lround(pixel->x())) - size.width / 2,
                     static_cast<int>(std::lround(pixel->y())) + size.height / 2);
  cv::putText(image, l.text, at + cv::Point(1, 1), cv::FONT_HERSHEY_SIMPLEX, 0.5, kBlack, 2, cv::LINE_AA);
  cv::putText(image, l.text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(l.rgb[0], l.rgb[1], l.rgb[2]), 1,
              cv::LINE_AA);
}

}  // namespace

void composeVideoFrame(const RgbImage& render, const Camera& camera, const std::vector<LoggedStep>& log,
                       std::size_t index, const std::vector<VideoLabel>& labels, RgbImage& frame) {
  const int width = render.width, height = render.height;
  if (frame.width != width || frame.height != height + kPlotStripHeightPx)
    frame.resize(width, height + kPlotStripHeightPx);
  std::copy(render.pixels.begin(), render.pixels.end(), frame.pixels.begin());
  cv::Mat image(frame.height, frame.width, CV_8UC3, frame.pixels.data());
  cv::Mat view = image(cv::Rect(0, 0, width, height));
  cv::Mat strip = image(cv::Rect(0, height, width, kPlotStripHeightPx));
  strip.setTo(cv::Scalar(35, 35, 40));
  const LoggedStep& s = log[index];
  for (const VideoLabel& l : labels) label(view, camera, l);
  marker(view, camera, s.tip_mm, false, kGreen);
  marker(view, camera, s.measured_mm, true, kRed);
  char line[160];
  std::snprintf(line, sizeof line, "t = %6.2f s   depth = %6.1f mm   error = %6.3f mm", s.time_s,
                s.tip_mm.z(), s.error_mm);
  text(view, line, 10, 20);
  std::snprintf(line, sizeof line, "tensions %.2f / %.2f / %.2f N   stage %.1f mm", s.tensions_N.x(),
                s.tensions_N.y(), s.tensions_N.z(), s.stage_mm);
  text(view, line, 10, 40);
  std::snprintf(line, sizeof line, "o true tip   x seen by the controller%s%s",
                s.sensor_status.empty() ? "" : "   sensor: ", s.sensor_status.c_str());
  text(view, line, 10, height - 10, 0.42);
  const int half = width / 2;
  const cv::Scalar error_colour[1] = {cv::Scalar(240, 200, 60)};
  plot(
      strip, {4, 4, half - 8, kPlotStripHeightPx - 8}, log, index, "error mm", 1,
      [](const LoggedStep& step, int) { return step.error_mm; }, error_colour);
  plot(
      strip, {half + 4, 4, width - half - 8, kPlotStripHeightPx - 8}, log, index, "tensions N", 3,
      [](const LoggedStep& step, int c) { return step.tensions_N[c]; }, kTendon);
}

}  // namespace stylet
