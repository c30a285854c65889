#include "app/closed_chain_bench.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "app/gnuplot.hpp"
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
    out << (mm > 0 ? -mm : 0.0) << ',' << deg << ',' << p.closed.peak_force_n << ',' << p.completed
        << ',' << f.closed.peak_force_n << ',' << f.completed << '\n';
  }
  out.close();
  files.push_back(csv);
  const std::string script = (dir / "calibration_sweep.gp").string();
  run_gnuplot(script,
              gnuplot_png_header("calibration_sweep.png", 900, 360) +
                  "set datafile separator ','\nset datafile columnheaders\n"
                  "set title 'R turn, both hands closed: peak internal wrist force vs arm2 base "
                  "error'\n"
                  "set xlabel 'base error, mm along -x (and 0.25 deg " +
                  std::string(to_string(axis)) +
                  " per mm)'\nset ylabel 'peak |F|, N'\nset yrange [0:*]\n"
                  "plot 'calibration_sweep.csv' using (-$1):3 with linespoints pt 7 lw 2 "
                  "lc rgb '#c82828' title 'position', \\\n"
                  "  '' using (-$1):5 with linespoints pt 7 lw 2 lc rgb '#1e5ac8' "
                  "title 'position-force', \\\n"
                  "  20 with lines dt 2 lc rgb '#555555' title '20 N target'\n");
  files.push_back(script);
  return (dir / "calibration_sweep.png").string();
}

const char* phase_colour(FaceTurnPhase p) {
  switch (p) {
    case FaceTurnPhase::Approach:
      return "#ebebeb";
    case FaceTurnPhase::Grasp:
      return "#dcebfa";
    case FaceTurnPhase::Turn:
      return "#fad7b4";
    case FaceTurnPhase::Release:
      return "#e1f5e1";
  }
  return "#ffffff";
}

// One shaded band per run of equal phases, named at its top (gnuplot objects and labels).
std::string phase_bands(const std::vector<skill::library::FaceTurnSample>& samples) {
  std::string out;
  int n = 0;
  for (std::size_t i = 0; i < samples.size();) {
    std::size_t j = i;
    while (j + 1 < samples.size() && samples[j + 1].phase == samples[i].phase) ++j;
    const double t0 = samples[i].t_s, t1 = samples[j].t_s;
    ++n;
    out += fmt::format(
        "set object {} rect from {}, graph 0 to {}, graph 1 fc rgb '{}' fs solid noborder behind\n"
        "set label {} '{}' at {}, graph 0.96 center tc rgb '#666666'\n",
        n, t0, t1, phase_colour(samples[i].phase), n, skill::library::to_string(samples[i].phase),
        0.5 * (t0 + t1));
    i = j + 1;
  }
  return out;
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
  const int a = index(Arm::A2);
  for (const auto& s : samples) {
    const effector::Wrench& w = s.applied[a];
    out << s.t_s << ',' << skill::library::to_string(s.phase) << ',' << w.force.x() << ','
        << w.force.y() << ',' << w.force.z() << ',' << w.torque.x() << ',' << w.torque.y() << ','
        << w.torque.z() << '\n';
  }
  out.close();
  files.push_back(csv);
  // Two panels over the same time axis: the force, then the torque, x y z in one colour each.
  const auto panel = [](int first_column, const char* symbol) {
    std::string p = "plot ";
    const char* axes[3] = {"x", "y", "z"};
    const char* colours[3] = {"#c82828", "#289628", "#1e5ac8"};
    for (int k = 0; k < 3; ++k)
      p += fmt::format("{}'turn_wrench.csv' using 1:{} with lines lw 1.5 lc rgb '{}' title '{}{}'",
                       k == 0 ? "" : ", \\\n  ", first_column + k, colours[k], symbol, axes[k]);
    return p + "\n";
  };
  const std::string script = (dir / "turn_wrench.gp").string();
  run_gnuplot(script,
              gnuplot_png_header("turn_wrench.png", 900, 720) +
                  "set datafile separator ','\nset datafile columnheaders\n"
                  "set key bottom right\n" +
                  phase_bands(samples) + "set multiplot layout 2,1\n" +
                  fmt::format("set title 'arm2 wrist force: R turn, jammed start, -2 mm / 0.5 deg "
                              "{}; layer turned: {}'\n",
                              to_string(angle_axis), run.completed ? "yes" : "no") +
                  "set xlabel 'time, s'\nset ylabel 'F, N (tool frame)'\n" + panel(3, "F") +
                  "set title 'arm2 (turner) wrist torque'\nset ylabel 'T, N m (tool frame)'\n" +
                  panel(6, "T") + "unset multiplot\n");
  files.push_back(script);
  return (dir / "turn_wrench.png").string();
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
  check_gnuplot();  // before the sweep's 22 runs
  std::vector<std::string> files;
  files.push_back(sweep_plot(model, config, angle_axis, dir, files));
  files.push_back(wrench_plot(model, config, angle_axis, dir, files));
  return files;
}

}  // namespace bimanip::app
