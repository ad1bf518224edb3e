#include "apps/camera/camera_calibrate_command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/cli/common_options.hpp"

namespace stylet {

void addCameraCalibrateCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CameraCalibrateOptions>();
  CLI::App* c = app.add_subcommand(
      "camera-calibrate", "Calibrate the bench cameras from checkerboard views (rendered, or image files)");
  c->add_option("--out", o->out_file, "Camera file to write")->capture_default_str();
  c->add_option("--true-cameras", o->true_camera_file,
                "Camera file of the cameras to render (default: the bench's top and side cameras)")
      ->check(CLI::ExistingFile);
  c->add_option("--cameras", o->cameras, "How many of them to calibrate")->capture_default_str();
  c->add_option("--board-views", o->board_views, "Board views per camera")->capture_default_str();
  c->add_option("--board", o->board, "Inner corners, COLUMNSxROWS (sum odd)")->capture_default_str();
  c->add_option("--square-mm", o->square_mm, "Board square size (mm)")->capture_default_str();
  c->add_option("--noise", o->pixel_noise_std, "Pixel noise of the renders (8-bit levels)")
      ->capture_default_str();
  c->add_option("--seed", o->seed, "Seed of the board poses and the noise")->capture_default_str();
  c->add_option("--images", o->images_dir, "A real camera: folder of checkerboard images instead of renders");
  c->add_option("--reference", o->reference_image,
                "With --images: an image of the board at its known place in the world");
  c->add_option("--reference-corner-mm", o->reference_corner_mm,
                "With --images: world position of the board's first inner corner, x,y,z");
  c->add_option("--reference-u", o->reference_u_axis,
                "With --images: world direction of the board's columns, x,y,z");
  c->add_option("--reference-v", o->reference_v_axis,
                "With --images: world direction of the board's rows, x,y,z");
  c->add_option("--name", o->camera_name, "With --images: the camera's name")->capture_default_str();
  c->callback([o, &exit_code] { exit_code = runCameraCalibrateCommand(*o); });
}

}  // namespace stylet
