#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "geometry/vec3.h"
#include "perception/euclidean_cluster.h"

namespace slipstream {

/// The reference our clustering is measured and tested against: PCL's EuclideanClusterExtraction
/// algorithm (Rusu 2009, §4.2) over a nanoflann k-d tree built for the call: for each point not
/// yet in a cluster, a queue grown by a radius search around every point it holds. Same distance
/// rule as EuclideanClusterer (squared distance <= tolerance², 3D), same min/max points, same
/// output: clusters in order of their lowest point index, centroids summed in point order, so
/// that the two give identical labels and clusters.
std::vector<Cluster> KdTreeEuclideanClusters(std::span<const Vec3> points,
                                             const ClusterParams& params,
                                             std::vector<std::int32_t>& label);

}  // namespace slipstream
