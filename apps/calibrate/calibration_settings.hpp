#pragma once
/// @file
/// The calibration section of a scenario (mode: calibration): the planar insertions `stylet calibrate` runs
/// and how it fits kappa = c tau to them.

#include <limits>
#include <vector>

namespace stylet {

struct CalibrationSettings {
  std::vector<double> levels_N{1, 2, 3, 4, 5, 6, 7};
  std::vector<double> tendon_numbers{1, 2, 3};  ///< as given: 1-3
  double insertion_mm = 150, speed_mm_per_s = 20, spacing_mm = 5, skip_depth_mm = 0;
  double fit_max_tension_N = std::numeric_limits<double>::infinity(), linearity_tolerance = 0.05;

  /// Its `calibration` keys (apps/scenario/settings_keys.hpp); defaults are the initialisers above.
  template <typename Keys>
  static void declareKeys(Keys& k) {
    using S = CalibrationSettings;
    k.numberList("tension_levels_N", &S::levels_N, "N",
                 "Tensions of the planar calibration insertions, each on one tendon, others slack.")
        .above(0);
    k.numberList(
         "tendons", &S::tendon_numbers, "",
         "Tendons to calibrate, numbered 1-3 as in the outputs (tendon j bends toward 2 pi (j - 1) / 3 - "
         "theta_e in the curvature plane).")
        .within(1, 3);
    k.number("insertion_mm", &S::insertion_mm, "mm", "Stage travel of each insertion.").above(0);
    k.number("insertion_speed_mm_per_s", &S::speed_mm_per_s, "mm/s", "Insertion speed.").above(0);
    k.number("sample_spacing_mm", &S::spacing_mm, "mm",
             "Tip positions are sampled every this much stage travel (as a camera would).")
        .above(0);
    k.number("skip_depth_mm", &S::skip_depth_mm, "mm",
             "Stage travel left out of the circle fit at the start of each path.")
        .atLeast(0);
    k.number("fit_max_tension_N", &S::fit_max_tension_N, "N",
             "Only levels up to this enter the fit of c (the linear range).")
        .above(0);
    k.number(
         "linearity_tolerance", &S::linearity_tolerance, "",
         "A level whose curvature deviates from c tau by more than this fraction is reported as outside the "
         "linear range.")
        .above(0);
  }
};

}  // namespace stylet
