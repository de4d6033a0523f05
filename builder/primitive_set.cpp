#include "builder/primitive_set.hpp"

#include <charconv>
#include <map>

namespace mpcb::builder {

std::string PrimitiveRequest::instance_name() const {
  if (slot >= 0) return type + "(" + std::to_string(slot) + ")";
  return type;
}

const PrimitiveRequest* PrimitiveSet::find_track(int track_id) const {
  for (const PrimitiveRequest& r : requests) {
    if (r.track_id == track_id && track_id >= 0) return &r;
  }
  return nullptr;
}

int PrimitiveSet::count(const std::string& type) const {
  int n = 0;
  for (const PrimitiveRequest& r : requests) n += r.type == type ? 1 : 0;
  return n;
}

void PrimitiveSet::signature_into(std::string& out) const {
  out.clear();
  for (const PrimitiveRequest& r : requests) {
    if (!out.empty()) out += ' ';
    out += r.type;
    if (r.slot >= 0) {
      char digits[16];
      const auto end = std::to_chars(digits, digits + sizeof digits, r.slot).ptr;
      out += '(';
      out.append(digits, end);
      out += ')';
    } else if (!r.reads_block.empty()) {
      out += '>';  // ACC>pv/0: the block it reads is part of the shape
      out += r.reads_block;
    }
  }
}

std::string PrimitiveSet::signature() const {
  std::string s;
  signature_into(s);
  return s;
}

std::string PrimitiveSet::summary() const {
  std::string s;
  std::map<std::string, int> safety;  // counted by type, listed after the task primitives
  std::vector<std::string> order;
  for (const PrimitiveRequest& r : requests) {
    if (r.slot >= 0) {
      if (safety[r.type]++ == 0) order.push_back(r.type);
      continue;
    }
    s += (s.empty() ? "" : ", ") + r.type;
  }
  for (const std::string& type : order) {
    s += (s.empty() ? "" : ", ") + type;
    if (safety[type] > 1) s += "×" + std::to_string(safety[type]);
  }
  return "{" + s + "}";
}

}  // namespace mpcb::builder
