#include "asu_eval/bench_windows.h"

#include <algorithm>
#include <cassert>
#include <climits>
#include <cmath>
#include <limits>
#include <random>
#include <set>

namespace asu::semantic {

Status WindowConfig::validate() const {
  if (length_blocks < 2) return Status::Error("length_blocks: must be >= 2");
  if (width_blocks < 1) return Status::Error("width_blocks: must be >= 1");
  if (min_blocks < 1) return Status::Error("min_blocks: must be >= 1");
  if (pairs_per_volume < 0) return Status::Error("pairs_per_volume: must be >= 0");
  if (max_attempts < 0) return Status::Error("max_attempts: must be >= 0");
  return Status::Ok();
}

int ShiftForOverlap(int length_blocks, double overlap) {
  assert(overlap >= 0.0 && overlap < 1.0);
  return std::max(1, static_cast<int>(std::lround((1.0 - overlap) * length_blocks)));
}

namespace {

// Blocks of `sorted` inside the box [lo, hi] (inclusive), in order.
std::vector<BlockIndex> BlocksInBox(const std::vector<BlockIndex>& sorted, const BlockIndex& lo,
                                    const BlockIndex& hi) {
  std::vector<BlockIndex> out;
  // Sorted by x first: only the run with x in [lo.x, hi.x] needs looking at.
  const auto first = std::lower_bound(
      sorted.begin(), sorted.end(), BlockIndex(lo.x(), INT_MIN, INT_MIN), fusion::BlockIndexLess());
  for (auto it = first; it != sorted.end() && it->x() <= hi.x(); ++it) {
    if ((it->array() >= lo.array()).all() && (it->array() <= hi.array()).all()) out.push_back(*it);
  }
  return out;
}

// Uniform in [lo, max(lo, hi)] from the raw generator (std::mt19937's output is specified, the
// std:: distributions are not).
int Draw(std::mt19937* rng, int lo, int hi) {
  if (hi <= lo) return lo;
  return lo + static_cast<int>((*rng)() % static_cast<std::uint32_t>(hi - lo + 1));
}

}  // namespace

std::vector<WindowPair> ChooseWindowPairs(const fusion::TsdfVolume& volume, double overlap,
                                          const WindowConfig& config, std::uint32_t seed) {
  assert(config.validate().ok());
  std::vector<WindowPair> pairs;
  const std::vector<BlockIndex> blocks = volume.blockIndices();
  if (blocks.empty()) return pairs;
  BlockIndex lo = blocks.front(), hi = blocks.front();
  for (const BlockIndex& b : blocks) {
    lo = lo.cwiseMin(b);
    hi = hi.cwiseMax(b);
  }
  const int shift = ShiftForOverlap(config.length_blocks, overlap);
  const int span_x = config.length_blocks + shift;  // A and B together
  std::mt19937 rng(seed);
  std::set<std::pair<int, int>> tried;
  for (int attempt = 0;
       attempt < config.max_attempts && static_cast<int>(pairs.size()) < config.pairs_per_volume;
       ++attempt) {
    const int x0 = Draw(&rng, lo.x(), hi.x() - span_x + 1);
    const int y0 = Draw(&rng, lo.y(), hi.y() - config.width_blocks + 1);
    if (!tried.insert({x0, y0}).second) continue;
    WindowPair p;
    p.overlap = overlap;
    p.shift_blocks = shift;
    p.a_min = BlockIndex(x0, y0, lo.z());
    p.a_max = BlockIndex(x0 + config.length_blocks - 1, y0 + config.width_blocks - 1, hi.z());
    const BlockIndex d(shift, 0, 0);
    p.a = BlocksInBox(blocks, p.a_min, p.a_max);
    if (static_cast<int>(p.a.size()) < config.min_blocks) continue;
    p.b = BlocksInBox(blocks, p.a_min + d, p.a_max + d);
    if (static_cast<int>(p.b.size()) < config.min_blocks) continue;
    pairs.push_back(std::move(p));
  }
  return pairs;
}

std::vector<BlockIndex> UnionOfBlocks(const std::vector<BlockIndex>& a,
                                      const std::vector<BlockIndex>& b) {
  std::vector<BlockIndex> out;
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out),
                 fusion::BlockIndexLess());
  return out;
}

std::vector<BlockIndex> BlocksNotIn(const std::vector<BlockIndex>& b,
                                    const std::vector<BlockIndex>& a) {
  std::vector<BlockIndex> out;
  std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(out),
                      fusion::BlockIndexLess());
  return out;
}

void CopyBlocks(const fusion::TsdfVolume& src, const std::vector<BlockIndex>& blocks,
                fusion::TsdfVolume* dst) {
  for (const BlockIndex& index : blocks) {
    const fusion::TsdfBlock* from = src.findBlock(index);
    if (!from) continue;
    fusion::TsdfBlock* to = dst->allocateBlock(index);
    assert(to);
    *to = *from;
  }
}

double MaxProbDiff(const SemanticMap& a, const SemanticMap& b, bool* same_layout,
                   std::size_t* compared) {
  double diff = 0.0;
  std::size_t n = 0;
  *same_layout = a.blocks().size() == b.blocks().size();
  for (const auto& kv : a.blocks()) {
    const SemanticBlock* other = b.findBlock(kv.first);
    if (!other || other->voxels != kv.second.voxels) {
      *same_layout = false;
      continue;
    }
    for (std::size_t i = 0; i < kv.second.prob.size(); ++i) {
      diff = std::max(diff, static_cast<double>(std::abs(kv.second.prob[i] - other->prob[i])));
    }
    n += kv.second.prob.size();
  }
  if (compared) *compared = n;
  return *same_layout ? diff : std::numeric_limits<double>::infinity();
}

Status CompareIncrementalToFull(const std::shared_ptr<SemanticModel>& model,
                                const fusion::TsdfVolume& volume, const WindowPair& pair,
                                WindowComparison* out) {
  *out = WindowComparison();
  const std::vector<BlockIndex> both = UnionOfBlocks(pair.a, pair.b);
  const std::vector<BlockIndex> added = BlocksNotIn(pair.b, pair.a);
  out->blocks_a = pair.a.size();
  out->blocks_b = pair.b.size();
  out->blocks_union = both.size();
  out->blocks_new = added.size();
  fusion::TsdfVolume volume_a(volume.config()), volume_b(volume.config()),
      volume_ab(volume.config());
  CopyBlocks(volume, pair.a, &volume_a);
  CopyBlocks(volume, pair.b, &volume_b);
  CopyBlocks(volume, both, &volume_ab);
  SemanticUpdateStats st;

  SemanticMap record(model, SemanticMapConfig());  // the stored record: A, fully computed
  record.markAll(volume_a);
  if (Status s = record.update(volume_a, &st); !s.ok()) return s;
  out->record_ms = st.total_ms;

  record.markChanged(added);  // the new input arrives: only its blocks are new data
  if (Status s = record.update(volume_ab, &st); !s.ok()) return s;
  out->incremental_ms = st.total_ms;
  out->recomputed_incremental = st.blocks_recomputed;

  SemanticMap full(model, SemanticMapConfig());  // a non-incremental network on the new input
  full.markAll(volume_b);
  if (Status s = full.update(volume_b, &st); !s.ok()) return s;
  out->full_ms = st.total_ms;
  out->recomputed_full = st.blocks_recomputed;

  SemanticMap check(model, SemanticMapConfig());  // ground truth for the incremental result
  check.markAll(volume_ab);
  if (Status s = check.update(volume_ab, &st); !s.ok()) return s;
  out->max_abs_diff = MaxProbDiff(record, check, &out->same_layout, &out->compared_values);
  return Status::Ok();
}

}  // namespace asu::semantic
