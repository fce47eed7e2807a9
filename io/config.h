// Plain typed configuration structs, filled by io/config_parser from the YAML files of
// docs/file-format.md. Kernels never see YAML; the
// drivers turn these structs into law parameters. Every quantity is SI.
// Defaults here are the documented defaults (docs/configuration.md lists them all).
// Every struct compares member by member (defaulted operator==), so a test of the whole
// config cannot miss a field added later.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/vec.h"

namespace fiberdem {

struct MaterialConfig {
  double density = 1261.0;         ///< kg/m^3 (the paper's silicone rubber cords)
  double youngs_modulus = 6.35e6;  ///< Pa, elements and bonds
  double poisson_ratio = 0.45;     ///< -, in (-1, 0.5)
  double restitution = 0.5;        ///< normal coefficient of restitution, (0, 1]
  double bond_damping = 0.1;       ///< damping ratio of the bond springs, [0, 1]
  bool operator==(const MaterialConfig&) const = default;
};

/// The walls wall_friction acts on: every wall, or only the platens (walls whose normal is
/// along z, the compression axis: the triaxial box's bottom and top), the others frictionless.
enum class WallFrictionWalls { all, platens };

struct ContactConfig {
  double friction = 0.5;       ///< fiber-fiber Coulomb coefficient, >= 0
  double wall_friction = 0.0;  ///< fiber-wall Coulomb coefficient, >= 0
  WallFrictionWalls wall_friction_walls = WallFrictionWalls::all;
  bool operator==(const ContactConfig&) const = default;
};

struct FibersConfig {                ///< a generated packing (triaxial)
  double diameter = 0.0;             ///< m, required
  double aspect_ratio = 0.0;         ///< tip-to-tip length / diameter, >= 1, required
  int elements_per_fiber = 0;        ///< 0 = auto
  std::optional<int> count;          ///< exactly one of count and total_mass
  std::optional<double> total_mass;  ///< kg
  bool operator==(const FibersConfig&) const = default;
};

/// How the packing is prepared: servo walls closing on the dilute start (servo), or the
/// fibers settling under gravity in the fixed box first, then the servo (deposition).
enum class Preparation { servo, deposition };

struct TriaxialConfig {
  double confining_pressure = 0.0;       ///< Pa, required, > 0
  double initial_solid_fraction = 0.05;  ///< (0, 0.74)
  double compression_strain_rate = 0.5;  ///< 1/s, > 0
  double final_strain = 0.3;             ///< (0, 1)
  // Servo and preparation (added keys; see docs/configuration.md).
  double servo_gain = 0.5;                    ///< alpha in G = alpha/(K_c dt + C_c), (0, 1]
  double servo_integral_steps = 50.0;         ///< n_I of the servo's integral term, >= 0 (0 = off)
  std::optional<double> servo_max_speed;      ///< m/s; empty = auto
  double preparation_tolerance = 0.02;        ///< wall stresses within this fraction of p, (0, 1)
  double preparation_force_ratio = 0.05;      ///< unbalanced-force ratio below this, (0, 1)
  double preparation_speed_ratio = 0.05;      ///< rms speed / (compression rate x height), (0, 1)
  double preparation_fraction_drift = 1e-3;   ///< relative solid-fraction change held, (0, 1)
  double preparation_min_coordination = 2.0;  ///< inter-fiber contacts per fiber (2C/N_f), >= 0
  double preparation_max_time = 2.0;          ///< s of simulated time before giving up, > 0
  double preparation_damping = 0.0;           ///< global damping during preparation only, 1/s
  Preparation preparation = Preparation::servo;
  bool operator==(const TriaxialConfig&) const = default;
};

struct NumericsConfig {
  std::optional<double> time_step;      ///< s; empty = auto
  double time_step_safety = 0.2;        ///< (0, 1], applied to the contact limits
  double bond_time_step_safety = 0.4;   ///< (0, 1], applied to the bond limits
  bool force_time_step = false;         ///< accept a time step above the stability limit
  std::optional<double> impact_speed;   ///< m/s for the contact-duration limit; empty = auto
  std::optional<double> neighbor_skin;  ///< Verlet skin, m; empty = auto (half the radius)
  bool operator==(const NumericsConfig&) const = default;
};

struct OutputConfig {
  std::string directory = "results";
  double sample_strain = 0.002;              ///< triaxial time-series interval (strain)
  double snapshot_strain = 0.05;             ///< 0 = no snapshots
  std::vector<double> bond_force_strains{};  ///< strains at which bond forces are stored
  std::optional<double> sample_time;         ///< scene time-series interval, s
  int thermo_interval = 10000;               ///< steps between thermo lines in the log
  double checkpoint_interval = 0.0;          ///< simulated s between checkpoints; 0 = off
  double checkpoint_wall_minutes = 30.0;     ///< wall-clock minutes between them; 0 = off
  bool energy_balance = false;               ///< keep and write the energy ledger
  bool operator==(const OutputConfig&) const = default;
};

struct SceneLoad {
  int element = 0;
  Vec3 value = Vec3::Zero();  ///< N (force) or N m (torque)
  bool operator==(const SceneLoad&) const = default;
};

struct SceneFiber {
  // Either a straight tip-to-tip segment (start/end/elements) or a polyline of cap centres.
  std::optional<Vec3> start, end;
  int elements = 0;              ///< 0 = auto from the aspect ratio
  std::vector<Vec3> nodes;       ///< N+1 cap centres, when given
  bool rest_straight = true;     ///< rest: straight | as_given
  double diameter = 0.0;         ///< m
  Vec3 velocity = Vec3::Zero();  ///< initial, all elements
  Vec3 angular_velocity =
      Vec3::Zero();        ///< initial rigid rotation of the whole fiber about its centre of mass
  std::vector<int> fixed;  ///< element indices held in place and orientation
  std::vector<SceneLoad> forces;
  std::vector<SceneLoad> torques;
  bool operator==(const SceneFiber&) const = default;
};

struct SceneWall {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  ///< unit, points into the domain
  Vec3 velocity = Vec3::Zero();
  bool operator==(const SceneWall&) const = default;
};

struct SceneConfig {
  std::vector<SceneFiber> fibers;
  std::vector<SceneWall> walls;
  bool operator==(const SceneConfig&) const = default;
};

enum class ExperimentKind { triaxial, scene };

struct ExperimentConfig {
  std::string name;  ///< result file stem; default: the config file's stem
  ExperimentKind experiment = ExperimentKind::scene;
  std::uint64_t seed = 1;
  int threads = 0;  ///< 0 = all cores
  MaterialConfig material;
  ContactConfig contact;
  FibersConfig fibers;      ///< triaxial only
  TriaxialConfig triaxial;  ///< triaxial only
  NumericsConfig numerics;
  OutputConfig output;
  Vec3 gravity = Vec3::Zero();  ///< m/s^2 (triaxial: off unless set)
  // scene only
  double duration = 0.0;        ///< s, required for a scene, > 0
  double global_damping = 0.0;  ///< 1/s, >= 0
  SceneConfig scene;

  std::string source_file;  ///< path the config was read from ("" for a string)
  std::string yaml;         ///< the full YAML that ran, after --set overrides
  bool operator==(const ExperimentConfig&) const = default;
};

struct SweepConfig {
  std::string source_file;
  std::string base;  ///< path of the base experiment, resolved against the sweep file
  std::string name;
  int replicas = 1;
  /// Varied dotted keys and their values, each value as YAML text (applied like --set).
  std::vector<std::pair<std::string, std::vector<std::string>>> vary;
  bool operator==(const SweepConfig&) const = default;
};

}  // namespace fiberdem
