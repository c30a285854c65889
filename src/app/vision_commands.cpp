// vision/ sub-commands: read-colours (measured RGB -> facelets).

#include <iostream>
#include <string>

#include "app/commands.hpp"
#include "bimanip/vision/colour_resolver.hpp"
#include "bimanip/vision/sticker_colour_file.hpp"

namespace bimanip::app {
namespace {

// Prints the facelet string, or why there is none (exit 3: ambiguous or impossible reading).
int print_reading(const vision::ColourReading& r) {
  if (r.status != vision::ReadingStatus::kOk) {
    std::cerr << "error: " << vision::to_string(r.status) << " reading: " << r.message << '\n';
    return 3;
  }
  std::cout << r.facelets << '\n';
  return 0;
}

void add_read_colours(CLI::App& app) {
  auto* sub = app.add_subcommand("read-colours",
                                 "Resolve 54 measured sticker colours (JSON) to a facelet string");
  auto file = std::make_shared<std::string>();
  sub->add_option("FILE", *file,
                  "JSON {\"1\": [R, G, B], ...}: squares 1..54, faces U, L, F, R, B, D")
      ->required();
  on_run(sub, [file] {
    return print_reading(vision::resolve_colours(vision::load_sticker_colours(*file)));
  });
}

}  // namespace

void add_vision_commands(CLI::App& app) { add_read_colours(app); }

}  // namespace bimanip::app
