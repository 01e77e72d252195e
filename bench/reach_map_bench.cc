// The stored reachability map (data/reach/nao_like_arm.reach) loaded from
// disk: format checks, checksum, cells, the spiral recomputed (the bar:
// 50 ms). The file is in the page cache after the first iteration, as it is
// for a robot that loads its map at start-up more than once.
#include <benchmark/benchmark.h>

#include <string>

#include "autograsp/planning/reachability_map.h"

namespace {

void BM_LoadReachabilityMap(benchmark::State& state) {
  const std::string path = std::string(AUTOGRASP_SOURCE_DIR) + "/data/reach/nao_like_arm.reach";
  for (auto _ : state) {
    auto map = autograsp::planning::LoadReachabilityMap(path);
    if (!map.ok()) {
      state.SkipWithError(map.status().ToString().c_str());
      break;
    }
    benchmark::DoNotOptimize(map->grid.cells.data());
  }
}
BENCHMARK(BM_LoadReachabilityMap)->Unit(benchmark::kMillisecond);

}  // namespace
