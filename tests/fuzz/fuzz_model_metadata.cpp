// The metadata check of gen.pt (its cganrrt.json), which decides whether a file is a generator.
#include "cganrrt/gan/gan_config.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cganrrt::fuzz::expect_clean([&] {
    cganrrt::gan::parse_generator_metadata(cganrrt::fuzz::as_text(data, size), "gen.pt");
  });
  return 0;
}
