#include "bimanip/sim/planning_scene.hpp"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "bimanip/robot/arm_kinematics.hpp"
#include "sim/mjcf_compile.hpp"
#include "sim/mjcf_generator.hpp"
#include "sim/mjcf_names.hpp"

namespace bimanip::sim {
namespace {

using effector::Arm;
using effector::kArmDof;

// Collision bits of the planning copy: arms touch everything, static geoms and the cube only
// arms (the cube resting on its post is no collision).
constexpr int kArmBit = 8;
constexpr int kStaticBit = 4;
constexpr int kCubeBit = 1;

enum class Group { World, Arm1, Arm2, Cube };

// The box obstacles, appended to the world body of the generated MJCF.
std::string with_boxes(std::string xml, const std::vector<ObstacleBox>& boxes) {
  std::string geoms;
  for (const ObstacleBox& b : boxes) {
    const Eigen::Quaterniond q(b.T_world_box.linear());
    const Eigen::Vector3d p = b.T_world_box.translation();
    const Eigen::Vector3d h = b.half_extents_m;
    geoms += fmt::format(
        "<geom name=\"{}\" type=\"box\" size=\"{} {} {}\" pos=\"{} {} {}\" quat=\"{} {} {} {}\" "
        "contype=\"0\" conaffinity=\"0\"/>\n",
        b.name, h.x(), h.y(), h.z(), p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z());
  }
  const std::size_t at = xml.find("<worldbody>");
  if (at == std::string::npos) throw std::logic_error("generated MJCF has no <worldbody>");
  xml.insert(at + std::string("<worldbody>").size(), "\n" + geoms);
  return xml;
}

// Every box geom as a convex mesh of its eight corners: MuJoCo's box-box collider reports
// spurious deep contacts at some edge-on poses (the palm 5 mm from the cube, then "-15 mm" for
// 0.3 mm of travel), while meshes go through its general convex collider.
std::string boxes_as_meshes(std::string xml) {
  std::string assets = "<asset>\n";
  int n = 0;
  std::size_t at = 0;
  while ((at = xml.find("<geom ", at)) != std::string::npos) {
    const std::size_t end = xml.find('>', at);
    std::string tag = xml.substr(at, end - at);
    const std::size_t type = tag.find("type=\"box\"");
    const std::size_t size = tag.find("size=\"");
    if (type == std::string::npos || size == std::string::npos) {
      at = end;
      continue;
    }
    const std::size_t size_end = tag.find('"', size + 6);
    std::istringstream half(tag.substr(size + 6, size_end - size - 6));
    double hx = 0, hy = 0, hz = 0;
    half >> hx >> hy >> hz;
    const std::string mesh = fmt::format("planning_box{}", n++);
    assets += fmt::format("<mesh name=\"{}\" vertex=\"", mesh);
    for (int c = 0; c < 8; ++c)
      assets += fmt::format("{} {} {} ", c & 1 ? hx : -hx, c & 2 ? hy : -hy, c & 4 ? hz : -hz);
    assets += "\"/>\n";
    tag.replace(type, std::string("type=\"box\"").size(), "type=\"mesh\" mesh=\"" + mesh + "\"");
    xml.replace(at, end - at, tag);
    at += tag.size();
  }
  assets += "</asset>\n";
  const std::size_t root = xml.find('>', xml.find("<mujoco"));
  xml.insert(root + 1, "\n" + assets);
  return xml;
}

}  // namespace

struct PlanningScene::Mujoco {
  ModelPtr m;
  DataPtr d;
  std::array<std::array<int, kArmDof>, 2> qpos{};
  std::array<std::array<int, 2>, 2> jaw_qpos{};
  int cube_qpos = -1;
  int pedestal = -1;                      // the post's geom: a held cube may be allowed to touch it
  std::vector<Group> group;               // per geom
  std::set<std::pair<int, int>> allowed;  // geom pairs (low, high) of one arm that always touch
  std::array<std::vector<int>, 2> bodies;  // per arm, for moving_points
  std::array<int, 2> tool_site{};
  std::vector<robot::ArmKinematics> kin;  // per arm: where an attached cube is
  std::set<int> boxes;                    // the obstacle boxes' geoms
  // The table's top, a plane as in the simulated cell, which there meets the cube and the
  // grippers but not the links (they meet its box, the table as it stands).
  int table_plane = -1;
  std::set<int> links;

  [[nodiscard]] bool is_box(int geom) const { return boxes.count(geom) > 0; }

  // Puts one arm's joints into the scratch state (kinematics not run).
  void set_arm(Arm a, const effector::JointVector& q) {
    const auto i = static_cast<std::size_t>(index(a));
    for (int j = 0; j < kArmDof; ++j) d->qpos[qpos[i][static_cast<std::size_t>(j)]] = q[j];
  }
};

PlanningScene::PlanningScene(const robot::CellModel& model, PlanningSceneOptions options)
    : model_(model), options_(std::move(options)), mj_(std::make_unique<Mujoco>()) {
  SimConfig nominal;  // the model as the controller knows it: no faults
  // The table twice: the simulated cell's plane (for the cube and the grippers, which meet it
  // wherever they go down to it, as in the cell) and its box (for every part of the arms).
  nominal.table = options_.table;
  std::vector<ObstacleBox> world_boxes = options_.boxes;
  if (options_.table) {
    world_boxes.push_back(*options_.table);
    world_boxes.back().name = std::string(names::kTable) + "_box";
  }
  const std::string xml = boxes_as_meshes(with_boxes(generate_mjcf(model_, nominal), world_boxes));
  mj_->m = compile_mjcf(xml, "the planning scene's MJCF");
  mjModel* m = mj_->m.get();
  mj_->d.reset(mj_makeData(m));
  for (const Arm a : {Arm::A1, Arm::A2}) mj_->kin.emplace_back(model_.arms[index(a)]);

  // Which group each geom belongs to: the subtree of an arm's base, of the cube, or the world.
  const auto root_group = [&](int body) {
    for (int b = body; b > 0; b = m->body_parentid[b]) {
      const std::string n = mj_id2name(m, mjOBJ_BODY, b) ? mj_id2name(m, mjOBJ_BODY, b) : "";
      if (n == names::base(Arm::A1)) return Group::Arm1;
      if (n == names::base(Arm::A2)) return Group::Arm2;
      if (n == names::kCube) return Group::Cube;
    }
    return Group::World;
  };
  mj_->group.resize(static_cast<std::size_t>(m->ngeom));
  for (int g = 0; g < m->ngeom; ++g) {
    const Group grp = root_group(m->geom_bodyid[g]);
    mj_->group[static_cast<std::size_t>(g)] = grp;
    const bool collided_in_sim = m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0;
    switch (grp) {
      case Group::Arm1:
      case Group::Arm2:
        m->geom_contype[g] = kArmBit;
        m->geom_conaffinity[g] = kArmBit | kStaticBit | kCubeBit;
        break;
      case Group::World:  // the table, the post, the boxes
        m->geom_contype[g] = kStaticBit;
        m->geom_conaffinity[g] = kArmBit;
        break;
      case Group::Cube:  // its collision boxes; the skin (cubies, stickers) lies on them
        m->geom_contype[g] = collided_in_sim ? kCubeBit : 0;
        m->geom_conaffinity[g] = 0;
        break;
    }
    m->geom_margin[g] = options_.padding_m + options_.max_extra_padding_m;
  }
  for (const Arm a : {Arm::A1, Arm::A2}) {
    const auto i = static_cast<std::size_t>(index(a));
    for (int j = 0; j < kArmDof; ++j) {
      const int joint = mj_name2id(m, mjOBJ_JOINT, names::joint(a, j).c_str());
      if (joint < 0) throw std::logic_error("planning MJCF has no joint " + names::joint(a, j));
      mj_->qpos[i][static_cast<std::size_t>(j)] = m->jnt_qposadr[joint];
      mj_->bodies[i].push_back(m->jnt_bodyid[joint]);
    }
    for (int k = 0; k < 2; ++k) {
      const int joint = mj_name2id(m, mjOBJ_JOINT, names::jaw(a, k).c_str());
      mj_->jaw_qpos[i][static_cast<std::size_t>(k)] = joint >= 0 ? m->jnt_qposadr[joint] : -1;
    }
    mj_->tool_site[i] = mj_name2id(m, mjOBJ_SITE, names::tool_site(a).c_str());
  }
  const int free = mj_name2id(m, mjOBJ_JOINT, names::kCubeFree);
  mj_->cube_qpos = free >= 0 ? m->jnt_qposadr[free] : -1;
  mj_->pedestal = mj_name2id(m, mjOBJ_GEOM, names::kPedestal);
  mj_->table_plane = options_.table ? mj_name2id(m, mjOBJ_GEOM, names::kTable) : -1;
  for (int g = 0; g < m->ngeom; ++g) {  // the links' geoms, on their bodies ("arm1_link3")
    const char* body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
    if (body != nullptr && std::string_view(body).find("_link") != std::string_view::npos)
      mj_->links.insert(g);
  }
  for (const ObstacleBox& b : options_.boxes)
    mj_->boxes.insert(mj_name2id(m, mjOBJ_GEOM, b.name.c_str()));
  for (int i = 0; i < m->nq; ++i) mj_->d->qpos[i] = m->qpos0[i];
  for (const Arm a : {Arm::A1, Arm::A2}) set_jaw_width(a, options_.jaw_width_m);
  set_cube_pose(model_.T_world_cube_home);

  // One arm's pairs that touch in its zero pose or in nearly every random pose are allowed.
  std::map<std::pair<int, int>, int> touching;
  std::mt19937_64 rng(1);
  const auto self_pairs = [&](Arm a, const effector::JointVector& q) {
    mj_->set_arm(a, q);
    mj_kinematics(m, mj_->d.get());
    mj_collision(m, mj_->d.get());
    // The arm's own pairs, and its pairs with the world (its column stands on the floor).
    std::set<std::pair<int, int>> self, world;
    const Group own = a == Arm::A1 ? Group::Arm1 : Group::Arm2;
    for (int c = 0; c < mj_->d->ncon; ++c) {
      const mjContact& con = mj_->d->contact[c];
      const Group g1 = mj_->group[static_cast<std::size_t>(con.geom1)];
      const Group g2 = mj_->group[static_cast<std::size_t>(con.geom2)];
      const std::pair<int, int> p(std::min(con.geom1, con.geom2), std::max(con.geom1, con.geom2));
      if (g1 == own && g2 == own) self.insert(p);
      if ((g1 == own && g2 == Group::World) || (g1 == Group::World && g2 == own)) world.insert(p);
    }
    self.insert(world.begin(), world.end());
    return std::pair{self, world};
  };
  for (const Arm a : {Arm::A1, Arm::A2}) {
    const robot::ArmModel& am = model_.arms[index(a)];
    // In the zero pose, an arm's own pairs are adjacent parts; its pairs with the world count
    // only if they touch in nearly every pose, as below.
    auto [zero, zero_world] = self_pairs(a, effector::JointVector::Zero());
    for (const auto& p : zero)
      if (zero_world.count(p) == 0) mj_->allowed.insert(p);
    for (int s = 0; s < options_.allowed_pair_samples; ++s) {
      effector::JointVector q;
      for (int j = 0; j < kArmDof; ++j)
        q[j] = std::uniform_real_distribution<double>(am.joints[j].lower_rad,
                                                      am.joints[j].upper_rad)(rng);
      for (const auto& p : self_pairs(a, q).first) ++touching[p];
    }
  }
  for (const auto& [p, n] : touching)
    if (n >= 0.95 * options_.allowed_pair_samples) mj_->allowed.insert(p);
}

PlanningScene::~PlanningScene() = default;

int PlanningScene::allowed_pairs() const { return static_cast<int>(mj_->allowed.size()); }

void PlanningScene::set_joint_positions(Arm arm, const effector::JointVector& q) {
  q_[static_cast<std::size_t>(index(arm))] = q;
}

const effector::JointVector& PlanningScene::joint_positions(Arm arm) const {
  return q_[static_cast<std::size_t>(index(arm))];
}

void PlanningScene::set_jaw_width(Arm arm, double width_m) {
  for (const int adr : mj_->jaw_qpos[static_cast<std::size_t>(index(arm))])
    if (adr >= 0) mj_->d->qpos[adr] = width_m / 2;
}

void PlanningScene::attach_cube(Arm holder, const Eigen::Isometry3d& T_tool_cube, bool meets_post) {
  attached_ = Attached{holder, T_tool_cube};
  set_world_meets_cube(true, meets_post);
}

void PlanningScene::detach_cube() {
  attached_.reset();
  set_world_meets_cube(false, false);
}

void PlanningScene::set_world_meets_cube(bool on, bool post_too) {
  mjModel* m = mj_->m.get();
  for (int g = 0; g < m->ngeom; ++g) {
    if (mj_->group[static_cast<std::size_t>(g)] != Group::World) continue;
    const bool meets = on && (post_too || g != mj_->pedestal);
    m->geom_conaffinity[g] = meets ? (kArmBit | kCubeBit) : kArmBit;
  }
}

void PlanningScene::set_cube_pose(const Eigen::Isometry3d& T) {
  if (mj_->cube_qpos < 0) return;
  mjtNum* q = mj_->d->qpos + mj_->cube_qpos;
  const Eigen::Quaterniond r(T.linear());
  q[0] = T.translation().x();
  q[1] = T.translation().y();
  q[2] = T.translation().z();
  q[3] = r.w();
  q[4] = r.x();
  q[5] = r.y();
  q[6] = r.z();
}

std::optional<Collision> PlanningScene::collision(Arm arm, const effector::JointVector& q,
                                                  double extra_m) {
  const double padding =
      options_.padding_m + std::clamp(extra_m, -options_.padding_m, options_.max_extra_padding_m);
  ++checks_;
  mjModel* m = mj_->m.get();
  mjData* d = mj_->d.get();
  for (const Arm a : {Arm::A1, Arm::A2})
    mj_->set_arm(a, a == arm ? q : q_[static_cast<std::size_t>(index(a))]);
  if (attached_) {
    const Arm h = attached_->holder;
    const effector::JointVector& qh = h == arm ? q : q_[static_cast<std::size_t>(index(h))];
    set_cube_pose(model_.T_world_base[index(h)] *
                  mj_->kin[static_cast<std::size_t>(index(h))].T_base_tool(qh) *
                  attached_->T_tool_cube);
  }
  mj_kinematics(m, d);
  mj_collision(m, d);
  const Group holder = !attached_                     ? Group::World
                       : attached_->holder == Arm::A1 ? Group::Arm1
                                                      : Group::Arm2;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.dist >= padding) continue;
    const std::pair<int, int> p(std::min(con.geom1, con.geom2), std::max(con.geom1, con.geom2));
    if (mj_->allowed.count(p) != 0) continue;
    if (mj_->table_plane >= 0 && (p.first == mj_->table_plane || p.second == mj_->table_plane) &&
        (mj_->links.count(p.first) != 0 || mj_->links.count(p.second) != 0))
      continue;
    const Group g1 = mj_->group[static_cast<std::size_t>(con.geom1)];
    const Group g2 = mj_->group[static_cast<std::size_t>(con.geom2)];
    if (attached_ && ((g1 == Group::Cube && g2 == holder) || (g2 == Group::Cube && g1 == holder)))
      continue;
    if (arms_only_ && ((g1 == Group::World && !mj_->is_box(con.geom1)) ||
                       (g2 == Group::World && !mj_->is_box(con.geom2))))
      continue;
    return Collision{geom_name(m, con.geom1), geom_name(m, con.geom2), con.dist};
  }
  return std::nullopt;
}

std::vector<Eigen::Vector3d> PlanningScene::moving_points(Arm arm, const effector::JointVector& q) {
  mjModel* m = mj_->m.get();
  mjData* d = mj_->d.get();
  const auto a = static_cast<std::size_t>(index(arm));
  mj_->set_arm(arm, q);
  mj_kinematics(m, d);
  std::vector<Eigen::Vector3d> points;
  for (int b : mj_->bodies[a])
    points.emplace_back(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
  if (const int s = mj_->tool_site[a]; s >= 0) {
    // The jaw centre and the corners of a box around the gripper (its palm and jaws reach
    // max_width / 2 + 12 mm across the approach): a wrist roll moves those, not the centre.
    const Eigen::Vector3d c(d->site_xpos[3 * s], d->site_xpos[3 * s + 1], d->site_xpos[3 * s + 2]);
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->site_xmat + 9 * s);
    points.push_back(c);
    const double across = model_.arms[a].gripper.max_width_m / 2 + 0.012;
    for (int k = 0; k < 8; ++k)
      points.push_back(c + R * Eigen::Vector3d(k & 1 ? 0.03 : -0.03, k & 2 ? across : -across,
                                               k & 4 ? 0.03 : -0.12));
  }
  return points;
}

}  // namespace bimanip::sim
