#pragma once

#include <cstdint>
#include <string>

namespace cganrrt::core {

// What the large structures cost, for the up-front memory check of a job (docs/reliability.md
// gives the measured figures).
namespace bytes_per {
inline constexpr std::uint64_t kMapPixel = 16;  // occupancy + clearance + decode and flood fill
inline constexpr std::uint64_t kHeatmapPixel =
    48;                                          // weights, alias table, bridge or corridor search
inline constexpr std::uint64_t kTreeNode = 100;  // 64 in use, vectors grow by doubling
// A car's headings in a region (planner::FlowHeading): its map, the distances and their search.
inline constexpr std::uint64_t kFlowHeadingPixel = 16;
}  // namespace bytes_per

// Memory the system can still give this process without swapping (MemAvailable of /proc/meminfo,
// or CGANRRT_MEMORY_LIMIT in bytes when set), or 0 when unknown. Throws InputError when
// CGANRRT_MEMORY_LIMIT is set to anything but a number of bytes.
std::uint64_t available_memory_bytes();

// Throws InputError when a job needing about `bytes` (itemised in `what`) would not fit into 80%
// of the available memory, instead of letting the system kill it later.
void check_memory(std::uint64_t bytes, const std::string& what, const std::string& fix);

std::string format_bytes(std::uint64_t bytes);

// Tells glibc's malloc to keep large buffers mapped between uses instead of returning them to the
// system on every free: LibTorch allocates and frees its tensors on every pass, and with glibc's
// default, training is ~1.5x slower and inference times scatter. Call once at the start of main.
void keep_large_buffers_mapped();

}  // namespace cganrrt::core
