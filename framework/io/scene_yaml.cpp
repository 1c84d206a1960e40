#include "io/scene_yaml.hpp"
#include "io/end_state.hpp"
#include "io/stl_reader.hpp"
#include "io/yaml_reader.hpp"

#include "scene/insertion.hpp"
#include "scene/material_pairs.hpp"
#include "scene/properties.hpp"
#include "scene/start_checks.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string_view>
#include <tuple>
#include <utility>

namespace vdem {

namespace {

constexpr const char* kWallName = "wall"; // names the walls in contact.pairs

double poisson(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  const double v = r.number(n, key);
  if (!(v > -1.0 && v < 0.5))
    r.fail(key, fmt::format("must be in (-1, 0.5), got {}", v), n);
  return v;
}

void read_materials(const YamlReader& r, const YAML::Node& n, Scene& s) {
  if (!n.IsSequence() || n.size() == 0)
    r.fail("materials", "must be a non-empty list of {name, density}", n);
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string key = fmt::format("materials[{}]", i);
    r.allow_keys(n[i], key, {"name", "density", "youngs_modulus", "poisson_ratio", "k_n", "e_n"});
    Material m;
    m.name = r.text(r.child(n[i], key, "name"), key + ".name");
    if (m.name == kWallName)
      r.fail(key + ".name", "'wall' is reserved: contact.pairs uses it to name the walls",
             n[i]["name"]);
    for (const Material& other : s.materials)
      if (other.name == m.name)
        r.fail(key + ".name", fmt::format("duplicate material name '{}'", shown(m.name)),
               n[i]["name"]);
    m.density = positive(r, r.child(n[i], key, "density"), key + ".density");
    if (n[i]["youngs_modulus"])
      m.youngs_modulus = positive(r, n[i]["youngs_modulus"], key + ".youngs_modulus");
    if (n[i]["poisson_ratio"])
      m.poisson_ratio = poisson(r, n[i]["poisson_ratio"], key + ".poisson_ratio");
    if (n[i]["k_n"])
      m.k_n = positive(r, n[i]["k_n"], key + ".k_n");
    if (n[i]["e_n"])
      m.e_n = restitution(r, n[i]["e_n"], key + ".e_n");
    s.materials.push_back(m);
  }
}

MixingRule mixing_rule(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  const std::string v = r.text(n, key);
  for (MixingRule m : {MixingRule::Arithmetic, MixingRule::Geometric, MixingRule::Harmonic})
    if (v == to_string(m))
      return m;
  r.fail(key,
         fmt::format("unknown mixing rule '{}' (known: arithmetic, geometric, harmonic)", shown(v)),
         n);
}

// contact.pairs: [{materials: [a, b], k_n: ..., e_n: ...}]; b may be 'wall'.
void read_material_pairs(const YamlReader& r, const YAML::Node& n, Scene& s, bool hertz) {
  if (!n.IsSequence())
    r.fail("contact.pairs", "must be a list of {materials: [a, b], k_n, e_n}", n);
  const auto material = [&](const YAML::Node& m, const std::string& key) {
    const std::string name = r.text(m, key);
    if (name == kWallName)
      return kWallMaterial;
    for (std::size_t i = 0; i < s.materials.size(); ++i)
      if (s.materials[i].name == name)
        return static_cast<int>(i);
    r.fail(key, fmt::format("unknown material '{}' (or 'wall')", shown(name)), m);
  };
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string key = fmt::format("contact.pairs[{}]", i);
    r.allow_keys(n[i], key, {"materials", "k_n", "e_n"});
    const YAML::Node m = r.child(n[i], key, "materials");
    if (!m.IsSequence() || m.size() != 2)
      r.fail(key + ".materials", "must be a list of two material names", m);
    MaterialPairSpec p;
    p.a = material(m[0], key + ".materials[0]");
    p.b = material(m[1], key + ".materials[1]");
    if (p.a == kWallMaterial && p.b == kWallMaterial)
      r.fail(key + ".materials", "walls do not touch walls: name at least one material", m);
    if (p.a == kWallMaterial)
      std::swap(p.a, p.b);
    for (std::size_t j = 0; j < i; ++j) {
      const MaterialPairSpec& q = s.contact.pairs[j];
      if ((q.a == p.a && q.b == p.b) || (q.a == p.b && q.b == p.a))
        r.fail(key + ".materials",
               fmt::format("the same pair as contact.pairs[{}]: give each pair once", j), m);
    }
    if (hertz && n[i]["k_n"])
      r.fail(key + ".k_n", "Hertz takes its stiffness from the materials, not k_n", n[i]["k_n"]);
    if (n[i]["k_n"])
      p.k_n = positive(r, n[i]["k_n"], key + ".k_n");
    if (n[i]["e_n"])
      p.e_n = restitution(r, n[i]["e_n"], key + ".e_n");
    if (!p.k_n && !p.e_n)
      r.fail(key, hertz ? "missing e_n" : "give k_n, e_n or both", n[i]);
    s.contact.pairs.push_back(p);
  }
}

double friction_coefficient(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  const double v = r.number(n, key);
  if (!(v >= 0.0 && std::isfinite(v)))
    r.fail(key, fmt::format("must be a finite number >= 0, got {}", v), n);
  return v;
}

// contact.tangential: {law: linear | mindlin | none, k_t | k_t_ratio, damping, friction,
// friction_wall} (contact/tangential.hpp).
void read_tangential(const YamlReader& r, const YAML::Node& n, Scene& s) {
  const std::string key = "contact.tangential";
  if (!n.IsMap())
    r.fail(key, "must be a map {law, friction, ...}", n);
  TangentialSpec& t = s.contact.tangential;
  const bool hertz = s.contact.law == NormalLaw::Hertz;
  const std::string law = r.text(r.child(n, key, "law"), key + ".law");
  if (law == "none") {
    r.allow_keys(n, key, {"law"});
    return;
  }
  if (law == "linear") {
    if (hertz)
      r.fail(key + ".law",
             "'linear' needs contact.law linear_spring_dashpot; with hertz use "
             "'mindlin'",
             n["law"]);
    t.law = TangentialLaw::Linear;
    r.allow_keys(n, key, {"law", "k_t", "k_t_ratio", "damping", "friction", "friction_wall"});
    if (n["k_t"] && n["k_t_ratio"])
      r.fail(key + ".k_t_ratio", "give k_t or k_t_ratio, not both", n["k_t_ratio"]);
    if (n["k_t"])
      t.k_t = positive(r, n["k_t"], key + ".k_t");
    else if (n["k_t_ratio"])
      t.k_t_ratio = positive(r, n["k_t_ratio"], key + ".k_t_ratio");
    else
      r.fail(key, "missing k_t (N/m) or k_t_ratio (k_t / k_n, MFIX's KT_FAC)", n);
    if (n["damping"]) {
      t.damping = r.number(n["damping"], key + ".damping");
      if (!(t.damping >= 0.0 && std::isfinite(t.damping)))
        r.fail(key + ".damping",
               fmt::format("must be a finite number >= 0 (eta_t / eta_n), "
                           "got {}",
                           t.damping),
               n["damping"]);
    }
  } else if (law == "mindlin") {
    if (!hertz)
      r.fail(key + ".law",
             "'mindlin' needs contact.law hertz (its stiffness comes from the "
             "moduli); with linear_spring_dashpot use 'linear'",
             n["law"]);
    t.law = TangentialLaw::Mindlin;
    r.allow_keys(n, key, {"law", "friction", "friction_wall"});
  } else {
    r.fail(key + ".law", fmt::format("unknown law '{}' (known: none, linear, mindlin)", shown(law)),
           n["law"]);
  }
  t.friction = friction_coefficient(r, r.child(n, key, "friction"), key + ".friction");
  if (n["friction_wall"])
    t.friction_wall = friction_coefficient(r, n["friction_wall"], key + ".friction_wall");
}

// contact.rolling: {law: constant_torque | epsd | none, friction, friction_wall, damping}.
void read_rolling(const YamlReader& r, const YAML::Node& n, Scene& s) {
  const std::string key = "contact.rolling";
  if (!n.IsMap())
    r.fail(key, "must be a map {law, friction, ...}", n);
  RollingSpec& rs = s.contact.rolling;
  const std::string law = r.text(r.child(n, key, "law"), key + ".law");
  if (law == "none") {
    r.allow_keys(n, key, {"law"});
    return;
  }
  if (law == "constant_torque") {
    rs.law = RollingLaw::ConstantTorque;
    r.allow_keys(n, key, {"law", "friction", "friction_wall"});
  } else if (law == "epsd") {
    rs.law = RollingLaw::Epsd;
    r.allow_keys(n, key, {"law", "friction", "friction_wall", "damping"});
  } else {
    r.fail(key + ".law",
           fmt::format("unknown law '{}' (known: none, constant_torque, epsd)", shown(law)),
           n["law"]);
  }
  if (s.contact.tangential.law == TangentialLaw::None)
    r.fail(key,
           "rolling resistance needs a tangential law (contact.tangential): without "
           "friction nothing turns a rolling sphere's spin into its motion",
           n);
  rs.friction = friction_coefficient(r, r.child(n, key, "friction"), key + ".friction");
  if (n["friction_wall"])
    rs.friction_wall = friction_coefficient(r, n["friction_wall"], key + ".friction_wall");
  if (n["damping"]) {
    rs.damping = r.number(n["damping"], key + ".damping");
    if (!(rs.damping >= 0.0 && rs.damping <= 1.0))
      r.fail(
          key + ".damping",
          fmt::format("must be in [0, 1] (a fraction of the critical damping), got {}", rs.damping),
          n["damping"]);
  }
}

void read_contact(const YamlReader& r, const YAML::Node& n, Scene& s) {
  r.allow_keys(
      n, "contact",
      {"law", "k_n", "e_n", "wall", "end_of_contact", "mixing", "pairs", "tangential", "rolling"});
  ContactSpec& c = s.contact;
  if (n["law"]) {
    const std::string law = r.text(n["law"], "contact.law");
    if (law == "linear_spring_dashpot")
      c.law = NormalLaw::LinearSpringDashpot;
    else if (law == "hertz")
      c.law = NormalLaw::Hertz;
    else
      r.fail("contact.law",
             fmt::format("unknown law '{}' (known: linear_spring_dashpot, hertz)", shown(law)),
             n["law"]);
  }
  const bool hertz = c.law == NormalLaw::Hertz;
  if (hertz) {
    if (n["k_n"])
      r.fail("contact.k_n",
             "Hertz takes its stiffness from the materials' youngs_modulus and "
             "poisson_ratio, not k_n",
             n["k_n"]);
    for (std::size_t i = 0; i < s.materials.size(); ++i)
      if (s.materials[i].youngs_modulus <= 0.0)
        r.fail(fmt::format("materials[{}].youngs_modulus", i), "missing: law hertz needs it", n);
    for (std::size_t i = 0; i < s.materials.size(); ++i)
      if (s.materials[i].k_n)
        r.fail(fmt::format("materials[{}].k_n", i),
               "Hertz takes its stiffness from youngs_modulus and poisson_ratio, not k_n");
  }
  // The scene-wide values are needed unless every material gives its own.
  const auto every = [&](std::optional<double> Material::*v) {
    return std::all_of(s.materials.begin(), s.materials.end(),
                       [&](const Material& m) { return (m.*v).has_value(); });
  };
  if (!hertz && (n["k_n"] || !every(&Material::k_n)))
    c.k_n = positive(r, r.child(n, "contact", "k_n"), "contact.k_n");
  if (n["e_n"] || !every(&Material::e_n))
    c.e_n = restitution(r, r.child(n, "contact", "e_n"), "contact.e_n");
  if (const YAML::Node m = n["mixing"]) {
    r.allow_keys(m, "contact.mixing", {"k_n", "e_n"});
    if (m["k_n"])
      c.k_n_mixing = mixing_rule(r, m["k_n"], "contact.mixing.k_n");
    if (m["e_n"])
      c.e_n_mixing = mixing_rule(r, m["e_n"], "contact.mixing.e_n");
  }
  if (const YAML::Node p = n["pairs"])
    read_material_pairs(r, p, s, hertz);
  if (const YAML::Node w = n["wall"]) {
    if (hertz)
      r.allow_keys(w, "contact.wall", {"e_n", "youngs_modulus", "poisson_ratio"});
    else
      r.allow_keys(w, "contact.wall", {"k_n", "e_n"});
    if (w["k_n"])
      c.k_n_wall = positive(r, w["k_n"], "contact.wall.k_n");
    if (w["e_n"])
      c.e_n_wall = restitution(r, w["e_n"], "contact.wall.e_n");
    if (w["youngs_modulus"])
      c.wall_youngs_modulus = positive(r, w["youngs_modulus"], "contact.wall.youngs_modulus");
    if (w["poisson_ratio"])
      c.wall_poisson_ratio = poisson(r, w["poisson_ratio"], "contact.wall.poisson_ratio");
  }
  if (const YAML::Node e = n["end_of_contact"]) {
    const std::string v = r.text(e, "contact.end_of_contact");
    if (v == "pull")
      c.end_of_contact = EndOfContact::Pull;
    else if (v == "clamp")
      c.end_of_contact = EndOfContact::Clamp;
    else
      r.fail("contact.end_of_contact", fmt::format("must be 'pull' or 'clamp', got '{}'", shown(v)),
             e);
  }
  if (const YAML::Node t = n["tangential"])
    read_tangential(r, t, s);
  if (const YAML::Node t = n["rolling"])
    read_rolling(r, t, s);
}

// gas: {density, viscosity, velocity, drag}: a uniform gas (forces/uniform_gas.hpp).
void read_gas(const YamlReader& r, const YAML::Node& n, Scene& s) {
  r.allow_keys(n, "gas", {"density", "viscosity", "velocity", "drag"});
  GasSpec g;
  g.density = positive(r, r.child(n, "gas", "density"), "gas.density");
  g.viscosity = positive(r, r.child(n, "gas", "viscosity"), "gas.viscosity");
  if (n["velocity"])
    g.velocity = r.vector3(n["velocity"], "gas.velocity");
  if (const YAML::Node d = n["drag"]) {
    const std::string law = r.text(d, "gas.drag");
    if (law != "schiller_naumann")
      r.fail("gas.drag", fmt::format("unknown drag law '{}' (known: schiller_naumann)", law), d);
    g.drag = DragLaw::SchillerNaumann;
  }
  s.gas = g;
}

void read_neighbor_search(const YamlReader& r, const YAML::Node& n, Scene& s) {
  r.allow_keys(n, "neighbor_search", {"method", "skin"});
  if (n["method"]) {
    const std::string m = r.text(n["method"], "neighbor_search.method");
    const auto method = neighbor_method_from_string(m);
    if (!method)
      r.fail("neighbor_search.method",
             fmt::format("unknown method '{}' (known: {})", shown(m), neighbor_method_names()),
             n["method"]);
    s.neighbor_search.method = *method;
  }
  if (n["skin"])
    s.neighbor_search.skin = positive(r, n["skin"], "neighbor_search.skin");
}

// periodic: {x: [lo, hi], z: [lo, hi]}: the axes that are periodic, each with its interval.
void read_periodic(const YamlReader& r, const YAML::Node& n, Scene& s) {
  r.allow_keys(n, "periodic", {"x", "y", "z"});
  if (n.size() == 0)
    r.fail("periodic", "must name at least one of x, y, z with its [lo, hi]", n);
  const char* const names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const YAML::Node b = n[names[a]];
    if (!b)
      continue;
    const std::string key = std::string("periodic.") + names[a];
    if (!b.IsSequence() || b.size() != 2)
      r.fail(key, "must be [lo, hi], the box's interval along this axis, m", b);
    const double lo = r.number(b[0], key + "[0]"), hi = r.number(b[1], key + "[1]");
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo) || !std::isfinite(hi - lo))
      r.fail(key, fmt::format("must be [lo, hi] with finite lo < hi, got [{}, {}]", lo, hi), b);
    s.periodic.periodic[static_cast<std::size_t>(a)] = true;
    s.periodic.lo[a] = lo;
    s.periodic.hi[a] = hi;
  }
}

// parent.name: a direction, as a unit vector; the zero vector refused. Scaled first: |n| of
// components of 1e308 or 1e-320 over- or underflows.
Vec3 direction(const YamlReader& r, const YAML::Node& parent, const std::string& key,
               const char* name) {
  const Vec3 v = r.vector3(r.child(parent, key, name), key + "." + name);
  if (v.cwiseAbs().maxCoeff() == 0.0)
    r.fail(key + "." + name, "must not be the zero vector", parent[name]);
  return v.stableNormalized();
}

// motion: {velocity: [vx, vy, vz], amplitude: [ax, ay, az], frequency, angular_velocity: [wx,
// wy, wz], center: [cx, cy, cz]}: a wall's prescribed rigid motion (walls/motion.hpp), from its
// pose as written at t = 0. rotates: whether the wall may rotate (a mesh; a plane or a cylinder
// only translates).
WallMotion read_motion(const YamlReader& r, const YAML::Node& n, const std::string& key,
                       bool rotates, const char* what) {
  if (!n.IsMap())
    r.fail(key,
           "must be a map of velocity, amplitude and frequency (a vibration), angular_velocity "
           "and center",
           n);
  r.allow_keys(n, key, {"velocity", "amplitude", "frequency", "angular_velocity", "center"});
  WallMotion m;
  if (n["velocity"])
    m.velocity = r.vector3(n["velocity"], key + ".velocity");
  if (n["amplitude"] || n["frequency"]) {
    if (!n["amplitude"] || !n["frequency"])
      r.fail(key, "a vibration takes both amplitude (m) and frequency (Hz)", n);
    m.amplitude = r.vector3(n["amplitude"], key + ".amplitude");
    m.frequency = positive(r, n["frequency"], key + ".frequency");
  }
  if (n["angular_velocity"] || n["center"]) {
    if (!rotates)
      r.fail(key,
             fmt::format("a {} translates only (velocity, amplitude, frequency): write a wall "
                         "that turns as a mesh",
                         what),
             n);
    if (!n["angular_velocity"] || !n["center"])
      r.fail(key, "a rotation takes both angular_velocity (rad/s) and center (m)", n);
    m.angular_velocity = r.vector3(n["angular_velocity"], key + ".angular_velocity");
    m.center = r.vector3(n["center"], key + ".center");
  }
  return m;
}

// cylinder: {point, axis, radius, side: inside | outside, name, angular_velocity, motion}
CylinderWall read_cylinder(const YamlReader& r, const YAML::Node& c, const std::string& key,
                           const std::string& default_name) {
  r.allow_keys(c, key, {"point", "axis", "radius", "side", "name", "angular_velocity", "motion"});
  CylinderWall w;
  w.point = r.vector3(r.child(c, key, "point"), key + ".point");
  w.axis = direction(r, c, key, "axis");
  w.radius = positive(r, r.child(c, key, "radius"), key + ".radius");
  if (!std::isfinite(w.radius))
    r.fail(key + ".radius", "must be finite", c["radius"]);
  const YAML::Node side = r.child(c, key, "side");
  if (!side.IsScalar() || (side.Scalar() != "inside" && side.Scalar() != "outside"))
    r.fail(key + ".side",
           "must be inside (the particles are inside it: a drum, a pipe) or outside (a post)",
           side);
  w.inside = side.Scalar() == "inside";
  w.name = c["name"] ? r.text(c["name"], key + ".name") : default_name;
  if (const YAML::Node v = c["angular_velocity"]) {
    w.angular_velocity = r.number(v, key + ".angular_velocity");
    if (!std::isfinite(w.angular_velocity))
      r.fail(key + ".angular_velocity", "must be finite", v);
  }
  if (const YAML::Node mo = c["motion"])
    w.motion = read_motion(r, mo, key + ".motion", false, "cylinder");
  return w;
}

// The largest mesh file read: a binary STL of some 20 million facets.
constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{1} << 30;

// mesh: {file: part.stl, scale, translate, name, flat_angle} or {vertices: [[x, y, z], ...],
// faces: [[i, j, k], ...], name, flat_angle}: a triangle mesh wall (walls/triangle_mesh.hpp),
// from an STL file (ASCII or binary; the path is relative to the scene file; its coordinates
// times `scale`, then moved by `translate`) or written out. Every face must have three distinct
// corners that are not in a line.
TriangleMesh read_mesh(const YamlReader& r, const YAML::Node& m, const std::string& key,
                       const std::string& default_name) {
  r.allow_keys(m, key,
               {"file", "scale", "translate", "vertices", "faces", "name", "flat_angle", "motion"});
  TriangleMesh mesh;
  if (m["file"]) {
    if (m["vertices"] || m["faces"])
      r.fail(key, "takes either a file or vertices and faces, not both", m);
    const std::string rel = r.text(m["file"], key + ".file");
    const std::filesystem::path path = std::filesystem::path(r.file()).parent_path() / rel;
    if (const std::string problem = input_file_problem(path, kMaxMeshFileBytes); !problem.empty())
      r.fail(key + ".file", fmt::format("'{}' {}", path.string(), problem), m["file"]);
    try {
      mesh = read_stl(path);
    } catch (const StlError& e) {
      r.fail(key + ".file", e.what(), m["file"]);
    }
    double scale = 1.0;
    if (const YAML::Node sc = m["scale"]) {
      scale = positive(r, sc, key + ".scale");
      if (!std::isfinite(scale))
        r.fail(key + ".scale", "must be finite", sc);
    }
    const Vec3 shift =
        m["translate"] ? r.vector3(m["translate"], key + ".translate") : Vec3::Zero();
    for (Vec3& v : mesh.vertices)
      v = scale * v + shift;
  } else {
    if (m["scale"] || m["translate"])
      r.fail(key, "scale and translate apply to a mesh read from a file", m);
    const YAML::Node vs = r.child(m, key, "vertices"), fs = r.child(m, key, "faces");
    if (!vs.IsSequence() || vs.size() < 3)
      r.fail(key + ".vertices", "must be a list of at least three [x, y, z], m", vs);
    for (std::size_t k = 0; k < vs.size(); ++k)
      mesh.vertices.push_back(r.vector3(vs[k], fmt::format("{}.vertices[{}]", key, k)));
    if (!fs.IsSequence() || fs.size() == 0)
      r.fail(key + ".faces", "must be a list of [i, j, k], indices into vertices from 0", fs);
    for (std::size_t k = 0; k < fs.size(); ++k) {
      const std::string fk = fmt::format("{}.faces[{}]", key, k);
      if (!fs[k].IsSequence() || fs[k].size() != 3)
        r.fail(fk, "must be [i, j, k], three indices into vertices from 0", fs[k]);
      std::array<std::uint32_t, 3> f{};
      for (std::size_t c = 0; c < 3; ++c) {
        const double v = r.number(fs[k][c], fmt::format("{}[{}]", fk, c));
        if (!(v >= 0.0 && v < static_cast<double>(mesh.vertices.size())) || v != std::floor(v))
          r.fail(fk,
                 fmt::format("index {} is not one of the {} vertices (0 to {})", v,
                             mesh.vertices.size(), mesh.vertices.size() - 1),
                 fs[k]);
        f[c] = static_cast<std::uint32_t>(v);
      }
      mesh.faces.push_back(f);
    }
    mesh.source = "inline";
    // Equal coordinates are one vertex, as in a file: the mesh then knows which faces meet.
    std::vector<Vec3> corners;
    for (const auto& f : mesh.faces)
      for (std::uint32_t v : f)
        corners.push_back(mesh.vertices[v]);
    mesh.vertices.clear();
    mesh.faces.clear();
    weld_corners(corners, mesh);
  }
  // Far beyond any scene's size, a face's cross product overflows (its normal would be lost).
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k)
    if (!(mesh.vertices[k].cwiseAbs().maxCoeff() <= 1e9))
      r.fail(key,
             fmt::format("vertex {} ({}, {}, {}) is not finite or more than 1e9 m out (after scale "
                         "and translate)",
                         k, mesh.vertices[k].x(), mesh.vertices[k].y(), mesh.vertices[k].z()),
             m);
  // A face must span an area: its normal comes from its corners.
  for (std::size_t k = 0; k < mesh.faces.size(); ++k) {
    const auto& f = mesh.faces[k];
    const Vec3 &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]], &c = mesh.vertices[f[2]];
    const double longest =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (!((b - a).cross(c - a).norm() > 1e-12 * longest))
      r.fail(key,
             fmt::format("face {} has no area: its corners ({}, {}, {}), ({}, {}, {}), ({}, {}, "
                         "{}) are {}",
                         k, a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), c.x(), c.y(), c.z(),
                         f[0] == f[1] || f[1] == f[2] || f[0] == f[2] || a == b || b == c || a == c
                             ? "not distinct"
                             : "in a line"),
             m);
  }
  mesh.name = m["name"] ? r.text(m["name"], key + ".name") : default_name;
  if (const YAML::Node fa = m["flat_angle"]) {
    mesh.flat_angle = r.number(fa, key + ".flat_angle");
    if (!(mesh.flat_angle >= 1e-6 && mesh.flat_angle < 0.1))
      r.fail(key + ".flat_angle",
             fmt::format("must be at least 1e-6 and below 0.1 rad (a kink flatter than it counts "
                         "as flat; below 1e-6 the rounding of a flat mesh's corners is a kink), "
                         "got {}",
                         mesh.flat_angle),
             fa);
  }
  if (const YAML::Node mo = m["motion"])
    mesh.motion = read_motion(r, mo, key + ".motion", true, "mesh");
  return mesh;
}

// A wall's vibration needs steps short beside its period: at fewer than 20 steps a period the
// wall jumps between evaluations (and aliases at fewer than 2). Named by the wall's key.
void check_vibrations_resolved(const YamlReader& r, const Scene& s, double dt) {
  const auto check = [&](const WallMotion& m, const std::string& name) {
    // A wall's name is its key (walls[i]) unless the scene named it.
    const std::string key = name.starts_with("walls[") ? name : fmt::format("walls ('{}')", name);
    if (m.frequency > 0.0 && m.frequency * dt > 0.05)
      r.fail(key + ".motion.frequency",
             fmt::format("a vibration at {} Hz takes {:.3g} steps of {:.6g} s a period: at least "
                         "20 are needed (a step of at most {:.6g} s)",
                         m.frequency, 1.0 / (m.frequency * dt), dt, 0.05 / m.frequency));
  };
  for (std::size_t k = 0; k < s.walls.size(); ++k)
    check(s.walls[k].motion, s.walls[k].name);
  for (std::size_t k = 0; k < s.cylinders.size(); ++k)
    check(s.cylinders[k].motion, s.cylinders[k].name);
  for (std::size_t k = 0; k < s.meshes.size(); ++k)
    check(s.meshes[k].motion, s.meshes[k].name);
}

void read_walls(const YamlReader& r, const YAML::Node& n, Scene& s) {
  if (!n.IsSequence())
    r.fail("walls", "must be a list of {box: ...}, {plane: ...}, {cylinder: ...} or {mesh: ...}",
           n);
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string key = fmt::format("walls[{}]", i);
    r.allow_keys(n[i], key, {"box", "plane", "cylinder", "mesh"});
    if (n[i].size() != 1)
      r.fail(key, "must hold exactly one of 'box', 'plane', 'cylinder' or 'mesh'", n[i]);
    if (const YAML::Node c = n[i]["cylinder"]) {
      s.cylinders.push_back(read_cylinder(r, c, key + ".cylinder", key));
    } else if (const YAML::Node m = n[i]["mesh"]) {
      s.meshes.push_back(read_mesh(r, m, key + ".mesh", key));
    } else if (const YAML::Node b = n[i]["box"]) {
      r.allow_keys(b, key + ".box", {"min", "max"});
      const Vec3 lo = r.vector3(r.child(b, key + ".box", "min"), key + ".box.min");
      const Vec3 hi = r.vector3(r.child(b, key + ".box", "max"), key + ".box.max");
      if (!(hi.array() > lo.array()).all())
        r.fail(key + ".box", "max must exceed min in every coordinate", b);
      for (const PlaneWall& w : make_box(lo, hi))
        s.walls.push_back(w);
    } else {
      const YAML::Node p = n[i]["plane"];
      const std::string pk = key + ".plane";
      r.allow_keys(p, pk, {"point", "normal", "name", "surface_velocity", "opening", "motion"});
      PlaneWall w;
      w.point = r.vector3(r.child(p, pk, "point"), pk + ".point");
      w.normal = direction(r, p, pk, "normal");
      w.name = p["name"] ? r.text(p["name"], pk + ".name") : key;
      if (const YAML::Node v = p["surface_velocity"]) {
        // A belt moves in its plane; a velocity along the normal would move the plane itself
        // (a piston), which a plane wall does not do. Rounding of a velocity written in the
        // plane leaves a normal part of some 1e-16 of it; 1e-9 tells that from a mistake.
        const Vec3 u = r.vector3(v, pk + ".surface_velocity");
        if (!(std::abs(u.dot(w.normal)) <= 1e-9 * u.cwiseAbs().maxCoeff())) // no overflow
          r.fail(pk + ".surface_velocity",
                 fmt::format("must lie in the plane (its component along the normal is {:.6g} "
                             "m/s): the surface of a plane wall moves, the plane does not (a "
                             "piston: motion.velocity)",
                             u.dot(w.normal)),
                 v);
        w.surface_velocity = u - u.dot(w.normal) * w.normal;
      }
      if (const YAML::Node o = p["opening"]) {
        w.opening = positive(r, o, pk + ".opening");
        if (!std::isfinite(w.opening))
          r.fail(pk + ".opening", "must be finite", o);
      }
      if (const YAML::Node mo = p["motion"])
        w.motion = read_motion(r, mo, pk + ".motion", false, "plane");
      s.walls.push_back(w);
    }
  }
}

// true or false.
bool flag(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar() || (n.Scalar() != "true" && n.Scalar() != "false"))
    r.fail(key, "must be true or false", n);
  return n.Scalar() == "true";
}

// particles: {file: x_y_z_r.txt, material: name, columns: [x, y, z, r, ...]}: one particle a
// line, for scenes of many particles: its numbers (separated by spaces, tabs or commas) in the
// order of `columns` (default x y z r: at rest, of `material`); '#' starts a comment. Columns:
// x y z r (required), vx vy vz (m/s), wx wy wz (rad/s), material (a name on every line, in place
// of `material:`). The path is relative to the scene file. The bounds keep a wrong file
// (binary, endless) from hanging the reader: 1 GiB is some 15 million lines of 70 characters.
constexpr std::uintmax_t kMaxParticleFileBytes = std::uintmax_t{1} << 30;
constexpr std::size_t kMaxParticleLineLength = 1024;
constexpr std::array<const char*, 12> kParticleColumns = {
    "x", "y", "z", "r", "vx", "vy", "vz", "wx", "wy", "wz", "material", "fixed"};
void read_particle_file(const YamlReader& r, const YAML::Node& n, Scene& s) {
  r.allow_keys(n, "particles", {"file", "material", "columns"});
  const std::string rel = r.text(r.child(n, "particles", "file"), "particles.file");
  const auto material_named = [&](const std::string& name) {
    for (std::size_t m = 0; m < s.materials.size(); ++m)
      if (s.materials[m].name == name)
        return static_cast<int>(m);
    return -1;
  };
  // Each column: its index in kParticleColumns.
  std::vector<std::size_t> columns = {0, 1, 2, 3};
  if (const YAML::Node c = n["columns"]) {
    if (!c.IsSequence() || c.size() == 0)
      r.fail("particles.columns", "must be a list of column names", c);
    columns.clear();
    for (std::size_t i = 0; i < c.size(); ++i) {
      const std::string name = r.text(c[i], fmt::format("particles.columns[{}]", i));
      const auto at = std::find_if(kParticleColumns.begin(), kParticleColumns.end(),
                                   [&](const char* k) { return name == k; });
      if (at == kParticleColumns.end())
        r.fail(fmt::format("particles.columns[{}]", i),
               fmt::format("unknown column '{}' (known: {})", shown(name),
                           fmt::join(kParticleColumns, ", ")),
               c[i]);
      const auto k = static_cast<std::size_t>(at - kParticleColumns.begin());
      if (std::find(columns.begin(), columns.end(), k) != columns.end())
        r.fail(fmt::format("particles.columns[{}]", i),
               fmt::format("'{}' given twice", shown(name)), c[i]);
      columns.push_back(k);
    }
    for (std::size_t k = 0; k < 4; ++k)
      if (std::find(columns.begin(), columns.end(), k) == columns.end())
        r.fail("particles.columns",
               fmt::format("must include x, y, z and r (no '{}')", kParticleColumns[k]), c);
  }
  const bool material_column =
      std::find(columns.begin(), columns.end(), std::size_t{10}) != columns.end();
  int material = -1;
  if (material_column && n["material"])
    r.fail("particles.material",
           "the file has a material column: give the material there or here, not both",
           n["material"]);
  if (const YAML::Node m = n["material"]) {
    const std::string mat = r.text(m, "particles.material");
    material = material_named(mat);
    if (material < 0)
      r.fail("particles.material", fmt::format("unknown material '{}'", shown(mat)), m);
  } else if (!material_column) {
    r.fail("particles.material", "missing required key (or a material column)", n);
  }
  std::string layout; // as the messages show it: 'x y z r'
  for (std::size_t k : columns) {
    if (!layout.empty())
      layout += ' ';
    layout += kParticleColumns[k];
  }
  const std::filesystem::path path = std::filesystem::path(r.file()).parent_path() / rel;
  if (const std::string problem = input_file_problem(path, kMaxParticleFileBytes); !problem.empty())
    r.fail("particles.file", fmt::format("'{}' {}", path.string(), problem), n["file"]);
  std::ifstream in(path);
  if (!in)
    r.fail("particles.file", fmt::format("cannot open '{}'", path.string()), n["file"]);
  s.particles_file = path.string();
  int number = 0;
  const auto bad_line = [&](const std::string& problem) {
    r.fail("particles.file", fmt::format("{}:{}: {}", path.string(), number, problem), n["file"]);
  };
  // Lines are read into a fixed buffer, so a binary file's endless line is refused at the
  // bound instead of being gathered whole.
  std::array<char, kMaxParticleLineLength + 2> buf; // the line, its newline, a NUL
  while (true) {
    in.getline(buf.data(), static_cast<std::streamsize>(buf.size()));
    if (in.bad())
      bad_line("read error");
    if (in.fail() && in.eof() && in.gcount() == 0)
      break; // the end
    ++number;
    // gcount counts the newline, except on a last line without one.
    const std::string line(buf.data(), static_cast<std::size_t>(in.gcount()) - (in.eof() ? 0 : 1));
    if (in.fail() || line.size() > kMaxParticleLineLength) // failed: the buffer filled first
      bad_line(fmt::format("longer than {} characters: not a text file of '{}' lines",
                           kMaxParticleLineLength, layout));
    if (line.find('\0') != std::string::npos)
      bad_line(fmt::format("holds a NUL byte: not a text file of '{}' lines", layout));
    // Words split at spaces, tabs, CR and commas, up to a '#' (which may end a word: 0.1#c).
    std::vector<std::string_view> words;
    {
      const std::string_view text = std::string_view(line).substr(0, line.find('#'));
      const auto separator = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == ','; };
      for (std::size_t i = 0; i < text.size();) {
        while (i < text.size() && separator(text[i]))
          ++i;
        const std::size_t start = i;
        while (i < text.size() && !separator(text[i]))
          ++i;
        if (i > start)
          words.push_back(text.substr(start, i - start));
      }
    }
    if (words.empty())
      continue; // blank or a comment
    const auto expected = [&] {
      bad_line(fmt::format("expected '{}' with r > 0, got '{}'", layout, shown(line)));
    };
    if (words.size() < columns.size())
      expected();
    ParticleSpec p;
    p.material = material;
    std::array<double, 12> v{}; // x y z r vx vy vz wx wy wz (material) fixed
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (columns[i] == 10) {
        p.material = material_named(std::string(words[i]));
        if (p.material < 0)
          bad_line(fmt::format("unknown material '{}'", shown(words[i])));
        continue;
      }
      // A whole finite number (from_chars: no locale, no stream per word; a '+' allowed).
      std::string_view w = words[i];
      if (w.size() > 1 && w[0] == '+' && w[1] != '-')
        w.remove_prefix(1);
      double x = 0.0;
      const auto [end, error] = std::from_chars(w.data(), w.data() + w.size(), x);
      if (error != std::errc() || end != w.data() + w.size() || !std::isfinite(x))
        expected();
      v[columns[i]] = x;
    }
    if (words.size() > columns.size())
      bad_line(fmt::format("'{}' after '{}' (only a '#' comment may follow)",
                           shown(words[columns.size()]), layout));
    p.position = Vec3(v[0], v[1], v[2]);
    p.radius = v[3];
    p.velocity = Vec3(v[4], v[5], v[6]);
    p.angular_velocity = Vec3(v[7], v[8], v[9]);
    if (!(p.radius > 0.0))
      expected();
    if (v[11] != 0.0 && v[11] != 1.0)
      bad_line(fmt::format("fixed must be 0 or 1, got {}", v[11]));
    p.fixed = v[11] == 1.0;
    if (p.fixed && (p.velocity != Vec3::Zero() || p.angular_velocity != Vec3::Zero()))
      bad_line("a fixed particle is held at rest: its velocity and spin must be 0");
    if (p.angular_velocity != Vec3::Zero() && s.contact.tangential.law == TangentialLaw::None)
      bad_line("a spin, but no contact law here exerts torques (contact.tangential): it would "
               "never act or change");
    s.particles.push_back(p);
    if (in.eof())
      break;
  }
  if (s.particles.empty())
    r.fail("particles.file", fmt::format("'{}' holds no particles", path.string()), n["file"]);
  s.particles.shrink_to_fit(); // the scene keeps them for the run: not push_back's spare room
}

void read_particles(const YamlReader& r, const YAML::Node& n, Scene& s) {
  if (n.IsMap()) {
    read_particle_file(r, n, s);
    return;
  }
  if (!n.IsSequence() || n.size() == 0)
    r.fail("particles", "must be a non-empty list of {position, radius, material}", n);
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string key = fmt::format("particles[{}]", i);
    r.allow_keys(n[i], key,
                 {"position", "velocity", "angular_velocity", "radius", "material", "fixed"});
    ParticleSpec p;
    p.position = r.vector3(r.child(n[i], key, "position"), key + ".position");
    if (n[i]["velocity"])
      p.velocity = r.vector3(n[i]["velocity"], key + ".velocity");
    if (const YAML::Node w = n[i]["angular_velocity"]) {
      p.angular_velocity = r.vector3(w, key + ".angular_velocity");
      if (s.contact.tangential.law == TangentialLaw::None && p.angular_velocity != Vec3::Zero())
        r.fail(key + ".angular_velocity",
               "no contact law here exerts torques (contact.tangential), so a spin would never "
               "act or change: give a tangential law or drop it",
               w);
    }
    p.radius = positive(r, r.child(n[i], key, "radius"), key + ".radius");
    const YAML::Node mat = r.child(n[i], key, "material");
    const std::string name = r.text(mat, key + ".material");
    p.material = -1;
    for (std::size_t m = 0; m < s.materials.size(); ++m)
      if (s.materials[m].name == name)
        p.material = static_cast<int>(m);
    if (p.material < 0)
      r.fail(key + ".material", fmt::format("unknown material '{}'", shown(name)), mat);
    if (const YAML::Node f = n[i]["fixed"]) {
      p.fixed = flag(r, f, key + ".fixed");
      if (p.fixed && (p.velocity != Vec3::Zero() || p.angular_velocity != Vec3::Zero()))
        r.fail(key + ".fixed", "a fixed particle is held at rest: drop its velocity and spin", f);
    }
    s.particles.push_back(p);
  }
}

int material_index(const YamlReader& r, const Scene& s, const YAML::Node& n,
                   const std::string& key) {
  const std::string name = r.text(n, key);
  for (std::size_t m = 0; m < s.materials.size(); ++m)
    if (s.materials[m].name == name)
      return static_cast<int>(m);
  r.fail(key, fmt::format("unknown material '{}'", shown(name)), n);
}

// A truncation must keep this share of its distribution: draws by rejection then take at most
// 1000 tries a radius on average (and a bound this narrow is a mistake).
constexpr double kMinTruncatedMass = 1e-3;

// The share of a normal (mean mu, std sigma) in [lo, hi].
double normal_mass(double mu, double sigma, double lo, double hi) {
  const auto cdf = [&](double x) { return 0.5 * std::erfc(-(x - mu) / (sigma * std::sqrt(2.0))); };
  return cdf(hi) - cdf(lo);
}

// insert[i].radius: a number, or one of uniform / normal / log_normal / list.
SizeDistribution read_size_distribution(const YamlReader& r, const YAML::Node& n,
                                        const std::string& key) {
  SizeDistribution d;
  if (n.IsScalar()) {
    d.radius = positive(r, n, key);
    return d;
  }
  r.allow_keys(n, key, {"uniform", "normal", "log_normal", "list"});
  if (n.size() != 1)
    r.fail(key, "must be a radius, or hold exactly one of uniform, normal, log_normal, list", n);
  const auto bounded = [&](const YAML::Node& b, const std::string& k, double lo, double hi) {
    d.min = b["min"] ? positive(r, b["min"], k + ".min") : lo;
    d.max = b["max"] ? positive(r, b["max"], k + ".max") : hi;
    if (!(d.min > 0.0))
      r.fail(k + ".min", fmt::format("the default {} is not > 0: give min > 0", d.min), b);
    if (!(d.max > d.min))
      r.fail(k + ".max", fmt::format("must exceed min ({} m)", d.min), b);
  };
  // A truncation to [min, max] that keeps the share `mass` of its distribution.
  const auto keeps_enough = [&](double mass, const YAML::Node& b, const std::string& k) {
    if (!(mass >= kMinTruncatedMass))
      r.fail(k,
             fmt::format("[min, max] = [{}, {}] m holds less than {} of the distribution", d.min,
                         d.max, kMinTruncatedMass),
             b);
  };
  if (const YAML::Node u = n["uniform"]) {
    const std::string k = key + ".uniform";
    r.allow_keys(u, k, {"min", "max"});
    d.kind = SizeDistribution::Kind::Uniform;
    d.min = positive(r, r.child(u, k, "min"), k + ".min");
    d.max = positive(r, r.child(u, k, "max"), k + ".max");
    if (!(d.max > d.min))
      r.fail(k + ".max", fmt::format("must exceed min ({} m)", d.min), u["max"]);
  } else if (const YAML::Node g = n["normal"]) {
    const std::string k = key + ".normal";
    r.allow_keys(g, k, {"mean", "std", "min", "max"});
    d.kind = SizeDistribution::Kind::Normal;
    d.mean = positive(r, r.child(g, k, "mean"), k + ".mean");
    d.std = positive(r, r.child(g, k, "std"), k + ".std");
    bounded(g, k, d.mean - 3.0 * d.std, d.mean + 3.0 * d.std); // +- 3 std by default
    keeps_enough(normal_mass(d.mean, d.std, d.min, d.max), g, k);
  } else if (const YAML::Node l = n["log_normal"]) {
    const std::string k = key + ".log_normal";
    r.allow_keys(l, k, {"median", "sigma", "min", "max"});
    d.kind = SizeDistribution::Kind::LogNormal;
    d.median = positive(r, r.child(l, k, "median"), k + ".median");
    d.sigma = positive(r, r.child(l, k, "sigma"), k + ".sigma");
    if (d.sigma > 3.0)
      r.fail(k + ".sigma",
             fmt::format("{} spreads the radii over more than 1e15: at most 3", d.sigma),
             l["sigma"]);
    // ln r is normal: +- 6 sigma by default (1e-9 of the draws beyond).
    bounded(l, k, d.median * std::exp(-6.0 * d.sigma), d.median * std::exp(6.0 * d.sigma));
    keeps_enough(normal_mass(std::log(d.median), d.sigma, std::log(d.min), std::log(d.max)), l, k);
  } else {
    const YAML::Node t = n["list"];
    const std::string k = key + ".list";
    r.allow_keys(t, k, {"radii", "fractions", "basis"});
    d.kind = SizeDistribution::Kind::List;
    const YAML::Node rs = r.child(t, k, "radii"), fs = r.child(t, k, "fractions");
    if (!rs.IsSequence() || rs.size() == 0)
      r.fail(k + ".radii", "must be a non-empty list of radii", rs);
    if (!fs.IsSequence() || fs.size() != rs.size())
      r.fail(k + ".fractions",
             fmt::format("must be a list of {} fractions, one a radius", rs.size()), fs);
    double sum = 0.0;
    for (std::size_t i = 0; i < rs.size(); ++i) {
      d.radii.push_back(positive(r, rs[i], fmt::format("{}.radii[{}]", k, i)));
      const double f = r.number(fs[i], fmt::format("{}.fractions[{}]", k, i));
      if (f < 0.0)
        r.fail(fmt::format("{}.fractions[{}]", k, i), fmt::format("must be >= 0, got {}", f),
               fs[i]);
      d.fractions.push_back(f);
      sum += f;
    }
    if (!(std::abs(sum - 1.0) <= 1e-9))
      r.fail(k + ".fractions", fmt::format("must sum to 1, got {:.12g}", sum), fs);
    if (const YAML::Node b = t["basis"]) {
      const std::string v = r.text(b, k + ".basis");
      if (v != "number" && v != "volume")
        r.fail(k + ".basis", fmt::format("must be number or volume, got '{}'", shown(v)), b);
      d.by_volume = v == "volume";
    }
  }
  return d;
}

InsertRegion read_region(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  r.allow_keys(n, key, {"box", "cylinder"});
  if (n.size() != 1)
    r.fail(key, "must hold exactly one of box or cylinder", n);
  InsertRegion g;
  if (const YAML::Node b = n["box"]) {
    const std::string k = key + ".box";
    r.allow_keys(b, k, {"min", "max"});
    g.min = r.vector3(r.child(b, k, "min"), k + ".min");
    g.max = r.vector3(r.child(b, k, "max"), k + ".max");
    if (!(g.max.array() > g.min.array()).all())
      r.fail(k, "max must exceed min in every coordinate", b);
    return g;
  }
  const YAML::Node c = n["cylinder"];
  const std::string k = key + ".cylinder";
  r.allow_keys(c, k, {"base", "axis", "radius", "length"});
  g.kind = InsertRegion::Kind::Cylinder;
  g.base = r.vector3(r.child(c, k, "base"), k + ".base");
  g.axis = direction(r, c, k, "axis");
  g.radius = positive(r, r.child(c, k, "radius"), k + ".radius");
  g.length = positive(r, r.child(c, k, "length"), k + ".length");
  return g;
}

// insert: [{region, count | solid_fraction, radius, material, velocity, seed, attempts}]:
// particles placed at random in a region (scene/insertion.hpp), after the listed ones.
void read_insert(const YamlReader& r, const YAML::Node& n, Scene& s, const SceneLimits& limits) {
  if (!n.IsSequence() || n.size() == 0)
    r.fail("insert",
           "must be a non-empty list of {region, count or solid_fraction, radius, "
           "material}",
           n);
  long inserted = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string key = fmt::format("insert[{}]", i);
    const YAML::Node b = n[i];
    r.allow_keys(b, key,
                 {"region", "count", "solid_fraction", "radius", "material", "velocity", "seed",
                  "attempts", "fixed"});
    InsertSpec spec;
    spec.region = read_region(r, r.child(b, key, "region"), key + ".region");
    if (b["count"].IsDefined() == b["solid_fraction"].IsDefined())
      r.fail(key, "must hold exactly one of count or solid_fraction", b);
    // What the blocks before this one left of the limit.
    spec.max_count = limits.max_inserted - inserted;
    if (const YAML::Node c = b["count"]) {
      const long v = r.integer(c, key + ".count");
      if (v < 1 || v > spec.max_count)
        r.fail(key + ".count",
               fmt::format("must be from 1 to {}, got {}{}", spec.max_count, v,
                           inserted > 0 ? fmt::format(" ({} in all, {} inserted before)",
                                                      limits.max_inserted, inserted)
                                        : ""),
               c);
      spec.count = v;
    } else {
      const YAML::Node f = b["solid_fraction"];
      const double v = r.number(f, key + ".solid_fraction");
      // 0.74 is the densest packing of equal spheres; random placement stops well before it.
      if (!(v > 0.0 && v < 0.74))
        r.fail(key + ".solid_fraction", fmt::format("must be in (0, 0.74), got {}", v), f);
      spec.solid_fraction = v;
    }
    spec.size = read_size_distribution(r, r.child(b, key, "radius"), key + ".radius");
    spec.material = material_index(r, s, r.child(b, key, "material"), key + ".material");
    if (b["velocity"])
      spec.velocity = r.vector3(b["velocity"], key + ".velocity");
    if (const YAML::Node f = b["fixed"]) {
      spec.fixed = flag(r, f, key + ".fixed");
      if (spec.fixed && spec.velocity != Vec3::Zero())
        r.fail(key + ".fixed", "fixed particles are held at rest: drop the velocity", f);
    }
    if (const YAML::Node v = b["seed"]) {
      const long seed = r.integer(v, key + ".seed");
      if (seed < 0)
        r.fail(key + ".seed", fmt::format("must be >= 0, got {}", seed), v);
      spec.seed = static_cast<std::uint64_t>(seed);
    }
    if (const YAML::Node a = b["attempts"]) {
      const long v = r.integer(a, key + ".attempts");
      if (v < 1 || v > 1000000)
        r.fail(key + ".attempts", fmt::format("must be from 1 to 1000000, got {}", v), a);
      spec.attempts = v;
    }
    try {
      std::vector<ParticleSpec> placed =
          insert_particles(spec, s.particles, s.walls, s.periodic, s.cylinders, s.meshes);
      inserted += static_cast<long>(placed.size());
      s.particles.insert(s.particles.end(), placed.begin(), placed.end());
    } catch (const InsertionError& e) {
      r.fail(key, e.what(), b);
    }
  }
}

void read_time_step(const YamlReader& r, const YAML::Node& n, Scene& s) {
  r.allow_keys(n, "time_step", {"value", "fraction_of_collision_time", "rule"});
  if (n.size() != 1)
    r.fail("time_step", "must hold exactly one of value, fraction_of_collision_time, rule", n);
  TimeStepSpec& t = s.time_step;
  if (n["value"]) {
    t.kind = TimeStepSpec::Kind::Value;
    t.value = positive(r, n["value"], "time_step.value");
  } else if (n["fraction_of_collision_time"]) {
    t.kind = TimeStepSpec::Kind::FractionOfCollisionTime;
    t.value = positive(r, n["fraction_of_collision_time"], "time_step.fraction_of_collision_time");
  } else {
    const std::string rule = r.text(n["rule"], "time_step.rule");
    if (rule != "mfix")
      r.fail("time_step.rule", fmt::format("unknown rule '{}' (known: mfix)", shown(rule)),
             n["rule"]);
    t.kind = TimeStepSpec::Kind::MfixRule;
  }
}

Cadence read_cadence(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  Cadence c;
  if (n["every_steps"] && n["every_time"])
    r.fail(key, "give one of every_steps and every_time, not both", n);
  if (n["every_steps"]) {
    c.every_steps = r.integer(n["every_steps"], key + ".every_steps");
    if (c.every_steps < 1)
      r.fail(key + ".every_steps", "must be >= 1", n["every_steps"]);
  } else if (n["every_time"]) {
    c.every_time = positive(r, n["every_time"], key + ".every_time");
  } else {
    r.fail(key, "missing required key: every_steps or every_time", n);
  }
  return c;
}

// outlets: [{name, region: {box | cylinder | half_space: {point, normal}}}]
void read_outlets(const YamlReader& r, const YAML::Node& n, Scene& s) {
  if (!n.IsSequence() || n.size() == 0)
    r.fail("outlets", "must be a non-empty list of {name, region}", n);
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string key = fmt::format("outlets[{}]", i);
    r.allow_keys(n[i], key, {"name", "region"});
    Outlet o;
    o.name = n[i]["name"] ? r.text(n[i]["name"], key + ".name") : key;
    if (o.name.empty())
      r.fail(key + ".name", "must not be empty", n[i]["name"]);
    if (o.name.find_first_of(",\"\n\r") != std::string::npos)
      r.fail(key + ".name",
             "must not hold a comma, a quote or a line break (it is a field of discharge_csv)",
             n[i]["name"]);
    for (const Outlet& other : s.outlets)
      if (other.name == o.name)
        r.fail(key + ".name", fmt::format("'{}' names another outlet too", shown(o.name)),
               n[i]["name"]);
    const std::string rk = key + ".region";
    const YAML::Node g = r.child(n[i], key, "region");
    if (!g.IsMap() || g.size() != 1)
      r.fail(rk, "must hold exactly one of box, cylinder or half_space", g);
    if (const YAML::Node h = g["half_space"]) {
      r.allow_keys(g, rk, {"half_space"});
      const std::string hk = rk + ".half_space";
      r.allow_keys(h, hk, {"point", "normal"});
      o.region.kind = OutletRegion::Kind::HalfSpace;
      o.region.point = r.vector3(r.child(h, hk, "point"), hk + ".point");
      o.region.normal = direction(r, h, hk, "normal");
    } else {
      const InsertRegion b = read_region(r, g, rk);
      if (b.kind == InsertRegion::Kind::Box) {
        o.region.kind = OutletRegion::Kind::Box;
        o.region.min = b.min;
        o.region.max = b.max;
      } else {
        o.region.kind = OutletRegion::Kind::Cylinder;
        o.region.base = b.base;
        o.region.axis = b.axis;
        o.region.radius = b.radius;
        o.region.length = b.length;
      }
    }
    s.outlets.push_back(o);
  }
}

void read_outputs(const YamlReader& r, const YAML::Node& n, Scene& s) {
  r.allow_keys(n, "outputs", {"vtk", "trajectory_csv", "discharge_csv", "end_state"});
  // An output that is one file written when it is due: {file}, not empty.
  const auto file_of = [&](const YAML::Node& c, const std::string& key) {
    r.allow_keys(c, key, {"file"});
    std::string file = r.text(r.child(c, key, "file"), key + ".file");
    if (file.empty())
      r.fail(key + ".file", "must not be empty", c["file"]);
    return file;
  };
  if (const YAML::Node c = n["end_state"])
    s.outputs.end_state = EndStateOutput{file_of(c, "outputs.end_state")};
  if (const YAML::Node c = n["discharge_csv"])
    s.outputs.discharge_csv = DischargeCsvOutput{file_of(c, "outputs.discharge_csv")};
  if (const YAML::Node v = n["vtk"]) {
    const std::string key = "outputs.vtk";
    r.allow_keys(v, key, {"folder", "every_steps", "every_time", "format", "contacts"});
    VtkOutput out;
    out.folder = r.text(r.child(v, key, "folder"), key + ".folder");
    if (out.folder.empty())
      r.fail(key + ".folder", "must not be empty", v["folder"]);
    out.cadence = read_cadence(r, v, key);
    if (v["format"]) {
      const std::string f = r.text(v["format"], key + ".format");
      if (f == "binary")
        out.encoding = VtkEncoding::Binary;
      else if (f == "ascii")
        out.encoding = VtkEncoding::Ascii;
      else
        r.fail(key + ".format", fmt::format("must be 'binary' or 'ascii', got '{}'", shown(f)),
               v["format"]);
    }
    if (const YAML::Node c = v["contacts"]) {
      if (!c.IsScalar() || (c.Scalar() != "true" && c.Scalar() != "false"))
        r.fail(key + ".contacts", "must be true or false", c);
      out.contacts = c.Scalar() == "true";
    }
    s.outputs.vtk = out;
  }
  if (const YAML::Node c = n["trajectory_csv"]) {
    const std::string key = "outputs.trajectory_csv";
    r.allow_keys(c, key, {"file", "every_steps", "every_time"});
    TrajectoryCsvOutput out;
    out.file = r.text(r.child(c, key, "file"), key + ".file");
    if (out.file.empty())
      r.fail(key + ".file", "must not be empty", c["file"]);
    out.cadence = read_cadence(r, c, key);
    s.outputs.trajectory_csv = out;
  }
}

// checkpoint: {file, every_steps | every_time}.
void read_checkpoint(const YamlReader& r, const YAML::Node& n, Scene& s) {
  const std::string key = "checkpoint";
  r.allow_keys(n, key, {"file", "every_steps", "every_time"});
  CheckpointOutput out;
  out.file = r.text(r.child(n, key, "file"), key + ".file");
  if (out.file.empty())
    r.fail(key + ".file", "must not be empty", n["file"]);
  out.cadence = read_cadence(r, n, key);
  s.checkpoint = out;
}

// FNV-1a, 64 bits: a stable hash of bytes (std::hash may differ between builds).
std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = 14695981039346656037ull) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

// A node's value as text that depends on its values alone: keys sorted, comments and layout
// gone, every number written as its double in hexadecimal (1e5 and 100000.0 are one value).
std::string canonical(const YAML::Node& n) {
  switch (n.Type()) {
  case YAML::NodeType::Map: {
    std::vector<std::pair<std::string, std::string>> entries;
    for (const auto& kv : n)
      entries.emplace_back(kv.first.as<std::string>(), canonical(kv.second));
    std::sort(entries.begin(), entries.end());
    std::string out = "{";
    for (const auto& [k, v] : entries)
      out += fmt::format("{}:{}={},", k.size(), k, v); // length first: unambiguous
    return out + "}";
  }
  case YAML::NodeType::Sequence: {
    std::string out = "[";
    for (const auto& e : n)
      out += canonical(e) + ",";
    return out + "]";
  }
  case YAML::NodeType::Scalar: {
    const std::string& v = n.Scalar();
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (!v.empty() && end == v.c_str() + v.size())
      return fmt::format("{:a}", d);
    return fmt::format("{}:{}", v.size(), v);
  }
  default:
    return "~";
  }
}

// Scene::fingerprint: the keys that determine the numbers, each by the hash of its canonical
// value; the particles by their loaded values (a particle file's content, not its name).
void fill_fingerprint(const YAML::Node& root, Scene& s) {
  // The particles count by their loaded values below, inserted ones too.
  static const std::set<std::string> not_numbers = {
      "end_time", "outputs", "checkpoint", "stability_check", "particles", "insert", "energy"};
  for (const auto& kv : root) {
    const auto key = kv.first.as<std::string>();
    if (!not_numbers.contains(key))
      s.fingerprint.emplace_back(key, fnv1a(canonical(kv.second)));
  }
  std::uint64_t h = fnv1a("particles");
  for (const ParticleSpec& p : s.particles)
    h = fnv1a(fmt::format("{:a},{:a},{:a};{:a},{:a},{:a};{:a};{};{:a},{:a},{:a}{}\n",
                          p.position.x(), p.position.y(), p.position.z(), p.velocity.x(),
                          p.velocity.y(), p.velocity.z(), p.radius, p.material,
                          p.angular_velocity.x(), p.angular_velocity.y(), p.angular_velocity.z(),
                          p.fixed ? ";fixed" : ""),
              h);
  s.fingerprint.emplace_back("particles", h);
  // A mesh file's triangles count by their loaded corners (after scale and translate): a resumed
  // run's wall histories are keyed by triangle.
  std::uint64_t m = fnv1a("meshes");
  for (const TriangleMesh& mesh : s.meshes)
    for (const auto& f : mesh.faces)
      for (std::uint32_t v : f)
        m = fnv1a(fmt::format("{:a},{:a},{:a};", mesh.vertices[v].x(), mesh.vertices[v].y(),
                              mesh.vertices[v].z()),
                  m);
  if (!s.meshes.empty())
    s.fingerprint.emplace_back("meshes", m);
  std::sort(s.fingerprint.begin(), s.fingerprint.end());
}

Scene read_scene(const YamlReader& r, const YAML::Node& root, const SceneLimits& limits) {
  r.allow_keys(root, "",
               {"gravity",
                "materials",
                "contact",
                "walls",
                "particles",
                "insert",
                "gas",
                "integrator",
                "time_step",
                "end_time",
                "outputs",
                "checkpoint",
                "neighbor_search",
                "threads",
                "allow_initial_overlap",
                "allow_initial_wall_overlap",
                "stability_check",
                "energy",
                "periodic",
                "outlets"});
  Scene s;
  s.source = r.file();
  if (root["gravity"])
    s.gravity = r.vector3(root["gravity"], "gravity");
  read_materials(r, r.child(root, "", "materials"), s);
  read_contact(r, r.child(root, "", "contact"), s);
  if (root["walls"])
    read_walls(r, root["walls"], s);
  if (root["periodic"])
    read_periodic(r, root["periodic"], s);
  if (root["particles"] || !root["insert"])
    read_particles(r, r.child(root, "", "particles"), s);
  if (root["insert"])
    read_insert(r, root["insert"], s, limits);
  if (root["gas"])
    read_gas(r, root["gas"], s);
  if (root["neighbor_search"])
    read_neighbor_search(r, root["neighbor_search"], s);
  if (root["threads"]) {
    const long t = r.integer(root["threads"], "threads");
    if (t < 1 || t > kMaxThreads)
      r.fail("threads", fmt::format("must be from 1 to {}, got {}", kMaxThreads, t),
             root["threads"]);
    s.threads = static_cast<int>(t);
  }
  if (const YAML::Node c = root["stability_check"]) {
    const std::string v = r.text(c, "stability_check");
    if (v == "refuse")
      s.stability_check = Scene::StabilityPolicy::Refuse;
    else if (v == "warn")
      s.stability_check = Scene::StabilityPolicy::Warn;
    else if (v == "off")
      s.stability_check = Scene::StabilityPolicy::Off;
    else
      r.fail("stability_check", fmt::format("must be refuse, warn or off, got '{}'", shown(v)), c);
  }
  if (const YAML::Node a = root["allow_initial_wall_overlap"])
    r.fail("allow_initial_wall_overlap",
           "replaced by allow_initial_overlap, which allows particles that start overlapping "
           "walls or each other",
           a);
  if (const YAML::Node a = root["allow_initial_overlap"]) {
    if (!a.IsScalar() || (a.Scalar() != "true" && a.Scalar() != "false"))
      r.fail("allow_initial_overlap", "must be true or false", a);
    s.allow_initial_overlap = a.Scalar() == "true";
  }
  if (const YAML::Node e = root["energy"]) {
    if (!e.IsScalar() || (e.Scalar() != "true" && e.Scalar() != "false"))
      r.fail("energy", "must be true or false", e);
    s.energy = e.Scalar() == "true";
    if (s.energy && s.gas)
      r.fail("energy",
             "the energy balance does not include the work of a gas; remove `gas` or "
             "`energy`",
             e);
  }
  const YAML::Node integ = r.child(root, "", "integrator");
  const std::string name = r.text(integ, "integrator");
  const auto kind = integrator_from_string(name);
  if (!kind)
    r.fail("integrator",
           fmt::format("unknown integrator '{}' (known: {})", shown(name),
                       fmt::join(integrator_names(), ", ")),
           integ);
  s.integrator = *kind;
  read_time_step(r, r.child(root, "", "time_step"), s);
  s.end_time = positive(r, r.child(root, "", "end_time"), "end_time");
  if (root["outlets"])
    read_outlets(r, root["outlets"], s);
  if (root["outputs"])
    read_outputs(r, root["outputs"], s);
  // A particle that starts in an outlet would leave at the first step: a region drawn the wrong
  // way round, most likely (a half-space's normal points into what it takes).
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    for (const Outlet& o : s.outlets)
      if (o.region.contains(s.particles[i].position))
        r.fail(fmt::format("particles[{}].position", i),
               fmt::format("starts inside outlet '{}', which would take it out at the first step "
                           "(a half-space holds the side its normal points to)",
                           shown(o.name)));
  if (s.outputs.end_state)
    for (const Material& m : s.materials)
      if (!writable_material_name(m.name))
        r.fail("outputs.end_state",
               fmt::format("material '{}' cannot be a word of the end state's material column "
                           "(a particle file's words are split at spaces, tabs, commas and '#'): "
                           "rename it",
                           shown(m.name)),
               root["outputs"]["end_state"]);
  if (s.outputs.discharge_csv && s.outlets.empty())
    r.fail("outputs.discharge_csv", "the scene has no outlets: nothing can leave it",
           root["outputs"]["discharge_csv"]);
  if (root["checkpoint"])
    read_checkpoint(r, root["checkpoint"], s);
  // A checkpoint holds the scene's particles, all of them; a run that loses some through an
  // outlet cannot be resumed from one yet.
  if (s.checkpoint && !s.outlets.empty())
    r.fail("checkpoint", "not yet with outlets: a resumed run would need the particles that left",
           root["checkpoint"]);
  validate_scene(s);
  fill_fingerprint(root, s);
  return s;
}

// Periodic axes: no wall may cross one (a plane whose normal has a part along a periodic axis
// would cut the box), and each pair must meet one image only: the box longer than twice the
// longest reach of a listed pair, 2 (2 r_max + skin), so that no particle is ever within reach of
// two images of another, and the neighbour lists' image shifts hold between rebuilds.
void check_periodic(const Scene& s) {
  if (!s.periodic.any())
    return;
  const YamlReader r(s.source);
  const char* const names[3] = {"x", "y", "z"};
  double r_max = 0.0;
  for (const ParticleSpec& p : s.particles)
    r_max = std::max(r_max, p.radius);
  const double skin = scene_has_pair_contacts(s) ? resolve_skin(s) : 0.0;
  for (int a = 0; a < 3; ++a) {
    if (!s.periodic.periodic[static_cast<std::size_t>(a)])
      continue;
    const std::string key = std::string("periodic.") + names[a];
    for (const PlaneWall& w : s.walls)
      if (std::abs(w.normal[a]) > 1e-12)
        r.fail(key, fmt::format("wall '{}' has a normal with a component {:.6g} along {}: a "
                                "plane across a periodic axis would cut the box; make the wall "
                                "parallel to {} or the axis not periodic",
                                shown(w.name), w.normal[a], names[a], names[a]));
    if (!s.meshes.empty())
      r.fail(key, fmt::format("mesh wall '{}' with a periodic axis: meshes are not repeated "
                              "across the periodic faces (not supported yet)",
                              shown(s.meshes.front().name)));
    for (const CylinderWall& c : s.cylinders)
      if (std::abs(c.axis[a]) < 1.0 - 1e-12)
        r.fail(key,
               fmt::format("cylinder '{}' has an axis ({:.6g}, {:.6g}, {:.6g}) not along {}: "
                           "it would cut the periodic box; make its axis {} or the axis not "
                           "periodic",
                           shown(c.name), c.axis.x(), c.axis.y(), c.axis.z(), names[a], names[a]));
    const double need = 2.0 * (2.0 * r_max + skin), length = s.periodic.length(a);
    // Far outside, wrapping would lose the position's digits (and stops at 1e6 lengths).
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      const double x = s.particles[i].position[a];
      if (!(std::abs(x - s.periodic.lo[a]) <= 1e3 * length))
        r.fail(fmt::format("particles[{}].position", i),
               fmt::format("{} = {} m is more than 1000 box lengths from the periodic box "
                           "[{}, {}]",
                           names[a], x, s.periodic.lo[a], s.periodic.hi[a]));
    }
    if (!(length > need))
      r.fail(key, fmt::format("the box is {:.6g} m long along {}, and must be longer than 2 (2 "
                              "r_max + skin) = {:.6g} m (r_max {:.6g} m, skin {:.6g} m), so "
                              "that a particle meets one image of another only",
                              length, names[a], need, r_max, skin));
  }
}

} // namespace

void validate_scene(const Scene& s) {
  const YamlReader r(s.source);
  check_representable(s); // before anything computes with the positions and masses
  // Two particles with the same centre have no contact normal: refuse, naming both.
  {
    std::vector<std::size_t> order(s.particles.size());
    for (std::size_t i = 0; i < order.size(); ++i)
      order[i] = i;
    const auto key = [&](std::size_t i) {
      const Vec3& x = s.particles[i].position;
      return std::tuple(x.x(), x.y(), x.z());
    };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return key(a) < key(b) || (key(a) == key(b) && a < b);
    });
    for (std::size_t k = 1; k < order.size(); ++k)
      if (key(order[k]) == key(order[k - 1]))
        r.fail(fmt::format("particles[{}].position", std::max(order[k], order[k - 1])),
               fmt::format("has the same centre as particles[{}]: two particles cannot start "
                           "at one point",
                           std::min(order[k], order[k - 1])));
  }
  check_periodic(s);
  check_initial_overlaps(s);
  if (s.gas) {
    if (!(s.gas->density > 0.0 && std::isfinite(s.gas->density)))
      r.fail("gas.density", fmt::format("must be > 0, got {}", s.gas->density));
    if (!(s.gas->viscosity > 0.0 && std::isfinite(s.gas->viscosity)))
      r.fail("gas.viscosity", fmt::format("must be > 0, got {}", s.gas->viscosity));
    if (!s.gas->velocity.allFinite())
      r.fail("gas.velocity", "must be finite");
  }
  if (s.time_step.kind == TimeStepSpec::Kind::MfixRule && s.contact.law == NormalLaw::Hertz)
    r.fail("time_step", "MFIX's rule takes the linear spring-dashpot's collision time; for "
                        "Hertz give time_step.value or fraction_of_collision_time");
  if (s.time_step.kind != TimeStepSpec::Kind::Value) {
    // A Hertz contact's duration shrinks as the impact speed grows (as v^(-1/5)): the fraction
    // is of the collision at the fastest impact the scene allows (reachable_speed), the
    // shortest, so the rule errs on the safe side.
    const double dt = resolve_time_step(s);
    if (!std::isfinite(dt))
      r.fail("time_step",
             s.contact.law == NormalLaw::Hertz
                 ? "no contact of the scene can reach a speed (nothing moves and nothing falls), "
                   "and a Hertz collision time needs one: give time_step.value"
                 : "the scene has no possible contact, so no collision time to take a "
                   "fraction of: give time_step.value");
  }
  check_run_length(s, resolve_time_step(s));
  check_vibrations_resolved(r, s, resolve_time_step(s));
  if (resolve_time_step(s) >= s.end_time)
    r.fail("time_step", fmt::format("the step {} s is not shorter than end_time {} s",
                                    resolve_time_step(s), s.end_time));
  check_output_cadences(s);
}

Scene parse_scene(const std::string& text, const std::string& source_name,
                  const SceneLimits& limits) {
  const YamlReader r(source_name);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source_name, "(syntax)", e.msg, e.mark.line);
  }
  if (!root.IsDefined() || root.IsNull())
    r.fail("(document)", "the file is empty");
  try {
    return read_scene(r, root, limits);
  } catch (const YAML::Exception& e) {
    // Anything yaml-cpp throws past the checks above still becomes a one-line error.
    throw InputError(source_name, "(document)", e.msg, e.mark.line);
  }
}

Scene load_scene(const std::string& path, const SceneLimits& limits) {
  const YAML::Node root = load_yaml_file(path);
  try {
    return read_scene(YamlReader(path), root, limits);
  } catch (const YAML::Exception& e) {
    throw InputError(path, "(document)", e.msg, e.mark.line);
  }
}

} // namespace vdem
