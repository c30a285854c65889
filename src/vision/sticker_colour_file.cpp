#include "bimanip/vision/sticker_colour_file.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace bimanip::vision {
namespace {
// Position of the file's face k (U, L, F, R, B, D) in the URFDLB facelet string.
constexpr std::array<int, 6> kFileFaceToFacelet{0, 4, 2, 1, 5, 3};
}  // namespace

CubeColours parse_sticker_colours(std::string_view json_text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument(std::string("sticker colours are not valid JSON: ") + e.what());
  }
  if (!j.is_object())
    throw std::invalid_argument("sticker colours: expected a JSON object of squares");
  for (const auto& item : j.items()) {
    const std::string& key = item.key();
    const bool numeric = !key.empty() && key.find_first_not_of("0123456789") == std::string::npos &&
                         key.size() <= 2 && std::stoi(key) >= 1 && std::stoi(key) <= 54;
    if (!numeric)
      throw std::invalid_argument("sticker colours: unknown square '" + key + "' (expected 1..54)");
  }
  CubeColours colours{};
  for (int square = 1; square <= 54; ++square) {
    const std::string key = std::to_string(square);
    if (!j.contains(key))
      throw std::invalid_argument("sticker colours: square " + key + " is missing");
    const auto& v = j[key];
    if (!v.is_array() || v.size() != 3)
      throw std::invalid_argument("sticker colours: square " + key + " must be [R, G, B]");
    const int k = (square - 1) / 9, p = (square - 1) % 9;
    StickerRgb& rgb = colours[static_cast<std::size_t>(kFileFaceToFacelet[k] * 9 + p)];
    for (int c = 0; c < 3; ++c) {
      if (!v[c].is_number())
        throw std::invalid_argument("sticker colours: square " + key + " has a non-numeric value");
      const double x = v[c].get<double>();
      if (!(x >= 0.0 && x <= 255.0))
        throw std::invalid_argument("sticker colours: square " + key + " value " + v[c].dump() +
                                    " is out of range 0..255");
      rgb[c] = x;
    }
  }
  return colours;
}

CubeColours load_sticker_colours(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read sticker colour file " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return parse_sticker_colours(ss.str());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

}  // namespace bimanip::vision
