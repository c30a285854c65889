// Localize: capture the `camera` parameter's camera (default global), ask the cube localizer,
// retry a few times; writes cube/pose. Failure edge: nothing found.
#include <fmt/format.h>

#include "bimanip/skill/library/skill_definition.hpp"

namespace bimanip::skill::library {

using skill::Guard;
using skill::ModeKind;
using skill::SignalOrigin;

SkillDefinition localize_skill() {
  SkillDefinition d;
  d.name = "localize";
  d.description = "find the cube in a camera image and estimate its pose (writes cube/pose)";
  d.schema = [] {
    ParameterSchema s("localize");
    s.choice("camera", {"global", "arm1_eye", "arm2_eye"}, std::string("global"),
             "camera to capture")
        .real("min_confidence", "", 0.5, 0.0, 1.0, "detections below this are ignored")
        .integer("attempts", 3, 1, 20, "captures before giving up")
        .real("retry_delay_s", "s", 0.1, 0.0, 5.0, "wait between captures");
    return s;
  };
  d.build = [schema = d.schema](CellIo& io, Arm, const ParameterSet& given) {
    const ParameterSet p = schema().validate(given);
    auto& sp = *io.space();
    const auto found = sp.declare<bool>("localize/found", "", SignalOrigin::Internal,
                                        "last capture found the cube");
    const auto confidence = sp.declare<double>("localize/confidence", "", SignalOrigin::Internal);
    const auto attempts = sp.declare<double>("localize/attempts", "", SignalOrigin::Internal);
    const auto cube = io.cube_pose();
    const std::string camera = p.choice("camera");
    const double min_conf = p.real("min_confidence");
    auto a =
        std::make_shared<Automaton>("localize", io.space(), "find the cube and estimate its pose");
    a->mode("begin", "reset the attempt count")
        .mode("capture", "capture an image and run the localizer")
        .mode("wait", "wait before the next capture")
        .terminal("located", ModeKind::Success)
        .terminal("nothing_found", ModeKind::Failure);
    CellIo* iop = &io;
    a->flow("capture", {fmt::format("capture '{}' once on entry, locate the cube", camera),
                        {found, confidence, attempts, cube},
                        [=](skill::FlowContext& c) {
                          if (!c.entered) return;
                          c.x.set(attempts, c.x.get(attempts) + 1);
                          if (!iop->localizer())
                            throw std::logic_error("localize: the cell has no cube localizer");
                          effector::CameraInfo info;
                          const effector::Image img = iop->capture(camera, &info);
                          const auto det = iop->localizer()->locate(img, info, std::nullopt);
                          c.x.set(found, det.has_value());
                          c.x.set(confidence, det ? det->confidence : 0.0);
                          if (det) c.x.set(cube, det->T_world_cube);
                        }});
    a->edge("begin", "capture", Guard::always("start"),
            skill::Reset{"attempts := 0, found := false", {attempts, found}, [=](skill::State& x) {
                           x.set(attempts, 0.0);
                           x.set(found, false);
                         }});
    const Guard seen =
        (Guard::is_true("found", found) && Guard::above("confident", confidence, min_conf - 1e-12))
            .named("cube_found");
    const Guard captured = Guard::after("captured", 1e-6);
    a->edge("capture", "located", (captured && seen).named("cube_found"));
    a->edge(
        "capture", "wait",
        (captured && !seen && Guard::below("attempts_left", attempts, p.integer("attempts") - 0.5))
            .named("retry"));
    a->edge("capture", "nothing_found", (captured && !seen).named("nothing_found"));
    a->edge("wait", "capture", Guard::after("waited", p.real("retry_delay_s")),
            skill::Reset{"found := false", {found}, [=](skill::State& x) { x.set(found, false); }});
    a->initial("begin");
    return a;
  };
  d.example = [](const robot::CellModel&, Arm) { return ParameterSet(); };
  return d;
}

}  // namespace bimanip::skill::library
