#pragma once
// The engine's input: a fully resolved scene, plain numbers only (the loader turns case
// files into this; tests build it directly). Every field carries its unit.
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "contact_model.hpp"
#include "material.hpp"
#include "types.hpp"

namespace granudamp {

// One mode of the structure the cavity is fixed to, in modal coordinate q:
//   m q'' = k (p u - q) + c (p u' - q') + p F + phi F_bed,
// u the support's displacement, F a force drive, F_bed the bed's force on the cavity; the
// cavity moves as X = (1 - sum phi p) u + sum phi q (a truncated set of modes keeps the rigid
// motion u that the whole set would carry). One mode with phi = p = 1 is eq. (1).
struct StructureMode {
  double mass = 0.293;          // kg, modal mass (M in eq. (1))
  double stiffness = 1602.7;    // N/m, k
  double damping = 0.116;       // N s/m, c
  double shape = 1.0;           // phi, the mode shape's value at the cavity
  double participation = 1.0;   // p: the base drive's participation (p u is the mode's
                                // support) or the force drive's mode shape at its point
};

// The structure: its first mode is the primary of eq. (1) (primary.mass, stiffness,
// damping), further modes (primary.modes[1...]) in moreModes.
struct PrimarySystem : StructureMode {
  std::vector<StructureMode> moreModes;
  // Where a free decay releases the primary (x about its static equilibrium).
  double initialDisplacement = 0.0;  // m
  double initialVelocity = 0.0;      // m/s
};

// Modes the engine integrates at most (PrimaryState holds them in place).
inline constexpr int kMaxModes = 6;
inline int modeCount(const PrimarySystem& p) { return 1 + static_cast<int>(p.moreModes.size()); }
inline const StructureMode& mode(const PrimarySystem& p, int i) {
  return i == 0 ? p : p.moreModes[static_cast<std::size_t>(i - 1)];
}
// 1 - sum phi p: the share of the support's motion the modes leave to the cavity as rigid.
double rigidShare(const PrimarySystem& p);

enum class ExcitationMode {
  Base,        // eq. (1): support u = s(t) drives M through k and c; particles act back
  Prescribed,  // the cavity itself follows X = s(t); no primary system
  Force,       // F = s(t) on M, the support fixed
  Free,        // no drive: M released from its initial displacement and velocity
};

// The axis the support, the primary and the cavity move along.
enum class DriveDirection {
  Horizontal,  // along x and L (the paper's)
  Vertical,    // along y, H and gravity; x is then measured from the static equilibrium
};

enum class SignalKind { Harmonic, Random };

// A Gaussian signal with a flat one-sided PSD over a band (random_signal.hpp): of the base's
// or the cavity's acceleration (m^2 s^-4 / Hz), or of the force (N^2 / Hz).
struct RandomDrive {
  double level = 0.0;                 // the one-sided PSD
  double fLow = 0.0, fHigh = 0.0;     // Hz
  std::uint64_t seed = 1;
  double period = 0.0;                // s, the signal repeats after this (>= the excited time)
  double segment = 0.0;               // s, a Welch segment: the spectra's resolution 1 / segment
  double sampleInterval = 0.0;        // s, the spectra's sampling (the time series' interval)
};

struct Excitation {
  ExcitationMode mode = ExcitationMode::Base;
  DriveDirection direction = DriveDirection::Horizontal;
  SignalKind signal = SignalKind::Harmonic;
  double amplitude = 1.0e-3;  // m, a (base, prescribed)
  double forceAmplitude = 0.0;  // N, F0 (force)
  double frequency = 11.2;    // Hz, f = w / 2 pi (harmonic)
  RandomDrive random;
};

struct CavityGeometry {
  double length = 0.058;  // m, L along x (the horizontal drive)
  double height = 0.038;  // m, H along y (gravity along -y)
  double width = 0.038;   // m, W along z
  Material material;      // wall material (eq. (7))
};

// One kind of particle; a scene may mix several (sizes or materials).
struct Species {
  double radius = 0.003;  // m
  Material material;
  int count = 0;
};

// kg, rho 4/3 pi r^3
inline double sphereMass(const Species& s) {
  return s.material.density * 4.0 / 3.0 * M_PI * std::pow(s.radius, 3);
}

struct ContactSettings {
  double friction = 0.52;  // mu, particle-particle and particle-wall
  double alpha = 0.077;    // Tsuji's damping constant, eq. (8)
  std::optional<double> stiffnessParticle;  // N/m^1.5; absent: eq. (6) from the materials
  std::optional<double> stiffnessWall;      // N/m^1.5; absent: eq. (7)
  // Multiplies both normal stiffnesses, given or from the materials (the tangential and the
  // damping follow): softer contacts last longer, so an "auto" step grows as scale^(-2/5).
  // 1: the scene's own contacts; anything less changes the physics, so no preset uses it
  // (docs/benchmarks.md measures what it costs and changes).
  double stiffnessScale = 1.0;
  TangentialModel tangential = TangentialModel::Mindlin;
  bool rotation = true;  // false: friction acts on the centres only, spins stay zero
  // While a Mindlin contact slips, the spring holds the Coulomb force (false), or the
  // Coulomb force less the tangential dashpot's part (true: LAMMPS's granular, Luding 2008).
  bool slipSpringLessDashpot = false;
  double slipVelocity = 1.0e-3;  // m/s, regularization speed of the Sliding model
  ForcePrecision precision = ForcePrecision::Double;  // the contact law's arithmetic
};

struct TimeSettings {
  double step = 2.0e-6;     // s
  double settle = 0.5;      // s, settling under gravity before the excitation starts
  double duration = 4.0;    // s, excited time
  double window = 2.0;      // s, measurement window at the end of the excited time
                            //    (rounded down to whole excitation periods)
};

struct Limits {
  double maxOverlapRatio = 0.2;  // stop when a contact overlap exceeds this fraction of a radius
};

// How the scene's author names the settings a diagnosis advises on (string literals): the
// case loader gives its case keys; a scene built in code keeps these words.
struct SettingNames {
  const char* timeStep = "the time step";          // TimeSettings::step
  const char* overlapLimit = "the overlap limit";  // Limits::maxOverlapRatio
  const char* contact = "the contact settings";    // ContactSettings, the materials
};

struct Scene {
  PrimarySystem primary;
  Excitation excitation;
  CavityGeometry cavity;
  std::vector<Species> species;
  ContactSettings contact;
  Vec3 gravity{0.0, -9.81, 0.0};  // m/s^2
  TimeSettings time;
  double skinRatio = 0.2;  // Verlet skin as a fraction of the largest radius
  // Every this many neighbour rebuilds, beds of kSortMinimum particles or more are renumbered
  // in cell order, so that neighbours sit close in memory (0: never).
  int sortInterval = 10;
  Limits limits;
  std::uint64_t seed = 1;  // initial placement
  // Threads of one world's step (not a case key: `granudamp run --threads`). Any count gives
  // the same bits; studies run their points side by side instead, one thread each.
  int threads = 1;
  SettingNames settingNames;
};

// kg, every species' spheres together.
inline double bedMass(const Scene& scene) {
  double m = 0.0;
  for (const Species& s : scene.species) m += s.count * sphereMass(s);
  return m;
}

}  // namespace granudamp
