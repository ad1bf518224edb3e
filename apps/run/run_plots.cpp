#include "apps/run/run_plots.hpp"

#include <cstdio>

#include "apps/run/gnuplot.hpp"
#include "apps/run/step_log.hpp"
#include "common/checked_output.hpp"
#include "common/organ_colours.hpp"

namespace stylet {
namespace {

std::string colourOf(std::size_t organ) {
  const Rgb8 c = organColour(organ);
  char hex[8];
  std::snprintf(hex, sizeof hex, "#%02x%02x%02x", c[0], c[1], c[2]);
  return hex;
}

// A gnuplot data block of polylines (comma-separated, one blank line between lines).
template <typename Line>
void dataBlock(std::ostream& gp, const std::string& name, const std::vector<Line>& lines) {
  gp << '$' << name << " << EOD\n";
  for (const Line& line : lines) {
    for (const auto& p : line) {
      for (int k = 0; k < p.size(); ++k) gp << (k ? "," : "") << p[k];
      gp << '\n';
    }
    gp << '\n';
  }
  gp << "EOD\n";
}

// The organs' names for one camera plane's panel (`zx`: the side camera's, else the top camera's).
void organPanel(std::ostream& gp, const std::vector<OrganPlotOutlines>& organs, bool zx) {
  gp << "unset label\n";
  for (std::size_t i = 0; i < organs.size(); ++i) {
    const Eigen::Vector3d& at = organs[i].label_mm;
    gp << "set label " << i + 1 << " '" << organs[i].name << "' at " << at.z() << ','
       << (zx ? at.x() : at.y()) << " center front tc rgb '" << colourOf(i) << "'\n";
  }
}

// The organs' curves of one plane's panel, each followed by a comma: drawn under the path.
std::string organCurves(const std::vector<OrganPlotOutlines>& organs, const char* plane) {
  std::string curves;
  for (std::size_t i = 0; i < organs.size(); ++i) {
    const std::string block = "$organ" + std::to_string(i + 1) + "_" + plane, colour = colourOf(i);
    curves += block + " u 1:2 w filledcurves closed fs transparent solid 0.25 noborder lc rgb '" + colour +
              "' t '" + organs[i].name + "', " + block + " u 1:2 w l lw 1 lc rgb '" + colour + "' notitle, " +
              block + "_margin u 1:2 w l dt 2 lw 1 lc rgb '" + colour + "' notitle, ";
  }
  return curves;
}

}  // namespace

std::string writeRunPlots(const std::filesystem::path& run_dir, const std::string& raw_title,
                          const RunPlotContent& content) {
  const bool has_reference = content.reference;
  const std::string title = gnuplotText(raw_title);
  const std::filesystem::path script = run_dir / "plots.gp";
  CheckedFile file(script);  // a script that cannot be written is a write failure, not a missing plot
  std::ostream& gp = file.stream();
  // log.csv's columns by name ("x_mm:y_mm" -> "3:4"): a column added or moved cannot shift a plot.
  const auto cols = [](std::initializer_list<const char*> names) {
    std::string spec;
    for (const char* name : names) spec += (spec.empty() ? "" : ":") + std::to_string(logCsvColumn(name));
    return spec;
  };
  const std::string time = cols({"time_s"}), error = std::to_string(logCsvColumn("error_mm"));
  gp << "set datafile separator ','\n"
        "set terminal pngcairo size 1200,420 font 'Sans,10' noenhanced\n"
        "set grid\nset key top left\n"
        "log = 'log.csv'\n";
  const auto& organs = content.organs;
  std::string rings;  // the organs' cross-sections in the 3-D view
  for (std::size_t i = 0; i < organs.size(); ++i) {
    const std::string n = "organ" + std::to_string(i + 1);
    dataBlock(gp, n + "_rings", organs[i].rings);
    dataBlock(gp, n + "_zx", organs[i].zx);
    dataBlock(gp, n + "_zx_margin", organs[i].zx_margin);
    dataBlock(gp, n + "_zy", organs[i].zy);
    dataBlock(gp, n + "_zy_margin", organs[i].zy_margin);
    rings += ", $" + n + "_rings u 1:2:3 w l lw 1 lc rgb '" + colourOf(i) + "' t '" + organs[i].name + "'";
  }
  // The tip (black) and the reference (blue, dashed) over the organs, in 3-D and in the cameras' planes.
  const auto path = [&](const std::string& tip, const std::string& reference) {
    std::string curves = "log u " + tip + " every ::1 w l lw 2 lc rgb 'black' t 'tip'";
    if (has_reference)
      curves += ", log u " + reference + " every ::1 w l dt 2 lw 2 lc rgb '#1f77b4' t 'reference'";
    return curves;
  };
  gp << "set output 'path_3d.png'\nset multiplot layout 1,3 title '" << title << " - tip path'\n"
     << "set xlabel 'x [mm]'\nset ylabel 'y [mm]'\nset zlabel 'z [mm]' rotate\nset view 60,30\nunset label\n";
  for (std::size_t i = 0; i < organs.size(); ++i) {
    const Eigen::Vector3d& at = organs[i].label_mm;
    gp << "set label " << i + 1 << " '" << organs[i].name << "' at " << at.x() << ',' << at.y() << ','
       << at.z() << " center front tc rgb '" << colourOf(i) << "'\n";
  }
  gp << "splot " << path(cols({"x_mm", "y_mm", "z_mm"}), cols({"ref_x_mm", "ref_y_mm", "ref_z_mm"})) << rings
     << "\n";
  organPanel(gp, organs, true);
  gp << "set title 'side camera plane'\nset xlabel 'z [mm]'\nset ylabel 'x [mm]'\nplot "
     << organCurves(organs, "zx") << path(cols({"z_mm", "x_mm"}), cols({"ref_z_mm", "ref_x_mm"})) << "\n";
  organPanel(gp, organs, false);
  gp << "set title 'top camera plane'\nset ylabel 'y [mm]'\nplot " << organCurves(organs, "zy")
     << path(cols({"z_mm", "y_mm"}), cols({"ref_z_mm", "ref_y_mm"})) << "\nunset title\nunset label\n";
  gp << "unset multiplot\n"
        "set terminal pngcairo size 900,420 font 'Sans,10' noenhanced\n";
  if (has_reference) {
    gp << "set output 'error.png'\nset title '" << title
       << " - tracking error'\nset xlabel 't [s]'\nset ylabel '|p - p_ref| [mm]'\nset logscale y\n"
       << "plot log u " << time << ":($" << error << ">0?$" << error
       << ":1e-6) every ::1 w l lw 2 t 'error'\nunset logscale y\n";
  }
  gp << "set output 'virtual_inputs.png'\nset multiplot layout 1,2 title '" << title
     << " - virtual inputs'\nunset title\n"
        "set ylabel 'u_s [mm/s]'\nplot log u "
     << cols({"time_s", "u_s_mm_per_s"})
     << " every ::1 w steps lw 2 t 'u_s'\n"
        "set ylabel 'bend rate [rad/s]'\nplot log u "
     << cols({"time_s", "u_x_rad_per_s"}) << " every ::1 w steps lw 2 t 'u_x', log u "
     << cols({"time_s", "u_y_rad_per_s"})
     << " every ::1 w steps lw 2 t 'u_y'\n"
        "unset multiplot\n"
        "set output 'tensions.png'\nset title '"
     << title << " - tendon tensions'\nset ylabel 'tension [N]'\nplot log u "
     << cols({"time_s", "tension1_N"}) << " every ::1 w steps lw 2 t 'tendon 1', log u "
     << cols({"time_s", "tension2_N"}) << " every ::1 w steps lw 2 t 'tendon 2', log u "
     << cols({"time_s", "tension3_N"}) << " every ::1 w steps lw 2 t 'tendon 3'\n";
  if (content.insertion_force) {
    gp << "set output 'insertion_force.png'\nset title '" << title
       << " - insertion force'\nset xlabel 'stage travel [mm]'\nset ylabel 'force [N]'\n"
       << "plot log u " << cols({"stage_mm", "insertion_force_N"})
       << " every ::1 w l lw 2 t 'insertion force'\n";
  }
  if (!content.organs.empty()) {
    // clearance.csv: 1 time, then one column per organ; each organ's margin dashed in its colour.
    gp << "set output 'clearance.png'\nset title '" << title
       << " - clearance of the needle from each organ at risk'\nset xlabel 't [s]'\n"
          "set ylabel 'clearance [mm]'\nset key top right\nset datafile separator ','\nplot ";
    for (std::size_t i = 0; i < content.organs.size(); ++i) {
      const OrganPlotOutlines& organ = content.organs[i];
      const std::string colour = "lc rgb '" + colourOf(i) + "'";
      gp << (i ? ", " : "") << "'clearance.csv' u 1:" << i + 2 << " every ::1 w l lw 2 " << colour << " t '"
         << organ.name << "', " << organ.margin_mm << " w l dt 2 " << colour << " t '" << organ.name
         << " margin'";
    }
    gp << "\n";
  }
  if (content.shape) {
    // centerline.csv columns: 1 step, 3 index, 4-6 x y z; twist.csv: 1 step, 2 time, 3 link, 4 twist.
    gp << "set output 'shape.png'\nset multiplot layout 1,2 title '" << title
       << " - stylet centerline (saved steps)'\nunset title\nset key off\n"
          "set xlabel 'z [mm]'\nset ylabel 'x [mm]'\nplot 'centerline.csv' u 6:4 every ::1 w p pt 7 ps 0.3 "
          "lc rgb '#4060a0'\n"
          "set ylabel 'y [mm]'\nplot 'centerline.csv' u 6:5 every ::1 w p pt 7 ps 0.3 lc rgb "
          "'#4060a0'\nunset multiplot\n"
          "set output 'twist.png'\nset key top left\nset title '"
       << title
       << " - twist of the tip link relative to the shaft'\nset xlabel 't [s]'\nset ylabel 'twist [deg]'\n"
          "stats 'twist.csv' u 3 every ::1 nooutput\nlast = STATS_max\n"
          "plot 'twist.csv' u 2:($3==last ? $4*180/pi : 1/0) every ::1 w l lw 2 t 'tip link'\n";
  }
  file.close();
  return runGnuplot(run_dir, "plots.gp");
}

}  // namespace stylet
