#include "soarsim/sim/run_log.hpp"

#include <stdexcept>

namespace soarsim::sim {

EventTable::EventTable(std::string name, std::vector<Column> columns)
    : name_(std::move(name)), columns_(std::move(columns)) {}

void EventTable::append(std::initializer_list<double> row) {
  if (row.size() != columns_.size()) {
    throw std::invalid_argument("EventTable " + name_ + ": row of " + std::to_string(row.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns");
  }
  values_.insert(values_.end(), row.begin(), row.end());
}

std::size_t EventTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i].name == name) return i;
  }
  throw std::out_of_range("EventTable " + name_ + " has no column " + name);
}

EventTable& RunLog::table(const std::string& name) {
  for (EventTable& t : events) {
    if (t.name() == name) return t;
  }
  throw std::out_of_range("no event table " + name);
}

const EventTable& RunLog::table(const std::string& name) const {
  return const_cast<RunLog&>(*this).table(name);
}

}  // namespace soarsim::sim
