// ROS map_server maps: the YAML, then the image it names. The input is YAML, a NUL byte, and the
// image bytes (a seed without a NUL byte is YAML only).
#include <cstring>

#include "cganrrt/core/image.hpp"
#include "cganrrt/core/map_io.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string all = cganrrt::fuzz::as_text(data, size);
  const std::size_t split = all.find('\0');
  cganrrt::fuzz::expect_clean([&] {
    const auto info = cganrrt::core::parse_ros_map_yaml(all.substr(0, split), "fuzz.yaml");
    if (split == std::string::npos) return;
    const auto image =
        cganrrt::core::decode_rgb_image(std::string_view(all).substr(split + 1), info.image);
    cganrrt::core::ros_occupancy(image, info);
  });
  return 0;
}
