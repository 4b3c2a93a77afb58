#pragma once

// The loss history of a training run as losses.csv: one row per epoch, numbers written so that
// they read back exactly (a resumed run's history is the same bytes).
#include <string>
#include <vector>

#include "cganrrt/gan/trainer.hpp"

namespace cganrrt::gan {

std::string loss_history_csv(const std::vector<EpochStats>& history);
// Rows that do not parse are skipped; a row without val_connectivity reads -1 there.
std::vector<EpochStats> parse_loss_history(const std::string& csv);

}  // namespace cganrrt::gan
