// Exact Euclidean distance transform on a 2-D grid (Felzenszwalb & Huttenlocher, "Distance
// Transforms of Sampled Functions", 2012): two passes of the 1-D lower-envelope-of-parabolas
// transform, O(cells).
#pragma once

#include <cstdint>
#include <vector>

namespace asu {

// Distance in cells from each cell centre to the nearest obstacle cell centre; +inf where the
// grid has no obstacle. obstacle is row-major, width x height, non-zero = obstacle.
std::vector<float> EuclideanDistanceTransform(int width, int height,
                                              const std::vector<std::uint8_t>& obstacle);

}  // namespace asu
