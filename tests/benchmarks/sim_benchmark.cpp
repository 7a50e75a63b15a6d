// The cell's sensor and physics: one Kinect V1 frame (render plus noise) and
// the physics step rate of the cell with the arm moving. Run pinned:
//   taskset -c 0 ./sim_benchmark --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <cmath>

#include <benchmark/benchmark.h>

#include "binpick/bench/experiment.hpp"
#include "binpick/sim/arm.hpp"
#include "binpick/sim/cell.hpp"
#include "binpick/sim/kinect_noise.hpp"
#include "binpick/sim/renderer.hpp"
#include "binpick/sim/scene_builder.hpp"
#include "binpick/sim/sleep.hpp"
#include "binpick/sim/trial_cell.hpp"

namespace {

using namespace binpick;

struct Cell {
  sim::ModelPtr model = sim::load_model(sim::scene_path("bin"));
  sim::DataPtr data = sim::make_data(model.get());
  int camera = sim::camera_id(model.get(), "kinect");
  Cell() {
    sim::set_clip_planes(model.get(), 0.05, 6.0);
    mj_forward(model.get(), data.get());
  }
};

void BM_DepthFrame(benchmark::State& state) {
  Cell cell;
  auto renderer = sim::make_renderer(sim::RenderBackend::kOsmesa, 640, 480);
  const CameraModel camera = sim::camera_model(cell.model.get(), cell.data.get(), cell.camera, 640, 480);
  std::uint64_t seed = 0;
  for (auto _ : state) {
    const sim::Frame frame = renderer->render(cell.model.get(), cell.data.get(), cell.camera, {true, false, false});
    benchmark::DoNotOptimize(
        synth::apply_depth_noise(synth::KinectNoiseConfig{}, frame.depth, camera.intrinsics, seed++));
  }
  state.SetLabel(renderer->description());
}
BENCHMARK(BM_DepthFrame)->Unit(benchmark::kMillisecond);

// A new renderer's first frame: the OpenGL context, MuJoCo's per-model GPU
// state (meshes, textures, the shadow map) and one depth image.
void BM_FirstDepthFrame(benchmark::State& state) {
  Cell cell;
  for (auto _ : state) {
    auto renderer = sim::make_renderer(sim::RenderBackend::kOsmesa, 640, 480);
    benchmark::DoNotOptimize(renderer->render(cell.model.get(), cell.data.get(), cell.camera, {true, false, false}));
  }
}
BENCHMARK(BM_FirstDepthFrame)->Unit(benchmark::kMillisecond);

void BM_RenderDepthOnly(benchmark::State& state) {
  Cell cell;
  auto renderer = sim::make_renderer(sim::RenderBackend::kOsmesa, 640, 480);
  for (auto _ : state) {
    benchmark::DoNotOptimize(renderer->render(cell.model.get(), cell.data.get(), cell.camera, {true, false, false}));
  }
}
BENCHMARK(BM_RenderDepthOnly)->Unit(benchmark::kMillisecond);

void BM_KinectNoise(benchmark::State& state) {
  Cell cell;
  auto renderer = sim::make_renderer(sim::RenderBackend::kOsmesa, 640, 480);
  const CameraModel camera = sim::camera_model(cell.model.get(), cell.data.get(), cell.camera, 640, 480);
  const sim::Frame frame = renderer->render(cell.model.get(), cell.data.get(), cell.camera, {true, false, false});
  std::uint64_t seed = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        synth::apply_depth_noise(synth::KinectNoiseConfig{}, frame.depth, camera.intrinsics, seed++));
  }
}
BENCHMARK(BM_KinectNoise)->Unit(benchmark::kMillisecond);

void BM_RenderAll(benchmark::State& state) {
  Cell cell;
  auto renderer = sim::make_renderer(sim::RenderBackend::kOsmesa, 640, 480);
  for (auto _ : state) {
    benchmark::DoNotOptimize(renderer->render(cell.model.get(), cell.data.get(), cell.camera, {true, true, true}));
  }
}
BENCHMARK(BM_RenderAll)->Unit(benchmark::kMillisecond);

// Physics of the cell (arm, gripper, six demo objects at rest) while every
// arm joint follows a sine, reported as steps per second and real-time factor.
void BM_PhysicsArmMoving(benchmark::State& state) {
  Cell cell;
  sim::SimArm arm(cell.model.get(), cell.data.get(),
                  robot::ArmModel::from_urdf_file(sim::data_dir() + "/models/ur5/ur5.urdf"));
  arm.set_joints(sim::ready_joints());
  const robot::Joints ready = sim::ready_joints();
  const int arm_actuators[6] = {0, 1, 2, 3, 4, 5};
  for (auto _ : state) {
    const double t = cell.data->time;
    for (int i = 0; i < 6; ++i) cell.data->ctrl[arm_actuators[i]] = ready[i] + 0.3 * std::sin(2.0 * t + i);
    arm.step();
  }
  const double steps = double(state.iterations());
  state.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] =
      benchmark::Counter(steps * cell.model->opt.timestep, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsArmMoving)->Unit(benchmark::kMicrosecond);

// A settled pile of 20 catalogue objects in the bin with the arm idle at its
// ready pose: steps per second and real-time factor. Argument 1: with
// sleeping objects (sim::Sleep): after the same 3 s settle, the pile steps
// on with sleeping until all of it sleeps (at most 10 s more) before the
// timing starts. The counter "asleep" says how many objects slept.
void BM_PhysicsPile20(benchmark::State& state) {
  const objects::Catalog catalog = objects::read_catalog(objects::builtin_catalog_path(sim::data_dir()));
  sim::SceneSpec spec;
  spec.environment = "bin";
  for (int i = 0; i < 20; ++i) {
    // Every other object of the catalogue, on a 4 x 5 grid over the bin, in
    // three layers so that they land on each other.
    const auto& e = catalog.objects[static_cast<std::size_t>(2 * i + 1)];
    spec.objects.push_back({e.name, "pile_" + std::to_string(i),
                            Eigen::Vector3d(0.33 + 0.08 * (i % 4), -0.2 + 0.1 * ((i / 4) % 5), 0.12 + 0.1 * (i % 3)),
                            Eigen::Quaterniond(Eigen::AngleAxisd(0.7 * i, Eigen::Vector3d(0.3, 1.0, 0.2).normalized()))});
  }
  sim::ModelPtr model = sim::load_scene(spec, catalog);
  sim::DataPtr data = sim::make_data(model.get());
  sim::SimArm arm(model.get(), data.get(),
                  robot::ArmModel::from_urdf_file(sim::data_dir() + "/models/ur5/ur5.urdf"));
  arm.set_joints(sim::ready_joints());
  arm.wait(3.0);  // settle the pile
  std::vector<int> bodies;
  for (const auto& o : spec.objects) bodies.push_back(mj_name2id(model.get(), mjOBJ_BODY, o.body_name.c_str()));
  sim::Sleep sleep(model.get(), bodies, sim::SleepConfig{});
  if (state.range(0) == 1) {
    arm.set_sleep(&sleep);
    for (double t = 0; t < 10.0 && sleep.asleep() < int(bodies.size()); t += model->opt.timestep) arm.step();
  }
  for (auto _ : state) arm.step();
  const double steps = double(state.iterations());
  state.counters["contacts"] = double(data->ncon);
  state.counters["asleep"] = double(sleep.asleep());
  state.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] = benchmark::Counter(steps * model->opt.timestep, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsPile20)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// 20 objects of the experiments' pool in the bin, seed 1, made with `config`.
std::unique_ptr<sim::TrialCell> trial_pile20(const sim::TrialCellConfig& config) {
  const objects::Catalog catalog = objects::read_catalog(objects::builtin_catalog_path(sim::data_dir()));
  sim::SceneGenConfig scene;
  scene.environment = "bin";
  scene.objects = 20;
  scene.pool = bench::read_experiment(bench::experiment_path("table1_2_clutter_wood_20")).scene.pool;
  return sim::generate_scene(scene, catalog, 1, config);
}

// The same figure for a pile as the trials make it: 20 objects of the
// experiments' pool dropped into the bin by sim::generate_scene (all inside
// the bin, settled), the arm at home over the drop box. Argument 1: with
// sleeping objects (the trials' default), after 2 s for them to fall asleep.
void BM_PhysicsTrialPile20(benchmark::State& state) {
  sim::TrialCellConfig config;
  config.sleep.enabled = state.range(0) == 1;
  auto cell = trial_pile20(config);
  cell->wait(2.0);
  for (auto _ : state) cell->sim_arm().step();
  const double steps = double(state.iterations());
  state.counters["contacts"] = double(cell->data()->ncon);
  state.counters["asleep"] = cell->sleep() ? double(cell->sleep()->asleep()) : 0.0;
  state.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] =
      benchmark::Counter(steps * cell->model()->opt.timestep, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsTrialPile20)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// What each method's run pays before its first attempt: its own copy of a
// repeat's settled 20-object scene (sim::copy_scene), then its first depth
// frame (arg 1) or not (arg 0).
void BM_CopyTrialCell20(benchmark::State& state) {
  const sim::TrialCellConfig config;
  sim::TrialCellConfig awake = config;  // as bench::run_experiments makes a repeat's scene
  awake.sleep.enabled = false;
  const auto made = trial_pile20(awake);
  for (auto _ : state) {
    auto cell = sim::copy_scene(*made, config);
    if (state.range(0) == 1) benchmark::DoNotOptimize(cell->capture());
  }
  // Most of an mjData is the dual solvers' njmax x njmax matrix, which
  // MuJoCo 2.2.2 zeroes when it makes one (Newton never uses it).
  state.counters["mjData_MB"] = double(made->data()->nbuffer) / 1e6;
}
BENCHMARK(BM_CopyTrialCell20)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
