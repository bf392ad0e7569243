#pragma once
// The DEM world: particles in a box cavity that moves along x, and the primary system. Its
// scene is in the engine's frame (drive_frame.hpp: a vertical drive's cavity turned).
// World::step() only sequences the stages; the force stages share a StepContext, and each
// stage is timed (sampled) into StageTimes.
#include <vector>

#include "contact_forces.hpp"
#include "contact_kernel.hpp"
#include "contact_law.hpp"
#include "energy.hpp"
#include "neighbor_list.hpp"
#include "particle_store.hpp"
#include "primary_state.hpp"
#include "scene.hpp"
#include "stage_timer.hpp"
#include "state_bytes.hpp"
#include "step_context.hpp"

namespace granudamp {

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
  // Coupled may start with the primary mass displaced and moving (a continuation), a
  // structure of several modes with each mode's q and q' in `modes` (the cavity's follow);
  // the particles move along with the cavity so that no contact changes.
  void setDrive(CavityDrive drive, double startPosition = 0.0, double startVelocity = 0.0,
                const ModalStart& modes = {});
  // Adds `dx` (m/s) to every particle's x velocity: a bed set moving with its cavity.
  void shiftParticleVelocities(double dx);
  void step();
  // Recomputes the forces of a state set by hand (tests), without advancing anything.
  void refreshForces();
  // Renumbers the particles in cell order now (step() does it every scene.sortInterval
  // rebuilds for large beds); contacts and their history follow.
  void sortByCell();
  // Orientations are integrated only when asked (they feed trajectories, not the dynamics).
  void trackOrientation(bool on) { trackOrientation_ = on; }
  // Runs the step on `threads` threads from now on (Scene::threads at construction); any
  // count gives the same bits.
  void setThreads(int threads);
  int threads() const { return static_cast<int>(team_.size()); }

  // Everything the next steps depend on (a checkpoint): the particles in their current order
  // with forces and histories, the neighbour list, the primary, the step count, the ledger.
  // loadState() takes what saveState() wrote into a world made for the same scene; steps after
  // it give the bits they would have given after the save.
  void saveState(ByteWriter& out) const;
  void loadState(ByteReader& in);

  const Scene& scene() const { return scene_; }  // the engine's (drive_frame.hpp)
  EnergyState energyState() const;
  const EnergyLedger& ledger() const { return ledger_; }
  const ParticleStore& particles() const { return particles_; }
  ParticleStore& mutableParticles() { return particles_; }  // tests set initial states
  const StageTimes& stageTimes() const { return timer_.times(); }
  ActiveTerms activeTerms() const;
  const PairCoefficients& pairCoefficients(int si, int sj) const {
    return coefficients_.between(si, sj);
  }
  const PairCoefficients& wallCoefficients(int s) const { return coefficients_.wall[s]; }

  double timeStep() const { return dt_; }
  long stepIndex() const { return step_; }
  // s since the current phase began (n dt, never accumulated)
  double driveTime() const { return static_cast<double>(step_ - driveStart_) * dt_; }
  const PrimaryState& primary() const { return primary_; }
  double cavityPosition() const { return primary_.position; }  // m, X
  double cavityVelocity() const { return primary_.velocity; }  // m/s, full step
  double bedVelocity() const;  // m/s, the bed's mean velocity along the drive (0: no bed)
  double maxOverlapRatio() const { return maxOverlapRatio_; }
  int particlesOutside() const;
  long neighborRebuilds() const { return neighbors_.rebuildCount; }
  // Pairs in the neighbour list (candidates for contact within the skin).
  long neighborEntries() const { return static_cast<long>(neighbors_.neighbors.size()); }
  // Contacts now: touching pairs plus particle-wall contacts (benchmarks: cost per contact).
  long contactCount() const;

 private:
  // The stages of a step, in order (the primary's kicks, the cavity's move and the checks
  // apart).
  bool advance(double half);     // first half kick, drift; returns whether a rebuild is due
  void updateNeighbors(bool moved);
  void contactForces(StepContext& context);  // pairs, walls, the primary's: timed inside
  bool finish(double half);      // the particles' sums, check and kick; false: not finite

  StepContext stepContext(double dt);
  void partition();
  // f(t, begin, end) for each thread t's particles, on the team.
  template <class Stage>
  void forEachShare(const Stage& f) const;
  void rotateOrientations(double interval);
  void addContactEnergy(int i, EnergyState& e) const;

  // Buffers of sortByCell, kept so that sorting does not allocate.
  struct SortScratch {
    std::vector<int> newIndexOf;
    Matrix3X columns3;
    Eigen::Matrix4Xd columns4;
    Eigen::VectorXd numbers;
    std::vector<int> integers;
    std::vector<ContactHistory> wallHistory;
    std::vector<double> wallPush;
    std::vector<unsigned char> wallTouching;
    std::vector<char> outside;
  };

  Scene scene_;
  ParticleStore particles_;
  NeighborList neighbors_;
  WallContacts walls_;
  ContactCoefficients coefficients_;
  AnyContactModel model_;
  StageKernels stages_;    // the model's contact stages at the scene's precision
  bool rotation_ = false;  // the model integrates spins
  bool trackOrientation_ = false;
  SortScratch sortScratch_;

  double dt_;                // s
  long step_ = 0;            // steps since the world was made
  long driveStart_ = 0;      // step_ at the start of the current phase
  DriveSignal signal_;     // the excitation's s(t)
  PrimaryLoad load_;       // what s(t) drives in the coupled phase, and the bed's weight
  PrimaryState primary_;

  double maxOverlapRatio_ = 0.0;  // over the run
  EnergyLedger ledger_;
  std::vector<ContactScratch> team_;  // the step's threads, one scratch each
  // Thread t owns particles [bounds_[t], bounds_[t + 1]), whole ledger blocks with about as
  // much work each; set at each neighbour rebuild.
  std::vector<int> bounds_;
  std::vector<long> blockWork_;  // partition's scratch: estimated work up to each block
  std::vector<DissipationSums> blockSums_;  // the contact stages' dissipation by ledger block
  StageTimer timer_;
};

}  // namespace granudamp
