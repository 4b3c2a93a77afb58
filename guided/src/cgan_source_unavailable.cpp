// Stands in for cgan_source.cpp in a build without LibTorch (-DCGANRRT_WITH_TORCH=OFF): the
// generator cannot be loaded, and saying so is the only thing this source does.
#include "cganrrt/core/error.hpp"
#include "cganrrt/guided/cgan_source.hpp"

namespace cganrrt::guided {

struct CganSource::Impl {};

CganSource::CganSource(const CganOptions&, const planner::Vehicle&) {
  throw core::InputError(
      "this cganrrt was built without LibTorch (-DCGANRRT_WITH_TORCH=OFF); the cgan planners need "
      "it");
}
CganSource::~CganSource() = default;
int CganSource::image_size() const { return 0; }
double CganSource::disc_radius() const { return 0; }
void CganSource::seed(std::uint64_t) {}
void CganSource::set_vehicle(const planner::Vehicle&) {}
void write_calibrated(const std::string&, const std::string&, double,
                      const gan::CalibrationRecord&) {
  throw core::InputError(
      "this cganrrt was built without LibTorch (-DCGANRRT_WITH_TORCH=OFF); writing a model "
      "needs it");
}
void CganSource::prepare_thread() {}
Region CganSource::region(const core::OccupancyGrid&, const planner::Problem&) { return {}; }
std::vector<Region> CganSource::regions_at(const core::OccupancyGrid&, const planner::Problem&,
                                           const std::vector<double>&) {
  return {};
}

}  // namespace cganrrt::guided
