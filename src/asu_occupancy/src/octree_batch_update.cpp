#include "asu_occupancy/octree_batch_update.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <limits>

#include "asu_occupancy/octree_keys.h"

namespace asu::occupancy {
namespace {

class BatchUpdater {
 public:
  explicit BatchUpdater(octomap::OcTree* tree)
      : tree_(tree),
        clamp_min_(tree->getClampingThresMinLog()),
        clamp_max_(tree->getClampingThresMaxLog()) {}

  // Updates the subtree of node (at the given depth) with updates [begin, end), which all lie in
  // it; then sets the node from its children or prunes it.
  void apply(octomap::OcTreeNode* node, bool just_created, int depth, const KeyUpdate* begin,
             const KeyUpdate* end) {
    if (depth == kTreeDepth) {
      assert(end - begin == 1);  // one update per key
      node->addValue(begin->log_odds_delta);
      if (node->getLogOdds() < clamp_min_) {
        node->setLogOdds(clamp_min_);
      } else if (node->getLogOdds() > clamp_max_) {
        node->setLogOdds(clamp_max_);
      }
      return;
    }
    const int shift = 3 * (kTreeDepth - 1 - depth);
    const KeyUpdate* run = begin;
    while (run != end) {
      const unsigned child = static_cast<unsigned>((run->morton >> shift) & 7);
      const KeyUpdate* run_end = run + 1;
      while (run_end != end && ((run_end->morton >> shift) & 7) == child) ++run_end;
      bool child_created = false;
      if (!tree_->nodeChildExists(node, child)) {
        if (!tree_->nodeHasChildren(node) && !just_created) {
          tree_->expandNode(node);  // a pruned node: its children inherit its value
        } else {
          tree_->createNodeChild(node, child);
          child_created = true;
        }
      }
      apply(tree_->getNodeChild(node, child), child_created, depth + 1, run, run_end);
      run = run_end;
    }
    settle(node);
  }

 private:
  // pruneNode() if the children are collapsible, else updateOccupancyChildren(), with one pass
  // over the children instead of two (isNodeCollapsible and getMaxChildLogOdds each read all 8).
  void settle(octomap::OcTreeNode* node) {
    float max_child = -std::numeric_limits<float>::max();
    bool collapsible = true;
    float first = 0.0f;
    for (unsigned i = 0; i < 8; ++i) {
      if (!tree_->nodeChildExists(node, i)) {
        collapsible = false;
        continue;
      }
      const octomap::OcTreeNode* child = tree_->getNodeChild(node, i);
      const float value = child->getLogOdds();
      if (i == 0) first = value;
      collapsible = collapsible && !tree_->nodeHasChildren(child) && value == first;
      max_child = std::max(max_child, value);
    }
    if (collapsible) {
      tree_->pruneNode(node);
    } else {
      node->setLogOdds(max_child);
    }
  }

  octomap::OcTree* tree_;
  float clamp_min_, clamp_max_;
};

}  // namespace

void SortByMorton(std::vector<KeyUpdate>* updates, std::vector<KeyUpdate>* scratch) {
  constexpr int kDigitBits = 12;
  constexpr int kBuckets = 1 << kDigitBits;
  scratch->resize(updates->size());
  std::vector<KeyUpdate>* from = updates;
  std::vector<KeyUpdate>* to = scratch;
  std::array<std::size_t, kBuckets> offsets;
  for (int shift = 0; shift < 48; shift += kDigitBits) {
    offsets.fill(0);
    for (const KeyUpdate& u : *from) ++offsets[(u.morton >> shift) & (kBuckets - 1)];
    std::size_t sum = 0;
    for (std::size_t& o : offsets) {
      const std::size_t count = o;
      o = sum;
      sum += count;
    }
    for (const KeyUpdate& u : *from) (*to)[offsets[(u.morton >> shift) & (kBuckets - 1)]++] = u;
    std::swap(from, to);
  }
  // Four passes: the sorted data is back in *updates.
}

void ApplySortedUpdates(const std::vector<KeyUpdate>& updates, octomap::OcTree* tree) {
  if (updates.empty()) return;
  const KeyUpdate* begin = updates.data();
  if (tree->getRoot() == nullptr) {
    // The root can only be created by the tree itself; updateNode does it (and updates the path).
    tree->updateNode(KeyOfMorton(begin->morton), begin->log_odds_delta, false);
    ++begin;
  }
  BatchUpdater(tree).apply(tree->getRoot(), false, 0, begin, updates.data() + updates.size());
}

}  // namespace asu::occupancy
