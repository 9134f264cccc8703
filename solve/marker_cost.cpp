#include "solve/marker_cost.h"

#include <algorithm>
#include <array>

#include "core/error.h"

namespace hamilton {

std::vector<int> SegmentChain(const Skeleton& skeleton, int segment) {
  CheckArgument(segment >= 0 && segment < static_cast<int>(skeleton.segments.size()),
                "SegmentChain: no such segment");
  std::vector<int> chain;
  for (int s = segment; s >= 0; s = skeleton.segments[s].parent) chain.push_back(s);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

namespace {

// AutoDiffCostFunction<FixedChainMarkerCost<kChain>, 3, 3, 4, ..., 4> with kChain fours.
template <int kChain, typename Seq = std::make_index_sequence<kChain>>
struct FixedChainCostFunction;
template <int kChain, size_t... I>
struct FixedChainCostFunction<kChain, std::index_sequence<I...>> {
  using Type =
      ceres::AutoDiffCostFunction<FixedChainMarkerCost<kChain>, 3, 3, (static_cast<void>(I), 4)...>;
};

template <int kChain>
std::unique_ptr<ceres::CostFunction> MakeFixed(MarkerResidual residual) {
  return std::make_unique<typename FixedChainCostFunction<kChain>::Type>(
      new FixedChainMarkerCost<kChain>(std::move(residual)));
}

using Factory = std::unique_ptr<ceres::CostFunction> (*)(MarkerResidual);

// factories[n - 1] makes the cost of a chain of n segments.
template <size_t... I>
constexpr std::array<Factory, sizeof...(I)> Factories(std::index_sequence<I...>) {
  return {&MakeFixed<static_cast<int>(I) + 1>...};
}
constexpr std::array<Factory, kMaxFixedMarkerChain> kFactories =
    Factories(std::make_index_sequence<kMaxFixedMarkerChain>());

std::unique_ptr<ceres::CostFunction> MakeDynamic(MarkerResidual residual) {
  const int chain = residual.chain_length();
  // Stride: the number of derivatives evaluated per pass over the functor.
  auto cost = std::make_unique<ceres::DynamicAutoDiffCostFunction<DynamicChainMarkerCost, 16>>(
      new DynamicChainMarkerCost(std::move(residual)));
  cost->AddParameterBlock(3);
  for (int j = 0; j < chain; ++j) cost->AddParameterBlock(4);
  cost->SetNumResiduals(3);
  return cost;
}

}  // namespace

std::unique_ptr<ceres::CostFunction> MakeMarkerCost(const Skeleton& skeleton, int marker,
                                                    const double* observed_in_world) {
  CheckArgument(marker >= 0 && marker < static_cast<int>(skeleton.markers.size()),
                "MakeMarkerCost: no such marker");
  const MarkerAttachment& attachment = skeleton.markers[marker];
  const std::vector<int> chain = SegmentChain(skeleton, attachment.segment);
  std::vector<Eigen::Vector3d> offsets;
  offsets.reserve(chain.size());
  for (const int s : chain) offsets.push_back(skeleton.segments[s].offset_in_parent);
  MarkerResidual residual(std::move(offsets), attachment.offset_in_segment, attachment.weight,
                          observed_in_world);
  const size_t n = chain.size();
  if (n <= kFactories.size()) return kFactories[n - 1](std::move(residual));
  return MakeDynamic(std::move(residual));
}

}  // namespace hamilton
