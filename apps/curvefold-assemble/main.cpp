// curvefold-assemble TILE.exr... -o FRAME.exr: puts tiles of one frame
// (curvefold-render --crop, rendered apart, e.g. on a farm) back into one EXR
// whose pixels equal an unsplit render's. Exit 0 done, 2 bad input (nothing written).

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "io/exr_image.h"
#include "io/exr_tiles.h"
#include "util/error.h"

int main(int argc, char** argv) {
  CLI::App app{"Assemble EXR tiles of one frame (curvefold-render --crop) into one EXR."};
  std::vector<std::string> tiles;
  std::string output;
  app.add_option("TILES", tiles, "the tiles' EXR files, in any order")->required();
  app.add_option("-o,--output", output, "the assembled EXR")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : cf::kExitBadInput;
  }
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
    if (e.file().empty())
      std::fprintf(stderr, "curvefold-assemble: %s: %s\n", current.c_str(), e.what());
    else
      std::fprintf(stderr, "curvefold-assemble: %s\n", e.what());
    return cf::kExitBadInput;
  }
  return 0;
}
