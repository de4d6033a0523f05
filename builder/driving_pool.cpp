#include "builder/driving_pool.hpp"

#include <stdexcept>

#include "primitives/primitives.hpp"

namespace mpcb::builder {

namespace {
/// The slot number of an agent block "pv/3" → 3.
int slot_of(const std::string& block, const char* kind) {
  const std::string prefix = std::string(kind) + "/";
  if (block.rfind(prefix, 0) != 0) {
    throw std::invalid_argument("[mpcb::builder] block '" + block + "' is not a '" + prefix + "…' block");
  }
  return std::stoi(block.substr(prefix.size()));
}
}  // namespace

void register_driving_primitives(PrimitivePool& pool, const primitives::Config& c) {
  namespace p = primitives;
  pool.add(p::kKbm, [&c](const PrimitiveRequest&) { return p::make_kbm(c); });
  pool.add(p::kDbm, [&c](const PrimitiveRequest&) { return p::make_dbm(c); });
  pool.add(p::kLk, [&c](const PrimitiveRequest&) { return p::make_lk(c, 0.0); });
  pool.add(p::kAvoid, [&c](const PrimitiveRequest&) { return p::make_avoid(c, 0.0, 0.0); });
  pool.add(p::kLc, [&c](const PrimitiveRequest& r) {
    return p::make_lc(c, 0.0, r.reads_block.empty() ? std::nullopt : std::optional<std::string>(r.reads_block));
  });
  pool.add(p::kCs, [&c](const PrimitiveRequest&) { return p::make_cs(c, 0.0); });
  pool.add(p::kAcc, [&c](const PrimitiveRequest& r) {
    return p::make_acc(c, slot_of(r.reads_block, p::kPvBlock));
  });
  pool.add(p::kStop, [&c](const PrimitiveRequest&) { return p::make_stop(c, 0.0); });
  pool.add(p::kPed, [&c](const PrimitiveRequest& r) { return p::make_ped(c, r.slot); });
  pool.add(p::kPv, [&c](const PrimitiveRequest& r) { return p::make_pv(c, r.slot); });
  pool.add(p::kCv, [&c](const PrimitiveRequest& r) { return p::make_cv(c, r.slot); });
}

}  // namespace mpcb::builder
