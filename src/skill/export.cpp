#include "bimanip/skill/export.hpp"

#include <fmt/format.h>

namespace bimanip::skill {

namespace {
std::string id_of(const std::string& prefix, const std::string& name) {
  std::string out = prefix + name;
  for (char& c : out) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return out;
}

std::string dot_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string edge_label(const Edge& e) {
  std::string label = e.name + "\n[" + e.guard.text() + "]";
  if (e.reset) label += "\n/ " + e.reset->name;
  return label;
}

void dot_body(const Automaton& a, const std::string& prefix, std::string& out, int depth) {
  const std::string indent(2 * depth, ' ');
  for (const Mode& m : a.modes()) {
    const std::string id = id_of(prefix, m.name);
    std::string label = m.name;
    if (m.flow) label += "\nf: " + m.flow->law;
    for (const Guard& inv : m.invariants) label += "\ninv: " + inv.text();
    if (m.regions.empty()) {
      const char* shape = m.kind == ModeKind::Normal ? "box, style=rounded" : "doublecircle";
      const char* color = m.kind == ModeKind::Success   ? ", color=darkgreen"
                          : m.kind == ModeKind::Failure ? ", color=red"
                          : m.kind == ModeKind::Halted  ? ", color=orange"
                                                        : "";
      out += fmt::format("{}{} [label=\"{}\", shape={}{}];\n", indent, id, dot_escape(label), shape,
                         color);
      continue;
    }
    // A mode with regions is a cluster holding its nested automata; an anchor node takes edges.
    out += fmt::format("{}subgraph cluster_{} {{\n{}  label=\"{}\";\n", indent, id, indent,
                       dot_escape(label));
    out += fmt::format("{}  {} [label=\"\", shape=point];\n", indent, id);
    for (const auto& child : m.regions) {
      const std::string child_prefix = id + "__" + id_of("", child->name()) + "__";
      out += fmt::format("{}  subgraph cluster_{} {{\n{}    label=\"{}\";\n", indent,
                         id_of(child_prefix, "r"), indent, dot_escape(child->name()));
      dot_body(*child, child_prefix, out, depth + 2);
      out += indent + "  }\n";
    }
    out += indent + "}\n";
  }
  if (a.initial_mode() >= 0) {
    out += fmt::format("{}{} [shape=point, label=\"\"];\n{}{} -> {};\n", indent,
                       id_of(prefix, "_init"), indent, id_of(prefix, "_init"),
                       id_of(prefix, a.modes()[a.initial_mode()].name));
  }
  for (const Edge& e : a.edges()) {
    out +=
        fmt::format("{}{} -> {} [label=\"{}\"];\n", indent, id_of(prefix, a.modes()[e.from].name),
                    id_of(prefix, a.modes()[e.to].name), dot_escape(edge_label(e)));
  }
  for (const Mode& m : a.modes()) {
    if (m.halt_to >= 0) {
      out += fmt::format("{}{} -> {} [label=\"halt\", style=dashed];\n", indent,
                         id_of(prefix, m.name), id_of(prefix, a.modes()[m.halt_to].name));
    }
  }
}

std::string mermaid_text(const std::string& s) {
  std::string out;
  for (char c : s) out += (c == ':' || c == '\n' || c == ';' || c == '"') ? ' ' : c;
  return out;
}

void mermaid_body(const Automaton& a, const std::string& prefix, std::string& out, int depth) {
  const std::string indent(2 * depth, ' ');
  for (const Mode& m : a.modes()) {
    const std::string id = id_of(prefix, m.name);
    if (m.regions.empty()) {
      out += fmt::format("{}state \"{}\" as {}\n", indent, mermaid_text(m.name), id);
    } else {
      out += fmt::format("{}state \"{}\" as {} {{\n", indent, mermaid_text(m.name), id);
      for (std::size_t r = 0; r < m.regions.size(); ++r) {
        if (r > 0) out += indent + "  --\n";
        const auto& child = m.regions[r];
        mermaid_body(*child, id + "__" + id_of("", child->name()) + "__", out, depth + 1);
      }
      out += indent + "}\n";
    }
    if (m.flow)
      out += fmt::format("{}note right of {} : f {}\n", indent, id, mermaid_text(m.flow->law));
  }
  if (a.initial_mode() >= 0) {
    out += fmt::format("{}[*] --> {}\n", indent, id_of(prefix, a.modes()[a.initial_mode()].name));
  }
  for (const Edge& e : a.edges()) {
    out += fmt::format("{}{} --> {} : {} [{}]\n", indent, id_of(prefix, a.modes()[e.from].name),
                       id_of(prefix, a.modes()[e.to].name), mermaid_text(e.name),
                       mermaid_text(e.guard.text()));
  }
  for (const Mode& m : a.modes()) {
    if (m.kind != ModeKind::Normal)
      out += fmt::format("{}{} --> [*]\n", indent, id_of(prefix, m.name));
    if (m.halt_to >= 0) {
      out += fmt::format("{}{} --> {} : halt\n", indent, id_of(prefix, m.name),
                         id_of(prefix, a.modes()[m.halt_to].name));
    }
  }
}

nlohmann::json guard_json(const Guard& g) {
  nlohmann::json reads = nlohmann::json::array();
  for (SignalRef s : g.reads()) reads.push_back(s.name());
  return {{"name", g.name()}, {"predicate", g.text()}, {"reads", reads}};
}

void describe_into(const Automaton& a, std::string& out, int depth) {
  const std::string indent(2 * depth, ' ');
  out += fmt::format("{}automaton {}{}\n", indent, a.name(),
                     a.description().empty() ? "" : " — " + a.description());
  for (std::size_t q = 0; q < a.modes().size(); ++q) {
    const Mode& m = a.modes()[q];
    out += fmt::format("{}  mode {} ({}){}{}\n", indent, m.name, to_string(m.kind),
                       static_cast<int>(q) == a.initial_mode() ? " [initial]" : "",
                       m.description.empty() ? "" : ": " + m.description);
    if (m.flow) out += fmt::format("{}    flow: {}\n", indent, m.flow->law);
    for (const Guard& inv : m.invariants)
      out += fmt::format("{}    invariant {}: {}\n", indent, inv.name(), inv.text());
    if (m.halt_to >= 0)
      out += fmt::format("{}    halting path: {}\n", indent, a.modes()[m.halt_to].name);
    for (const auto& child : m.regions) describe_into(*child, out, depth + 2);
  }
  for (const Edge& e : a.edges()) {
    out += fmt::format("{}  edge {} -> {}: {} [{}]{}\n", indent, a.modes()[e.from].name,
                       a.modes()[e.to].name, e.name, e.guard.text(),
                       e.reset ? " / " + e.reset->name : "");
  }
}
}  // namespace

std::string to_dot(const Automaton& a) {
  std::string out = fmt::format("digraph \"{}\" {{\n  compound=true;\n  label=\"{}\";\n",
                                dot_escape(a.name()), dot_escape(a.name()));
  dot_body(a, "", out, 1);
  out += "}\n";
  return out;
}

std::string to_mermaid(const Automaton& a) {
  std::string out = "stateDiagram-v2\n";
  mermaid_body(a, "", out, 1);
  return out;
}

nlohmann::json to_json(const Automaton& a) {
  nlohmann::json modes = nlohmann::json::array();
  for (const Mode& m : a.modes()) {
    nlohmann::json j{{"name", m.name}, {"kind", to_string(m.kind)}, {"description", m.description}};
    if (m.flow) {
      nlohmann::json writes = nlohmann::json::array();
      for (SignalRef s : m.flow->writes) writes.push_back(s.name());
      j["flow"] = {{"law", m.flow->law}, {"writes", writes}};
    }
    j["invariants"] = nlohmann::json::array();
    for (const Guard& g : m.invariants) j["invariants"].push_back(guard_json(g));
    if (m.halt_to >= 0) j["halt_to"] = a.modes()[m.halt_to].name;
    if (!m.regions.empty()) {
      j["regions"] = nlohmann::json::array();
      for (const auto& child : m.regions) j["regions"].push_back(to_json(*child));
    }
    modes.push_back(std::move(j));
  }
  nlohmann::json edges = nlohmann::json::array();
  for (const Edge& e : a.edges()) {
    nlohmann::json j{{"from", a.modes()[e.from].name},
                     {"to", a.modes()[e.to].name},
                     {"guard", guard_json(e.guard)}};
    if (e.reset) j["reset"] = e.reset->name;
    edges.push_back(std::move(j));
  }
  nlohmann::json out{
      {"name", a.name()}, {"description", a.description()}, {"modes", modes}, {"edges", edges}};
  if (a.initial_mode() >= 0) out["initial"] = a.modes()[a.initial_mode()].name;
  if (a.init_set()) out["init"] = guard_json(*a.init_set());
  return out;
}

nlohmann::json to_outline_json(const Automaton& a) {
  nlohmann::json modes = nlohmann::json::array();
  for (const Mode& m : a.modes()) {
    nlohmann::json j{{"name", m.name}, {"kind", to_string(m.kind)}};
    for (const auto& child : m.regions) j["regions"].push_back(to_outline_json(*child));
    modes.push_back(std::move(j));
  }
  nlohmann::json edges = nlohmann::json::array();
  for (const Edge& e : a.edges())
    edges.push_back({{"from", a.modes()[e.from].name},
                     {"to", a.modes()[e.to].name},
                     {"edge", e.guard.name()},
                     {"guard", e.guard.text()}});
  return {{"name", a.name()}, {"modes", modes}, {"edges", edges}};
}

std::string describe(const Automaton& a) {
  std::string out;
  describe_into(a, out, 0);
  return out;
}

}  // namespace bimanip::skill
