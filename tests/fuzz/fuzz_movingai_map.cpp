// MovingAI .map files.
#include "cganrrt/core/map_io.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cganrrt::fuzz::expect_clean(
      [&] { cganrrt::core::parse_movingai_map(cganrrt::fuzz::as_text(data, size), "fuzz.map"); });
  return 0;
}
