// curvefold-assemble TILE.exr... -o FRAME.exr: puts tiles of one frame
// (curvefold-render --crop, rendered apart, e.g. on a farm) back into one EXR
// whose pixels equal an unsplit render's. Exit 0 done, 2 bad input (nothing written).

#include <string>
#include <vector>

#include "common/app_main.h"
#include "common/option_checks.h"
#include "io/exr_image.h"
#include "io/exr_tiles.h"
#include "util/error.h"

int main(int argc, char** argv) {
  CLI::App app{"Assemble EXR tiles of one frame (curvefold-render --crop) into one EXR."};
  std::vector<std::string> tiles;
  std::string output;
  app.add_option("TILES", tiles, "the tiles' EXR files, in any order")
      ->required()
      ->check(cf::app::existing_file());
  app.add_option("-o,--output", output, "the assembled EXR")->required()->check(cf::app::writable_file());
  return cf::app::run_app("curvefold-assemble", app, argc, argv, [&] {
    std::string current;
    try {
      std::vector<cf::io::ExrImage> images;
      for (const std::string& t : tiles) {
        current = t;
        images.push_back(cf::io::read_exr(t));
      }
      current = output;
      cf::io::write_exr(output, cf::io::assemble_tiles(images));
    } catch (const cf::Error& e) {
      // Errors about the set of tiles carry no file; name the output then.
      if (e.file().empty()) throw cf::Error(current, e.what());
      throw;
    }
    return 0;
  });
}
