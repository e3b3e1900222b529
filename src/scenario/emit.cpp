#include "cfq/scenario/emit.hpp"

#include <cstdio>
#include <sstream>
#include <string_view>
#include <vector>

namespace cfq::scenario {

namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  std::string text(buffer);
  // Keep a decimal point or exponent so the value reads back as the same double, not as an integer.
  if (text.find_first_of(".eEni") == std::string::npos) text += ".0";
  return text;
}

std::string quoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// "[a, b, ...]", appended piece by piece (GCC 12 warns falsely, -Wrestrict, on "[" + std::string).
std::string list(const std::vector<std::string>& items) {
  std::string out(1, '[');
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += ", ";
    out += items[i];
  }
  out += ']';
  return out;
}

std::string point(const Vec2& p) {
  return list({number(p.x()), number(p.y())});
}
std::string rect(const Rect& r) {
  return list({number(r.xmin), number(r.ymin), number(r.xmax), number(r.ymax)});
}
std::string polygon(const Polygon& p) {
  std::vector<std::string> vertices;
  for (const Vec2& v : p.vertices) vertices.push_back(point(v));
  return list(vertices);
}
std::string boolean(bool b) {
  return b ? "true" : "false";
}
std::string schedule(const ScheduleConfig& s) {
  return "{initial: " + number(s.initial) + ", decay: " + number(s.decay) + "}";
}

void region(std::ostringstream& out, const Region& r, const std::string& indent) {
  if (!r.rects.empty()) {
    out << indent << "rects:\n";
    for (const Rect& x : r.rects) out << indent << "  - " << rect(x) << "\n";
  }
  if (!r.polygons.empty()) {
    out << indent << "polygons:\n";
    for (const Polygon& x : r.polygons) out << indent << "  - " << polygon(x) << "\n";
  }
  if (!r.circles.empty()) {
    out << indent << "circles:\n";
    for (const Circle& c : r.circles) {
      out << indent << "  - {center: " << point(c.center) << ", radius: " << number(c.radius) << "}\n";
    }
  }
}

void world(std::ostringstream& out, const WorldConfig& w) {
  out << "world:\n  bounds: " << rect(w.bounds) << "\n";
  if (!w.map_file.empty()) {
    out << "  map: " << quoted(w.map_file) << "\n";
  } else if (w.raster) {
    const Raster& r = *w.raster;
    out << "  ascii:\n    cell: " << number(r.resolution) << "\n    origin: " << point(r.origin)
        << "\n    rows: |\n";
    for (int row = r.height - 1; row >= 0; --row) {
      out << "      ";
      for (int col = 0; col < r.width; ++col)
        out << (r.occupied[static_cast<std::size_t>(row) * r.width + col] ? '#' : '.');
      out << "\n";
    }
  }
  out << "  unknown: " << (w.unknown == UnknownPolicy::wall ? "wall" : "free") << "\n";
  out << "  occupancy: " << (w.occupancy == OccupancyRule::any ? "any" : "centre") << "\n";
  if (!w.keepout_file.empty()) out << "  keepout: " << quoted(w.keepout_file) << "\n";
  out << "  walls:" << (w.walls.empty() ? " []\n" : "\n");
  for (const Polygon& p : w.walls) out << "    - polygon: " << polygon(p) << "\n";
  out << "  ground:\n    friction: " << number(w.ground.friction)
      << "\n    patches:" << (w.ground.patches.empty() ? " []\n" : "\n");
  for (const Patch& p : w.ground.patches) {
    out << "      - name: " << quoted(p.name) << "\n";
    region(out, p.region, "        ");
    if (p.mask) {
      out << "        mask: {map: " << quoted(p.mask->file) << ", values: [" << p.mask->low << ", "
          << p.mask->high << "]}\n";
    }
    out << "        friction: " << number(p.friction) << "\n        cost_rate: " << number(p.cost_rate)
        << "\n";
    if (p.slip) out << "        slip: " << number(*p.slip) << "\n";
    out << "        entry_cost: " << number(p.entry_cost)
        << "\n        reset_to_start: " << boolean(p.reset_to_start) << "\n";
  }
}

constexpr std::string_view backend_names[] = {"box2d", "grid"};
constexpr std::string_view lattice_names[] = {"square8", "square4", "hex6"};
constexpr std::string_view hold_names[] = {"until_transition", "fixed"};
constexpr std::string_view source_names[] = {"exact", "learn", "file"};
constexpr std::string_view rule_names[] = {"safe", "literal"};

void body(std::ostringstream& out, const Scenario& s) {
  world(out, s.world);
  out << "goal:\n";
  region(out, s.goal, "  ");
  out << "start:\n";
  if (s.start.random_free) {
    out << "  random: free\n";
  } else {
    out << "  points:\n";
    for (const Vec2& p : s.start.points) out << "    - " << point(p) << "\n";
  }
  const RobotConfig& r = s.robot;
  out << "robot: {radius: " << number(r.radius) << ", mass: " << number(r.mass)
      << ", speed: " << number(r.speed) << ", direction_noise: " << number(r.direction_noise) << "}\n";
  const PhysicsConfig& p = s.physics;
  out << "physics:\n  backend: " << backend_names[static_cast<int>(p.backend)] << "\n  dt: " << number(p.dt)
      << "\n  velocity_iterations: " << p.velocity_iterations
      << "\n  position_iterations: " << p.position_iterations << "\n  slip: " << number(p.slip)
      << "\n  gravity: " << number(p.gravity) << "\n";
  const DiscretisationConfig& d = s.discretisation;
  out << "discretisation:\n  lattice: " << lattice_names[static_cast<int>(d.lattice)] << "\n  cells: ["
      << d.cols << ", " << d.rows << "]\n  hold: " << hold_names[static_cast<int>(d.hold)]
      << "\n  interval: " << number(d.interval) << "\n  max_interval: " << number(d.max_interval) << "\n";
  const MacroStatesConfig& m = s.macro_states;
  out << "macro_states:\n";
  switch (m.kind) {
    case MacroKind::uniform:
      out << "  uniform: [" << m.blocks_x << ", " << m.blocks_y << "]\n";
      break;
    case MacroKind::rects:
      out << "  rects:\n";
      for (const Rect& x : m.rects) out << "    - " << rect(x) << "\n";
      break;
    case MacroKind::labels:
      out << "  labels: " << quoted(m.labels_file) << "\n";
      break;
    case MacroKind::automatic:
      out << "  auto: {target: " << m.auto_target << ", method: rooms}\n";
      break;
  }
  const RewardConfig& w = s.reward;
  out << "reward: {time_cost: " << number(w.time_cost) << ", collision_cost: " << number(w.collision_cost)
      << ", goal_reward: " << number(w.goal_reward) << "}\n";
  const LearningConfig& l = s.learning;
  out << "learning:\n  algorithm: " << algorithm_name(l.algorithm) << "\n  gamma: " << number(l.gamma)
      << "\n  time_unit: " << (l.time_unit ? number(*l.time_unit) : std::string("auto"))
      << "\n  alpha: " << schedule(l.alpha) << "\n  epsilon: " << schedule(l.epsilon) << "\n";
  const FlowConfig& f = l.flow;
  out << "  flow:\n    n_min: " << number(f.n_min)
      << "\n    source: " << source_names[static_cast<int>(f.source)]
      << "\n    learn_steps: " << f.learn_steps
      << "\n    file: " << (f.file.empty() ? "null" : quoted(f.file)) << "\n    gamma: " << number(f.gamma)
      << "\n    alpha: " << (f.alpha ? schedule(*f.alpha) : std::string("visits"))
      << "\n    online_epsilon: " << number(f.online_epsilon) << "\n";
  out << "  cfq:\n    pi_tf: " << rule_names[static_cast<int>(l.cfq.pi_tf)]
      << "\n    check_entry: " << boolean(l.cfq.check_entry)
      << "\n    flow_only_in_rtf: " << boolean(l.cfq.flow_only_in_rtf)
      << "\n    guard: " << boolean(l.cfq.guard) << "\n    macro_timeout: "
      << (l.cfq.macro_timeout ? std::to_string(*l.cfq.macro_timeout) : std::string("auto")) << "\n";
  const ExperimentConfig& e = s.experiment;
  out << "experiment:\n  runs: " << e.runs << "\n  episodes: " << e.episodes << "\n  block: " << e.block
      << "\n  max_steps: " << e.max_steps << "\n  final_window: " << e.final_window
      << "\n  threads: " << e.threads << "\n  reference:\n    optimal: " << boolean(e.reference.optimal)
      << "\n    best_q: ";
  if (e.reference.best_q) {
    out << "{episodes: " << e.reference.best_q->episodes
        << ", eval_episodes: " << e.reference.best_q->eval_episodes << "}\n";
  } else {
    out << "false\n";
  }
  out << "output: {dir: " << quoted(s.output.dir) << ", plots: " << boolean(s.output.plots)
      << ", cache: " << quoted(s.output.cache) << "}\n";
}

std::string indented(const std::string& text, const std::string& first, const std::string& rest) {
  std::ostringstream out;
  std::istringstream in(text);
  std::string line;
  bool is_first = true;
  while (std::getline(in, line)) {
    out << (is_first ? first : rest) << line << "\n";
    is_first = false;
  }
  return out.str();
}

}  // namespace

std::string to_yaml(const Scenario& scenario) {
  std::ostringstream out;
  out << "name: " << quoted(scenario.name) << "\nseed: " << scenario.seed << "\n";
  body(out, scenario);
  return out.str();
}

std::string to_yaml(const std::vector<Scenario>& variants) {
  if (variants.empty()) return "";
  std::ostringstream out;
  out << to_yaml(variants.front());
  if (variants.size() == 1 && variants.front().variant == variants.front().name) return out.str();
  out << "variants:\n";
  for (const Scenario& v : variants) {
    std::ostringstream full;
    full << "name: " << quoted(v.variant) << "\nseed: " << v.seed << "\n";
    body(full, v);
    out << indented(full.str(), "  - ", "    ");
  }
  return out.str();
}

}  // namespace cfq::scenario
