#include "loss_history.hpp"

#include <charconv>
#include <sstream>

namespace cganrrt::gan {

namespace {

std::string csv_header() {
  return "epoch,loss_d,loss_g_gan,loss_g_l1,val_iou,val_dice,lr,seconds,samples_per_s,"
         "val_connectivity,val_heading_hit\n";
}
// Shortest text that reads back as the same double, so a resumed run's history is exact.
std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
std::string csv_row(const EpochStats& e) {
  return std::to_string(e.epoch) + "," + num(e.loss_d) + "," + num(e.loss_g_gan) + "," +
         num(e.loss_g_l1) + "," + num(e.val_iou) + "," + num(e.val_dice) + "," + num(e.lr) + "," +
         num(e.seconds) + "," + num(e.samples_per_s) + "," +
         (e.val_connectivity >= 0 ? num(e.val_connectivity) : std::string()) + "," +
         (e.val_heading_hit >= 0 ? num(e.val_heading_hit) : std::string()) + "\n";
}

}  // namespace

std::string loss_history_csv(const std::vector<EpochStats>& history) {
  std::string text = csv_header();
  for (const auto& e : history) text += csv_row(e);
  return text;
}

std::vector<EpochStats> parse_loss_history(const std::string& csv) {
  std::vector<EpochStats> history;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    EpochStats e;
    char comma;
    std::istringstream row(line);
    row >> e.epoch >> comma >> e.loss_d >> comma >> e.loss_g_gan >> comma >> e.loss_g_l1 >> comma >>
        e.val_iou >> comma >> e.val_dice >> comma >> e.lr >> comma >> e.seconds >> comma >>
        e.samples_per_s;
    if (!row) continue;
    // The optional columns after samples_per_s, in order, each empty when not measured (and
    // absent in a history written before them): -1 there.
    const bool more = row.peek() == ',' && row.get();
    std::string cell;
    for (double* v : {&e.val_connectivity, &e.val_heading_hit}) {
      *v = -1.0;
      if (more && std::getline(row, cell, ',')) {
        std::from_chars(cell.data(), cell.data() + cell.size(), *v);
      }
    }
    history.push_back(e);
  }
  return history;
}

}  // namespace cganrrt::gan
