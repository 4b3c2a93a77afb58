// Dataset manifest lines (manifest.jsonl), as the training and evaluation readers parse them.
#include <sstream>

#include "cganrrt/datagen/dataset_reader.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(cganrrt::fuzz::as_text(data, size));
  std::string line;
  while (std::getline(in, line)) {
    cganrrt::fuzz::expect_clean(
        [&] { cganrrt::datagen::parse_manifest_entry(line, "dataset", "fuzz"); });
  }
  return 0;
}
