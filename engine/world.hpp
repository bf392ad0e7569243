#pragma once
// The DEM world: particles in a box cavity that moves along x, and the primary system.
// World::step() only sequences the stages; each stage is timed into StageTimes.
#include <string>
#include <variant>
#include <vector>

#include "contact_kernel.hpp"
#include "contact_law.hpp"
#include "energy.hpp"
#include "neighbor_list.hpp"
#include "particle_store.hpp"
#include "scene.hpp"

namespace granudamp {

// How the cavity moves during the current phase.
enum class CavityDrive {
  Held,       // at rest at x = 0 (settling)
  Harmonic,   // X = a sin(w t): the "prescribed" mode
  Coupled,    // the primary mass of eq. (1), driven through its support u = a sin(w t)
};

struct StageTimes {  // s, accumulated
  double kick = 0.0, drift = 0.0, neighbor = 0.0, pairContacts = 0.0, wallContacts = 0.0,
         primary = 0.0, checks = 0.0;
};

// Which terms this scene computes (the rest is compiled out of the loop).
struct ActiveTerms {
  bool particleContacts = false, wallContacts = false, normalDamping = false, friction = false,
       rotation = false, gravity = false, primary = false;
  unsigned wallsTouched = 0;  // bit w: wall w (-x, +x, -y, +y, -z, +z) was touched in the run
};

// Below this many particles the whole state sits in the L2 cache and renumbering buys nothing.
inline constexpr int kSortMinimum = 512;

class World {
 public:
  World(const Scene& scene, ParticleStore particles);

  // Starts a phase. Harmonic and Coupled take their time origin (t = 0) at this step.
  // Coupled may start with the primary mass displaced and moving (a continuation); the
  // particles move along with the cavity so that no contact changes.
  void setDrive(CavityDrive drive, double startPosition = 0.0, double startVelocity = 0.0);
  void step();
  // Recomputes the forces of a state set by hand (tests), without advancing anything.
  void refreshForces();
  // Renumbers the particles in cell order now (step() does it every scene.sortInterval
  // rebuilds for large beds); contacts and their history follow.
  void sortByCell();
  // Orientations are integrated only when asked (they feed trajectories, not the dynamics).
  void trackOrientation(bool on) { trackOrientation_ = on; }

  EnergyState energyState() const;
  const EnergyLedger& ledger() const { return ledger_; }
  const ParticleStore& particles() const { return particles_; }
  ParticleStore& mutableParticles() { return particles_; }  // tests set initial states
  const StageTimes& stageTimes() const { return times_; }
  ActiveTerms activeTerms() const;
  const PairCoefficients& pairCoefficients(int si, int sj) const;
  const PairCoefficients& wallCoefficients(int s) const { return wallCoeff_[s]; }

  double timeStep() const { return dt_; }
  long stepIndex() const { return step_; }
  // s since the current phase began (n dt, never accumulated)
  double driveTime() const { return static_cast<double>(step_ - driveStart_) * dt_; }
  double cavityPosition() const { return cavityX_; }  // m, X (primary displacement in base mode)
  double cavityVelocity() const { return cavityV_; }  // m/s, full step
  double maxOverlapRatio() const { return maxOverlapRatio_; }
  int particlesOutside() const;
  long neighborRebuilds() const { return neighbors_.rebuildCount; }
  // Contacts now: touching pairs plus particle-wall contacts (benchmarks: cost per contact).
  long contactCount() const;

 private:
  using AnyModel = std::variant<ContactModel<false, TangentialModel::None>,
                                ContactModel<true, TangentialModel::None>,
                                ContactModel<false, TangentialModel::Mindlin>,
                                ContactModel<true, TangentialModel::Mindlin>,
                                ContactModel<false, TangentialModel::Sliding>,
                                ContactModel<true, TangentialModel::Sliding>,
                                ContactModel<false, TangentialModel::Mindlin, false>,
                                ContactModel<true, TangentialModel::Mindlin, false>,
                                ContactModel<false, TangentialModel::Sliding, false>,
                                ContactModel<true, TangentialModel::Sliding, false>>;
  template <TangentialModel T, bool R> static AnyModel selectModel(bool damping);

  void kick();
  void rebuildNeighbors();
  void moveCavity();
  void rotateOrientations(double angleStep);
  void computeForces(double dt);  // dt = 0: evaluate only, no spring advance, no work booked
  template <class Model> void pairForces(double dt);
  template <class Model> void wallForces(double dt);
  void primaryForces(double dt);
  void checkState(const char* stage);
  [[noreturn]] void failOverlap(const char* stage);
  std::string phaseStage(const char* stage) const;
  double excitation(double t) const;  // u(t) or X(t) = a sin(w t)

  Scene scene_;
  ParticleStore particles_;
  NeighborList neighbors_;
  std::vector<ContactHistory> wallHistory_;  // 6 per particle: -x, +x, -y, +y, -z, +z
  std::vector<unsigned char> wallTouching_;  // per particle, bit w set while touching wall w
  std::vector<PairCoefficients> pairCoeff_;   // [si * species + sj]
  std::vector<PairCoefficients> wallCoeff_;   // [s]
  std::vector<char> outside_;                 // ever left the cavity
  unsigned wallsTouched_ = 0;                 // ActiveTerms::wallsTouched
  struct SortScratch {  // buffers of sortByCell, kept so that sorting does not allocate
    Matrix3X columns3;
    Eigen::Matrix4Xd columns4;
    Eigen::VectorXd numbers;
    std::vector<int> integers;
    std::vector<ContactHistory> wallHistory;
    std::vector<unsigned char> wallTouching;
    std::vector<char> outside;
  };
  std::vector<int> newIndexOf_;
  SortScratch sortScratch_;
  AnyModel model_;
  bool rotation_ = false;
  bool trackOrientation_ = false;

  double dt_;
  double omega_;
  long step_ = 0;
  long driveStart_ = 0;
  CavityDrive drive_ = CavityDrive::Held;

  // Cavity / primary state: X, V (half step inside a step), force on M, support u.
  double cavityX_ = 0.0, cavityV_ = 0.0, primaryForce_ = 0.0, support_ = 0.0;
  double previousCavityX_ = 0.0, previousSupport_ = 0.0;
  double wallForceX_ = 0.0;       // x force of the walls on the particles (this step)
  double supportForce_ = 0.0;     // k (u - x) + c (u' - x'), previous evaluation
  double damperForce_ = 0.0;      // c (u' - x'), previous evaluation

  double stepMaxOverlap_ = 0.0;   // this step: worst overlap / radius and where
  int worstI_ = -1, worstJ_ = -1;  // worstJ_ < 0: wall -(worstJ_ + 1)
  double maxOverlapRatio_ = 0.0;

  EnergyLedger ledger_;
  StageTimes times_;
};

}  // namespace granudamp
