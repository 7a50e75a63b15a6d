// plan() on a 640 x 480 clutter frame with the paper's parameters, and each
// stage alone. Run pinned to one core for the per-core figure:
//   taskset -c 0 ./plan_benchmark --benchmark_repetitions=10
//       --benchmark_report_aggregates_only=true
#include <sys/resource.h>

#include <benchmark/benchmark.h>

#include "binpick/core/planner.hpp"
#include "binpick/sim/synthetic_scene.hpp"

namespace {

using namespace binpick;

// The built-in clutter scene with Kinect-like noise (2.7 mm at 1.3 m).
const PlanInput& clutter() {
  static const PlanInput input = [] {
    const synth::Scene scene = synth::builtin_scene("clutter");
    PlanInput in{synth::render(scene).depth, scene.camera, scene.roi};
    synth::add_gaussian_noise(in.depth, 0.0027, 1);
    return in;
  }();
  return input;
}

long max_rss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

void BM_Plan(benchmark::State& state) {
  const PlanConfig config;
  const PlanInput& input = clutter();
  std::uint64_t seed = 0;
  for (int i = 0; i < 20; ++i) benchmark::DoNotOptimize(plan(config, input, seed++));  // warm up
  const long rss_before = max_rss_kb();
  for (auto _ : state) benchmark::DoNotOptimize(plan(config, input, seed++));
  state.counters["rss_growth_kB"] = double(max_rss_kb() - rss_before);
}
BENCHMARK(BM_Plan)->Unit(benchmark::kMillisecond);

// GDI+ (stages 1-4, then the metric gripper on both closing lines of each
// cluster) on the same frame; issue 15's target is 2 ms on one core.
void BM_PlanGdiPlus(benchmark::State& state) {
  PlanConfig config;
  config.planner = PlannerKind::kGdiPlus;
  const PlanInput& input = clutter();
  std::uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(plan(config, input, seed++));
}
BENCHMARK(BM_PlanGdiPlus)->Unit(benchmark::kMillisecond);

void BM_PlanBaseline(benchmark::State& state) {
  PlanConfig config;
  config.planner = static_cast<PlannerKind>(state.range(0));
  state.SetLabel(to_string(config.planner));
  for (auto _ : state) benchmark::DoNotOptimize(plan(config, clutter(), 0));
}
BENCHMARK(BM_PlanBaseline)->DenseRange(1, 4)->Unit(benchmark::kMillisecond);

// The stages one by one, on the intermediate data of one plan.
struct Stages {
  PlanConfig config;
  cv::Mat1b roi;
  BackgroundModel background;
  std::vector<GripperLine> samples;
  FilterResult filter;
  std::vector<cv::Point2d> centres;
  Clustering clustering;
  std::vector<ClusterAxis> axes;
};

const Stages& stages() {
  static const Stages s = [] {
    Stages st;
    const PlanInput& in = clutter();
    st.roi = make_roi_mask(in.roi, in.depth.cols, in.depth.rows);
    st.background = estimate_background(st.config.background, in.depth, st.roi, 1);
    st.samples = sample_line_poses(st.config.sampling, st.config.gripper.opening_px, st.roi, 2);
    st.filter = filter_line_poses(st.config.filter, in.depth, st.background, st.samples);
    for (int i : st.filter.survivors) st.centres.push_back(st.samples[i].centre);
    st.clustering = kmeans(st.config.kmeans, st.centres, 3);
    st.axes = assign_axes(st.config.axis, st.samples, st.filter.survivors, st.clustering);
    return st;
  }();
  return s;
}

void BM_Stage0_Background(benchmark::State& state) {
  const Stages& s = stages();
  for (auto _ : state) {
    benchmark::DoNotOptimize(estimate_background(s.config.background, clutter().depth, s.roi, 1));
  }
}
BENCHMARK(BM_Stage0_Background)->Unit(benchmark::kMicrosecond);

void BM_Stage1_Sampling(benchmark::State& state) {
  const Stages& s = stages();
  for (auto _ : state) {
    benchmark::DoNotOptimize(sample_line_poses(s.config.sampling, s.config.gripper.opening_px, s.roi, 2));
  }
}
BENCHMARK(BM_Stage1_Sampling)->Unit(benchmark::kMicrosecond);

void BM_Stage2_Filtering(benchmark::State& state) {
  const Stages& s = stages();
  for (auto _ : state) {
    benchmark::DoNotOptimize(filter_line_poses(s.config.filter, clutter().depth, s.background, s.samples));
  }
  state.counters["survivors"] = double(s.filter.survivors.size());
}
BENCHMARK(BM_Stage2_Filtering)->Unit(benchmark::kMicrosecond);

void BM_Stage3_KMeans(benchmark::State& state) {
  const Stages& s = stages();
  for (auto _ : state) benchmark::DoNotOptimize(kmeans(s.config.kmeans, s.centres, 3));
}
BENCHMARK(BM_Stage3_KMeans)->Unit(benchmark::kMicrosecond);

void BM_Stage4_Axes(benchmark::State& state) {
  const Stages& s = stages();
  for (auto _ : state) {
    benchmark::DoNotOptimize(assign_axes(s.config.axis, s.samples, s.filter.survivors, s.clustering));
  }
}
BENCHMARK(BM_Stage4_Axes)->Unit(benchmark::kMicrosecond);

void BM_Stage5_Gdi(benchmark::State& state) {
  const Stages& s = stages();
  const PlanInput& in = clutter();
  for (auto _ : state) {
    for (const ClusterAxis& axis : s.axes) {
      benchmark::DoNotOptimize(evaluate_gdi(s.config.gdi, s.config.gripper, in.camera.intrinsics, in.depth,
                                            s.clustering.centroids[axis.cluster], axis.phi_rad + M_PI_2));
    }
  }
}
BENCHMARK(BM_Stage5_Gdi)->Unit(benchmark::kMicrosecond);

// What plan() does before the stages: check the depth, build the region.
void BM_Setup_DepthCheckAndRoi(benchmark::State& state) {
  const PlanInput& in = clutter();
  for (auto _ : state) {
    benchmark::DoNotOptimize(summarize_depth(in.depth));
    benchmark::DoNotOptimize(make_roi_mask(in.roi, in.depth.cols, in.depth.rows));
  }
}
BENCHMARK(BM_Setup_DepthCheckAndRoi)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
