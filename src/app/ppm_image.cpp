#include "app/ppm_image.hpp"

#include <fstream>
#include <stdexcept>

namespace bimanip::app {

void write_ppm(const std::filesystem::path& path, const effector::Image& img) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
  out << "P6\n" << img.width << ' ' << img.height << "\n255\n";
  out.write(reinterpret_cast<const char*>(img.rgb.data()),
            static_cast<std::streamsize>(img.rgb.size()));
}

}  // namespace bimanip::app
