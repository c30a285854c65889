#include "skill_scenarios.hpp"

#include <fmt/format.h>

#include <numbers>

#include "bimanip/effector/per_arm.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/skill/executor.hpp"

namespace bimanip::skill::library::testing {

using skill::AutomatonPtr;
using skill::Status;

namespace {

const robot::CellModel& model() {
  static const robot::CellModel m = robot::load_cell_model(robot::default_cell_path());
  return m;
}

Eigen::Isometry3d grasp(Arm arm) {
  return grasp_pose(model(), arm, model().T_world_cube_home, 0.0095);
}
Eigen::Isometry3d back(const Eigen::Isometry3d& T, double d) {
  return T * Eigen::Translation3d(0, 0, -d);
}

// A localizer that finds nothing the first `misses` times, then asks the real one; `after_call`
// (if any) runs after each call (to move the world while the hand looks).
class FlakyLocalizer final : public CubeLocalizer {
 public:
  FlakyLocalizer(CubeLocalizer& inner, int misses, std::function<void()> after_call = {})
      : inner_(inner), misses_(misses), after_call_(std::move(after_call)) {}
  std::optional<CubeDetection> locate(const effector::Image& img, const effector::CameraInfo& cam,
                                      const std::optional<Eigen::Isometry3d>& expected) override {
    const auto found = misses_-- > 0 ? std::nullopt : inner_.locate(img, cam, expected);
    if (after_call_) after_call_();
    return found;
  }

 private:
  CubeLocalizer& inner_;
  int misses_;
  std::function<void()> after_call_;
};

struct Rig {
  plant::PlantCell plant;
  CellIo io;
  RedBlobLocalizer blob;
  explicit Rig(plant::PlantConfig cfg = {})
      : plant(model(), cfg),
        io(plant, model(), io_config(cfg)),
        blob(model().T_world_cube_home.translation().z() + 0.5 * model().cube_size_m,
             model().cube_size_m) {
    io.set_localizer(&blob);
    place(Arm::A1, back(grasp(Arm::A1), 0.15));
    place(Arm::A2, back(grasp(Arm::A2), 0.15));
  }
  static CellIoConfig io_config(const plant::PlantConfig& cfg) {
    CellIoConfig c;
    c.controller.payload = {cfg.gripper_mass_kg, cfg.gripper_com_sensor};
    c.controller.position_force.max_offset_rad = 3.5;
    return c;
  }
  void place(Arm arm, const Eigen::Isometry3d& T_world_tool) {
    const auto& kin = plant.kinematics(arm);
    const auto q = kin.inverse_nearest(model().T_world_base[index(arm)].inverse() * T_world_tool,
                                       effector::JointVector::Zero());
    if (!q) throw std::runtime_error("scenario: an arm cannot reach its start pose");
    plant.set_joint_positions(arm, *q);
  }
  std::shared_ptr<Automaton> skill(const std::string& name, Arm arm, const ParameterSet& p = {}) {
    return find_skill(name).build(io, arm, p);
  }
};

void collect_edges(const Automaton& a, std::set<std::string>& out) {
  for (const auto& e : a.edges())
    out.insert(fmt::format("{}:{}->{}", a.name(), a.modes()[e.from].name, a.modes()[e.to].name));
  for (const auto& m : a.modes()) {
    for (const auto& r : m.regions) collect_edges(*r, out);
  }
}

// Runs `task` on the rig; `during` is called before every macro-step (to inject faults).
ScenarioResult run(Rig& rig, const AutomatonPtr& task, double seconds,
                   const std::function<void(skill::Executor&)>& during = {}) {
  skill::MemoryTrace trace;
  rig.io.initialize();
  skill::ExecutorOptions opt;
  opt.trace = &trace;
  skill::Executor ex(task, &rig.io, opt);
  ex.start();
  ScenarioResult r;
  while (!skill::is_terminal(ex.status()) && ex.time_s() < seconds) {
    if (during) during(ex);
    ex.step();
    effector::PerArm<Eigen::Vector3d> f;
    for (Arm a : effector::kArms) {
      const Eigen::Matrix3d R = model().T_world_base[index(a)].linear() *
                                rig.io.controller(a).T_base_tool_measured().linear();
      f[a] = R * rig.io.controller(a).applied_wrench_tool().force;
    }
    r.peak_internal_force_n =
        std::max(r.peak_internal_force_n, 0.5 * (f[Arm::A1] - f[Arm::A2]).norm());
    r.highest_cube_z_m = std::max(r.highest_cube_z_m, rig.plant.T_world_cube().translation().z());
  }
  r.status = ex.status();
  if (ex.failure()) {
    r.failure = ex.failure()->to_string();
    r.failure_what = ex.failure()->root_cause().what;
  }
  for (const auto& e : trace.events()) {
    if (e.kind != skill::TraceEvent::Kind::Edge) continue;
    const std::string automaton = e.path.substr(e.path.rfind('/') + 1);
    r.fired.insert(fmt::format("{}:{}->{}", automaton, e.mode, e.to));
  }
  collect_edges(*task, r.declared);
  r.end_time = ex.time_s();
  r.quarter_turns = rig.plant.quarter_turns();
  r.face_angle = rig.plant.face_angle_rad();
  r.arm1_holding = rig.plant.holding(Arm::A1);
  r.arm2_holding = rig.plant.holding(Arm::A2);
  r.cube_position = rig.plant.T_world_cube().translation();
  r.arm1_tool = rig.plant.T_world_tool(Arm::A1);
  r.arm2_tool = rig.plant.T_world_tool(Arm::A2);
  r.located = ex.state().get(rig.io.cube_pose());
  r.arm1_frame_offset = rig.io.frame_offset(Arm::A1).value_or(Eigen::Vector3d::Zero());
  r.arm1_relative_offset = rig.io.relative_offset(Arm::A1).value_or(Eigen::Vector3d::Zero());
  r.placed_in_frame_of = rig.io.placed_in_frame_of()
                             ? std::string(effector::name(*rig.io.placed_in_frame_of()))
                             : "none";
  r.summary = skill::summarize(trace.events());
  return r;
}

bool in_mode(const skill::Executor& ex, const std::string& suffix) {
  for (const auto& m : ex.active_modes()) {
    if (m.size() >= suffix.size() &&
        m.compare(m.size() - suffix.size(), suffix.size(), suffix) == 0)
      return true;
  }
  return false;
}

// Calls `action` once, the first macro-step the task is in a mode whose path ends in `suffix`.
std::function<void(skill::Executor&)> once_in(const std::string& suffix,
                                              std::function<void(skill::Executor&)> action) {
  auto done = std::make_shared<bool>(false);
  return [=](skill::Executor& ex) {
    if (!*done && in_mode(ex, suffix)) {
      action(ex);
      *done = true;
    }
  };
}

ParameterSet reach_goal(const Eigen::Isometry3d& goal) { return ParameterSet().set("goal", goal); }
// Arm1's Reach for its grasp of the cube at the handling pose, looking first.
ParameterSet looking_reach() {
  return reach_goal(grasp(Arm::A1))
      .set("look", true)
      .set("cube_planned", model().T_world_cube_home);
}

// Both arms at their grasp poses with open jaws, then grasp (arm2 compliant) and `second`.
ScenarioResult two_arm(plant::PlantConfig cfg, const ParameterSet& turn, double seconds,
                       const std::function<void(Rig&, skill::Executor&)>& during = {}) {
  Rig rig(cfg);
  rig.place(Arm::A1, grasp(Arm::A1));
  rig.place(Arm::A2, grasp(Arm::A2));
  auto task = skill::parallel_phases(
      "turn_task", {{rig.skill("grasp", Arm::A1),
                     rig.skill("grasp", Arm::A2, ParameterSet().set("compliant", true))},
                    {nullptr, rig.skill("turn", Arm::A2, turn)}});
  return run(rig, task, seconds, [&](skill::Executor& ex) {
    if (during) during(rig, ex);
  });
}

}  // namespace

std::vector<std::pair<std::string, Scenario>> all_scenarios() {
  std::vector<std::pair<std::string, Scenario>> s;
  s.emplace_back("localize_found", [] {
    Rig rig;
    return run(rig, rig.skill("localize", Arm::A1), 2.0);
  });
  s.emplace_back("localize_retry", [] {
    Rig rig;
    FlakyLocalizer flaky(rig.blob, 2);
    rig.io.set_localizer(&flaky);
    return run(rig, rig.skill("localize", Arm::A1), 2.0);
  });
  s.emplace_back("localize_nothing", [] {
    plant::PlantConfig cfg;
    cfg.cube_visible = false;
    Rig rig(cfg);
    return run(rig, rig.skill("localize", Arm::A1), 2.0);
  });
  s.emplace_back("localize_then_reach", [] {
    Rig rig;
    const Eigen::Isometry3d goal_cube = model().T_world_cube_home.inverse() * grasp(Arm::A1);
    auto task = skill::sequence(
        "find_and_reach",
        {rig.skill("localize", Arm::A1),
         rig.skill("reach", Arm::A1, reach_goal(goal_cube).set("relative_to_cube", true))});
    return run(rig, task, 10.0);
  });
  // The cube 5 mm from where the goal was planned, and (second) arm1's base off by 2 mm and half
  // a degree too: Reach's look sights it with arm1's eye camera and moves the goal with it.
  for (const bool base_error : {false, true}) {
    s.emplace_back(base_error ? "reach_looks_with_base_error" : "reach_looks", [base_error] {
      plant::PlantConfig cfg;
      if (base_error)
        cfg.base_error[0] = Eigen::Translation3d(0.0012, -0.0012, 0.0010) *
                            Eigen::AngleAxisd(0.0087, Eigen::Vector3d(1, 2, -1).normalized());
      Rig rig(cfg);
      rig.plant.place_cube(model().T_world_cube_home.translation() +
                           Eigen::Vector3d(0.004, -0.003, 0));
      return run(rig, rig.skill("reach", Arm::A1, looking_reach()), 10.0);
    });
  }
  // The first look finds nothing: the hand looks again from its next look pose. Knocked: the cube
  // is put in the hand's way while it looks, once on the way to the next look pose and once on the
  // way back to the approach (align).
  for (const char* name : {"reach_looks_again", "reach_look_knocked", "reach_align_knocked"}) {
    s.emplace_back(name, [name] {
      Rig rig;
      const std::string n(name);
      const int misses = n == "reach_align_knocked" ? 0 : 1;
      // The plant's contacts are at the jaw tips: the cube goes where one of them is heading
      // (back along the approach to the next look pose; sideways, +x, to align).
      FlakyLocalizer flaky(rig.blob, misses, [&rig, n] {
        const Eigen::Isometry3d T = rig.plant.T_world_tool(Arm::A1);
        const double tip = 0.5 * rig.plant.read(Arm::A1).gripper.width_m + 0.003;
        if (n == "reach_look_knocked") rig.plant.place_cube(T * Eigen::Vector3d(0, tip, -0.03));
        if (n == "reach_align_knocked") rig.plant.place_cube(T * Eigen::Vector3d(0.04, tip, 0));
      });
      rig.io.set_localizer(&flaky);
      return run(rig, rig.skill("reach", Arm::A1, looking_reach()), 10.0);
    });
  }
  // The cube stands where arm2 put it down, off by arm2's frame against arm1's. Unsighted (every
  // look misses), the goal moves by the hands' frame offsets as measured before (no relative
  // offset yet); sighted, the look measures arm1's offset from arm2's, and its first frame
  // offset from arm2's.
  for (const char* name : {"reach_unsighted_by_frame_offsets", "reach_sights_a_placed_cube"}) {
    s.emplace_back(name, [name] {
      Rig rig;
      rig.plant.place_cube(model().T_world_cube_home.translation() +
                           Eigen::Vector3d(0.004, -0.003, 0));
      const bool blind = std::string(name) == "reach_unsighted_by_frame_offsets";
      if (blind) rig.io.set_frame_offset(Arm::A1, Eigen::Vector3d(0.001, 0, 0));
      rig.io.set_frame_offset(Arm::A2, Eigen::Vector3d(-0.003, 0.003, 0));
      rig.io.set_placed_in_frame_of(Arm::A2);  // by arm2's carry, uncorrected
      FlakyLocalizer flaky(rig.blob, blind ? 100 : 0);
      rig.io.set_localizer(&flaky);
      return run(rig, rig.skill("reach", Arm::A1, looking_reach()), 10.0);
    });
  }
  // Arm1 grasps the cube and carries it 3 cm up, frame-corrected, with its frame offset 6 mm
  // (applied: the carry ends 6 mm off its via-point, the cube in the camera's frame) or 2 mm
  // (within a sighting's error: not applied, the cube in arm1's frame).
  for (const double offset : {0.006, 0.002}) {
    s.emplace_back(
        offset > 0.004 ? "move_carry_frame_corrected" : "move_carry_within_error", [offset] {
          Rig rig;
          rig.place(Arm::A1, grasp(Arm::A1));
          rig.io.set_frame_offset(Arm::A1, Eigen::Vector3d(offset, 0, 0));
          const auto& kin = rig.plant.kinematics(Arm::A1);
          const Eigen::Isometry3d up = Eigen::Translation3d(0, 0, 0.03) * grasp(Arm::A1);
          const auto q = kin.inverse_nearest(model().T_world_base[0].inverse() * up,
                                             rig.plant.read(Arm::A1).joints.position);
          auto task = skill::sequence(
              "pick_and_carry", {rig.skill("grasp", Arm::A1),
                                 rig.skill("move", Arm::A1,
                                           ParameterSet()
                                               .set("path", skill::ConfigPath{*q})
                                               .set("holding", true)
                                               .set("place", true)
                                               .set("place_force_n", 60.0)  // lifting is no landing
                                               .set("frame_corrected", true))});
          return run(rig, task, 15.0);
        });
  }
  s.emplace_back("reach_free", [] {
    Rig rig;
    return run(rig, rig.skill("reach", Arm::A1, reach_goal(grasp(Arm::A1))), 10.0);
  });
  s.emplace_back("reach_free_short_approach", [] {
    Rig rig;
    return run(rig, rig.skill("reach", Arm::A1, reach_goal(grasp(Arm::A1)).set("approach_m", 0.02)),
               10.0);
  });
  s.emplace_back("reach_hits_displaced_cube", [] {
    Rig rig;
    rig.plant.place_cube(model().T_world_cube_home.translation() + Eigen::Vector3d(0, 0.035, 0));
    return run(rig, rig.skill("reach", Arm::A1, reach_goal(grasp(Arm::A1))), 10.0);
  });
  s.emplace_back("reach_hits_in_transit", [] {
    Rig rig;
    rig.plant.place_cube(back(grasp(Arm::A1), 0.08).translation() + Eigen::Vector3d(0, 0.035, 0));
    return run(rig, rig.skill("reach", Arm::A1, reach_goal(grasp(Arm::A1))), 10.0);
  });
  s.emplace_back("reach_touches", [] {
    Rig rig;
    Eigen::Isometry3d goal = grasp(Arm::A1);
    // One jaw tip (at half the open width) lands on the cube's face, a quarter of it in.
    goal.translation().y() +=
        0.5 * model().arms[0].gripper.max_width_m - 0.25 * model().cube_size_m;
    return run(rig, rig.skill("reach", Arm::A1, reach_goal(goal).set("contact_expected", true)),
               10.0);
  });
  s.emplace_back("reach_touches_nothing", [] {
    Rig rig;
    rig.plant.place_cube(Eigen::Vector3d(0, 0.3, 1.2));
    return run(
        rig, rig.skill("reach", Arm::A1, reach_goal(grasp(Arm::A1)).set("contact_expected", true)),
        10.0);
  });
  s.emplace_back("reach_halted", [] {
    Rig rig;
    return run(rig, rig.skill("reach", Arm::A1, reach_goal(grasp(Arm::A1))), 10.0,
               [](skill::Executor& ex) {
                 if (ex.time_s() > 0.3 - 1e-9 && ex.time_s() < 0.3 + 1e-3) ex.request_halt();
               });
  });
  s.emplace_back("grasp_halted", [] {
    Rig rig;
    rig.place(Arm::A1, grasp(Arm::A1));
    return run(rig, rig.skill("grasp", Arm::A1, ParameterSet().set("settle_s", 1.0)), 6.0,
               once_in(":squeeze", [&](skill::Executor& ex) { ex.request_halt(); }));
  });
  s.emplace_back("grasp_and_lift", [] {
    Rig rig;
    rig.place(Arm::A1, grasp(Arm::A1));
    return run(rig, rig.skill("grasp", Arm::A1, ParameterSet().set("lift_m", 0.02)), 6.0);
  });
  s.emplace_back("grasp_no_lift", [] {
    Rig rig;
    rig.place(Arm::A1, grasp(Arm::A1));
    return run(rig, rig.skill("grasp", Arm::A1), 6.0);
  });
  // The squeeze ends by the pads' force: soon where it is there, never where it cannot be.
  for (const double ratio : {0.0, 0.9, 1.0}) {
    s.emplace_back(fmt::format("grasp_settled_by_force_{:g}", ratio), [ratio] {
      Rig rig;
      rig.place(Arm::A1, grasp(Arm::A1));
      return run(rig,
                 rig.skill("grasp", Arm::A1,
                           ParameterSet()
                               .set("settle_s", 0.05)
                               .set("settled_force_ratio", ratio)
                               .set("grip_force_n", 40.0)),
                 8.0);
    });
  }
  s.emplace_back("grasp_nothing", [] {
    Rig rig;
    rig.plant.place_cube(Eigen::Vector3d(0, 0.3, 1.2));
    rig.place(Arm::A1, grasp(Arm::A1));
    return run(rig, rig.skill("grasp", Arm::A1), 6.0);
  });
  s.emplace_back("grasp_knocked_out", [] {
    Rig rig;
    rig.place(Arm::A1, grasp(Arm::A1));
    return run(rig, rig.skill("grasp", Arm::A1, ParameterSet().set("settle_s", 1.0)), 6.0,
               once_in(":squeeze", [&](skill::Executor&) { rig.plant.knock_out(Arm::A1); }));
  });
  s.emplace_back("grasp_slides_out", [] {
    plant::PlantConfig cfg;
    cfg.jaw_friction = 0.01;
    Rig rig(cfg);
    rig.place(Arm::A1, grasp(Arm::A1));
    return run(rig, rig.skill("grasp", Arm::A1, ParameterSet().set("lift_m", 0.04)), 6.0);
  });
  s.emplace_back("grasp_slips", [] {
    Rig rig;
    rig.place(Arm::A1, grasp(Arm::A1));
    return run(
        rig,
        rig.skill("grasp", Arm::A1, ParameterSet().set("lift_m", 0.04).set("grip_force_n", 4.0)),
        6.0);
  });
  // The plant's pads hold the layer by friction only (no V-grooves): jaws eased open cannot push
  // it the last degrees as the MuJoCo cell's do, so its turns settle gripped...
  s.emplace_back("turn", [] { return two_arm({}, ParameterSet().set("click_gap_m", 0.0), 15.0); });
  // ...or ease the jaws only 1.7 degrees short of the goal, where the layer may stay.
  s.emplace_back("turn_eased",
                 [] { return two_arm({}, ParameterSet().set("tolerance_rad", 0.03), 15.0); });
  s.emplace_back("turn_jam_once", [] {
    plant::PlantConfig cfg;
    cfg.jammed_turns = 1;
    return two_arm(cfg, {}, 15.0);
  });
  s.emplace_back("turn_jam_forever", [] {
    plant::PlantConfig cfg;
    cfg.jammed_turns = 1;
    cfg.jam_permanent = true;
    return two_arm(cfg, ParameterSet().set("max_retries", 1L), 15.0);
  });
  s.emplace_back("turn_jam_reseat", [] {
    // Wiggles cannot free this jam: the Turn re-seats its grip (loosen, regrip) and tries again.
    plant::PlantConfig cfg;
    cfg.jammed_turns = 1;
    cfg.jam_permanent = true;
    return two_arm(cfg, ParameterSet().set("max_retries", 0L).set("reseats", 1L), 20.0);
  });
  s.emplace_back("turn_wrong_angle", [] {
    // The rigid turn follows a plan whose start is 0.2 rad off the hand's: it ends 0.2 rad past
    // the goal, and the angle check (on the measured tool) says so.
    const Eigen::Isometry3d planned =
        grasp(Arm::A2) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ());
    return two_arm({},
                   ParameterSet()
                       .set("control", std::string("position"))
                       .set("follow_plan", true)
                       .set("planned_start", planned),
                   15.0);
  });
  // The pads slip off the layer as a gripped turn settles (no click gap; the jaws spring 2.5 mm
  // open and take 0.1 s to be driven again; the other hand still holds the cube): the Turn
  // re-seats its grip and ends turned.
  s.emplace_back("turn_slips_in_settle", [] {
    bool done = false;
    return two_arm({}, ParameterSet().set("reseats", 1L).set("click_gap_m", 0.0), 15.0,
                   [&](Rig& rig, skill::Executor& ex) {
                     if (!done && in_mode(ex, "arm2.turn:settle")) {
                       rig.plant.slip(Arm::A2, 0.0025, 0.1);
                       done = true;
                     }
                   });
  });
  // Torn out of the hand: the re-seat closes on nothing (or there is none left), and the grip is
  // lost for good.
  for (const long reseats : {1L, 0L}) {
    s.emplace_back(reseats > 0 ? "turn_loses_grip" : "turn_loses_grip_no_reseat", [reseats] {
      bool done = false;
      return two_arm({}, ParameterSet().set("reseats", reseats), 15.0,
                     [&](Rig& rig, skill::Executor& ex) {
                       if (!done && in_mode(ex, "arm2.turn:rotate")) {
                         rig.plant.knock_out(Arm::A2);
                         done = true;
                       }
                     });
    });
  }
  // Knocked out of the eased jaws before they close again on the clicked layer.
  s.emplace_back("turn_loses_layer_eased", [] {
    bool done = false;
    return two_arm({}, {}, 15.0, [&](Rig& rig, skill::Executor& ex) {
      if (!done && in_mode(ex, "arm2.turn:grip_again")) {
        rig.plant.knock_out(Arm::A2);
        done = true;
      }
    });
  });
  s.emplace_back("turn_halted", [] {
    bool done = false;
    double t_rotate = -1;
    return two_arm({}, {}, 15.0, [&](Rig&, skill::Executor& ex) {
      if (t_rotate < 0 && in_mode(ex, "arm2.turn:rotate")) t_rotate = ex.time_s();
      if (!done && t_rotate >= 0 && ex.time_s() > t_rotate + 0.5) {
        ex.request_halt();
        done = true;
      }
    });
  });
  // Both hands lift the cube off its support and set it down again, the holder (arm1) leading.
  // `follow`: arm2 lifts compliant with the same move; otherwise it holds still, stiff.
  for (const bool follow : {true, false}) {
    s.emplace_back(follow ? "lift_with_both_hands" : "lift_against_a_stiff_hand", [follow] {
      plant::PlantConfig cfg;
      cfg.table_height_m = model().T_world_cube_home.translation().z() - 0.5 * model().cube_size_m;
      Rig rig(cfg);
      rig.place(Arm::A1, grasp(Arm::A1));
      rig.place(Arm::A2, grasp(Arm::A2));
      const auto lift = [&](Arm arm, double h, bool compliant, bool place) {
        return rig.skill(
            "lift", arm,
            ParameterSet().set("height_m", h).set("compliant", compliant).set("place", place));
      };
      auto task = skill::parallel_phases(
          "lift_task", {{rig.skill("grasp", Arm::A1),
                         rig.skill("grasp", Arm::A2, ParameterSet().set("compliant", true))},
                        {lift(Arm::A1, 0.015, false, false),
                         follow ? lift(Arm::A2, 0.015, true, false) : nullptr},
                        {lift(Arm::A1, -0.017, false, true),
                         follow ? lift(Arm::A2, -0.017, true, false) : nullptr}});
      return run(rig, task, 12.0);
    });
  }
  s.emplace_back("grasp_then_release", [] {
    Rig rig;
    rig.place(Arm::A1, grasp(Arm::A1));
    auto task = skill::sequence("pick_and_let_go",
                                {rig.skill("grasp", Arm::A1), rig.skill("release", Arm::A1)});
    return run(rig, task, 10.0);
  });
  s.emplace_back("grasp_then_release_fast", [] {
    Rig rig;
    rig.place(Arm::A1, grasp(Arm::A1));
    auto task = skill::sequence(
        "pick_and_let_go", {rig.skill("grasp", Arm::A1),
                            rig.skill("release", Arm::A1, ParameterSet().set("open_fast", true))});
    return run(rig, task, 10.0);
  });
  s.emplace_back("release_stuck", [] {
    plant::PlantConfig cfg;
    cfg.gripper_stuck = {true, false};
    Rig rig(cfg);
    rig.place(Arm::A1, grasp(Arm::A1));
    auto task = skill::sequence("pick_and_let_go",
                                {rig.skill("grasp", Arm::A1), rig.skill("release", Arm::A1)});
    return run(rig, task, 10.0);
  });
  return s;
}

ScenarioResult run_scenario(const std::string& name) {
  for (auto& [n, f] : all_scenarios()) {
    if (n == name) return f();
  }
  throw std::invalid_argument("no scenario " + name);
}

}  // namespace bimanip::skill::library::testing
