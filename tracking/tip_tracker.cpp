#include "tracking/tip_tracker.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace stylet {
namespace {

struct Component {
  int label = 0, area = 0;
  Eigen::Vector2d near_px, far_px;
  double near_distance = 1e300, far_distance = -1.0;
};

}  // namespace

const char* trackStatusName(TrackStatus status) {
  switch (status) {
    case TrackStatus::found:
      return "found";
    case TrackStatus::no_needle:
      return "lost: no needle";
    case TrackStatus::several_candidates:
      return "lost: several candidates";
    case TrackStatus::tip_outside_image:
      return "lost: tip outside the image";
    case TrackStatus::tip_outside_window:
      return "lost: tip outside the tracking window";
  }
  return "lost";
}

std::optional<std::string> trackerSettingsProblem(const TrackerSettings& s) {
  for (const double w : s.channel_weights)
    if (!std::isfinite(w) || std::abs(w) > 10.0) return "channel_weights must be finite and within +-10";
  if (!std::isfinite(s.channel_offset) || std::abs(s.channel_offset) > 2550.0)
    return "channel_offset must be finite and within +-2550";
  if (!(s.threshold > 0.0 && s.threshold < 255.0)) return "threshold must lie strictly between 0 and 255";
  if (s.opening_radius_px < 0 || s.opening_radius_px > 10) return "opening_radius_px must be 0..10";
  if (s.min_area_px < 1) return "min_area_px must be at least 1";
  if (!(s.max_gap_px >= 0.0)) return "max_gap_px must be >= 0";
  if (!(s.border_margin_px >= 0.0)) return "border_margin_px must be >= 0";
  if (!(s.axis_length_px >= 6.0 && s.axis_length_px <= 200.0)) return "axis_length_px must be 6..200";
  return std::nullopt;
}

struct TipTracker::Buffers {
  cv::Mat score, mask, cleaned, labels, stats, centroids, kernel;
  std::vector<Component> components;
  std::vector<Component*> candidates;
  std::vector<float> distal_scores;
};

TipTracker::TipTracker(const TrackerSettings& settings)
    : settings_(settings), buffers_(std::make_unique<Buffers>()) {
  if (auto problem = trackerSettingsProblem(settings)) throw std::invalid_argument("tracker: " + *problem);
  if (settings.opening_radius_px > 0) {
    const int size = 2 * settings.opening_radius_px + 1;
    buffers_->kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, {size, size});
  }
}

TipTracker::~TipTracker() = default;
TipTracker::TipTracker(TipTracker&&) noexcept = default;
TipTracker& TipTracker::operator=(TipTracker&&) noexcept = default;

TipObservation TipTracker::track(const RgbImage& frame, const Eigen::Vector2d& behind_px,
                                 const ImageRegion* requested) {
  Buffers& b = *buffers_;
  const TrackerSettings& s = settings_;
  TipObservation result;
  const ImageRegion window = requested ? requested->clampedTo(frame.width, frame.height)
                                       : ImageRegion{0, 0, frame.width, frame.height};
  if (window.empty()) return result;
  // The images below are the window's (pixel (x, y) of the frame is their (x - ox, y - oy)); every position
  // is the frame's, so that a window computes what the whole frame does, to the last digit.
  const int ox = window.x, oy = window.y, width = window.width, height = window.height;
  const cv::Mat whole(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.pixels.data()));
  const cv::Mat rgb = whole(cv::Rect(window.x, window.y, width, height));
  const cv::Matx<float, 1, 4> decomposition(float(s.channel_weights[0]), float(s.channel_weights[1]),
                                            float(s.channel_weights[2]), float(s.channel_offset));
  cv::transform(rgb, b.score, decomposition);  // saturates to 0..255
  cv::threshold(b.score, b.mask, s.threshold, 255, cv::THRESH_BINARY);
  const cv::Mat* binary = &b.mask;
  if (!b.kernel.empty()) {
    cv::morphologyEx(b.mask, b.cleaned, cv::MORPH_OPEN, b.kernel);
    binary = &b.cleaned;
  }
  const int count = cv::connectedComponentsWithStats(*binary, b.labels, b.stats, b.centroids, 8, CV_32S);
  b.components.assign(static_cast<std::size_t>(std::max(count, 1)), Component{});
  for (int label = 1; label < count; ++label) {
    b.components[label].label = label;
    b.components[label].area = b.stats.at<int>(label, cv::CC_STAT_AREA);
  }
  // Near and far ends of every component large enough to be (part of) the needle, seen from behind its base.
  for (int y = 0; y < height; ++y) {
    const int* row = b.labels.ptr<int>(y);
    for (int x = 0; x < width; ++x) {
      if (row[x] == 0) continue;
      Component& c = b.components[row[x]];
      if (c.area < s.min_area_px) continue;
      const Eigen::Vector2d p(x + ox, y + oy);
      const double distance = (p - behind_px).squaredNorm();
      if (distance < c.near_distance) c.near_distance = distance, c.near_px = p;
      if (distance > c.far_distance) c.far_distance = distance, c.far_px = p;
    }
  }
  b.candidates.clear();
  for (Component& c : b.components)
    if (c.label > 0 && c.area >= s.min_area_px) b.candidates.push_back(&c);
  if (b.candidates.empty()) return result;
  // The needle may be cut into pieces by something in front of it; pieces must follow one another along it.
  std::sort(b.candidates.begin(), b.candidates.end(),
            [](const Component* l, const Component* r) { return l->near_distance < r->near_distance; });
  for (std::size_t i = 1; i < b.candidates.size(); ++i) {
    const Component& previous = *b.candidates[i - 1];
    const Component& current = *b.candidates[i];
    const Eigen::Vector2d step = current.near_px - previous.far_px;
    const Eigen::Vector2d heading = previous.far_px - previous.near_px;
    const bool close = step.norm() <= s.max_gap_px;
    const bool ahead =
        step.norm() < 3.0 || heading.norm() < 3.0 || step.dot(heading) > 0.8 * step.norm() * heading.norm();
    if (!close || !ahead || current.far_distance <= previous.far_distance) {
      result.status = TrackStatus::several_candidates;
      return result;
    }
  }
  const Component& tip = *b.candidates.back();
  result.area_px = tip.area;
  const Eigen::Vector2d far = tip.far_px;
  const double margin = s.border_margin_px;
  // A window's edge inside the frame must leave the refinement all it reads (the distal axis_length_px and
  // the profiles beside and past the end), else the window may have cut the needle short.
  const double room = margin + s.axis_length_px + 8.0;
  const bool cut = (ox > 0 && far.x() - ox < room) || (oy > 0 && far.y() - oy < room) ||
                   (ox + width < frame.width && far.x() > ox + width - 1 - room) ||
                   (oy + height < frame.height && far.y() > oy + height - 1 - room);
  if (cut) {
    result.status = TrackStatus::tip_outside_window;
    result.tip_px = far;
    return result;
  }
  if (far.x() < margin || far.y() < margin || far.x() > frame.width - 1 - margin ||
      far.y() > frame.height - 1 - margin) {
    result.status = TrackStatus::tip_outside_image;
    result.tip_px = far;
    return result;
  }

  // The distal axis: principal direction of the tip component's pixels within axis_length_px of its far end.
  const double length = s.axis_length_px;
  const int reach = static_cast<int>(std::ceil(length)) + 8;
  const int x0 = std::max(ox, int(far.x()) - reach), x1 = std::min(ox + width - 1, int(far.x()) + reach);
  const int y0 = std::max(oy, int(far.y()) - reach), y1 = std::min(oy + height - 1, int(far.y()) + reach);
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  int n = 0;
  b.distal_scores.clear();
  for (int y = y0; y <= y1; ++y) {
    const int* labels = b.labels.ptr<int>(y - oy);
    const std::uint8_t* score = b.score.ptr<std::uint8_t>(y - oy);
    for (int x = x0; x <= x1; ++x) {
      if (labels[x - ox] != tip.label || (Eigen::Vector2d(x, y) - far).norm() > length) continue;
      mean += Eigen::Vector2d(x, y);
      ++n;
      b.distal_scores.push_back(score[x - ox]);
    }
  }
  mean /= n;
  for (int y = y0; y <= y1; ++y) {
    const int* labels = b.labels.ptr<int>(y - oy);
    for (int x = x0; x <= x1; ++x) {
      if (labels[x - ox] != tip.label || (Eigen::Vector2d(x, y) - far).norm() > length) continue;
      const Eigen::Vector2d d = Eigen::Vector2d(x, y) - mean;
      scatter += d * d.transpose();
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
  Eigen::Vector2d axis = eigen.eigenvectors().col(1);
  if (axis.dot(far - mean) < 0.0) axis = -axis;
  const Eigen::Vector2d normal(-axis.y(), axis.x());

  // Sub-pixel refinement on the score image, sampled bilinearly: first the axis is centred on the needle's
  // lateral profiles behind the tip, then the tip is where the profile along the axis falls from the needle's
  // level to the background's (the integral of the normalised step: exact for a symmetric blur of the edge).
  const auto sample = [&](const Eigen::Vector2d& p) -> std::optional<double> {
    const int ix = static_cast<int>(std::floor(p.x())), iy = static_cast<int>(std::floor(p.y()));
    if (ix < ox || iy < oy || ix + 1 >= ox + width || iy + 1 >= oy + height) return std::nullopt;
    const double fx = p.x() - ix, fy = p.y() - iy;
    const std::uint8_t* r0 = b.score.ptr<std::uint8_t>(iy - oy) + (ix - ox);
    const std::uint8_t* r1 = b.score.ptr<std::uint8_t>(iy + 1 - oy) + (ix - ox);
    return (r0[0] * (1 - fx) + r0[1] * fx) * (1 - fy) + (r1[0] * (1 - fx) + r1[1] * fx) * fy;
  };
  const double t_far = (far - mean).dot(axis);
  const double half_width = 0.5 * std::clamp(double(n) / std::max(1.0, length), 1.0, 30.0);
  const double reach_across = half_width + 3.0;
  double offset_sum = 0.0;
  int profiles = 0;
  for (double t = t_far - length; t <= t_far - 4.0; t += 1.0) {
    double edge_sum = 0.0;
    int edge_count = 0;
    for (const double l : {-reach_across, -reach_across + 0.5, reach_across - 0.5, reach_across}) {
      if (auto value = sample(mean + t * axis + l * normal)) edge_sum += *value, ++edge_count;
    }
    if (edge_count < 4) continue;
    const double background = edge_sum / edge_count;
    double weight_sum = 0.0, moment = 0.0;
    for (double l = -reach_across; l <= reach_across + 1e-9; l += 0.5) {
      const auto value = sample(mean + t * axis + l * normal);
      if (!value) continue;
      const double weight = std::max(0.0, *value - background);
      weight_sum += weight;
      moment += weight * l;
    }
    if (weight_sum <= 0.0) continue;
    offset_sum += moment / weight_sum;
    ++profiles;
  }
  if (profiles == 0) {
    result.status = TrackStatus::tip_outside_image;
    result.tip_px = far;
    return result;
  }
  const Eigen::Vector2d centre = mean + (offset_sum / profiles) * normal;
  constexpr double kStep = 0.25;
  // Contrast along the axis: the needle's score over the background beside it at the same station, so that
  // edges in the background crossing the needle (a phantom's face, a template plate) cancel.
  const auto contrastAt = [&](double t) -> std::optional<double> {
    double sum = 0.0;
    for (const double l : {-0.5, 0.0, 0.5}) {
      const auto value = sample(centre + t * axis + l * normal);
      if (!value) return std::nullopt;
      sum += *value;
    }
    const auto left = sample(centre + t * axis - reach_across * normal);
    const auto right = sample(centre + t * axis + reach_across * normal);
    if (!left || !right) return std::nullopt;
    return sum / 3.0 - 0.5 * (*left + *right);
  };
  // The end is where the contrast falls to half of its level just behind the end (the needle may look
  // different further back, under a template plate or outside the phantom, so only the last pixels count).
  b.distal_scores.clear();
  for (double t = t_far - 4.0; t <= t_far - 2.0 + 1e-9; t += kStep)
    if (auto value = contrastAt(t)) b.distal_scores.push_back(static_cast<float>(*value));
  if (b.distal_scores.empty() || !contrastAt(t_far + 4.0)) {
    result.status = TrackStatus::tip_outside_image;
    result.tip_px = far;
    return result;
  }
  const auto middle = b.distal_scores.begin() + static_cast<long>(b.distal_scores.size() / 2);
  std::nth_element(b.distal_scores.begin(), middle, b.distal_scores.end());
  const double half_level = 0.5 * *middle;
  if (half_level < 5.0) {
    result.status = TrackStatus::no_needle;  // no contrast left to find the end with
    return result;
  }
  std::optional<double> t_end;
  double previous_t = t_far - 2.0, previous = half_level * 2.0;
  for (double t = t_far - 2.0 + 0.5 * kStep; t <= t_far + 4.0 && !t_end; t += 0.5 * kStep) {
    const double value = contrastAt(t).value_or(0.0);
    if (value < half_level)
      t_end = previous_t + (previous - half_level) / (previous - value) * (t - previous_t);
    previous_t = t;
    previous = value;
  }
  if (!t_end) {
    result.status = TrackStatus::no_needle;  // no end: not a needle's tip
    return result;
  }
  result.status = TrackStatus::found;
  result.tip_px = centre + *t_end * axis;
  result.axis = axis;
  result.width_px = 2.0 * half_width;
  return result;
}

}  // namespace stylet
