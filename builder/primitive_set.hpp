#pragma once
/// The Aggregator's output: which primitives to compose this cycle, and which observed agent
/// each safety primitive stands for.
///
/// Agent blocks are named by kind and *slot* ("pv/0", "pv/1", "ped/0"), not by track id: the
/// rules fill slots nearest first, so a set of the same shape ({DBM, LC, CS, PV×3}) is the same
/// problem whatever the track ids, and the Composer can reuse it without allocating. The agent a
/// request stands for travels in the request but is not part of the shape.

#include <string>
#include <vector>

namespace mpcb::builder {

/// One primitive to take from the Pool: its type name ("KBM", "PV", …), the slot of the agent it
/// brings (safety primitives) and the block of another agent it reads (ACC's lead, LC's target).
struct PrimitiveRequest {
  std::string type;
  int slot = -1;            ///< primitives of an agent or a zone: the slot of the block they bring
  std::string reads_block;  ///< ACC / LC: the block of the vehicle they refer to, or empty

  // Not part of the shape: which observed thing the instance stands for this cycle.
  std::string block;        ///< the block it brings for that agent ("pv/0"), or empty
  int agent = -1;           ///< index into Observation::agents, or −1
  int track_id = -1;        ///< the agent's id, or −1
  int zone = -1;            ///< index into Observation::zones, or −1

  /// The instance name in the composed problem: "KBM", "PV(0)", "ACC".
  std::string instance_name() const;
};

struct PrimitiveSet {
  /// In composition order: ego model, lateral, longitudinal, safety, user (the Aggregator
  /// orders them by their type's role; within one role, in the order the rules added them).
  std::vector<PrimitiveRequest> requests;

  /// The request standing for the observed agent with this track id, or nullptr.
  const PrimitiveRequest* find_track(int track_id) const;
  /// How many requests of this type the set holds (the next free slot of a slot type).
  int count(const std::string& type) const;

  /// The shape of the set, the Composer's cache key: "DBM LC>pv/1 CS PV(0) PV(1) PV(2)".
  std::string signature() const;
  /// The same into a reused buffer (no allocation once its capacity suffices).
  void signature_into(std::string& out) const;
  /// Table II's notion of a set: safety primitives counted by type, "{DBM, LC, CS, PV×3}".
  std::string summary() const;
};

}  // namespace mpcb::builder
