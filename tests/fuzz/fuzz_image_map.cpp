// Image maps: decoding (PNG header size check, OpenCV) and the dark-pixel obstacle rule.
#include "cganrrt/core/image.hpp"
#include "cganrrt/core/map_io.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cganrrt::fuzz::expect_clean([&] {
    const auto image = cganrrt::core::decode_rgb_image(cganrrt::fuzz::as_text(data, size), "fuzz");
    cganrrt::core::occupancy_from_image(image);
  });
  return 0;
}
