#include "drivers/triaxial_checkpoint.h"

namespace fiberdem {

namespace {

constexpr const char* kGroup = "/triaxial";

}  // namespace

void save_box(const TriaxialBox& box, TriaxialProgress& p) {
  for (int w = 0; w < 6; ++w) {
    const BoxWall b = static_cast<BoxWall>(w);
    p.control[w] = static_cast<int>(box.control(b));
    p.prescribed[w] = box.prescribed_speed(b);
    p.integral[w] = box.integral_speed(b);
  }
}

void restore_box(const TriaxialProgress& p, TriaxialBox& box) {
  for (int w = 0; w < 6; ++w) {
    const BoxWall b = static_cast<BoxWall>(w);
    box.set_control(b, static_cast<WallControl>(p.control[w]));
    box.set_prescribed_speed(b, p.prescribed[w]);
    box.set_integral_speed(b, p.integral[w]);
  }
}

void write_triaxial_progress(h5::File& f, const TriaxialProgress& p) {
  const std::string g = kGroup;
  f.write_attribute(g, "box_side", p.box_side);
  f.write_attribute(g, "servo_max_speed", p.servo_max_speed);
  f.write_attribute(g, "fiber_volume", p.fiber_volume);
  f.write_attribute(g, "element_mass", p.element_mass);
  f.write_attribute(g, "depositing", std::int64_t{p.depositing ? 1 : 0});
  f.write_attribute(g, "deposition_step", p.deposition.step);
  f.write_attribute(g, "deposition_bottom_contacts", p.deposition.bottom_contacts);
  f.write_attribute(g, "deposition_unbalanced_force", p.deposition.unbalanced_force);
  f.write_attribute(g, "deposition_speed_ratio", p.deposition.speed_ratio);
  f.write_attribute(g, "deposition_bed_height", p.deposition.bed_height);
  f.write_attribute(g, "deposition_streak_height", p.deposition.streak_height);
  f.write_attribute(g, "deposition_held", p.deposition.held);
  f.write_attribute(g, "deposition_at_rest", std::int64_t{p.deposition.at_rest ? 1 : 0});
  f.write_attribute(g, "compressing", std::int64_t{p.compressing ? 1 : 0});
  f.write_attribute(g, "check_step", p.check.step);
  f.write_attribute(g, "check_stress_error", p.check.stress_error);
  f.write_attribute(g, "check_unbalanced_force", p.check.unbalanced_force);
  f.write_attribute(g, "check_speed_ratio", p.check.speed_ratio);
  f.write_attribute(g, "check_solid_fraction", p.check.solid_fraction);
  f.write_attribute(g, "check_streak_fraction", p.check.streak_fraction);
  f.write_attribute(g, "check_held", p.check.held);
  f.write_attribute(g, "check_at_rest", std::int64_t{p.check.at_rest ? 1 : 0});
  f.write_attribute(g, "h0", p.h0);
  f.write_attribute(g, "prep_time", p.prep_time);
  f.write_attribute(g, "compression_steps", p.compression_steps);
  f.write_attribute(g, "next_bond_sample", p.next_bond_sample);
  std::vector<double> snapshots;
  for (const XdmfSnapshot& s : p.snapshots)
    snapshots.insert(snapshots.end(), {static_cast<double>(s.index), s.time, s.strain});
  f.write_dataset(g + "/snapshots", snapshots, {p.snapshots.size(), 3});
  f.write_dataset(g + "/control", std::vector<std::int64_t>(p.control.begin(), p.control.end()),
                  {6});
  f.write_dataset(g + "/prescribed", std::vector<double>(p.prescribed.begin(), p.prescribed.end()),
                  {6});
  f.write_dataset(g + "/integral", std::vector<double>(p.integral.begin(), p.integral.end()), {6});
  std::vector<std::int64_t> sides;
  for (const CrossingMonitor::Side& s : p.crossings.sides)
    sides.insert(sides.end(), {s.i, s.j, std::int64_t{s.sign}});
  f.write_dataset(g + "/crossing_sides", sides, {p.crossings.sides.size(), 3});
  f.write_attribute(g, "crossing_max_overlap_ratio", p.crossings.max_overlap_ratio);
  f.write_attribute(g, "crossing_flips", p.crossings.flips);
}

TriaxialProgress read_triaxial_progress(const h5::File& f) {
  const std::string g = kGroup;
  TriaxialProgress p;
  auto number = [&](const char* name) { return f.read_double_attribute(g, name); };
  auto count = [&](const char* name) { return f.read_int_attribute(g, name); };
  p.box_side = number("box_side");
  p.servo_max_speed = number("servo_max_speed");
  p.fiber_volume = number("fiber_volume");
  p.element_mass = number("element_mass");
  p.depositing = count("depositing") != 0;
  p.deposition.step = static_cast<std::uint64_t>(count("deposition_step"));
  p.deposition.bottom_contacts = static_cast<int>(count("deposition_bottom_contacts"));
  p.deposition.unbalanced_force = number("deposition_unbalanced_force");
  p.deposition.speed_ratio = number("deposition_speed_ratio");
  p.deposition.bed_height = number("deposition_bed_height");
  p.deposition.streak_height = number("deposition_streak_height");
  p.deposition.held = static_cast<int>(count("deposition_held"));
  p.deposition.at_rest = count("deposition_at_rest") != 0;
  p.compressing = count("compressing") != 0;
  p.check.step = static_cast<std::uint64_t>(count("check_step"));
  p.check.stress_error = number("check_stress_error");
  p.check.unbalanced_force = number("check_unbalanced_force");
  p.check.speed_ratio = number("check_speed_ratio");
  p.check.solid_fraction = number("check_solid_fraction");
  p.check.streak_fraction = number("check_streak_fraction");
  p.check.held = static_cast<int>(count("check_held"));
  p.check.at_rest = count("check_at_rest") != 0;
  p.h0 = number("h0");
  p.prep_time = number("prep_time");
  p.compression_steps = static_cast<std::uint64_t>(count("compression_steps"));
  p.next_bond_sample = static_cast<std::uint64_t>(count("next_bond_sample"));
  const std::vector<double> s = f.read_doubles(g + "/snapshots");
  for (std::size_t k = 0; k + 2 < s.size(); k += 3)
    p.snapshots.push_back({static_cast<int>(s[k]), s[k + 1], s[k + 2]});
  const std::vector<std::int64_t> control = f.read_ints(g + "/control");
  const std::vector<double> prescribed = f.read_doubles(g + "/prescribed");
  const std::vector<double> integral = f.read_doubles(g + "/integral");
  if (control.size() != 6 || prescribed.size() != 6 || integral.size() != 6)
    throw h5::H5Error("HDF5 file '" + f.path() + "': " + g + " holds the box of " +
                      std::to_string(control.size()) + " walls, not 6");
  for (int w = 0; w < 6; ++w) {
    p.control[w] = static_cast<int>(control[w]);
    p.prescribed[w] = prescribed[w];
    p.integral[w] = integral[w];
  }
  const std::vector<std::int64_t> sides = f.read_ints(g + "/crossing_sides");
  for (std::size_t k = 0; k + 2 < sides.size(); k += 3)
    p.crossings.sides.push_back({sides[k], sides[k + 1], static_cast<std::int8_t>(sides[k + 2])});
  p.crossings.max_overlap_ratio = number("crossing_max_overlap_ratio");
  p.crossings.flips = static_cast<std::uint64_t>(count("crossing_flips"));
  return p;
}

}  // namespace fiberdem
