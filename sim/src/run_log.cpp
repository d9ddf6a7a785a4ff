#include "soarsim/sim/run_log.hpp"

#include <optional>
#include <stdexcept>

namespace soarsim::sim {

std::size_t EventTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i].name == name) return i;
  }
  throw std::out_of_range("EventTable " + name_ + ": no column " + std::string(name));
}

EventTable RunLog::table(std::string_view name) const {
  std::optional<EventTable> found;
  events.for_each([&](const auto& records) {
    using R = typename std::decay_t<decltype(records)>::value_type;
    if (R::info.name == name) found = EventTable::of(records);
  });
  if (!found) throw std::out_of_range("RunLog: no event table " + std::string(name));
  return *found;
}

}  // namespace soarsim::sim
