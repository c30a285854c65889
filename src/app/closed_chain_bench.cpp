#include "app/closed_chain_bench.hpp"

#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "app/line_plot.hpp"
#include "bimanip/common/clock.hpp"
#include "bimanip/sim/sim_cell.hpp"

namespace bimanip::app {
namespace {

using effector::Arm;
using skill::library::FaceTurnPhase;

// The R turn at home: arm1 holds L and M from -x (f2), arm2 grips R from +x (f1), clockwise
// seen from outside R.
skill::library::FaceTurnRequest r_turn(const robot::CellModel& model,
                                       skill::library::TurnControl control) {
  const Eigen::Isometry3d& T = model.T_world_cube_home;
  skill::library::FaceTurnRequest r;
  r.turner = Arm::A2;
  r.holder = skill::library::flat_grasp(model, T, robot::GraspType::F2, Eigen::Vector3d::UnitX(),
                                        Eigen::Vector3d::UnitY());
  r.turner_grasp = skill::library::flat_grasp(model, T, robot::GraspType::F1,
                                              -Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY());
  r.axis_world = T.linear() * Eigen::Vector3d::UnitX();
  r.angle_rad = -std::numbers::pi / 2;
  r.control = control;
  return r;
}

// Each arm starts 9 cm back from its grasp along its approach axis (IK on the model's bases).
void place_arms(sim::SimCell& cell, skill::library::CellIo& io,
                const skill::library::FaceTurnRequest& r) {
  for (Arm a : effector::kArms) {
    const skill::library::HandGrasp& g = a == r.turner ? r.turner_grasp : r.holder;
    const Eigen::Isometry3d pre = g.T_world_tool * Eigen::Translation3d(0, 0, -0.09);
    robot::IkFailure failure{};
    const auto q = io.controller(a).kinematics().inverse_nearest(
        io.T_world_base(a).inverse() * pre, effector::JointVector::Zero(), &failure);
    if (!q) {
      throw std::runtime_error(std::string(effector::name(a)) +
                               " cannot reach its start pose: " + failure.message);
    }
    cell.set_joint_positions(a, *q);
  }
  // Settle at rest so that CellIo's F/T tare sees the steady gripper weight.
  for (int i = 0; i < 50; ++i) cell.step();
}

void write_csv_header(std::ofstream& out, const std::string& path, const char* header) {
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << header << '\n';
}

std::string sweep_plot(const robot::CellModel& model, const sim::SimConfig& config, BaseAxis axis,
                       const std::filesystem::path& dir, std::vector<std::string>& files) {
  PlotSeries pos{"position", {200, 40, 40}, {}, {}, true};
  PlotSeries pf{"position-force", {30, 90, 200}, {}, {}, true};
  const std::string csv = (dir / "calibration_sweep.csv").string();
  std::ofstream out(csv);
  write_csv_header(out, csv,
                   "error_mm,error_deg,position_peak_force_n,position_completed,"
                   "position_force_peak_force_n,position_force_completed");
  for (int i = 0; i <= 10; ++i) {
    const double mm = 0.5 * i, deg = 0.25 * mm;
    const ChainError e{-mm, deg, axis};
    const ClosedChainRun p =
        run_closed_chain(model, config, e, skill::library::TurnControl::Position);
    const ClosedChainRun f =
        run_closed_chain(model, config, e, skill::library::TurnControl::PositionForce);
    pos.x.push_back(mm);
    pos.y.push_back(p.closed.peak_force_n);
    pf.x.push_back(mm);
    pf.y.push_back(f.closed.peak_force_n);
    out << (mm > 0 ? -mm : 0.0) << ',' << deg << ',' << p.closed.peak_force_n << ',' << p.completed
        << ',' << f.closed.peak_force_n << ',' << f.completed << '\n';
  }
  files.push_back(csv);
  LinePlot plot;
  plot.title = "R turn, both hands closed: peak internal wrist force vs arm2 base error";
  plot.x_label =
      "base error, mm along -x (and 0.25 deg " + std::string(to_string(axis)) + " per mm)";
  plot.y_label = "peak |F|, N";
  plot.series = {pos, pf};
  plot.level = 20.0;
  plot.level_label = "20 N target";
  std::string png = (dir / "calibration_sweep.png").string();
  write_png(png, {plot});
  return png;
}

Rgb phase_colour(FaceTurnPhase p) {
  switch (p) {
    case FaceTurnPhase::Approach:
      return {235, 235, 235};
    case FaceTurnPhase::Grasp:
      return {220, 235, 250};
    case FaceTurnPhase::Turn:
      return {250, 235, 215};
    case FaceTurnPhase::Release:
      return {225, 245, 225};
  }
  return {255, 255, 255};
}

// One band per run of equal phases.
std::vector<PlotBand> phase_bands(const std::vector<skill::library::FaceTurnSample>& samples) {
  std::vector<PlotBand> bands;
  for (const auto& s : samples) {
    if (bands.empty() || bands.back().label != skill::library::to_string(s.phase))
      bands.push_back(
          {s.t_s, s.t_s, std::string(skill::library::to_string(s.phase)), phase_colour(s.phase)});
    bands.back().x1 = s.t_s;
  }
  return bands;
}

std::string wrench_plot(const robot::CellModel& model, sim::SimConfig config, BaseAxis angle_axis,
                        const std::filesystem::path& dir, std::vector<std::string>& files) {
  config.cube.jammed_turns = 1;  // the turn's first start jams (Fig. 6)
  ChainError error;
  error.angle_axis = angle_axis;
  const ClosedChainRun run =
      run_closed_chain(model, config, error, skill::library::TurnControl::PositionForce);
  const auto& samples = run.result.samples;
  const std::string csv = (dir / "turn_wrench.csv").string();
  std::ofstream out(csv);
  write_csv_header(out, csv, "t_s,phase,fx_n,fy_n,fz_n,tx_nm,ty_nm,tz_nm");
  const char* axis[3] = {"x", "y", "z"};
  const Rgb colours[3] = {{200, 40, 40}, {40, 150, 40}, {30, 90, 200}};
  LinePlot force, torque;
  force.title = "arm2 wrist force: R turn, jammed start, -2 mm / 0.5 deg " +
                std::string(to_string(angle_axis)) +
                "; layer turned: " + (run.completed ? "yes" : "no");
  force.y_label = "F, N (tool frame)";
  torque.title = "arm2 (turner) wrist torque";
  torque.y_label = "T, N m (tool frame)";
  torque.x_label = force.x_label = "time, s";
  for (int k = 0; k < 3; ++k) {
    force.series.push_back({std::string("F") + axis[k], colours[k], {}, {}, false});
    torque.series.push_back({std::string("T") + axis[k], colours[k], {}, {}, false});
  }
  const int a = index(Arm::A2);
  for (const auto& s : samples) {
    const effector::Wrench& w = s.applied[a];
    for (int k = 0; k < 3; ++k) {
      force.series[k].x.push_back(s.t_s);
      force.series[k].y.push_back(w.force[k]);
      torque.series[k].x.push_back(s.t_s);
      torque.series[k].y.push_back(w.torque[k]);
    }
    out << s.t_s << ',' << skill::library::to_string(s.phase) << ',' << w.force.x() << ','
        << w.force.y() << ',' << w.force.z() << ',' << w.torque.x() << ',' << w.torque.y() << ','
        << w.torque.z() << '\n';
  }
  files.push_back(csv);
  force.bands = torque.bands = phase_bands(samples);
  std::string png = (dir / "turn_wrench.png").string();
  write_png(png, {force, torque});
  return png;
}

}  // namespace

ClosedChainRun run_closed_chain(const robot::CellModel& model, sim::SimConfig config,
                                const ChainError& error, skill::library::TurnControl control) {
  config.faults.base_error.arm = Arm::A2;
  config.faults.base_error.position_m = Eigen::Vector3d(error.position_mm / 1000, 0, 0);
  config.faults.base_error.rpy_rad = Eigen::Vector3d::Zero();
  config.faults.base_error.rpy_rad[static_cast<int>(error.angle_axis)] =
      error.angle_deg * std::numbers::pi / 180;
  // Flat pads, as the face grasps of the issue-6 experiment need (the V-grooves take edges).
  robot::CellModel flat = model;
  for (auto& arm : flat.arms) arm.gripper.groove_face_m = 0.0;
  sim::SimCell cell(flat, config);
  skill::library::CellIoConfig io_config;
  // The gripper hangs below the sensor with its centre of mass about 12 cm down the tool axis.
  io_config.controller.payload = {cell.gripper_mass_kg(), Eigen::Vector3d(0, 0, 0.12)};
  skill::library::CellIo io(cell, model, io_config);
  const skill::library::FaceTurnRequest request = r_turn(model, control);
  place_arms(cell, io, request);
  const sim::CubeTruth before = cell.cube_truth();
  ClosedChainRun run;
  const double t0 = cell.time_s(), cpu0 = common::thread_cpu_s();
  run.result = skill::library::turn_face(io, request);
  run.cpu_s = common::thread_cpu_s() - cpu0;
  run.sim_s = cell.time_s() - t0;
  cube::CubieCube expected = before.state;
  cube::apply_face_turn(expected, cube::Face::R, 1);
  const sim::CubeTruth after = cell.cube_truth();
  run.completed = run.result.status == skill::Status::Succeeded && after.state == expected &&
                  after.completed_quarter_turns == before.completed_quarter_turns + 1;
  run.closed = run.result.stats({FaceTurnPhase::Grasp, FaceTurnPhase::Turn});
  run.jams = after.jams - before.jams;
  return run;
}

std::string_view to_string(BaseAxis axis) {
  switch (axis) {
    case BaseAxis::Roll:
      return "roll";
    case BaseAxis::Pitch:
      return "pitch";
    case BaseAxis::Yaw:
      return "yaw";
  }
  return "?";
}

BaseAxis parse_base_axis(const std::string& name) {
  for (BaseAxis a : {BaseAxis::Roll, BaseAxis::Pitch, BaseAxis::Yaw}) {
    if (name == to_string(a)) return a;
  }
  throw std::invalid_argument("base error axis '" + name + "': expected roll, pitch or yaw");
}

std::string_view chain_effect(BaseAxis axis) {
  switch (axis) {
    case BaseAxis::Roll:
      return "roll moves the cube 21 mm/deg along the jaws' closing axis (the force-limited jaws "
             "float along it) and turns the turner about the turning axis: little chain load";
    case BaseAxis::Pitch:
      return "pitch moves the cube 18 mm/deg vertically, across the jaws in the pads' plane, and "
             "21 mm/deg along the turner's approach: only the pads' friction can carry it, so a "
             "rigid chain loads up";
    case BaseAxis::Yaw:
      return "yaw moves the cube 18 mm/deg along the jaws' closing axis, which the "
             "force-limited jaws absorb by floating: little chain load";
  }
  return "?";
}

std::vector<std::string> write_closed_chain_plots(const robot::CellModel& model,
                                                  const sim::SimConfig& config, BaseAxis angle_axis,
                                                  const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error("cannot create the plot directory '" + dir + "': " + ec.message());
  std::vector<std::string> files;
  files.push_back(sweep_plot(model, config, angle_axis, dir, files));
  files.push_back(wrench_plot(model, config, angle_axis, dir, files));
  return files;
}

}  // namespace bimanip::app
