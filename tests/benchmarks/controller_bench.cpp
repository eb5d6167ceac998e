// Benchmarks (Google Benchmark): the controller step and its parts, the same work in orocos KDL,
// and a closed-loop run against bare mj_step calls on the same model. They report; they do not
// fail. Run: see README, "Performance".
#include <benchmark/benchmark.h>

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainiksolvervel_pinv_nso.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "controller/controller.h"
#include "sim/run.h"
#include "sim/scene.h"

namespace {

const std::string kSource = TESTBED_SOURCE_DIR;

const sim::Scenario& CaseSix() {
  static const sim::Scenario s = sim::LoadScenario(kSource + "/scenarios/case_6.yaml");
  return s;
}

const controller::RobotModel& Robot() {
  static const controller::RobotModel m = controller::LoadUrdf(CaseSix().urdf, CaseSix().tool_link);
  return m;
}

// states along a perfect kinematic run of case VI, so every step sees a new posture
struct Stepper {
  controller::Controller c{Robot(), CaseSix().controller};
  controller::Measurement m{0.0, CaseSix().q0, Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7)};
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
  Eigen::VectorXd q = CaseSix().q0;
  for (auto _ : state) {
    q(0) += 1e-6;
    controller::ForwardKinematics(m, d, q);
    controller::FrameJacobian(m, d, m.tool, J);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_Part_FkJacobian);

void BM_Part_MassCoriolisGravity(benchmark::State& state) {
  const auto& m = Robot();
  controller::RobotData d(m);
  Eigen::MatrixXd M(m.n, m.n);
  Eigen::VectorXd ct(m.n), g(m.n), qd = Eigen::VectorXd::Constant(m.n, 0.3);
  controller::ForwardKinematics(m, d, CaseSix().q0);
  for (auto _ : state) {
    controller::ForwardVelocities(m, d, qd);
    controller::MassMatrix(m, d, M);
    controller::CoriolisTransposeTimesVelocity(m, d, ct);
    controller::Gravity(m, d, g);
    benchmark::DoNotOptimize(M.data());
  }
}
BENCHMARK(BM_Part_MassCoriolisGravity);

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
    return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                      KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
  };
  KDL::Chain chain;
  for (int i = 0; i < m.n; ++i) {
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), frame(m.X_parent_joint[i])));
    const Eigen::Vector3d& a = m.axis[i];
    const Eigen::Vector3d& c = m.com[i + 1];
    const Eigen::Matrix3d& I = m.inertia[i + 1];
    const KDL::RigidBodyInertia inertia(m.mass[i + 1], KDL::Vector(c.x(), c.y(), c.z()),
                                        KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Vector(0, 0, 0), KDL::Vector(a.x(), a.y(), a.z()), KDL::Joint::RotAxis),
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
  for (int i = 0; i < 7; ++i) q(i) = CaseSix().q0(i), qd(i) = 0.3, weights(i) = 1.0;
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
  controller::ControllerParams p = CaseSix().controller;
  p.tasks.resize(1);
  for (int i = 1; i < state.range(0); ++i) {
    controller::TaskSpec t;
    t.type = controller::TaskSpec::Type::kJointTracking;
    t.joint = i - 1;
    t.amplitude_rad = 0.2;
    p.tasks.push_back(t);
  }
  controller::Controller c(Robot(), p);
  controller::Measurement m{0.0, CaseSix().q0, Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7)};
  c.Reset(m);
  int k = 0;
  for (auto _ : state) {
    m.t = (k++ % 8000) * 0.002;
    const controller::Command& cmd = c.Step(m);
    m.q = cmd.q;
  }
}
BENCHMARK(BM_ControllerStep_Levels)->DenseRange(1, 5);

// a whole run of case II (17.3 s, no pushes, no rendering, nothing written) against the same
// number of bare mj_step calls on the same model
void BM_ClosedLoop_CaseII(benchmark::State& state) {
  const sim::Scenario s = sim::LoadScenario(kSource + "/scenarios/case_2.yaml");
  sim::RunOptions o;
  o.write = false;
  for (auto _ : state) {
    const sim::RunResult r = sim::RunScenario(s, o);
    benchmark::DoNotOptimize(r.summary.size());
  }
  state.counters["simulated_s"] = 17.3;
}
BENCHMARK(BM_ClosedLoop_CaseII)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_BareMjStep_CaseII(benchmark::State& state) {
  const sim::Scenario s = sim::LoadScenario(kSource + "/scenarios/case_2.yaml");
  const controller::RobotModel robot = controller::LoadUrdf(s.urdf, s.tool_link);
  const sim::ModelPtr m = sim::CompileXml(sim::ComposeSceneXml(s.urdf, robot, sim::SceneParams{}), s.urdf);
  sim::DataPtr d(mj_makeData(m.get()));
  const int steps = static_cast<int>(std::lround(s.duration_s / s.physics_timestep_s));
  for (auto _ : state) {
    mj_resetData(m.get(), d.get());
    for (int i = 0; i < 7; ++i) d->qpos[i] = s.q0(i);
    for (int k = 0; k < steps; ++k) mj_step(m.get(), d.get());
    benchmark::DoNotOptimize(d->qpos[0]);
  }
}
BENCHMARK(BM_BareMjStep_CaseII)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
