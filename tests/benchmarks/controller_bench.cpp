// Benchmarks (Google Benchmark): the controller step and its parts, the same work in orocos KDL,
// its growth with the number of levels and of joints (synthetic chains of 7 and 14 joints), and
// closed-loop runs: against bare mj_step calls on the same model, with and without writing the
// results, and over durations from 4.3 s to 34.6 s. They report; they do not fail. Run:
// tools/bench.sh (README, "Performance").
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainiksolvervel_pinv_nso.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <map>
#include <sstream>

#include "controller/controller.h"
#include "sim/experiment/run.h"
#include "sim/experiment/scenario_reader.h"
#include "sim/plant/plant_model.h"
#include "sim/plant/scene.h"
#include "tests/benchmarks/scratch.h"

namespace {

const std::string kSource = TESTBED_SOURCE_DIR;

const sim::Scenario& CaseSix() {
  static const sim::Scenario s = sim::LoadScenario(kSource + "/scenarios/case_6.yaml");
  return s;
}

const controller::RobotModel& Robot() {
  static const controller::RobotModel m =
      controller::LoadUrdf(CaseSix().robot.urdf, CaseSix().robot.tool_link);
  return m;
}

// states along a perfect kinematic run of case VI, so every step sees a new posture
struct Stepper {
  controller::Controller c{Robot(), 0.002, CaseSix().controller, CaseSix().tasks,
                           CaseSix().reference};
  controller::Measurement m{0.0, CaseSix().robot.start_q, Eigen::VectorXd::Zero(7),
                            Eigen::VectorXd::Zero(7)};
  int k = 0;
  Stepper() {
    controller::RobotData d(Robot());
    controller::ForwardKinematics(Robot(), d, m.q);
    controller::Gravity(Robot(), d, m.tau);
    c.Reset(m);
  }
  void Step() {
    m.t = (k++ % 8000) * 0.002;
    if (k % 8000 == 0) c.Reset(m);
    const controller::Command& cmd = c.Step(m);
    m.q = cmd.q;
    m.qd = cmd.qd;
  }
};

void BM_ControllerStep_CaseVI(benchmark::State& state) {
  Stepper s;
  for (auto _ : state) s.Step();
}
BENCHMARK(BM_ControllerStep_CaseVI);

void BM_Part_FkJacobian(benchmark::State& state) {
  const auto& m = Robot();
  controller::RobotData d(m);
  Eigen::MatrixXd J(6, m.n);
  Eigen::VectorXd q = CaseSix().robot.start_q;
  for (auto _ : state) {
    q(0) += 1e-6;
    controller::ForwardKinematics(m, d, q);
    controller::FrameJacobian(m, d, m.tool, J);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_Part_FkJacobian);

void BM_Part_MomentumCoriolisGravity(benchmark::State& state) {
  const auto& m = Robot();
  controller::RobotData d(m);
  Eigen::VectorXd p(m.n), ct(m.n), g(m.n), qd = Eigen::VectorXd::Constant(m.n, 0.3);
  controller::ForwardKinematics(m, d, CaseSix().robot.start_q);
  for (auto _ : state) {
    controller::ForwardVelocities(m, d, qd);
    controller::MomentumAndCoriolis(m, d, p, ct);
    controller::Gravity(m, d, g);
    benchmark::DoNotOptimize(p.data());
    benchmark::DoNotOptimize(ct.data());
    benchmark::DoNotOptimize(g.data());
  }
}
BENCHMARK(BM_Part_MomentumCoriolisGravity);

void BM_Part_OneDlsLevel(benchmark::State& state) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Random(3, 7), Js(7, 3);
  controller::DampedPseudoInverse dls(3);
  for (auto _ : state) {
    dls.Compute(J, controller::DlsParams{}, Js);
    benchmark::DoNotOptimize(Js.data());
  }
}
BENCHMARK(BM_Part_OneDlsLevel);

void BM_Part_Observer(benchmark::State& state) {
  controller::MomentumObserver o(7, 100.0);
  Eigen::VectorXd p = Eigen::VectorXd::Random(7), tau = p, ct = p, g = p;
  o.Reset(p);
  for (auto _ : state) {
    o.Update(0.002, p, tau, ct, g);
    benchmark::DoNotOptimize(o.residual().data());
  }
}
BENCHMARK(BM_Part_Observer);

// the same chain for KDL, from our model
KDL::Chain KdlChain(const controller::RobotModel& m) {
  auto frame = [](const Eigen::Isometry3d& X) {
    const Eigen::Matrix3d& R = X.linear();
    return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                    R(2, 1), R(2, 2)),
                      KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
  };
  KDL::Chain chain;
  for (int i = 0; i < m.n; ++i) {
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), frame(m.X_parent_joint[i])));
    const Eigen::Vector3d& a = m.axis[i];
    const Eigen::Vector3d& c = m.com[i + 1];
    const Eigen::Matrix3d& I = m.inertia[i + 1];
    const KDL::RigidBodyInertia inertia(
        m.mass[i + 1], KDL::Vector(c.x(), c.y(), c.z()),
        KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
    chain.addSegment(KDL::Segment(
        KDL::Joint(KDL::Vector(0, 0, 0), KDL::Vector(a.x(), a.y(), a.z()), KDL::Joint::RotAxis),
        KDL::Frame::Identity(), inertia));
  }
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), frame(m.tool.X_body_frame)));
  return chain;
}

// KDL's peer of one step: Jacobian, mass matrix, Coriolis and gravity, and the velocity IK with
// null-space optimisation (one SVD-based level and a joint-space objective in its null space)
void BM_KdlPeerStep(benchmark::State& state) {
  const auto& m = Robot();
  const KDL::Chain chain = KdlChain(m);
  KDL::ChainJntToJacSolver jac_solver(chain);
  KDL::ChainDynParam dyn(chain, KDL::Vector(0, 0, -9.81));
  KDL::JntArray q(7), qd(7), opt(7), weights(7), qd_out(7), coriolis(7), gravity(7);
  for (int i = 0; i < 7; ++i) q(i) = CaseSix().robot.start_q(i), qd(i) = 0.3, weights(i) = 1.0;
  KDL::ChainIkSolverVel_pinv_nso ik(chain, opt, weights);
  KDL::Jacobian J(7);
  KDL::JntSpaceInertiaMatrix M(7);
  KDL::Twist v(KDL::Vector(0.01, 0.02, 0.0), KDL::Vector(0, 0, 0));
  for (auto _ : state) {
    q(0) += 1e-6;
    jac_solver.JntToJac(q, J);
    dyn.JntToMass(q, M);
    dyn.JntToCoriolis(q, qd, coriolis);
    dyn.JntToGravity(q, gravity);
    ik.CartToJnt(q, v, qd_out);
    benchmark::DoNotOptimize(qd_out.data.data());
  }
}
BENCHMARK(BM_KdlPeerStep);

// growth with the number of priority levels: circle + (levels - 1) single-joint tasks
void BM_ControllerStep_Levels(benchmark::State& state) {
  std::vector<controller::TaskParams> tasks{CaseSix().tasks[0]};
  for (int i = 1; i < state.range(0); ++i) {
    controller::JointTrackingParams t;
    t.joint = i - 1;
    t.amplitude_rad = 0.2;
    tasks.push_back(t);
  }
  controller::Controller c(Robot(), 0.002, CaseSix().controller, tasks, CaseSix().reference);
  controller::Measurement m{0.0, CaseSix().robot.start_q, Eigen::VectorXd::Zero(7),
                            Eigen::VectorXd::Zero(7)};
  c.Reset(m);
  int k = 0;
  for (auto _ : state) {
    m.t = (k++ % 8000) * 0.002;
    const controller::Command& cmd = c.Step(m);
    m.q = cmd.q;
  }
}
BENCHMARK(BM_ControllerStep_Levels)->DenseRange(1, 5);

// growth with the number of joints: a synthetic serial chain of n revolute joints (axes
// alternating z and y, 0.12 m links of 1.5 kg) under case VI's stack (tip position, joint 1
// wagging, Maxwell), against the same stack on the iiwa
std::string SyntheticChainUrdf(int n) {
  std::ostringstream u;
  u << "<robot name='chain_" << n << "'>\n"
    << "<link name='link_0'><inertial><mass value='4'/>"
       "<inertia ixx='0.02' ixy='0' ixz='0' iyy='0.02' iyz='0' izz='0.02'/></inertial></link>\n";
  for (int i = 1; i <= n; ++i) {
    u << "<joint name='joint_" << i << "' type='revolute'><parent link='link_" << i - 1
      << "'/><child link='link_" << i << "'/><origin xyz='0 0 " << (i == 1 ? 0.1 : 0.12)
      << "'/><axis xyz='0 " << (i % 2 ? "0 1" : "1 0") << "'/>"
      << "<limit lower='-2.9' upper='2.9' velocity='2.0' effort='200'/></joint>\n"
      << "<link name='link_" << i
      << "'><inertial><origin xyz='0 0 0.06'/><mass value='1.5'/>"
         "<inertia ixx='0.002' ixy='0' ixz='0' iyy='0.002' iyz='0' "
         "izz='0.001'/></inertial></link>\n";
  }
  u << "<joint name='tool_frame' type='fixed'><parent link='link_" << n
    << "'/><child link='tool'/><origin xyz='0 0 0.05'/></joint><link name='tool'/>\n</robot>\n";
  return u.str();
}

struct Chain {
  controller::RobotModel model;
  Eigen::VectorXd q0;
};

const Chain& SyntheticChain(int n) {
  static std::map<int, Chain> chains;
  auto it = chains.find(n);
  if (it != chains.end()) return it->second;
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("testbed_bench_chain_" + std::to_string(n) + ".urdf");
  std::ofstream(file) << SyntheticChainUrdf(n);
  Chain c{controller::LoadUrdf(file.string(), "tool"), Eigen::VectorXd::Constant(n, 0.25)};
  return chains.emplace(n, std::move(c)).first->second;
}

controller::Controller CaseSixStackFor(const controller::RobotModel& model) {
  controller::ControllerParams p = CaseSix().controller;
  p.acceleration_limits = Eigen::VectorXd::Constant(model.n, 10.0);
  std::vector<controller::TaskParams> tasks = CaseSix().tasks;
  for (controller::TaskParams& t : tasks) {
    if (auto* c = std::get_if<controller::ComplianceParams>(&t))
      c->law = controller::ViscoelasticParams::Uniform(model.n);
  }
  return controller::Controller(model, 0.002, p, tasks, CaseSix().reference);
}

void BM_ControllerStep_Joints(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Chain& chain = SyntheticChain(n);
  controller::Controller c = CaseSixStackFor(chain.model);
  controller::Measurement m{0.0, chain.q0, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  controller::RobotData d(chain.model);
  controller::ForwardKinematics(chain.model, d, m.q);
  controller::Gravity(chain.model, d, m.tau);
  c.Reset(m);
  int k = 0;
  for (auto _ : state) {
    m.t = (k++ % 8000) * 0.002;
    if (k % 8000 == 0) c.Reset(m);
    const controller::Command& cmd = c.Step(m);
    m.q = cmd.q;
    m.qd = cmd.qd;
  }
  state.counters["joints"] = n;
}
BENCHMARK(BM_ControllerStep_Joints)->Arg(7)->Arg(14);

// a whole run of case II (17.3 s, no pushes, no rendering, nothing written) against the same
// number of bare mj_step calls on the same model
void BM_ClosedLoop_CaseII(benchmark::State& state) {
  const sim::Scenario s = sim::LoadScenario(kSource + "/scenarios/case_2.yaml");
  sim::RunOptions o;
  o.write = false;
  for (auto _ : state) {
    const sim::RunResult r = sim::RunScenario(s, o);
    benchmark::DoNotOptimize(r.summary.figures.circle_error_rms_m);
  }
  state.counters["simulated_s"] = 17.3;
}
BENCHMARK(BM_ClosedLoop_CaseII)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_BareMjStep_CaseII(benchmark::State& state) {
  const sim::Scenario s = sim::LoadScenario(kSource + "/scenarios/case_2.yaml");
  const controller::RobotModel robot = controller::LoadUrdf(s.robot.urdf, s.robot.tool_link);
  const sim::PlantModel plant = sim::ReadPlantModel(s.robot.urdf, s.robot.tool_link);
  sim::SceneParams scene = sim::SceneFor(s, robot);
  scene.drawn = false;  // the scene a run without frames simulates
  const sim::ModelPtr m = sim::CompileXml(sim::ComposeSceneXml(plant, scene), s.robot.urdf);
  sim::DataPtr d(mj_makeData(m.get()));
  const int steps =
      static_cast<int>(std::lround(s.simulation.duration_s / s.simulation.physics_timestep_s));
  for (auto _ : state) {
    mj_resetData(m.get(), d.get());
    for (int i = 0; i < 7; ++i) d->qpos[i] = s.robot.start_q(i);
    for (int k = 0; k < steps; ++k) mj_step(m.get(), d.get());
    benchmark::DoNotOptimize(d->qpos[0]);
  }
}
BENCHMARK(BM_BareMjStep_CaseII)->Unit(benchmark::kMillisecond)->Iterations(5);

// the same run writing its results (timeseries.csv, summary.json, whiteboard.png, scenario.yaml),
// (argument 0) all but the time series, as --no-timeseries: the difference is the time series;
// (argument 2) with it as timeseries.npy (--timeseries-format npy)
void BM_ClosedLoop_CaseII_Written(benchmark::State& state) {
  const sim::Scenario s = sim::LoadScenario(kSource + "/scenarios/case_2.yaml");
  sim::RunOptions o;
  o.out_dir = bench::Scratch("written").string();
  o.write_timeseries = state.range(0) != 0;
  o.timeseries_format =
      state.range(0) == 2 ? sim::TimeseriesFormat::kNpy : sim::TimeseriesFormat::kCsv;
  for (auto _ : state) {
    const sim::RunResult r = sim::RunScenario(s, o);
    benchmark::DoNotOptimize(r.summary.figures.circle_error_rms_m);
  }
}
BENCHMARK(BM_ClosedLoop_CaseII_Written)
    ->ArgName("timeseries")
    ->Arg(1)
    ->Arg(0)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

// growth with the duration: case II's run (written) for 4.325, 8.65, 17.3 and 34.6 s; the time
// per simulated second should not grow
void BM_ClosedLoop_Duration(benchmark::State& state) {
  const double duration = 17.3 * static_cast<double>(state.range(0)) / 4.0;
  const std::string value = std::to_string(duration);
  const sim::Scenario s =
      sim::LoadScenario(kSource + "/scenarios/case_2.yaml",
                        {"simulation.duration_s=" + value, "circle.duration_s=" + value});
  sim::RunOptions o;
  o.out_dir = bench::Scratch("duration").string();
  for (auto _ : state) {
    const sim::RunResult r = sim::RunScenario(s, o);
    benchmark::DoNotOptimize(r.summary.figures.circle_error_rms_m);
  }
  state.counters["simulated_s"] = duration;
  state.counters["ms_per_simulated_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * duration * 1e-3,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ClosedLoop_Duration)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

int main(int argc, char** argv) { return bench::RunAndClean(argc, argv); }
