#include "bimanip/robot/urdf_chain.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <vector>

#include "bimanip/robot/pose.hpp"

namespace bimanip::robot {
namespace {

using tinyxml2::XMLElement;

struct UrdfJoint {
  const XMLElement* element;
  std::string name, type, parent, child;
};

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw UrdfError(where + ": " + what);
}

// "a b c" -> 3 numbers; `fallback` when the attribute is absent (URDF's defaults).
Eigen::Vector3d triple(const XMLElement* e, const char* attribute, const std::string& where,
                       const Eigen::Vector3d& fallback) {
  const char* text = e == nullptr ? nullptr : e->Attribute(attribute);
  if (text == nullptr) return fallback;
  std::istringstream in(text);
  Eigen::Vector3d v;
  std::string rest;
  if (!(in >> v.x() >> v.y() >> v.z()) || (in >> rest))
    fail(where, std::string(attribute) + "=\"" + text + "\": expected 3 numbers");
  return v;
}

double number(const XMLElement* e, const char* attribute, const std::string& where,
              std::optional<double> fallback = std::nullopt) {
  double v = 0.0;
  switch (e == nullptr ? tinyxml2::XML_NO_ATTRIBUTE : e->QueryDoubleAttribute(attribute, &v)) {
    case tinyxml2::XML_SUCCESS:
      if (!std::isfinite(v)) fail(where, std::string(attribute) + ": expected a finite number");
      return v;
    case tinyxml2::XML_NO_ATTRIBUTE:
      if (fallback) return *fallback;
      fail(where, std::string(attribute) + ": missing");
    default:
      fail(where,
           std::string(attribute) + "=\"" + e->Attribute(attribute) + "\": expected a number");
  }
}

Eigen::Isometry3d origin(const XMLElement* joint, const std::string& where) {
  const XMLElement* o = joint->FirstChildElement("origin");
  return pose_from_xyz_rpy(triple(o, "xyz", where + " <origin>", Eigen::Vector3d::Zero()),
                           triple(o, "rpy", where + " <origin>", Eigen::Vector3d::Zero()));
}

LinkInertia inertia(const XMLElement* link, const std::string& where) {
  LinkInertia l;
  const XMLElement* in = link == nullptr ? nullptr : link->FirstChildElement("inertial");
  if (in == nullptr) return l;
  l.mass_kg = number(in->FirstChildElement("mass"), "value", where + " <mass>", l.mass_kg);
  l.com = triple(in->FirstChildElement("origin"), "xyz", where + " <inertial><origin>",
                 Eigen::Vector3d::Zero());
  const XMLElement* I = in->FirstChildElement("inertia");
  if (I != nullptr)
    l.diagonal_inertia = {number(I, "ixx", where + " <inertia>"),
                          number(I, "iyy", where + " <inertia>"),
                          number(I, "izz", where + " <inertia>")};
  return l;
}

ArmModel chain(const tinyxml2::XMLDocument& doc, const std::string& base, const std::string& tip,
               const std::string& source) {
  const XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) fail(source, "no <robot> element");
  std::map<std::string, const XMLElement*> links;
  for (const XMLElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link"))
    if (const char* n = l->Attribute("name")) links[n] = l;
  std::map<std::string, UrdfJoint> joint_by_child;
  for (const XMLElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    const std::string where = source + ": joint '" + (name ? name : "?") + "'";
    if (name == nullptr) fail(where, "name: missing");
    const char* type = j->Attribute("type");
    const XMLElement* parent = j->FirstChildElement("parent");
    const XMLElement* child = j->FirstChildElement("child");
    if (type == nullptr) fail(where, "type: missing");
    if (parent == nullptr || parent->Attribute("link") == nullptr)
      fail(where, "<parent link>: missing");
    if (child == nullptr || child->Attribute("link") == nullptr)
      fail(where, "<child link>: missing");
    joint_by_child[child->Attribute("link")] = {j, name, type, parent->Attribute("link"),
                                                child->Attribute("link")};
  }
  if (!links.count(base)) fail(source, "no link named '" + base + "'");
  if (!links.count(tip)) fail(source, "no link named '" + tip + "'");
  // Walk up from the tip to the base, then run the path base -> tip.
  std::vector<const UrdfJoint*> path;
  for (std::string link = tip; link != base;) {
    const auto it = joint_by_child.find(link);
    if (it == joint_by_child.end())
      fail(source, "link '" + tip + "' is not below link '" + base + "'");
    path.push_back(&it->second);
    link = it->second.parent;
    if (path.size() > joint_by_child.size()) fail(source, "the joints form a loop");
  }
  std::reverse(path.begin(), path.end());

  ArmModel arm;
  arm.name = robot->Attribute("name") ? robot->Attribute("name") : tip;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed joints not yet placed
  for (const UrdfJoint* j : path) {
    const std::string where = source + ": joint '" + j->name + "'";
    const Eigen::Isometry3d T = origin(j->element, where);
    if (j->type == "fixed") {
      pending = pending * T;
      continue;
    }
    if (j->type != "revolute" && j->type != "continuous")
      fail(where,
           "type '" + j->type + "': only revolute, continuous and fixed joints are supported");
    JointModel m;
    m.name = j->name;
    m.T_parent_joint = pending * T;
    pending.setIdentity();
    const Eigen::Vector3d axis = triple(j->element->FirstChildElement("axis"), "xyz",
                                        where + " <axis>", Eigen::Vector3d::UnitX());
    if (axis.norm() < 1e-9) fail(where, "<axis xyz>: must not be zero");
    m.axis = axis.normalized();
    const XMLElement* limit = j->element->FirstChildElement("limit");
    if (j->type == "revolute") {
      if (limit == nullptr) fail(where, "<limit>: missing (a revolute joint needs one)");
      m.lower_rad = number(limit, "lower", where + " <limit>", 0.0);
      m.upper_rad = number(limit, "upper", where + " <limit>", 0.0);
      if (m.lower_rad >= m.upper_rad) fail(where, "<limit>: upper must be greater than lower");
    } else {
      m.lower_rad = -std::numbers::pi;
      m.upper_rad = std::numbers::pi;
    }
    if (limit != nullptr) {
      m.max_velocity_radps = number(limit, "velocity", where + " <limit>", m.max_velocity_radps);
      m.max_effort_nm = number(limit, "effort", where + " <limit>", m.max_effort_nm);
    }
    arm.joints.push_back(m);
    const auto link = links.find(j->child);
    arm.links.push_back(inertia(link == links.end() ? nullptr : link->second,
                                source + ": link '" + j->child + "'"));
    arm.link_radius_m.push_back(0.05);
  }
  if (arm.joints.empty()) fail(source, "no moving joint between '" + base + "' and '" + tip + "'");
  arm.T_flange_tool = pending;
  return arm;
}

}  // namespace

ArmModel parse_urdf_chain(const std::string& xml, const std::string& base_link,
                          const std::string& tip_link, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw UrdfError(source + ": not valid XML: " + (doc.ErrorStr() ? doc.ErrorStr() : "?"));
  return chain(doc, base_link, tip_link, source);
}

ArmModel load_urdf_chain(const std::string& path, const std::string& base_link,
                         const std::string& tip_link) {
  tinyxml2::XMLDocument doc;
  const auto rc = doc.LoadFile(path.c_str());
  if (rc == tinyxml2::XML_ERROR_FILE_NOT_FOUND ||
      rc == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED)
    throw UrdfError(path + ": cannot open the file");
  if (rc != tinyxml2::XML_SUCCESS)
    throw UrdfError(path + ": not valid XML: " + (doc.ErrorStr() ? doc.ErrorStr() : "?"));
  return chain(doc, base_link, tip_link, path);
}

}  // namespace bimanip::robot
