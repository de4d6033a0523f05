#include "builder/primitive_type.hpp"

#include <algorithm>
#include <stdexcept>

namespace mpcb::builder {

namespace {
const ocp::PrimitiveDefinition& member_definition(const ocp::Problem& p, int member) {
  const auto defs = p.primitive().members();
  if (member < 0 || static_cast<std::size_t>(member) >= defs.size()) {
    throw std::logic_error("[mpcb::builder] member " + std::to_string(member) + " is not part of " +
                           p.primitive().describe());
  }
  return *defs[static_cast<std::size_t>(member)];
}
}  // namespace

int find_parameter_index(const ocp::Problem& p, int member, const std::string& name) {
  const auto& names = member_definition(p, member).parameter_names;
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return -1;
  return p.members()[static_cast<std::size_t>(member)].parameter_offset +
         static_cast<int>(it - names.begin());
}

int parameter_index(const ocp::Problem& p, int member, const std::string& name) {
  const int index = find_parameter_index(p, member, name);
  if (index < 0) {
    throw std::logic_error("[mpcb::builder] primitive '" + member_definition(p, member).name +
                           "' has no parameter '" + name + "'");
  }
  return index;
}

int block_offset(const ocp::Problem& p, int member, const std::string& block) {
  for (const ocp::BlockLayout& b : p.blocks()) {
    if (b.name == block && b.member == member) return b.offset;
  }
  throw std::logic_error("[mpcb::builder] primitive '" + member_definition(p, member).name +
                         "' does not bring block '" + block + "'");
}

int block_offset(const ocp::Problem& p, int member) {
  int offset = -1, count = 0;
  for (const ocp::BlockLayout& b : p.blocks()) {
    if (b.member != member) continue;
    offset = b.offset;
    ++count;
  }
  if (count != 1) {
    throw std::logic_error("[mpcb::builder] primitive '" + member_definition(p, member).name + "' brings " +
                           std::to_string(count) + " blocks, not one");
  }
  return offset;
}

}  // namespace mpcb::builder
