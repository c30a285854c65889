#pragma once
// A plan for people and for programs: JSON (schema in docs/plan-schema.md) and a readable table.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bimanip/task/skill_plan.hpp"

namespace bimanip::task {

// Singmaster notation of face turns ("R U2 F'").
std::string turns_to_string(const std::vector<cube::FaceTurn>& turns);

nlohmann::json plan_to_json(const PlanningCell& cell, const ManipulationPlan& plan,
                            const std::vector<SkillStep>& steps);

// The summary lines and one row per skill.
std::string plan_table(const PlanningCell& cell, const ManipulationPlan& plan,
                       const std::vector<SkillStep>& steps);

}  // namespace bimanip::task
