#pragma once
/// The Aggregator's output: which primitives to compose this cycle, and which observed agent
/// each safety primitive stands for.
///
/// Agent blocks are named by kind and *slot* ("pv/0", "pv/1", "ped/0"), not by track id: the
/// Aggregator fills slots nearest first, so a set of the same shape ({DBM, LC, CS, PV×3}) is the
/// same problem whatever the track ids, and the Composer can reuse it without allocating. The
/// slot → track mapping travels beside the set.

#include <string>
#include <vector>

namespace mpcb::builder {

/// One primitive to take from the Pool: its type name ("KBM", "PV", …), the slot of the agent it
/// brings (safety primitives) and the block of another agent it reads (ACC's lead, LC's target).
struct PrimitiveRequest {
  std::string type;
  int slot = -1;            ///< safety primitives: the slot of the agent they bring
  std::string reads_block;  ///< ACC / LC: the block of the vehicle they refer to, or empty

  /// The instance name in the composed problem: "KBM", "PV(0)", "ACC".
  std::string instance_name() const;
  bool operator==(const PrimitiveRequest&) const = default;
};

/// An agent assigned to a slot.
struct SlotAssignment {
  std::string type;    ///< safety primitive type: "PV", "CV" or "PED"
  int slot = 0;        ///< slot number within the type
  std::string block;   ///< the block it brings: "pv/0"
  int track_id = -1;   ///< id of the observed agent
  int observation_index = -1;  ///< index into Observation::agents
};

struct PrimitiveSet {
  std::vector<PrimitiveRequest> requests;  ///< in composition order: ego, lateral, longitudinal, safety
  std::vector<SlotAssignment> slots;

  /// The shape of the set, the Composer's cache key: "DBM LC>pv/1 CS PV(0) PV(1) PV(2)".
  std::string signature() const;
  /// The same into a reused buffer (no allocation once its capacity suffices).
  void signature_into(std::string& out) const;
  /// Table II's notion of a set: safety primitives counted by type, "{DBM, LC, CS, PV×3}".
  std::string summary() const;
};

}  // namespace mpcb::builder
