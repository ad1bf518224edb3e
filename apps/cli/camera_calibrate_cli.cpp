#include "apps/cli/commands.hpp"
#include "apps/media/media_module.hpp"

namespace stylet {

void addCameraCalibrateCommand(CommandLine& cli) {
  auto o = std::make_shared<CameraCalibrateOptions>();
  Subcommand c = cli.add("camera-calibrate",
                         "Calibrate the bench cameras from checkerboard views (rendered, or image files)");
  c.option("--out", o->out_file, "Camera file to write").showDefault();
  c.option("--true-cameras", o->true_camera_file,
           "Camera file of the cameras to render (default: the bench's top and side cameras)")
      .existingFile();
  c.option("--cameras", o->cameras, "How many of them to calibrate").showDefault();
  c.option("--board-views", o->board_views, "Board views per camera").showDefault();
  c.option("--board", o->board, "Inner corners, COLUMNSxROWS (sum odd)").showDefault();
  c.option("--square-mm", o->square_mm, "Board square size (mm)").showDefault();
  c.option("--noise", o->pixel_noise_std, "Pixel noise of the renders (8-bit levels)").showDefault();
  c.option("--seed", o->seed, "Seed of the board poses and the noise").showDefault();
  c.option("--images", o->images_dir, "A real camera: folder of checkerboard images instead of renders");
  c.option("--reference", o->reference_image,
           "With --images: an image of the board at its known place in the world");
  c.option("--reference-corner-mm", o->reference_corner_mm,
           "With --images: world position of the board's first inner corner, x,y,z");
  c.option("--reference-u", o->reference_u_axis,
           "With --images: world direction of the board's columns, x,y,z");
  c.option("--reference-v", o->reference_v_axis, "With --images: world direction of the board's rows, x,y,z");
  c.option("--name", o->camera_name, "With --images: the camera's name").showDefault();
  c.option("--max-megapixels", o->max_megapixels,
           "With --images: refuse image files with more pixels (read from their headers)")
      .showDefault();
  c.runs([o] {
    return runMediaCommand([&](const MediaModule& m) { return m.run_camera_calibrate_command(*o); });
  });
}

}  // namespace stylet
