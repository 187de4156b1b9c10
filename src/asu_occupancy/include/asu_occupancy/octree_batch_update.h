// Applies one frame's log-odds updates to an OcTree in a single pass over the touched paths.
// The result equals calling OcTree::updateNode(key, delta, lazy_eval = false) for every update
// (children created or pruned nodes expanded as updateNodeRecurs does, leaf values added and
// clamped as updateNodeLogOdds does, inner nodes set to their children's maximum, collapsible
// nodes pruned), but each node on the union of the paths is visited once, and no full
// updateInnerOccupancy() traversal of the tree is needed.
#pragma once

#include <cstdint>
#include <vector>

#include <octomap/OcTree.h>

namespace asu::occupancy {

struct KeyUpdate {
  std::uint64_t morton;  // MortonOfKey(key)
  float log_odds_delta;
};

// Sorts by Morton code (LSD radix sort on the 48 code bits); scratch is reused storage.
void SortByMorton(std::vector<KeyUpdate>* updates, std::vector<KeyUpdate>* scratch);

// updates: sorted by Morton code, one per key.
void ApplySortedUpdates(const std::vector<KeyUpdate>& updates, octomap::OcTree* tree);

}  // namespace asu::occupancy
