// A hand on the arm (sim/plant/hands.h, scenarios/human/): what a person feels, under the stiff
// arm, Voigt and Maxwell, against what physics says it must be.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "sim/experiment/figures.h"
#include "sim/experiment/output_keys.h"
#include "sim/experiment/rollout.h"
#include "sim/experiment/run.h"
#include "sim/experiment/scenario_reader.h"
#include "sim/plant/soft_contact.h"
#include "support/linear_algebra.h"
#include "support/process.h"
#include "support/source_paths.h"

namespace sim {
namespace hand_test {

const std::string kHuman = std::string(testing_support::kSourceDir) + "/scenarios/human/";

RunSummary RunHuman(const std::string& file, const std::vector<std::string>& settings = {}) {
  const Scenario s = LoadScenario(kHuman + file, settings);
  RunOptions o;
  o.write = false;
  const RunResult r = RunScenario(s, o);
  EXPECT_TRUE(r.ok()) << file << ": " << r.status;
  EXPECT_EQ(r.summary.contacts.size(), 1u) << file;
  return r.summary;
}

TEST(Impact, PeaksAtTheHandsSpeedTimesTheRootOfItsStiffnessAndMass) {
  // 0.6 kg at 0.25 m/s into 75 N/mm: against a much heavier arm, v sqrt(k m) = 53 N, over
  // pi sqrt(m / k) = 9 ms, sooner than the observer (1 / 100 s) and a period can answer: the
  // same under every law
  const double v = 0.25, k = 75000.0, m = 0.6;
  for (const char* file : {"impact_stiff.yaml", "impact_voigt.yaml", "impact_maxwell.yaml"}) {
    const RunSummary run = RunHuman(file);
    const ContactRecord c = run.contacts.at(0);
    // (an impact holds nothing: the run's hold figure is none, not 0 N, and its record in
    // summary.json has none of the hold's keys)
    EXPECT_TRUE(std::isnan(run.figures.contact_hold_end_force_max_n)) << file;
    const nlohmann::json written = nlohmann::json::parse(SummaryJson(run)).at("contacts").at(0);
    for (const char* key : {"hold_start_force_n", "hold_end_force_n", "decay_time_s", "returns"})
      EXPECT_FALSE(written.contains(key)) << file << ": " << key;
    EXPECT_TRUE(written.contains("peak_force_n")) << file;
    EXPECT_TRUE(c.reached) << file;
    EXPECT_NEAR(c.peak_force_n, v * std::sqrt(k * m), 0.05 * v * std::sqrt(k * m)) << file;
    EXPECT_LT(c.peak_force_n, c.transient_limit_n) << file;
    // the hand is thrown back with most of its kinetic energy
    EXPECT_GT(c.energy_returned_j, 0.6 * 0.5 * m * v * v) << file;
    EXPECT_LT(c.energy_returned_j, 0.5 * m * v * v) << file;
  }
  // twice the speed, twice the force
  const ContactRecord fast =
      RunHuman("impact_stiff.yaml", {"hands.0.speed_m_s=0.5"}).contacts.at(0);
  EXPECT_NEAR(fast.peak_force_n, 2.0 * v * std::sqrt(k * m), 0.1 * v * std::sqrt(k * m));
}

TEST(Press, TheStiffArmPushesBackHardestThenVoigtThenMaxwell) {
  const RunSummary stiff_run = RunHuman("press_stiff.yaml");
  const ContactRecord stiff = stiff_run.contacts.at(0);
  const ContactRecord voigt = RunHuman("press_voigt.yaml").contacts.at(0);
  const ContactRecord maxwell = RunHuman("press_maxwell.yaml").contacts.at(0);
  // (a press's record in summary.json has the hold's keys, that an impact's lacks)
  const nlohmann::json written = nlohmann::json::parse(SummaryJson(stiff_run)).at("contacts").at(0);
  for (const char* key : {"hold_start_force_n", "hold_end_force_n", "decay_time_s", "returns"})
    EXPECT_TRUE(written.contains(key)) << key;
  for (const ContactRecord* c : {&stiff, &voigt, &maxwell}) {
    EXPECT_TRUE(c->reached);
    EXPECT_GE(c->hold_start_force_n, 30.0);
    EXPECT_LT(c->peak_force_n, c->quasi_static_limit_n);
  }
  // the servo holds the posture: the hand keeps feeling its 30 N
  EXPECT_GT(stiff.hold_end_force_n, 0.9 * 30.0);
  // Voigt keeps a return force Kd dq, the arm's null-space spring against the far stiffer hand
  EXPECT_LT(voigt.hold_end_force_n, 0.1 * stiff.hold_end_force_n);
  EXPECT_GT(voigt.hold_end_force_n, 0.1);
  // Maxwell none: it has relaxed; but ringing (its damping ratio 0.12 with the paper's
  // coefficients) it comes back at the hand during the hold, where Voigt and the stiff arm do not
  EXPECT_LT(maxwell.hold_end_force_n, 0.2 * voigt.hold_end_force_n);
  EXPECT_GE(maxwell.returns, 1);
  EXPECT_EQ(voigt.returns, 0);
  EXPECT_EQ(stiff.returns, 0);
}

TEST(Press, TheLawsLetGoWithTheirDampingAndInertiaNotWithCdOverKd) {
  // against a hand far stiffer than Kd the force goes within tens of ms, not with a Maxwell
  // element's Cd / Kd = 0.6 s: Voigt through Md s^2 + Cd s + K (envelope Cd / (2 Md)), Maxwell
  // (30) by bouncing off the hand, its mode sqrt(K / Md) damped at only Kd Md / Cd (README, "A
  // hand on the arm"); a heavier Md slows both
  for (const char* file : {"press_voigt.yaml", "press_maxwell.yaml"}) {
    const ContactRecord light = RunHuman(file).contacts.at(0);
    const ContactRecord heavy = RunHuman(file, {"tasks.1.Md=8"}).contacts.at(0);
    ASSERT_GT(light.decay_time_s, 0.0) << file;
    EXPECT_LT(light.decay_time_s, 0.25 * 60.0 / 100.0) << file;
    EXPECT_GT(heavy.decay_time_s, 1.3 * light.decay_time_s) << file;
  }
}

// The law's prediction of a hold (sim/experiment/hold_prediction.h) rests on kappa = j^T P j, the
// touched point's motion per unit of the law's state along j = Jc^T u. Computed here on its own,
// at the start posture, from MuJoCo's Jacobians of the touched point and the pen tip and the
// main task's projector P = I - Jt^+ Jt. (Where along u the point lies does not matter:
// u^T Jc is the same for every point of the hand's line.)
// The scenario's scene at its start posture.
struct StartState {
  controller::RobotModel robot;
  Plant plant;
  DataPtr d;
  explicit StartState(const Scenario& s)
      : robot(controller::LoadUrdf(s.robot.urdf, s.robot.tool_link)),
        plant(BuildPlant(s, robot, SceneFor(s, robot))),
        d(mj_makeData(plant.scene.get())) {
    for (int i = 0; i < robot.n; ++i) d->qpos[i] = s.robot.start_q(i);
    mj_forward(plant.scene.get(), d.get());
  }
};

double KappaAtTheStart(const Scenario& s) {
  const StartState start(s);
  const controller::RobotModel& robot = start.robot;
  const mjModel* m = start.plant.scene.get();
  mjData* d = start.d.get();
  const HandSpec& h = s.hands.at(0);
  const int link = mj_name2id(m, mjOBJ_BODY, h.body.c_str());
  const int tip = mj_name2id(m, mjOBJ_BODY, s.robot.tool_link.c_str());
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * link);
  const Eigen::Vector3d point =
      Eigen::Vector3d(d->xpos + 3 * link) + R * h.point_m - h.link_radius_m * h.direction;
  Jacobian jc(3, m->nv), jt(3, m->nv);
  mj_jac(m, d, jc.data(), nullptr, point.data(), link);
  mj_jac(m, d, jt.data(), nullptr, d->xpos + 3 * tip, tip);
  const Eigen::MatrixXd Jt = jt.leftCols(robot.n);
  const Eigen::MatrixXd P =
      Eigen::MatrixXd::Identity(robot.n, robot.n) - testing_support::PseudoInverse(Jt) * Jt;
  const Eigen::VectorXd j = jc.leftCols(robot.n).transpose() * h.direction;
  return j.dot(P * j);
}

TEST(Press, EachHoldFollowsTheLawsPredictionWithinTwentyPercent) {
  // three of ISO/TS 15066's regions: the belly (10 N/mm, the softest), the chest (25), the hand
  // (75): the decay's 1/e time, the force still felt at the end, the times the arm comes back
  for (const char* file : {"press_voigt.yaml", "press_maxwell.yaml"}) {
    for (const auto& [region, k] :
         {std::pair{"belly", 10000}, std::pair{"chest", 25000}, std::pair{"hand", 75000}}) {
      const std::vector<std::string> settings = {"hands.0.stiffness_n_m=" + std::to_string(k),
                                                 std::string("hands.0.region=") + region};
      const std::string what = std::string(file) + ", " + region;
      const Scenario s = LoadScenario(kHuman + file, settings);
      const ContactRecord measured = RunHuman(file, settings).contacts.at(0);
      ASSERT_TRUE(measured.predicted.has_value()) << what;
      const PredictedHold& p = *measured.predicted;
      // the run's kappa, taken as the hand starts, is the start posture's
      const double kappa = KappaAtTheStart(s);
      ASSERT_GT(kappa, 0.01) << what;
      EXPECT_NEAR(p.kappa_m2, kappa, 0.02 * kappa) << what;
      ASSERT_GT(p.decay_time_s, 0.0) << what;
      EXPECT_NEAR(measured.decay_time_s, p.decay_time_s, 0.2 * p.decay_time_s) << what;
      EXPECT_NEAR(measured.hold_end_force_n, p.hold_end_force_n,
                  std::max(0.2 * p.hold_end_force_n, 0.3))
          << what;
      EXPECT_EQ(measured.returns, p.returns) << what;
    }
  }
  // no prediction for the stiff arm (no law) or an impact
  EXPECT_FALSE(RunHuman("press_stiff.yaml").contacts.at(0).predicted.has_value());
  EXPECT_FALSE(RunHuman("impact_voigt.yaml").contacts.at(0).predicted.has_value());
}

// The hand touches the link where its line meets the URDF's collision geometry: on link 4's
// cylinder (radius 6 cm), as the hand-written radius put it, and the same contact follows
TEST(Hands, TouchTheLinksSurfaceFromItsCollisionGeometry) {
  const Scenario s = LoadScenario(kHuman + "press_voigt.yaml");
  ASSERT_EQ(s.hands.at(0).link_radius_m, 0.0);  // the scenario leaves it to the geometry
  const StartState start(s);
  const mjModel* m = start.plant.scene.get();
  mjData* d = start.d.get();
  d->time = s.hands[0].start_s;
  Hands hands(m, s.hands);
  hands.Move(d, m->opt.timestep);
  const HandSpec& h = s.hands[0];
  const Eigen::Vector3d surface = hands.Views().at(0).surface;  // gap_m short of the point
  const Eigen::Vector3d touched = surface + h.gap_m * h.direction;
  // link 4's collision cylinder: its axis through the geom's centre along its z
  const int link = mj_name2id(m, mjOBJ_BODY, h.body.c_str());
  int cylinder = -1;
  for (int g = m->body_geomadr[link]; g < m->body_geomadr[link] + m->body_geomnum[link]; ++g) {
    if (m->geom_group[g] == kCollisionGroup) cylinder = g;
  }
  ASSERT_GE(cylinder, 0) << "link 4 has no collision geometry";
  const Eigen::Vector3d centre(d->geom_xpos + 3 * cylinder);
  const Eigen::Vector3d axis(d->geom_xmat[9 * cylinder + 2], d->geom_xmat[9 * cylinder + 5],
                             d->geom_xmat[9 * cylinder + 8]);
  const Eigen::Vector3d off = touched - centre;
  EXPECT_NEAR((off - off.dot(axis) * axis).norm(), m->geom_size[3 * cylinder], 1e-9);
  // the hand comes from outside: the touched point is on its side of the link
  EXPECT_LT((touched - centre).dot(h.direction), 0.0);
  // and the run is the one the hand-written radius gave
  const ContactRecord geometry = RunHuman("press_voigt.yaml").contacts.at(0);
  const ContactRecord radius =
      RunHuman("press_voigt.yaml", {"hands.0.link_radius_m=0.06"}).contacts.at(0);
  EXPECT_NEAR(geometry.peak_force_n, radius.peak_force_n, 1e-6);
  EXPECT_NEAR(geometry.hold_end_force_n, radius.hold_end_force_n, 1e-6);
}

// MuJoCo's contact is the hand's spring and damper (hands.h): at every control period of a press,
// the normal force of the last physics step against K delta + B delta_dot - m_a a1 from the
// contact's own distance, its rate and the gap's acceleration; the hand's true joint torque is
// MuJoCo's constraint torque (no joint is at its limit); the link is pushed along the hand's path.
class ContactLawSink : public RolloutSink {
 public:
  ContactLawSink(const HandSpec& h, double w) : hand_(h), w_(w) {}
  void OnStep(const StepView& step) override {
    const mjModel* m = step.plant.model();
    const mjData* d = step.plant.data();
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      const int row = con.efc_address;
      if (row < 0 || d->efc_force[row] <= 0.0) continue;
      ++contacts;
      const double a1 = Eigen::Map<const Eigen::VectorXd>(d->efc_J + row * m->nv, m->nv)
                            .dot(Eigen::Map<const Eigen::VectorXd>(d->qacc, m->nv));
      const double d_imp = kContactImpedance, m_a = d_imp / ((1.0 - d_imp) * w_);
      const double law =
          hand_.stiffness_n_m * -con.dist + hand_.damping_n_s_m * -d->efc_vel[row] - m_a * a1;
      worst_law = std::max(worst_law, std::abs(d->efc_force[row] - law) / d->efc_force[row]);
      const Eigen::VectorXd qfrc = Eigen::Map<const Eigen::VectorXd>(d->qfrc_constraint, m->nv);
      worst_torque =
          std::max(worst_torque, (step.plant.tau_ext_true() - qfrc).norm() / qfrc.norm());
      along = std::min(along, step.plant.push_force().normalized().dot(hand_.direction));
      peak_depth = std::max(peak_depth, -con.dist);
    }
  }
  HandSpec hand_;
  double w_;
  int contacts = 0;
  double worst_law = 0.0, worst_torque = 0.0, along = 1.0, peak_depth = 0.0;
};

TEST(Hands, MuJoCosContactIsTheBodyModelsSpringAndDamper) {
  const Scenario s = LoadScenario(kHuman + "press_voigt.yaml", {"hands.0.damping_n_s_m=300"});
  const controller::RobotModel robot = controller::LoadUrdf(s.robot.urdf, s.robot.tool_link);
  const Plant plant = BuildPlant(s, robot, SceneFor(s, robot));
  const mjModel* m = plant.scene.get();
  const double w = m->body_invweight0[2 * mj_name2id(m, mjOBJ_BODY, "iiwa_link_4")];
  ContactLawSink sink(s.hands.at(0), w);
  ASSERT_EQ(RunRollout(s, robot, plant, {}, s.hands, 1, {&sink}), "ok");
  ASSERT_GT(sink.contacts, 1000);              // the 3 s hold, and more
  EXPECT_GT(sink.peak_depth, 30.0 / 75000.0);  // 30 N into 75 N/mm
  EXPECT_LT(sink.worst_law, 1e-6);
  EXPECT_LT(sink.worst_torque, 1e-9);
  EXPECT_GT(sink.along, 0.99);
}

// What is read of MuJoCo between periods belongs to the state reached: the bodies' positions
// always (MuJoCo's kinematics of a copy of the state give the same numbers), and with the hands
// parked (and the pen off the board) everything the next step's mj_step1 would compute, which
// that step then skips
class FreshDataSink : public RolloutSink {
 public:
  explicit FreshDataSink(const mjModel* m) : m_(m), scratch_(mj_makeData(m), mj_deleteData) {}
  void OnStep(const StepView& step) override {
    const mjData* d = step.plant.data();
    mjData* fresh = scratch_.get();
    mj_copyData(fresh, m_, d);
    auto same = [](const mjtNum* a, const mjtNum* b, int count) {
      return std::equal(a, a + count, b);
    };
    mj_kinematics(m_, fresh);
    stale_positions += !same(fresh->xpos, d->xpos, 3 * m_->nbody) ||
                       !same(fresh->xquat, d->xquat, 4 * m_->nbody) ||
                       !same(fresh->geom_xpos, d->geom_xpos, 3 * m_->ngeom);
    if (!step.plant.hands().Parked()) {
      ++out;
      return;
    }
    ++parked;
    mj_copyData(fresh, m_, d);
    mj_step1(m_, fresh);
    stale_step1 += !same(fresh->qfrc_bias, d->qfrc_bias, m_->nv) ||
                   !same(fresh->cdof, d->cdof, 6 * m_->nv) ||
                   !same(fresh->subtree_com, d->subtree_com, 3 * m_->nbody) ||
                   !same(fresh->qM, d->qM, m_->nM) || fresh->ncon != d->ncon;
  }
  int parked = 0, out = 0, stale_positions = 0, stale_step1 = 0;

 private:
  const mjModel* m_;
  std::unique_ptr<mjData, void (*)(mjData*)> scratch_;
};

TEST(Plant, AfterEachPeriodMuJoCosDataAreThoseOfTheStateReached) {
  const Scenario s = LoadScenario(kHuman + "press_voigt.yaml");
  const controller::RobotModel robot = controller::LoadUrdf(s.robot.urdf, s.robot.tool_link);
  const Plant plant = BuildPlant(s, robot, SceneFor(s, robot));
  FreshDataSink sink(plant.scene.get());
  ASSERT_EQ(RunRollout(s, robot, plant, {}, s.hands, 1, {&sink}), "ok");
  EXPECT_GT(sink.parked, 500);  // before the hand and after it
  EXPECT_GT(sink.out, 500);     // and while it is out
  EXPECT_EQ(sink.stale_positions, 0);
  EXPECT_EQ(sink.stale_step1, 0);
}

// The time series carries each hand's force and depth (hand_force1, hand_depth1), period by
// period: the spring's k delta, and no more than the peak its record took over every step.
TEST(Hands, TheTimeSeriesRecordsEachHandsForceAndDepth) {
  const Scenario s = LoadScenario(kHuman + "press_voigt.yaml");
  RunOptions o;
  o.out_dir = testing_support::TempPath("hand_series").string();
  const RunResult r = RunScenario(s, o);
  ASSERT_TRUE(r.ok()) << r.status;
  const TimeseriesTable table = ReadTimeseries(r.directory);
  EXPECT_EQ(table.names, ExpandColumns(kTimeseriesColumns, 7, 2, 1));
  const Eigen::VectorXd force = table.Column("hand_force1"), depth = table.Column("hand_depth1");
  const double k = s.hands.at(0).stiffness_n_m;
  int touching = 0;
  for (Eigen::Index i = 0; i < force.size(); ++i) {
    if (force(i) <= 0.0) continue;
    ++touching;
    // (less the added mass m_a a1: 11 g at the arm's accelerations, below 2 mN)
    EXPECT_NEAR(force(i), k * depth(i), 1e-3 * force(i) + 2e-3) << "period " << i;
  }
  EXPECT_GT(touching, 1000);  // the 3 s hold
  EXPECT_LE(force.maxCoeff(), r.summary.contacts.at(0).peak_force_n * (1.0 + 1e-6));
  EXPECT_GE(force.maxCoeff(), 0.9 * r.summary.contacts.at(0).peak_force_n);
}

// `testbed scene` writes the scene as the runs simulate it: its pairs' solref, solimp and
// friction and the option's cone and impratio are the calibrated model's, digit for digit.
TEST(Hands, TheWrittenSceneIsTheCalibratedOne) {
  const Scenario s = LoadScenario(kHuman + "press_voigt.yaml", {"board.contact=true"});
  const controller::RobotModel robot = controller::LoadUrdf(s.robot.urdf, s.robot.tool_link);
  const Plant plant = BuildPlant(s, robot, SceneFor(s, robot));
  const ModelPtr written = CompileXml(SceneXml(s, robot), "written");
  const mjModel* a = plant.scene.get();
  const mjModel* b = written.get();
  ASSERT_EQ(a->npair, b->npair);
  ASSERT_GT(a->npair, 2);  // the pen's and the hand's
  for (int p = 0; p < a->npair; ++p) {
    for (int i = 0; i < mjNREF; ++i)
      EXPECT_EQ(a->pair_solref[mjNREF * p + i], b->pair_solref[mjNREF * p + i]);
    for (int i = 0; i < mjNIMP; ++i)
      EXPECT_EQ(a->pair_solimp[mjNIMP * p + i], b->pair_solimp[mjNIMP * p + i]);
    for (int i = 0; i < 5; ++i) EXPECT_EQ(a->pair_friction[5 * p + i], b->pair_friction[5 * p + i]);
  }
  EXPECT_EQ(b->opt.cone, mjCONE_ELLIPTIC);
  EXPECT_EQ(a->opt.impratio, b->opt.impratio);
}

TEST(Press, TheObserverSeesTheHandThroughTheTorqueSensors) {
  const Scenario s = LoadScenario(kHuman + "press_stiff.yaml");
  const controller::RobotModel robot = controller::LoadUrdf(s.robot.urdf, s.robot.tool_link);
  const Plant plant = BuildPlant(s, robot, SceneFor(s, robot));
  TraceSink sink(s, robot.n);
  ASSERT_EQ(RunRollout(s, robot, plant, {}, s.hands, 1, {&sink}), "ok");
  const Trace& tr = sink.trace;
  // during the hold (3 to 5 s) the estimate of the loaded joints follows the true torque
  double true_peak = 0.0, error2 = 0.0;
  int n = 0;
  for (int k = 0; k < tr.size; ++k) {
    if (tr.t(k) < 3.0 || tr.t(k) > 5.0) continue;
    true_peak = std::max(true_peak, tr.tau_ext_true.row(k).cwiseAbs().maxCoeff());
    error2 += (tr.tau_ext_hat.row(k) - tr.tau_ext_true.row(k)).squaredNorm();
    ++n;
  }
  ASSERT_GT(true_peak, 5.0);  // 30 N at the elbow
  EXPECT_LT(std::sqrt(error2 / n), 0.1 * true_peak);
}

TEST(Press, UnderTheWagTheElbowIsDrivenIntoTheHand) {
  // the wag (level 2) has priority over the law (level 3): the law cannot give way along joint 1,
  // so the swinging elbow strikes the hand that holds still, until joint 1's servo saturates
  for (const char* file : {"wag/press_voigt.yaml", "wag/press_maxwell.yaml"}) {
    const Scenario s = LoadScenario(kHuman + file);
    RunOptions o;
    o.write = false;
    const RunResult r = RunScenario(s, o);
    EXPECT_EQ(r.status.rfind("limit_violation", 0), 0u) << file << ": " << r.status;
    EXPECT_NE(r.status.find("joint 1 servo"), std::string::npos) << r.status;
    ASSERT_EQ(r.summary.contacts.size(), 1u);
    EXPECT_GT(r.summary.contacts[0].peak_force_n, r.summary.contacts[0].transient_limit_n) << file;
  }
}

TEST(Hands, BadInputIsRefusedWithItsKey) {
  auto message = [](const std::string& setting, const std::string& also = "simulation.seed=1") {
    try {
      const Scenario s = LoadScenario(kHuman + "press_voigt.yaml", {setting, also});
      RunOptions o;
      o.write = false;
      RunScenario(s, o);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("hands.0.body=iiwa_link_9").find("'hands.0.body'"), std::string::npos);
  EXPECT_NE(message("hands.0.body=iiwa_link_9").find("not a link of the robot"), std::string::npos);
  EXPECT_NE(message("hands.0.force_n=5000").find("force_n"), std::string::npos);
  // a hand is not a link; the base moves with no joint: nothing a hand could press
  EXPECT_NE(message("hands.0.body=hand_0").find("not a link of the robot"), std::string::npos);
  EXPECT_NE(message("hands.0.body=iiwa_link_0").find("'hands.0.body'"), std::string::npos);
  EXPECT_NE(message("hands.0.body=iiwa_link_0").find("no collision geometry that a joint moves"),
            std::string::npos);
  // a press deeper than the hand: 900 N into 10 N/mm is 90 mm of tissue
  EXPECT_NE(
      message("hands.0.force_n=900", "hands.0.stiffness_n_m=10000").find("of the hand's tissue"),
      std::string::npos);
  // (with the stiffness that makes it so, where a --set gave the stiffness and the file the force)
  // blamed on the key the --set gave: the stiffness, not the file's force
  EXPECT_NE(message("hands.0.stiffness_n_m=500")
                .find("--set 'hands.0.stiffness_n_m': a press of 30 N into 500 N/m "
                      "(stiffness_n_m) needs 60 mm of the hand's tissue; at most 50 mm"),
            std::string::npos)
      << message("hands.0.stiffness_n_m=500");
  // (and on the force where both came from the command line, the rule's own key)
  EXPECT_NE(message("hands.0.force_n=900", "hands.0.stiffness_n_m=10000")
                .find("--set 'hands.0.force_n': a press of 900 N"),
            std::string::npos)
      << message("hands.0.force_n=900", "hands.0.stiffness_n_m=10000");
  EXPECT_NE(message("hands.0.stiffness_n_m=-75000").find("stiffness_n_m"), std::string::npos);
  EXPECT_NE(message("hands.0.kind=slap").find("expected press (push and hold) or impact"),
            std::string::npos);
  EXPECT_NE(message("hands.0.direction=[0, 0, 0]").find("expected a direction"), std::string::npos);
  // an impact has no force or hold of its own to refuse (it is thrown at its speed)
  for (const char* unused : {"hands.0.force_n=5000", "hands.0.hold_s=-1"}) {
    EXPECT_NO_THROW(LoadScenario(kHuman + "impact_voigt.yaml", {unused})) << unused;
  }
}

}  // namespace hand_test
}  // namespace sim

namespace sim {
namespace hand_test {

TEST(Board, ThePenPressesItsPreloadAndTheFrictionOpposesItsMotion) {
  const std::string file = std::string(testing_support::kSourceDir) + "/scenarios/case_1.yaml";
  const Scenario s = LoadScenario(file, {"board.contact=true", "simulation.duration_s=4"});
  const controller::RobotModel robot = controller::LoadUrdf(s.robot.urdf, s.robot.tool_link);
  const Plant plant = BuildPlant(s, robot, SceneFor(s, robot));
  TraceSink sink(s, robot.n);
  ASSERT_EQ(RunRollout(s, robot, plant, {}, {}, 1, {&sink}), "ok");
  const Trace& tr = sink.trace;
  // the surface is the preload above the tip's start; the tip's spring carries k preload
  RunFigures f;
  BoardFigures(tr, plant.board_top_z, s.board.tip_stiffness_n_m, &f);
  EXPECT_DOUBLE_EQ(f.board_contact_fraction, 1.0);
  EXPECT_EQ(f.board_lift_offs, 0.0);
  EXPECT_NEAR(f.board_normal_force_mean_n, s.board.tip_stiffness_n_m * s.board.preload_m,
              0.05 * s.board.tip_stiffness_n_m * s.board.preload_m);
  // on the moving pen the board's force (the run's applied force) has a tangential part of
  // mu N against the tip's velocity
  double power = 0.0, ratio = 0.0;
  int n = 0;
  for (int k = 500; k + 1 < tr.size; ++k) {
    const Eigen::Vector3d F = tr.push_force.row(k).transpose();
    Eigen::Vector3d v = (tr.p_true.row(k + 1) - tr.p_true.row(k)).transpose() / 0.002;
    v.z() = 0.0;
    if (v.norm() < 0.01) continue;
    power += F.dot(v);
    ratio += F.head<2>().norm() / F.z();
    ++n;
  }
  ASSERT_GT(n, 100);
  EXPECT_LT(power, 0.0);
  EXPECT_NEAR(ratio / n, s.board.friction, 0.05 * s.board.friction);
}

// MuJoCo's pen-board contact is the tip's spring and damper and the board's regularized Coulomb
// friction (board_contact.h, soft_contact.h): at every control period of case I with contact,
// from the last physics step's rows (normal, two tangents), their distance, rates and the gap's
// accelerations a1: below the cone the normal force k delta + c delta_dot - m_a a1 and the
// friction -c impratio v_t - impratio m_a a1_t, exactly; sliding faster than the slip speed the
// friction mu N against the motion, and the normal force within 1.5 % of the spring (the
// elliptic cone couples them there).
class PenLawSink : public RolloutSink {
 public:
  explicit PenLawSink(const BoardContactParams& b) : board_(b) {}
  void OnStep(const StepView& step) override {
    const mjModel* m = step.plant.model();
    const mjData* d = step.plant.data();
    for (int c = 0; c < d->ncon; ++c) {
      const int row = d->contact[c].efc_address;
      if (row < 0 || d->efc_force[row] <= 0.0) continue;
      ++contacts;
      const Eigen::Map<const Eigen::VectorXd> qacc(d->qacc, m->nv);
      auto a1 = [&](int r) {
        return Eigen::Map<const Eigen::VectorXd>(d->efc_J + r * m->nv, m->nv).dot(qacc);
      };
      const double d_imp = kContactImpedance;
      const double m_a = d_imp / ((1.0 - d_imp) * d->efc_diagApprox[row]);
      const double N = d->efc_force[row];
      const double spring = board_.tip_stiffness_n_m * -d->contact[c].dist +
                            board_.tip_damping_n_s_m * -d->efc_vel[row] - m_a * a1(row);
      const Eigen::Vector2d ft(d->efc_force[row + 1], d->efc_force[row + 2]);
      const Eigen::Vector2d vt(d->efc_vel[row + 1], d->efc_vel[row + 2]);
      const Eigen::Vector2d at(a1(row + 1), a1(row + 2));
      const double mu_n = board_.friction * N;
      worst_cone = std::max(worst_cone, ft.norm() / mu_n);
      if (vt.norm() > 3.0 * board_.slip_speed_m_s) {
        ++sliding;
        sliding_normal = std::max(sliding_normal, std::abs(N - spring) / N);
        sliding_friction = std::max(sliding_friction, std::abs(ft.norm() / mu_n - 1.0));
        opposing = std::min(opposing, -ft.normalized().dot(vt.normalized()));
      } else if (ft.norm() < 0.99 * mu_n) {
        ++viscous;
        viscous_normal = std::max(viscous_normal, std::abs(N - spring) / N);
        const double impratio = m->opt.impratio;
        const Eigen::Vector2d law = -board_.tip_damping_n_s_m * impratio * vt - impratio * m_a * at;
        viscous_friction = std::max(viscous_friction, (ft - law).norm() / mu_n);
      }
    }
  }
  BoardContactParams board_;
  int contacts = 0, sliding = 0, viscous = 0;
  double worst_cone = 0.0, sliding_normal = 0.0, sliding_friction = 0.0, opposing = 1.0;
  double viscous_normal = 0.0, viscous_friction = 0.0;
};

TEST(Board, MuJoCosContactIsTheTipsSpringAndTheBoardsFriction) {
  const std::string file = std::string(testing_support::kSourceDir) + "/scenarios/case_1.yaml";
  const Scenario s = LoadScenario(file, {"board.contact=true", "simulation.duration_s=6"});
  const controller::RobotModel robot = controller::LoadUrdf(s.robot.urdf, s.robot.tool_link);
  const Plant plant = BuildPlant(s, robot, SceneFor(s, robot));
  // the friction's viscous slope c impratio is mu N0 / v_s (board_contact.h)
  EXPECT_NEAR(
      s.board.tip_damping_n_s_m * plant.scene->opt.impratio,
      s.board.friction * s.board.tip_stiffness_n_m * s.board.preload_m / s.board.slip_speed_m_s,
      1e-9);
  PenLawSink sink(s.board);
  ASSERT_EQ(RunRollout(s, robot, plant, {}, {}, 1, {&sink}), "ok");
  ASSERT_GT(sink.contacts, 2900);  // every period
  EXPECT_LT(sink.worst_cone, 1.0 + 1e-9);
  ASSERT_GT(sink.viscous, 50);  // the start, slow
  EXPECT_LT(sink.viscous_normal, 1e-9);
  EXPECT_LT(sink.viscous_friction, 1e-6);
  ASSERT_GT(sink.sliding, 1000);
  EXPECT_LT(sink.sliding_normal, 0.015);
  EXPECT_LT(sink.sliding_friction, 1e-9);
  EXPECT_GT(sink.opposing, 0.999);
}

TEST(Board, TheInkIsWhereTheTipTouchesAndAGapIsALiftOff) {
  InkTrail ink = InkTrail::InContact(0.01, 0.0);
  Trace tr(6, 7, 1);
  tr.size = 6;
  const double z[] = {0.009, 0.0095, 0.011, 0.012, 0.0099, 0.0098};  // down, up, down again
  for (int k = 0; k < 6; ++k) {
    tr.p_true.row(k) = Eigen::RowVector3d(0.001 * k, 0.0, z[k]);
    ink.Add(tr.p_true.row(k).transpose());
  }
  ASSERT_EQ(ink.strokes().size(), 2u);
  EXPECT_EQ(ink.strokes()[0].size(), 2u);
  RunFigures f;
  BoardFigures(tr, 0.01, 1000.0, &f);
  EXPECT_EQ(f.board_lift_offs, 1.0);
  EXPECT_NEAR(f.board_contact_fraction, 4.0 / 6.0, 1e-12);
  EXPECT_NEAR(f.board_normal_force_mean_n, 1000.0 * (0.001 + 0.0005 + 0.0001 + 0.0002) / 4.0, 1e-9);
}

TEST(Board, BadSettingsAreRefusedWithTheirKey) {
  const std::string file = std::string(testing_support::kSourceDir) + "/scenarios/case_1.yaml";
  for (const auto& [setting, key] : {std::pair{"board.friction=-0.1", "friction"},
                                     std::pair{"board.tip_stiffness_n_m=0", "tip_stiffness_n_m"},
                                     std::pair{"board.preload_m=0.05", "preload_m"},
                                     std::pair{"board.tip_damping_n_s_m=0", "tip_damping_n_s_m"},
                                     std::pair{"board.contakt=true", "contakt"}}) {
    try {
      LoadScenario(file, {setting});
      ADD_FAILURE() << setting << " was accepted";
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace hand_test
}  // namespace sim
