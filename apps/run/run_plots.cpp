#include "apps/run/run_plots.hpp"

#include "apps/run/gnuplot.hpp"
#include "common/checked_output.hpp"

namespace stylet {

std::string writeRunPlots(const std::filesystem::path& run_dir, const std::string& raw_title,
                          const RunPlotContent& content) {
  const bool has_reference = content.reference;
  const std::string title = gnuplotText(raw_title);
  const std::filesystem::path script = run_dir / "plots.gp";
  CheckedFile file(script);  // a script that cannot be written is a write failure, not a missing plot
  std::ostream& gp = file.stream();
  // Columns of log.csv: 2 time, 3-5 tip, 9-11 reference, 12 error, 16-18 virtual inputs, 19-21 tensions,
  // 22 stage travel, 29 insertion force.
  gp << "set datafile separator ','\n"
        "set terminal pngcairo size 1200,420 font 'Sans,10' noenhanced\n"
        "set grid\nset key top left\n"
        "log = 'log.csv'\n"
        "set output 'path_3d.png'\n"
        "set multiplot layout 1,3 title '"
     << title
     << " - tip path'\n"
        "set xlabel 'x [mm]'\nset ylabel 'y [mm]'\nset zlabel 'z [mm]' rotate\nset view 60,30\n"
     << "ref = " << (has_reference ? 1 : 0)
     << "\n"
        "if (ref) { splot log u 3:4:5 every ::1 w l lw 2 t 'tip', log u 9:10:11 every ::1 w l dt 2 lw 2 t "
        "'reference' } else { splot log u 3:4:5 every ::1 w l lw 2 t 'tip' }\n"
        "set xlabel 'z [mm]'\nset ylabel 'x [mm]'\n"
        "if (ref) { plot log u 5:3 every ::1 w l lw 2 t 'tip', log u 11:9 every ::1 w l dt 2 lw 2 t "
        "'reference' } else { plot log u 5:3 every ::1 w l lw 2 t 'tip' }\n"
        "set ylabel 'y [mm]'\n"
        "if (ref) { plot log u 5:4 every ::1 w l lw 2 t 'tip', log u 11:10 every ::1 w l dt 2 lw 2 t "
        "'reference' } else { plot log u 5:4 every ::1 w l lw 2 t 'tip' }\n"
        "unset multiplot\n"
        "set terminal pngcairo size 900,420 font 'Sans,10' noenhanced\n";
  if (has_reference) {
    gp << "set output 'error.png'\nset title '" << title
       << " - tracking error'\nset xlabel 't [s]'\nset ylabel '|p - p_ref| [mm]'\nset logscale y\n"
          "plot log u 2:($12>0?$12:1e-6) every ::1 w l lw 2 t 'error'\nunset logscale y\n";
  }
  gp << "set output 'virtual_inputs.png'\nset multiplot layout 1,2 title '" << title
     << " - virtual inputs'\nunset title\n"
        "set ylabel 'u_s [mm/s]'\nplot log u 2:16 every ::1 w steps lw 2 t 'u_s'\n"
        "set ylabel 'bend rate [rad/s]'\n"
        "plot log u 2:17 every ::1 w steps lw 2 t 'u_x', log u 2:18 every ::1 w steps lw 2 t 'u_y'\n"
        "unset multiplot\n"
        "set output 'tensions.png'\nset title '"
     << title
     << " - tendon tensions'\nset ylabel 'tension [N]'\n"
        "plot log u 2:19 every ::1 w steps lw 2 t 'tendon 1', log u 2:20 every ::1 w steps lw 2 t 'tendon "
        "2', "
        "log u 2:21 every ::1 w steps lw 2 t 'tendon 3'\n";
  if (content.insertion_force) {
    gp << "set output 'insertion_force.png'\nset title '" << title
       << " - insertion force'\nset xlabel 'stage travel [mm]'\nset ylabel 'force [N]'\n"
          "plot log u 22:29 every ::1 w l lw 2 t 'insertion force'\n";
  }
  if (!content.organs.empty()) {
    // clearance.csv: 1 time, then one column per organ; each organ's margin dashed in its colour.
    gp << "set output 'clearance.png'\nset title '" << title
       << " - clearance of the needle from each organ at risk'\nset xlabel 't [s]'\n"
          "set ylabel 'clearance [mm]'\nset key top right\nset datafile separator ','\nplot ";
    for (std::size_t i = 0; i < content.organs.size(); ++i) {
      const auto& [name, margin] = content.organs[i];
      gp << (i ? ", " : "") << "'clearance.csv' u 1:" << i + 2 << " every ::1 w l lw 2 lc " << i + 1 << " t '"
         << name << "', " << margin << " w l dt 2 lc " << i + 1 << " t '" << name << " margin'";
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
