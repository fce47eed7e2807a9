#include "io/simulation_state.h"

#include <algorithm>
#include <type_traits>
#include <unordered_map>

namespace fiberdem {

namespace {

using h5::Dims;

// Vectors of 3 (Vec3, float vectors: a float is exact as a double) as (n, 3) rows.
template <class V>
std::vector<double> rows3(const std::vector<V>& v) {
  std::vector<double> out(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int d = 0; d < 3; ++d)
      out[3 * i + d] = static_cast<double>(v[i][d]);
  return out;
}

std::vector<double> quat_rows(const std::vector<Quat>& q) {
  std::vector<double> out(4 * q.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    out[4 * i + 0] = q[i].w();
    out[4 * i + 1] = q[i].x();
    out[4 * i + 2] = q[i].y();
    out[4 * i + 3] = q[i].z();
  }
  return out;
}

template <class T>
std::vector<std::int64_t> ints(const std::vector<T>& v) {
  return std::vector<std::int64_t>(v.begin(), v.end());
}

void put(h5::File& f, const std::string& path, const std::vector<double>& data, std::size_t cols) {
  const std::uint64_t rows = cols ? data.size() / cols : 0;
  f.write_dataset(path, data, cols == 1 ? Dims{rows} : Dims{rows, cols});
}

void put(h5::File& f, const std::string& path, const std::vector<std::int64_t>& data,
         std::size_t cols) {
  const std::uint64_t rows = cols ? data.size() / cols : 0;
  f.write_dataset(path, data, cols == 1 ? Dims{rows} : Dims{rows, cols});
}

// Reads a dataset of `rows` rows of `cols` values (rows = npos: any number), as doubles
// or as int64.
template <class T>
std::vector<T> read_rows(const h5::File& f, const std::string& path, std::size_t cols,
                         std::size_t rows) {
  Dims dims;
  std::vector<T> v;
  if constexpr (std::is_same_v<T, double>)
    v = f.read_doubles(path, &dims);
  else
    v = f.read_ints(path, &dims);
  const std::size_t n = dims.empty() ? 0 : dims[0];
  if ((rows != std::string::npos && n != rows) || v.size() != n * cols)
    throw h5::H5Error("HDF5 file '" + f.path() + "': checkpoint dataset '" + path + "' has " +
                      std::to_string(v.size()) + " values, not " +
                      std::to_string((rows == std::string::npos ? n : rows) * cols));
  return v;
}

std::vector<double> get(const h5::File& f, const std::string& path, std::size_t cols,
                        std::size_t rows = std::string::npos) {
  return read_rows<double>(f, path, cols, rows);
}

std::vector<std::int64_t> get_ints(const h5::File& f, const std::string& path, std::size_t cols,
                                   std::size_t rows = std::string::npos) {
  return read_rows<std::int64_t>(f, path, cols, rows);
}

std::vector<Vec3> vec3s(const std::vector<double>& v) {
  std::vector<Vec3> out(v.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  return out;
}

std::vector<Quat> quats(const std::vector<double>& v) {
  std::vector<Quat> out(v.size() / 4);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = Quat(v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]);
  return out;
}

template <class T>
std::vector<T> cast(const std::vector<std::int64_t>& v) {
  return std::vector<T>(v.begin(), v.end());
}

void write_elements(h5::File& f, const std::string& g, const ElementStore& s) {
  put(f, g + "/position", rows3(s.position), 3);
  put(f, g + "/orientation", quat_rows(s.orientation), 4);
  put(f, g + "/velocity", rows3(s.velocity), 3);
  put(f, g + "/angular_velocity", rows3(s.angular_velocity), 3);
  put(f, g + "/force", rows3(s.force), 3);
  put(f, g + "/torque", rows3(s.torque), 3);
  put(f, g + "/radius", s.radius, 1);
  put(f, g + "/half_length", s.half_length, 1);
  put(f, g + "/mass", s.mass, 1);
  put(f, g + "/inertia_axial", s.inertia_axial, 1);
  put(f, g + "/inertia_transverse", s.inertia_transverse, 1);
  put(f, g + "/fiber", ints(s.fiber), 1);
  put(f, g + "/id", s.id, 1);
  put(f, g + "/fixed", ints(s.fixed), 1);
  put(f, g + "/first", ints(s.first), 1);
  if (s.has_external_loads()) {
    put(f, g + "/external_force", rows3(s.external_force), 3);
    put(f, g + "/external_torque", rows3(s.external_torque), 3);
  }
}

ElementStore read_elements(const h5::File& f, const std::string& g) {
  ElementStore s;
  s.position = vec3s(get(f, g + "/position", 3));
  const std::size_t n = s.position.size();
  s.orientation = quats(get(f, g + "/orientation", 4, n));
  s.update_axes();  // derived, not stored
  s.velocity = vec3s(get(f, g + "/velocity", 3, n));
  s.angular_velocity = vec3s(get(f, g + "/angular_velocity", 3, n));
  s.force = vec3s(get(f, g + "/force", 3, n));
  s.torque = vec3s(get(f, g + "/torque", 3, n));
  s.radius = get(f, g + "/radius", 1, n);
  s.half_length = get(f, g + "/half_length", 1, n);
  s.mass = get(f, g + "/mass", 1, n);
  s.inertia_axial = get(f, g + "/inertia_axial", 1, n);
  s.inertia_transverse = get(f, g + "/inertia_transverse", 1, n);
  s.fiber = cast<std::int32_t>(get_ints(f, g + "/fiber", 1, n));
  s.id = get_ints(f, g + "/id", 1, n);
  s.fixed = cast<std::uint8_t>(get_ints(f, g + "/fixed", 1, n));
  s.first = cast<std::size_t>(get_ints(f, g + "/first", 1));
  if (f.exists(g + "/external_force")) {
    s.external_force = vec3s(get(f, g + "/external_force", 3, n));
    s.external_torque = vec3s(get(f, g + "/external_torque", 3, n));
  }
  return s;
}

constexpr std::size_t kBondParamFields = 9;

void write_bonds(h5::File& f, const std::string& g, const BondStore& b) {
  put(f, g + "/active", ints(b.active), 1);
  put(f, g + "/param_index", ints(b.param_index), 1);
  std::vector<double> table;
  for (const BondParams& p : b.param_table)
    table.insert(table.end(), {p.stiffness_normal, p.stiffness_shear, p.stiffness_bend,
                               p.stiffness_twist, p.damping_normal, p.damping_shear, p.damping_bend,
                               p.damping_twist, p.rest_length});
  put(f, g + "/param_table", table, kBondParamFields);
  put(f, g + "/rest_rotation", quat_rows(b.rest_rotation), 4);
  put(f, g + "/axial_force", b.axial_force, 1);
}

BondStore read_bonds(const h5::File& f, const std::string& g) {
  BondStore b;
  b.active = cast<std::uint8_t>(get_ints(f, g + "/active", 1));
  const std::size_t n = b.active.size();
  b.param_index = cast<std::uint32_t>(get_ints(f, g + "/param_index", 1, n));
  const std::vector<double> t = get(f, g + "/param_table", kBondParamFields);
  for (std::size_t k = 0; k < t.size(); k += kBondParamFields)
    b.param_table.push_back(BondParams{t[k], t[k + 1], t[k + 2], t[k + 3], t[k + 4], t[k + 5],
                                       t[k + 6], t[k + 7], t[k + 8]});
  b.rest_rotation = quats(get(f, g + "/rest_rotation", 4, n));
  b.axial_force = get(f, g + "/axial_force", 1, n);
  return b;
}

constexpr std::size_t kWallFields = 14;

void write_walls(h5::File& f, const std::string& path, const std::vector<Wall>& walls) {
  std::vector<double> v;
  for (const Wall& w : walls) {
    for (const Vec3* x : {&w.plane.point, &w.plane.normal, &w.velocity, &w.force})
      v.insert(v.end(), {x->x(), x->y(), x->z()});
    v.insert(v.end(), {w.normal_stiffness, static_cast<double>(w.contacts)});
  }
  put(f, path, v, kWallFields);
}

std::vector<Wall> read_walls(const h5::File& f, const std::string& path) {
  const std::vector<double> v = get(f, path, kWallFields);
  std::vector<Wall> walls(v.size() / kWallFields);
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const double* r = &v[k * kWallFields];
    Wall& w = walls[k];
    w.plane.point = Vec3(r[0], r[1], r[2]);
    w.plane.normal = Vec3(r[3], r[4], r[5]);
    w.velocity = Vec3(r[6], r[7], r[8]);
    w.force = Vec3(r[9], r[10], r[11]);
    w.normal_stiffness = r[12];
    w.contacts = static_cast<int>(r[13]);
  }
  return walls;
}

void write_records(h5::File& f, const std::string& g, const std::vector<SavedStates::Record>& r) {
  std::vector<std::int64_t> keys;
  std::vector<double> springs;
  for (const auto& [key, state] : r) {
    keys.insert(keys.end(), {key.low, key.high});
    springs.insert(springs.end(), state.spring.begin(), state.spring.end());
  }
  put(f, g + "/keys", keys, 2);
  put(f, g + "/springs", springs, 3);
}

std::vector<SavedStates::Record> read_records(const h5::File& f, const std::string& g) {
  const std::vector<std::int64_t> keys = get_ints(f, g + "/keys", 2);
  const std::vector<double> springs = get(f, g + "/springs", 3, keys.size() / 2);
  std::vector<SavedStates::Record> r(keys.size() / 2);
  for (std::size_t k = 0; k < r.size(); ++k) {
    r[k].first = PairKey{keys[2 * k], keys[2 * k + 1]};
    r[k].second.spring = {springs[3 * k], springs[3 * k + 1], springs[3 * k + 2]};
  }
  return r;
}

// Wall contacts by (element id, wall, end): the state and what the last pass reported.
void write_wall_contacts(h5::File& f, const std::string& g, const std::vector<WallContact>& c,
                         const ElementStore& s) {
  std::vector<std::int64_t> keys;
  std::vector<double> values;
  for (const WallContact& w : c) {
    keys.insert(keys.end(), {s.id[w.element], w.wall, w.end});
    values.insert(values.end(), w.state.spring.begin(), w.state.spring.end());
    values.insert(values.end(), w.on_wall.begin(), w.on_wall.end());
    values.insert(values.end(), {w.normal_force, w.stiffness});
  }
  put(f, g + "/keys", keys, 3);
  put(f, g + "/values", values, 8);
}

std::vector<WallContact> read_wall_contacts(const h5::File& f, const std::string& g,
                                            const ElementStore& s) {
  const std::vector<std::int64_t> keys = get_ints(f, g + "/keys", 3);
  const std::size_t n = keys.size() / 3;
  const std::vector<double> v = get(f, g + "/values", 8, n);
  std::unordered_map<std::int64_t, std::uint32_t> index_of;
  for (std::size_t i = 0; i < s.size(); ++i)
    index_of[s.id[i]] = static_cast<std::uint32_t>(i);
  std::vector<WallContact> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto it = index_of.find(keys[3 * k]);
    if (it == index_of.end())
      throw h5::H5Error("HDF5 file '" + f.path() + "': checkpoint wall contact of element id " +
                        std::to_string(keys[3 * k]) + ", which is not in the store");
    WallContact& w = out[k];
    w.element = it->second;
    w.wall = static_cast<std::uint16_t>(keys[3 * k + 1]);
    w.end = static_cast<std::uint8_t>(keys[3 * k + 2]);
    const double* r = &v[8 * k];
    w.state.spring = {r[0], r[1], r[2]};
    w.on_wall = {r[3], r[4], r[5]};
    w.normal_force = r[6];
    w.stiffness = r[7];
  }
  // The pass keeps them sorted by (element, wall, end) of the store.
  std::sort(out.begin(), out.end(), [](const WallContact& a, const WallContact& b) {
    return a.element != b.element ? a.element < b.element
           : a.wall != b.wall     ? a.wall < b.wall
                                  : a.end < b.end;
  });
  return out;
}

void write_neighbors(h5::File& f, const std::string& g, const NeighborListState& n) {
  f.write_attribute(g, "skin", n.skin);
  f.write_attribute(g, "end_error", n.end_error);
  f.write_attribute(g, "builds", n.builds);
  std::vector<std::int64_t> pairs;
  for (const ElementPair& p : n.pairs)
    pairs.insert(pairs.end(), {p.i, p.j});
  put(f, g + "/pairs", pairs, 2);
  put(f, g + "/end_a", rows3(n.end_a), 3);
  put(f, g + "/end_b", rows3(n.end_b), 3);
}

std::vector<Eigen::Vector3f> float_rows(const std::vector<double>& v) {
  std::vector<Eigen::Vector3f> out(v.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = Eigen::Vector3f(static_cast<float>(v[3 * i]), static_cast<float>(v[3 * i + 1]),
                             static_cast<float>(v[3 * i + 2]));
  return out;
}

NeighborListState read_neighbors(const h5::File& f, const std::string& g, std::size_t elements) {
  NeighborListState n;
  n.skin = f.read_double_attribute(g, "skin");
  n.end_error = f.read_double_attribute(g, "end_error");
  n.builds = static_cast<std::uint64_t>(f.read_int_attribute(g, "builds"));
  const std::vector<std::int64_t> pairs = get_ints(f, g + "/pairs", 2);
  for (std::size_t k = 0; k + 1 < pairs.size(); k += 2)
    n.pairs.push_back(
        {static_cast<std::uint32_t>(pairs[k]), static_cast<std::uint32_t>(pairs[k + 1])});
  n.end_a = float_rows(get(f, g + "/end_a", 3, elements));
  n.end_b = float_rows(get(f, g + "/end_b", 3, elements));
  return n;
}

void write_time_step(h5::File& f, const std::string& g, const TimeStepChoice& t) {
  f.write_attribute(g, "time_step", t.time_step);
  f.write_attribute(g, "set_by", t.set_by);
  f.write_attribute(g, "stability_limit", t.stability_limit);
  std::string names;
  std::vector<double> values;  // seconds, safety
  for (const TimeStepLimit& l : t.limits) {
    names += l.name + "\n";
    values.insert(values.end(), {l.seconds, l.safety});
  }
  f.write_attribute(g, "limit_names", names);
  put(f, g + "/limits", values, 2);
}

TimeStepChoice read_time_step(const h5::File& f, const std::string& g) {
  TimeStepChoice t;
  t.time_step = f.read_double_attribute(g, "time_step");
  t.set_by = f.read_string_attribute(g, "set_by");
  t.stability_limit = f.read_double_attribute(g, "stability_limit");
  const std::string names = f.read_string_attribute(g, "limit_names");
  const std::vector<double> values = get(f, g + "/limits", 2);
  std::size_t begin = 0;
  for (std::size_t k = 0; k + 1 < values.size(); k += 2) {
    const std::size_t end = names.find('\n', begin);
    t.limits.push_back({names.substr(begin, end - begin), values[k], values[k + 1]});
    begin = end == std::string::npos ? names.size() : end + 1;
  }
  return t;
}

}  // namespace

void write_simulation_state(h5::File& f, const std::string& g, const SimulationState& s) {
  write_elements(f, g + "/elements", s.elements);
  write_bonds(f, g + "/bonds", s.bonds);
  write_walls(f, g + "/walls", s.walls);
  write_neighbors(f, g + "/neighbor_list", s.neighbors);
  write_records(f, g + "/pair_history", s.pair_history);
  write_records(f, g + "/joint_history", s.joint_history);
  write_wall_contacts(f, g + "/wall_contacts", s.wall_contacts, s.elements);
  write_time_step(f, g + "/time_step", s.time_step);
  f.write_attribute(g, "time", s.time);
  f.write_attribute(g, "steps", s.steps);
  f.write_attribute(g, "global_damping", s.global_damping);
  put(f, g + "/gravity", rows3(std::vector<Vec3>{s.gravity}), 3);
  f.write_attribute(g, "skin", s.skin);
  f.write_attribute(g, "reorder_interval", s.reorder_interval);
  f.write_attribute(g, "last_reorder", s.last_reorder);
  f.write_attribute(g, "reorders", s.reorders);
  if (s.track_energy) {
    const EnergyLedger& e = s.energy;
    put(f, g + "/energy_ledger",
        std::vector<double>{e.boundary_work, e.load_work, e.contact_damping, e.friction,
                            e.bond_damping, e.global_damping},
        1);
  }
}

SimulationState read_simulation_state(const h5::File& f, const std::string& g) {
  SimulationState s;
  s.elements = read_elements(f, g + "/elements");
  s.bonds = read_bonds(f, g + "/bonds");
  s.walls = read_walls(f, g + "/walls");
  s.neighbors = read_neighbors(f, g + "/neighbor_list", s.elements.size());
  s.pair_history = read_records(f, g + "/pair_history");
  s.joint_history = read_records(f, g + "/joint_history");
  s.wall_contacts = read_wall_contacts(f, g + "/wall_contacts", s.elements);
  s.time_step = read_time_step(f, g + "/time_step");
  s.time = f.read_double_attribute(g, "time");
  auto count = [&](const char* name) {
    return static_cast<std::uint64_t>(f.read_int_attribute(g, name));
  };
  s.steps = count("steps");
  s.global_damping = f.read_double_attribute(g, "global_damping");
  s.gravity = vec3s(get(f, g + "/gravity", 3, 1))[0];
  s.skin = f.read_double_attribute(g, "skin");
  s.reorder_interval = count("reorder_interval");
  s.last_reorder = count("last_reorder");
  s.reorders = count("reorders");
  s.track_energy = f.exists(g + "/energy_ledger");
  if (s.track_energy) {
    const std::vector<double> e = get(f, g + "/energy_ledger", 1, 6);
    s.energy = {e[0], e[1], e[2], e[3], e[4], e[5]};
  }
  return s;
}

}  // namespace fiberdem
